#!/usr/bin/env bash
# Terzaghi consolidation of a DEM oedometer pack with fix sp/porepressure:
# prepare the pack, measure its drained oedometric modulus M, run the coupled
# consolidation, plot against the analytic solution -> out/terzaghi.png
# (about 2 minutes on one core). Usage: examples/terzaghi/run.sh [path/to/liggghts-poresp]
# Env NZ: lattice layers of the column, 50 (default, ~3200 spheres, H/d about 37: the
# test pp_terzaghi_fine) or 25 (~1600 spheres, the coarse test pp_terzaghi, 2x faster).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../build/liggghts-poresp}
out=$here/out
nz=${NZ:-50}
perm=$(/usr/bin/python3 -c "print(3e-12 * ($nz / 25.0) ** 2)")  # same T per step at any height
rm -rf "$out" && mkdir -p "$out"/{prep,drained,coupled}
cp "$here"/{prep.in,load.in,materials.inc} "$out/prep/"
(cd "$out/prep" && "$exe" -in prep.in -var nz "$nz" -log log.lammps -screen screen.txt)
for c in drained coupled; do
  cp "$here"/{load.in,materials.inc} "$out/prep/oedo.restart" "$out/$c/"
done
(cd "$out/drained" && "$exe" -in load.in -var coupled 0 -var nrun 12000 -log log.lammps -screen screen.txt)
(cd "$out/coupled" && "$exe" -in load.in -var coupled 1 -var nrun 32000 -var perm "$perm" -log log.lammps -screen screen.txt)
/usr/bin/python3 "$here/plot.py" "$out" "$here/../../unittest"
echo "VTK dumps for ParaView: $out/coupled/terzaghi_*.vtu"
