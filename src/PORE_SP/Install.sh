#!/bin/sh
# Install/uninstall the PORE_SP package in a LIGGGHTS source tree, LAMMPS-style:
#   cp -r PORE_SP /path/to/LIGGGHTS-PUBLIC/src/ && cd /path/to/LIGGGHTS-PUBLIC/src
#   (cd PORE_SP && sh Install.sh 1)      # copies the sources into src/
#   make auto                            # or your usual LIGGGHTS make target
# `sh Install.sh 0` removes them again. LIGGGHTS' Make scripts collect the
# FixStyle/PairStyle headers of src/ into its style_*.h files, so nothing else is needed.
# The host-independent headers (sp_*.h, bond_gran_*.h) are copied too.
mode=${1:-1}
for f in *.cpp *.h; do
  [ -e "$f" ] || continue
  if [ "$mode" = 1 ]; then
    cp -p "$f" ..
  elif [ "$mode" = 0 ]; then
    rm -f "../$f"
  fi
done
if [ "$mode" = 1 ]; then echo "PORE_SP installed into $(cd .. && pwd)"; fi
if [ "$mode" = 0 ]; then echo "PORE_SP removed from $(cd .. && pwd)"; fi
