#!/usr/bin/env bash
# The main job: install what is missing, build, and run the saturated-rock headline:
# the strength of a water-saturated, dilatant bonded rock against strain rate, from the
# drained limit to the cavitation cap (examples/triaxial/rate_demo.sh, ~5 min on 2 cores).
# Result: examples/triaxial/out_rate/rate_series.png (and .md, the table).
# `scripts/demo.sh terzaghi`: the Terzaghi consolidation check instead (DEM oedometer +
# fix sp/porepressure against the analytic solution): examples/terzaghi/out/terzaghi.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
if [ "${1:-}" = "terzaghi" ]; then
  bash examples/terzaghi/run.sh "$PWD/build/liggghts-poresp"
  echo "result: $PWD/examples/terzaghi/out/terzaghi.png"
else
  bash examples/triaxial/rate_demo.sh "$PWD/build/liggghts-poresp" "$PWD/examples/triaxial/out_rate"
  echo "result: $PWD/examples/triaxial/out_rate/rate_series.png"
fi
