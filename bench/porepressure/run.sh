#!/bin/bash
# Benchmark of fix sp/porepressure: particle-steps/s of a ~20,000-sphere confined
# pack, plain vs fix every 1 vs fix every 10, interleaved rounds, median, on 1 rank
# (and 2 ranks). Usage (from anywhere):
#   bench/porepressure/run.sh            # N=1000 steps, 3 rounds, ranks "1 2"
#   N=2000 ROUNDS=5 NPS="1" bench/porepressure/run.sh
# Env: LIGGGHTS (binary; default build/liggghts-poresp, built if missing), N, ROUNDS,
#      NPS, OUT (default bench/out/porepressure), fix parameters N0 PERM KF HOD, and
#      KF_WEAK for the variants *w: every 10 with a fluid so compliant (default
#      1e-6 Pa) that the skeleton does not feel it, so the DEM does the same contact
#      work as the plain deck and the difference is the fix's own computation (with
#      KF the fluid stiffens the settling pack and LIGGGHTS' pair time itself rises:
#      see the pair column of the table); GTOL (default 0.05) for the variants *g:
#      every 10 with geometry_tol GTOL (frozen geometry between refreshes); VARIANTS
#      (e.g. "0 10gw") to run only those, for many short paired rounds; RESULTS (default
#      bench/porepressure/RESULTS.md) for where the table goes.
# Writes $OUT/raw.csv and bench/porepressure/RESULTS.md (figures part regenerated;
# the hand-written notes after the marker line are kept).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=${OUT:-$REPO/bench/out/porepressure}
N=${N:-1000}
ROUNDS=${ROUNDS:-3}
NPS=${NPS:-"1 2"}
N0=${N0:-0.4}; PERM=${PERM:-1e-17}; KF=${KF:-2e3}; HOD=${HOD:-1.0}; KF_WEAK=${KF_WEAK:-1e-6}
GTOL=${GTOL:-0.05}
mkdir -p "$OUT/runs"

# --- the pack, once (cached) ---------------------------------------------------
if [ ! -f "$OUT/pack/pack.restart" ]; then
  mkdir -p "$OUT/pack"
  echo "building the pack (once, ~2 min) in $OUT/pack"
  (cd "$OUT/pack" && $MPIRUN -np 2 stdbuf -oL "$BIN" -var NX 25 -var NZ 32 -var out . \
      -var dir "$HERE" -in "$HERE/pack.in" -log log.pack > screen.pack 2>&1) || {
    grep -h ERROR "$OUT/pack/screen.pack" "$OUT/pack/log.pack" || true; exit 1; }
  grep -h "^PACK" "$OUT/pack/log.pack"
fi

# positions for the neighbour count in RESULTS.md (run 0, no fix)
if [ ! -f "$OUT/pack/pack.xyzr" ]; then
  (cd "$OUT/runs" && stdbuf -oL "$BIN" -var out "$OUT/pack" -var dir "$HERE" -var N 0 -var every 0 \
      -var n0 0 -var perm 0 -var Kf 0 -var hod 0 -in "$HERE/bench.in" -log log.dump > screen.dump 2>&1)
fi

# --- timing runs -----------------------------------------------------------------
RAW=$OUT/raw.csv
echo "np,round,mode,every,steps,atoms,loop_s,pair_s,fix_s,run_s,cpu_user_s,cpu_sys_s,neigh_builds,nsub,load1,Kf,gtol,refreshes" > "$RAW"
run_one() {  # np round variant: 0 = plain, 1, 10; suffix g = with GTOL, w = with KF_WEAK
  local np=$1 r=$2 ev=${3%%[a-z]*} tag="np$1_r$2_ev$3" kf=$KF gtol=0
  local mode=plain; [ "$ev" -gt 0 ] && mode=fix$3
  case $3 in *w*) kf=$KF_WEAK ;; esac
  case $3 in *g*) gtol=$GTOL ;; esac
  local load1; load1=$(cut -d' ' -f1 /proc/loadavg)
  (cd "$OUT/runs" && /usr/bin/time -f "%U %S" -o "time.$tag" $MPIRUN -np "$np" stdbuf -oL "$BIN" \
      -var out "$OUT/pack" -var dir "$HERE" -var N "$N" -var every "$ev" \
      -var n0 "$N0" -var perm "$PERM" -var Kf "$kf" -var hod "$HOD" -var gtol "$gtol" \
      -in "$HERE/bench.in" -log "log.$tag" > "screen.$tag" 2>&1) || {
    echo "run $tag failed:"; grep -h ERROR "$OUT/runs/screen.$tag" || true; exit 1; }
  local log=$OUT/runs/log.$tag
  local loop pair atoms builds nsub
  loop=$(awk '/^Loop time of/{print $4}' "$log" | tail -1)
  pair=$(awk '/^Pair  time/{print $5}' "$log" | tail -1)
  # the fix's own timing of this run (post_run line): seconds in the fix, run seconds
  local fixs=NA runs=NA
  if [ "$ev" -gt 0 ]; then
    fixs=$(awk '/pressure updates, .* s in the fix of/{for(i=1;i<=NF;i++) if($i=="in"&&$(i+1)=="the"&&$(i+2)=="fix") print $(i-2)}' "$log" | tail -1)
    runs=$(awk '/pressure updates, .* s in the fix of/{for(i=1;i<=NF;i++) if($i=="of"&&$(i+2)=="s"&&$(i+3)=="run") print $(i+1)}' "$log" | tail -1)
  fi
  atoms=$(awk '/^Loop time of/{print $12}' "$log" | tail -1)
  builds=$(awk -F'= ' '/^Neighbor list builds/{print $2}' "$log" | tail -1)
  nsub=NA
  # f_pp[7] (sub-cycles of the last update) is the 9th thermo column
  [ "$ev" -gt 0 ] && nsub=$(awk '/^Loop time/{exit} f&&NF==10{v=$9} /^ *Step/{f=1} END{print v}' "$log")
  read -r cu cs < "$OUT/runs/time.$tag"
  [ "$ev" -eq 0 ] && kf=NA
  # the fix's refresh line (geometry_tol > 0): refreshing updates of the run
  local refr=NA
  [ "$gtol" != 0 ] && refr=$(awk '/geometry refreshed at/{print $6}' "$log" | tail -1)
  echo "$np,$r,$mode,$ev,$N,$atoms,$loop,$pair,$fixs,$runs,$cu,$cs,$builds,$nsub,$load1,$kf,$gtol,$refr" >> "$RAW"
  printf "np=%s round=%s %-6s loop %8.3f s  (%s atoms, load %s)\n" "$np" "$r" "$mode" "$loop" "$atoms" "$load1"
}
for np in $NPS; do
  for r in $(seq 1 "$ROUNDS"); do
    # rotate the order each round so no variant always runs first or last
    case $(( (r - 1) % 3 )) in
      0) order="0 1 10 10w 10g 10gw" ;; 1) order="10gw 1 10w 10 0 10g" ;; 2) order="10g 10w 10gw 10 0 1" ;;
    esac
    # VARIANTS (e.g. "0 10gw"): only those, forward in odd rounds and backward in even ones
    if [ -n "${VARIANTS:-}" ]; then
      order=$VARIANTS
      [ $(( r % 2 )) -eq 0 ] && order=$(echo "$VARIANTS" | tr ' ' '\n' | tac | tr '\n' ' ')
    fi
    for ev in $order; do run_one "$np" "$r" "$ev"; done
  done
done

# --- table -----------------------------------------------------------------------
RESULTS=${RESULTS:-$HERE/RESULTS.md}
python3 "$HERE/report.py" "$RAW" "$RESULTS" \
  "${VARIANTS:+VARIANTS=\"$VARIANTS\" }N=$N ROUNDS=$ROUNDS NPS=\"$NPS\" bench/porepressure/run.sh" \
  "n0 $N0 permeability $PERM Kf $KF (weak: $KF_WEAK) h_over_d $HOD [geometry_tol $GTOL]" "$OUT/runs"
echo "wrote $RESULTS"
