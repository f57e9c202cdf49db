"""Table of frozen_accuracy.sh: fields at the last step of each case against case g0
(new geometry at every update): rms and max of the difference over rms and max of the
reference field, per particle (force: vector norm); the fix's share of the run time and
refreshes from its lines after the run.
usage: frozen_accuracy.py OUT N case... (N, the steps, for the record)"""
import glob
import re
import sys

import numpy as np

out, cases = sys.argv[1], sys.argv[3:]


def fields(case):
    # the dump of the last step (the run dumps its first and its last step)
    last = max(glob.glob(f"{out}/{case}/fields.*.txt"), key=lambda f: int(f.split(".")[-2]))
    d = np.loadtxt(last, skiprows=9)
    return d[np.argsort(d[:, 0])]


def fixlines(case):
    log = open(f"{out}/{case}/log.lammps", errors="replace").read()
    share = re.findall(r"s run time \(([0-9.]+)%", log)
    refr = re.findall(r"geometry refreshed at (\d+) of (\d+) updates", log)
    return (share[-1] + "%" if share else "-"), (f"{refr[-1][0]} of {refr[-1][1]}" if refr else "every update")


ref = fields("g0")
print("| case | geometry refreshes | fix share of the run | max position difference [m] | "
      "p: rms / max [%] | strain rate: rms / max [%] | fluid force: rms / max [%] |")
print("|---|---|---|---|---|---|---|")
for case in cases:
    d = fields(case)
    assert (d[:, 0] == ref[:, 0]).all(), "atoms differ"
    cols = []
    for c in ([4], [5], [6, 7, 8]):
        dn = np.linalg.norm(d[:, c] - ref[:, c], axis=1)
        an = np.linalg.norm(ref[:, c], axis=1)
        cols.append(f"{100 * np.sqrt((dn ** 2).mean() / (an ** 2).mean()):.2g} / {100 * dn.max() / an.max():.2g}")
    share, refr = fixlines(case)
    name = "2 ranks, new geometry (round-off floor)" if case == "floor" else f"geometry_tol {case[1:]}"
    print(f"| {name} | {refr} | {share} | {np.abs(d[:, 1:4] - ref[:, 1:4]).max():.2g} | " + " | ".join(cols) + " |")
