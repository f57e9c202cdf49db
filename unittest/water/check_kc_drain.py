"""Kozeny-Carman through a compacted or dilated pack (kc_drain.in): the diffusivity fitted to the
inflow profiles (rms over the dumps at T = 0.05 .. 0.5) against c = k / (mu S_s),
k = min(k0 (n/n0)^3 ((1 - n0)/(1 - n))^2, k_max) at the mean porosity n after the load step,
S_s = n / K_f; and the 1 mm layer means within PTOL of p_w at T = 0.05, 0.2, 0.5.
usage: check_kc_drain.py k0 k_max CTOL PTOL [min_effect]
min_effect: the law must change k by at least this fraction against k0 (so that a constant
permeability would fail the fit), default 0.2."""
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import poresp_io as io  # noqa: E402
from drain_series import max_layer_error, undrained_fraction  # noqa: E402

k0, kmax, ctol, ptol = (float(a) for a in sys.argv[1:5])
min_effect = float(sys.argv[5]) if len(sys.argv) > 5 else 0.2
n0, Kf, mu, pw = 0.05, 2.2e9, 1e-3, 1e6
dt = [float(l.split()[1]) for l in open("log.lammps", errors="replace") if l.startswith("timestep")][-1]
t = io.thermo("log.lammps")
H = t[[c for c in t if c.endswith("wzhi[1]")][0]][-1]  # the held platen's plane
files = sorted(glob.glob("prof.*.txt"), key=lambda f: int(f.split(".")[1]))
s0 = int(files[0].split(".")[1])  # the inflow starts at the first dump of the second run
n = io.dump(files[0])["f_pp[2]"].mean()
k = min(k0 * (n / n0) ** 3 * ((1 - n0) / (1 - n)) ** 2, kmax)
c = k / mu / (n / Kf)
print(f"porosity after the load step {n:.5f} (n0 {n0}); k / k0 = {k / k0:.4f}; c = {c:.4g} m^2/s; H = {1e3 * H:.2f} mm")
assert abs(k / k0 - 1) >= min_effect, f"the law changes k by less than {min_effect}: the test could not tell"


def exact(depth, T):
    return pw * (1 - undrained_fraction(depth, T, H))  # inflow from p_w into p = 0


def T_of(f, cc):
    return cc * (int(f.split(".")[1]) - s0) * dt / H ** 2


profiles = {f: io.dump(f) for f in files}
ok = True
for Tt in (0.05, 0.2, 0.5):
    f = min(files, key=lambda f: abs(T_of(f, c) - Tt))
    T = T_of(f, c)
    assert abs(T - Tt) / Tt < 0.15, f"no dump near T = {Tt}; run longer"
    d = profiles[f]
    depth, p = H - d["z"], d["f_pp[1]"]
    err = max_layer_error(depth, p, exact(depth, T), H) / pw
    print(f"T = {T:.3f}: max layer error {100 * err:.2f}% of p_w")
    ok &= err <= ptol
fit = [f for f in files if 0.05 <= T_of(f, c) <= 0.5]


def rms(cc):
    return math.sqrt(np.mean([np.mean((profiles[f]["f_pp[1]"] - exact(H - profiles[f]["z"], T_of(f, cc))) ** 2)
                              for f in fit]))


cs = np.linspace(0.5 * c, 2.0 * c, 301)
cf = cs[int(np.argmin([rms(x) for x in cs]))]
print(f"fitted diffusivity {cf:.4g} m^2/s = {cf / c:.4f} of the law's")
assert abs(cf / c - 1) <= ctol, f"fitted diffusivity off the law by more than {100 * ctol:g}%"
assert ok, f"inflow profile off the series by more than {100 * ptol:g}% of p_w"
print("OK")
