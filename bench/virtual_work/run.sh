#!/usr/bin/env bash
# Energy consistency of the discrete coupling (no host), for the two force forms of fix
# sp/porepressure (keyword force gradient | adjoint):
# 1. virtual_work: on a 1,500-grain dense random pack with a linear pore-pressure field
#    (plus grain-scale noise of 0, 0.1 and 1 MPa), the work of the fluid forces over a
#    small displacement, sum F.dx, against the pressure's work on the volume change the
#    strain measure reads, sum Omega^ p d(eps); the difference over the sum of magnitudes.
# 2. stiffness: the undrained coupling stiffness K = dF/dx of a free 250-grain pack at
#    p = 5 MPa and p = 0 (finite differences), its asymmetry and its growing modes.
# Usage: bench/virtual_work/run.sh   (about 2 minutes)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
OUT=$REPO/bench/out/virtual_work
mkdir -p "$OUT"
for prog in virtual_work stiffness; do
  g++ -O2 -std=c++17 -I"$REPO/src/PORE_SP" -I"$REPO/unittest/porepressure" "$HERE/$prog.cpp" \
      "$REPO/src/PORE_SP/sp_update.cpp" -o "$OUT/$prog"
done
{
  echo "# bench/virtual_work/run.sh, $(date +%F), $(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2)"
  for force in gradient adjoint; do "$OUT/virtual_work" "$force"; done
  for force in gradient adjoint; do
    for p0 in 5e6 0; do
      "$OUT/stiffness" "$force" "$p0" "$OUT/K.bin"
      /usr/bin/python3 "$HERE/stiffness.py" "$OUT/K.bin" "$force, p = $p0"
    done
  done
} | tee "$HERE/RESULTS.txt"
