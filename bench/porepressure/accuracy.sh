#!/bin/bash
# Speed against accuracy of fix sp/porepressure on the Terzaghi column (examples/terzaghi):
# the same consolidation with smoothing length h/d in HODS and coupling interval 'every'
# in EVERYS and geometry_tol in GTOLS (default 0: new geometry every update); for each, the errors against the analytic answer (max layer-mean pressure
# error / p0 and settlement error / final settlement at T = 0.05, 0.2, 0.5) and the cost
# (loop time per step / that of the same pack without the fix). Writes
# bench/porepressure/ACCURACY.md (table) and bench/porepressure/accuracy_vs_cost.png (chart).
# Usage: bench/porepressure/accuracy.sh   (env: HODS, EVERYS, GTOLS, NZ (50), LIGGGHTS, OUT,
#        TABLE and CHART: where the table and chart go)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
EX=$REPO/examples/terzaghi
OUT_GIVEN=${OUT:+OUT=$OUT }  # for the rerun line: only when not the default
OUT=${OUT:-$REPO/bench/out/accuracy}
HODS=${HODS:-"0.8 1.0 1.2 1.6"}
EVERYS=${EVERYS:-"5 20"}
GTOLS=${GTOLS:-"0"}
NZ=${NZ:-50}
TABLE=${TABLE:-$HERE/ACCURACY.md}
CHART=${CHART:-$HERE/accuracy_vs_cost.png}
perm=$(/usr/bin/python3 -c "print(3e-12 * ($NZ / 25.0) ** 2)")  # same T per step at any height
mkdir -p "$OUT"
# the preloaded column and its drained modulus, once (cached)
if [ ! -f "$OUT/drained/log.lammps" ]; then
  mkdir -p "$OUT"/{prep,drained}
  cp "$EX"/{prep.in,load.in,materials.inc} "$OUT/prep/"
  (cd "$OUT/prep" && "$BIN" -in prep.in -var nz "$NZ" -log log.lammps -screen screen.txt)
  cp "$EX"/{load.in,materials.inc} "$OUT/prep/oedo.restart" "$OUT/drained/"
  (cd "$OUT/drained" && "$BIN" -in load.in -var coupled 0 -var nrun 12000 -log log.lammps -screen screen.txt)
fi
runs=()
for gt in $GTOLS; do
for ev in $EVERYS; do
  for hod in $HODS; do
    d=$OUT/h${hod}_e${ev}_g${gt}
    rm -rf "$d" && mkdir -p "$d"
    cp "$EX"/{load.in,materials.inc} "$OUT/prep/oedo.restart" "$d/"
    echo "h/d = $hod, every $ev, geometry_tol $gt"
    (cd "$d" && "$BIN" -in load.in -var coupled 1 -var nrun 32000 -var perm "$perm" -var hod "$hod" \
        -var every "$ev" -var gtol "$gt" -log log.lammps -screen screen.txt) || echo "  run failed (see $d/screen.txt)"
    runs+=("$d")
  done
done
done
/usr/bin/python3 "$HERE/accuracy_report.py" "$OUT/drained" "$TABLE" "$CHART" \
  "NZ=$NZ HODS=\"$HODS\" EVERYS=\"$EVERYS\" GTOLS=\"$GTOLS\" ${OUT_GIVEN}bench/porepressure/accuracy.sh" "${runs[@]}"
