#!/bin/sh
# Puts PORE_SP into a LAMMPS source tree as a package, src/PORE_SP:
#   sh src/PORE_SP/lammps/install-into-lammps.sh /path/to/lammps
# then either (CMake)  cmake -S /path/to/lammps/cmake -B build -D PKG_PORE_SP=ON -D PKG_GRANULAR=ON
#        or   (make)   cd /path/to/lammps/src && make yes-granular yes-pore_sp && make mpi
#
# What goes in: the LAMMPS adapters (this folder: fix_sp_porepressure.*, fix_sp_wall_servo.*,
# pair_bond_gran.*, fix_bond_gran_store.*, file = style = class) and the host-independent
# core and kernels they use (../sp_*.h, ../sp_*.cpp, ../bond_gran_*.h), plus Install.sh for
# the make build. Not copied: the LIGGGHTS adapters
# of the same names one folder up, and compat/ (a source tree has LAMMPS' own fmt).
# LAMMPS' CMake compiles every src/<PKG>/*.cpp of a package listed in STANDARD_PACKAGES
# and registers the styles of its fix_*.h / pair_*.h headers; it has no other way to
# learn of a package in the 2021-2022 releases, so PORE_SP is added to that list in
# cmake/CMakeLists.txt (once). No cmake/Modules/Packages/PORE_SP.cmake: like GRANULAR,
# the package needs no library and no settings of its own, and LAMMPS includes such a
# module only for packages in its own hard-coded list.
set -eu
lmp=${1:?usage: install-into-lammps.sh /path/to/lammps}
here=$(cd "$(dirname "$0")" && pwd)
core=$(cd "$here/.." && pwd)
if [ ! -f "$lmp/src/lammps.cpp" ] || [ ! -f "$lmp/cmake/CMakeLists.txt" ]; then
  echo "install-into-lammps.sh: $lmp is not a LAMMPS source tree (src/lammps.cpp, cmake/CMakeLists.txt)" >&2
  exit 1
fi
pkg="$lmp/src/PORE_SP"
# Installed for the make build (make yes-pore_sp copied it into src/)? Then take the old
# copies out of src/ first, with the old package's own list, and put the new ones in after:
# make compiles src/*.cpp, so copies left from an older PORE_SP would be built silently.
installed=0
if [ -f "$pkg/Install.sh" ] && [ -f "$lmp/src/fix_sp_porepressure.cpp" ]; then
  installed=1
  (cd "$pkg" && sh Install.sh 0)
fi
rm -rf "$pkg"
mkdir -p "$pkg"
cp -p "$here"/*.h "$here"/*.cpp "$here/Install.sh" "$pkg/"
cp -p "$core"/sp_*.h "$core"/sp_*.cpp "$core"/bond_gran_*.h "$pkg/"
if [ "$installed" = 1 ]; then
  (cd "$pkg" && sh Install.sh 1)
  echo "PORE_SP was installed in $lmp/src for the make build: its copies there are replaced"
fi
cml="$lmp/cmake/CMakeLists.txt"
if ! grep -q 'set(STANDARD_PACKAGES' "$cml"; then
  echo "WARNING: no set(STANDARD_PACKAGES ...) in $cml (a LAMMPS before 2020?): add PORE_SP to its" \
       "package list by hand for a CMake build; the make build needs nothing more" >&2
elif ! awk '/set\(STANDARD_PACKAGES/,/\)/' "$cml" | grep -qw PORE_SP; then
  # the list ends at the first ')' after 'set(STANDARD_PACKAGES'; insert before it
  awk 'BEGIN{inl=0} /set\(STANDARD_PACKAGES/{inl=1}
       inl && /\)/ { sub(/\)/, "\n  PORE_SP)"); inl=0 } {print}' "$cml" > "$cml.poresp" && mv "$cml.poresp" "$cml"
  echo "PORE_SP added to STANDARD_PACKAGES in $cml"
fi
echo "PORE_SP installed into $pkg ($(ls "$pkg" | wc -l) files)"
