"""PHYSICS 6.3: 1D diffusion through a fixed pack. Asserts the profile error at
three times is <= 2% of the pressure step, and that the sealed far end holds."""
import math
import sys
import poresp_io as io

d, p0, pb = 1e-3, 1e5, 2e6
k, mu, n, Kf = 1e-15, 1e-3, 0.1, 2.2e9
D = (k / mu) / (n / Kf)
x0 = 3.0 * d            # last drained layer
dt = 1e-5
worst = 0.0
for step in (50, 150, 400):
    t = step * dt
    a = io.dump(f"dump.{step}.txt")
    err = 0.0
    for x, p in zip(a["x"], a["f_pp[1]"]):
        if x <= x0 + 1e-9:
            assert abs(p - pb) < 1e-9 * pb, "drained particle not held at p_b"
            continue
        exact = p0 + (pb - p0) * math.erfc((x - x0) / (2.0 * math.sqrt(D * t)))
        err = max(err, abs(p - exact) / (pb - p0))
    print(f"t = {t:.2e} s  sqrt(Dt) = {math.sqrt(D*t)*1e3:.2f} mm  max error = {100*err:.3f} % of step")
    worst = max(worst, err)
    assert err <= 0.02, f"profile error {err:.4f} > 2% at t = {t}"
# the far end must not have felt the step yet (semi-infinite assumption holds)
a = io.dump("dump.400.txt")
far = max(a["x"])
pfar = [p for x, p in zip(a["x"], a["f_pp[1]"]) if x > far - 0.5 * d]
assert max(abs(p - p0) for p in pfar) < 1e-3 * (pb - p0), "far end disturbed: domain too short"
print(f"OK worst {100*worst:.3f} %")
