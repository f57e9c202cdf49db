#!/usr/bin/env python3
"""Uniaxial (UCS) and Brazilian tests of the saturated sample, dry, drained and sealed
(saturated-rock issue, "Coupled rigs"). Water at the back pressure p0 (default 0,
atmospheric) in the pores, zero total confinement:
  dry      the rig without fluid
  drained  examples/ucs/drained.inc: p = p0 everywhere (mode drained); at p0 = 0 the
           contacts and bonds carry the whole load: the dry strength (Terzaghi)
  sealed   examples/ucs/sealed.inc: no flux anywhere, force adjoint; the pore pressure
           follows the pore volume and the free faces carry it onto the skeleton
UCS on the 7 x 7 x 14 mm random prism (ctest specimen_make_ucsprism), Brazilian on the rig
disc (specimen_make_rigdisc). Writes <out>/saturated.png and <out>/saturated.md; each run
in <out>/<rig>_<case>. --check asserts drained = dry within 2% (both rigs), the runs
finite, and for the sealed UCS: a pore pressure that rose (compaction before the peak)
with a lower peak, or fell (dilation) with a peak not lower, within the cavitation bound
(p >= p_cav).
Usage: saturated.py [--out DIR] [--jobs 2] [--check] [--extra "-var NAME VALUE ..."]"""
import argparse
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(HERE, "..", "specimen"))
import rigs  # noqa: E402

CASES = os.path.join(REPO, "build", "unittest", "cases")
RIGS = {"ucs": (os.path.join(HERE, "ucs.in"), os.path.join(CASES, "specimen_make_ucsprism"), "prism", "stress"),
        "bts": (os.path.join(REPO, "examples", "brazilian", "brazilian.in"),
                os.path.join(CASES, "specimen_make_rigdisc"), "disc", "sbd")}
FLUIDS = {"dry": [], "drained": ["-var", "fluid", os.path.join(HERE, "drained.inc")],
          "sealed": ["-var", "fluid", os.path.join(HERE, "sealed.inc")]}


def args_():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--out", default=os.path.join(HERE, "out_saturated"))
    a.add_argument("--exe", default=os.environ.get("LIGGGHTS", os.path.join(REPO, "build", "liggghts-poresp")))
    a.add_argument("--jobs", type=int, default=2)
    a.add_argument("--pcav", type=float, default=-9.8e4)
    a.add_argument("--extra", default="", help="more -var NAME VALUE pairs for every run")
    a.add_argument("--check", action="store_true")
    return a.parse_args()


def run(a, rig, case):
    deck, spec, stem, _ = RIGS[rig]
    d = os.path.join(a.out, f"{rig}_{case}")
    os.makedirs(d, exist_ok=True)
    cmd = [a.exe, "-in", deck, "-log", "log.lammps", "-screen", "screen.txt",
           "-var", "data", os.path.join(spec, stem + ".data"), "-var", "spec", os.path.join(spec, stem + "_spec.in"),
           "-var", "pcav", repr(a.pcav)] + FLUIDS[case] + a.extra.split()
    t0 = time.time()
    rc = subprocess.call(cmd, cwd=d)
    return rig, case, rc, time.time() - t0


def curve(a, rig, case):
    log = os.path.join(a.out, f"{rig}_{case}", "log.lammps")
    if rigs.rig_line(log) is None:
        raise SystemExit(f"no rig line in {log}")
    th = rigs.thermo(log)
    key = RIGS[rig][3]
    s = th[key]
    e = rigs.strains(th)[0] if rig == "ucs" else th["dstrain"]
    p = th["pp[1]"] if "pp[1]" in th else np.full_like(s, np.nan)
    pmin = th["pp[2]"] if "pp[2]" in th else np.full_like(s, np.nan)
    k = int(np.argmax(s))
    return dict(e=e, s=s, p=p, peak=float(s[k]), e_peak=float(e[k]), p_peak=float(p[k]),
                pmin=float(np.nanmin(pmin)) if np.isfinite(pmin).any() else np.nan,
                finite=bool(np.all(np.isfinite(s)) and (np.all(np.isfinite(p)) or case == "dry")))


def main():
    a = args_()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(r, c) for r in RIGS for c in FLUIDS]
    t = {}
    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for rig, case, rc, dt in ex.map(lambda j: run(a, *j), jobs):
            t[(rig, case)] = dt
            print(f"{rig}_{case}: exit {rc}, {dt:.0f} s", flush=True)
    r = {j: curve(a, *j) for j in jobs}
    md = ["| rig | case | peak [MPa] | vs dry | strain at the peak | mean p at the peak [MPa] | lowest p [MPa] | "
          "wall time [s] |", "|---|---|---|---|---|---|---|---|"]
    name = {"ucs": "UCS (axial stress)", "bts": "Brazilian (sigma_BD)"}
    for (rig, case), c in r.items():
        dry = r[(rig, "dry")]["peak"]
        pm = "-" if case == "dry" else f"{c['p_peak'] / 1e6:.3f}"
        lo = "-" if case == "dry" else f"{c['pmin'] / 1e6:.3f}"
        md.append(f"| {name[rig]} | {case} | {c['peak'] / 1e6:.2f} | {100 * (c['peak'] / dry - 1):+.2f}% | "
                  f"{c['e_peak']:.5f} | {pm} | {lo} | {t[(rig, case)]:.0f} |")
    open(os.path.join(a.out, "saturated.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(11, 7.5))
    sty = {"dry": ("k", "-"), "drained": ("C2", "--"), "sealed": ("C3", "-")}
    for col, rig in enumerate(RIGS):
        for case, (c, ls) in sty.items():
            x = r[(rig, case)]
            ax[0, col].plot(100 * x["e"], x["s"] / 1e6, color=c, ls=ls, label=f"{case}: peak {x['peak'] / 1e6:.2f} MPa")
            if case != "dry":
                ax[1, col].plot(100 * x["e"], x["p"] / 1e6, color=c, ls=ls, label=case)
        ax[0, col].set_xlabel("axial strain [%]" if rig == "ucs" else "platen strain (diametral) [%]")
        ax[0, col].set_ylabel("axial stress [MPa]" if rig == "ucs" else "$\\sigma_{BD}$ [MPa]")
        ax[0, col].set_title(f"{name[rig]}, saturated, zero confinement")
        ax[0, col].legend(fontsize=8)
        ax[1, col].axhline(a.pcav / 1e6, color="C7", ls=":", label="$p_{cav}$")
        ax[1, col].set_xlabel(ax[0, col].get_xlabel())
        ax[1, col].set_ylabel("mean pore pressure [MPa]")
        ax[1, col].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "saturated.png"), dpi=120)
    if not a.check:
        return
    bad = []
    for rig in RIGS:
        dry, dr, se = r[(rig, "dry")], r[(rig, "drained")], r[(rig, "sealed")]
        if abs(dr["peak"] / dry["peak"] - 1) > 0.02:
            bad.append(f"{rig}: drained peak {100 * (dr['peak'] / dry['peak'] - 1):+.2f}% off dry")
        if not (dr["finite"] and se["finite"]):
            bad.append(f"{rig}: non-finite stress or pressure")
        if se["pmin"] < a.pcav * (1 + 1e-9) - 1.0:
            bad.append(f"{rig}: sealed p below p_cav ({se['pmin']:.4g})")
    u, ud = r[("ucs", "sealed")], r[("ucs", "dry")]
    if u["p_peak"] > 0 and not u["peak"] < ud["peak"]:
        bad.append("sealed UCS: pressure up at the peak but no weakening")
    if u["p_peak"] < 0 and u["peak"] < 0.98 * ud["peak"]:
        bad.append("sealed UCS: suction at the peak but weaker than dry")
    if bad:
        raise SystemExit("FAIL: " + "; ".join(bad))
    print("saturated UCS/Brazilian: OK")


if __name__ == "__main__":
    main()
