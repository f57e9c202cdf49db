#!/usr/bin/env python3
"""Speed against accuracy of fix sp/porepressure on the undrained triaxial peak strength
(saturated-rock issue, "Speed against accuracy", scene b).

The scene: the rig prism (459 grains, default bonds: it compacts up to its peak) sealed in
six walls (examples/triaxial/sealed.inc: water, no flux; k 1e-12, so the pressure evens out
inside), total sigma3 10 MPa, p0 5 MPa, loaded at erate 2 to its post-peak drop. The
undrained peak (25.8 MPa against 37.9 drained) is what the fix decides. Varied, one at a
time from the fix's defaults (h_over_d 1.2, every 1, geometry_tol 0, mode coupled, force
gradient): the smoothing length, the coupling interval, geometry_tol and mode undrained.
Reference: the finest run (every 1, h_over_d 1.5). Cost: CPU seconds of the whole process
(user + sys; on a shared machine less noisy than its wall time, which is also listed).
Writes RESULTS.md and speed_accuracy.png here (the front drawn, the default marked), the
runs in --out. The particle resolution is not varied: a finer specimen is a different rock
(its own strength), so it has no common reference here.
Usage: bench/speed_accuracy/run.py [--out DIR] [--jobs 2] [--report-only]"""
import argparse
import json
import os
import platform
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(REPO, "examples", "specimen"))
import rigs  # noqa: E402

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


def args_():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--out", default=os.path.join(REPO, "bench", "out", "speed_accuracy"))
    a.add_argument("--exe", default=os.environ.get("LIGGGHTS", os.path.join(REPO, "build", "liggghts-poresp")))
    a.add_argument("--spec", default=os.path.join(REPO, "build", "unittest", "cases", "specimen_make_rigprism"))
    a.add_argument("--jobs", type=int, default=2)
    a.add_argument("--report-only", action="store_true")
    return a.parse_args()


def run(a, name):
    hod, every, gtol, mode = VARIANTS[name]
    d = os.path.join(a.out, name)
    os.makedirs(d, exist_ok=True)
    cmd = ["/usr/bin/time", "-f", "%e %U %S", "-o", "time.txt", a.exe, "-in",
           os.path.join(REPO, "examples", "triaxial", "triaxial.in"), "-log", "log.lammps", "-screen", "screen.txt",
           "-var", "data", os.path.join(a.spec, "prism.data"), "-var", "spec", os.path.join(a.spec, "prism_spec.in"),
           "-var", "sig3", "1e7", "-var", "p0", "5e6", "-var", "fluid",
           os.path.join(REPO, "examples", "triaxial", "sealed.inc"), "-var", "every", str(every), "-var", "mode", mode,
           "-var", "ppextra", f"h_over_d {hod} geometry_tol {gtol}"]
    rc = subprocess.call(cmd, cwd=d)
    return name, rc


def result(a, name):
    d = os.path.join(a.out, name)
    log = os.path.join(d, "log.lammps")
    err = None
    for ln in open(os.path.join(d, "screen.txt"), errors="replace"):
        if ln.startswith("ERROR"):
            err = ln.strip()
            break
    wall, user, sys_ = (float(x) for x in open(os.path.join(d, "time.txt")).read().split()[-3:])
    r = dict(name=name, wall=wall, cpu=user + sys_, error=err)
    m = None
    for ln in open(log, errors="replace"):
        m = re.match(r"rig: peak q ([0-9.eE+-]+) Pa at step (\d+)", ln) or m
    if err is None and m:
        # the rig's peak (at its chunk ends, as it decides the post-peak drop), not the
        # largest thermo row: a transient spike between chunks is no strength
        th = rigs.thermo(log)
        k = int(np.argmin(np.abs(th["Step"] - int(m.group(2)))))
        r.update(peak=float(m.group(1)), p_peak=float(th["pp[1]"][k]))
    return r


def front(pts):
    """Indices of the points no other point beats in both cost and error."""
    keep = []
    for i, (c, e) in enumerate(pts):
        if not any((c2 <= c and e2 <= e) and (c2 < c or e2 < e) for c2, e2 in pts):
            keep.append(i)
    return sorted(keep, key=lambda i: pts[i][0])


def main():
    a = args_()
    os.makedirs(a.out, exist_ok=True)
    if not a.report_only:
        order = sorted(VARIANTS, key=lambda n: VARIANTS[n][1])  # the slow every-1 runs first
        with ThreadPoolExecutor(max_workers=a.jobs) as ex:
            for name, rc in ex.map(lambda n: run(a, n), order):
                print(f"{name}: exit {rc}", flush=True)
        json.dump({"date": time.strftime("%Y-%m-%d %H:%M"), "load": os.getloadavg()[0]},
                  open(os.path.join(a.out, "meta.json"), "w"))
    meta = json.load(open(os.path.join(a.out, "meta.json")))
    res = {n: result(a, n) for n in VARIANTS}
    ref = res["ref_h1.5_e1"]["peak"]
    rows, pts, names = [], [], []
    for n, r in res.items():
        hod, every, gtol, mode = VARIANTS[n]
        if "peak" in r:
            err = abs(r["peak"] / ref - 1)
            rows.append(f"| {n} | {hod} | {every} | {gtol} | {mode} | {r['peak'] / 1e6:.3f} | {100 * err:.2f} | "
                        f"{r['p_peak'] / 1e6:.2f} | {r['cpu']:.0f} | {r['wall']:.0f} |")
            if n != "ref_h1.5_e1":
                pts.append((r["cpu"], max(err, 1e-4)))
                names.append(n)
        else:
            rows.append(f"| {n} | {hod} | {every} | {gtol} | {mode} | failed: {r['error'] or 'no peak'} | - | - | "
                        f"{r['cpu']:.0f} | {r['wall']:.0f} |")
    fr = front(pts)
    md = ["# fix sp/porepressure: speed against accuracy, undrained triaxial peak", "",
          f"Generated by `bench/speed_accuracy/run.py` ({meta['date']}, load average {meta['load']:.1f} at the end; "
          f"machine: {os.cpu_count()} cores, {platform.processor() or platform.machine()}); rerun with", "",
          "```", "bench/speed_accuracy/run.py            # about 15 min on 2 idle cores", "```", "",
          (__doc__.split("\n\n")[1]).replace("\n", " "), "",
          "| run | h_over_d | every | geometry_tol | mode | peak q [MPa] | error vs reference [%] | mean p at the peak "
          "[MPa] | CPU [s] | wall [s] |", "|---|---|---|---|---|---|---|---|---|---|"] + rows + [
          "", "On the front (no other run both cheaper and closer): " + ", ".join(names[i] for i in fr) + ".",
          "The default is " + ("on" if names.index("default") in fr else "NOT on") + " the front."]
    open(os.path.join(HERE, "RESULTS.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 5))
    c = np.array([p[0] for p in pts])
    e = np.array([100 * p[1] for p in pts])
    ax.loglog(c, e, "o", color="C0", mfc="none")
    ax.loglog(c[fr], e[fr], "-", color="C1", label="front")
    # labels below, above and higher above in turn, in order of cost, so that neighbours
    # do not overlap
    for j, i in enumerate(np.argsort(c)):
        ax.annotate(names[i], (c[i], e[i]), textcoords="offset points", xytext=(4, (-11, 6, 16)[j % 3]), fontsize=7)
    failed = [n for n, r in res.items() if "peak" not in r]
    if failed:
        ax.text(0.02, 0.02, "stopped with ERROR (unstable coupling): " + ", ".join(failed), transform=ax.transAxes,
                fontsize=7, color="C3")
    k = names.index("default")
    ax.loglog([c[k]], [e[k]], "*", color="C3", ms=14, label="default (h/d 1.2, every 1, coupled)")
    ax.set_ylim(top=4 * e.max())
    ax.set_xlabel("CPU time of the whole run [s]")
    ax.set_ylabel("|peak q - reference| / reference [%] (0.01% floor)")
    ax.set_title("undrained triaxial peak (sealed rig, water)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "speed_accuracy.png"), dpi=120)


if __name__ == "__main__":
    main()
