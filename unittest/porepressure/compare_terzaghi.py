"""Terzaghi against a reference run of the same column (the serial run, for N ranks; the
run with a new geometry at every update, for geometry_tol): layer-mean pore pressures
within 1% of p0 at every common dump, settlement within 1% of the final settlement.
usage: compare_terzaghi.py REFERENCE_CASE_DIR"""
import sys
import glob
import os
import numpy as np
import poresp_io as io

ref = sys.argv[1]
t_ref, t = io.thermo(f"{ref}/log.lammps"), io.thermo("log.lammps")
zc = [c for c in t if c.endswith("wzhi[1]")][0]
pc = [c for c in t if c.endswith("pp[1]")][0]
p0 = t_ref[[c for c in t_ref if c.endswith("pp[3]")][0]].max()  # peak pressure ~ p0
s_final = t_ref[zc][0] - t_ref[zc][-1]
n = min(len(t_ref[zc]), len(t[zc]))
ds = np.max(np.abs((t_ref[zc][:n] - t_ref[zc][0]) - (t[zc][:n] - t[zc][0]))) / s_final
print(f"settlement: max difference {100*ds:.3f}% of the final settlement")
worst = 0.0
for f in sorted(glob.glob("prof.*.txt")):
    if not os.path.exists(f"{ref}/{f}"):
        continue
    a, b = io.dump(f"{ref}/{f}"), io.dump(f)
    edges = np.arange(0.0, max(a["z"].max(), b["z"].max()) + 1e-3, 1e-3)
    for lo, hi in zip(edges[:-1], edges[1:]):
        sa, sb = (a["z"] >= lo) & (a["z"] < hi), (b["z"] >= lo) & (b["z"] < hi)
        if sa.sum() < 10 or sb.sum() < 10:
            continue
        worst = max(worst, abs(a["f_pp[1]"][sa].mean() - b["f_pp[1]"][sb].mean()) / p0)
print(f"pressure: max layer-mean difference {100*worst:.3f}% of p0")
assert ds <= 0.01 and worst <= 0.01, f"Terzaghi differs from the reference run {ref} by more than 1%"
print("OK")
