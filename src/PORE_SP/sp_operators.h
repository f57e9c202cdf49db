// sp_operators.h - the SP sums of PORE_SP for one owned particle i, host-independent.
//
// The fix calls these on its pair list; the unit tests call the very same functions
// on a lattice, so what is verified is what runs. Fields are read through a strided
// view, so a column of the fix's per-atom array and a plain vector both work.
#ifndef PORESP_SP_OPERATORS_H
#define PORESP_SP_OPERATORS_H

#include <cmath>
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

// A drained (porous) wall for the diffusion: the plane coordinate pos along axis is
// held at pore pressure p_w (Dirichlet), as a porous platen or filter stone is in the
// laboratory. Why images and not a held particle layer: a layer of particles held at
// p_w puts the drainage boundary at the rough, grain-sized band of their centres,
// which the continuum answer cannot locate to better than a grain (measured on the
// Terzaghi column: the band drains like a boundary about half a grain lower than the
// layer's mean height). Here each neighbour j of a particle i near the plane (and i
// itself) has a mirror image j' across the plane carrying the antisymmetric value
// p_j' = 2 p_w - p_j (Morris et al. 1997's mirror construction for a Dirichlet
// value), so a field linear in the wall normal continues through the wall unchanged
// and p = p_w on the plane. The images of a particle on the same side as i are never
// closer than the particle itself, so i's pair list holds every j whose image can be
// in the support.
// dirichlet_row appends (j, c') per image in the support, with
//   c' = Omega_j kappa_ij lap(|x_i - x_j'|) / S_s,i,
// and returns sum c' (to be added to the diagonal: the explicit step limit of the row
// stays dt <= 1/diag, since the image terms' absolute weights sum to the same c').
struct ImageTerm {
  int j;
  double c;
};

template <class X, class Out>
inline double dirichlet_row(const PairList &L, int i, const X &x, Field omega, Field kappa, double Ss_i,
                            double eta2, const Kernel &kern, int axis, double pos, Out &out)
{
  const double R = kern.support();
  const double di = x[i][axis] - pos;
  if (std::fabs(di) >= R) return 0.0;
  const double ki = kappa[i];
  double diag = 0.0;
  for (int m = L.first[i] - 1; m < L.first[i + 1]; ++m) {
    const int j = (m < L.first[i]) ? i : L.j[m];  // the particle's own image first
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double xj = (d == axis) ? 2.0 * pos - x[j][d] : x[j][d];
      r2 += (x[i][d] - xj) * (x[i][d] - xj);
    }
    if (r2 >= R * R || r2 <= 0.0) continue;
    const double r = std::sqrt(r2);
    const double c = omega[j] * harmonic(ki, kappa[j]) * laplacian_weight(kern.dWdr(r) / r, r2, eta2) / Ss_i;
    if (c == 0.0) continue;
    out.push_back(ImageTerm{j, c});
    diag += c;
  }
  return diag;
}

// The image terms of row i: sum c' (p_j' - p_i) = sum c' (2 p_w - p_j - p_i).
inline double apply_images(const ImageTerm *t, int n, int i, Field p, double p_w)
{
  double acc = 0.0;
  for (int k = 0; k < n; ++k) acc += t[k].c * (2.0 * p_w - p[t[k].j] - p[i]);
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


// Kernel-gradient correction (Bonet & Lok 1999): M_i = sum_j Omega_j (x_j - x_i) (x) grad_i W_ij,
// L_i = M_i^-1, so that L_i sum_j Omega_j (f_j - f_i) grad_i W_ij is the exact gradient of any
// linear f, also where the kernel is truncated (free surfaces, walls). With
// grad_i W_ij = g r_ij, M_i = -sum_j Omega_j g r (x) r (symmetric, positive definite).
// invert_correction returns false (and the isotropic normalisation d / tr M) when M_i is
// ill-conditioned, e.g. for a particle with fewer than dim + 1 neighbours.
inline bool invert_correction(const double M[3][3], int dim, double Lc[3][3])
{
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) Lc[p][q] = 0.0;
  double tr = 0.0;
  for (int p = 0; p < dim; ++p) tr += M[p][p];
  if (!(tr > 0.0)) return false;
  const double t = tr / dim;
  double det;
  if (dim == 3) {
    det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
          M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  } else {
    det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
  }
  // ill-conditioned: the smallest eigenvalue is far below the mean one
  if (det < 1.0e-3 * (dim == 3 ? t * t * t : t * t)) {
    for (int p = 0; p < dim; ++p) Lc[p][p] = 1.0 / t;
    return false;
  }
  if (dim == 3) {
    Lc[0][0] = (M[1][1] * M[2][2] - M[1][2] * M[2][1]) / det;
    Lc[0][1] = (M[0][2] * M[2][1] - M[0][1] * M[2][2]) / det;
    Lc[0][2] = (M[0][1] * M[1][2] - M[0][2] * M[1][1]) / det;
    Lc[1][0] = (M[1][2] * M[2][0] - M[1][0] * M[2][2]) / det;
    Lc[1][1] = (M[0][0] * M[2][2] - M[0][2] * M[2][0]) / det;
    Lc[1][2] = (M[0][2] * M[1][0] - M[0][0] * M[1][2]) / det;
    Lc[2][0] = (M[1][0] * M[2][1] - M[1][1] * M[2][0]) / det;
    Lc[2][1] = (M[0][1] * M[2][0] - M[0][0] * M[2][1]) / det;
    Lc[2][2] = (M[0][0] * M[1][1] - M[0][1] * M[1][0]) / det;
  } else {
    Lc[0][0] = M[1][1] / det;
    Lc[0][1] = -M[0][1] / det;
    Lc[1][0] = -M[1][0] / det;
    Lc[1][1] = M[0][0] / det;
  }
  return true;
}

// Corrected divergence of a vector field u (e.g. the displacement since the last
// update), in one pass over the pairs: div u = tr(B L), L = M^-1 as above and
// B_ac = sum_j Omega_j (u_j - u_i)_a (grad_i W_ij)_c. Exact for u = A x + b
// (B = A M, so tr(B L) = tr A), also at truncated kernels.
// A rigid planar wall for the strain measure: plane coordinate pos along axis, moved by
// du since the last update. The kernel cannot see a wall, so without images the pore
// space between a wall and its first particle layer would not count (measured: the
// first layer then under-reads its compression by about 40%). Each particle near the
// plane gets the mirror images of itself and its neighbours, displaced as a mirror
// moving with the wall (normal displacement 2 du - u_n).
struct Plane {
  int axis;
  double pos;
  double du;
};

template <class X, class U>
inline double corrected_divergence(const PairList &L, int i, const X &x, Field omega, const U &u, int dim,
                                   const Plane *planes = nullptr, int nplanes = 0,
                                   const Kernel *kern = nullptr)
{
  // accumulated as scalars (M symmetric): this is the hottest loop of the fix
  double m00 = 0, m01 = 0, m02 = 0, m11 = 0, m12 = 0, m22 = 0;
  double b00 = 0, b01 = 0, b02 = 0, b10 = 0, b11 = 0, b12 = 0, b20 = 0, b21 = 0, b22 = 0;
  const double ui0 = u(i, 0), ui1 = u(i, 1), ui2 = (dim == 3) ? u(i, 2) : 0.0;
  for (int m = L.first[i]; m < L.first[i + 1]; ++m) {
    const int j = L.j[m];
    const double a = omega[j] * L.g[m];
    if (a == 0.0) continue;  // outside the support (skin shell)
    const double r0 = x[i][0] - x[j][0], r1 = x[i][1] - x[j][1], r2 = (dim == 3) ? x[i][2] - x[j][2] : 0.0;
    const double a0 = a * r0, a1 = a * r1, a2 = a * r2;
    m00 -= a0 * r0; m01 -= a0 * r1; m02 -= a0 * r2;
    m11 -= a1 * r1; m12 -= a1 * r2; m22 -= a2 * r2;
    const double d0 = u(j, 0) - ui0, d1 = u(j, 1) - ui1, d2 = (dim == 3) ? u(j, 2) - ui2 : 0.0;
    b00 += d0 * a0; b01 += d0 * a1; b02 += d0 * a2;
    b10 += d1 * a0; b11 += d1 * a1; b12 += d1 * a2;
    b20 += d2 * a0; b21 += d2 * a1; b22 += d2 * a2;
  }
  // mirror images across wall planes (see Plane): the wall gap is part of the pore space
  for (int k = 0; k < nplanes; ++k) {
    const Plane &pl = planes[k];
    const double di = x[i][pl.axis] - pl.pos;
    if (std::fabs(di) >= kern->support()) continue;
    for (int m = L.first[i] - 1; m < L.first[i + 1]; ++m) {
      const int j = (m < L.first[i]) ? i : L.j[m];  // the particle's own image first
      double xj[3] = {x[j][0], x[j][1], x[j][2]};
      xj[pl.axis] = 2.0 * pl.pos - xj[pl.axis];
      const double r0 = x[i][0] - xj[0], r1 = x[i][1] - xj[1], r2 = (dim == 3) ? x[i][2] - xj[2] : 0.0;
      const double rr = r0 * r0 + r1 * r1 + r2 * r2;
      if (rr >= kern->support() * kern->support() || rr <= 0.0) continue;
      const double rn = std::sqrt(rr);
      const double a = omega[j] * kern->dWdr(rn) / rn;
      const double a0 = a * r0, a1 = a * r1, a2 = a * r2;
      m00 -= a0 * r0; m01 -= a0 * r1; m02 -= a0 * r2;
      m11 -= a1 * r1; m12 -= a1 * r2; m22 -= a2 * r2;
      double uj[3] = {u(j, 0), u(j, 1), (dim == 3) ? u(j, 2) : 0.0};
      uj[pl.axis] = pl.du;
      const double d0 = uj[0] - ui0, d1 = uj[1] - ui1, d2 = uj[2] - ui2;
      b00 += d0 * a0; b01 += d0 * a1; b02 += d0 * a2;
      b10 += d1 * a0; b11 += d1 * a1; b12 += d1 * a2;
      b20 += d2 * a0; b21 += d2 * a1; b22 += d2 * a2;
    }
  }
  const double M[3][3] = {{m00, m01, m02}, {m01, m11, m12}, {m02, m12, m22}};
  const double B[3][3] = {{b00, b01, b02}, {b10, b11, b12}, {b20, b21, b22}};
  double Lc[3][3];
  invert_correction(M, dim, Lc);
  double div = 0.0;
  for (int p = 0; p < dim; ++p)
    for (int c = 0; c < dim; ++c) div += B[p][c] * Lc[c][p];
  return div;
}

// Both force terms of particle i in one pass (the split of the symmetric gradient below):
// G = sum_j Omega_j (p_j - p_i) grad_i W_ij (interior gradient, difference form) and
// the surface vector a.
template <class X>
inline void force_terms(const PairList &L, int i, const X &x, Field omega, Field p, double G[3], double a[3])
{
  G[0] = G[1] = G[2] = 0.0;
  a[0] = a[1] = a[2] = 0.0;
  const double pi = p[i];
  for (int m = L.first[i]; m < L.first[i + 1]; ++m) {
    const int j = L.j[m];
    const double w = omega[j] * L.g[m];
    if (w == 0.0) continue;
    const double r[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
    const double dp = p[j] - pi;
    for (int d = 0; d < 3; ++d) {
      G[d] += w * dp * r[d];
      a[d] += w * r[d];
    }
  }
  const double f = -2.0 * omega[i];
  a[0] *= f;
  a[1] *= f;
  a[2] *= f;
}

// Surface vector of particle i, a_i = -2 Omega_i sum_j Omega_j grad_i W_ij (computed by
// force_terms): zero in the interior, the particle's outward share of the body surface
// where the kernel is truncated. The symmetric gradient splits exactly into
//   -Omega_i G_i = -Omega_i sum_j Omega_j (p_j - p_i) grad_i W_ij + (p_i - p_ref) a_i,
// an interior gradient term and the surface traction (p_i - p_ref) a_i.

}  // namespace PoreSP

#endif
