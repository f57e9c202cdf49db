#!/usr/bin/env python3
"""E of the bonded sample: linear in the bond modulus Eb (same specimen, Eb and 2 Eb)
and independent of grain size (rmax 1 mm and 0.7 mm, same prism), both within 10%.
Reads modulus.txt of the three modulus runs named on the command line."""
import sys

base, doubled, fine = (float(open(d + "/modulus.txt").read()) for d in sys.argv[1:4])
print(f"E(Eb) = {base:.4g}, E(2 Eb) = {doubled:.4g} (ratio {doubled / base:.3f}), E(fine) = {fine:.4g} "
      f"(ratio {fine / base:.3f})")
assert abs(doubled / base - 2.0) <= 0.2, "E not linear in Eb within 10%"
assert abs(fine / base - 1.0) <= 0.1, "E changes with grain size by more than 10%"
print("OK")
