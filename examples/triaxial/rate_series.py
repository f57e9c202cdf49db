#!/usr/bin/env python3
"""Strength of a saturated, dilatant bonded rock against strain rate: from the drained limit
to the cavitation cap (dilatancy hardening; saturated-rock issue, items 2 and 4).

The jacketed triaxial rig (triaxial.in with rate.inc: drained end platens, sealed sides,
drainage length L = H/2) on the rig prism with soft bond shear (kratio 50, mu 1.0: it dilates
before its peak), total confinement sigma3 and back pressure p0, water, `force adjoint`
(the energy-consistent coupling; the gradient form grows oscillations in this skeleton).
The loading rate is set by time scaling (PHYSICS 7, ctest rig_pi_same): the platen moves at
erate, and the permeability k_run sets Pi = erate L^2 S_s mu / k_run; the same Pi is a
rock of permeability k_rock loaded at erate k_rock / k_run. References, dry:
  drained  the dry rig at sigma3 - p0 (Terzaghi: what the contacts carry when p = p0)
  cap      the dry rig at sigma3 - p_cav (the most a sucking pore fluid can add: p >= p_cav)
Writes <out>/rate_series.png and <out>/rate_series.md (table), each run in <out>/<case>.
--check asserts: the slowest run within 5% of drained, the peak rising with the rate (no
step down by more than 3% of drained), the fastest run above drained by more than 10% and
at most 10% above the cap; with --cap-reached also within 10% of the cap when its mean p
at the peak is within 0.5 MPa of p_cav.
Usage: rate_series.py [--out DIR] [--jobs 2] [--perms 1e-14,1e-15,...] [--ppextra '...'] [--check]"""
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
    a.add_argument("--out", default=os.path.join(HERE, "out_rate"))
    a.add_argument("--exe", default=os.environ.get("LIGGGHTS", os.path.join(REPO, "build", "liggghts-poresp")))
    a.add_argument("--spec", default=os.path.join(REPO, "build", "unittest", "cases", "specimen_make_rigprism"),
                   help="folder with prism.data and prism_spec.in (examples/specimen/make_specimen.py)")
    a.add_argument("--jobs", type=int, default=2)
    a.add_argument("--sig3", type=float, default=3e6)
    a.add_argument("--p0", type=float, default=1e6)
    a.add_argument("--pcav", type=float, default=-9.8e4)
    a.add_argument("--erate", type=float, default=2.0)
    a.add_argument("--perms", default="1e-13,1e-14,1e-15,1e-16,1e-17")
    a.add_argument("--k-rock", type=float, default=1e-20, help="permeability of the rock the rates are quoted for")
    a.add_argument("--extra", default="", help="more -var NAME VALUE pairs for every run")
    a.add_argument("--ppextra", default="force adjoint",
                   help="more fix sp/porepressure keywords of the saturated runs (e.g. 'force adjoint h_over_d 1.5')")
    a.add_argument("--check", action="store_true")
    a.add_argument("--cap-reached", action="store_true")
    a.add_argument("--report-only", action="store_true")
    return a.parse_args()


MATERIAL = ["-var", "kratio", "50", "-var", "mu", "1.0", "-var", "emax", "0.03", "-var", "nsteps", "700000"]


def cases(a):
    c = [("drained", ["-var", "sig3", repr(a.sig3 - a.p0)]),
         ("cap", ["-var", "sig3", repr(a.sig3 - a.pcav)])]
    for k in a.perms.split(","):
        c.append(("k" + k.strip(), ["-var", "sig3", repr(a.sig3), "-var", "p0", repr(a.p0),
                                    "-var", "fluid", os.path.join(HERE, "rate.inc"), "-var", "perm", k.strip(),
                                    "-var", "pcav", repr(a.pcav), "-var", "ppextra", a.ppextra]))
    return c


def run(a, name, extra):
    d = os.path.join(a.out, name)
    os.makedirs(d, exist_ok=True)
    cmd = [a.exe, "-in", os.path.join(HERE, "triaxial.in"), "-log", "log.lammps", "-screen", "screen.txt",
           "-var", "data", os.path.join(a.spec, "prism.data"), "-var", "spec", os.path.join(a.spec, "prism_spec.in"),
           "-var", "erate", repr(a.erate)] + MATERIAL + extra + a.extra.split()
    t0 = time.time()
    rc = subprocess.call(cmd, cwd=d)
    return name, rc, time.time() - t0


def analyse(a, name):
    d = os.path.join(a.out, name)
    log = os.path.join(d, "log.lammps")
    line = rigs.rig_line(log)
    if line is None:
        return None
    th = rigs.thermo(log)
    st = th["stage"]
    k0 = int(np.argmax(st >= 2))
    s = {c: v[k0:] for c, v in th.items()}
    q = s["s1"] - s["s3"]
    ea, _, _ = rigs.strains(s)
    kp = int(np.argmax(q))
    r = dict(name=name, peak=float(q[kp]), eps_peak=float(ea[kp]))
    if "pp[1]" in s:
        r.update(p_mean=float(s["pp[1]"][kp]), p_min=float(s["pp[2]"][kp]), p_max=float(s["pp[3]"][kp]))
    pi = None
    for ln in open(log, errors="replace"):
        m = re.search(r"Pi = erate t_d = ([0-9.eE+-]+)", ln)
        if m:
            pi = float(m.group(1))
    r["Pi"] = pi
    return r


def main():
    a = args_()
    os.makedirs(a.out, exist_ok=True)
    cs = cases(a)
    times = {}
    if not a.report_only:
        with ThreadPoolExecutor(max_workers=a.jobs) as ex:
            for name, rc, t in ex.map(lambda c: run(a, c[0], c[1]), cs):
                times[name] = t
                print(f"{name}: exit {rc}, {t:.0f} s", flush=True)
        json.dump(times, open(os.path.join(a.out, "times.json"), "w"))
    elif os.path.exists(os.path.join(a.out, "times.json")):
        times = json.load(open(os.path.join(a.out, "times.json")))
    res = {c[0]: analyse(a, c[0]) for c in cs}
    missing = [n for n, r in res.items() if r is None]
    if missing:
        raise SystemExit(f"no rig line in {missing}")
    qd, qc = res["drained"]["peak"], res["cap"]["peak"]
    runs = [res[c[0]] for c in cs[2:]]
    perms = [float(c[0][1:]) for c in cs[2:]]
    rate = [a.erate * a.k_rock / k for k in perms]
    # table
    md = ["| case | k_run [m^2] | Pi (fix) | strain rate for k_rock [1/s] | peak q [MPa] | (q - q_d)/(q_cap - q_d) |"
          " axial strain at peak | mean p at peak [MPa] | min p [MPa] | max p [MPa] | wall time [s] |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for nm, lab in (("drained", "dry at sigma3 - p0"), ("cap", "dry at sigma3 - p_cav")):
        r = res[nm]
        md.append(f"| {nm} ({lab}) | - | - | - | {r['peak'] / 1e6:.2f} | {0 if nm == 'drained' else 1} | "
                  f"{r['eps_peak']:.4f} | - | - | - | {times.get(nm, float('nan')):.0f} |")
    for r, k, e in zip(runs, perms, rate):
        eta = (r["peak"] - qd) / (qc - qd)
        md.append(f"| {r['name']} | {k:g} | {r['Pi']:.3g} | {e:.3g} | {r['peak'] / 1e6:.2f} | {eta:.2f} | "
                  f"{r['eps_peak']:.4f} | {r['p_mean'] / 1e6:.2f} | {r['p_min'] / 1e6:.3f} | {r['p_max'] / 1e6:.1f} | "
                  f"{times.get(r['name'], float('nan')):.0f} |")
    open(os.path.join(a.out, "rate_series.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    # figure
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.4))
    pk = [r["peak"] / 1e6 for r in runs]
    ax[0].semilogx(rate, pk, "o-", color="C0", label="saturated: jacketed, drained ends")
    ax[0].axhline(qd / 1e6, color="C2", ls="--",
                  label=f"drained limit: dry at $\\sigma_3 - p_0$ = {(a.sig3 - a.p0) / 1e6:g} MPa")
    ax[0].axhline(qc / 1e6, color="C3", ls="--",
                  label=f"cavitation cap: dry at $\\sigma_3 - p_{{cav}}$ = {(a.sig3 - a.pcav) / 1e6:.2f} MPa")
    lo, hi = min(pk + [qd / 1e6]), max(pk + [qc / 1e6])
    ax[0].set_ylim(lo - 0.15 * (hi - lo), hi + 0.45 * (hi - lo))
    ax[0].set_xlabel(f"axial strain rate [1/s] (a rock of k = {a.k_rock:g} m$^2$, by time scaling)")
    ax[0].set_ylabel("peak deviatoric stress q [MPa]")
    ax[0].legend(fontsize=8, loc="upper left")
    ax[0].set_title(f"peak strength: $\\sigma_3$ {a.sig3 / 1e6:g} MPa, $p_0$ {a.p0 / 1e6:g} MPa, water")
    for r, e in zip(runs, rate):
        if r["Pi"]:
            ax[0].annotate(f"$\\Pi$ {r['Pi']:.2g}", (e, r["peak"] / 1e6), textcoords="offset points",
                           xytext=(0, -14), ha="center", fontsize=7)
    ax[1].semilogx(rate, [r["p_mean"] / 1e6 for r in runs], "o-", color="C0", label="mean p at the peak")
    ax[1].semilogx(rate, [r["p_max"] / 1e6 for r in runs], "v-", color="C1", label="max p (a grain) at the peak")
    ax[1].axhline(a.pcav / 1e6, color="C3", ls=":", label="$p_{cav}$ (the min p of every run)")
    ax[1].axhline(a.p0 / 1e6, color="C2", ls=":", label="$p_0$")
    ax[1].set_yscale("symlog", linthresh=1.0)
    ax[1].set_xlabel("axial strain rate [1/s]")
    ax[1].set_ylabel("pore pressure [MPa]")
    ax[1].legend(fontsize=8, loc="upper left")
    ax[1].set_title("pore pressure at the peak")
    ax[2].semilogx(rate, [100 * r["eps_peak"] for r in runs], "^-", color="C4")
    ax[2].set_xlabel("axial strain rate [1/s]")
    ax[2].set_ylabel("axial strain at the peak [%]")
    ax[2].set_title("strain to failure")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "rate_series.png"), dpi=120)
    if not a.check:
        return
    bad = []
    if abs(runs[0]["peak"] - qd) > 0.05 * qd:
        bad.append(f"slowest run {runs[0]['peak'] / 1e6:.2f} MPa not within 5% of drained {qd / 1e6:.2f}")
    for r0, r1 in zip(runs, runs[1:]):
        if r1["peak"] < r0["peak"] - 0.03 * qd:
            bad.append(f"peak falls from {r0['name']} to {r1['name']}: {r0['peak'] / 1e6:.2f} -> {r1['peak'] / 1e6:.2f} MPa")
    top = runs[-1]
    if top["peak"] < 1.1 * qd:
        bad.append(f"fastest run {top['peak'] / 1e6:.2f} MPa not above drained by 10%")
    if top["peak"] > 1.1 * qc:
        bad.append(f"fastest run {top['peak'] / 1e6:.2f} MPa above the cap {qc / 1e6:.2f} by more than 10%")
    if a.cap_reached and abs(top["p_mean"] - a.pcav) < 0.5e6 and top["peak"] < 0.9 * qc:
        bad.append(f"fastest run at p_cav but {top['peak'] / 1e6:.2f} MPa below 0.9 of the cap {qc / 1e6:.2f}")
    if bad:
        raise SystemExit("FAIL: " + "; ".join(bad))
    print("rate series: OK")


if __name__ == "__main__":
    main()
