"""Restart: the continued run equals the uninterrupted one (pressure, porosity, Omega)."""
import numpy as np
import poresp_io as io

a, b = io.dump("full.400.txt"), io.dump("cont.400.txt")
assert np.array_equal(a["id"], b["id"])
assert np.max(np.abs(a["f_pp[1]"] - 1e5)) > 1e5, "pressure did not evolve: the test would be empty"
for c in ("f_pp[1]", "f_pp[2]", "f_pp[3]"):
    err = np.max(np.abs(a[c] - b[c])) / np.max(np.abs(a[c]))
    print(f"{c}: max relative difference {err:.3e}")
    assert err < 1e-12, f"{c} differs after restart"
print("OK")
