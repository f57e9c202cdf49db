# Sourced by the bench scripts after they set HERE (their own folder): the repository,
# the binary (env LIGGGHTS, default build/liggghts-poresp, built if missing) and mpirun.
REPO=$(cd "$HERE/../.." && pwd)
BIN=${LIGGGHTS:-$REPO/build/liggghts-poresp}
if [ ! -x "$BIN" ]; then
  (cd "$REPO" && cmake -S . -B build >/dev/null && cmake --build build -j2 >/dev/null)
fi
MPIRUN="mpirun --oversubscribe"
[ "$(id -u)" = 0 ] && MPIRUN="$MPIRUN --allow-run-as-root"
