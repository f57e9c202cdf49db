// sp_poro.h - pore-fluid physics of PORE_SP, host-independent (only <cmath>).
//
// Equations cite ../doc/fix_sp_porepressure.md (and the project's PHYSICS reference):
//   (1) physical porosity from the change of the DEM solid fraction S,
//   (2) storage equation S_s Dp/Dt = div(kappa grad p) - alpha deps_v/dt,
//   (3) fluid force on the solid F_i = -Omega_i (grad p)_i.
// Everything here is a pure function of numbers, so a unit test can call it without
// a simulation and a LAMMPS adapter evaluates exactly the same expressions.
#ifndef PORESP_SP_PORO_H
#define PORESP_SP_PORO_H

#include <cmath>
#include <limits>

namespace PoreSP {

// (1) 1 - n = (1 - n0) S / S0: the solid volume of a bulk element is conserved
// (incompressible grains), and normalising by S0 cancels the truncation of S at free
// surfaces and walls at t = 0. Returns the clamped porosity, *clamped = 1 if clamped.
inline double porosity(double n0, double S, double S0, double nmin, double nmax, int *clamped)
{
  double n = 1.0 - (1.0 - n0) * S / S0;
  *clamped = 0;
  if (n < nmin) { n = nmin; *clamped = 1; }
  if (n > nmax) { n = nmax; *clamped = 1; }
  return n;
}

// Kozeny-Carman in relative form, k = k0 (n/n0)^3 ((1-n0)/(1-n))^2.
inline double kozeny_carman(double k0, double n0, double n)
{
  const double a = n / n0, b = (1.0 - n0) / (1.0 - n);
  return k0 * a * a * a * b * b;
}

// Storage coefficient S_s = n/K_f + (alpha - n)/K_s (K_s = inf: incompressible grains).
inline double storage(double n, double Kf, double alpha, double Ks)
{
  double s = n / Kf;
  if (std::isfinite(Ks)) s += (alpha - n) / Ks;
  return s;
}

// Harmonic mean of the mobilities: the flux through two half-cells in series, so a
// sealed crack (kappa -> 0 on one side) blocks the flow.
inline double harmonic(double a, double b)
{
  const double s = a + b;
  return (s > 0.0) ? 2.0 * a * b / s : 0.0;
}

// Brookshaw / Cleary-Monaghan Laplacian weight of a pair, with g = W'(r)/r:
//   [div(kappa grad p)]_i = sum_j Omega_j kappa_ij (p_j - p_i) lap_ij,
//   lap_ij = -2 (r_ij . grad_i W_ij) / (r^2 + eta^2) = -2 g r^2 / (r^2 + eta^2) >= 0.
// The weight is symmetric in i, j, so the fluid volume sum_i Omega_i S_s dp_i is
// exchanged pairwise and conserved exactly.
// eta^2 = eta2_factor() h^2 only keeps the weight finite for coincident particles;
// small, because it biases the Laplacian low by about eta^2 / r^2.
inline double eta2_factor() { return 1.0e-4; }

inline double laplacian_weight(double g, double r2, double eta2)
{
  return -2.0 * g * r2 / (r2 + eta2);
}

// (6.5) Terzaghi: exact pore pressure for load q with drained top z = 0 and
// impermeable base z = H; p0 the undrained initial pressure, T = c_v t / H^2.
inline double terzaghi_pressure(double p0, double z, double H, double T, int nterms = 200)
{
  double s = 0.0;
  for (int m = 0; m < nterms; ++m) {
    const double a = (2 * m + 1) * M_PI;
    s += 4.0 * p0 / a * std::sin(a * z / (2.0 * H)) * std::exp(-a * a * T / 4.0);
  }
  return s;
}

inline double terzaghi_degree(double T, int nterms = 200)
{
  double s = 0.0;
  for (int m = 0; m < nterms; ++m) {
    const double a = (2 * m + 1) * M_PI;
    s += 8.0 / (a * a) * std::exp(-a * a * T / 4.0);
  }
  return 1.0 - s;
}

// Undrained stiffening (PHYSICS 5): the fluid adds the volumetric stiffness
// K_f/n (alpha^2/S_s in general), a p-wave speed c = sqrt(K/rho). The fluid pressure is
// a kernel sum, so it cannot stiffen modes shorter than the kernel: the fastest mode
// it adds has a half-wavelength of about the support 2h, omega = c pi / (2h), and an
// explicit update every N steps is a leapfrog step of N dt on it, stable while
// N dt < 2 / omega = (4 / pi) h / c. The default coefficient 1 keeps a margin below
// 4/pi. Measured on the coarse Terzaghi column (h = 1.2 mm, K = 2e6 Pa, rho = 2600;
// bench/porepressure/STABILITY.md): stable and accurate at 1.85x this limit, stopped by
// the unstable-coupling ERROR at 3.7x and 7.4x. (The grain-scale form 0.2 r sqrt(rho/K)
// used before was about 13x smaller, so it warned on decks that ran stable at 25x it.)
inline double fluid_stable_dt(double h, double rho, double alpha, double Ss, double coeff = 1.0)
{
  const double K = alpha * alpha / Ss;
  return coeff * h * std::sqrt(rho / K);
}

}  // namespace PoreSP

#endif
