#!/bin/bash
# Where the whole run's extra cost next to fix sp/porepressure comes from: the DEM's own
# steps, timed one by one by their position after an update step (RESULTS.md notes).
# Builds a copy of the package with step_probe.patch (a probe in post_force, never part
# of the package) in $OUT/build, then runs the bench deck (every 10, geometry_tol 0.05,
# weak fluid) RUNS times for N steps. At the update steps the probe cycles through:
#   update  - the fix's update;
#   nothing - no work (the reference);
#   read    - a pass that only reads what a frozen update reads;
#   burn    - an arithmetic loop touching no memory, as long as the last update.
# Printed: per thing, the mean DEM step (ms) at positions 1..10 after the update step,
# and the sum over the interval minus that of "nothing".
# Usage: bench/porepressure/step_probe.sh   (env: N (3000), RUNS (3), OUT)
# Needs the bench pack (bench/porepressure/run.sh builds it once). The patch is against
# src/PORE_SP/fix_sp_porepressure.cpp as committed with it: after a change of that file
# patch stops with an error, and the patch needs remaking.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=${OUT:-$REPO/bench/out/step_probe}
N=${N:-3000}
RUNS=${RUNS:-3}
PACK=$REPO/bench/out/porepressure/pack
[ -f "$PACK/pack.restart" ] || { echo "no bench pack: run bench/porepressure/run.sh first"; exit 1; }
rm -rf "$OUT/src" && mkdir -p "$OUT/src" "$OUT/runs"
cp -r "$REPO/CMakeLists.txt" "$REPO/src" "$OUT/src/"
(cd "$OUT/src" && patch -s -p1 < "$HERE/step_probe.patch")
cmake -S "$OUT/src" -B "$OUT/build" -DCMAKE_BUILD_TYPE=Release -DPORESP_TESTS=OFF > "$OUT/cmake.log"
cmake --build "$OUT/build" -j2 > "$OUT/build.log"
for r in $(seq 1 "$RUNS"); do
  (cd "$OUT/runs" && "$OUT/build/liggghts-poresp" -var out "$PACK" -var dir "$HERE" -var N "$N" -var every 10 \
      -var n0 0.4 -var perm 1e-17 -var Kf 1e-6 -var hod 1.0 -var gtol 0.05 \
      -in "$HERE/bench.in" -log "log.$r" > "screen.$r" 2>&1) || { echo "run $r failed"; exit 1; }
  echo "== run $r"
  awk 'BEGIN { split("update nothing read burn", name, " ") }
       /^PROBE/ { v = $2 + 1; s[v] = 0; line[v] = sprintf("%-8s", name[v]);
                  for (k = 3; k <= 12; ++k) { s[v] += $k; line[v] = line[v] sprintf(" %6.3f", $k) } }
       END { print "position after the update step:  1      2      3      4      5      6      7      8      9     10   sum-nothing [ms]";
             for (v = 1; v <= 4; ++v) printf "%s   %+6.3f\n", line[v], s[v] - s[2] }' "$OUT/runs/screen.$r"
done
