#!/usr/bin/env python3
"""Brace & Martin scaling on the saturated triaxial rig: the drained-undrained transition
moves with kappa/L^2 = k/(mu L^2), i.e. it sits at one Pi = erate L^2 S_s mu / k.

The jacketed rig of examples/triaxial (rate.inc: drained end platens, L = H/2; sigma3 10 MPa,
p0 5 MPa, water) is loaded to an axial strain EPS (1e-3) in three series, each over about
four decades of Pi: permeability k (L 5 mm), viscosity mu (L 5 mm), and size (the rig prism
scaled x10 by tools/scale_specimen.py, L 50 mm, erate / 10 to keep the inertial number).
At EPS, eta_p = (p - p0)/(p_u - p0) and eta_q = (q - q_d)/(q_u - q_d), with p_u, q_u of
mode undrained and q_d of mode drained on the same specimen, run from drained (0) to
undrained (1); the prediction is one curve of each against Pi for all three series. Pi_c,
where eta = 1/2, is found per series (log interpolation) and compared.
Writes RESULTS.md and brace_martin.png here; runs in bench/out/brace_martin.

usage: bench/brace_martin/run.py [--report-only]   (about 5 minutes on one core)
"""
import datetime
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "unittest"))
sys.path.insert(0, os.path.join(REPO, "bench"))
sys.path.insert(0, os.path.join(REPO, "examples", "specimen"))
import rigs  # noqa: E402
from report_common import cpu_model, kept_notes  # noqa: E402

BIN = os.environ.get("LIGGGHTS", os.path.join(REPO, "build", "liggghts-poresp"))
OUT = os.path.join(REPO, "bench", "out", "brace_martin")
EPS, N0, KF = 1e-3, 0.15, 2.2e9
SERIES = {  # name: (scale, erate, mu, k) - one of mu, k a list
    "k (L 5 mm)": (1, 2.0, 1e-3, [1e-18, 1e-17, 1e-16, 3e-16, 1e-15, 3e-15, 1e-14, 1e-13]),
    "mu (L 5 mm)": (1, 2.0, [1e-7, 1e-6, 3e-6, 1e-5, 3e-5, 1e-4, 1e-3, 1e-2], 1e-16),
    "L (50 mm)": (10, 0.2, 1e-3, [1e-17, 1e-16, 1e-15, 3e-15, 1e-14, 3e-14, 1e-13, 1e-12]),
}


def specimen(scale):
    d = os.path.join(OUT, f"prism_x{scale}")
    data = os.path.join(d, "prism.data")
    if not os.path.exists(data):
        os.makedirs(d, exist_ok=True)
        base = os.path.join(OUT, "prism_x1", "prism.data")
        if scale == 1:
            subprocess.run([sys.executable, os.path.join(REPO, "examples", "specimen", "make_specimen.py"), data,
                            "--packing", "random", "--shape", "prism", "--width", "0.005", "--height", "0.01",
                            "--rmax", "0.0005", "--seed", "3"], check=True, env=dict(os.environ, LIGGGHTS=BIN),
                           stdout=subprocess.DEVNULL)
        else:
            specimen(1)
            subprocess.run([sys.executable, os.path.join(REPO, "tools", "scale_specimen.py"), base, data, str(scale)],
                           check=True)
    return data, os.path.join(d, "prism_spec.in")


def run(name, scale, erate, mu, k, mode="coupled"):
    d = os.path.join(OUT, name)
    log = os.path.join(d, "log.lammps")
    if not os.path.exists(log):
        os.makedirs(d, exist_ok=True)
        data, spec = specimen(scale)
        steps = int(1.6e-3 / erate / (2.6888e-8 * scale)) + 1  # past EPS (the rig's dt x scale)
        v = dict(data=data, spec=spec, sig3=1e7, p0=5e6, fluid=os.path.join(REPO, "examples/triaxial/rate.inc"),
                 erate=erate, perm=k, visc=mu, mode=mode, nsteps=steps)
        cmd = [BIN, "-in", os.path.join(REPO, "examples/triaxial/triaxial.in"), "-log", "log.lammps",
               "-screen", "none"]
        for a, b in v.items():
            cmd += ["-var", a, str(b)]
        subprocess.run(cmd, cwd=d, check=True)
    t = rigs.thermo(log)
    m = t["stage"] == 2
    ea = 1.0 - t["hgt"][m] / t["hgt"][m][0]
    H = t["hgt"][m][0]
    if ea.max() < EPS:
        raise SystemExit(f"{name}: the run ended at axial strain {ea.max():.3g} < {EPS:g}")
    return dict(p=float(np.interp(EPS, ea, t["pp[1]"][m])), q=float(np.interp(EPS, ea, (t["s1"] - t["s3"])[m])), H=H)


def pi_nominal(erate, H, mu, k):
    return erate * (H / 2) ** 2 * (N0 / KF) * mu / k


def main():
    os.makedirs(OUT, exist_ok=True)
    res = {}
    for name, (scale, erate, mu, k) in SERIES.items():
        und = run(f"undrained_x{scale}", scale, erate, 1e-3, 1e-17, "undrained")
        dr = run(f"drained_x{scale}", scale, erate, 1e-3, 1e-17, "drained")
        pts = []
        for x in (mu if isinstance(mu, list) else k):
            mm, kk = (x, k) if isinstance(mu, list) else (mu, x)
            r = run(f"x{scale}_e{erate:g}_mu{mm:g}_k{kk:g}", scale, erate, mm, kk)
            pts.append(dict(mu=mm, k=kk, Pi=pi_nominal(erate, r["H"], mm, kk), q=r["q"], p=r["p"],
                            eta=(r["p"] - 5e6) / (und["p"] - 5e6), etq=(r["q"] - dr["q"]) / (und["q"] - dr["q"])))
        pts.sort(key=lambda z: z["Pi"])
        res[name] = dict(scale=scale, erate=erate, undrained=und, drained=dr, points=pts)
    json.dump(res, open(os.path.join(OUT, "results.json"), "w"), indent=1)
    report(res)


def pi_c(pts, key):
    """Pi where eta (key) crosses 1/2 (log-linear interpolation), None if it does not."""
    P, E = np.array([z["Pi"] for z in pts]), np.array([z[key] for z in pts])
    for a in range(len(P) - 1):
        if (E[a] - 0.5) * (E[a + 1] - 0.5) <= 0 and E[a] != E[a + 1]:
            f = (0.5 - E[a]) / (E[a + 1] - E[a])
            return float(10 ** (np.log10(P[a]) + f * (np.log10(P[a + 1]) - np.log10(P[a]))))
    return None


def report(res):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    marks = {"k (L 5 mm)": "o-", "mu (L 5 mm)": "s--", "L (50 mm)": "^:"}
    sizes = {"k (L 5 mm)": 9, "mu (L 5 mm)": 6, "L (50 mm)": 4}
    pcs = {}
    for name, r in res.items():
        pts = r["points"]
        P = [z["Pi"] for z in pts]
        for a, key in zip(ax, ("eta", "etq")):
            a.semilogx(P, [z[key] for z in pts], marks[name], label=name, ms=sizes[name], mfc="none")
        pcs[name] = (pi_c(pts, "eta"), pi_c(pts, "etq"))
    for a, what in zip(ax, ("mean pore pressure: (p - p0)/(p_u - p0)", "deviator: (q - q_d)/(q_u - q_d)")):
        a.axhline(0.5, color="0.7", lw=0.8)
        a.set_xlabel("Pi = erate L^2 S_s mu / k")
        a.set_ylabel(what)
        a.set_title(f"{what.split(':')[0]} at axial strain {EPS:g}: drained 0, undrained 1", fontsize=10)
        a.legend(frameon=False, title="series varied")
        a.grid(True, which="both", color="0.92")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "brace_martin.png"), dpi=110)
    MARK = "## Notes (kept when the file is regenerated)"
    dst = os.path.join(HERE, "RESULTS.md")
    L = ["# Brace & Martin scaling: the drained-undrained transition against Pi", "",
         f"Generated by `bench/brace_martin/run.py` ({datetime.datetime.now():%Y-%m-%d %H:%M}); rerun with", "",
         "```", "bench/brace_martin/run.py               # about 5 minutes on one core; runs in bench/out/brace_martin",
         "bench/brace_martin/run.py --report-only # tables and figure from results.json", "```", "",
         "Jacketed triaxial rig (examples/triaxial, rate.inc; drained end platens, L = H/2), sigma3 10 MPa, p0 5 MPa,",
         f"water (K_f 2.2e9, n0 {N0}); at axial strain {EPS:g}: eta_p = (p - p0)/(p_u - p0), eta_q = (q - q_d)/(q_u - q_d),",
         "p_u, q_u of mode undrained on the",
         "same specimen, q_d of mode drained. Pi nominal, erate L^2 (n0/K_f) mu/k (the rigid-skeleton storage; the",
         "fix's own scene line adds the skeleton's compliance).", "", "![eta against Pi](brace_martin.png)", "",
         "| series | erate [1/s] | Pi_c of p | / k series | Pi_c of q | / k series |", "|---|---|---|---|---|---|"]
    ref = pcs.get("k (L 5 mm)")
    f = lambda v: f"{v:.3g}" if v else "not crossed"
    for name, r in res.items():
        a, b = pcs[name]
        ra = f"{a / ref[0]:.3f}" if a and ref[0] else "-"
        rb = f"{b / ref[1]:.3f}" if b and ref[1] else "-"
        L.append(f"| {name} | {r['erate']:g} | {f(a)} | {ra} | {f(b)} | {rb} |")
    L += ["", "| series | mu [Pa s] | k [m^2] | Pi | eta_p | eta_q | q [MPa] | mean p [MPa] |",
          "|---|---|---|---|---|---|---|---|"]
    for name, r in res.items():
        for z in r["points"]:
            L.append(f"| {name} | {z['mu']:g} | {z['k']:g} | {z['Pi']:.3g} | {z['eta']:.3f} | {z['etq']:.3f} | "
                     f"{z['q'] / 1e6:.3f} | {z['p'] / 1e6:.3f} |")
        for lab, u in (("undrained", r["undrained"]), ("drained", r["drained"])):
            L.append(f"| {name}: mode {lab} | - | - | - | - | - | {u['q'] / 1e6:.3f} | {u['p'] / 1e6:.3f} |")
    L += ["", f"Machine: {cpu_model()}; LIGGGHTS 3.8 (Debian), this project's build.", "", MARK]
    notes = kept_notes(dst, MARK)
    open(dst, "w").write("\n".join(L) + (notes if notes else "\n"))
    print("\n".join(L))


if __name__ == "__main__":
    if "--report-only" in sys.argv:
        report(json.load(open(os.path.join(OUT, "results.json"))))
    else:
        main()
