#!/usr/bin/env python3
"""Table of bench/rigs/ratio.sh: UCS, BTS and UCS/BTS per variant.
usage: ratio.py OUT RATIO.md 'name|vars' ..."""
import os
import sys

import numpy as np

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "examples", "specimen"))
import rigs  # noqa: E402

sys.path.insert(0, os.path.join(REPO, "bench"))
from report_common import kept_notes  # noqa: E402

MARK = "<!-- notes below are kept by ratio.py -->"

out, md = sys.argv[1:3]
notes = kept_notes(md, MARK)
lines = ["# UCS/BTS of the bonded random packing (bench/rigs/ratio.sh)", "",
         "Standard random specimens (examples/specimen/standard.sh), deck defaults (Eb 20 GPa, kratio 2.5, "
         "sigma_t 20 MPa, coh 40 MPa, phi 30 deg, lambda 1, btol 0.05, Hertz contacts E 50 GPa, mu 0.5, mcf 1), "
         "one change at a time; default strain rate (2 /s), 1 rank.", "",
         "| variant | deck variables | UCS [MPa] | E50 [GPa] | BTS [MPa] | UCS/BTS |", "|---|---|---|---|---|---|"]
for v in sys.argv[3:]:
    name, vars_ = v.split("|", 1)
    th = rigs.until_failure(rigs.thermo(os.path.join(out, f"{name}_ucs", "log.lammps")))
    ea, el, _ = rigs.strains(th)
    c = rigs.constants(th["stress"], ea, el)
    bts = rigs.thermo(os.path.join(out, f"{name}_bts", "log.lammps"))["sbd"].max()
    lines.append(f"| {name} | `{vars_.strip() or '(defaults)'}` | {c['peak'] / 1e6:.2f} | {c['E'] / 1e9:.2f} | "
                 f"{bts / 1e6:.2f} | {c['peak'] / bts:.2f} |")
lines += ["", MARK]
open(md, "w").write("\n".join(lines) + (notes if notes else "\n"))
print("\n".join(lines))
