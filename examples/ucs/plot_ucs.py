#!/usr/bin/env python3
"""Stress-strain curves of examples/ucs (log.lammps) -> ucs.png and results.txt
(E, nu, UCS, axial strain at failure, breaks by mode)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "specimen"))
import rigs  # noqa: E402

log = sys.argv[1] if len(sys.argv) > 1 else "log.lammps"
full = rigs.thermo(log)
th = rigs.until_failure(full)
s = th["stress"]
ea, el, ev = rigs.strains(th)
c = rigs.constants(s, ea, el)
nt, ns = full["nten"][-1], full["nshr"][-1]
res = (f"E = {c['E']:.4g} Pa\nnu = {c['nu']:.4f}\nUCS = {c['peak']:.4g} Pa\n"
       f"axial strain at failure = {c['eps_peak']:.4g}\n"
       f"bonds {th['nbond'][0]:.0f}, broken: tension {nt:.0f}, shear {ns:.0f}\n")
open("results.txt", "w").write(res)
print(res, end="")
rigs.plot("ucs.png", "UCS, bonded prism (pair_style bond/gran)", s, ea, el, ev, c,
          extra=f"breaks: {nt:.0f} tension, {ns:.0f} shear")
print("wrote ucs.png, results.txt")
