#!/usr/bin/env python3
"""Rolling resistance of one unbonded Hertz contact (rolling.in): the couple on each
sphere is mu_r R* F_n, F_n = 4/3 Y* sqrt(R*) delta^1.5, against the relative rolling
rate, zero with mu_r = 0. Constants repeat rolling.in on purpose."""
import math
import sys

import numpy as np
import poresp_io as io

mu_r = float(sys.argv[1])
r, delta, E, nu = 1.0e-3, 1.0e-6, 1e9, 0.25
Rs = r / 2
Ys = E / (2 * (1 - nu * nu))
Fn = 4.0 / 3.0 * Ys * math.sqrt(Rs) * delta**1.5
Mr = mu_r * Rs * Fn


def close(name, got, want, rtol, atol=1e-30):
    err = abs(got - want) / max(abs(want), atol)
    print(f"{name}: got {got:.9g} want {want:.9g} rel.err {err:.2e} (tol {rtol})")
    assert err <= rtol, name


for fname, sgn in (("roll_pos.dump", 1.0), ("roll_neg.dump", -1.0)):
    d = io.dump(fname)
    close(f"{fname} fx[1] (Hertz)", d["fx"][0], -Fn, 1e-6)
    if mu_r == 0.0:
        assert np.all(np.abs(d["tqz"]) < 1e-15), d["tqz"]
        print(f"{fname}: no rolling torque with mu_r = 0")
    else:
        # atom 2 spins +z (sgn): the couple on it opposes, the one on atom 1 follows
        close(f"{fname} tqz[2]", d["tqz"][1], -sgn * Mr, 1e-6)
        close(f"{fname} tqz[1]", d["tqz"][0], sgn * Mr, 1e-6)
    assert np.all(np.abs(d["tqx"]) < 1e-15) and np.all(np.abs(d["tqy"]) < 1e-15)
print("OK")
