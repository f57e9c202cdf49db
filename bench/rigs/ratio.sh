#!/bin/bash
# What moves UCS/BTS of the bonded random packing: UCS (examples/ucs) and BTS (examples/brazilian)
# on the standard specimens (examples/specimen/standard.sh) for the deck defaults (Eb 20 GPa,
# kratio 2.5, sigma_t 20 MPa, coh 40 MPa, phi 30, lambda 1, bond range btol 0.05, Hertz contacts
# E 50 GPa, mu 0.5, mcf 1) and one change at a time (the mcf rows: the moment contribution
# factor, then the cohesion and the bond range raised beside it; emax 6% lets the strong sets
# reach their post-peak drop), serially at the default strain rate; ratio.py writes RATIO.md.
# Usage: bench/rigs/ratio.sh   (OUT=bench/out/rigs_ratio; about 50 min)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
source "$HERE/../bench_env.sh"
OUT=${OUT:-$REPO/bench/out/rigs_ratio}
LIGGGHTS=$BIN "$REPO/examples/specimen/standard.sh" "$OUT/spec"
# name | deck variables
VARIANTS=(
  "base|"
  "coh_5sigt|-var coh 1e8"
  "btol_0.3|-var btol 0.3"
  "btol_0.6|-var btol 0.6"
  "lambda_0.5|-var lambda 0.5 -var Eb 8e10"
  "mu_1.0|-var mu 1.0"
  "mu_1.0_mur_0.5|-var mu 1.0 -var mu_r 0.5"
  "Ec_1e12|-var Ec 1e12"
  "mcf_0.5|-var mcf 0.5"
  "mcf_0|-var mcf 0"
  "mcf_0_coh_5sigt|-var mcf 0 -var coh 1e8 -var emax 0.06"
  "mcf_0_coh_20sigt|-var mcf 0 -var coh 4e8 -var emax 0.06"
  "mcf_0_coh_20sigt_btol_0.3|-var mcf 0 -var coh 4e8 -var btol 0.3 -var emax 0.06"
)
for v in "${VARIANTS[@]}"; do
  name=${v%%|*}; vars=${v#*|}
  for rig in ucs bts; do
    d="$OUT/${name}_$rig"
    [ -f "$d/done" ] && continue
    rm -rf "$d"; mkdir -p "$d"
    if [ $rig = ucs ]; then deck=$REPO/examples/ucs/ucs.in; sp=prism; else deck=$REPO/examples/brazilian/brazilian.in; sp=disc; fi
    # shellcheck disable=SC2086
    (cd "$d" && "$BIN" -in "$deck" -var data "$OUT/spec/$sp.data" -var spec "$OUT/spec/${sp}_spec.in" $vars \
        -log log.lammps -screen screen.txt >/dev/null 2>&1) || { echo "run $d failed"; grep -h ERROR "$d/screen.txt"; exit 1; }
    touch "$d/done"
    echo "$name $rig: $(grep '^rig: peak' "$d/log.lammps")"
  done
done
/usr/bin/python3 "$HERE/ratio.py" "$OUT" "$HERE/RATIO.md" "${VARIANTS[@]}"
