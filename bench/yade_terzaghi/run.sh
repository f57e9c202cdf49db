#!/usr/bin/env bash
# PORE_SP (fix sp/porepressure, examples/terzaghi) and YADE DEM-PFV (FlowEngine, Debian
# package yade) on the same Terzaghi column: H ~19 mm, ~1500 spheres of ~1 mm, 8.5 mm
# section, sigma0 100 kPa + q 20 kPa ramped over 1 ms, drained top, impermeable base,
# k 3e-12 m^2, mu 1e-3 Pa s, fluid storage S_s = 5e-7 1/Pa (PORE_SP's soft fluid Kf 2e5
# at n0 0.1; YADE's fluidBulkModulus set to give the same S_s). Each code against its own
# analytic solution (its measured M, H, storage, k), one core each, one after the other.
# Writes bench/yade_terzaghi/RESULTS.md and yade_terzaghi.png (about 1.5 minutes).
# Usage: bench/yade_terzaghi/run.sh
# Env: LIGGGHTS (binary, default build/liggghts-poresp); YADE (default yade);
#      PORESP_EXTRA='keywords' adds a PORE_SP run with these fix sp/porepressure keywords
#      (e.g. 'diffusion implicit' once that exists), PORESP_EXTRA_VARS='-var every 10 ...'
#      further deck variables of that run; PORESP_CONFIGS the standard PORE_SP runs
#      ['default fast'; '' for none]; PORESP_KF the fluid of all PORE_SP runs [2e5], YADE's
#      S_s follows it (water 2.2e9: with the explicit diffusion ~25 min per run here), e.g.
#      PORESP_CONFIGS= PORESP_KF=2.2e9 PORESP_EXTRA='diffusion implicit' bench/yade_terzaghi/run.sh
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
YADE=${YADE:-yade}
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
poresp_coupled() {  # name label extra-keywords [deck variables...]
  local d=$OUT/poresp_$1 label=$2 extra=$3; shift 3
  mkdir -p "$d/coupled" && cp -r "$B/prep" "$B/drained" "$d/"
  cp "$EX"/{load.in,materials.inc} "$B/prep/oedo.restart" "$d/coupled/"
  printf 'dt 2e-6\nnramp 500\nKf %s\nlabel %s\n' "$KF" "$label" > "$d/args.txt"
  (cd "$d/coupled" && /usr/bin/time -f "%e %U" -o time.txt "$BIN" -in load.in -var coupled 1 -var nrun 32000 \
    -var Kf "$KF" -var ppextra "$extra" "$@" -log log.lammps -screen none)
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

# --- YADE DEM-PFV: the same problem built by yade_terzaghi.py (one process, all stages)
(cd "$OUT" && /usr/bin/time -f "%e %U" -o yade_time.txt "$YADE" -n -x -j1 "$HERE/yade_terzaghi.py" \
  "$OUT/yade.json" Ss="$SS" > yade.log 2>&1) || { tail -20 "$OUT/yade.log"; exit 1; }

/usr/bin/python3 "$HERE/report.py" "$OUT" "$HERE/RESULTS.md" "$HERE/yade_terzaghi.png"
