// sp_operators.h - the SP sums of PORE_SP for one owned particle i, host-independent.
//
// The per-particle functions are the reference forms the unit tests verify on a
// lattice; the fix runs the half-list sweeps at the end of this file, which the tests
// check against them (same sums, other order of summation). Fields are read through a strided
// view, so a column of the fix's per-atom array and a plain vector both work.
#ifndef PORESP_SP_OPERATORS_H
#define PORESP_SP_OPERATORS_H

#include <cmath>
#include <cstddef>
#include <vector>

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
// dirichlet_row appends (i, j, c', p_w) per image in the support, with
//   c' = Omega_j kappa_ij lap(|x_i - x_j'|) / S_s,i,
// and returns sum c' (to be added to the diagonal: the explicit step limit of the row
// stays dt <= 1/diag, since the image terms' absolute weights sum to the same c').
// It is the per-particle reference; the fix runs half_dirichlet_images below.
struct ImageTerm {
  int i, j;
  double c;
  double pw;
};

template <class X, class Out>
inline double dirichlet_row(const PairList &L, int i, const X &x, Field omega, Field kappa, double Ss_i,
                            double eta2, const Kernel &kern, int axis, double pos, Out &out, double pw = 0.0)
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
    out.push_back(ImageTerm{i, j, c, pw});
    diag += c;
  }
  return diag;
}

// One image term's rate in row t.i: c' (p_j' - p_i) = c' (2 p_w - p_j - p_i).
template <class P>
inline double image_rate(const ImageTerm &t, const P &p)
{
  return t.c * (2.0 * t.pw - p[t.j] - p[t.i]);
}

// The sum of n image terms (e.g. those of one row, as dirichlet_row appends them).
inline double apply_images(const ImageTerm *t, int n, Field p)
{
  double acc = 0.0;
  for (int k = 0; k < n; ++k) acc += image_rate(t[k], p);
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
// plane gets the images of itself and its neighbours reflected across the plane,
// carrying the particle's tangential displacement (a frictionless wall) and the wall's
// normal displacement du (images attached to the wall). Neither this nor the exact
// mirror (normal displacement 2 du - u_n, the odd continuation of u_n about du) is
// right in both limits:
//  - affine motion that the wall follows: the mirror is exact, attached images
//    under-read the layers at the wall;
//  - a wall advancing into a pack at rest: attached images read 0.59-0.73 of the swept
//    volume on a simple-cubic lattice, h/a 1.0-1.5 (unit test WallImagesAdvancingWall
//    prints them); the mirror, twice as much (1.2-1.5).
// In a DEM pack the compliance at a wall sits in its contacts, nearer the second case:
// Skempton's B in the six-wall box (test pp_skempton) is within 1.6% attached, and was
// 17.6% high in a trial with the mirror (the fine Terzaghi column's early profile
// 5.3% of p0 off instead of 2.2%). Hence attached. Both give zero strain for a rigid
// translation of pack and walls (unit test WallImagesRigidTranslation).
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
  // accumulated as scalars (M symmetric)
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

// Both force terms of particle i in one pass: G = sum_j Omega_j (p_j - p_i) grad_i W_ij
// (interior gradient, difference form) and the surface vector
// a_i = -2 Omega_i sum_j Omega_j grad_i W_ij: zero in the interior, the particle's outward
// share of the body surface where the kernel is truncated. The symmetric gradient
// splits exactly into
//   -Omega_i G_sym,i = -Omega_i G_i + (p_i - p_ref) a_i,
// an interior gradient term and the surface traction (p_i - p_ref) a_i.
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

// =================================================================================
// Half-list sweeps: what the fix runs (HalfPairList, sp_pairlist.h). Each computes, for
// all owned particles at once, the same sums as the per-particle functions above (the
// unit tests check they agree to round-off), but evaluates each pair term once and adds
// it to both ends. Only the order of summation (and where a common factor such as
// 1/S_s,i is applied) differs. Positions and fields are contiguous copies (xs[3k + d],
// om[k], ...) of owned + ghost particles, so the pair loops gather from small dense
// arrays instead of chasing LIGGGHTS' row pointers. Scatter goes to owned j only
// ([first[i], mid[i])); pairs with a ghost j ([mid[i], first[i+1])) count for i only.

// The pairs that can have a mirror image across the plane coordinate pos along axis
// within R: for each owned i within R of the plane, f(i, i) (its own image), then for
// each candidate k of i, f(i, k) and, for owned k, f(k, i) (f(a, b): the image of b in
// a's row). For i and k on the same side the image distance is at least |d_i| + |d_k|,
// so a pair with either end R or more from the plane is skipped.
template <class F>
inline void for_image_pairs(const HalfPairList &L, const double *xs, int axis, double pos, double R, F f)
{
  const int nl = L.nlocal;
  for (int i = 0; i < nl; ++i) {
    const double di = xs[3 * i + axis] - pos;
    if (std::fabs(di) >= R) continue;
    f(i, i);
    for (int m = L.cfirst[i]; m < L.cfirst[i + 1]; ++m) {
      const int k = L.cj[m];
      const double dk = xs[3 * k + axis] - pos;
      if (std::fabs(dk) >= R && dk * di >= 0.0) continue;
      f(i, k);
      if (k < nl) f(k, i);
    }
  }
}

// Rows 0..upto of a sweep's accumulator (width doubles each) set to zero, from the row
// after zeroed on; zeroed is advanced. A half sweep scatters to rows k > i, so a row is
// zeroed just ahead of its first use (L.jmax) rather than in a separate pass.
inline void zero_rows(double *acc, int width, int &zeroed, int upto)
{
  for (; zeroed < upto;) {
    ++zeroed;
    for (int q = 0; q < width; ++q) acc[static_cast<size_t>(width) * zeroed + q] = 0.0;
  }
}

// Geometry + solid fraction in one sweep over the candidates: keeps the pairs inside
// the support (compacted into L.j/g/c; skin-shell pairs add exactly zero to every sum),
// stores g = W'/r and c = cscale * lap_ij, and S_i = V_i W(0) + sum_j V_j W_ij.
// With pw (frozen geometry, see below) also g'(r) / r per pair, so that a change dr of
// x = x_i - x_j changes v = g x by g dr + (g'/r) (x . dr) x (frozen_pair_data).
inline void half_geometry(HalfPairList &L, const double *xs, const Kernel &kern, double eta2,
                          double cscale, const double *vol, double *S, std::vector<double> *pw = nullptr)
{
  const int nl = L.nlocal;
  const double cut2 = kern.support() * kern.support();
  const double W0 = kern.W(0.0);
  for (int i = 0; i < nl; ++i) S[i] = vol[i] * W0;
  int *jj = L.j.data();
  double *gg = L.g.data(), *cc = L.c.data();
  if (pw) pw->resize(L.cj.size());
  double *ww = pw ? pw->data() : nullptr;
  // Per row, in passes, so that the arithmetic runs without branches: one candidate in
  // six or seven lies in the skin shell, at random, and a test per pair ahead of the
  // kernel and the division of the Laplacian weight mispredicts and stalls there
  // (measured: the scalar division's wait was a third of the sweep). Pass 1: squared
  // distances of the row's candidates; pass 2: the compaction, in candidate order (owned
  // first, then ghosts); pass 3: kernel terms of the kept pairs; pass 4: the sums.
  int maxrow = 0;
  for (int i = 0; i < nl; ++i) maxrow = std::max(maxrow, L.cfirst[i + 1] - L.cfirst[i]);
  std::vector<double> rr(maxrow), wv(maxrow), rv(maxrow);
  double *r2s = rr.data(), *wk = wv.data(), *rk = rv.data();
  const int *cj = L.cj.data();
  int n = 0;
  for (int i = 0; i < nl; ++i) {
    L.first[i] = n;
    const double xi = xs[3 * i], yi = xs[3 * i + 1], zi = xs[3 * i + 2], vi = vol[i];
    const int b = L.cfirst[i], e = L.cfirst[i + 1];
    int nown = 0;
    for (int m = b; m < e; ++m) {
      const int k = cj[m];
      const double dx = xi - xs[3 * k], dy = yi - xs[3 * k + 1], dz = zi - xs[3 * k + 2];
      r2s[m - b] = dx * dx + dy * dy + dz * dz;
      nown += (k < nl) ? 1 : 0;
    }
    const int n0 = n;
    for (int m = b; m < b + nown; ++m) {
      jj[n] = cj[m];
      gg[n] = r2s[m - b];
      n += (r2s[m - b] < cut2) ? 1 : 0;
    }
    L.mid[i] = n;
    for (int m = b + nown; m < e; ++m) {
      jj[n] = cj[m];
      gg[n] = r2s[m - b];
      n += (r2s[m - b] < cut2) ? 1 : 0;
    }
    // pass 3 (gg holds r^2 until here); every kept pair has r < 2h
    for (int t = n0; t < n; ++t) {
      const double r2 = gg[t], r = std::sqrt(r2);
      double w, g;
      kern.eval_g(r, w, g);
      wk[t - n0] = w;
      rk[t - n0] = r;
      gg[t] = g;
      cc[t] = cscale * laplacian_weight(g, r2, eta2);
    }
    if (ww)
      for (int t = n0; t < n; ++t) {
        const double r = rk[t - n0];  // (frozen geometry only)
        ww[t] = (r > 0.0) ? kern.dgdr(r) / r : 0.0;
      }
    // pass 4: S, owned neighbours at both ends
    int top = i;
    double si = 0.0;
    const int mm = L.mid[i];
    for (int t = n0; t < mm; ++t) {
      const int k = jj[t];
      const double w = wk[t - n0];
      si += vol[k] * w;
      S[k] += vi * w;
      top = std::max(top, k);
    }
    for (int t = mm; t < n; ++t) si += vol[jj[t]] * wk[t - n0];
    L.jmax[i] = top;
    S[i] += si;
  }
  L.first[nl] = n;
}

// The image of source particle j across plane pl, seen from receiving particle i: if it
// lies in i's support, r = x_i - x_j' in r and av = Omega_j (W'(|r|)/|r|) r, true.
inline bool image_vector(const double *xi, const double *xj, double omj, const Plane &pl, const Kernel &kern,
                         int dim, double r[3], double av[3])
{
  const double supp = kern.support();
  if (std::fabs(xi[pl.axis] - pl.pos) >= supp) return false;
  double xm[3] = {xj[0], xj[1], xj[2]};
  xm[pl.axis] = 2.0 * pl.pos - xm[pl.axis];
  r[0] = xi[0] - xm[0];
  r[1] = xi[1] - xm[1];
  r[2] = (dim == 3) ? xi[2] - xm[2] : 0.0;
  const double rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  if (rr >= supp * supp || rr <= 0.0) return false;
  const double rn = std::sqrt(rr);
  const double a = omj * kern.dWdr(rn) / rn;
  for (int d = 0; d < 3; ++d) av[d] = a * r[d];
  return true;
}

// Mirror-image term of source particle j for receiving particle i across plane pl
// (see Plane and corrected_divergence), added to acc = {M (6, upper), B (9, row-major)}.
inline void mirror_term(const double *xi, const double *ui, const double *xj, const double *uj,
                        double omj, const Plane &pl, const Kernel &kern, int dim, double *acc)
{
  double r[3], av[3];
  if (!image_vector(xi, xj, omj, pl, kern, dim, r, av)) return;
  const double r0 = r[0], r1 = r[1], r2 = r[2], a0 = av[0], a1 = av[1], a2 = av[2];
  acc[0] -= a0 * r0; acc[1] -= a0 * r1; acc[2] -= a0 * r2;
  acc[3] -= a1 * r1; acc[4] -= a1 * r2; acc[5] -= a2 * r2;
  double um[3] = {uj[0], uj[1], (dim == 3) ? uj[2] : 0.0};
  um[pl.axis] = pl.du;
  const double d0 = um[0] - ui[0], d1 = um[1] - ui[1], d2 = um[2] - ((dim == 3) ? ui[2] : 0.0);
  acc[6] += d0 * a0; acc[7] += d0 * a1; acc[8] += d0 * a2;
  acc[9] += d1 * a0; acc[10] += d1 * a1; acc[11] += d1 * a2;
  acc[12] += d2 * a0; acc[13] += d2 * a1; acc[14] += d2 * a2;
}

// Pair loop of half_divergence_diag. Per atom 16 sums: M (6, upper, stored negated
// terms), B (9, row-major) and the diffusion diagonal (slot 15). The pair term T is
// the same for both ends (r_ki = -r, grad_k W = -v, u_i - u_k = -d: the products do
// not change sign; c_ij is symmetric), only its weight differs (Omega_k for i,
// Omega_i for k), so both ends add w * T[0..15]. The dimension and the kappa branch are template arguments so
// that the hottest loop of the fix carries no tests. acc rows are zeroed just ahead of
// their first use (rows > i are only touched by the owned j of the sorted lists).
template <bool D3, bool KAPPA>
inline void half_div_sweep(HalfPairList &L, const double *xs, const double *om, const double *u,
                           const double *kappa, double *acc)
{
  const int nl = L.nlocal;
  const int *jj = L.j.data();
  const double *gg = L.g.data();
  double *cc = L.c.data();
  int zeroed = -1;  // acc rows 0..zeroed are initialised
  for (int i = 0; i < nl; ++i) {
    const int f = L.first[i], mm = L.mid[i], e = L.first[i + 1];
    zero_rows(acc, 16, zeroed, L.jmax[i]);
    const double xi = xs[3 * i], yi = xs[3 * i + 1], zi = xs[3 * i + 2];
    const double omi = om[i];
    const double ki = KAPPA ? kappa[i] : 0.0;
    const double ui0 = u[3 * i], ui1 = u[3 * i + 1], ui2 = D3 ? u[3 * i + 2] : 0.0;
    // i's sums are added in place (its row is hot in L1); the 16 adjacent updates of
    // a row are written out so that the compiler packs them two by two
    double *ai = acc + 16 * static_cast<size_t>(i);
    for (int m = f; m < e; ++m) {
      const int k = jj[m];
      const double g = gg[m];
      const double r0 = xi - xs[3 * k], r1 = yi - xs[3 * k + 1], r2 = D3 ? zi - xs[3 * k + 2] : 0.0;
      const double v0 = g * r0, v1 = g * r1, v2 = g * r2;
      const double d0 = u[3 * k] - ui0, d1 = u[3 * k + 1] - ui1, d2 = D3 ? u[3 * k + 2] - ui2 : 0.0;
      double c = cc[m];
      if (KAPPA) { c *= harmonic(ki, kappa[k]); cc[m] = c; }
      const double t0 = -(v0 * r0), t1 = -(v0 * r1), t2 = -(v0 * r2), t3 = -(v1 * r1), t4 = -(v1 * r2),
                   t5 = -(v2 * r2), t6 = d0 * v0, t7 = d0 * v1, t8 = d0 * v2, t9 = d1 * v0, t10 = d1 * v1,
                   t11 = d1 * v2, t12 = d2 * v0, t13 = d2 * v1, t14 = d2 * v2, t15 = c;
      const double w = om[k];
      ai[0] += w * t0; ai[1] += w * t1; ai[2] += w * t2; ai[3] += w * t3;
      ai[4] += w * t4; ai[5] += w * t5; ai[6] += w * t6; ai[7] += w * t7;
      ai[8] += w * t8; ai[9] += w * t9; ai[10] += w * t10; ai[11] += w * t11;
      ai[12] += w * t12; ai[13] += w * t13; ai[14] += w * t14; ai[15] += w * t15;
      if (m < mm) {
        double *ak = acc + 16 * static_cast<size_t>(k);
        ak[0] += omi * t0; ak[1] += omi * t1; ak[2] += omi * t2; ak[3] += omi * t3;
        ak[4] += omi * t4; ak[5] += omi * t5; ak[6] += omi * t6; ak[7] += omi * t7;
        ak[8] += omi * t8; ak[9] += omi * t9; ak[10] += omi * t10; ak[11] += omi * t11;
        ak[12] += omi * t12; ak[13] += omi * t13; ak[14] += omi * t14; ak[15] += omi * t15;
      }
    }
  }
  zero_rows(acc, 16, zeroed, nl - 1);
}

// One sweep for the strain measure and the diffusion operator (both need Omega of the
// neighbours, nothing of the new pressure):
//  - if div != nullptr: corrected divergence of u (corrected_divergence), div[i];
//    acc is scratch of 16 nlocal doubles;
//  - if kappa != nullptr: c_ij *= harmonic(kappa_i, kappa_j) (Kozeny-Carman; with a
//    constant permeability the harmonic mean is a constant, folded into cscale by
//    half_geometry);
//  - diag[i] = sum_j Omega_j c_ij / Ss[i], the diagonal of diffusion row i.
inline void half_divergence_diag(HalfPairList &L, const double *xs, const double *om, const double *u,
                                 int dim, const Plane *planes, int nplanes, const Kernel &kern,
                                 const double *kappa, const double *Ss, double *acc, double *div,
                                 double *diag, double *Lsym = nullptr, double *diagsum = nullptr)
{
  const int nl = L.nlocal;
  if (!div) {
    const int *jj = L.j.data();
    double *cc = L.c.data();
    for (int i = 0; i < nl; ++i) diag[i] = 0.0;
    for (int i = 0; i < nl; ++i) {
      const double omi = om[i];
      const double ki = kappa ? kappa[i] : 0.0;
      double dg = 0.0;
      const int mm = L.mid[i], e = L.first[i + 1];
      for (int m = L.first[i]; m < e; ++m) {
        const int k = jj[m];
        double c = cc[m];
        if (kappa) { c *= harmonic(ki, kappa[k]); cc[m] = c; }
        dg += om[k] * c;
        if (m < mm) diag[k] += omi * c;
      }
      diag[i] += dg;
    }
    for (int i = 0; i < nl; ++i) diag[i] /= Ss[i];
    return;
  }
  if (dim == 3) {
    if (kappa) half_div_sweep<true, true>(L, xs, om, u, kappa, acc);
    else half_div_sweep<true, false>(L, xs, om, u, kappa, acc);
  } else {
    if (kappa) half_div_sweep<false, true>(L, xs, om, u, kappa, acc);
    else half_div_sweep<false, false>(L, xs, om, u, kappa, acc);
  }
  // wall images (see corrected_divergence): the particle's own image, then those of its
  // candidate neighbours (the list at cut + skin, as the per-particle form)
  for (int p = 0; p < nplanes; ++p) {
    const Plane &pl = planes[p];
    for_image_pairs(L, xs, pl.axis, pl.pos, kern.support(), [&](int a, int b) {
      mirror_term(xs + 3 * a, u + 3 * a, xs + 3 * b, u + 3 * b, om[b], pl, kern, dim, acc + 16 * a);
    });
  }
  for (int i = 0; i < nl; ++i) {
    const double *a = acc + 16 * static_cast<size_t>(i);
    diag[i] = a[15] / Ss[i];
    if (diagsum) diagsum[i] = a[15];
    // a[0..5]: upper triangle of M = -sum Omega g r (x) r (T held the negated terms)
    const double M[3][3] = {{a[0], a[1], a[2]}, {a[1], a[3], a[4]}, {a[2], a[4], a[5]}};
    const double B[3][3] = {{a[6], a[7], a[8]}, {a[9], a[10], a[11]}, {a[12], a[13], a[14]}};
    double Lc[3][3];
    invert_correction(M, dim, Lc);
    double d = 0.0;
    for (int p = 0; p < dim; ++p)
      for (int q = 0; q < dim; ++q) d += B[p][q] * Lc[q][p];
    div[i] = d;
    if (Lsym) {
      // L = M^-1 of a symmetric M is symmetric to the last bit (the cofactors are the
      // same products), so 6 entries keep it
      double *l = Lsym + 6 * static_cast<size_t>(i);
      l[0] = Lc[0][0]; l[1] = Lc[0][1]; l[2] = Lc[0][2];
      l[3] = Lc[1][1]; l[4] = Lc[1][2]; l[5] = Lc[2][2];
    }
  }
}

// One application of the diffusion operator: out[i] = sum_j Omega_j c_ij (p_j - p_i) / Ss[i]
// (= apply_row with the coefficients of diffusion_row). c_ij is symmetric, so the flux
// Omega_i Omega_j c_ij (p_j - p_i) leaves j exactly as it enters i.
inline void half_apply(const HalfPairList &L, const double *om, const double *p, const double *Ss, double *out)
{
  const int nl = L.nlocal;
  const int *jj = L.j.data();
  const double *cc = L.c.data();
  for (int i = 0; i < nl; ++i) out[i] = 0.0;
  for (int i = 0; i < nl; ++i) {
    const double pi = p[i], omi = om[i];
    double acc = 0.0;
    const int mm = L.mid[i], e = L.first[i + 1];
    int m = L.first[i];
    for (; m < mm; ++m) {
      const int k = jj[m];
      const double t = cc[m] * (p[k] - pi);
      acc += om[k] * t;
      out[k] -= omi * t;
    }
    for (; m < e; ++m) {
      const int k = jj[m];
      acc += om[k] * (cc[m] * (p[k] - pi));
    }
    out[i] += acc;
  }
  for (int i = 0; i < nl; ++i) out[i] /= Ss[i];
}

// dirichlet_row for all owned particles on the half list, appended to out: for owned i,
// its own image and the images of its candidate neighbours k (owned k > i and ghosts),
// and for owned k the image of i in k's row. Same terms as the per-particle form
// (unit test HalfList.DrainedWallImages), in a different order.
template <class Out>
inline void half_dirichlet_images(const HalfPairList &L, const double *xs, const double *om, const double *kappa,
                                  const double *Ss, double eta2, const Kernel &kern, int axis, double pos,
                                  double pw, Out &out)
{
  const double R = kern.support(), R2 = R * R;
  auto term = [&](int a, int b) {
    // image of b across the plane, seen from a
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double xb = (d == axis) ? 2.0 * pos - xs[3 * b + d] : xs[3 * b + d];
      r2 += (xs[3 * a + d] - xb) * (xs[3 * a + d] - xb);
    }
    if (r2 >= R2 || r2 <= 0.0) return;
    const double r = std::sqrt(r2);
    const double c = om[b] * harmonic(kappa[a], kappa[b]) * laplacian_weight(kern.dWdr(r) / r, r2, eta2) / Ss[a];
    if (c != 0.0) out.push_back(ImageTerm{a, b, c, pw});
  };
  for_image_pairs(L, xs, axis, pos, R, term);
}

// force_terms for all owned particles, into ga[6 i ..] = {G (3), a (3)}:
// G = sum_j Omega_j (p_j - p_i) grad_i W_ij and a = -2 Omega_i sum_j Omega_j grad_i W_ij.
// For j, grad_j W = -v and p_i - p_j = -dp: the same G term, the opposite a term.
inline void half_force_terms(const HalfPairList &L, const double *xs, const double *om, const double *p,
                             double *ga)
{
  const int nl = L.nlocal;
  const int *jj = L.j.data();
  const double *gg = L.g.data();
  int zeroed = -1;  // rows 0..zeroed initialised (as in half_div_sweep)
  for (int i = 0; i < nl; ++i) {
    zero_rows(ga, 6, zeroed, L.jmax[i]);
    const double xi = xs[3 * i], yi = xs[3 * i + 1], zi = xs[3 * i + 2];
    const double pi = p[i], omi = om[i];
    double *gi = ga + 6 * static_cast<size_t>(i);
    const int mm = L.mid[i], e = L.first[i + 1];
    for (int m = L.first[i]; m < e; ++m) {
      const int k = jj[m];
      const double g = gg[m];
      const double v0 = g * (xi - xs[3 * k]), v1 = g * (yi - xs[3 * k + 1]), v2 = g * (zi - xs[3 * k + 2]);
      const double dp = p[k] - pi;
      const double t0 = v0 * dp, t1 = v1 * dp, t2 = v2 * dp;
      const double w = om[k];
      gi[0] += w * t0; gi[1] += w * t1; gi[2] += w * t2;
      gi[3] += w * v0; gi[4] += w * v1; gi[5] += w * v2;
      if (m < mm) {
        double *gk = ga + 6 * static_cast<size_t>(k);
        gk[0] += omi * t0; gk[1] += omi * t1; gk[2] += omi * t2;
        gk[3] -= omi * v0; gk[4] -= omi * v1; gk[5] -= omi * v2;
      }
    }
  }
  zero_rows(ga, 6, zeroed, nl - 1);
  for (int i = 0; i < nl; ++i) {
    const double f = -2.0 * om[i];
    double *gi = ga + 6 * static_cast<size_t>(i);
    gi[3] *= f; gi[4] *= f; gi[5] *= f;
  }
}

// =================================================================================
// Frozen geometry (fix keyword geometry_tol). Between two refreshes the fix keeps the
// pair geometry of a reference configuration x_ref: r_ij and g_ij, c_ij, Omega, the
// correction L_i = M_i^-1 and the surface vectors. On that geometry the corrected
// divergence is linear in the displacement U since x_ref,
//   D_i(U) = tr(L_i B_i(U)),   B_i(U) = sum_j Omega_j (U_j - U_i) (x) grad_i W_ij,
// and still exact for any affine U (B = A M on the same geometry, so tr(L B) = tr A),
// so the strain of one interval is D_i(U now) - D_i(U at the last update). What is
// lost is the change of the kernel sums themselves while neighbours move relative to
// each other; the fix bounds it by refreshing once the largest relative displacement
// |U_j - U_i| of two neighbours (or of a particle and a wall image) exceeds tol h.
// A rigid motion of the whole pack moves nothing relative and needs no refresh.

// Everything a frozen update needs is linear in U (strain, surface-vector change) or in
// p (gradient) with coefficients of the reference, so frozen_pair_data folds Omega and
// L_i into per-pair vectors once per refresh (FrozenPairs) and the two frozen sweeps
// are dot products. The refresh pays one extra pass over the pairs; every frozen update
// saves the per-pair products with Omega_j, Omega_i and L (measured on the bench pack:
// strain + surface change 2.0 ms and gradient 0.7 ms, against 1.9 ms and 2.1 ms for the
// divergence and force sweeps that multiplied them in at every update).
//
// A wall image pair of the strain measure on the reference geometry: in row i, the
// image of j across plane `plane`, with la = L_i av, av = Omega_j (W'(r)/r) r and
// r = x_i - x_j' (mirror_term's vector, with the correction folded in).
struct FrozenImage {
  int i, j, plane;
  double la[3];
};

// The wall images of the reference (after half_divergence_diag, which gives Lsym).
template <class Out>
inline void frozen_images(const HalfPairList &L, const double *xs, const double *om, const Plane *planes,
                          int nplanes, const Kernel &kern, int dim, const double *Lsym, Out &out)
{
  const double supp = kern.support();
  for (int p = 0; p < nplanes; ++p) {
    const Plane &pl = planes[p];
    for_image_pairs(L, xs, pl.axis, pl.pos, supp, [&](int a, int b) {
      double r[3], av[3];
      if (!image_vector(xs + 3 * a, xs + 3 * b, om[b], pl, kern, dim, r, av)) return;
      FrozenImage im{a, b, p, {0.0, 0.0, 0.0}};
      const double *l = Lsym + 6 * static_cast<size_t>(a);
      im.la[0] = l[0] * av[0] + l[1] * av[1] + l[2] * av[2];
      im.la[1] = l[1] * av[0] + l[3] * av[1] + l[4] * av[2];
      im.la[2] = l[2] * av[0] + l[4] * av[1] + l[5] * av[2];
      out.push_back(im);
    });
  }
}

// Per-pair coefficients of the frozen geometry, for pair m = (i, k) of the compacted
// list, v = grad_i W_ik = g (x_i - x_k) on the reference:
//  strain[6m ..]: Omega_k L_i v (row i) and Omega_i L_k v (row k; 0 for a ghost k, whose
//    row is on its own rank). D_i(U) = tr(L_i B_i) = sum_k Omega_k (U_k - U_i) . L_i v
//    (L symmetric); row k sees -v and U_i - U_k, the same product, with Omega_i L_k.
//  force[5m ..]: x = x_i - x_k, G2 = -2 Omega_i Omega_k g, P2 = -2 Omega_i Omega_k g'/r.
//    The interior force -Omega_i G_i is then sum_k (p_k - p_i) (G2 / 2) x, the same term
//    in row k (both signs flip); the change of the surface vector
//    a_i = -2 Omega_i sum_k Omega_k v is, to first order in dr = U_i - U_k,
//    sum_k G2 dr + P2 (x . dr) x (v = g x changes by g dr + (g'/r)(x . dr) x), the
//    opposite term in row k. Every factor stays bounded: written with v instead of x,
//    the second term's factor is g'/(r g^2), which diverges as (1 - r/2h)^-4 at the
//    support edge where g vanishes, and in single precision it overflowed on the bench
//    pack (a pair 2h apart to within a few 1e-6: a non-finite force, stopped by the
//    fix's check; unit test Frozen.PairAtTheSupportEdge).
//    Why the surface vector is not simply frozen: it multiplies the full excess pressure
//    p_i - p_ref, so the small change of the kernel sums while neighbours move is a
//    sizeable force; held constant and then reset at each refresh, it kicked the pack in
//    steps (measured in the sealed box of pp_skempton: kinetic energy 20-40 times that
//    of the run with a new geometry every update, LIGGGHTS rebuilt its lists 79 instead
//    of 21 times). Updated to first order, the step at a refresh is second order in the
//    relative displacement (unit test Frozen.SurfaceVectorsFirstOrder) and the box
//    behaves as with a new geometry. The interior gradient multiplies pressure
//    differences only and stays frozen.
// R is the storage type: the fix stores float. The coefficients are those of a geometry
// that is itself only kept to the tolerance tol h (1e-3 .. 1e-1 of the kernel sums),
// so their 6e-8 relative rounding is far below what freezing them costs, while the
// sums run in double; float halves the 88 bytes per pair that these arrays would take
// in double (the sweeps' speed is the same: measured, they are bound by arithmetic).
// The unit tests check the sweeps in double to round-off and the float store against it.
template <class R>
struct FrozenPairs {
  std::vector<R> strain;  // 6 per pair
  std::vector<R> force;   // 5 per pair
};

template <class R>
inline void frozen_pair_data(const HalfPairList &L, const double *xs, const double *pw, const double *om,
                             const double *Lsym, FrozenPairs<R> &out)
{
  const int nl = L.nlocal;
  const size_t np = static_cast<size_t>(L.first[nl]);  // the compacted pairs (first has nl + 1 entries)
  out.strain.resize(6 * np);
  out.force.resize(5 * np);
  auto Lv = [Lsym](int i, const double v[3], R *o) {
    const double *l = Lsym + 6 * static_cast<size_t>(i);
    o[0] = static_cast<R>(l[0] * v[0] + l[1] * v[1] + l[2] * v[2]);
    o[1] = static_cast<R>(l[1] * v[0] + l[3] * v[1] + l[4] * v[2]);
    o[2] = static_cast<R>(l[2] * v[0] + l[4] * v[1] + l[5] * v[2]);
  };
  for (int i = 0; i < nl; ++i) {
    const int mm = L.mid[i], e = L.first[i + 1];
    for (int m = L.first[i]; m < e; ++m) {
      const int k = L.j[m];
      const double g = L.g[m];
      const double v[3] = {g * (xs[3 * i] - xs[3 * k]), g * (xs[3 * i + 1] - xs[3 * k + 1]),
                           g * (xs[3 * i + 2] - xs[3 * k + 2])};
      const double vk[3] = {om[k] * v[0], om[k] * v[1], om[k] * v[2]};
      R *sm = &out.strain[6 * static_cast<size_t>(m)];
      Lv(i, vk, sm);
      if (m < mm) {
        const double vi[3] = {om[i] * v[0], om[i] * v[1], om[i] * v[2]};
        Lv(k, vi, sm + 3);
      } else {
        sm[3] = sm[4] = sm[5] = R(0);
      }
      const double w = om[i] * om[k];
      R *fm = &out.force[5 * static_cast<size_t>(m)];
      for (int d = 0; d < 3; ++d) fm[d] = static_cast<R>(xs[3 * i + d] - xs[3 * k + d]);
      fm[3] = static_cast<R>(-2.0 * w * g);
      fm[4] = static_cast<R>(-2.0 * w * pw[m]);
    }
  }
}

// First frozen sweep, at the strain step: D[i] = D_i(U) on the frozen geometry (U the
// displacement since the reference, 3 per owned + ghost atom; du[p] the normal
// displacement of plane p since the reference, img its wall images) and dA[3 i ..] the
// first-order change of the surface vectors (frozen_pair_data). Both need U_k - U_i
// per pair, so one pass serves them. Returns the largest squared relative displacement
// |U_k - U_i|^2 of a pair or image, which decides the refresh.
template <class R>
inline double frozen_strain_surface(const HalfPairList &L, const FrozenPairs<R> &F, const double *U,
                                    const FrozenImage *img, size_t nimg, const Plane *planes, const double *du,
                                    double *D, double *dA)
{
  const int nl = L.nlocal;
  const int *jj = L.j.data();
  const R *sa = F.strain.data(), *fa = F.force.data();
  int z1 = -1, z3 = -1;
  double mx = 0.0;
  for (int i = 0; i < nl; ++i) {
    zero_rows(D, 1, z1, L.jmax[i]);
    zero_rows(dA, 3, z3, L.jmax[i]);
    const int mm = L.mid[i], e = L.first[i + 1];
    const double u0 = U[3 * i], u1 = U[3 * i + 1], u2 = U[3 * i + 2];
    double s = 0.0, a0 = 0.0, a1 = 0.0, a2 = 0.0;
    for (int m = L.first[i]; m < e; ++m) {
      const int k = jj[m];
      const R *sm = sa + 6 * static_cast<size_t>(m), *fm = fa + 5 * static_cast<size_t>(m);
      const double d0 = U[3 * k] - u0, d1 = U[3 * k + 1] - u1, d2 = U[3 * k + 2] - u2;
      const double x0 = fm[0], x1 = fm[1], x2 = fm[2];
      // d = -dr: e = -(G2 dr + P2 (x . dr) x)
      const double c = fm[4] * (x0 * d0 + x1 * d1 + x2 * d2), G2 = fm[3];
      const double e0 = G2 * d0 + c * x0, e1 = G2 * d1 + c * x1, e2 = G2 * d2 + c * x2;
      s += d0 * sm[0] + d1 * sm[1] + d2 * sm[2];
      a0 -= e0; a1 -= e1; a2 -= e2;
      if (m < mm) {
        D[k] += d0 * sm[3] + d1 * sm[4] + d2 * sm[5];
        double *ak = dA + 3 * static_cast<size_t>(k);
        ak[0] += e0; ak[1] += e1; ak[2] += e2;
      }
      // a compare, not std::fmax: fmax's NaN rules make it a library call in the hot loop
      const double rel = d0 * d0 + d1 * d1 + d2 * d2;
      mx = (rel > mx) ? rel : mx;
    }
    D[i] += s;
    double *ai = dA + 3 * static_cast<size_t>(i);
    ai[0] += a0; ai[1] += a1; ai[2] += a2;
  }
  zero_rows(D, 1, z1, nl - 1);
  zero_rows(dA, 3, z3, nl - 1);
  for (size_t t = 0; t < nimg; ++t) {
    const FrozenImage &im = img[t];
    double um[3] = {U[3 * im.j], U[3 * im.j + 1], U[3 * im.j + 2]};
    um[planes[im.plane].axis] = du[im.plane];
    const double d0 = um[0] - U[3 * im.i], d1 = um[1] - U[3 * im.i + 1], d2 = um[2] - U[3 * im.i + 2];
    D[im.i] += d0 * im.la[0] + d1 * im.la[1] + d2 * im.la[2];
    const double rel = d0 * d0 + d1 * d1 + d2 * d2;
    mx = (rel > mx) ? rel : mx;
  }
  return mx;
}

// Second frozen sweep, at the force step: Fi[3 i ..] = -Omega_i G_i, the interior force
// of the difference-form gradient G_i = sum_j Omega_j (p_j - p_i) v_ij on the reference.
template <class R>
inline void frozen_interior_force(const HalfPairList &L, const FrozenPairs<R> &F, const double *p, double *Fi)
{
  const int nl = L.nlocal;
  const int *jj = L.j.data();
  const R *fa = F.force.data();
  int zeroed = -1;
  for (int i = 0; i < nl; ++i) {
    zero_rows(Fi, 3, zeroed, L.jmax[i]);
    const double pi = p[i];
    double g0 = 0.0, g1 = 0.0, g2 = 0.0;
    const int mm = L.mid[i], e = L.first[i + 1];
    for (int m = L.first[i]; m < e; ++m) {
      const int k = jj[m];
      const R *fm = fa + 5 * static_cast<size_t>(m);
      const double gdp = fm[3] * (p[k] - pi);  // 2 (p_k - p_i) (-Omega_i Omega_k g): halved below
      const double t0 = fm[0] * gdp, t1 = fm[1] * gdp, t2 = fm[2] * gdp;
      g0 += t0; g1 += t1; g2 += t2;
      if (m < mm) {
        double *gk = Fi + 3 * static_cast<size_t>(k);
        gk[0] += t0; gk[1] += t1; gk[2] += t2;
      }
    }
    double *gi = Fi + 3 * static_cast<size_t>(i);
    gi[0] += g0; gi[1] += g1; gi[2] += g2;
  }
  zero_rows(Fi, 3, zeroed, nl - 1);
  for (int q = 0; q < 3 * nl; ++q) Fi[q] *= 0.5;
}

}  // namespace PoreSP

#endif
