#!/bin/bash
# What geometry_tol costs in accuracy on the bench pack in motion (20,000 spheres slumping
# in a box, pack.in's state before it settles: pack_moving.restart; every 10, Kf 2e3),
# unlike the quasi-static test cases: the fields at
# the end of N steps (pressure, volumetric strain rate, fluid force) with each tolerance
# in GTOLS against the run with a new geometry at every update, and the fix's share of
# the run time. A 2-rank run with a new geometry every update gives the floor: how far
# round-off alone (other summation order) moves the fields in N steps.
# Usage: bench/porepressure/frozen_accuracy.sh   (env: N (1000), GTOLS ("0.02 0.05 0.1"), OUT)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=${OUT:-$REPO/bench/out/frozen_accuracy}
N=${N:-1000}
GTOLS=${GTOLS:-"0.02 0.05 0.1"}
PACK=$REPO/bench/out/porepressure/pack
# the pack in motion, once (cached): pack.in stopped before it settles the pack
if [ ! -f "$PACK/pack_moving.restart" ]; then
  mkdir -p "$PACK"
  (cd "$PACK" && $MPIRUN -np 2 "$BIN" -var NX 25 -var NZ 32 -var out . -var dir "$HERE" -var moving 1 \
      -in "$HERE/pack.in" -log log.pack_moving > screen.pack_moving 2>&1) || { echo "building the pack failed"; exit 1; }
fi
mkdir -p "$OUT"
one() {  # name np gtol
  mkdir -p "$OUT/$1"
  (cd "$OUT/$1" && rm -f fields.*.txt && $MPIRUN -np "$2" "$BIN" -var out "$PACK" -var dir "$HERE" -var N "$N" \
      -var restart pack_moving.restart -var every 10 -var n0 0.4 -var perm 1e-17 -var Kf 2e3 -var hod 1.0 -var gtol "$3" -var fields 1 \
      -in "$HERE/bench.in" -log log.lammps > screen.txt 2>&1) || { echo "run $1 failed"; exit 1; }
}
one g0 1 0
one floor 2 0
cases=(floor)
for g in $GTOLS; do one "g$g" 1 "$g"; cases+=("g$g"); done
/usr/bin/python3 "$HERE/frozen_accuracy.py" "$OUT" "$N" "${cases[@]}"
