"""Single sphere at rest on a fixed zlo wall: force = m g, overlap = Hertz."""
import math
from sw_common import col, thermo

t = thermo()
r, g = 0.005, 9.81
E, nu = 1e8, 0.25
Estar = 1.0 / (2 * (1 - nu**2) / E)          # wall of the particle's material (default)
m = col(t, "v_m1")[-1]
assert abs(m - 2500 * 4 / 3 * math.pi * r**3) < 1e-9 * m, m
F = col(t, "f_floor[2]")[-1]
assert abs(F - m * g) < 1e-3 * m * g, (F, m * g)
delta = r - (col(t, "v_z1")[-1] - col(t, "f_floor[1]")[-1])
delta_hertz = (3 * m * g / (4 * Estar * math.sqrt(r))) ** (2.0 / 3.0)
assert abs(delta - delta_hertz) < 0.01 * delta_hertz, (delta, delta_hertz)
assert col(t, "f_floor[5]")[-1] == 1
assert abs(col(t, "f_floor[3]")[-1] - F / (0.04 * 0.04)) < 1e-9 * F / 0.0016
print("sphere_rest OK: F/mg-1 = %.2e, delta/hertz-1 = %.2e" % (F / (m * g) - 1, delta / delta_hertz - 1))
