#!/usr/bin/env python3
"""Checks of the rig decks (examples/ucs, brazilian, triaxial) on small random specimens.

  ucs QS_DIR             : the UCS run here ended at its post-peak drop (stress < drop x peak),
                           its inertial number at the peak is below 1e-4 (quasi-static), and its
                           tangent E50, nu50 (40-60% of the peak) agree with the quasi-static E, nu
                           measured independently on the same specimen by elastic.in (QS_DIR/
                           elastic.txt): E within 5%, nu within 0.03. Writes rig.txt.
  same REF_DIR TOL [E]   : peak (and with E: E50) within TOL (relative) of the run in REF_DIR
                           (half platen speed, or another rank count).
  bts                    : the Brazilian run ended at its post-peak drop, I < 1e-4 at the peak,
                           and at least half of the bond breaks up to the peak lie within D/8 of
                           the loaded diameter (a central split along the loading axis x, the
                           valid Brazilian failure; crushing under the platens fails it).
                           Writes rig.txt.
  calibrated POT TOL QS_DIR ETOL : the UCS run here of the calibrated potential POT
                           (potentials/*.bondgran) on a small specimen: its peak within TOL
                           (relative) of the UCS the calibration reached on the standard prism
                           ('# reached :' line of POT), the post-peak drop, I < 1e-4 at the peak,
                           and E50 within ETOL of the quasi-static E of the same specimen with the
                           same potential (QS_DIR/elastic.txt). Writes rig.txt.
  triax SIG3             : the triaxial run held sigma3 within 2% at the peak and ended at a
                           post-peak drop or emax; writes rig.txt (s3, peak s1).
  effective SIG3 P0 REF_DIR TOL : a saturated, drained triaxial run at total sigma3 SIG3 and back
                           pressure P0 (drained.inc): sigma3 held, and its peak q within TOL of
                           the dry run in REF_DIR at sigma3 - P0 (Terzaghi: contacts and bonds
                           carry sigma - p).
  sealed SIG3 P0         : a sealed, undrained sample (rate.inc at a tiny permeability) in the
                           servo walls at total SIG3, pore water at P0, no axial loading: the
                           side walls hold SIG3 within 1% and the mean pore pressure stays within
                           2% of its value (0.5% over the second half), no bond breaks. The
                           servo counts the water's stiffness; without it the walls and the
                           pressure ring at +-50%.
  limit REF_DIR TOL KIND : this run in mode KIND (undrained or drained) against the coupled run
                           in REF_DIR, in the limit KIND models: q and the mean pore pressure
                           at every common thermo step of stage 2 up to the coupled run's peak
                           within TOL of its largest q, the peak q within TOL; the coupled run's log WARNs that mode KIND would
                           do, and this run's log has no warning that the mode misfits.
  dilatancy P0 PCAV REF_DIR GAIN : dilatancy hardening (saturated-rock issue, item 2): this sealed
                           (undrained) run's peak q exceeds the drained run's in REF_DIR by more
                           than GAIN (relative), its mean pore pressure at the peak has fallen
                           below P0 - 1 MPa (the dilating sample sucked it down) and stays at or
                           above the cavitation pressure PCAV; both ended at a post-peak drop.
  compaction P0 REF_DIR LOSS : compaction weakening (item 3): this sealed run's peak q is below
                           the drained run's in REF_DIR by more than LOSS (relative), with its
                           mean pore pressure at the peak above P0 + 1 MPa (the compacting
                           sample pressed it up); both ended at a post-peak drop.
  peak REF_DIR TOL        : a triaxial run (another rank count) has the peak q of the one in
                           REF_DIR within TOL (relative), both ended at a post-peak drop.
  scaling REF_DIR TOL [differ] : time scaling (PHYSICS 7): this run and the one in REF_DIR
                           at the same Pi = erate L^2 S_s/kappa (rate and mobility scaled
                           together) give the same q and mean pore pressure against axial
                           strain in stage 2: within TOL of the reference's largest q over
                           their common strain range; with 'differ' (a control at another Pi)
                           they must differ by more than TOL.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "specimen"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "triaxial"))
import rigs  # noqa: E402


def ucs_values(d="."):
    log = os.path.join(d, "log.lammps")
    th = rigs.until_failure(rigs.thermo(log))
    ea, el, _ = rigs.strains(th)
    c = rigs.constants(th["stress"], ea, el)
    return c, th["inum"][c["kpeak"]], rigs.stopped_at_drop(log)


def bts_values(d="."):
    log = os.path.join(d, "log.lammps")
    th = rigs.thermo(log)
    k = int(np.argmax(th["sbd"]))
    return th, k, rigs.stopped_at_drop(log)


mode = sys.argv[1]
if mode == "ucs":
    c, inum, drop = ucs_values()
    E, nu = (float(v) for v in open(os.path.join(sys.argv[2], "elastic.txt")).read().split()[:2])
    print(f"UCS {c['peak']:.5g} Pa, E50 {c['E']:.5g} Pa, nu50 {c['nu']:.4f}, I at peak {inum:.3g}; "
          f"quasi-static E {E:.5g} Pa, nu {nu:.4f}")
    print(f"E50 / E - 1 = {c['E'] / E - 1:+.4f}, nu50 - nu = {c['nu'] - nu:+.4f}")
    assert drop, "the run did not end at its post-peak drop"
    assert inum < 1e-4, "inertial number at the peak >= 1e-4: not quasi-static"
    assert abs(c["E"] / E - 1) <= 0.05, "E50 of the rig and the quasi-static E differ by more than 5%"
    assert abs(c["nu"] - nu) <= 0.03, "nu50 of the rig and the quasi-static nu differ by more than 0.03"
    open("rig.txt", "w").write(f"{c['peak']:.10g} {c['E']:.10g} {c['nu']:.6g}\n")
elif mode == "calibrated":
    pot, tol, qs, etol = sys.argv[2], float(sys.argv[3]), sys.argv[4], float(sys.argv[5])
    reached = {}
    for ln in open(pot):
        if ln.startswith("# reached"):
            w = ln.split(":", 1)[1].split()
            reached = {w[i]: float(w[i + 1]) for i in range(0, len(w) - 1, 2)}
    assert "ucs" in reached and "E" in reached, f"no '# reached : ... ucs ...' line in {pot}"
    c, inum, drop = ucs_values()
    E, nu = (float(v) for v in open(os.path.join(qs, "elastic.txt")).read().split()[:2])
    print(f"{os.path.basename(pot)}: UCS {c['peak']:.5g} Pa here, {reached['ucs']:.5g} Pa calibrated "
          f"({c['peak'] / reached['ucs'] - 1:+.4f}, allowed {tol:g}); E50 {c['E']:.5g} Pa, nu50 {c['nu']:.4f}, "
          f"I at peak {inum:.3g}")
    print(f"quasi-static here E {E:.5g} Pa ({E / reached['E'] - 1:+.4f} vs calibrated {reached['E']:.5g}), nu {nu:.4f}; "
          f"E50 / E - 1 = {c['E'] / E - 1:+.4f} (allowed {etol:g}), nu50 - nu = {c['nu'] - nu:+.4f}")
    assert drop, "the run did not end at its post-peak drop"
    assert inum < 1e-4, "inertial number at the peak >= 1e-4: not quasi-static"
    assert abs(c["peak"] / reached["ucs"] - 1) <= tol, f"UCS not within {tol} of the calibrated value"
    assert abs(c["E"] / E - 1) <= etol, f"E50 of the rig and the quasi-static E differ by more than {etol}"
    open("rig.txt", "w").write(f"{c['peak']:.10g} {c['E']:.10g} {c['nu']:.6g}\n")
elif mode == "same":
    ref, tol = sys.argv[2], float(sys.argv[3])
    withE = len(sys.argv) > 4 and sys.argv[4] == "E"
    log = "log.lammps"
    if os.path.exists(os.path.join(ref, "rig.txt")) and "sbd" in rigs.thermo(log):
        th, k, drop = bts_values()
        peak, rpeak = th["sbd"][k], float(open(os.path.join(ref, "rig.txt")).read().split()[0])
        print(f"BTS {peak:.6g} Pa, reference {rpeak:.6g} Pa ({peak / rpeak - 1:+.4f})")
        assert drop, "the run did not end at its post-peak drop"
        assert abs(peak / rpeak - 1) <= tol, f"BTS differs from the reference by more than {tol}"
    else:
        c, inum, drop = ucs_values()
        rp, rE, _ = (float(v) for v in open(os.path.join(ref, "rig.txt")).read().split())
        print(f"UCS {c['peak']:.6g} Pa (reference {rp:.6g}, {c['peak'] / rp - 1:+.4f}), "
              f"E50 {c['E']:.6g} Pa (reference {rE:.6g}, {c['E'] / rE - 1:+.4f}), I at peak {inum:.3g}")
        assert drop, "the run did not end at its post-peak drop"
        assert abs(c["peak"] / rp - 1) <= tol, f"UCS differs from the reference by more than {tol}"
        if withE:
            assert abs(c["E"] / rE - 1) <= tol, f"E50 differs from the reference by more than {tol}"
elif mode == "bts":
    th, k, drop = bts_values()
    D = None
    for ln in open("log.lammps", errors="replace"):
        if ln.startswith("rig: Brazilian, D "):
            D = float(ln.split()[3])
    rows = [ln.split(",") for ln in open("breaks.csv").read().splitlines()[1:] if ln]
    y = np.array([float(r[3]) for r in rows])
    step = np.array([float(r[0]) for r in rows])
    upto = y[step <= th["Step"][k]]
    central = np.mean(np.abs(upto) < D / 8) if len(upto) else 0.0
    print(f"BTS {th['sbd'][k]:.5g} Pa, I at peak {th['inum'][k]:.3g}, breaks up to the peak {len(upto)}, "
          f"within D/8 of the loaded diameter {100 * central:.0f}%")
    assert drop, "the run did not end at its post-peak drop"
    assert th["inum"][k] < 1e-4, "inertial number at the peak >= 1e-4: not quasi-static"
    assert len(upto) >= 10 and central >= 0.5, "the disc did not split along the loaded diameter"
    open("rig.txt", "w").write(f"{th['sbd'][k]:.10g}\n")
elif mode == "triax":
    from plot_triaxial import analyse
    sig3 = float(sys.argv[2])
    _, _, _, _, c = analyse("log.lammps")
    print(f"sigma3 {c['s3']:.5g} Pa (target {sig3:.5g}), peak q {c['peak']:.5g} Pa, sigma1 {c['s1']:.5g} Pa, "
          f"I at peak {c['inum']:.3g}, ended at a drop: {c['drop']}")
    assert abs(c["s3"] / sig3 - 1) <= 0.02, "the side walls did not hold sigma3 within 2% at the peak"
    assert c["inum"] < 1e-4, "inertial number at the peak >= 1e-4: not quasi-static"
    open("rig.txt", "w").write(f"{c['s3']:.10g} {c['s1']:.10g}\n")
elif mode == "effective":
    from plot_triaxial import analyse
    sig3, p0, ref, tol = float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], float(sys.argv[5])
    _, _, _, _, c = analyse("log.lammps")
    rs3, rs1 = (float(v) for v in open(os.path.join(ref, "rig.txt")).read().split())
    rq = rs1 - rs3
    print(f"saturated: sigma3 {c['s3']:.5g} Pa (target {sig3:.5g}), p0 {p0:.4g} Pa, peak q {c['peak']:.5g} Pa; "
          f"dry at sigma3 {rs3:.5g} Pa: peak q {rq:.5g} Pa ({c['peak'] / rq - 1:+.4f}, allowed {tol:g})")
    assert abs(c["s3"] / sig3 - 1) <= 0.02, "the side walls did not hold the total sigma3 within 2% at the peak"
    assert abs(rs3 / (sig3 - p0) - 1) <= 0.02, "the dry reference is not at sigma3 - p0"
    assert abs(c["peak"] / rq - 1) <= tol, f"peak q off the dry run at sigma3 - p0 by more than {tol}"
elif mode == "sealed":
    sig3, p0 = float(sys.argv[2]), float(sys.argv[3])
    th = rigs.thermo("log.lammps")
    k = np.nonzero(th["stage"] == 2)[0]
    s3, p, nb = th["s3"][k[1:]], th["pp[1]"][k[1:]], th["nbond"][k]
    e3 = np.max(np.abs(s3 / sig3 - 1))
    ep = np.max(np.abs(p / p0 - 1))
    ep2 = np.max(np.abs(p[len(p) // 2:] / p0 - 1))
    print(f"sealed: {len(k)} rows of stage 2, max |s3/sigma3 - 1| {e3:.2e}, max |p/p0 - 1| {ep:.2e} "
          f"({ep2:.2e} over the second half), bonds {nb[0]:.0f} -> {nb[-1]:.0f}")
    assert len(k) >= 8, "too few thermo rows in stage 2"
    assert e3 <= 0.01, "the side walls did not hold sigma3 within 1%"
    assert ep <= 0.02 and ep2 <= 0.005, "the mean pore pressure drifted or rang"
    assert nb[-1] == nb[0], "bonds broke in a sample at rest"
elif mode == "limit":
    ref, tol, kind = sys.argv[2], float(sys.argv[3]), sys.argv[4]
    a, b = rigs.thermo("log.lammps"), rigs.thermo(os.path.join(ref, "log.lammps"))
    ka, kb = a["stage"] == 2, b["stage"] == 2
    # up to the earlier of the two peaks: after it the fracture pattern (chaotic) decides
    # (the coupled end-drained run may peak a few hundred steps after the drained mode)
    pstep = lambda t, m: t["Step"][m][np.argmax((t["s1"] - t["s3"])[m])]
    kb_all = kb.copy()
    kb &= b["Step"] <= min(pstep(a, ka), pstep(b, kb))
    steps, ia, ib = np.intersect1d(a["Step"][ka], b["Step"][kb], return_indices=True)
    q = lambda t, m, i: (t["s1"] - t["s3"])[m][i]
    p = lambda t, m, i: t["pp[1]"][m][i]
    qa, qb, pa, pb = q(a, ka, ia), q(b, kb, ib), p(a, ka, ia), p(b, kb, ib)
    qs = np.max(np.abs(qb))
    eq = np.max(np.abs(qa - qb)) / qs
    ep = np.max(np.abs(pa - pb)) / qs  # the pressure's error on the stress scale it acts on
    print(f"mode {kind} vs coupled over {len(steps)} common steps to the peak: q within {eq:.2e} and p within "
          f"{ep:.2e} of max|q| {qs:.4g} Pa (largest |p - p0| {np.max(np.abs(pb - pb[0])):.4g} Pa); "
          f"peak q {np.max(q(a, ka, slice(None))):.6g} vs {np.max(q(b, kb_all, slice(None))):.6g} Pa")
    assert len(steps) >= 20, "too few common thermo rows"
    assert eq <= tol, f"q of mode {kind} off the coupled run by more than {tol}"
    assert ep <= tol, f"pore pressure of mode {kind} off the coupled run by more than {tol}"
    pk = lambda t, m: np.max((t["s1"] - t["s3"])[m])
    assert abs(pk(a, ka) / pk(b, kb_all) - 1) <= tol, "peak q off the coupled run"
    wref = open(os.path.join(ref, "log.lammps"), errors="replace").read()
    assert f"mode {kind} gives the same" in wref, f"the coupled run did not recommend mode {kind}"
    assert "WARNING: Fix sp/porepressure: mode" not in open("log.lammps", errors="replace").read(), \
        "the limit mode warned that it misfits the scene"
elif mode == "dilatancy":
    from plot_triaxial import analyse
    p0, pcav, ref, gain = float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], float(sys.argv[5])
    _, _, _, _, a = analyse("log.lammps")
    _, _, _, _, b = analyse(os.path.join(ref, "log.lammps"))
    t = rigs.thermo("log.lammps")
    m = t["stage"] == 2
    k = int(np.argmax((t["s1"] - t["s3"])[m]))
    pk, pmin = t["pp[1]"][m][k], t["pp[2]"][m].min()
    print(f"sealed peak q {a['peak']:.6g} Pa, drained {b['peak']:.6g} Pa ({a['peak'] / b['peak'] - 1:+.3f}, "
          f"needed > {gain:g}); mean p at the peak {pk:.6g} Pa (p0 {p0:g}), lowest grain p {pmin:.6g} Pa "
          f"(p_cav {pcav:g})")
    assert a["drop"] and b["drop"], "a run did not reach its post-peak drop"
    assert a["peak"] > (1.0 + gain) * b["peak"], "no dilatancy hardening: the sealed peak is not above the drained"
    assert pk < p0 - 1e6, "the pore pressure did not fall at the peak"
    assert pmin >= pcav - 1.0, "a grain's pressure went below the cavitation pressure"
elif mode == "compaction":
    from plot_triaxial import analyse
    p0, ref, loss = float(sys.argv[2]), sys.argv[3], float(sys.argv[4])
    _, _, _, _, a = analyse("log.lammps")
    _, _, _, _, b = analyse(os.path.join(ref, "log.lammps"))
    t = rigs.thermo("log.lammps")
    m = t["stage"] == 2
    pk = t["pp[1]"][m][int(np.argmax((t["s1"] - t["s3"])[m]))]
    print(f"sealed peak q {a['peak']:.6g} Pa, drained {b['peak']:.6g} Pa ({a['peak'] / b['peak'] - 1:+.3f}, "
          f"needed < -{loss:g}); mean p at the peak {pk:.6g} Pa (p0 {p0:g})")
    assert a["drop"] and b["drop"], "a run did not reach its post-peak drop"
    assert a["peak"] < (1.0 - loss) * b["peak"], "no compaction weakening: the sealed peak is not below the drained"
    assert pk > p0 + 1e6, "the pore pressure did not rise at the peak"
elif mode == "peak":
    from plot_triaxial import analyse
    ref, tol = sys.argv[2], float(sys.argv[3])
    _, _, _, _, a = analyse("log.lammps")
    _, _, _, _, b = analyse(os.path.join(ref, "log.lammps"))
    print(f"peak q {a['peak']:.6g} Pa, reference {b['peak']:.6g} Pa ({a['peak'] / b['peak'] - 1:+.2e}, "
          f"allowed {tol:g}); both at a drop: {a['drop']}, {b['drop']}")
    assert a["drop"] and b["drop"], "a run did not reach its post-peak drop"
    assert abs(a["peak"] / b["peak"] - 1) <= tol, f"peak q differs by more than {tol}"
elif mode == "scaling":
    ref, tol = sys.argv[2], float(sys.argv[3])
    differ = len(sys.argv) > 4 and sys.argv[4] == "differ"

    def curve(path):
        t = rigs.thermo(path)
        k = t["stage"] == 2
        ea = 1.0 - t["hgt"][k] / t["hgt"][k][0]
        return ea, (t["s1"] - t["s3"])[k], t["pp[1]"][k]

    ea, qa, pa = curve("log.lammps")
    eb, qb, pb = curve(os.path.join(ref, "log.lammps"))
    hi = min(ea.max(), eb.max())
    g = eb[(eb > 0.05 * hi) & (eb <= hi)]
    assert len(g) >= 20 and np.all(np.diff(ea) >= 0), "too few rows or a non-monotonic axial strain"
    qs = np.max(np.abs(qb))
    eq = np.max(np.abs(np.interp(g, ea, qa) - np.interp(g, eb, qb))) / qs
    ep = np.max(np.abs(np.interp(g, ea, pa) - np.interp(g, eb, pb))) / qs
    print(f"same-Pi curves over axial strain {g[0]:.3g}-{g[-1]:.3g}: q within {eq:.3e}, p within {ep:.3e} "
          f"of max q {qs:.4g} Pa (tolerance {tol}{', must differ' if differ else ''})")
    if differ:
        assert max(eq, ep) > tol, "a run at another Pi gives the same curve: the check cannot tell"
    else:
        assert eq <= tol and ep <= tol, f"curves at the same Pi differ by more than {tol}"
else:
    raise SystemExit(f"unknown mode {mode}")
print("OK")
