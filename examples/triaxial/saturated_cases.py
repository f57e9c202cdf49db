#!/usr/bin/env python3
"""Saturated triaxial cases of the saturated-rock issue, items 1, 3 and 6, each run, drawn
and tabulated (the same rigs as ctest rig_triax_drained, rig_compaction_sealed, rig_pi_*).

  effective   item 1, Terzaghi's effective stress: total sigma3 fixed, the back pressure p0
              raised (drained.inc: p0 on all six porous platens); each peak beside the dry
              rig at sigma3 - p0. effective.png / effective.md
  compaction  item 3, compaction weakening: the default rig prism (it compacts up to its
              peak) drained and sealed (sealed.inc) at sigma3 10 MPa, p0 5 MPa: the sealed
              pressure rises and the peak falls. compaction.png / compaction.md
  scaling     item 6, time scaling (PHYSICS 7): the jacketed rig (rate.inc) mid-transition,
              at erate 2 with k 2.5e-15 and at erate 1 with k 1.25e-15 (the same
              Pi = erate L^2 S_s mu / k), and a control at erate 1 with k 1e-14 (Pi / 8).
              scaling.png / scaling.md
Each run in <out>/<case>/<run>; --check asserts what the ctests assert (5%, 20%, 5%).
Usage: saturated_cases.py [effective|compaction|scaling|all] [--out DIR] [--jobs 2] [--check]
                          [--report-only]"""
import argparse
import json
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(HERE, "..", "specimen"))
import rigs  # noqa: E402


def args_():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("which", nargs="?", default="all", choices=["effective", "compaction", "scaling", "all"])
    a.add_argument("--out", default=os.path.join(HERE, "out_saturated"))
    a.add_argument("--exe", default=os.environ.get("LIGGGHTS", os.path.join(REPO, "build", "liggghts-poresp")))
    a.add_argument("--spec", default=os.path.join(REPO, "build", "unittest", "cases", "specimen_make_rigprism"),
                   help="folder with prism.data and prism_spec.in (examples/specimen/make_specimen.py)")
    a.add_argument("--jobs", type=int, default=2)
    a.add_argument("--sig3", type=float, default=1e7, help="total confinement of items 1 and 3 [Pa]")
    a.add_argument("--p0s", default="0,2.5e6,5e6,7.5e6", help="back pressures of item 1 [Pa]")
    a.add_argument("--check", action="store_true")
    a.add_argument("--report-only", action="store_true", help="redraw from the runs in --out")
    return a.parse_args()


def f(x):
    return repr(float(x))


def cases(a, which):
    inc = lambda n: os.path.join(HERE, n)  # noqa: E731
    if which == "effective":
        c = []
        for p0 in [float(x) for x in a.p0s.split(",")]:
            c.append((f"dry_{p0:g}", ["-var", "sig3", f(a.sig3 - p0)]))
            if p0 > 0:
                c.append((f"sat_{p0:g}", ["-var", "sig3", f(a.sig3), "-var", "p0", f(p0),
                                          "-var", "fluid", inc("drained.inc")]))
        return c
    if which == "compaction":
        base = ["-var", "sig3", f(a.sig3), "-var", "p0", "5e6"]
        return [("drained", base + ["-var", "fluid", inc("drained.inc"), "-var", "mode", "drained"]),
                ("sealed", base + ["-var", "fluid", inc("sealed.inc")])]
    base = ["-var", "sig3", "1e7", "-var", "p0", "5e6", "-var", "fluid", inc("rate.inc")]
    return [("ref_e2_k2.5e-15", base + ["-var", "perm", "2.5e-15", "-var", "erate", "2", "-var", "nsteps", "30000"]),
            ("same_e1_k1.25e-15", base + ["-var", "perm", "1.25e-15", "-var", "erate", "1", "-var", "nsteps", "60000"]),
            ("other_e1_k1e-14", base + ["-var", "perm", "1e-14", "-var", "erate", "1", "-var", "nsteps", "60000"])]


def run(a, sub, name, extra):
    d = os.path.join(a.out, sub, name)
    os.makedirs(d, exist_ok=True)
    cmd = [a.exe, "-in", os.path.join(HERE, "triaxial.in"), "-log", "log.lammps", "-screen", "screen.txt",
           "-var", "data", os.path.join(a.spec, "prism.data"), "-var", "spec", os.path.join(a.spec, "prism_spec.in")]
    t0 = time.time()
    rc = subprocess.call(cmd + extra, cwd=d)
    return name, rc, time.time() - t0


def curves(a, sub, name):
    """Stage-2 curves: axial strain, q, mean p (NaN without fluid), and the fix's Pi."""
    log = os.path.join(a.out, sub, name, "log.lammps")
    if rigs.rig_line(log) is None:
        raise SystemExit(f"no rig line in {log}")
    th = rigs.thermo(log)
    k0 = int(np.argmax(th["stage"] >= 2))
    s = {c: v[k0:] for c, v in th.items()}
    ea, _, _ = rigs.strains(s)
    q = s["s1"] - s["s3"]
    p = s["pp[1]"] if "pp[1]" in s else np.full_like(q, np.nan)
    pi = None
    for ln in open(log, errors="replace"):
        m = re.search(r"Pi = erate t_d = ([0-9.eE+-]+)", ln)
        if m:
            pi = float(m.group(1))
    kp = int(np.argmax(q))
    return dict(ea=ea, q=q, p=p, peak=float(q[kp]), eps_peak=float(ea[kp]), p_peak=float(p[kp]), Pi=pi)


def figure():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def q_and_p(fig, ax, a, case, title):
    """Labels of the two panels q and mean p against axial strain, then <out>/<case>/<case>.png."""
    ax[0].set(xlabel="axial strain [%]", ylabel="q [MPa]", title=title)
    ax[1].set(xlabel="axial strain [%]", ylabel="mean pore pressure [MPa]", title="pore pressure")
    for x in ax:
        x.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, case, case + ".png"), dpi=120)


def effective(a, r, t):
    p0s = [float(x) for x in a.p0s.split(",")]
    md = ["| p0 [MPa] | sigma3 - p0 [MPa] | peak q, dry at sigma3 - p0 [MPa] | peak q, saturated [MPa] | "
          "difference | mean p at the peak [MPa] | wall time dry / sat [s] |", "|---|---|---|---|---|---|---|"]
    bad, dry, sat = [], [], []
    for p0 in p0s:
        d = r[f"dry_{p0:g}"]
        dry.append(d["peak"])
        if p0 == 0:
            sat.append(np.nan)
            md.append(f"| 0 | {a.sig3 / 1e6:g} | {d['peak'] / 1e6:.2f} | - | - | - | {t[f'dry_{p0:g}']:.0f} / - |")
            continue
        s = r[f"sat_{p0:g}"]
        sat.append(s["peak"])
        rel = s["peak"] / d["peak"] - 1
        md.append(f"| {p0 / 1e6:g} | {(a.sig3 - p0) / 1e6:g} | {d['peak'] / 1e6:.2f} | {s['peak'] / 1e6:.2f} | "
                  f"{100 * rel:+.2f}% | {s['p_peak'] / 1e6:.3f} | {t[f'dry_{p0:g}']:.0f} / {t[f'sat_{p0:g}']:.0f} |")
        if abs(rel) > 0.05:
            bad.append(f"p0 {p0:g}: saturated peak {100 * rel:+.1f}% off the dry one at sigma3 - p0")
    plt = figure()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    x = np.array(p0s) / 1e6
    ax[0].plot(x, np.array(dry) / 1e6, "s--", color="C2", label="dry at $\\sigma_3 - p_0$")
    ax[0].plot(x, np.array(sat) / 1e6, "o", color="C0", ms=8, mfc="none",
               label=f"saturated, drained platens, total $\\sigma_3$ = {a.sig3 / 1e6:g} MPa")
    ax[0].set_xlabel("back pressure $p_0$ [MPa]")
    ax[0].set_ylabel("peak deviatoric stress q [MPa]")
    ax[0].set_title("item 1: effective stress (Terzaghi)")
    ax[0].legend(fontsize=8)
    for p0 in p0s[1:]:
        s = r[f"sat_{p0:g}"]
        ax[1].plot(100 * s["ea"], s["q"] / 1e6, label=f"saturated, $p_0$ {p0 / 1e6:g} MPa")
        d = r[f"dry_{p0:g}"]
        ax[1].plot(100 * d["ea"], d["q"] / 1e6, "k:", lw=1)
    ax[1].plot([], [], "k:", lw=1, label="dry at $\\sigma_3 - p_0$")
    ax[1].set_xlabel("axial strain [%]")
    ax[1].set_ylabel("q [MPa]")
    ax[1].legend(fontsize=8)
    ax[1].set_title("stress-strain curves")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "effective", "effective.png"), dpi=120)
    return md, bad


def compaction(a, r, t):
    d, s = r["drained"], r["sealed"]
    rel = s["peak"] / d["peak"] - 1
    md = ["| run | peak q [MPa] | axial strain at the peak | mean p at the peak [MPa] | wall time [s] |",
          "|---|---|---|---|---|",
          f"| drained (mode drained) | {d['peak'] / 1e6:.2f} | {d['eps_peak']:.4f} | {d['p_peak'] / 1e6:.2f} | "
          f"{t['drained']:.0f} |",
          f"| sealed | {s['peak'] / 1e6:.2f} ({100 * rel:+.1f}%) | {s['eps_peak']:.4f} | {s['p_peak'] / 1e6:.2f} | "
          f"{t['sealed']:.0f} |"]
    bad = []
    if rel > -0.2:
        bad.append(f"sealed peak only {100 * rel:+.1f}% from drained (asserted: below -20%)")
    if not s["p_peak"] > 5e6 + 1e6:
        bad.append(f"sealed mean p at the peak {s['p_peak'] / 1e6:.2f} MPa not above p0 + 1 MPa")
    plt = figure()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for nm, c in (("drained", "C2"), ("sealed", "C3")):
        ax[0].plot(100 * r[nm]["ea"], r[nm]["q"] / 1e6, color=c, label=nm)
        ax[1].plot(100 * r[nm]["ea"], r[nm]["p"] / 1e6, color=c, label=nm)
    q_and_p(fig, ax, a, "compaction", f"item 3: compaction weakening, $\\sigma_3$ {a.sig3 / 1e6:g} MPa, $p_0$ 5 MPa")
    return md, bad


def scaling(a, r, t):
    ref = r["ref_e2_k2.5e-15"]
    md = ["| run | Pi (fix) | q at the end (axial strain 0.1%) [MPa] | max \\|q - q_ref\\| / q_ref,max (common strain range) | "
          "max \\|p - p_ref\\| / q_ref,max | wall time [s] |", "|---|---|---|---|---|---|"]
    bad = []
    dev = {}
    for nm in ("ref_e2_k2.5e-15", "same_e1_k1.25e-15", "other_e1_k1e-14"):
        c = r[nm]
        end = min(ref["eps_peak"], c["eps_peak"])
        grid = np.linspace(0, end, 200)
        dq = np.max(np.abs(np.interp(grid, c["ea"], c["q"]) - np.interp(grid, ref["ea"], ref["q"]))) / ref["peak"]
        dp = np.max(np.abs(np.interp(grid, c["ea"], c["p"]) - np.interp(grid, ref["ea"], ref["p"]))) / ref["peak"]
        dev[nm] = max(dq, dp)
        md.append(f"| {nm} | {c['Pi']:.3g} | {c['peak'] / 1e6:.2f} | {dq:.4f} | {dp:.4f} | {t[nm]:.0f} |")
    if dev["same_e1_k1.25e-15"] > 0.05:
        bad.append(f"same Pi differs by {dev['same_e1_k1.25e-15']:.3f} of q (asserted 5%)")
    if dev["other_e1_k1e-14"] <= 0.05:
        bad.append("the control (Pi / 8) does not differ by more than 5%")
    plt = figure()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    sty = {"ref_e2_k2.5e-15": ("C0", "-", "erate 2, k 2.5e-15"), "same_e1_k1.25e-15": ("C1", "--", "erate 1, k 1.25e-15 (same $\\Pi$)"),
           "other_e1_k1e-14": ("C7", ":", "erate 1, k 1e-14 ($\\Pi$ / 8)")}
    for nm, (c, ls, lab) in sty.items():
        ax[0].plot(100 * r[nm]["ea"], r[nm]["q"] / 1e6, color=c, ls=ls, label=lab)
        ax[1].plot(100 * r[nm]["ea"], r[nm]["p"] / 1e6, color=c, ls=ls, label=lab)
    q_and_p(fig, ax, a, "scaling", "item 6: time scaling, jacketed rig, drained ends")
    return md, bad


def main():
    a = args_()
    which = ["effective", "compaction", "scaling"] if a.which == "all" else [a.which]
    bad = []
    for w in which:
        cs = cases(a, w)
        t = {}
        tf = os.path.join(a.out, w, "times.json")
        if a.report_only:
            t = json.load(open(tf))
        else:
            with ThreadPoolExecutor(max_workers=a.jobs) as ex:
                for name, rc, dt in ex.map(lambda c: run(a, w, c[0], c[1]), cs):
                    t[name] = dt
                    print(f"{w}/{name}: exit {rc}, {dt:.0f} s", flush=True)
            json.dump(t, open(tf, "w"))
        r = {c[0]: curves(a, w, c[0]) for c in cs}
        md, b = {"effective": effective, "compaction": compaction, "scaling": scaling}[w](a, r, t)
        open(os.path.join(a.out, w, w + ".md"), "w").write("\n".join(md) + "\n")
        print("\n".join(md))
        bad += b
    if a.check:
        if bad:
            raise SystemExit("FAIL: " + "; ".join(bad))
        print("saturated cases: OK")


if __name__ == "__main__":
    main()
