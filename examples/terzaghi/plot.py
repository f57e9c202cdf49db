#!/usr/bin/env python3
"""Terzaghi consolidation: DEM + SP pore pressure against the analytic solution.
Reads the run folder (drained/ for M, coupled/ for p(z, t)) and writes terzaghi.png."""
import math
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, sys.argv[2] if len(sys.argv) > 2 else ".")
import poresp_io as io  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "out"
q, Kf, k, mu, dt = 2e4, 2e5, 3e-12, 1e-3, 2e-6
d = io.thermo(f"{out}/drained/log.lammps")
zc = [c for c in d if c.endswith("wzhi[1]")][0]
H0 = d[zc][0]
M = q / ((d[zc][0] - d[zc][-1]) / H0)
t = io.thermo(f"{out}/coupled/log.lammps")
n = t[[c for c in t if c.endswith("pp[6]")][0]][0]
step0 = int(t["Step"][0])
first = io.dump(f"{out}/coupled/prof.{step0}.txt")
z_drain = np.mean(first["z"][first["z"] > first["z"].max() - 0.0008])
z_base = 0.0  # the base wall (impermeable: the kernel is truncated there)
H = z_drain - z_base
cv = (k / mu) / (1 / M + n / Kf)
p0 = q * (1 / M) / (1 / M + n / Kf)


def exact(depth, T):
    return sum(4 * p0 / ((2 * m + 1) * math.pi) * np.sin((2 * m + 1) * math.pi * depth / (2 * H))
               * math.exp(-((2 * m + 1) ** 2) * math.pi ** 2 * T / 4) for m in range(100))


fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 5))
steps = sorted(int(s) for s in t["Step"] if int(s) % 1000 == 0 and s > step0)
for Tt, col in zip((0.05, 0.2, 0.5), ("C0", "C1", "C2")):
    st = min(steps, key=lambda s: abs(cv * (s - step0) * dt / H ** 2 - Tt))
    T = cv * (st - step0) * dt / H ** 2
    a = io.dump(f"{out}/coupled/prof.{st}.txt")
    depth = z_drain - a["z"]
    ax1.plot(a["f_pp[1]"] / p0, depth / H, ".", ms=2, color=col, alpha=0.3)
    edges = np.arange(z_base, z_drain + 1e-3, 1e-3)
    zm = [a["z"][(a["z"] >= lo) & (a["z"] < hi)].mean() for lo, hi in zip(edges[:-1], edges[1:])]
    pm = [a["f_pp[1]"][(a["z"] >= lo) & (a["z"] < hi)].mean() for lo, hi in zip(edges[:-1], edges[1:])]
    ax1.plot(np.array(pm) / p0, (z_drain - np.array(zm)) / H, "o", color=col, label=f"DEM-SP, T = {T:.2f}")
    dd = np.linspace(0, H, 100)
    ax1.plot(exact(dd, T) / p0, dd / H, "-", color=col, label=f"Terzaghi, T = {T:.2f}")
ax1.set_xlabel("p / p0")
ax1.set_ylabel("depth / H")
ax1.invert_yaxis()
ax1.legend(fontsize=8)
ax1.set_title(f"pore pressure, p0 = {p0:.0f} Pa, M = {M/1e6:.2f} MPa (measured)")
T_all = cv * (t["Step"] - step0) * dt / H ** 2
s_num = t[zc][0] - t[zc]
Ts = np.linspace(1e-4, T_all.max(), 200)
U = [1 - sum(8 / ((2 * m + 1) ** 2 * math.pi ** 2) * math.exp(-((2 * m + 1) ** 2) * math.pi ** 2 * T / 4)
             for m in range(200)) for T in Ts]
s_ex = H0 / M * (q - p0 * (1 - np.array(U)))
ax2.plot(T_all, s_num * 1e6, ".", label="DEM-SP (platen)")
ax2.plot(Ts, s_ex * 1e6, "-", label="Terzaghi with measured M")
ax2.set_xlabel("T = c_v t / H^2")
ax2.set_ylabel("settlement [um]")
ax2.legend()
ax2.set_title("settlement")
fig.tight_layout()
fig.savefig(f"{out}/terzaghi.png", dpi=110)
print(f"wrote {out}/terzaghi.png  (M = {M:.4e} Pa, c_v = {cv:.4e} m^2/s, p0 = {p0:.1f} Pa)")
