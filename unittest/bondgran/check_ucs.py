#!/usr/bin/env python3
"""Checks of the bonded UCS sample (ucs.in).
  fail                 : a peak, a post-peak drop below 80% of it, breaks in tension AND shear
  same <ref_dir>       : peak stress within 1% and breaks within 2% of the run in ref_dir
  restart <ref_dir>    : a run continued from a restart matches the uninterrupted run
                         (peak 1%, breaks 2%, and the thermo rows it shares to 1e-4 before the peak;
                         the continuation runs on 2 ranks, the reference on 1)
  modulus              : prints E (written to modulus.txt) for check_scaling.py
"""
import sys

import numpy as np
import poresp_io as io


def summary(log):
    th = io.thermo(log)
    k = int(np.argmax(th["stress"]))
    return th, th["stress"][k], th["nten"][-1] + th["nshr"][-1]


def modulus(th):
    """Least-squares slope of stress vs grain strain while fewer than 1% of the bonds
    have broken (a few break early where the platens seat), between 30% and 90% of
    the stress reached by then (above the seating toe)."""
    pre = th["nten"] + th["nshr"] < 0.01 * th["nbond"][0]
    smax = th["stress"][pre].max()
    sel = pre & (th["stress"] > 0.3 * smax) & (th["stress"] < 0.9 * smax)
    assert sel.sum() >= 3, "too few elastic points"
    return np.polyfit(th["strain"][sel], th["stress"][sel], 1)[0]


mode = sys.argv[1]
th, peak, nb = summary("log.lammps")
print(f"peak stress {peak:.6g} Pa, breaks {nb:.0f} (tension {th['nten'][-1]:.0f}, shear {th['nshr'][-1]:.0f})")
if mode == "fail":
    k = int(np.argmax(th["stress"]))
    assert k < len(th["stress"]) - 1 and th["stress"][k + 1:].min() < 0.8 * peak, "no post-peak softening"
    assert th["nten"][-1] > 0 and th["nshr"][-1] > 0, "need both tensile and shear breaks"
    print(f"E (grain strain) = {modulus(th):.4g} Pa")
elif mode in ("same", "restart"):
    ref, rpeak, rnb = summary(sys.argv[2] + "/log.lammps")
    print(f"reference: peak {rpeak:.6g} Pa, breaks {rnb:.0f}")
    assert abs(peak - rpeak) <= 0.01 * rpeak, "peak stress differs by more than 1%"
    assert abs(nb - rnb) <= 0.02 * rnb, "number of breaks differs by more than 2%"
    if mode == "restart":
        common = np.intersect1d(th["Step"], ref["Step"])
        steps_before = common[common <= ref["Step"][int(np.argmax(ref["stress"]))]]
        assert len(steps_before) >= 2, "no shared steps"
        for s in steps_before:
            a = th["stress"][th["Step"] == s][0]
            b = ref["stress"][ref["Step"] == s][0]
            assert abs(a - b) <= 1e-4 * abs(b) + 1e-3, f"step {s}: {a} vs {b}"
        print(f"{len(steps_before)} shared pre-peak rows agree to 1e-4 (run on another rank count)")
elif mode == "modulus":
    E = modulus(th)
    print(f"E = {E:.6g} Pa")
    open("modulus.txt", "w").write(f"{E:.10g}\n")
print("OK")
