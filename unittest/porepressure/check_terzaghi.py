"""PHYSICS 6.5: Terzaghi consolidation of the oedometer pack.
M is measured on the same pack (drained run, folder argv[1]); the porosity is the
fix's own mean porosity at the load step. Asserts the pressure profile (1 mm layer
means) within PROFILE_TOL of p0 at T = 0.05, 0.2, 0.5 and the settlement within
SETTLEMENT_TOL of the final consolidation settlement.
usage: check_terzaghi.py DRAINED_DIR [PROFILE_TOL SETTLEMENT_TOL] (defaults 0.03 0.03,
the tolerance of the specification)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../examples/terzaghi"))
from terzaghi_case import Case  # noqa: E402

ptol = float(sys.argv[2]) if len(sys.argv) > 2 else 0.03
stol = float(sys.argv[3]) if len(sys.argv) > 3 else 0.03
c = Case(sys.argv[1], ".")
print(f"M = {c.M:.4e} Pa  n = {c.n:.4f}  H = {c.H*1e3:.2f} mm  c_v = {c.cv:.4e} m^2/s  p0 = {c.p0:.1f} Pa")
ok = True
for T, err, serr, s_num, s_exact in c.errors("."):
    print(f"T = {T:.3f}: max layer error {100*err:.2f}% of p0; settlement {s_num*1e6:.2f} um "
          f"vs {s_exact*1e6:.2f} um ({100*serr:.2f}% of final)")
    ok &= err <= ptol and serr <= stol
assert ok, f"Terzaghi profile or settlement outside {100*ptol:.0f}% / {100*stol:.0f}%"
print("OK")
