#!/usr/bin/env python3
"""Terzaghi consolidation: DEM + SP pore pressure against the analytic solution.
usage: plot.py OUT_DIR UNITTEST_DIR (OUT_DIR holds drained/ and coupled/); writes
OUT_DIR/terzaghi.png."""
import os
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1] if len(sys.argv) > 1 else "out"
sys.path.insert(0, sys.argv[2] if len(sys.argv) > 2 else ".")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import poresp_io as io  # noqa: E402
from terzaghi_case import Case  # noqa: E402

c = Case(f"{out}/drained", f"{out}/coupled")
t = c.t
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 5))
steps = sorted(int(s) for s in t["Step"] if s > c.step0 and os.path.exists(f"{out}/coupled/prof.{int(s)}.txt"))
for Tt, col in zip((0.05, 0.2, 0.5), ("C0", "C1", "C2")):
    st = min(steps, key=lambda s: abs(c.T(s) - Tt))
    T = c.T(st)
    a = io.dump(f"{out}/coupled/prof.{st}.txt")
    ax1.plot(a["f_pp[1]"] / c.p0, (c.z_drain - a["z"]) / c.H, ".", ms=2, color=col, alpha=0.3)
    lm = c.layer_means(a)
    ax1.plot(lm[:, 1] / c.p0, (c.z_drain - lm[:, 0]) / c.H, "o", color=col, label=f"DEM-SP, T = {T:.2f}")
    dd = np.linspace(0, c.H, 100)
    ax1.plot(c.pressure(dd, T) / c.p0, dd / c.H, "-", color=col, label=f"Terzaghi, T = {T:.2f}")
ax1.set_xlabel("p / p0")
ax1.set_ylabel("depth / H")
ax1.invert_yaxis()
ax1.legend(fontsize=8)
ax1.set_title(f"pore pressure, p0 = {c.p0:.0f} Pa, M = {c.M/1e6:.2f} MPa (measured)")
T_all = c.T(t["Step"])
Ts = np.linspace(1e-4, T_all.max(), 200)
ax2.plot(T_all, (t[c.zc][0] - t[c.zc]) * 1e6, ".", label="DEM-SP (platen)")
ax2.plot(Ts, [c.settlement(T) * 1e6 for T in Ts], "-", label="Terzaghi with measured M")
ax2.set_xlabel("T = c_v t / H^2")
ax2.set_ylabel("settlement [um]")
ax2.legend()
ax2.set_title("settlement")
fig.tight_layout()
fig.savefig(f"{out}/terzaghi.png", dpi=110)
print(f"wrote {out}/terzaghi.png  (M = {c.M:.4e} Pa, c_v = {c.cv:.4e} m^2/s, p0 = {c.p0:.1f} Pa)")
