"""surface_scale (box_surface_scale.in): a fixed traction scale 2C doubles every grain's
fluid force against C (relative to the largest force, 1e-9), and the thermo reports the
scale given; C, the mean diagonal of the automatic matrix, gives the automatic forces
within 2% of the largest (the matrix's anisotropy)."""
import numpy as np
import poresp_io as io


def forces(name):
    d = io.dump(name)
    return d["id"], np.stack([d["f_pp[5]"], d["f_pp[6]"], d["f_pp[7]"]], axis=1)


ia, Fa = forces("force_auto.txt")
i1, F1 = forces("force_fixed1.txt")
i2, F2 = forces("force_fixed2.txt")
assert np.array_equal(ia, i1) and np.array_equal(ia, i2)
scale = np.abs(Fa).max()
lin = np.abs(F2 - 2.0 * F1).max() / scale
iso = np.abs(F1 - Fa).max() / scale
t = io.thermo("log.lammps")
col = [c for c in t if c.endswith("pp[10]")][0]
c_auto, c1, c2 = t[col][0], t[col][1], t[col][2]
print(f"largest |F| {scale:.4g} N; max |F(2C) - 2 F(C)| / max|F| = {lin:.3g}; max |F(C) - F(auto)| / max|F| = "
      f"{iso:.3g}; thermo scale {c_auto:.6g}, {c1:.6g}, {c2:.6g}")
assert scale > 0.0
assert lin < 1e-9, "the fluid force is not linear in surface_scale"
assert abs(c1 / c_auto - 1.0) < 1e-9 and abs(c2 / c_auto - 2.0) < 1e-9, "thermo does not report the scale given"
assert iso < 0.02, "a fixed scale equal to the automatic mean is far from the automatic traction"
print("OK")
