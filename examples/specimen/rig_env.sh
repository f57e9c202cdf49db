# Sourced by the rig examples' run.sh (ucs, triaxial, brazilian) after they set HERE:
# work folder, binary, rank count, mpirun, and run_deck DECK [ARGS...], which runs a deck
# in the work folder and shows its ERROR lines if it fails.
REPO=$(cd "$HERE/../.." && pwd)
W=${1:-$HERE/out}
BIN=${LIGGGHTS:-$REPO/build/liggghts-poresp}
NP=${NP:-2}
MPIRUN="mpirun --oversubscribe"; [ "$(id -u)" = 0 ] && MPIRUN="$MPIRUN --allow-run-as-root"
mkdir -p "$W" && cd "$W"
run_deck() {
  local deck=$1; shift
  $MPIRUN -np "$NP" "$BIN" -in "$deck" "$@" -log log.lammps -screen screen.txt >/dev/null 2>&1 ||
    { grep -h ERROR screen.txt log.lammps; exit 1; }
}
