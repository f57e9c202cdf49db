#!/usr/bin/env bash
# The main job: install what is missing, build, and run the Terzaghi consolidation
# example (DEM oedometer + fix sp/porepressure against the analytic solution).
# Result: examples/terzaghi/out/terzaghi.png (and VTK dumps for ParaView).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
bash examples/terzaghi/run.sh "$PWD/build/liggghts-poresp"
echo "result: $PWD/examples/terzaghi/out/terzaghi.png"
