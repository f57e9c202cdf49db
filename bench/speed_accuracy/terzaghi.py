"""Scene (a) of bench/speed_accuracy/run.py: Terzaghi consolidation in the water/rock regime.

The scene: the coarse oedometer column of the water_* tests (unittest/water/oedo_load.in,
about 1600 stiff grains, E 10 GPa, H/d about 18) at sigma0 20 MPa, with water (Kf 2.2e9),
a porous top platen at p = 0 and an impermeable base, loaded by q 2 MPa (500-step ramp; k
8e-14, 27500 steps to T = 0.53, as test water_terzaghi_coarse_q2, which runs it at
every 5). Varied, one at a time from the fix's defaults (h_over_d 1.2, every 1,
geometry_tol 0, mode coupled, diffusion explicit, force gradient): the smoothing length,
the particle resolution (the fine column, about 3200 grains, H/d about 37, at k 2e-13,
42000 steps to T = 0.5, as water_terzaghi_fine_q2), the coupling interval, geometry_tol,
diffusion implicit, mode drained and mode undrained (and every 5 with geometry_tol 0.05).
Reference: the analytic solution (Terzaghi, with the load ramp; M measured drained on the
same column at the same load, check_water_terzaghi.py). Error: the largest deviation of a
1 mm layer mean of p from it at T = 0.05, 0.2 and 0.5, in % of p0 (the chart's; the table
gives each T and the settlement's error in % of the final settlement)."""
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
WATER = os.path.join(REPO, "unittest", "water")
sys.path.insert(0, os.path.join(REPO, "unittest"))
sys.path.insert(0, os.path.join(REPO, "examples", "terzaghi"))
import terzaghi_case as tc  # noqa: E402

KEY = "a"
HEADING = "## Scene (a): Terzaghi consolidation (stiff grains, water)"
TITLE = "(a) Terzaghi consolidation (stiff grains, water, q 2 MPa)"
YLABEL = "largest 1 mm layer error of p at T = 0.05, 0.2, 0.5 [% of p0]"
DEFAULT_LABEL = "coarse, h/d 1.2, every 1, explicit, coupled"
RUNTIME = "its runs take 750 CPU seconds: 12.5 min one at a time, measured"
COLUMNS = ["column", "h_over_d", "every", "geometry_tol", "diffusion", "mode",
           "p error at T 0.05 / 0.2 / 0.5 [% p0]", "largest [% p0]", "settlement error, largest [% final]"]
NCELLS = 3
Q = 2e6
COLUMN = {  # pack (ctest case folder), permeability, coupled steps
    "coarse": ("pp_oedo_prep", 8e-14, 27500),
    "fine": ("pp_oedo_prep_fine", 2e-13, 42000),
}
# name: (column, h_over_d, every, geometry_tol, diffusion, mode)
VARIANTS = {
    "default": ("coarse", 1.2, 1, 0, "explicit", "coupled"),
    "h1.0": ("coarse", 1.0, 1, 0, "explicit", "coupled"),
    "h1.5": ("coarse", 1.5, 1, 0, "explicit", "coupled"),
    "h2.0": ("coarse", 2.0, 1, 0, "explicit", "coupled"),
    "fine": ("fine", 1.2, 1, 0, "explicit", "coupled"),
    "every2": ("coarse", 1.2, 2, 0, "explicit", "coupled"),
    "every5": ("coarse", 1.2, 5, 0, "explicit", "coupled"),
    "every10": ("coarse", 1.2, 10, 0, "explicit", "coupled"),
    "every20": ("coarse", 1.2, 20, 0, "explicit", "coupled"),
    "gtol0.05": ("coarse", 1.2, 1, 0.05, "explicit", "coupled"),
    "every5_gtol0.05": ("coarse", 1.2, 5, 0.05, "explicit", "coupled"),
    "implicit": ("coarse", 1.2, 1, 0, "implicit", "coupled"),
    "implicit_every5": ("coarse", 1.2, 5, 0, "implicit", "coupled"),
    "implicit_every20": ("coarse", 1.2, 20, 0, "implicit", "coupled"),
    "drained": ("coarse", 1.2, 1, 0, "explicit", "drained"),
    "undrained": ("coarse", 1.2, 1, 0, "explicit", "undrained"),
}
ORDER = sorted(VARIANTS, key=lambda n: -{"fine": 3, "h2.0": 2, "h1.5": 1}.get(n, 0))  # the long runs first


def setting_cells(name):
    return [str(v) for v in VARIANTS[name]]


def _deck(a, d, column):
    """A fresh run folder with the deck, the stiff materials and the column's pack."""
    restart = os.path.join(a.cases, COLUMN[column][0], "oedo.restart")
    if not os.path.exists(restart):
        sys.exit(f"missing {restart}: run `cd build && ctest -R '^pp_oedo_prep(_fine)?$'` first")
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    for f in (os.path.join(WATER, "oedo_load.in"), os.path.join(WATER, "materials_stiff.inc"), restart):
        shutil.copy(f, d)
    return [a.exe, "-in", "oedo_load.in", "-log", "log.lammps", "-screen", "screen.txt", "-var", "q", str(Q)]


def prepare(a, out, timed):
    """The drained runs that measure M (as tests water_oedo_drained_{coarse,fine}_q2)."""
    for column in COLUMN:
        d = os.path.join(out, "drained_M_" + column)
        if os.path.exists(os.path.join(d, "log.lammps")) and "Total wall time" in open(
                os.path.join(d, "log.lammps"), errors="replace").read():
            continue
        rc = timed(_deck(a, d, column) + ["-var", "coupled", "0", "-var", "nrun", "4000"], d)
        print(f"scene a drained_M_{column}: exit {rc}", flush=True)


def command(a, out, name):
    column, hod, every, gtol, diff, mode = VARIANTS[name]
    _, perm, nrun = COLUMN[column]
    extra = (f"diffusion {diff} " if diff != "explicit" else "") + (f"mode {mode}" if mode != "coupled" else "")
    return _deck(a, os.path.join(out, name), column) + [
        "-var", "coupled", "1", "-var", "perm", str(perm), "-var", "nrun", str(nrun), "-var", "Kf", "2.2e9",
        "-var", "n0", "0.39", "-var", "every", str(every), "-var", "hod", str(hod), "-var", "gtol", str(gtol),
        "-var", "ndump", "250", "-var", "ki", "0.003", "-var", "ppextra", extra.strip()]


def results(out, runinfo):
    """name: runinfo(folder) (cpu, wall, error: the ERROR line or None) with err (fraction) and
    the result cells"""
    res = {}
    for name in VARIANTS:
        d = os.path.join(out, name)
        if not os.path.exists(os.path.join(d, "time.txt")):
            continue  # not run
        r = runinfo(d)
        if r["error"] is None:
            tc.Q, tc.KF, tc.NRAMP = Q, 2.2e9, 500
            tc.DT = [float(ln.split()[1]) for ln in open(os.path.join(d, "log.lammps"), errors="replace")
                     if ln.startswith("timestep")][-1]
            try:
                e = tc.Case(os.path.join(out, "drained_M_" + VARIANTS[name][0]), d).errors(d)
            except (ValueError, IndexError, KeyError) as x:
                r["error"] = f"no result ({x})"
            else:
                p, s = [100 * x[1] for x in e], [100 * x[2] for x in e]
                r["err"] = max(p) / 100
                r["cells"] = [" / ".join(f"{x:.2f}" for x in p), f"{max(p):.2f}", f"{max(s):.2f}"]
        res[name] = r
    return res
