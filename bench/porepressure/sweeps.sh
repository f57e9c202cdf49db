#!/bin/bash
# Per-sweep timing of fix sp/porepressure's pair sweeps on the bench pack (sweeps.cpp):
# minimum over repetitions, so that the noise of a shared machine drops out.
# Usage: bench/porepressure/sweeps.sh [h_over_d=1.0] [reps=20]
# Env OPTS: flag sets to compare side by side, separated by ';' (default "-O2;-O3": the
# project builds with -O3, CMakeLists.txt; never -ffast-math), e.g.
# OPTS="-O3;-O2 -march=x86-64-v3"; each set runs ROUNDS times (default 2), alternately.
# Needs the bench pack (bench/porepressure/run.sh builds it once).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=${OUT:-$REPO/bench/out/porepressure}
PACK=$OUT/pack/pack.xyzr
OPTS=${OPTS:-"-O2;-O3"}
ROUNDS=${ROUNDS:-2}
[ -f "$PACK" ] || { echo "no $PACK: run bench/porepressure/run.sh first (it builds the pack)"; exit 1; }
mkdir -p "$OUT"
IFS=';' read -r -a SETS <<< "$OPTS"
for k in "${!SETS[@]}"; do
  # shellcheck disable=SC2086  # a flag set is several words on purpose
  g++ -std=c++11 ${SETS[$k]} -DNDEBUG -I"$REPO/src/PORE_SP" "$HERE/sweeps.cpp" -o "$OUT/sweeps.$k"
done
for r in $(seq 1 "$ROUNDS"); do
  for k in "${!SETS[@]}"; do
    echo "== ${SETS[$k]}, round $r"
    "$OUT/sweeps.$k" "$PACK" "${1:-1.0}" "${2:-20}" 1
  done
done
