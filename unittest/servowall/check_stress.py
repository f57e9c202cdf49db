"""Stress-controlled zhi wall: the stress settles within 1% of the target and follows
the equal-style target when it steps (5e4 -> 1e5 Pa at step 20000). With
'--compare DIR' the final wall position must equal that of the run in DIR
(another rank count) within 1e-6 relative."""
import os
import sys
import numpy as np
from sw_common import col, thermo

t = thermo()
step = col(t, "step") if "step" in t else col(t, "Step")
s = col(t, "f_top[3]")
target = col(t, "v_S")
for lo, hi, S in ((15000, 20000, 5e4), (35000, 40001, 1e5)):
    sel = (step >= lo) & (step < hi)
    assert sel.sum() > 10, sel.sum()
    assert np.all(target[sel] == S), target[sel]
    rel = np.abs(s[sel] / S - 1)
    assert rel.max() < 0.01, (lo, hi, rel.max())
    # the zlo wall carries the same load in equilibrium (no gravity): force balance
    floor = col(t, "f_floor[3]")[sel]
    assert np.abs(floor.mean() / S - 1) < 0.01, (floor.mean(), S)
    print(f"steps {lo}-{hi}: target {S:g} Pa, max |stress/target - 1| = {rel.max():.2e}")
assert col(t, "f_top[5]")[-1] >= 5
if "--compare" in sys.argv:
    other = sys.argv[sys.argv.index("--compare") + 1]
    t1 = thermo(os.path.join(other, "log.lammps"))
    x_this, x_other = col(t, "f_top[1]")[-1], col(t1, "f_top[1]")[-1]
    rel = abs(x_this / x_other - 1)
    assert rel < 1e-6, (x_this, x_other, rel)
    print(f"final wall position {x_this:.15g} vs {x_other:.15g} ({other}): rel diff {rel:.2e}")
