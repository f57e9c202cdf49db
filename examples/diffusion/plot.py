#!/usr/bin/env python3
"""1D diffusion through a fixed pack (PHYSICS 6.3): DEM-SP pore pressure against
p0 + (p_b - p0) erfc(x / (2 sqrt(D t))). Writes diffusion.png in the run folder."""
import math
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
sys.path.insert(0, sys.argv[2])
import poresp_io as io  # noqa: E402

d, p0, pb = 1e-3, 1e5, 2e6
D = (1e-15 / 1e-3) / (0.1 / 2.2e9)
x0, dt = 3.0 * d, 1e-5
fig, ax = plt.subplots(figsize=(7, 4.5))
for step, col in zip((50, 150, 400), ("C0", "C1", "C2")):
    a = io.dump(f"{out}/dump.{step}.txt")
    t = step * dt
    x = a["x"]
    ax.plot((x - x0) * 1e3, a["f_pp[1]"] / 1e6, ".", ms=3, color=col, label=f"DEM-SP t = {t*1e3:.1f} ms")
    xs = np.linspace(0, x.max() - x0, 300)
    ax.plot(xs * 1e3, (p0 + (pb - p0) * np.array([math.erfc(v / (2 * math.sqrt(D * t))) for v in xs])) / 1e6,
            "-", color=col, label=f"erfc, t = {t*1e3:.1f} ms")
ax.set_xlabel("distance from the drained face [mm]")
ax.set_ylabel("pore pressure [MPa]")
ax.set_xlim(-3, 40)
ax.legend(fontsize=8)
ax.set_title(f"step p_b at x = 0 into a rigid pack, D = {D:.3f} m$^2$/s")
fig.tight_layout()
fig.savefig(f"{out}/diffusion.png", dpi=110)
print(f"wrote {out}/diffusion.png")
