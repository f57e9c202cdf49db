#!/usr/bin/env bash
# 1D pore-pressure diffusion through a fixed pack against the erfc solution
# (a few seconds). Usage: examples/diffusion/run.sh [path/to/liggghts-poresp] [ranks]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=${1:-$here/../../build/liggghts-poresp}
np=${2:-1}
out=$here/out
rm -rf "$out" && mkdir -p "$out"
cp "$here"/{diffusion.in,pack_lattice.inc} "$out/"
mpi=""
[ "$np" -gt 1 ] && mpi="mpirun --allow-run-as-root --oversubscribe -np $np"
(cd "$out" && $mpi "$exe" -in diffusion.in -log log.lammps -screen screen.txt)
/usr/bin/python3 "$here/plot.py" "$out" "$here/../../unittest"
echo "VTK dumps for ParaView: $out/diffusion_*.vtu"
