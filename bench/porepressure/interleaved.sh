#!/bin/bash
# Whole-run cost of fix sp/porepressure against the plain deck, measured in ONE process:
# blocks of N steps alternate plain / fix / plain / ... (interleaved.in), and each fix
# block is divided by the mean of the two plain blocks around it. Two blocks a few
# seconds apart in the same process see the same machine far more nearly than two
# processes do (run.sh: the plain deck alone ranged over 1.7x within one bench run), and
# the ratio includes whatever the fix costs LIGGGHTS' own steps, which the fix's in-run
# share does not.
# Usage: bench/porepressure/interleaved.sh   (VARIANTS "10gw 10w", N=1000, R=8, 1 rank)
# Env: VARIANTS (10 = every 10, 1 = every 1; suffix g = geometry_tol GTOL, w = the weak
#      fluid KF_WEAK so the DEM does the plain deck's contact work; 0 = the control, the
#      same alternation with no fix at all, whose ratio should be 1), N, R, NP (ranks),
#      GTOL, KF, KF_WEAK, N0, PERM, HOD, OUT, RESULTS (default INTERLEAVED.md here),
#      LEAD=1 for one uncounted fix block before the first plain one (the process's
#      first run then has the fix, as in bench.in, where LIGGGHTS allocates its lists).
# On more than one rank the plain blocks after the first run with the ghost cutoff the
# fix raised (it stays raised after unfix), so there the plain figure is not quite the
# plain deck's; on 1 rank with fixed walls there are no ghosts.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=${OUT:-$REPO/bench/out/porepressure}
N=${N:-1000}; R=${R:-8}; NP=${NP:-1}; LEAD=${LEAD:-0}
VARIANTS=${VARIANTS:-"10gw 10w"}
N0=${N0:-0.4}; PERM=${PERM:-1e-17}; KF=${KF:-2e3}; HOD=${HOD:-1.0}; KF_WEAK=${KF_WEAK:-1e-6}
GTOL=${GTOL:-0.05}
RESULTS=${RESULTS:-$HERE/INTERLEAVED.md}
[ -f "$OUT/pack/pack.restart" ] || { echo "no pack: run bench/porepressure/run.sh once (it builds the pack)"; exit 1; }
mkdir -p "$OUT/interleaved"
logs=()
for v in $VARIANTS; do
  ev=${v%%[a-z]*} kf=$KF gtol=0
  case $v in *w*) kf=$KF_WEAK ;; esac
  case $v in *g*) gtol=$GTOL ;; esac
  log=$OUT/interleaved/log.np${NP}_$v
  if [ "$ev" -eq 0 ]; then
    echo "variant $v: the control (no fix), $R blocks of $N steps between plain ones on $NP rank(s)"
  else
    echo "variant $v: every $ev Kf $kf geometry_tol $gtol, $R fix blocks of $N steps on $NP rank(s)"
  fi
  (cd "$OUT/interleaved" && $MPIRUN -np "$NP" stdbuf -oL "$BIN" -var out "$OUT/pack" -var dir "$HERE" \
      -var N "$N" -var R "$R" -var every "$ev" -var n0 "$N0" -var perm "$PERM" -var Kf "$kf" \
      -var hod "$HOD" -var gtol "$gtol" -var lead "$LEAD" -in "$HERE/interleaved.in" -log "$log" > "$log.screen" 2>&1) || {
    echo "variant $v failed:"; grep -h ERROR "$log.screen" || true; exit 1; }
  logs+=("$v=$log")
done
leadtxt=""; [ "$LEAD" = 1 ] && leadtxt=" LEAD=1"
python3 "$HERE/interleaved.py" "$RESULTS" \
  "VARIANTS=\"$VARIANTS\" N=$N R=$R NP=$NP$leadtxt bench/porepressure/interleaved.sh" \
  "n0 $N0 permeability $PERM Kf $KF (weak: $KF_WEAK) h_over_d $HOD [geometry_tol $GTOL]" "${logs[@]}"
echo "wrote $RESULTS"
