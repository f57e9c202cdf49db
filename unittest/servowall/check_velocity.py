"""Velocity wall: position = X0 + sum_k V(k) dt exactly (k = steps taken so far).
argv: 'first' (constant V from X0) or 'restart' (continuation, V switches at 4000)."""
import sys
import numpy as np
from sw_common import col, thermo

phase = sys.argv[1] if len(sys.argv) > 1 else "first"
t = thermo()
step = col(t, "step") if "step" in t else col(t, "Step")
pos = col(t, "f_top[1]")
x0, dt = 0.00845, 1e-6
if phase == "first":
    expect = x0 - 0.05 * step * dt
    assert step[0] == 0 and step[-1] == 3000, step
else:
    n_down = np.minimum(step, 3999)
    n_up = np.maximum(step - 3999, 0)
    expect = x0 - 0.05 * n_down * dt + 0.05 * n_up * dt
    assert step[0] == 3000 and step[-1] == 5000, step
    # the velocity column follows the variable
    vel = col(t, "f_top[4]")
    assert np.all(vel[step >= 4000] == 0.05) and np.all(vel[(step > 3000) & (step < 4000)] == -0.05), vel
err = np.max(np.abs(pos - expect))
assert err < 1e-13, (err, pos[np.argmax(np.abs(pos - expect))])
if phase == "first":
    assert np.max(col(t, "f_top[5]")) > 0 and np.max(col(t, "f_top[2]")) > 0, "wall never touched"
print(f"velocity wall {phase} OK: max |x - x_exact| = {err:.2e} m")
