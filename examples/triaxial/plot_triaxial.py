#!/usr/bin/env python3
"""Curves of examples/triaxial (log.lammps) -> triaxial.png and results.txt.
Strains are taken relative to the end of the hydrostatic stage (start of axial loading);
E and nu are the tangent values at 50% of the peak deviatoric stress q = sigma1 - sigma3."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "specimen"))
import rigs  # noqa: E402

log = sys.argv[1] if len(sys.argv) > 1 else "log.lammps"
full = rigs.thermo(log)
k0 = int(np.nonzero(full["stage"] == 2)[0][0]) - 1  # last row of the hydrostatic stage
load = {c: v[k0:] for c, v in full.items()}
load["q"] = load["s1"] - load["s3"]
th = rigs.until_failure(load, key="q")
q = th["q"]
ea, el, ev = rigs.strains(th)
c = rigs.constants(q, ea, el)
s3 = th["s3"][c["kpeak"]]
target = th["conf"][c["kpeak"]]
nt, ns = full["nten"][-1], full["nshr"][-1]
res = (f"sigma3 target = {target:.4g} Pa, measured on the side walls at the peak = {s3:.4g} Pa\n"
       f"E = {c['E']:.4g} Pa\nnu = {c['nu']:.4f}\npeak deviatoric stress q = {c['peak']:.4g} Pa\n"
       f"peak sigma1 = {c['peak'] + s3:.4g} Pa\naxial strain at failure = {c['eps_peak']:.4g}\n"
       f"bonds {full['nbond'][0]:.0f}, broken: tension {nt:.0f}, shear {ns:.0f}\n")
open("results.txt", "w").write(res)
print(res, end="")
rigs.plot("triaxial.png", f"Triaxial, $\\sigma_3$ = {target / 1e6:.3g} MPa (pair_style bond/gran)", q, ea, el,
          ev, c, ylabel="deviatoric stress $q = \\sigma_1 - \\sigma_3$ [MPa]",
          extra=f"$\\sigma_3$ at peak = {s3 / 1e6:.2f} MPa\nbreaks: {nt:.0f} tension, {ns:.0f} shear")
print("wrote triaxial.png, results.txt")
