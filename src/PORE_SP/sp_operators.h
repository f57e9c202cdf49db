// sp_operators.h - the SP sums of PORE_SP for one owned particle i, host-independent.
//
// The fix calls these on its pair list; the unit tests call the very same functions
// on a lattice, so what is verified is what runs. Fields are read through a strided
// view, so a column of the fix's per-atom array and a plain vector both work.
#ifndef PORESP_SP_OPERATORS_H
#define PORESP_SP_OPERATORS_H

#include <cstddef>

#include "sp_pairlist.h"
#include "sp_poro.h"

namespace PoreSP {

struct Field {
  const double *base;
  int stride;
  Field(const double *b, int s = 1) : base(b), stride(s) {}
  double operator[](int j) const { return base[static_cast<size_t>(j) * stride]; }
};

// S_i = sum_j V_j W_ij, self term V_i W(0) included.
inline double solid_fraction(const PairList &L, int i, const double *vol, double W0)
{
  double S = vol[i] * W0;
  for (int m = L.first[i]; m < L.first[i + 1]; ++m) S += vol[L.j[m]] * L.w[m];
  return S;
}

// Row i of the diffusion operator: coef[m] = Omega_j kappa_ij lap_ij / S_s,i for each
// pair m of i, so that dp_i/dt = sum_m coef[m] (p_j - p_i). Returns the diagonal
// sum_m coef[m] (its inverse is the explicit step limit of row i).
inline double diffusion_row(const PairList &L, int i, Field omega, Field kappa, double Ss_i,
                            double eta2, double *coef)
{
  const double ki = kappa[i];
  double diag = 0.0;
  for (int m = L.first[i]; m < L.first[i + 1]; ++m) {
    const int j = L.j[m];
    const double c = omega[j] * harmonic(ki, kappa[j]) * laplacian_weight(L.g[m], L.r2[m], eta2) / Ss_i;
    coef[m] = c;
    diag += c;
  }
  return diag;
}

inline double apply_row(const PairList &L, int i, const double *coef, Field p)
{
  const double pi = p[i];
  double acc = 0.0;
  for (int m = L.first[i]; m < L.first[i + 1]; ++m) acc += coef[m] * (p[L.j[m]] - pi);
  return acc;
}

// Pressure gradient at i (PHYSICS 3).
//   symmetric:  G_i = sum_j Omega_j [(p_j - p_ref) + (p_i - p_ref)] grad_i W_ij
//   difference: G_i = sum_j Omega_j (p_j - p_i) grad_i W_ij
// with grad_i W_ij = g_ij (x_i - x_j).
template <class X>
inline void gradient(const PairList &L, int i, const X &x, Field omega, Field p, double p_ref,
                     bool symmetric, double G[3])
{
  G[0] = G[1] = G[2] = 0.0;
  const double pi = p[i] - p_ref;
  for (int m = L.first[i]; m < L.first[i + 1]; ++m) {
    const int j = L.j[m];
    const double pj = p[j] - p_ref;
    const double a = omega[j] * (symmetric ? (pj + pi) : (pj - pi)) * L.g[m];
    G[0] += a * (x[i][0] - x[j][0]);
    G[1] += a * (x[i][1] - x[j][1]);
    G[2] += a * (x[i][2] - x[j][2]);
  }
}

}  // namespace PoreSP

#endif
