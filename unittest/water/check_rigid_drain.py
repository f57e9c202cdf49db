"""Drained-wall diffusion on a rigid skeleton (rigid_drain.in): the 1 mm layer means of p
against the Terzaghi series with M -> infinity, c = kappa / S_s, S_s = n / K_f, from
p_init = 1 MPa with p = 0 on the porous platen's plane and no flow through the base.
usage: check_rigid_drain.py TOL key=value (perm, Kf, n, mu, p0; the deck's defaults)
Asserts the largest layer error at T = 0.05, 0.2, 0.5 within TOL of p0."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import poresp_io as io  # noqa: E402
from drain_series import max_layer_error, undrained_fraction  # noqa: E402

tol = float(sys.argv[1])
kv = dict(a.split("=", 1) for a in sys.argv[2:])
perm, Kf = float(kv.get("perm", 1e-13)), float(kv.get("Kf", 2.2e9))
n, mu, p0 = float(kv.get("n", 0.39)), float(kv.get("mu", 1e-3)), float(kv.get("p0", 1e6))
dt = [float(l.split()[1]) for l in open("log.lammps", errors="replace") if l.startswith("timestep")][-1]
t = io.thermo("log.lammps")
zc = [c for c in t if c.endswith("wzhi[1]")][0]
H = t[zc][0]  # the platen's plane; the base wall at z = 0
c = perm / mu / (n / Kf)
step0 = int(t["Step"][0])


steps = [int(s) for s in t["Step"] if s > step0 and os.path.exists(f"prof.{int(s)}.txt")]
ok = True
for Tt in (0.05, 0.2, 0.5):
    st = min(steps, key=lambda s: abs(c * (s - step0) * dt / H ** 2 - Tt))
    T = c * (st - step0) * dt / H ** 2
    assert abs(T - Tt) / Tt < 0.1, f"no dump near T = {Tt}"
    d = io.dump(f"prof.{st}.txt")
    depth, p = H - d["z"], d["f_pp[1]"]
    err = max_layer_error(depth, p, p0 * undrained_fraction(depth, T, H), H) / p0
    print(f"T = {T:.3f}: max layer error {100 * err:.2f}% of p0 (H = {1e3 * H:.2f} mm, c = {c:.4g} m^2/s)")
    ok &= err <= tol
assert ok, f"drained-wall diffusion off the series by more than {100 * tol:g}% of p0"
print("OK")
