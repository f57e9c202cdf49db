#!/usr/bin/env python3
"""The UCS rig (examples/ucs/ucs.in, ucs_lammps.in) against a reference run of the same
specimen: both runs ended at their post-peak drop, and the peak axial stress of this run is
within TOL (relative) of the reference's. usage: check_ucs_peak.py REF_DIR TOL"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "specimen"))
import rigs  # noqa: E402

ref, tol = sys.argv[1], float(sys.argv[2])
peaks = []
for d in (".", ref):
    log = os.path.join(d, "log.lammps")
    th = rigs.thermo(log)
    k = int(np.argmax(th["stress"]))
    assert rigs.stopped_at_drop(log), f"{d}: the run did not end at its post-peak drop"
    peaks.append(th["stress"][k])
    print(f"{d}: peak {th['stress'][k]:.10g} Pa at step {th['Step'][k]:.0f}, {th['nten'][-1] + th['nshr'][-1]:.0f} breaks")
rel = peaks[0] / peaks[1] - 1
print(f"peak relative to the reference: {rel:+.3e} (tol {tol})")
assert abs(rel) <= tol, f"UCS differs from the reference by more than {tol}"
print("OK")
