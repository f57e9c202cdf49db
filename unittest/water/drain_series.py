"""The Terzaghi series for a column drained at depth 0 with no flow at depth H, and the
1 mm layer error of a dumped profile against it; shared by check_rigid_drain.py and
check_kc_drain.py (PHYSICS 6.5 with M -> infinity)."""
import math

import numpy as np


def undrained_fraction(depth, T, H):
    """The share of an initial excess still in place at depth (array), time factor T."""
    s = np.zeros_like(depth, dtype=float)
    for m in range(200):
        a = (2 * m + 1) * math.pi
        s += 4 / a * np.sin(a * depth / (2 * H)) * math.exp(-a * a * T / 4)
    return s


def max_layer_error(depth, p, exact, H, width=1e-3, min_count=10):
    """Largest |mean(p) - mean(exact)| over slabs of the given width below the boundary
    holding at least min_count particles."""
    err = 0.0
    for lo in np.arange(0.0, H, width):
        sel = (depth >= lo) & (depth < lo + width)
        if sel.sum() >= min_count:
            err = max(err, abs(p[sel].mean() - exact[sel].mean()))
    return err
