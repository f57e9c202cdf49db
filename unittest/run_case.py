#!/usr/bin/env python3
"""Run one LIGGGHTS deck with liggghts-poresp on N ranks, then its checker.

The deck runs in a fresh work folder; the checker runs there too and must exit
non-zero (an AssertionError is fine) when the physics is off. A deck that is
expected to fail (bad-input tests) is handled by the checker itself via
--expect-error, which inverts the exit-code check and hands the log to the checker.
"""
import argparse
import os
import shutil
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--exe", required=True)
    ap.add_argument("--mpirun", default="mpirun")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--workdir", required=True)
    ap.add_argument("--var", action="append", default=[])
    ap.add_argument("--file", action="append", default=[])
    ap.add_argument("--check")
    ap.add_argument("--check-arg", action="append", default=[])
    ap.add_argument("--timeout", type=float, default=1200)
    a = ap.parse_args()

    if os.path.isdir(a.workdir):
        shutil.rmtree(a.workdir)
    os.makedirs(a.workdir)
    deck = os.path.join(a.workdir, os.path.basename(a.deck))
    shutil.copy(a.deck, deck)
    for f in a.file:
        if not os.path.exists(f):
            print(f"missing input {f} (did the test that makes it pass?)")
            return 1
        shutil.copy(f, a.workdir)
    cmd = []
    if a.np > 1:
        cmd = [a.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(a.np)]
    cmd += [a.exe, "-in", os.path.basename(deck), "-log", "log.lammps", "-screen", "screen.txt"]
    for v in a.var:
        k, val = v.split("=", 1)
        cmd += ["-var", k, val]
    cmd += ["-var", "NP", str(a.np)]
    print(" ".join(cmd), flush=True)
    try:
        r = subprocess.run(cmd, cwd=a.workdir, timeout=a.timeout)
        rc = r.returncode
    except subprocess.TimeoutExpired:
        print("deck timed out", flush=True)
        rc = -999
    with open(os.path.join(a.workdir, "returncode"), "w") as fh:
        fh.write(str(rc))
    scr = os.path.join(a.workdir, "screen.txt")
    if os.path.exists(scr):
        tail = open(scr, errors="replace").read().splitlines()[-15:]
        print("\n".join(tail))
    expect_error = "--expect-error" in a.check_arg
    if rc != 0 and not expect_error:
        print(f"deck exited with {rc}")
        return 1
    if a.check:
        env = dict(os.environ)
        here = os.path.dirname(os.path.abspath(__file__))
        env["PYTHONPATH"] = here + os.pathsep + env.get("PYTHONPATH", "")
        c = subprocess.run([sys.executable, a.check] + a.check_arg, cwd=a.workdir, env=env)
        return c.returncode
    return 0


if __name__ == "__main__":
    sys.exit(main())
