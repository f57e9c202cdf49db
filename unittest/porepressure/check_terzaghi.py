"""PHYSICS 6.5: Terzaghi consolidation of the oedometer pack.
M is measured on the same pack (drained run, log of the case given as argv[1]),
the porosity is the fix's own mean porosity at the load step. Asserts the pressure
profile within 3% of p0 at T = 0.05, 0.2, 0.5 and the settlement within 3% of the
final consolidation settlement.
usage: check_terzaghi.py DRAINED_DIR [PROFILE_TOL SETTLEMENT_TOL] (defaults 0.03 0.03,
the tolerance of the specification)."""
import math
import sys
import numpy as np
import poresp_io as io

drained_dir = sys.argv[1]
ptol = float(sys.argv[2]) if len(sys.argv) > 2 else 0.03
stol = float(sys.argv[3]) if len(sys.argv) > 3 else 0.03
q, s0 = 2e4, 1e5
Kf, k, mu = 2e5, 3e-12, 1e-3
dt = 2e-6

# drained oedometric modulus from the platen travel (same measure as the settlement)
d = io.thermo(f"{drained_dir}/log.lammps")
zc = [c for c in d if c.endswith("wzhi[1]")][0]
H0 = d[zc][0]
dH_drained = d[zc][0] - d[zc][-1]
M = q / (dH_drained / H0)

t = io.thermo("log.lammps")
n = t[[c for c in t if c.endswith("pp[6]")][0]][0]
step0 = t["Step"][0]
# drainage boundary: mean height of the drained layer at the load step
first = io.dump(f"prof.{int(step0)}.txt")
z_drain = np.mean(first["z"][first["z"] > first["z"].max() - 0.0008])
z_base = 0.0  # the base wall (impermeable: the kernel is truncated there)
H = z_drain - z_base
cv = (k / mu) / (1.0 / M + n / Kf)
p0 = q * (1.0 / M) / (1.0 / M + n / Kf)
print(f"M = {M:.4e} Pa  n = {n:.4f}  H = {H*1e3:.2f} mm  c_v = {cv:.4e} m^2/s  p0 = {p0:.1f} Pa")


def exact_p(z, T):
    depth = z_drain - z
    return np.array([0.0 if dd <= 0 else
                     sum(4 * p0 / ((2 * m + 1) * math.pi) * math.sin((2 * m + 1) * math.pi * dd / (2 * H))
                         * math.exp(-((2 * m + 1) ** 2) * math.pi ** 2 * T / 4) for m in range(100))
                     for dd in depth])


def degree(T):
    return 1 - sum(8 / ((2 * m + 1) ** 2 * math.pi ** 2) * math.exp(-((2 * m + 1) ** 2) * math.pi ** 2 * T / 4)
                   for m in range(200))


steps = sorted(int(s) for s in t["Step"] if int(s) % 1000 == 0 and s > step0)
ok = True
for Tt in (0.05, 0.2, 0.5):
    st = min(steps, key=lambda s: abs(cv * (s - step0) * dt / H ** 2 - Tt))
    T = cv * (st - step0) * dt / H ** 2
    assert abs(T - Tt) / Tt < 0.15, f"no dump near T = {Tt} (closest {T:.3f}); run longer"
    a = io.dump(f"prof.{st}.txt")
    z, p = a["z"], a["f_pp[1]"]
    # compare layer averages (1 mm slabs): the per-particle field carries the packing noise
    edges = np.arange(z_base, z_drain + 1e-3, 1e-3)
    errs = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (z >= lo) & (z < hi)
        if sel.sum() < 10:
            continue
        errs.append(abs(p[sel].mean() - exact_p(np.array([z[sel].mean()]), T)[0]) / p0)
    err = max(errs)
    # settlement against Terzaghi with the measured M: s = H0/M (q - p0 (1 - U))
    row = list(t["Step"]).index(st)
    s_num = t[zc.replace("wzhi", "wzhi")][0] - t[zc][row]
    s_exact = H0 / M * (q - p0 * (1 - degree(T)))
    s_final = H0 * q / M
    serr = abs(s_num - s_exact) / s_final
    print(f"T = {T:.3f}: max layer error {100*err:.2f}% of p0; settlement {s_num*1e6:.2f} um "
          f"vs {s_exact*1e6:.2f} um ({100*serr:.2f}% of final)")
    ok &= err <= ptol and serr <= stol
assert ok, f"Terzaghi profile or settlement outside {100*ptol:.0f}% / {100*stol:.0f}%"
print("OK")
