#!/usr/bin/env python3
"""Quasi-static E and nu of a bonded specimen from modulus.in (two stress-servo stages).
In each stage the mean over its last quarter is the equilibrium (the stress must be at its
target within 1% and steady: spread of the strain within the window <= 2% of the
stage-to-stage strain change). No bond may break (the measurement is elastic).
Writes modulus.txt: E nu contacts_at_s2 bonds for check_scaling.py."""
import numpy as np
import poresp_io as io

th = io.thermo("log.lammps")
th["lat"] = 1.0 - th["wid"] / th["wid"][0]
stages = []
for S in np.unique(th["S"]):
    k = np.nonzero(th["S"] == S)[0]
    w = k[len(k) * 3 // 4:]
    stages.append((S, th["stress"][w], th["strain"][w], th["lat"][w], th["ncont"][w[-1]]))
assert len(stages) == 2, "expected two stress stages"
(s1, sg1, e1, l1, _), (s2, sg2, e2, l2, nc2) = stages
de = e2.mean() - e1.mean()
for S, sg, e in ((s1, sg1, e1), (s2, sg2, e2)):
    print(f"stage {S:.3g} Pa: stress {sg.mean():.5g} Pa, strain {e.mean():.6g} (spread {np.ptp(e):.3g})")
    assert abs(sg.mean() - S) <= 0.01 * S, "platen stress not at its target"
    assert np.ptp(e) <= 0.02 * abs(de), "specimen not at rest in the measuring window"
E = (sg2.mean() - sg1.mean()) / de
nu = (l2.mean() - l1.mean()) / de * -1.0
assert th["nbrk"][-1] == 0, f"{th['nbrk'][-1]:.0f} bonds broke during an elastic measurement"
print(f"E = {E:.6g} Pa, nu = {nu:.4f}, bonds {th['nbond'][-1]:.0f}, contacts at s2 {nc2:.0f}")
open("modulus.txt", "w").write(f"{E:.10g} {nu:.6g} {nc2:.0f} {th['nbond'][-1]:.0f}\n")
print("OK")
