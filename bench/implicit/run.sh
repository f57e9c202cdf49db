#!/usr/bin/env bash
# Explicit sub-cycles against the implicit (backward-Euler, CG) diffusion step of
# fix sp/porepressure (keyword diffusion implicit) on two water-regime columns (K_f 2.2e9):
#   rigid  the fine oedometer column held rigid (unittest/water/rigid_drain.in, ~3200
#          spheres): pure diffusion from 1 MPa to a porous platen, 9000 DEM steps to T = 0.5;
#          the update interval ('every') sets the step, explicit limit 3.2e-7 s
#   soft   the coarse column of examples/terzaghi (~1600 spheres, soft grains E 5e7) with
#          water, coupled consolidation under q = 20 kPa: the scene where explicit
#          sub-cycles ~4,000 times per update (bench/modes), 3600 steps to T = 0.2
#   stiff  the coarse column with stiff grains at 20 MPa and water (unittest/water,
#          water_terzaghi_coarse_q2: q 2 MPa, k 8e-14), coupled, 27500 steps to T = 0.5:
#          about one explicit limit per update at every 5
# Each run: wall time (/usr/bin/time), the fix's cost line, sub-cycles or CG iterations per
# update (thermo f_pp[7]), the pressure error against the analytic solution. One run at a
# time, one rank. Writes RESULTS.md and implicit.png here.
# Usage: bench/implicit/run.sh   (about 12 minutes on one core; runs in bench/out/implicit)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=$REPO/bench/out/implicit
rm -rf "$OUT" && mkdir -p "$OUT"
EX=$REPO/examples
W=$REPO/unittest/water
run() {  # name, deck folder files..., -- then the binary's arguments
  local d=$OUT/$1; shift
  mkdir -p "$d"
  while [ "$1" != "--" ]; do cp "$1" "$d/"; shift; done
  shift
  echo "$(date +%T) $(basename "$d")"
  (cd "$d" && /usr/bin/time -f %e -o time.txt "$BIN" "$@" -log log.lammps -screen screen.txt)
}
# the two packs, as ctest prepares them (pp_oedo_prep_fine, pp_oedo_prep) and the soft
# column's drained modulus (pp_oedo_drained)
mkdir -p "$OUT/prep_fine" "$OUT/prep" && cp "$EX"/terzaghi/{prep.in,materials.inc} "$OUT/prep_fine/"
cp "$EX"/terzaghi/{prep.in,materials.inc} "$OUT/prep/"
(cd "$OUT/prep_fine" && "$BIN" -in prep.in -var nz 50 -log log.lammps -screen screen.txt)
(cd "$OUT/prep" && "$BIN" -in prep.in -var nz 25 -log log.lammps -screen screen.txt)
run soft_drained "$EX"/terzaghi/{load.in,materials.inc} "$OUT/prep/oedo.restart" -- \
  -in load.in -var coupled 0 -var nrun 10000

RIGID=("$W"/rigid_drain.in "$W"/materials_stiff.inc "$OUT/prep_fine/oedo.restart" --
       -in rigid_drain.in -var ndump 100)
for e in 5 20 100; do run rigid_explicit_e$e "${RIGID[@]}" -var every $e; done
for e in 20 100 500; do run rigid_implicit_e${e}_tol1e-10 "${RIGID[@]}" -var every $e -var ppextra "diffusion implicit"; done
for t in 1e-6 1e-8; do
  run rigid_implicit_e100_tol$t "${RIGID[@]}" -var every 100 -var ppextra "diffusion implicit cg_tol $t"
done

SOFT=("$EX"/terzaghi/{load.in,materials.inc} "$OUT/prep/oedo.restart" --
      -in load.in -var Kf 2.2e9 -var nrun 3600 -var ndump 100)
run soft_explicit_e5 "${SOFT[@]}"
for t in 1e-6 1e-8 1e-10; do run soft_implicit_e5_tol$t "${SOFT[@]}" -var ppextra "diffusion implicit cg_tol $t"; done
run soft_implicit_e1_tol1e-8 "${SOFT[@]}" -var every 1 -var ppextra "diffusion implicit cg_tol 1e-8"

STIFF=("$W"/oedo_load.in "$W"/materials_stiff.inc "$OUT/prep/oedo.restart" --
       -in oedo_load.in -var coupled 1 -var q 2e6 -var perm 8e-14 -var nrun 27500 -var Kf 2.2e9 -var n0 0.39
       -var ndump 250 -var ki 0.003)
run stiff_drained "$W"/oedo_load.in "$W"/materials_stiff.inc "$OUT/prep/oedo.restart" -- \
  -in oedo_load.in -var coupled 0 -var q 2e6 -var nrun 4000
run stiff_explicit_e5 "${STIFF[@]}" -var every 5
run stiff_implicit_e5_tol1e-10 "${STIFF[@]}" -var every 5 -var ppextra "diffusion implicit"
run stiff_implicit_e1_tol1e-10 "${STIFF[@]}" -var every 1 -var ppextra "diffusion implicit"

/usr/bin/python3 "$HERE/report.py" "$OUT" "$HERE"
