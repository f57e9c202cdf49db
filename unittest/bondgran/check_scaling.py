#!/usr/bin/env python3
"""E of the bonded sample (quasi-static, modulus.in): linear in the bond modulus Eb and
independent of grain size (rmax 1 mm and 0.7 mm, same prism), both within 10%.
The grain-size difference seen (fine 1.077 x coarse) is the free-surface layer of these
narrow prisms (5 and 7 grains across): a coarse prism 20 mm wide, r/W as in the fine one,
gave E within 1% of the fine one (doc page).

Physics (doc/pair_bond_gran.md, "Elastic constants"): contact and bond act in parallel,
E = E_contact + E_bond with E_bond proportional to Eb at fixed kratio and lambda. Only the
bond part is linear in Eb; the statement E(2 Eb) = 2 E(Eb) holds when the contacts carry
nothing. In these lattice specimens every bonded pair starts with a gap (radii drawn below
r_max), so at the measuring stresses (1 and 3 MPa) almost no pair touches: the check asserts
that (contacts <= 0.5% of bonds), which makes E_contact ~ 0 and E(2 Eb)/E(Eb) = 2 the
correct expectation. Reads modulus.txt (E nu contacts bonds) of the three runs."""
import sys

runs = []
for d in sys.argv[1:4]:
    runs.append(tuple(float(v) for v in open(d + "/modulus.txt").read().split()))
(base, nub, ncb, nbb), (doubled, nud, ncd, nbd), (fine, nuf, ncf, nbf) = runs
print(f"E(Eb) = {base:.4g} Pa (nu {nub:.3f}), E(2 Eb) = {doubled:.4g} Pa (ratio {doubled / base:.3f}), "
      f"E(fine) = {fine:.4g} Pa (ratio {fine / base:.3f}, nu {nuf:.3f}); contacts {ncb:.0f} {ncd:.0f} {ncf:.0f}")
for nc, nbond in ((ncb, nbb), (ncd, nbd), (ncf, nbf)):
    assert nc <= 0.005 * nbond, "contacts carry load: E is then E_contact + E_bond, not proportional to Eb"
assert abs(doubled / base - 2.0) <= 0.2, "E not linear in Eb within 10%"
assert abs(fine / base - 1.0) <= 0.1, "E changes with grain size by more than 10%"
assert abs(nuf - nub) <= 0.1 * nub, "nu changes with grain size by more than 10%"
print("OK")
