#!/usr/bin/env python3
"""Scales a specimen of examples/specimen/make_specimen.py geometrically: positions, radii,
box and the lengths of its _spec.in file by a factor, densities unchanged. A mechanically
similar specimen (bond/gran and Hertz contacts give the same stresses at the same strains),
for size scaling: drainage length L x factor at the same grain count.

usage: scale_specimen.py IN.data OUT.data FACTOR   (IN_spec.in -> OUT_spec.in alongside)
"""
import os
import sys

LENGTHS = ("spec_xlo", "spec_xhi", "spec_ylo", "spec_yhi", "spec_zlo", "spec_zhi", "spec_band",
           "spec_gauge", "spec_rmin", "spec_rmax", "spec_dmean", "spec_t2d")


def spec_path(data):
    stem, _ = os.path.splitext(data)
    return stem + "_spec.in"


def main():
    src, dst, f = sys.argv[1], sys.argv[2], float(sys.argv[3])
    out, atoms = [], False
    for ln in open(src):
        w = ln.split()
        if len(w) == 4 and w[2].endswith("lo") and w[3].endswith("hi"):
            ln = f"{float(w[0]) * f:.12g} {float(w[1]) * f:.12g} {w[2]} {w[3]}\n"
        elif w[:1] == ["Atoms"]:
            atoms = True
        elif atoms and len(w) == 7:  # id type diameter density x y z
            ln = " ".join(w[:2] + [f"{float(w[2]) * f:.12g}", w[3]] + [f"{float(v) * f:.15g}" for v in w[4:]]) + "\n"
        out.append(ln)
    open(dst, "w").write("".join(out))
    spec = []
    for ln in open(spec_path(src)):
        w = ln.split()
        if len(w) == 4 and w[0] == "variable" and w[1] in LENGTHS:
            ln = f"variable {w[1]} {w[2]} {float(w[3]) * f:.12g}\n"
        spec.append(ln)
    spec.append(f"# scaled by {f:g} by tools/scale_specimen.py\n")
    open(spec_path(dst), "w").write("".join(spec))


if __name__ == "__main__":
    main()
