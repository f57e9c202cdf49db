#!/usr/bin/env bash
# Virtual-work check of the discrete coupling (no host): on a 1,500-grain dense random pack
# with a linear pore-pressure field (plus grain-scale noise of 0, 0.1 and 1 MPa), the work
# of the fluid forces over a small displacement, sum F.dx, against the pressure's work on
# the volume change the strain measure reads, sum Omega^ p d(eps). An energy-consistent
# (adjoint) force and strain make them equal to first order; the difference is printed
# over the sum of the magnitudes of the terms. Usage: bench/virtual_work/run.sh
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
OUT=$REPO/bench/out/virtual_work
mkdir -p "$OUT"
g++ -O2 -std=c++17 -I"$REPO/src/PORE_SP" -I"$REPO/unittest/porepressure" "$HERE/virtual_work.cpp" \
    "$REPO/src/PORE_SP/sp_update.cpp" -o "$OUT/virtual_work"
{ echo "# bench/virtual_work/run.sh, $(date +%F), $(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2)"; "$OUT/virtual_work"; } | tee "$HERE/RESULTS.txt"
