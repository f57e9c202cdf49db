#!/usr/bin/env bash
# What the limit modes of fix sp/porepressure save, side by side with mode coupled in one
# run, on three scenes in the hard regime (water, K_f 2.2e9):
#   terzaghi   the oedometer column of examples/terzaghi (coarse, ~1600 spheres) with water:
#              it drains in t_d ~ 5 us, coupled sub-cycles thousands of times per update
#   drained    the triaxial rig (examples/triaxial, drained.inc, k 1e-12, all six platens
#              drained) at sigma3 10 MPa, p0 5 MPa, to its post-peak drop
#   undrained  the same rig with rate.inc (jacketed, k 1e-19) to q ~ 3 MPa
# For each: wall time (/usr/bin/time), fix share, and the difference of the scene's result
# (settlement, peak q, q and mean p at the end) from coupled. Writes RESULTS.md.
# Usage: bench/modes/run.sh   (about 3 minutes on one core)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=$REPO/bench/out/modes
rm -rf "$OUT" && mkdir -p "$OUT"
EX=$REPO/examples
run() {  # dir, then the command's arguments
  local d=$OUT/$1; shift
  mkdir -p "$d" && cd "$d"
  /usr/bin/time -f %e -o time.txt "$BIN" "$@" -log log.lammps -screen none
}
# the coarse Terzaghi pack, and the rig prism (examples/specimen, as ctest makes it)
mkdir -p "$OUT/tz" && cp "$EX"/terzaghi/{prep.in,load.in,materials.inc} "$OUT/tz/"
(cd "$OUT/tz" && "$BIN" -in prep.in -var nz 25 -log log.prep -screen none)
for m in coupled drained; do
  mkdir -p "$OUT/terzaghi_$m" && cp "$OUT"/tz/{load.in,materials.inc,oedo.restart} "$OUT/terzaghi_$m/"
  run terzaghi_$m -in load.in -var Kf 2.2e9 -var mode $m -var nrun 1000
done
LIGGGHTS=$BIN /usr/bin/python3 "$EX/specimen/make_specimen.py" "$OUT/prism/prism.data" \
  --packing random --shape prism --width 0.005 --height 0.01 --rmax 0.0005 --seed 3 > "$OUT/prism.log"
RIG="-in $EX/triaxial/triaxial.in -var data $OUT/prism/prism.data -var spec $OUT/prism/prism_spec.in -var sig3 1e7 -var p0 5e6"
for m in coupled drained; do run drained_$m $RIG -var fluid "$EX/triaxial/drained.inc" -var mode $m; done
for m in coupled undrained; do
  run undrained_$m $RIG -var fluid "$EX/triaxial/rate.inc" -var perm 1e-19 -var nsteps 30000 -var mode $m
done
/usr/bin/python3 "$HERE/report.py" "$OUT" "$HERE/RESULTS.md"
