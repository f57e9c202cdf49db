"""Cavitation in the sealed water box (box_cavitation.in), from the thermo rows:
1. per grain, in the dumps: a grain with a cavity (column 12) is at p_cav = 0 (1e-9 of
   p0), and no grain is below p_cav;
2. at the unloaded hold there is a cavity, at the end none (the reload filled it);
3. the stored fluid (f_pp[9] = sum Omega^ (S_s (p - p_ref) - c)) follows the strain source:
   its change equals -alpha V_box times the mean DEM strain change (f_pp[12]) within 3%
   (V_box for sum Omega^ and the mean for the weighted one);
4. after the cavity has vanished p rises again with the fluid's undrained stiffness:
   d(mean p) / d(mean DEM strain) = -K_f / n within 2%, as on the first loading (the
   sample's B differs: its skeleton reloads stiffer after the unloading).
usage: check_cavitation.py P0 KF N0"""
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import poresp_io as io  # noqa: E402

p0, Kf, n0 = (float(a) for a in sys.argv[1:4])
t = io.thermo("log.lammps")
col = lambda s: t[[c for c in t if c.endswith(s)][0]]
s = t["v_s"] if "v_s" in t else t["s"]
pmean, fluid, cav, eps, V = col("pp[1]"), col("pp[9]"), col("pp[11]"), col("pp[12]"), col("Vbox")
with_cav = cav > 1e-3 * cav.max()
print(f"{len(s)} rows; largest cavity {cav.max():.4g} m^3; rows with a cavity {with_cav.sum()}")
assert with_cav.sum() >= 10, "the unloading did not cavitate"
ngr = 0
for f in glob.glob("cav.*.txt"):
    d = io.dump(f)
    p, c = d["f_pp[1]"], d["f_pp[12]"]
    assert np.all(p >= 0.0), f"a grain below p_cav in {f}"
    assert np.all(np.abs(p[c > 0]) <= 1e-9 * p0), f"a grain with a cavity above p_cav in {f}"
    ngr += (c > 0).sum()
print(f"grain-dumps with a cavity: {ngr}, all at p_cav")
assert ngr > 0
hold = (s == s.min())
assert np.all(cav[hold] > 0), "no cavity at the unloaded hold"
assert cav[-1] == 0.0, "the reload did not fill the cavity"
dfl = fluid - fluid[0]
dsrc = -V[0] * (eps - eps[0])
big = np.abs(dsrc) > 0.2 * np.abs(dsrc).max()
ratio = dfl[big] / dsrc[big]
print(f"stored fluid change / (-V eps): {ratio.min():.4f} .. {ratio.max():.4f}")
assert np.all(np.abs(ratio - 1) <= 0.03), "the stored fluid does not follow the strain"
kfl = -Kf / n0
first = slice(0, 5)  # the first loading (the first 400 steps, before p_cav)
k0 = np.polyfit(eps[first], pmean[first], 1)[0]
last_cav = np.nonzero(cav > 0)[0].max()  # the last row where any grain has a cavity
rise = np.arange(len(s)) > last_cav + 1
k1 = np.polyfit(eps[rise], pmean[rise], 1)[0]
print(f"dp/deps: first loading {k0:.4g} Pa ({100 * (k0 / kfl - 1):+.2f}% of -K_f/n), after the cavity filled "
      f"{k1:.4g} Pa ({100 * (k1 / kfl - 1):+.2f}%)")
assert rise.sum() >= 4, "too few rows after the refill"
assert abs(k0 / kfl - 1) <= 0.02 and abs(k1 / kfl - 1) <= 0.02, "p does not rise with the undrained stiffness"
print("OK")
