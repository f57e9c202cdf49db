"""Same field on different rank counts: compares the named dump columns of one
case folder against another, particle by particle (sorted by id).
usage: compare_fields.py REF_DIR DUMP_FILE REL_TOL col [col ...]
A col of comma-separated names (e.g. the components of a vector) is compared with one
scale, the largest value over all of them: a component that is zero up to round-off
(the force across a 1D flow) is then not measured against its own noise."""
import sys
import numpy as np
import poresp_io as io

ref_dir, fname, tol = sys.argv[1], sys.argv[2], float(sys.argv[3])
cols = sys.argv[4:]
def by_position(d):
    # create_atoms numbers particles by rank, so match them by position
    key = np.lexsort((np.round(d["z"], 9), np.round(d["y"], 9), np.round(d["x"], 9)))
    return {c: v[key] for c, v in d.items()}


a = by_position(io.dump(f"{ref_dir}/{fname}"))
b = by_position(io.dump(fname))
for c in ("x", "y", "z"):
    assert np.max(np.abs(a[c] - b[c])) < 1e-9, "different particle positions"
for group in cols:
    names = group.split(",")
    scale = max(max(np.max(np.abs(a[c])) for c in names), 1e-300)
    for c in names:
        err = np.max(np.abs(a[c] - b[c])) / scale
        print(f"{c}: max relative difference {err:.3e} (tolerance {tol:g})")
        assert err <= tol, f"{c} differs by {err:.3e} > {tol:g}"
print("OK")
