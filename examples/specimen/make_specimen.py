#!/usr/bin/env python3
"""Specimen maker for pair_style bond/gran: a prism or cylinder of polydisperse
spheres written as a LIGGGHTS data file (atom_style granular), read with read_data.

Grains sit on an fcc lattice whose nearest-neighbour distance is 2 r_max (touching
at the largest radius); each radius is drawn uniformly in [r_max (1 - poly), r_max]
with a fixed seed, so every gap is below 2 poly r_max and `bond_tol` >= 2 poly/(1 - poly)
bonds every lattice neighbour. Packing fraction is 0.74 x the mean (r/r_max)^3.
A lattice is reproducible and needs no settling; its regularity makes the sample
stiffer and more anisotropic than a settled random packing (see doc/pair_bond_gran.md).

usage: make_specimen.py out.data --shape prism|cylinder --width W --height H
                        --rmax R [--poly 0.1] [--seed 1] [--density 2650]
(prism: W x W x H, cylinder: diameter W, height H; base at z = 0, centred on x = y = 0)
"""
import argparse
import math
import random


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--shape", choices=["prism", "cylinder"], default="prism")
    ap.add_argument("--width", type=float, required=True)
    ap.add_argument("--height", type=float, required=True)
    ap.add_argument("--rmax", type=float, required=True)
    ap.add_argument("--poly", type=float, default=0.1)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--density", type=float, default=2650.0)
    ap.add_argument("--margin", type=float, default=0.5, help="box margin as a fraction of width")
    a = ap.parse_args()

    rmax = a.rmax
    lat = 2.0 * rmax * math.sqrt(2.0)  # fcc cube edge for nn distance 2 rmax
    basis = [(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)]
    rng = random.Random(a.seed)
    half = 0.5 * a.width
    n = int(math.ceil(a.width / lat)) + 2
    nz = int(math.ceil(a.height / lat)) + 2
    pts = []
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            for k in range(0, nz + 1):
                for b in basis:
                    x = (i + b[0]) * lat
                    y = (j + b[1]) * lat
                    z = (k + b[2]) * lat + rmax
                    if z + rmax > a.height + 1e-12:
                        continue
                    if a.shape == "prism":
                        if abs(x) + rmax > half + 1e-12 or abs(y) + rmax > half + 1e-12:
                            continue
                    else:
                        if math.hypot(x, y) + rmax > half + 1e-12:
                            continue
                    pts.append((x, y, z))
    pts.sort(key=lambda p: (p[2], p[1], p[0]))
    radii = [rmax * (1.0 - a.poly * rng.random()) for _ in pts]
    m = a.margin * a.width
    with open(a.out, "w") as fh:
        fh.write(f"LIGGGHTS data file: {a.shape} W={a.width} H={a.height} rmax={rmax} poly={a.poly} seed={a.seed}\n\n")
        fh.write(f"{len(pts)} atoms\n1 atom types\n\n")
        fh.write(f"{-half - m} {half + m} xlo xhi\n{-half - m} {half + m} ylo yhi\n")
        fh.write(f"{-m} {a.height + m} zlo zhi\n\nAtoms\n\n")
        for idx, ((x, y, z), r) in enumerate(zip(pts, radii), 1):
            fh.write(f"{idx} 1 {2 * r:.10g} {a.density:.10g} {x:.12g} {y:.12g} {z:.12g}\n")
    # extents of the grains (not of the centres), for platens that start touching
    inc = a.out.rsplit(".", 1)[0] + "_spec.in"
    with open(inc, "w") as fh:
        fh.write(f"# written by make_specimen.py with {a.out}\n")
        fh.write(f"variable spec_zlo equal {min(p[2] - r for p, r in zip(pts, radii)):.12g}\n")
        fh.write(f"variable spec_zhi equal {max(p[2] + r for p, r in zip(pts, radii)):.12g}\n")
        fh.write(f"variable spec_xlo equal {min(p[0] - r for p, r in zip(pts, radii)):.12g}\n")
        fh.write(f"variable spec_xhi equal {max(p[0] + r for p, r in zip(pts, radii)):.12g}\n")
        fh.write(f"variable spec_ylo equal {min(p[1] - r for p, r in zip(pts, radii)):.12g}\n")
        fh.write(f"variable spec_yhi equal {max(p[1] + r for p, r in zip(pts, radii)):.12g}\n")
        fh.write(f"variable spec_n equal {len(pts)}\n")
        # mean centre height of the end bands (within 2.5 rmax of the ends): the gauge
        # length of a strain measured on the grains
        zhi = max(p[2] + r for p, r in zip(pts, radii))
        zlo = min(p[2] - r for p, r in zip(pts, radii))
        top = [p[2] for p in pts if p[2] > zhi - 2.5 * rmax]
        bot = [p[2] for p in pts if p[2] < zlo + 2.5 * rmax]
        fh.write(f"variable spec_band equal {2.5 * rmax:.12g}\n")
        fh.write(f"variable spec_gauge equal {sum(top) / len(top) - sum(bot) / len(bot):.12g}\n")
    print(f"{a.out}: {len(pts)} spheres; extents in {inc}")


if __name__ == "__main__":
    main()
