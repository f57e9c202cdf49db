#!/bin/sh
# Installs PORE_SP into a LIGGGHTS-PUBLIC source tree as the README says, builds it with
# `make auto`, and runs deck tests of all three styles with that tree's lmp_auto, comparing
# their output with this project's CMake build. Optionally the same for a LAMMPS source
# tree (make build, packages GRANULAR + PORE_SP, lmp_mpi). Not part of the test suite
# (the LIGGGHTS compile alone takes ~17 min on 2 cores).
#
#   sh scripts/check-source-trees.sh /path/to/LIGGGHTS-PUBLIC [/path/to/lammps]
#
# Env: BUILD (this project's CMake build, default ./build; configured and built if
# missing), JOBS (make -j, default 2), OUT (work folder of the decks, default
# /tmp/poresp-source-trees). A Makefile.user that exists is used as it is; otherwise one
# is made from Makefile.user_default with USE_VTK = "OFF" (Debian 12's libvtk9-dev
# conflicts with python3-paraview) and `override OPT_LVL = -O3`.
set -eu
lig=${1:?usage: check-source-trees.sh /path/to/LIGGGHTS-PUBLIC [/path/to/lammps]}
lmp=${2:-}
repo=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${BUILD:-$repo/build}
JOBS=${JOBS:-2}
OUT=${OUT:-/tmp/poresp-source-trees}
PY=/usr/bin/python3
mkdir -p "$OUT"
lig=$(cd "$lig" && pwd)
[ -f "$lig/src/MAKE/Makefile.auto" ] || { echo "$lig: no src/MAKE/Makefile.auto (not LIGGGHTS-PUBLIC)" >&2; exit 1; }

# PORE_SP's own warnings in a make log (the hosts' headers have plenty of their own)
pkg_warnings() {
  files=$(cd "$repo/src/PORE_SP" && ls *.h *.cpp lammps/*.h lammps/*.cpp | sed 's,.*/,,' | sort -u | tr '\n' '|' | sed 's/|$//; s/\./\\./g')
  grep -E "(^|/)($files):[0-9]+:[0-9]+: warning" "$1" || true
}

echo "== this project's CMake build ($BUILD)"
if [ ! -x "$BUILD/liggghts-poresp" ]; then
  cmake -S "$repo" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release
  nice -n 10 cmake --build "$BUILD" -j"$JOBS"
fi

echo "== LIGGGHTS: install PORE_SP into $lig/src"
# an older PORE_SP there: remove its copies from src/ with its own Install.sh first
[ -f "$lig/src/PORE_SP/Install.sh" ] && (cd "$lig/src/PORE_SP" && sh Install.sh 0)
rm -rf "$lig/src/PORE_SP"
cp -r "$repo/src/PORE_SP" "$lig/src/"
(cd "$lig/src/PORE_SP" && sh Install.sh 1)
user="$lig/src/MAKE/Makefile.user"
if [ ! -f "$user" ]; then
  tail -n +11 "$lig/src/MAKE/Makefile.user_default" | sed 's/^USE_VTK = "ON"/USE_VTK = "OFF"/' > "$user"
  echo 'override OPT_LVL = -O3' >> "$user"
  echo "made $user (USE_VTK OFF, -O3)"
fi
echo "== LIGGGHTS: make auto (log $OUT/liggghts-make.log)"
t0=$(date +%s)
(cd "$lig/src" && nice -n 10 make -j"$JOBS" auto) > "$OUT/liggghts-make.log" 2>&1 ||
  { tail -30 "$OUT/liggghts-make.log"; echo "LIGGGHTS make auto failed" >&2; exit 1; }
echo "make auto: $(( $(date +%s) - t0 )) s; PORE_SP warnings:"
pkg_warnings "$OUT/liggghts-make.log"

lig_tests="bondgran_pair_axial bondgran_pair_bend_np2 bondgran_ucs_np1 bondgran_ucs_np2
  pp_uniform_p1 pp_uniform_p1_np2 pp_box_drained_iso
  servowall_sphere_rest servowall_stress_np1 servowall_stress_np2 servowall_velocity"
lmp_tests="lmp_diffusion_np1 lmp_box_drained lmp_hydrostatic lmp_restart_wall_np1"
all="$lig_tests"
[ -n "$lmp" ] && all="$all $lmp_tests"
regex=$(echo $all bondgran_ucs_prep pp_bigbox_prep pp_box_prep lmp_box_prep | sed 's/ /|/g')
echo "== reference runs: ctest in $BUILD"
(cd "$BUILD" && ctest -R "^($regex)\$") > "$OUT/ctest.log" 2>&1 || { tail -20 "$OUT/ctest.log"; echo "(reference failures above)"; }
echo "== LIGGGHTS: the decks with $lig/src/lmp_auto"
status=0
# shellcheck disable=SC2086
$PY "$repo/scripts/run-decks-with.py" --build "$BUILD" --exe "$lig/src/lmp_auto" --out "$OUT/liggghts" $lig_tests || status=1

if [ -n "$lmp" ]; then
  lmp=$(cd "$lmp" && pwd)
  echo "== LAMMPS: install PORE_SP into $lmp/src (make yes-granular yes-pore_sp)"
  sh "$repo/src/PORE_SP/lammps/install-into-lammps.sh" "$lmp"
  (cd "$lmp/src" && make yes-granular yes-pore_sp)
  echo "== LAMMPS: make mpi (log $OUT/lammps-make.log)"
  t0=$(date +%s)
  (cd "$lmp/src" && nice -n 10 make -j"$JOBS" mpi) > "$OUT/lammps-make.log" 2>&1 ||
    { tail -30 "$OUT/lammps-make.log"; echo "LAMMPS make mpi failed" >&2; exit 1; }
  echo "make mpi: $(( $(date +%s) - t0 )) s; PORE_SP warnings (LAMMPS' Makefile.mpi has no -Wall):"
  pkg_warnings "$OUT/lammps-make.log"
  echo "== LAMMPS: the decks with $lmp/src/lmp_mpi"
  # shellcheck disable=SC2086
  $PY "$repo/scripts/run-decks-with.py" --build "$BUILD" --exe "$lmp/src/lmp_mpi" --out "$OUT/lammps" $lmp_tests || status=1
fi
exit $status
