#!/usr/bin/env python3
"""Two bonded spheres (pair.in) against closed forms of the parallel bond
(Potyondy & Cundall 2004): F = kn A du, Fs = ks A us, Mb = kn I theta_b,
Mt = ks J theta_t, break at sigma = sigma_t or tau = c + sigma_c tan(phi), and
the axial oscillation omega = sqrt(kn A / m*). Constants repeat pair.in on purpose."""
import csv
import math
import sys

import numpy as np
import poresp_io as io

case = sys.argv[1]
r, gap, rho = 1.0e-3, 1.0e-6, 2650.0
knb, ksb, sigt, coh, phi, dt = 5.0e12, 2.0e12, 1.0e7, 2.0e7, 30.0, 1.0e-8
R = r  # lambda = 1
A = math.pi * R**2
I = math.pi * R**4 / 4
J = 2 * I
m = rho * 4.0 / 3.0 * math.pi * r**3


def close(name, got, want, rtol):
    err = abs(got - want) / abs(want)
    print(f"{name}: got {got:.9g} want {want:.9g} rel.err {err:.2e} (tol {rtol})")
    assert err <= rtol, name


def breaks():
    with open("breaks.csv") as fh:
        return list(csv.DictReader(fh))


if case == "axial":
    for fname, du in (("axial_t.dump", 1e-7), ("axial_c.dump", -1e-7)):
        d = io.dump(fname)
        close(f"{fname} fx[1]", d["fx"][0], knb * A * du, 1e-6)
        close(f"{fname} fx[2]", d["fx"][1], -knb * A * du, 1e-6)
        assert np.all(np.abs(d["tqz"]) < 1e-12) and np.all(np.abs(d["fy"]) < 1e-12)
elif case == "shear":
    d = io.dump("shear.dump")
    us = 0.01 * 100 * dt
    close("fy[2]", d["fy"][1], -ksb * A * us, 1e-9)
    close("fy[1]", d["fy"][0], ksb * A * us, 1e-9)
    close("tqz[2] (shear force x lever arm d/2)", d["tqz"][1], ksb * A * us * (2 * r + gap) / 2, 1e-9)
elif case == "bend":
    d = io.dump("bend.dump")
    th = 2 * (2 * math.pi / 1.0) * 100 * dt  # both spin at 2pi/period, opposite senses
    close("tqz[2]", d["tqz"][1], -knb * I * th, 1e-6)
    close("tqz[1]", d["tqz"][0], knb * I * th, 1e-6)
    assert np.all(np.abs(d["fy"]) < 1e-12), "bending must not shear"
elif case == "twist":
    d = io.dump("twist.dump")
    th = 2 * (2 * math.pi / 1.0) * 100 * dt
    close("tqx[2]", d["tqx"][1], -ksb * J * th, 1e-6)
    close("tqx[1]", d["tqx"][0], ksb * J * th, 1e-6)
elif case == "tbreak":
    ev = breaks()
    assert len(ev) == 1, ev
    assert ev[0]["mode"] == "tension", ev
    want = math.ceil(1000.5)  # first step with kn v n dt >= sigma_t
    step = int(ev[0]["step"])
    print(f"tension break at step {step}, closed form {want}")
    assert step == want
    th = io.thermo()
    assert th["nbond"][-1] == 0 and th["nten"][-1] == 1
elif case == "bbreak":
    # bending only: sigma = mcf |Mb| R / I = mcf kn R theta, theta = 2 w n dt (case_bbreak.in)
    mcf = float(sys.argv[2])
    ev = breaks()
    th = io.thermo()
    if mcf == 0.0:
        print(f"mcf 0: {len(ev)} breaks, bending up to {4500 / 1000.3:.2f} x the strength")
        assert not ev and th["nbond"][-1] == 1, "a bond broke by bending at mcf 0"
    else:
        want = math.ceil(1000.3 / mcf)
        assert len(ev) == 1, ev
        step = int(ev[0]["step"])
        print(f"bending break at step {step} (mode {ev[0]['mode']}), closed form {want}")
        assert ev[0]["mode"] == "tension" and step == want
        close("sigma at the break", float(ev[0]["sigma"]), sigt, 2.0 / 1000.3 * mcf)
elif case == "sbreak":
    pre = float(sys.argv[2]) if len(sys.argv) > 2 else 0.0
    strength = coh + knb * pre * math.tan(math.radians(phi))
    v = coh / (ksb * dt * 1000.5)
    want = math.ceil(strength / (ksb * v * dt))
    ev = breaks()
    assert len(ev) == 1, ev
    step = int(ev[0]["step"])
    print(f"shear break at step {step} (mode {ev[0]['mode']}), closed form {want}")
    assert ev[0]["mode"] == "shear"
    assert step == want
    th = io.thermo()
    assert th["nshr"][-1] == 1
elif case == "osc":
    th = io.thermo()
    first = th["Step"] <= 10000
    sep, t = th["sep"][first], th["Time"][first]
    L0 = 2 * r + gap
    u = sep - L0
    # upward zero crossings, linearly interpolated
    idx = np.where((u[:-1] < 0) & (u[1:] >= 0))[0]
    tc = t[idx] - u[idx] * (t[idx + 1] - t[idx]) / (u[idx + 1] - u[idx])
    T = np.mean(np.diff(tc))
    omega = math.sqrt(knb * A / (m / 2))
    close("period", T, 2 * math.pi / omega, 1e-3)
    E = th["KinEng"] + th["epot"]
    E0 = 0.5 * (m / 2) * 0.5**2  # relative speed 0.5 m/s
    close("initial energy", E[0], E0, 1e-3)
    drift = np.max(np.abs(E - E[0])) / E[0]
    periods = (th["Time"][-1]) * omega / (2 * math.pi)
    print(f"energy drift max |E-E0|/E0 = {drift:.2e} over {periods:.0f} periods")
    assert periods > 0.99 * float(sys.argv[2])
    assert drift < 1e-4
elif case == "rigid":
    # forces and torques of both atoms turned by +90 degrees about the axis (R v), each
    # vector to 1e-6 of its length; and it must have been a real load (not zeros)
    axis = sys.argv[2]
    b, a = io.dump("rigid_before.dump"), io.dump("rigid_after.dump")
    rot = {"x": lambda v: np.array([v[0], -v[2], v[1]]), "z": lambda v: np.array([-v[1], v[0], v[2]])}[axis]
    for atom in (0, 1):
        for name, cols in (("force", ("fx", "fy", "fz")), ("torque", ("tqx", "tqy", "tqz"))):
            vb = np.array([b[c][atom] for c in cols])
            va = np.array([a[c][atom] for c in cols])
            err = np.linalg.norm(va - rot(vb)) / np.linalg.norm(vb)
            print(f"atom {atom + 1} {name}: before {vb}, after {va}, |after - R before|/|before| = {err:.2e}")
            assert np.linalg.norm(vb) > 0 and err <= 1e-6, f"{name} of atom {atom + 1} not objective"
    # the loads include a shear force and bending about two axes (what the test is about)
    assert abs(b["fy"][1]) > 1e-3 * np.linalg.norm([b["fx"][1], b["fy"][1], b["fz"][1]])
    assert abs(b["tqy"][1]) > 0.1 * abs(b["tqz"][1]) > 0
elif case == "decay":
    # log decrement of the free decay: successive peaks x_k (parabolic interpolation of
    # the sampled maxima) of the mode's signal; delta = mean ln(x_k / x_k+1),
    # zeta = delta / sqrt(4 pi^2 + delta^2), against damp_b within 5%
    mode, zeta_set = int(sys.argv[2]), float(sys.argv[3])
    data = np.loadtxt("decay.txt")
    sig = data[:, mode]  # columns: time, vx2 (axial), wz2 (bending), wx2 (twisting)
    k = np.where((sig[1:-1] > sig[:-2]) & (sig[1:-1] >= sig[2:]) & (sig[1:-1] > 0))[0] + 1
    y0, y1, y2 = sig[k - 1], sig[k], sig[k + 1]
    peaks = y1 - 0.25 * (y0 - y2) ** 2 / (y0 - 2 * y1 + y2)
    peaks = peaks[peaks > 1e-3 * peaks[0]]  # well above round-off
    assert len(peaks) >= 4, f"only {len(peaks)} peaks"
    dec = np.log(peaks[:-1] / peaks[1:])
    delta = dec.mean()
    zeta = delta / math.sqrt(4 * math.pi**2 + delta**2)
    print(f"mode {mode}: {len(peaks)} peaks, decrements {dec.min():.5f}..{dec.max():.5f}")
    close("damping ratio", zeta, zeta_set, 0.05)
else:
    raise SystemExit(f"unknown case {case}")
print("OK")
