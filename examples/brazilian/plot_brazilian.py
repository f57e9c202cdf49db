#!/usr/bin/env python3
"""Curve of examples/brazilian (log.lammps) -> brazilian.png and results.txt:
splitting tensile strength (peak of sigma_BD = 2F/(pi D t)), diametral strain at failure, and
where the breaks happened (breaks.csv: a central vertical crack is the valid failure). E and nu
are not derived from this test (the platen seating dominates its diametral compliance)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "specimen"))
import rigs  # noqa: E402

log = sys.argv[1] if len(sys.argv) > 1 else "log.lammps"
th = rigs.thermo(log)
s, e = th["sbd"], th["dstrain"]
k = int(np.argmax(s))
res = (f"tensile strength (Brazilian) = {s[k]:.4g} Pa\ndiametral strain at failure = {e[k]:.4g}\n"
       f"bonds {th['nbond'][0]:.0f}, broken: tension {th['nten'][-1]:.0f}, shear {th['nshr'][-1]:.0f}\n")
central = None
if os.path.exists("breaks.csv"):
    rows = [ln.split(",") for ln in open("breaks.csv").read().splitlines()[1:] if ln]
    if rows:
        x = np.array([float(r[2]) for r in rows])
        step = np.array([float(r[0]) for r in rows])
        upto = x[step <= th["Step"][k]]
        if len(upto):
            central = np.mean(np.abs(upto) < 0.25 * float(os.environ.get("D", "0.02")) / 2)
            res += f"breaks up to the peak: {len(upto)}, within D/8 of the loaded diameter: {100 * central:.0f}%\n"
open("results.txt", "w").write(res)
print(res, end="")

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
fig, ax = plt.subplots(figsize=(7, 5))
ax.plot(e * 1e3, s / 1e6, "k-", label="$\\sigma_{BD} = 2F/(\\pi D t)$")
ax.axhline(s[k] / 1e6, color="0.6", lw=0.8)
ax2 = ax.twinx()
ax2.plot(e * 1e3, th["nten"], "r--", label="breaks, tension")
ax2.plot(e * 1e3, th["nshr"], "b--", label="breaks, shear")
ax2.set_ylabel("broken bonds")
ax.set_xlabel("diametral strain (platen travel / D) [10$^{-3}$]")
ax.set_ylabel("splitting tensile stress [MPa]")
ax.set_title("Brazilian disc (pair_style bond/gran)")
ax.text(0.02, 0.97, f"tensile strength = {s[k] / 1e6:.2f} MPa\nstrain at failure = {e[k] * 1e3:.3f}e-3",
        transform=ax.transAxes, va="top", fontsize=9, bbox=dict(fc="white", ec="0.7"))
h1, l1 = ax.get_legend_handles_labels()
h2, l2 = ax2.get_legend_handles_labels()
ax.legend(h1 + h2, l1 + l2, loc="center right", fontsize=8)
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig("brazilian.png", dpi=120)
print("wrote brazilian.png, results.txt")
