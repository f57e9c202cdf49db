#!/bin/bash
# The fix's own cost per pressure update, without a host (core_update.cpp), for one or
# more source trees side by side: each tree's core is compiled with the project's flags
# (CMakeLists.txt: -O3 -fno-math-errno, never -ffast-math), and the builds run one after
# the other ROUNDS times, so that each sees the same machine, pinned to one core
# (taskset: unpinned, one build's figures spread by 30% from process to process here).
# Usage: bench/porepressure/core_update.sh [h_over_d=1.0] [reps=60] [Kf=2e3]
# Env: SRCS (source trees to compare, separated by spaces; default this checkout),
#      ROUNDS (default 3), CPU (the core to pin to, default 1), OUT. Needs the bench pack (bench/porepressure/run.sh builds it).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=${OUT:-$REPO/bench/out/porepressure}
PACK=$OUT/pack/pack.xyzr
SRCS=${SRCS:-$REPO}
ROUNDS=${ROUNDS:-3}
[ -f "$PACK" ] || { echo "no $PACK: run bench/porepressure/run.sh first (it builds the pack)"; exit 1; }
mkdir -p "$OUT"
k=0
for s in $SRCS; do
  g++ -std=c++11 -O3 -DNDEBUG -fno-math-errno -I"$s/src/PORE_SP" "$HERE/core_update.cpp" "$s"/src/PORE_SP/sp_*.cpp \
      -Wno-psabi -o "$OUT/core_update.$k"
  k=$((k + 1))
done
for r in $(seq 1 "$ROUNDS"); do
  k=0
  for s in $SRCS; do
    echo "== $s, round $r: $(taskset -c "${CPU:-1}" "$OUT/core_update.$k" "$PACK" "${1:-1.0}" "${2:-60}" "${3:-2e3}")"
    k=$((k + 1))
  done
done
