"""Volumetric strain of the particle cloud between two position dumps, independent of
the kernel: for an affine deformation the standard deviation of the particle
coordinates along each axis stretches with the body, so eps_v = sum_a ln(sd_a1/sd_a0).
(The walls' positions are not used: they also move by the change of the particle-wall
overlaps, a bedding error that compresses no pore space.)"""
import numpy as np
import poresp_io as io


def cloud_strain(f0, f1, axes=(0, 1, 2)):
    a, b = io.dump(f0), io.dump(f1)
    assert np.array_equal(a["id"], b["id"])
    eps = 0.0
    for ax in axes:
        c = "xyz"[ax]
        eps += np.log(np.std(b[c]) / np.std(a[c]))
    return eps


def axis_strain(f0, f1, ax):
    return cloud_strain(f0, f1, axes=(ax,))


def affine_strain(f0, f1, margin=0.0):
    """eps_v = ln det F of the least-squares affine map x1 = F x0 + t, fitted on the
    particles further than `margin` from the bounding box of the cloud at f0."""
    a, b = io.dump(f0), io.dump(f1)
    assert np.array_equal(a["id"], b["id"])
    X0 = np.column_stack([a["x"], a["y"], a["z"]])
    X1 = np.column_stack([b["x"], b["y"], b["z"]])
    lo, hi = X0.min(axis=0) + margin, X0.max(axis=0) - margin
    sel = np.all((X0 > lo) & (X0 < hi), axis=1)
    A = np.column_stack([X0[sel], np.ones(sel.sum())])
    coef, *_ = np.linalg.lstsq(A, X1[sel], rcond=None)
    F = coef[:3].T
    return float(np.log(np.linalg.det(F))), int(sel.sum())
