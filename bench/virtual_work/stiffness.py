#!/usr/bin/env python3
"""Eigenvalues of the coupling stiffness K written by stiffness.cpp: the asymmetric part
against the symmetric one, and the modes with positive real part (K = dF/dx: growing)."""
import sys
import numpy as np
K = np.fromfile(sys.argv[1])
n = int(round(np.sqrt(K.size)))
K = K.reshape(n, n)
S = 0.5 * (K + K.T)
w = np.linalg.eigvalsh(S)
z = np.linalg.eigvals(K)
up = z.real > 1e3
print(f"{sys.argv[2]}: |asym K|/|sym K| {np.linalg.norm(0.5 * (K - K.T)) / np.linalg.norm(S):.3g}; "
      f"largest eigenvalue of sym K {w[-1]:.3g} N/m (smallest {w[0]:.3g}); "
      f"{up.sum()} eigenvalues of K with Re > 1e3 N/m, largest Re {z.real.max():.3g}, "
      f"largest |Im| among them {np.abs(z.imag[up]).max() if up.any() else 0.0:.3g} N/m")
