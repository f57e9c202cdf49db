#!/usr/bin/env bash
# PORE_SP (fix sp/porepressure, examples/terzaghi) and YADE DEM-PFV (FlowEngine, Debian
# package yade) on the same Terzaghi column: H ~19 mm, ~1500 spheres of ~1 mm, 8.5 mm
# section, sigma0 100 kPa + q 20 kPa ramped over 1 ms, drained top, impermeable base,
# k 3e-12 m^2, mu 1e-3 Pa s, fluid storage S_s = 5e-7 1/Pa (PORE_SP's soft fluid Kf 2e5
# at n0 0.1; YADE's fluidBulkModulus set to give the same S_s). Each code against its own
# analytic solution (its measured M, H, storage, k), one core each, one after the other.
# Writes bench/yade_terzaghi/RESULTS.md and yade_terzaghi.png (about 3.5 minutes).
# Usage: bench/yade_terzaghi/run.sh
# Env: LIGGGHTS (binary, default build/liggghts-poresp); YADE (default yade);
#      PORESP_CONFIGS the standard PORE_SP runs ['default fast'; '' for none];
#      PORESP_EXTRA='keywords' adds a PORE_SP run with these fix sp/porepressure keywords
#      (e.g. 'diffusion implicit' once that exists), PORESP_EXTRA_VARS='-var every 10 ...'
#      further deck variables of that run; PORESP_KF the fluid of all PORE_SP runs [2e5]
#      (YADE's S_s follows it); PORESP_STEPS DEM steps of the coupled runs [32000; water
#      needs ~10500, about 8 minutes with the explicit diffusion]. A water comparison:
#        PORESP_CONFIGS= PORESP_KF=2.2e9 PORESP_STEPS=10500 PORESP_EXTRA='diffusion implicit' \
#        bench/yade_terzaghi/run.sh     (YADE's run then gets S_s = 0.1/2.2e9 at dt 2e-6);
#      YADE_WATER=0 skips YADE's run with an incompressible fluid (the water limit),
#      PORESP_WATER_PROBE=0 PORE_SP's 1000 steps with water.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
YADE=${YADE:-yade}
# YADE is for this bench only, so scripts/install-deps.sh does not install it
command -v "$YADE" >/dev/null || { echo "ERROR: $YADE not found: apt-get install yade (Debian 12: 2023.02a)"; exit 1; }
OUT=$REPO/bench/out/yade_terzaghi
EX=$REPO/examples/terzaghi
KF=${PORESP_KF:-2e5}
SS=$(/usr/bin/python3 -c "print(0.1 / $KF)")
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
rm -rf "$OUT" && mkdir -p "$OUT"

# --- PORE_SP: the column of examples/terzaghi (nz 25), its deck and settings; the pack
# and its drained M once (pack/), then one coupled run per configuration (poresp_NAME/)
B=$OUT/pack
mkdir -p "$B"/{prep,drained}
cp "$EX"/{prep.in,materials.inc} "$B/prep/"
(cd "$B/prep" && /usr/bin/time -f "%e %U" -o time.txt "$BIN" -in prep.in -var nz 25 -log log.lammps -screen none)
cp "$EX"/{load.in,materials.inc} "$B/prep/oedo.restart" "$B/drained/"
(cd "$B/drained" && /usr/bin/time -f "%e %U" -o time.txt "$BIN" -in load.in -var coupled 0 -var nrun 10000 \
  -log log.lammps -screen none)
poresp_coupled() {  # name label extra-keywords [deck variables...]; env RUN_KF, RUN_STEPS, RUN_DIR
  local d=$OUT/${RUN_DIR:-poresp}_$1 label=$2 extra=$3 kf=${RUN_KF:-$KF}; shift 3
  mkdir -p "$d/coupled" && cp -r "$B/prep" "$B/drained" "$d/"
  cp "$EX"/{load.in,materials.inc} "$B/prep/oedo.restart" "$d/coupled/"
  printf 'dt 2e-6\nnramp 500\nKf %s\nlabel %s\n' "$kf" "$label" > "$d/args.txt"
  (cd "$d/coupled" && /usr/bin/time -f "%e %U" -o time.txt "$BIN" -in load.in -var coupled 1 \
    -var nrun "${RUN_STEPS:-${PORESP_STEPS:-32000}}" -var Kf "$kf" -var ppextra "$extra" "$@" -log log.lammps -screen none)
}
for c in ${PORESP_CONFIGS-default fast}; do
  case $c in
    default) poresp_coupled default "example_deck_(every_5)" "" ;;
    # the fix's cost options at their cheapest measured setting (bench/porepressure/ACCURACY.md:
    # every 20, geometry_tol 0.05 on the fine column, within 0.3% of every 5 without it)
    fast) poresp_coupled fast "every_20,_geometry_tol_0.05" "" -var every 20 -var gtol 0.05 ;;
    *) echo "unknown PORESP_CONFIGS entry $c" >&2; exit 1 ;;
  esac
done
if [ -n "${PORESP_EXTRA:-}${PORESP_EXTRA_VARS:-}" ]; then
  # shellcheck disable=SC2086
  poresp_coupled extra "$(echo "${PORESP_EXTRA:-} ${PORESP_EXTRA_VARS:-}" | tr ' ' '_')" "${PORESP_EXTRA:-}" \
    ${PORESP_EXTRA_VARS:-}
fi

# water (K_f 2.2e9) with the explicit diffusion: its cost per step over the first 1000 steps
# after the load step only (a whole run would take ~8 minutes), for the water rows below
if [ "${PORESP_WATER_PROBE:-1}" = 1 ]; then
  RUN_DIR=probe RUN_KF=2.2e9 RUN_STEPS=1000 poresp_coupled water "water,_1000_steps" ""
fi

# --- YADE DEM-PFV: the same problem built by yade_terzaghi.py (one process, all stages)
yade_run() {  # name, then script arguments
  local n=$1; shift
  (cd "$OUT" && /usr/bin/time -f "%e %U" -o "$n.time" "$YADE" -n -x -j1 "$HERE/yade_terzaghi.py" \
    "$OUT/$n.json" "$@" > "$n.log" 2>&1) || { tail -20 "$OUT/$n.log"; exit 1; }
}
# a stiff fluid needs the smaller step (see the water run below)
YDT=$(/usr/bin/python3 -c "print('dt=2e-6' if $KF > 1e8 else '')")
# shellcheck disable=SC2086
yade_run yade Ss="$SS" $YDT
# and with water in the incompressible limit (YADE's default), at PORE_SP's DEM step: at its
# own 6.5e-6 s the incompressible coupling through the calibrated (830x lower) conductances
# blew up (negative pore volumes, grains thrown out of the mesh)
if [ "${YADE_WATER:-1}" = 1 ]; then yade_run yade_water Ss=0 dt=2e-6; fi

/usr/bin/python3 "$HERE/report.py" "$OUT" "$HERE/RESULTS.md" "$HERE/yade_terzaghi.png"
