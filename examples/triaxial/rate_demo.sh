#!/bin/bash
# The main job (scripts/demo.sh): strength of a saturated, dilatant bonded rock against
# strain rate, from the drained limit to the cavitation cap, in about 5 minutes on 2 cores.
# Makes the random rig prism (~460 grains, examples/specimen/make_specimen.py), then runs
# rate_series.py with three rates by time scaling (erate 4 with k 2e-13, 2e-14, 2e-15:
# the Pi of k 1e-13, 1e-14, 1e-15 at erate 2, the first three decades of the full series
# on doc/validation_porepressure.md) and the two dry references.
# Result: <out>/rate_series.png and <out>/rate_series.md.
# Usage: examples/triaxial/rate_demo.sh [liggghts-poresp] [out]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
REPO=$(cd "$HERE/../.." && pwd)
EXE=${1:-$REPO/build/liggghts-poresp}
OUT=${2:-$HERE/out_rate}
mkdir -p "$OUT/specimen"
if [ ! -f "$OUT/specimen/prism.data" ]; then
  LIGGGHTS=$EXE /usr/bin/python3 "$REPO/examples/specimen/make_specimen.py" "$OUT/specimen/prism.data" \
      --packing random --shape prism --width 0.005 --height 0.01 --rmax 0.0005 --seed 3 > "$OUT/specimen/make.log"
fi
/usr/bin/python3 "$HERE/rate_series.py" --exe "$EXE" --spec "$OUT/specimen" --out "$OUT" \
    --erate 4 --perms 2e-13,2e-14,2e-15 --jobs 2
