#!/usr/bin/env python3
"""Calibrate pair_style bond/gran parameters against rock targets on the example rigs.

    tools/calibrate_bonds.py --name lac_du_bonnet_granite --E 69e9 --nu 0.26 --ucs 200e6 --bts 9e6
        [--tol 0.05] [--tol-strength TOL] [--priority ucs|bts] [--max-iter 6] [--np 1]
        [--workdir DIR] [--out FILE] [--start FILE] [--reuse] [--set NAME=VALUE ...]
        [--source TEXT ...] [--lab NAME=VALUE ...]
        [--prism W H] [--disc D T] [--rmax R] [--seed 1]

Rigs, at the decks' default (converged) strain rate (bench/rigs/rate.sh):
  elastic  examples/specimen/elastic.in along z on the prism: quasi-static E, nu between two
           stress-servo equilibria (no bond may break). These are the E and nu calibrated; the
           UCS rig's tangent values at 50% of the peak (E50, nu50) are reported beside them.
  UCS      examples/ucs/ucs.in on the prism (peak axial stress; the run must end at its
           post-peak drop).
  BTS      examples/brazilian/brazilian.in on the flattened disc (peak of Hondros' centre stress).
Specimens: random packings from examples/specimen/make_specimen.py (prism W x W x H, disc D x T,
r_max R, r_max/r_min 1.66, seeds --seed and --seed + 1), made once in the work folder.

Iteration (each relation is what the model gives, used as a Newton-like update):
  1. E, nu: the bond part of E is proportional to Eb at fixed kratio and lambda (contacts carry
     little at these stresses): Eb <- Eb E_target / E; nu rises with kratio = kn/ks: secant on
     log(kratio), kratio in [1, 20]. Until both are within tol (relative).
  2. Strengths: the peaks of a brittle bond network scale with a common factor on (sigma_t, coh):
     both are scaled to the priority target (UCS by default). The ratio UCS/BTS is moved with
     coh/sigma_t (secant on log). When the ratio does not respond (it changed by less than 5%
     for a change of coh/sigma_t by 50% or more), or coh/sigma_t would leave [0.5, 20], the
     ratio stage stops and the priority strength alone is matched; once it is within
     --tol-strength the stage ends (further factors of ~1 would only sample the peak's scatter:
     on the 2043-grain prism the UCS moved by 12% for a factor 1.0004 on both strengths).
  3. If the strength parameters changed after the last elastic run, the elastic rig is run again
     with the final set, so that every value written was measured with exactly the written
     parameters.
What a bonded-sphere model reaches: UCS/BTS of about 5 on these random packings with the PC04
strength check (measured, doc/validation_bond_gran.md, bench/rigs/RATIO.md), against 10-25 for rock;
coh/sigma_t (up to the bound 20), lambda, contact friction, rolling resistance and the contact
modulus keep it in 4-6. Bonds that break by their force alone (--set mcf=0) let coh/sigma_t move it:
up to 15 (21 with --set btol=0.3) at the deck defaults (kratio 2.5), but only 7-9 at the kratio of
7-14 that the rocks' nu needs, and with a ductile UCS curve (E50 and nu50 far from the quasi-static
E, nu); the shipped files keep mcf 1. A target set with a higher ratio is therefore not reachable on
both strengths; the tool says which one it missed.
--reuse resumes an interrupted calibration: a finished run folder of the work folder is used
instead of a new run when it was made with the same deck, specimen and parameters (its run.json,
or, for a folder of an earlier invocation without one, its log: every deck line echoed, the
read_data file, the substituted pair_coeff values and the elastic stress levels). The file names
the reused folders. Every value written was still measured with exactly the written parameters.

Output (potentials/<name>.bondgran unless --out): `variable NAME index VALUE` lines (Eb, kratio,
sigt, coh, phi, lambda, btol and any --set) that the rig decks read with -var potential FILE, and
comment lines: '# target :' (the lab values, read by the example plots), '# reached :', '# missed :'
for every target outside tol, '# source :', the specimens, rigs and the iteration history. The file
holds only a parameter set that was run, with the values measured on it; the tool refuses to write
anything else. Exit status 0 when every target was reached, 2 when some were missed (the file is
still written, with the misses named), 1 on an error (nothing written).
"""
import argparse
import glob
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(REPO, "examples", "specimen"))
import rigs  # noqa: E402

import numpy as np  # noqa: E402

KEYS = ("Eb", "kratio", "sigt", "coh", "phi", "lambda", "btol")


class Rigs:
    """Runs the three rigs in numbered folders of the work folder."""

    def __init__(self, a):
        self.a = a
        self.bin = os.environ.get("LIGGGHTS", os.path.join(REPO, "build", "liggghts-poresp"))
        if not os.path.exists(self.bin):
            raise SystemExit(f"ERROR: LIGGGHTS binary {self.bin} not found (build first, or set LIGGGHTS)")
        self.w = os.path.abspath(a.workdir)
        os.makedirs(self.w, exist_ok=True)
        self.n = 0
        self.reused = []
        mk = os.path.join(REPO, "examples", "specimen", "make_specimen.py")
        self.prism = os.path.join(self.w, "prism.data")
        self.disc = os.path.join(self.w, "disc.data")
        self.spec_cmds = [
            [mk, self.prism, "--packing", "random", "--shape", "prism", "--width", str(a.prism[0]),
             "--height", str(a.prism[1]), "--rmax", str(a.rmax), "--seed", str(a.seed)],
            [mk, self.disc, "--packing", "random", "--shape", "disc", "--width", str(a.disc[0]),
             "--height", str(a.disc[1]), "--rmax", str(a.rmax), "--seed", str(a.seed + 1)]]
        if a.specimens:
            self.prism, self.disc = (os.path.abspath(f) for f in a.specimens)
            for f in (self.prism, self.disc):
                if not (os.path.exists(f) and os.path.exists(f.replace(".data", "_spec.in"))):
                    raise SystemExit(f"ERROR: specimen {f} or its _spec.in not found")
            self.spec_cmds = [["given", self.prism], ["given", self.disc]]
        for cmd, f in zip(self.spec_cmds, (self.prism, self.disc)):
            if not os.path.exists(f):
                r = subprocess.run([sys.executable] + cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                print(r.stdout.strip().splitlines()[-2] if r.stdout.strip() else "", flush=True)
                if r.returncode != 0:
                    raise SystemExit(f"ERROR: specimen generation failed:\n{r.stdout}")
        self.porosity = {}
        for f in (self.prism, self.disc):
            spec = f.replace(".data", "_spec.in")
            for ln in open(spec):
                if "spec_porosity_in" in ln:
                    self.porosity[os.path.basename(f)] = float(ln.split()[3])

    def key(self, deck, data, args):
        """What identifies a run: deck and specimen (paths and contents), the -var list, ranks."""
        def sha(f):
            return hashlib.sha1(open(f, "rb").read()).hexdigest()
        spec = data.replace(".data", "_spec.in")
        return dict(deck=deck, deck_sha1=sha(deck), data=data, data_sha1=sha(data), spec_sha1=sha(spec),
                    vars=args, np=self.a.np)

    def find_reusable(self, tag, key, p, extra):
        """--reuse: a finished run folder of this work folder made with exactly this key: its
        run.json (written by this tool after a run) holds the same key, or, for a folder without
        one (a run of an interrupted invocation of this tool), its log shows the same deck (every
        deck line echoed), specimen (read_data), bond and contact parameters (the fully substituted
        pair_coeff line), stress levels (elastic) and a finished rig. Returns the folder or None."""
        for d in sorted(glob.glob(os.path.join(self.w, f"[0-9][0-9]_{tag}"))):
            rj, log = os.path.join(d, "run.json"), os.path.join(d, "log.lammps")
            if not os.path.exists(log):
                continue
            if os.path.exists(rj):
                if json.load(open(rj)).get("key") == key:
                    return d
                continue
            if self.log_matches(log, key, p, extra, tag):
                json.dump(dict(key=key, adopted="matched on its log (deck lines, read_data, pair_coeff, stress levels)"),
                          open(rj, "w"), indent=1)
                return d
        return None

    def log_matches(self, log, key, p, extra, tag):
        lines = [ln.rstrip("\n") for ln in open(log, errors="replace")]
        if any(ln.startswith("ERROR") for ln in lines) or self.a.np != 1:
            return False
        if tag in ("ucs", "bts") and not any(ln.startswith("rig: peak") for ln in lines):
            return False
        if tag == "elastic" and sum(ln.startswith("Loop time") for ln in lines) < 2:
            return False  # both stress stages ran
        have = {ln.rstrip() for ln in lines}
        deck, cont = [], ""
        for ln in open(key["deck"]).read().splitlines():  # LAMMPS echoes a '&' continuation joined
            if ln.rstrip().endswith("&"):
                cont += ln.rstrip()[:-1]
                continue
            deck.append(cont + ln.strip() if cont else ln.rstrip())
            cont = ""
        if any(ln and not ln.startswith("label") and ln not in have and " ".join(ln.split()) not in
               {" ".join(h.split()) for h in have if h.startswith(ln.split()[0])} for ln in deck):
            return False
        if f"read_data {key['data']}" not in have:
            return False
        pc = [ln.split() for ln in lines if ln.startswith("pair_coeff") and "$" not in ln]
        if not pc:
            return False
        pc = pc[-1]
        names = {"Eb": "Eb", "kratio": "kratio", "sigma_t": "sigt", "coh": "coh", "phi": "phi", "lambda": "lambda"}
        used = {names[pc[i]]: float(pc[i + 1]) for i in range(len(pc) - 1) if pc[i] in names}
        if set(p) - set(names.values()):
            return False  # --set variables are not all visible in the log
        if any(float(p[k]) != used.get(k) for k in p):
            return False
        if tag == "elastic":
            S = [float(ln.split()[3]) for ln in lines if ln.startswith("variable S equal") and "$" not in ln]
            if S != [float(extra["s1"]), float(extra["s2"])]:
                return False
        return True

    def run(self, deck, tag, p, data, extra=None):
        self.n += 1
        args = [[k, repr(v) if isinstance(v, float) else str(v)] for k, v in list(p.items()) + list((extra or {}).items())]
        key = self.key(deck, data, args)
        if self.a.reuse:
            d = self.find_reusable(tag, key, p, extra or {})
            if d:
                print(f"  reuse {d} (same deck, specimen and parameters)", flush=True)
                self.reused.append(os.path.basename(d))
                return d
        d = os.path.join(self.w, f"{self.n:02d}_{tag}")
        while self.a.reuse and os.path.exists(d):  # keep the folders that may be reused
            self.n += 1
            d = os.path.join(self.w, f"{self.n:02d}_{tag}")
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        cmd = []
        if self.a.np > 1:
            cmd = ["mpirun", "--oversubscribe", "-np", str(self.a.np)]
            if os.geteuid() == 0:
                cmd.insert(1, "--allow-run-as-root")
        cmd += [self.bin, "-in", deck, "-log", "log.lammps", "-screen", "screen.txt",
                "-var", "data", data, "-var", "spec", data.replace(".data", "_spec.in")]
        for k, v in args:
            cmd += ["-var", k, v]
        r = subprocess.run(cmd, cwd=d, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if r.returncode != 0:
            errs = [ln.strip() for f in ("screen.txt", "log.lammps") if os.path.exists(os.path.join(d, f))
                    for ln in open(os.path.join(d, f), errors="replace") if ln.startswith("ERROR")]
            raise SystemExit(f"ERROR: rig run failed in {d}: {errs[:2]} (nothing written)")
        json.dump(dict(key=key, cmd=cmd), open(os.path.join(d, "run.json"), "w"), indent=1)
        return d

    def elastic(self, p):
        s2 = max(min(0.05 * self.a.ucs, 5e6), 2e5)
        d = self.run(os.path.join(REPO, "examples", "specimen", "elastic.in"), "elastic", p, self.prism,
                     dict(axis=3, s1=s2 / 3, s2=s2))
        th = rigs.thermo(os.path.join(d, "log.lammps"))
        if th["nbrk"][-1] > 0:
            raise SystemExit(f"ERROR: {th['nbrk'][-1]:.0f} bonds broke in the elastic rig ({d}); "
                             "the strengths are too low for its stresses (nothing written)")
        lat = 0.5 * ((1 - th["wb"] / th["wb"][0]) + (1 - th["wc"] / th["wc"][0]))
        strain = 1 - th["len"] / th["len"][0]
        out = []
        for S in np.unique(th["S"]):
            k = np.nonzero(th["S"] == S)[0]
            k = k[len(k) * 3 // 4:]
            out.append((th["stress"][k].mean(), strain[k].mean(), lat[k].mean()))
        (sa, ea, la), (sb, eb, lb) = out
        return dict(E=(sb - sa) / (eb - ea), nu=-(lb - la) / (eb - ea), dir=d)

    def ucs(self, p):
        d = self.run(os.path.join(REPO, "examples", "ucs", "ucs.in"), "ucs", p, self.prism)
        log = os.path.join(d, "log.lammps")
        th = rigs.until_failure(rigs.thermo(log))
        ea, el, _ = rigs.strains(th)
        c = rigs.constants(th["stress"], ea, el)
        return dict(ucs=c["peak"], E50=c["E"], nu50=c["nu"], I=th["inum"][c["kpeak"]],
                    drop=rigs.stopped_at_drop(log), dir=d)

    def bts(self, p):
        d = self.run(os.path.join(REPO, "examples", "brazilian", "brazilian.in"), "bts", p, self.disc)
        log = os.path.join(d, "log.lammps")
        th = rigs.thermo(log)
        k = int(np.argmax(th["sbd"]))
        return dict(bts=th["sbd"][k], I=th["inum"][k], drop=rigs.stopped_at_drop(log), dir=d)


def rel(v, t):
    return v / t - 1.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--name", required=True)
    ap.add_argument("--E", type=float, required=True, help="Young's modulus [Pa]")
    ap.add_argument("--nu", type=float, required=True, help="Poisson's ratio")
    ap.add_argument("--ucs", type=float, required=True, help="uniaxial compressive strength [Pa]")
    ap.add_argument("--bts", "--tensile", dest="bts", type=float, required=True,
                    help="Brazilian tensile strength [Pa]")
    ap.add_argument("--tol", type=float, default=0.05, help="relative tolerance on every target")
    ap.add_argument("--tol-strength", type=float, default=None,
                    help="relative tolerance on UCS and BTS (default --tol); the peak of a few-thousand-grain "
                         "specimen scatters by about 10%% under parameter changes of 1e-4 (doc/validation_bond_gran.md)")
    ap.add_argument("--reuse", action="store_true",
                    help="reuse finished run folders of the work folder made with exactly the same deck, specimen "
                         "and parameters (resume an interrupted calibration)")
    ap.add_argument("--priority", choices=["ucs", "bts"], default="ucs")
    ap.add_argument("--max-iter", type=int, default=6, help="iterations per stage")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--prism", nargs=2, type=float, default=[0.008, 0.016], metavar=("W", "H"))
    ap.add_argument("--disc", nargs=2, type=float, default=[0.012, 0.006], metavar=("D", "T"))
    ap.add_argument("--rmax", type=float, default=0.0005)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--specimens", nargs=2, metavar=("PRISM", "DISC"),
                    help="use these specimen data files (with their _spec.in) instead of making them")
    ap.add_argument("--workdir", default=None)
    ap.add_argument("--out", default=None, help="default potentials/<name>.bondgran")
    ap.add_argument("--start", default=None, help="start from the parameters of an earlier .bondgran file")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="a deck variable held fixed and written to the file (e.g. mu=0.5, btol=0.05)")
    ap.add_argument("--source", action="append", default=[],
                    help="where the targets come from (one '# source' line each; repeat for several)")
    ap.add_argument("--lab", action="append", default=[], metavar="NAME=VALUE",
                    help="further laboratory values for the plots' '# target' line (e.g. c=..., phi=...)")
    ap.add_argument("--note", action="append", default=[], help="a note line for the file")
    a = ap.parse_args()
    for k in ("E", "ucs", "bts"):
        if getattr(a, k) <= 0:
            ap.error(f"--{k} must be > 0")
    if not 0.0 < a.nu < 0.5:
        ap.error("--nu must be in (0, 0.5)")
    if not 0.0 < a.tol < 1.0:
        ap.error("--tol must be in (0, 1)")
    a.tol_strength = a.tol if a.tol_strength is None else a.tol_strength
    if not 0.0 < a.tol_strength < 1.0:
        ap.error("--tol-strength must be in (0, 1)")
    if a.max_iter < 1:
        ap.error("--max-iter must be >= 1")
    fixed = {}
    for s in a.set:
        if "=" not in s:
            ap.error(f"--set needs NAME=VALUE, got '{s}'")
        k, v = s.split("=", 1)
        fixed[k] = v
    lab_extra = {}
    for s in a.lab:
        if "=" not in s:
            ap.error(f"--lab needs NAME=VALUE, got '{s}'")
        k, v = s.split("=", 1)
        try:
            lab_extra[k] = float(v)
        except ValueError:
            ap.error(f"--lab {k}: '{v}' is not a number")
    a.workdir = a.workdir or os.path.join(REPO, "build", "calibrate", a.name)
    R = Rigs(a)

    p = dict(Eb=2e10, kratio=2.5, sigt=2e7, coh=4e7, phi=30.0, **{"lambda": 1.0})
    if a.start:
        for ln in open(a.start):
            w = ln.split()
            if len(w) == 4 and w[0] == "variable" and w[2] == "index" and w[1] in KEYS:
                p[w[1]] = float(w[3])
        print(f"start: {p}")
    for k, v in fixed.items():
        p[k] = v
    hist = []

    def log(msg):
        hist.append(msg)
        print(msg, flush=True)

    # ---- 1. E, nu
    prev = None
    el, el_p = None, None
    for it in range(a.max_iter):
        el = R.elastic(p)
        el_p = dict(p)
        log(f"elastic {it}: Eb {p['Eb']:.5g} kratio {p['kratio']:.5g} -> E {el['E']:.4g} nu {el['nu']:.4f}")
        if abs(rel(el["E"], a.E)) <= a.tol and abs(rel(el["nu"], a.nu)) <= a.tol:
            break
        if it == a.max_iter - 1:
            break  # the next update would not be run: keep the set that was
        kr = float(p["kratio"])
        if prev and abs(el["nu"] - prev[1]) > 1e-4 and kr != prev[0]:
            slope = (el["nu"] - prev[1]) / (math.log(kr) - math.log(prev[0]))
            nk = math.exp(math.log(kr) + (a.nu - el["nu"]) / slope) if slope > 0 else kr * 1.5
        else:
            nk = kr * (a.nu / el["nu"]) ** 2
        prev = (kr, el["nu"])
        nk = min(max(nk, 1.0), 20.0)
        # E falls as kratio rises (shear springs softer): correct Eb with the secant of the last
        # pair when there is one, else proportionally
        p["kratio"] = nk
        p["Eb"] = float(p["Eb"]) * a.E / el["E"] * (nk / kr) ** (0.35 if nk != kr else 0.0)

    # ---- 2. strengths
    notes = list(a.note)
    target_ratio = a.ucs / a.bts
    prevr = None
    ratio_stage = True
    st, st_p = None, None
    for it in range(a.max_iter):
        u = R.ucs(p)
        b = R.bts(p)
        st = dict(ucs=u["ucs"], bts=b["bts"], E50=u["E50"], nu50=u["nu50"], Iu=u["I"], Ib=b["I"],
                  drop=u["drop"] and b["drop"])
        st_p = dict(p)
        ratio = st["ucs"] / st["bts"]
        log(f"strength {it}: sigt {p['sigt']:.5g} coh {p['coh']:.5g} -> UCS {st['ucs']:.4g} BTS {st['bts']:.4g} "
            f"(UCS/BTS {ratio:.3g}, target {target_ratio:.3g}; E50 {st['E50']:.4g}, I {st['Iu']:.2g}/{st['Ib']:.2g})")
        if not st["drop"]:
            notes.append(f"strength {it}: a rig did not end at its post-peak drop (see {u['dir']}, {b['dir']})")
        okU = abs(rel(st["ucs"], a.ucs)) <= a.tol_strength
        okT = abs(rel(st["bts"], a.bts)) <= a.tol_strength
        if okU and okT:
            break
        if it == a.max_iter - 1:
            break
        cr = float(p["coh"]) / float(p["sigt"])
        ncr = cr
        if ratio_stage and abs(rel(ratio, target_ratio)) > a.tol:
            if prevr is not None and cr != prevr[0]:
                dlr = math.log(ratio / prevr[1])
                dlc = math.log(cr / prevr[0])
                if abs(dlr) < 0.05 and abs(dlc) >= math.log(1.5):
                    ratio_stage = False
                    msg = (f"UCS/BTS did not respond to coh/sigma_t ({prevr[1]:.3g} at {prevr[0]:.3g}, "
                           f"{ratio:.3g} at {cr:.3g}); the ratio stage stops, {a.priority.upper()} alone is matched")
                    notes.append(msg)
                    print("  " + msg)
                else:
                    ncr = cr * math.exp(math.log(target_ratio / ratio) * dlc / dlr) if dlr != 0 else cr
            else:
                ncr = cr * (target_ratio / ratio) ** 2
            if ratio_stage and not 0.5 <= ncr <= 20.0:
                ncr = min(max(ncr, 0.5), 20.0)
                if abs(ncr / cr - 1.0) < 1e-9:
                    ratio_stage = False
                    notes.append(f"coh/sigma_t would leave [0.5, 20] to move UCS/BTS towards {target_ratio:.3g}; "
                                 f"the ratio stage stops at {cr:.3g}")
            prevr = (cr, ratio)
        if not ratio_stage and (okU if a.priority == "ucs" else okT):
            # the ratio cannot move and the priority strength is matched: a further common factor of
            # ~1 would only sample the peak's scatter (60.0 -> 67.3 MPa for a factor 1.0004, Berea)
            notes.append(f"strength {it}: {a.priority.upper()} within tol and UCS/BTS fixed by the model; stopped")
            break
        f = a.ucs / st["ucs"] if a.priority == "ucs" else a.bts / st["bts"]
        p["sigt"] = float(p["sigt"]) * f
        p["coh"] = float(p["sigt"]) * (ncr if ratio_stage else cr)

    # ---- 3. the elastic values of the final set
    if any(str(el_p[k]) != str(st_p[k]) for k in p):
        el = R.elastic(st_p)
        log(f"elastic (final set): E {el['E']:.4g} nu {el['nu']:.4f}")
    final = st_p

    reached = dict(E=el["E"], nu=el["nu"], ucs=st["ucs"], bts=st["bts"])
    targets = dict(E=a.E, nu=a.nu, ucs=a.ucs, bts=a.bts)
    tols = dict(E=a.tol, nu=a.tol, ucs=a.tol_strength, bts=a.tol_strength)
    missed = [k for k in targets if abs(rel(reached[k], targets[k])) > tols[k]]
    out = a.out or os.path.join(REPO, "potentials", f"{a.name}.bondgran")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    with open(out, "w") as fh:
        fh.write(f"# pair_style bond/gran parameters '{a.name}' (tools/calibrate_bonds.py)\n")
        for src in a.source:
            fh.write(f"# source  : {src}\n")
        fh.write("# target  : " + " ".join(f"{k} {v:.6g}" for k, v in list(targets.items()) + list(lab_extra.items()))
                 + f"   (tol {a.tol:g}" + (f", strengths {a.tol_strength:g}" if a.tol_strength != a.tol else "") + ")\n")
        fh.write("# reached : " + " ".join(f"{k} {reached[k]:.6g}" for k in targets) + "\n")
        fh.write("#           " + " ".join(f"{k} {100 * rel(reached[k], targets[k]):+.1f}%" for k in targets) + "\n")
        for k in missed:
            fh.write(f"# missed  : {k} {reached[k]:.4g} against {targets[k]:.4g} "
                     f"({100 * rel(reached[k], targets[k]):+.1f}%, tol {100 * tols[k]:g}%)\n")
        fh.write(f"#           E, nu quasi-static (examples/specimen/elastic.in, axis z); UCS rig tangent at 50%\n"
                 f"#           of the peak: E50 {st['E50']:.4g} Pa, nu50 {st['nu50']:.4f}; inertial number at the\n"
                 f"#           peaks: UCS {st['Iu']:.2g}, BTS {st['Ib']:.2g}\n")
        for cmd in R.spec_cmds:
            if cmd[0] == "given":
                fh.write(f"# specimen: {cmd[1]} (given with --specimens)\n")
            else:
                fh.write("# specimen: make_specimen.py " + " ".join(os.path.basename(c) if c.endswith(".data") else c
                                                                 for c in cmd[1:]) + "\n")
        fh.write("#           interior porosity " + ", ".join(f"{k} {v:.4f}" for k, v in R.porosity.items()) + "\n")
        fh.write("# rigs    : examples/specimen/elastic.in, examples/ucs/ucs.in, examples/brazilian/brazilian.in\n"
                 "#           at their default strain rate; contact model hertz E 5e10 nu 0.25 e 0.3 mu 0.5,\n"
                 "#           damp_b 0.3 (the decks' defaults unless set below). Strengths depend on\n"
                 "#           resolution and packing: recalibrate for other specimens.\n")
        for n in notes:
            fh.write(f"# NOTE    : {n}\n")
        if R.reused:
            fh.write(f"# reused  : {', '.join(R.reused)} (--reuse: finished runs of this work folder with the same\n"
                     "#           deck, specimen and parameters)\n")
        for ln in hist:
            fh.write(f"# history : {ln}\n")
        fh.write("# use     : -var potential <this file> with the rig decks (an include before their own\n"
                 "#           'variable ... index' defaults; a -var on the command line still wins)\n")
        for k in list(KEYS) + [k for k in final if k not in KEYS]:
            if k in final:
                v = final[k]
                fh.write(f"variable {k:<6} index {v if isinstance(v, str) else repr(float(v))}\n")
    print(f"wrote {out}" + (f"; missed: {', '.join(missed)}" if missed else "; all targets within tol"))
    sys.exit(2 if missed else 0)


if __name__ == "__main__":
    main()
