#!/usr/bin/env python3
"""bench/yade_terzaghi: PORE_SP and YADE DEM-PFV on the same Terzaghi column, each against
its own analytic solution (the series and Duhamel ramp of examples/terzaghi/terzaghi_case.py,
the project's checker, with each code's measured M, H, porosity/storage and permeability).
usage: report.py OUT_DIR RESULTS.md PNG
OUT_DIR holds poresp_<name>/{drained,coupled} (with time.txt of each process and
args.txt: dt nramp Kf of the run), yade.json / yade.time (the same fluid) and optionally
yade_water.json / yade_water.time (incompressible), written by run.sh."""
import datetime
import glob
import json
import math
import os
import platform
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "../.."))
sys.path.insert(0, os.path.join(REPO, "unittest"))
sys.path.insert(0, os.path.join(REPO, "examples/terzaghi"))
sys.path.insert(0, os.path.join(REPO, "bench"))
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import poresp_io as io  # noqa: E402
import terzaghi_case as tc  # noqa: E402
from report_common import cpu_model  # noqa: E402

TARGETS = (0.05, 0.2, 0.5)
SLAB = 1e-3  # layer width of the profile error [m], the checker's


def read_time(path):
    """/usr/bin/time -f '%e %U' output: (wall, user) [s]."""
    w = open(path).read().split()
    return float(w[-2]), float(w[-1])


def poresp(run_dir):
    """The PORE_SP column of one configuration: errors at TARGETS, profiles, timings."""
    args = dict(line.split() for line in open(f"{run_dir}/args.txt"))
    tc.DT, tc.NRAMP, tc.KF = float(args["dt"]), int(args["nramp"]), float(args["Kf"])
    c = tc.Case(f"{run_dir}/drained", f"{run_dir}/coupled")
    rows = c.errors(f"{run_dir}/coupled", TARGETS)
    steps = sorted(int(s) for s in c.t["Step"]
                   if s > c.step0 and os.path.exists(f"{run_dir}/coupled/prof.{int(s)}.txt"))
    prof = []
    for Tt in TARGETS:
        st = min(steps, key=lambda s: abs(c.T(s) - Tt))
        lm = c.layer_means(io.dump(f"{run_dir}/coupled/prof.{st}.txt"))
        prof.append((float(c.T(st)), (c.z_drain - lm[:, 0]) / c.H, lm[:, 1] / c.p0))
    fix_s = loop_s = None
    nsteps = natoms = None
    for line in open(f"{run_dir}/coupled/log.lammps", errors="replace"):
        if "s in the fix of" in line:
            w = line.split()
            fix_s = float(w[w.index("in") - 2])
        if line.startswith("Loop time of"):
            w = line.split()
            loop_s, nsteps, natoms = float(w[3]), int(w[8]), int(w[11])
    t = {k: read_time(f"{run_dir}/{k}/time.txt") for k in ("prep", "drained", "coupled")
         if os.path.exists(f"{run_dir}/{k}/time.txt")}
    return dict(case=c, rows=rows, prof=prof, fix_s=fix_s, loop_s=loop_s, nsteps=nsteps,
                natoms=natoms, times=t, args=args, n=c.n, M=c.M, H=c.H, k=c.K, cv=c.cv, p0=c.p0,
                Ss=c.n / tc.KF, Kf=tc.KF)


def yade_case(r):
    """A terzaghi_case.Case with YADE's measured M, H, p0, c_v (same analytic code)."""
    c = tc.Case.__new__(tc.Case)
    c.M, c.H0, c.H, c.p0, c.K, c.cv = r["M"], r["H"], r["H"], r["p0"], r["k"], r["cv"]
    c.Tr = c.cv * r["t_ramp"] / c.H ** 2
    return c


def yade(path, time_path):
    r = json.load(open(path))
    c = yade_case(r)
    s_final = c.H0 * tc.Q / c.M
    hist_t = np.array(r["hist"]["t"])
    hist_h = np.array(r["hist"]["H"])
    rows, prof = [], []
    for p in r["profiles"]:
        T = c.cv * p["t"] / c.H ** 2
        y, pp = np.array(p["y"]), np.array(p["p"])
        lm = []
        for lo in np.arange(0.0, c.H, SLAB):
            sel = (y >= lo) & (y < min(lo + SLAB, c.H))
            if sel.sum() >= 10:
                lm.append((y[sel].mean(), pp[sel].mean()))
        lm = np.array(lm)
        err = max(abs(pv - c.pressure([c.H - yv], T)[0]) / c.p0 for yv, pv in lm)
        i = int(np.argmin(abs(hist_t - p["t"])))
        s_num = c.H0 - hist_h[i]
        T_s = c.cv * hist_t[i] / c.H ** 2
        s_exact = c.settlement(T_s)
        rows.append((T, err, abs(s_num - s_exact) / s_final, s_num, s_exact))
        prof.append((T, (c.H - lm[:, 0]) / c.H, lm[:, 1] / c.p0))
    wall, user = read_time(time_path)
    return dict(case=c, rows=rows, prof=prof, r=r, wall=wall, user=user)


def version(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=60).stdout.strip().splitlines()[0]
    except Exception:  # noqa: BLE001
        return "?"


def main():
    out, md, png = sys.argv[1:4]
    Y = yade(f"{out}/yade.json", f"{out}/yade.time")
    W = yade(f"{out}/yade_water.json", f"{out}/yade_water.time") if os.path.exists(f"{out}/yade_water.json") else None
    P = {os.path.basename(d)[len("poresp_"):]: poresp(d) for d in sorted(glob.glob(f"{out}/poresp_*"))}
    r = Y["r"]
    yc = r["engine_times"]
    y_cons = r["t_consolidation"]
    y_flow = r["t_flow_engine"]
    lines = []
    A = lines.append
    dirty = version(['git', '-C', REPO, 'status', '--porcelain', '--untracked-files=no', '--', '.',
                     ':!bench/yade_terzaghi/RESULTS.md', ':!bench/yade_terzaghi/yade_terzaghi.png'])
    dirty = '' if dirty == '?' else ' + uncommitted changes'
    A("# PORE_SP and YADE DEM-PFV on the same Terzaghi column")
    A("")
    A(f"Generated by `bench/yade_terzaghi/run.sh` on {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC; "
      f"machine: {cpu_model()}, {os.cpu_count()} cores (shared), {platform.system()} {platform.release()}; "
      f"one thread each (YADE `-j1`, LIGGGHTS serial), run one after the other.")
    A(f"Versions: YADE {r['yade_version']} (Debian package), "
      f"{version(['dpkg-query', '-W', '-f', 'yade ${Version}', 'yade'])}; "
      f"LIGGGHTS {version(['dpkg-query', '-W', '-f', 'liggghts ${Version}', 'liggghts'])} with PORE_SP "
      f"(`build/liggghts-poresp`, commit {version(['git', '-C', REPO, 'rev-parse', '--short', 'HEAD'])}"
      f"{dirty}).")
    A("")
    A("Rerun (about 1.5 minutes, one core at a time): `bench/yade_terzaghi/run.sh` "
      "(env `PORESP_EXTRA='...'` adds a PORE_SP run with further fix sp/porepressure keywords, see run.sh).")
    A("")
    A("## The problem")
    A("")
    p0 = next(iter(P.values()))
    A("| | PORE_SP (examples/terzaghi) | YADE DEM-PFV (yade_terzaghi.py) |")
    A("|---|---|---|")
    A(f"| particles | {p0['natoms']} (sc lattice 8×8×25 of 0.9/1.0/1.1 mm, settled) | "
      f"{r['placed']} (random cloud, radii 0.45–0.55 mm uniform, compacted by the top wall) |")
    A("| section, sides | 8.5 × 8.5 mm, periodic | 8.5 × 8.5 mm, frictionless rigid walls (no flux) |")
    A(f"| H at the load step [mm] | {p0['H']*1e3:.2f} | {r['H']*1e3:.2f} |")
    A("| contacts | Hertz–Mindlin, E 5e7 Pa, ν 0.25, μ 0.5, e 0.2 | linear (FrictMat), "
      f"E {r['young']:.3g} Pa (kn = E r), ks/kn 0.25, μ 0.5, Cundall damping 0.2 |")
    A("| load | σ0 100 kPa (preload 130), step q = 20 kPa ramped over 1 ms | same |")
    A("| drainage | porous top platen p = 0 (`drained_wall`), impermeable base | "
      "top wall p = 0 (`bndCondIsPressure`), base and sides no-flux |")
    A(f"| permeability k [m²], μ [Pa s] | {p0['k']:.3g} prescribed, 1e-3 | "
      f"{r['k']:.4g} measured (steady flow, `permeabilityFactor` {r['permeabilityFactor']:.4g}; "
      f"Poiseuille default gives {r['k_factor1']:.3g}), 1e-3 |")
    A(f"| fluid storage S_s [1/Pa] | n0/K_f = {p0['n']:.3g}/{p0['Kf']:.3g} = {p0['Ss']:.3g} | "
      f"n/`fluidBulkModulus` = {r['porosity_flow']:.4f}/{r['Kf_yade']:.4g} = {r['Ss']:.3g} |")
    A(f"| DEM step [s] | {float(p0['args']['dt']):.3g} (deck) | {r['dt']:.3g} "
      "(GlobalStiffnessTimeStepper × 0.8, then fixed) |")
    A(f"| drained M [MPa] (same step q, same pack) | {p0['M']/1e6:.3f} | {r['M']/1e6:.3f} |")
    A(f"| c_v = (k/μ) / (1/M + S_s) [m²/s] | {p0['cv']:.4g} | {r['cv']:.4g} |")
    A(f"| p0 / q | {p0['p0']/tc.Q:.4f} | {r['p0']/tc.Q:.4f} |")
    A("")
    A("## Results")
    A("")
    A("Errors: largest 1 mm layer mean off the analytic p (% of p0), settlement off the analytic "
      "one (% of the final), at the time factors T nearest 0.05 / 0.2 / 0.5 of each code's own c_v. "
      "Times: wall clock of the whole process (`/usr/bin/time`), and of the consolidation alone.")
    A("")
    A("| code | configuration | profile error [% p0] | max | settlement error [% final] | "
      "consolidation wall / CPU [s] | of it in the fluid [s] | DEM steps × Δt | "
      "whole pipeline wall / CPU [s] |")
    A("|---|---|---|---|---|---|---|---|---|")
    y_pipe, y_pipe_cpu = Y["wall"], Y["user"]
    y_cpu = r["cpu_consolidation"]
    res_rows = []
    for name, p in P.items():
        e = [row[1] * 100 for row in p["rows"]]
        s = [row[2] * 100 for row in p["rows"]]
        pipe = sum(v[0] for v in p["times"].values())
        pipe_cpu = sum(v[1] for v in p["times"].values())
        cons, cons_cpu = p["times"]["coupled"]
        res_rows.append((name, max(e), max(s), cons, cons_cpu, pipe, pipe_cpu))
        A(f"| PORE_SP | {p['args'].get('label', name).replace('_', ' ')} | " + " / ".join(f"{x:.2f}" for x in e) +
          f" | {max(e):.2f} | " + " / ".join(f"{x:.2f}" for x in s) +
          f" | {cons:.1f} / {cons_cpu:.1f} | {p['fix_s']:.1f} (fix) | {p['nsteps']} × {float(p['args']['dt']):.3g} s"
          f" | {pipe:.1f} / {pipe_cpu:.1f} |")
    ye = [row[1] * 100 for row in Y["rows"]]
    ys = [row[2] * 100 for row in Y["rows"]]
    A(f"| YADE | FlowEngine, CHOLMOD (`useSolver 3`), remesh every {r.get('mesh', 200)} steps | "
      + " / ".join(f"{x:.2f}" for x in ye) + f" | {max(ye):.2f} | " + " / ".join(f"{x:.2f}" for x in ys) +
      f" | {y_cons:.1f} / {y_cpu:.1f} | {y_flow:.1f} (FlowEngine) | {r['steps_consolidation']} × {r['dt']:.3g} s"
      f" | {y_pipe:.1f} / {y_pipe_cpu:.1f} |")
    A("")
    A("Speed-up of PORE_SP over YADE (YADE's time / PORE_SP's; above 1: PORE_SP faster) and accuracy:")
    A("")
    A("| PORE_SP configuration | consolidation wall | consolidation CPU | pipeline wall | pipeline CPU | "
      "CPU per simulated second | CPU per DEM step | fluid part per simulated second | "
      "max profile error PORE_SP / YADE | max settlement error PORE_SP / YADE |")
    A("|---|---|---|---|---|---|---|---|---|---|")
    y_sim = r["steps_consolidation"] * r["dt"]
    for (name, e, s, cons, cons_cpu, pipe, pipe_cpu), p in zip(res_rows, P.values()):
        p_sim = p["nsteps"] * float(p["args"]["dt"])
        A(f"| {p['args'].get('label', name).replace('_', ' ')} | {y_cons/cons:.2f}× | {y_cpu/cons_cpu:.2f}× | "
          f"{y_pipe/pipe:.2f}× | {y_pipe_cpu/pipe_cpu:.2f}× | "
          f"{(y_cpu/y_sim)/(cons_cpu/p_sim):.2f}× | {(y_cpu/r['steps_consolidation'])/(cons_cpu/p['nsteps']):.2f}× | "
          f"{(y_flow/y_sim)/(p['fix_s']/p_sim):.2f}× | "
          f"{e:.2f} / {max(ye):.2f} | {s:.2f} / {max(ys):.2f} |")
    A("")
    A("CPU: user time (`/usr/bin/time` %U; YADE's consolidation: `time.process_time()` around `O.run`); "
      "the fluid part: the fix's own timer (its log line) and YADE's `flow.execTime` (wall clock, "
      "`O.timingEnabled`).")
    A("")
    A("YADE's stages (in-process timers): prep " + f"{r['t_prep']:.1f} s, drained M {r['t_drained']:.1f} s, "
      f"permeability {r['t_perm']:.1f} s, consolidation {y_cons:.1f} s; engines in the consolidation: " +
      ", ".join(f"{k} {v:.1f} s" for k, v in yc.items() if v >= 0.05) + f"; {r['ncells']} pore cells.")
    A("")
    if W is not None:
        w = W["r"]
        we = [row[1] * 100 for row in W["rows"]]
        ws = [row[2] * 100 for row in W["rows"]]
        A("## Water")
        A("")
        A("YADE with an incompressible fluid (`fluidBulkModulus` 0, its default: the water limit; p0 = q, "
          f"c_v = k M/μ = {w['cv']:.4g} m²/s, same pack and k, M {w['M']/1e6:.3f} MPa at this step), "
          f"at PORE_SP's DEM step {w['dt']:.3g} s; PORE_SP with water (K_f 2.2e9, S_s 4.5e-11 against "
          "1/M 3e-7: the same limit) timed over its first 1000 steps after the load step and scaled to "
          "YADE's run length (the same physical time):")
        A("")
        A("| water | profile error [% p0] | settlement error [% final] | consolidation CPU [s] | DEM steps |")
        A("|---|---|---|---|---|")
        A("| YADE DEM-PFV | " + " / ".join(f"{x:.2f}" for x in we) + " | " + " / ".join(f"{x:.2f}" for x in ws) +
          f" | {w['cpu_consolidation']:.1f} | {w['steps_consolidation']} |")
        pr = f"{out}/probe_water"
        if os.path.exists(f"{pr}/coupled/time.txt"):
            t = io.thermo(f"{pr}/coupled/log.lammps")
            sub = t[[k for k in t if k.endswith("pp[7]")][0]]
            wall, cpu = read_time(f"{pr}/coupled/time.txt")
            nst = int(t["Step"][-1] - t["Step"][0])
            est = cpu / nst * w["steps_consolidation"]
            A(f"| PORE_SP, explicit diffusion (`every 5`; {int(np.nanmax(sub))} diffusion sub-cycles per update) | – | – | "
              f"{est:.0f} (estimated: {cpu:.1f} s for {nst} steps) | {w['steps_consolidation']} |")
            A("")
            A(f"With water YADE is about {est / w['cpu_consolidation']:.0f}× faster than PORE_SP's explicit "
              "diffusion; the implicit diffusion (branch `implicit`) is the PORE_SP row to add here "
              "(`PORESP_CONFIGS= PORESP_KF=2.2e9 PORESP_STEPS=10500 PORESP_EXTRA='diffusion implicit' "
              "bench/yade_terzaghi/run.sh`).")
        A("")
    A("![profiles](yade_terzaghi.png)")
    A("")
    A("<!-- notes below this line are kept by report.py -->")
    mark = "<!-- notes below this line are kept by report.py -->"
    notes = ""
    if os.path.exists(md):
        old = open(md).read()
        if mark in old:
            notes = old.split(mark, 1)[1]
    open(md, "w").write("\n".join(lines) + (notes or "\n"))

    # figure: profiles of both against their analytic at the same T, settlement
    fig, axs = plt.subplots(1, 2, figsize=(11, 5))
    dd = np.linspace(0, 1, 200)
    cols = ("C0", "C1", "C2")
    first = next(iter(P.values()))
    for (T, d, p), col in zip(first["prof"], cols):
        axs[0].plot(p, d, "o", color=col, ms=5, mfc="none", label=f"PORE_SP T = {T:.3f}")
        c = first["case"]
        axs[0].plot(c.pressure(dd * c.H, T) / c.p0, dd, "-", color=col, lw=1)
    for (T, d, p), col in zip(Y["prof"], cols):
        axs[0].plot(p, d, "s", color=col, ms=4, label=f"YADE T = {T:.3f}")
        c = Y["case"]
        axs[0].plot(c.pressure(dd * c.H, T) / c.p0, dd, "--", color=col, lw=1)
    axs[0].invert_yaxis()
    axs[0].set_xlabel("p / p0 (1 mm layer means)")
    axs[0].set_ylabel("depth below the drained top / H")
    axs[0].set_title("pore pressure: symbols DEM, lines Terzaghi (solid PORE_SP, dashed YADE)", fontsize=9)
    axs[0].legend(fontsize=7)
    c = first["case"]
    Tp = c.T(c.t["Step"])
    axs[1].plot(Tp, (c.t[c.zc][0] - c.t[c.zc]) / (c.H0 * tc.Q / c.M), ".", ms=2, color="C0", label="PORE_SP")
    Ts = np.linspace(0, max(Tp.max(), 0.6), 300)
    axs[1].plot(Ts, [c.settlement(T) / (c.H0 * tc.Q / c.M) for T in Ts], "-", color="C0", lw=1)
    c = Y["case"]
    ht = np.array(r["hist"]["t"])
    axs[1].plot(c.cv * ht / c.H ** 2, (c.H0 - np.array(r["hist"]["H"])) / (c.H0 * tc.Q / c.M), ".", ms=2,
                color="C3", label="YADE")
    axs[1].plot(Ts, [c.settlement(T) / (c.H0 * tc.Q / c.M) for T in Ts], "--", color="C3", lw=1)
    axs[1].set_xlabel("T = c_v t / H²")
    axs[1].set_ylabel("settlement / final")
    axs[1].set_title("settlement: dots DEM, lines Terzaghi with each code's M", fontsize=9)
    axs[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print(open(md).read())


if __name__ == "__main__":
    main()
