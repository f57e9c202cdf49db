"""Scene (b) of bench/speed_accuracy/run.py: the undrained triaxial peak strength.

The scene: the rig prism (459 grains, default bonds: it compacts up to its peak) sealed in
six walls (examples/triaxial/sealed.inc: water, no flux; k 1e-12, so the pressure evens out
inside), total sigma3 10 MPa, p0 5 MPa, loaded at erate 2 to its post-peak drop. The
undrained peak (25.8 MPa against 37.9 drained) is what the fix decides. Varied, one at a
time from the fix's defaults (h_over_d 1.2, every 1, geometry_tol 0, mode coupled, force
gradient): the smoothing length, the coupling interval, geometry_tol and mode undrained
(and three pairs). Reference: the finest run (every 1, h_over_d 1.5). The particle
resolution is not varied: a finer specimen is a different rock (its own strength), so it
has no common reference here. Error: |peak q - reference| / reference."""
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "examples", "specimen"))
import rigs  # noqa: E402

KEY = "b"
HEADING = "## Scene (b): undrained triaxial peak (sealed rig, water)"
TITLE = "(b) undrained triaxial peak (sealed rig, water)"
YLABEL = "|peak q - reference| / reference [%] (0.01% floor)"
DEFAULT_LABEL = "h/d 1.2, every 1, coupled"
RUNTIME = "its runs take 690 CPU seconds: about 12 min one at a time on an idle core"
REFERENCE = "ref_h1.5_e1"
COLUMNS = ["h_over_d", "every", "geometry_tol", "mode", "peak q [MPa]", "error vs reference [%]",
           "mean p at the peak [MPa]"]
NCELLS = 3  # result cells

# name: (h_over_d, every, geometry_tol, mode)
VARIANTS = {
    "ref_h1.5_e1": (1.5, 1, 0, "coupled"),
    "default": (1.2, 1, 0, "coupled"),
    "h1.0": (1.0, 1, 0, "coupled"),
    "h2.0": (2.0, 1, 0, "coupled"),
    "every2": (1.2, 2, 0, "coupled"),
    "every5": (1.2, 5, 0, "coupled"),
    "every10": (1.2, 10, 0, "coupled"),
    "gtol0.05": (1.2, 1, 0.05, "coupled"),
    "every5_gtol0.05": (1.2, 5, 0.05, "coupled"),
    "undrained": (1.2, 1, 0, "undrained"),
    "undrained_every5": (1.2, 5, 0, "undrained"),
    "undrained_every5_gtol0.05": (1.2, 5, 0.05, "undrained"),
}
ORDER = sorted(VARIANTS, key=lambda n: VARIANTS[n][1])  # the slow every-1 runs first


def setting_cells(name):
    return [str(v) for v in VARIANTS[name]]


def prepare(a, out, timed):
    """Nothing to prepare: the prism is ctest's (specimen_make_rigprism)."""


def command(a, out, name):
    hod, every, gtol, mode = VARIANTS[name]
    spec = os.path.join(a.cases, "specimen_make_rigprism")
    tri = os.path.join(REPO, "examples", "triaxial")
    return [a.exe, "-in", os.path.join(tri, "triaxial.in"), "-log", "log.lammps", "-screen", "screen.txt",
            "-var", "data", os.path.join(spec, "prism.data"), "-var", "spec", os.path.join(spec, "prism_spec.in"),
            "-var", "sig3", "1e7", "-var", "p0", "5e6", "-var", "fluid", os.path.join(tri, "sealed.inc"),
            "-var", "every", str(every), "-var", "mode", mode, "-var", "ppextra", f"h_over_d {hod} geometry_tol {gtol}"]


def results(out, runinfo):
    """name: runinfo(folder) (cpu, wall, error: the ERROR line or None) with err (fraction) and
    the result cells"""
    raw = {}
    for name in VARIANTS:
        d = os.path.join(out, name)
        if not os.path.exists(os.path.join(d, "time.txt")):
            continue  # not run
        r = runinfo(d)
        m = None
        log = os.path.join(d, "log.lammps")
        for ln in open(log, errors="replace"):
            m = re.match(r"rig: peak q ([0-9.eE+-]+) Pa at step (\d+)", ln) or m
        if r["error"] is None and m:
            # the rig's peak (at its chunk ends, as it decides the post-peak drop), not the
            # largest thermo row: a transient spike between chunks is no strength
            th = rigs.thermo(log)
            k = int(np.argmin(np.abs(th["Step"] - int(m.group(2)))))
            r.update(peak=float(m.group(1)), p_peak=float(th["pp[1]"][k]))
        elif r["error"] is None:
            r["error"] = "no peak"
        raw[name] = r
    ref = raw[REFERENCE]["peak"]
    for r in raw.values():
        if r["error"] is None:
            r["err"] = abs(r["peak"] / ref - 1)
            r["cells"] = [f"{r['peak'] / 1e6:.3f}", f"{100 * r['err']:.2f}", f"{r['p_peak'] / 1e6:.2f}"]
    return raw
