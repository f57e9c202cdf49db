#!/usr/bin/env python3
"""Run some of the project's deck tests with another executable, and compare.

  run-decks-with.py --build BUILD --exe EXE --out OUT TEST [TEST ...]

BUILD is this project's CMake build folder (its ctest list gives each test's command
line). Each named test, and the tests it DEPENDS on, is run as ctest would run it, but
with --exe EXE and its work folder under OUT/cases instead of BUILD/unittest/cases.
Then the thermo output (log.lammps) and the text outputs of each deck are compared
with those of the same test in BUILD/unittest/cases (run the tests there first, e.g.
`ctest --test-dir BUILD -R ...`): the largest relative difference of the numbers is
printed (|a-b| / max(|a|, |b|, 1e-300); differences below 1e-300 are 0), and where
the first one above 1e-9 is.
Used by scripts/check-source-trees.sh; not part of the test suite.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time


def load_tests(build):
    out = subprocess.run(["ctest", "--show-only=json-v1"], cwd=build, check=True,
                         capture_output=True, text=True).stdout
    tests = {}
    for t in json.loads(out)["tests"]:
        props = {p["name"]: p["value"] for p in t.get("properties", [])}
        tests[t["name"]] = (t["command"], props.get("DEPENDS", []))
    return tests


def order(tests, names):
    done, seq = set(), []

    def visit(n):
        if n in done:
            return
        done.add(n)
        for d in tests[n][1]:
            visit(d)
        seq.append(n)

    for n in names:
        if n not in tests:
            sys.exit(f"no test {n} in the ctest list")
        visit(n)
    return seq


NUM = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")
SKIP = ("Loop time", "Performance", "CPU use", "Memory usage", "Total wall time",
        "Pair  |", "Neigh |", "Comm  |", "Output |", "Modify |", "Other |", "Nlocal",
        "Nghost", "Neighs", "Ave neighs", "Neighbor list builds", "Dangerous builds",
        "LIGGGHTS (Version", "LAMMPS (", "Reading", "Created", "reading", "WARNING",
        "Total # of neighbors", "  ", "Section", "---", "%")


def numbers(path):
    """The numeric tokens of a text file: for log.lammps only the thermo rows."""
    vals = []
    try:
        lines = open(path, errors="replace").read().splitlines()
    except OSError:
        return None
    thermo = os.path.basename(path).startswith("log")
    in_block = False
    for ln in lines:
        tok = ln.split()
        if thermo:
            if tok[:1] == ["Step"]:
                in_block = True
                continue
            if in_block and tok and all(NUM.match(x) for x in tok):
                vals += [float(x) for x in tok]
                continue
            in_block = False
            continue
        vals += [float(x) for x in tok if NUM.match(x)]
    return vals


def compare(ref_dir, new_dir):
    rows = []
    for f in sorted(os.listdir(ref_dir)):
        p = os.path.join(ref_dir, f)
        q = os.path.join(new_dir, f)
        if not os.path.isfile(p) or not os.path.isfile(q):
            continue
        if f in ("screen.txt", "returncode") or f.endswith((".in", ".inc", ".py", ".restart")):
            continue
        try:
            open(p).read(4096)
        except UnicodeDecodeError:
            continue
        a, b = numbers(p), numbers(q)
        if not a and not b:
            continue
        if a is None or b is None or len(a) != len(b):
            rows.append((f, None, len(a or []), len(b or []), None))
            continue
        worst, first = 0.0, None
        for i, (x, y) in enumerate(zip(a, b)):
            d = abs(x - y)
            if d > 1e-300:
                r = d / max(abs(x), abs(y), 1e-300)
                worst = max(worst, r)
                if first is None and r > 1e-9:
                    first = i
        rows.append((f, worst, len(a), len(b), first))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--exe", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--no-compare", action="store_true")
    ap.add_argument("tests", nargs="+")
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    out = os.path.abspath(a.out)
    exe = os.path.abspath(a.exe)
    ref_root = os.path.join(build, "unittest", "cases")
    new_root = os.path.join(out, "cases")
    os.makedirs(new_root, exist_ok=True)
    tests = load_tests(build)
    failed = []
    for n in order(tests, a.tests):
        cmd = list(tests[n][0])
        for i, c in enumerate(cmd):
            if i > 0 and cmd[i - 1] == "--exe":
                cmd[i] = exe
            elif ref_root in c:
                cmd[i] = c.replace(ref_root, new_root)
        env = dict(os.environ, OMPI_MCA_mpi_yield_when_idle="1")  # as ctest sets it
        t0 = time.time()
        r = subprocess.run(cmd, capture_output=True, text=True, env=env)
        dt = time.time() - t0
        ok = r.returncode == 0
        print(f"{'PASS' if ok else 'FAIL'} {n} ({dt:.1f} s)", flush=True)
        if not ok:
            failed.append(n)
            print("  " + "\n  ".join((r.stdout + r.stderr).splitlines()[-20:]))
        if a.no_compare or n not in a.tests:
            continue
        ref, new = os.path.join(ref_root, n), os.path.join(new_root, n)
        if not os.path.isdir(ref):
            print(f"  (no reference run in {ref})")
            continue
        for f, worst, na, nb, first in compare(ref, new):
            if worst is None:
                print(f"  {f}: {na} vs {nb} numbers: not comparable")
            else:
                at = f" (first above 1e-9: number {first})" if first is not None else ""
                print(f"  {f}: {na} numbers, max rel. difference {worst:.3g}{at}")
    print(f"{len(failed)} failed" + (": " + " ".join(failed) if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
