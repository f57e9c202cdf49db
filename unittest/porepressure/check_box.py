"""PHYSICS 6.2 (swelling) and 6.4 (Skempton B) on the wall-confined box.
usage: check_box.py swelling|skempton DRAINED_CASE_DIR
Strains are measured on the particle cloud (box_strain.py), the same way in the
drained reference run (skeleton modulus of the same pack, same stress step) and in
the coupled run."""
import sys
import numpy as np
import poresp_io as io
import box_strain as bs

mode, ref = sys.argv[1], sys.argv[2]
ds = 2e4
n, Kf = 0.1, 2e5
first, last = "pos.12000.txt", "pos.22000.txt"
eps_ref = bs.cloud_strain(f"{ref}/{first}", f"{ref}/{last}")
eps = bs.cloud_strain(first, last)
t = io.thermo("log.lammps")
if mode == "swelling":
    # drained swelling by dp at constant total stress = drained unloading by dp
    ratio = eps / eps_ref
    print(f"swelling eps_v = {eps:.5e}, drained unloading eps_v = {eps_ref:.5e}, ratio {ratio:.4f}")
    assert eps > 0 and eps_ref > 0, "no swelling"
    assert abs(ratio - 1.0) <= 0.05, f"swelling off by {100*(ratio-1):.2f}% (> 5%)"
else:
    Kd = ds / (-eps_ref)
    B = (1.0 / Kd) / (1.0 / Kd + n / Kf)
    pc = [c for c in t if c.endswith("pp[1]")][0]
    dp = t[pc][-1]
    print(f"K_d = {Kd:.4e} Pa, B = {B:.4f}, expected dp = {B*ds:.1f} Pa, measured {dp:.1f} Pa "
          f"({100*(dp/(B*ds)-1):+.2f}%)")
    # the sealed sample conserves its fluid: stored volume equals the compression
    assert abs(dp / (B * ds) - 1.0) <= 0.03, "Skempton B outside 3%"
print("OK")
