// sp_sweeps.h - the pair sweeps of fix sp/porepressure's update, host-independent.
//
// Each sweep computes, for all owned particles at once, one SP sum over the half pair
// list (sp_pairlist.h): each pair term is evaluated once and added to both ends. The
// unit tests check them against the per-particle reference forms (unittest/porepressure/
// sp_reference.h: same sums, other order of summation). Positions and fields are
// contiguous copies (xs[3k + d], om[k], ...) of owned + ghost particles. Scatter goes to
// owned j only ([first[i], mid[i])); pairs with a ghost j ([mid[i], first[i+1])) count
// for i only: the ghost's own rank holds the mirror pair.
#ifndef PORESP_SP_SWEEPS_H
#define PORESP_SP_SWEEPS_H

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "sp_kernel.h"
#include "sp_pairlist.h"
#include "sp_poro.h"
#include "sp_vec4.h"

namespace PoreSP {


// Where the callers need lambda_min of M exactly (LamNeed): below `above`, and outside
// the band [flat_lo, flat_hi] inside which no caller tells values apart (psi is 1 there
// and the correction floor lies below it). Elsewhere min_eigenvalue returns a stand-in
// on the same side of every threshold, without the trigonometry. Defaults: exact always.
struct LamNeed {
  double above = std::numeric_limits<double>::infinity();
  double flat_lo = 0.0, flat_hi = 0.0;
};

// lambda_min(M) > t exactly where M - t I is positive definite (Sylvester: its leading
// minors); M symmetric 3 x 3
inline bool eigen_above(const double M[3][3], double t)
{
  const double e0 = M[0][0] - t, e1 = M[1][1] - t;
  const double m2 = e0 * e1 - M[0][1] * M[0][1];
  if (!(e0 > 0.0 && m2 > 0.0)) return false;
  const double e2 = M[2][2] - t;
  return e0 * (e1 * e2 - M[1][2] * M[1][2]) - M[0][1] * (M[0][1] * e2 - M[1][2] * M[0][2]) +
             M[0][2] * (M[0][1] * M[1][2] - e1 * M[0][2]) > 0.0;
}

// Smallest eigenvalue of the symmetric moment matrix M (its leading dim x dim block).
// M is the identity in the interior of any pack (the kernel's second moment), and one
// eigenvalue drops towards 1/2 across a flat free surface, where half the kernel is
// missing: the free-surface test of Marrone et al. (2010, J. Comput. Phys. 229:3652),
// who use the smallest eigenvalue of the same renormalisation matrix. Closed form for
// a symmetric 3 x 3 (trigonometric solution of the characteristic cubic), where need
// asks for it: above need.above a lower bound above it (q - sqrt(2 p2 / 3), the
// eigenvalues' deviations from their mean q summing to zero, else the next double
// above it), in need's band its upper end.
inline double min_eigenvalue(const double M[3][3], int dim, const LamNeed &need = LamNeed())
{
  if (dim == 2) {
    const double m = 0.5 * (M[0][0] + M[1][1]), d = 0.5 * (M[0][0] - M[1][1]);
    return m - std::sqrt(d * d + M[0][1] * M[0][1]);
  }
  const double p1 = M[0][1] * M[0][1] + M[0][2] * M[0][2] + M[1][2] * M[1][2];
  const double q = (M[0][0] + M[1][1] + M[2][2]) / 3.0;
  const double a = M[0][0] - q, b = M[1][1] - q, c = M[2][2] - q;
  const double p2 = a * a + b * b + c * c + 2.0 * p1;
  if (p2 <= 1e-30 * q * q) return q;  // a multiple of the identity
  const double inf = std::numeric_limits<double>::infinity();
  if (need.above < inf) {
    const double bound = q - std::sqrt(2.0 * p2 / 3.0);
    if (bound > need.above) return bound;
    if (eigen_above(M, need.above)) return std::nextafter(need.above, inf);
  }
  if (need.flat_hi > need.flat_lo && eigen_above(M, need.flat_lo) && !eigen_above(M, need.flat_hi))
    return need.flat_hi;
  const double p = std::sqrt(p2 / 6.0);
  // det((M - q I) / p) / 2, clamped into [-1, 1] against round-off
  const double detB = (a * (b * c - M[1][2] * M[1][2]) - M[0][1] * (M[0][1] * c - M[1][2] * M[0][2]) +
                       M[0][2] * (M[0][1] * M[1][2] - b * M[0][2])) / (p * p * p);
  double r = 0.5 * detB;
  r = r < -1.0 ? -1.0 : (r > 1.0 ? 1.0 : r);
  const double phi = std::acos(r) / 3.0;
  return q + 2.0 * p * std::cos(phi + 2.0 * M_PI / 3.0);
}

// Kernel-gradient correction (Bonet & Lok 1999): M_i = sum_j Omega_j (x_j - x_i) (x) grad_i W_ij,
// L_i = M_i^-1, so that L_i sum_j Omega_j (f_j - f_i) grad_i W_ij is the exact gradient of any
// linear f, also where the kernel is truncated (free surfaces, walls). With
// grad_i W_ij = g r_ij, M_i = -sum_j Omega_j g r (x) r (symmetric, positive definite).
// invert_correction returns false (and the isotropic normalisation d / tr M) when M_i is
// ill-conditioned, e.g. for a particle with fewer than dim + 1 neighbours.
// Eigenvalue floor of the correction: below CORRECTION_FLOOR (interior 1, a flat free
// surface 0.43-0.5), at edges, corners and the few-grain clusters of a fracturing sample,
// M is raised by (floor - lambda_min) I before the inversion (invert_moment; other
// matrices go to invert_correction as they are). Unbounded, L_i = M_i^-1
// multiplies both the strain and the gradient there, and the fluid-solid loop gain
// with them: a split saturated prism blew up from such grains (pore pressure 1e11 Pa).
const double CORRECTION_FLOOR = 0.3;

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

// The correction of a moment matrix M with its smallest eigenvalue lmin (the caller has
// it for the surface test): M + (floor - lmin) I below the floor, then inverted.
inline bool invert_moment(const double M[3][3], int dim, double lmin, double Lc[3][3])
{
  if (!(lmin < CORRECTION_FLOOR)) return invert_correction(M, dim, Lc);
  double F[3][3];
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) F[p][q] = M[p][q] + ((p == q && p < dim) ? CORRECTION_FLOOR - lmin : 0.0);
  return invert_correction(F, dim, Lc);
}

// A rigid planar wall for the strain measure: plane coordinate pos along axis, moved by
// du since the last update. The kernel cannot see a wall, so without images the pore
// space between a wall and its first particle layer would not count (measured: the
// first layer then under-reads its compression by about 40%). Each particle near the
// plane gets the images of itself and its neighbours reflected across the plane,
// tangential displacement as the particle's (a frictionless wall), normal displacement
//   du + m (du - u_n),   m = WALL_IMAGE_MIRROR.
// Two limits bracket the gap between a wall and its first layer, which the fluid fills:
// m = 0, images attached to the wall (the gap strains only by the wall's travel relative
// to the layer), and m = 1, the exact mirror (the gap strains with the bulk; exact for an
// affine motion the wall follows). Measured against the modulus of the volume between
// the walls (the pore space the fluid sees), m = 0 / 0.5 / 1: Skempton's B in the six-wall
// box -2.3 / 0.0 / +2.3%; the coarse Terzaghi column (H/d 18) 5.0 / 4.3 / 4.2% of p0,
// the fine one (H/d 37) 2.5 / 2.6 / 3.4%. Hence halfway. Zero strain for a rigid
// translation of pack and walls (unit test WallImagesRigidTranslation). With force
// adjoint the images' share of the fluid's work is the wall's load, and that is
// (p - p_ref) A only with the exact mirror (m = 1: 0.97-1.10 A; m = 0.5: 0.72-0.82 A;
// unit test Adjoint.FaceLoads), so the adjoint form uses m = 1.
const double WALL_IMAGE_MIRROR = 0.5;

struct Plane {
  int axis;
  double pos;
  double du;
  double mirror;  // m above
  Plane() : axis(0), pos(0.0), du(0.0), mirror(WALL_IMAGE_MIRROR) {}
  Plane(int a, double p, double d, double m = WALL_IMAGE_MIRROR) : axis(a), pos(p), du(d), mirror(m) {}
};

// Symmetric 3 x 3 matrices as their upper triangle (00, 01, 02, 11, 12, 22).
inline void store_sym(const double A[3][3], double *s)
{
  s[0] = A[0][0]; s[1] = A[0][1]; s[2] = A[0][2];
  s[3] = A[1][1]; s[4] = A[1][2]; s[5] = A[2][2];
}
inline void load_sym(const double *s, double A[3][3])
{
  A[0][0] = s[0]; A[0][1] = A[1][0] = s[1]; A[0][2] = A[2][0] = s[2];
  A[1][1] = s[3]; A[1][2] = A[2][1] = s[4]; A[2][2] = s[5];
}
// y = S x for a symmetric S in upper-triangle storage
inline void sym_apply(const double *s, const double x[3], double y[3])
{
  y[0] = s[0] * x[0] + s[1] * x[1] + s[2] * x[2];
  y[1] = s[1] * x[0] + s[3] * x[1] + s[4] * x[2];
  y[2] = s[2] * x[0] + s[4] * x[1] + s[5] * x[2];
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
struct ImageTerm {
  int i, j;
  double c;
  double pw;
};

template <class P>
inline double image_rate(const ImageTerm &t, const P &p)
{
  return t.c * (2.0 * t.pw - p[t.j] - p[t.i]);
}

// Sums per owned particle of the strain sweep (half_div_sweep): five groups of four, so
// that its pair loop adds whole 4-wide vectors (sp_vec4.h) to both ends of a pair:
// M (upper triangle, stored negated terms) with the diffusion diagonal and the Shepard
// sum sum_j Omega_j W_ij (without the self term) in the groups' spare lanes, then the
// rows of B, each with a component of sum_j Omega_j grad_i W_ij in its fourth lane (the
// surface vector, a geometry sum: here rather than in a sweep of its own).
enum AccSlot {
  A_M00 = 0, A_M01, A_M02, A_DIAG, A_M11, A_M12, A_M22, A_SHEP,
  A_B0 = 8, A_AX = 11, A_B1 = 12, A_AY = 15, A_B2 = 16, A_AZ = 19
};
const int NDIV = 20;

inline void acc_moment(const double *a, double M[3][3])
{
  M[0][0] = a[A_M00]; M[0][1] = M[1][0] = a[A_M01]; M[0][2] = M[2][0] = a[A_M02];
  M[1][1] = a[A_M11]; M[1][2] = M[2][1] = a[A_M12]; M[2][2] = a[A_M22];
}
inline void acc_strain(const double *a, double B[3][3])
{
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) B[p][q] = a[A_B0 + 4 * p + q];
}

// The pairs that can have a mirror image across the plane coordinate pos along axis
// within R: for each owned i within R of the plane, f(i, i) (its own image), then for
// each candidate k of i, f(i, k) and, for owned k, f(k, i) (f(a, b): the image of b in
// a's row). For i and k on the same side the image distance is at least |d_i| + |d_k|,
// so a pair with |d_i| + |d_k| >= R is skipped (every caller rejects images at R or more).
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
      if (dk * di >= 0.0 && std::fabs(di) + std::fabs(dk) >= R) continue;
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
// the same for a width known at compile time: a row is a few stores, not a memset call
template <int W>
inline void zero_rows(double *acc, int &zeroed, int upto)
{
  for (; zeroed < upto;) {
    ++zeroed;
    double *r = acc + static_cast<size_t>(W) * zeroed;
    for (int q = 0; q < W; ++q) r[q] = 0.0;
  }
}

// Geometry + solid fraction in one sweep over the candidates: keeps the pairs inside
// the support (compacted into L.j/g/w/c; skin-shell pairs add exactly zero to every
// sum), stores g = W'/r, w = W and c = cscale * lap_ij, and S_i = V_i W(0) + sum_j V_j W_ij.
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
  double *gg = L.g.data(), *cc = L.c.data(), *ws = L.w.data();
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
  std::vector<double> rr(maxrow), rv(maxrow), gv(maxrow);
  double *r2s = rr.data(), *rk = rv.data(), *gk = gv.data();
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
    // pass 3 (gg holds r^2 until here); every kept pair has r < 2h. Kernel terms in one
    // loop, then the Laplacian weights, whose division is the sweep's slowest operation:
    // without a branch in either loop both vectorise (4 divisions at a time with AVX2)
    const int nk = n - n0;
    kern.eval_g_row(nk, gg + n0, rk, ws + n0, gk);
    for (int t = 0; t < nk; ++t) {
      cc[n0 + t] = cscale * laplacian_weight(gk[t], gg[n0 + t], eta2);
      gg[n0 + t] = gk[t];
    }
    if (ww)
      for (int t = 0; t < nk; ++t) {
        const double r = rk[t];  // (frozen geometry only)
        ww[n0 + t] = (r > 0.0) ? kern.dgdr(r) / r : 0.0;
      }
    // pass 4: S, owned neighbours at both ends
    int top = i;
    double si = 0.0;
    const int mm = L.mid[i];
    for (int t = n0; t < mm; ++t) {
      const int k = jj[t];
      const double w = ws[t];
      si += vol[k] * w;
      S[k] += vi * w;
      top = std::max(top, k);
    }
    for (int t = mm; t < n; ++t) si += vol[jj[t]] * ws[t];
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

// An image of the strain sweep, kept for the adjoint force of the same update: the
// image of b in a's row across plane p, av = Omega_b (W'(|r|)/|r|) r (image_vector).
struct ImageVec {
  int a, b, p;
  double av[3];
};

// Mirror-image term of source particle j for receiving particle i across plane pl
// (see Plane and corrected_divergence), added to acc (M and B, AccSlot);
// false when the image lies outside i's support. The image vector in r, av.
inline bool mirror_term(const double *xi, const double *ui, const double *xj, const double *uj,
                        double omj, const Plane &pl, const Kernel &kern, int dim, double *acc, double r[3],
                        double av[3])
{
  if (!image_vector(xi, xj, omj, pl, kern, dim, r, av)) return false;
  const double r0 = r[0], r1 = r[1], r2 = r[2], a0 = av[0], a1 = av[1], a2 = av[2];
  acc[A_M00] -= a0 * r0; acc[A_M01] -= a0 * r1; acc[A_M02] -= a0 * r2;
  acc[A_M11] -= a1 * r1; acc[A_M12] -= a1 * r2; acc[A_M22] -= a2 * r2;
  double um[3] = {uj[0], uj[1], (dim == 3) ? uj[2] : 0.0};
  um[pl.axis] = pl.du + pl.mirror * (pl.du - um[pl.axis]);
  const double d0 = um[0] - ui[0], d1 = um[1] - ui[1], d2 = um[2] - ((dim == 3) ? ui[2] : 0.0);
  acc[A_B0] += d0 * a0; acc[A_B0 + 1] += d0 * a1; acc[A_B0 + 2] += d0 * a2;
  acc[A_B1] += d1 * a0; acc[A_B1 + 1] += d1 * a1; acc[A_B1 + 2] += d1 * a2;
  acc[A_B2] += d2 * a0; acc[A_B2 + 1] += d2 * a1; acc[A_B2 + 2] += d2 * a2;
  return true;
}

// x and u of the list's owned + ghost particles padded to four doubles (zero beyond dim)
// in L's scratch, for the 4-wide loads of half_div_sweep
inline void pad4(HalfPairList &L, const double *xs, const double *u, int dim)
{
  const size_t n = static_cast<size_t>(L.nall);
  L.x4.resize(4 * n);
  L.u4.resize(4 * n);
  for (size_t k = 0; k < n; ++k)
    for (int d = 0; d < 4; ++d) {
      L.x4[4 * k + d] = (d < dim) ? xs[3 * k + d] : 0.0;
      L.u4[4 * k + d] = (d < dim) ? u[3 * k + d] : 0.0;
    }
}

// Pair loop of half_divergence_diag, into the NDIV sums per atom of AccSlot. The pair
// term T of M, B, c and W is the same for both ends (r_ki = -r, grad_k W = -v, u_i - u_k
// = -d: the products do not change sign; c_ij is symmetric), only its weight differs
// (Omega_k for i, Omega_i for k); the surface sum's term v changes sign (wk below). T is
// built as five 4-wide vectors and added as such: each sum sees the same operations in
// the same order as a scalar loop, and a pair adds 10 vectors instead of 34 scalars
// packed by the compiler (measured 1.6x faster with AVX2). x4 and u4 are x and u padded
// to four per particle (one load each). The dimension and the kappa branch are template
// arguments so that the hottest loop of the fix carries no tests. acc rows are zeroed
// just ahead of their first use (rows > i are only touched by the owned j of the sorted
// lists); row i's sums stay in registers over its pairs (rows k > i never alias it).
template <class V, bool D3, bool KAPPA>
inline void half_div_sweep(HalfPairList &L, const double *x4, const double *om, const double *u4,
                           const double *kappa, double *acc)
{
  const int nl = L.nlocal;
  const int *jj = L.j.data();
  const double *gg = L.g.data(), *ws = L.w.data();
  double *cc = L.c.data();
  int zeroed = -1;  // acc rows 0..zeroed are initialised
  for (int i = 0; i < nl; ++i) {
    const int f = L.first[i], mm = L.mid[i], e = L.first[i + 1];
    zero_rows<NDIV>(acc, zeroed, L.jmax[i]);
    const V xi = load4<V>(x4 + 4 * static_cast<size_t>(i)), ui = load4<V>(u4 + 4 * static_cast<size_t>(i));
    const double omi = om[i];
    const V wk = make4<V>(omi, omi, omi, -omi);  // k's weights: the surface lane turns
    const double ki = KAPPA ? kappa[i] : 0.0;
    // T of pair m with neighbour k (r = x_i - x_k, v = g r, d = u_k - u_i)
    auto term = [&](int m, int k, V *T) {
      const V r = xi - load4<V>(x4 + 4 * static_cast<size_t>(k)), v = gg[m] * r;
      const V d = load4<V>(u4 + 4 * static_cast<size_t>(k)) - ui;
      double c = cc[m];
      if (KAPPA) { c *= harmonic(ki, kappa[k]); cc[m] = c; }
      // (-(v0 r0), -(v0 r1), -(v0 r2), c) and (-(v1 r1), -(v1 r2), -(v2 r2), W), by lanes
      T[0] = with_lane3(-(v[0] * r), c);
      T[1] = with_lane3(-(perm4<1, 1, 2, 3>(v) * perm4<1, 2, 2, 3>(r)), ws[m]);
      T[2] = with_lane3(d[0] * v, v[0]);
      T[3] = with_lane3(d[1] * v, v[1]);
      T[4] = with_lane3(d[2] * v, v[2]);
    };
    double *ai = acc + NDIV * static_cast<size_t>(i);
    V s[5];
    for (int q = 0; q < 5; ++q) s[q] = load4<V>(ai + 4 * q);
    int m = f;
    for (; m < mm; ++m) {  // owned k: both ends
      const int k = jj[m];
      V T[5];
      term(m, k, T);
      const double w = om[k];
      double *ak = acc + NDIV * static_cast<size_t>(k);
      for (int q = 0; q < 2; ++q) {
        s[q] += w * T[q];
        store4(ak + 4 * q, load4<V>(ak + 4 * q) + omi * T[q]);
      }
      for (int q = 2; q < 5; ++q) {
        s[q] += w * T[q];
        store4(ak + 4 * q, load4<V>(ak + 4 * q) + wk * T[q]);
      }
    }
    for (; m < e; ++m) {  // ghost k: i only
      const int k = jj[m];
      V T[5];
      term(m, k, T);
      const double w = om[k];
      for (int q = 0; q < 5; ++q) s[q] += w * T[q];
    }
    for (int q = 0; q < 5; ++q) store4(ai + 4 * q, s[q]);
  }
  zero_rows<NDIV>(acc, zeroed, nl - 1);
}

// What the strain sweep leaves per owned particle (every pointer nlocal rows):
struct DivOut {
  double *div;      // corrected divergence of u (with the wall images), 1
  double *diag;     // diagonal of diffusion row i, sum_j Omega_j c_ij / Ss_i, 1
  double *Lf;       // L = M^-1 of the pairs alone (gradient correction), 6 (upper)
  double *lam;      // smallest eigenvalue of M with the wall images (surface detection), 1
  double *shep;     // Shepard sum Omega_i W(0) + sum_j Omega_j W_ij, 1
  double *mtr;      // tr M / dim of the pairs alone (the Laplacian's scale), 1
  double *Ls;       // L with the wall images (strain), 6 (upper); nullptr: not kept
  double *diagsum;  // sum_j Omega_j c_ij (before / Ss); nullptr: not kept
  double *asurf;    // surface vector a = -2 Omega_i sum_j Omega_j grad_i W_ij, 3; nullptr: not kept
};

// One sweep for the strain measure, the diffusion operator and the force correction
// (all need Omega of the neighbours, nothing of the new pressure):
//  - corrected divergence of u (see corrected_divergence in the unit tests), with the
//    wall images of the strain measure; acc is scratch of NDIV nlocal doubles;
//  - if kappa != nullptr: c_ij *= harmonic(kappa_i, kappa_j) (Kozeny-Carman; with a
//    constant permeability the harmonic mean is a constant, folded into cscale by
//    half_geometry);
//  - the diffusion diagonal, the Shepard sum, the gradient correction of the particles
//    alone (the pressure gradient sees the pack as it is), and the smallest eigenvalue
//    of the moment matrix with the wall images: the images complete the kernel at a
//    wall given to the fix, which carries the fluid's push itself, so only free
//    surfaces are detected as such.
// Row i of the strain: div = tr(B L) from the sums a and L (6, upper), and L kept in out.Ls.
// L = M^-1 of a symmetric M is symmetric to the last bit (the cofactors are the same
// products), so 6 entries keep it.
inline void strain_row(const double *a, const double *Lsym, int dim, const DivOut &out, int i)
{
  double B[3][3], Lc[3][3];
  acc_strain(a, B);
  load_sym(Lsym, Lc);
  double d = 0.0;
  for (int p = 0; p < dim; ++p)
    for (int q = 0; q < dim; ++q) d += B[p][q] * Lc[q][p];
  out.div[i] = d;
  if (out.Ls) store_sym(Lc, out.Ls + 6 * static_cast<size_t>(i));
}

template <class V = V2x2>
inline void half_divergence_diag(HalfPairList &L, const double *xs, const double *om, const double *u,
                                 int dim, const Plane *planes, int nplanes, const Kernel &kern,
                                 const double *kappa, const double *Ss, double *acc, const DivOut &out,
                                 const LamNeed &lam_need = LamNeed(),
                                 std::vector<ImageVec> *images = nullptr)
{
  const int nl = L.nlocal;
  pad4(L, xs, u, dim);
  const double *x4 = L.x4.data(), *u4 = L.u4.data();
  if (dim == 3) {
    if (kappa) half_div_sweep<V, true, true>(L, x4, om, u4, kappa, acc);
    else half_div_sweep<V, true, false>(L, x4, om, u4, kappa, acc);
  } else {
    if (kappa) half_div_sweep<V, false, true>(L, x4, om, u4, kappa, acc);
    else half_div_sweep<V, false, false>(L, x4, om, u4, kappa, acc);
  }
  const double W0 = kern.W(0.0);
  for (int i = 0; i < nl; ++i) {
    const double *a = acc + NDIV * static_cast<size_t>(i);
    // M = -sum Omega g r (x) r (T held the negated terms)
    double M[3][3];
    acc_moment(a, M);
    double Lc[3][3];
    const double lm = min_eigenvalue(M, dim, lam_need);
    invert_moment(M, dim, lm, Lc);
    if (nplanes == 0) out.lam[i] = lm;  // the same M in the second pass
    store_sym(Lc, out.Lf + 6 * static_cast<size_t>(i));
    out.shep[i] = a[A_SHEP] + om[i] * W0;
    out.mtr[i] = (a[A_M00] + a[A_M11] + (dim == 3 ? a[A_M22] : 0.0)) / dim;
    out.diag[i] = a[A_DIAG] / Ss[i];
    if (out.diagsum) out.diagsum[i] = a[A_DIAG];
    if (out.asurf) {
      const double fa = -2.0 * om[i];
      out.asurf[3 * i] = a[A_AX] * fa;
      out.asurf[3 * i + 1] = a[A_AY] * fa;
      out.asurf[3 * i + 2] = a[A_AZ] * fa;
    }
    if (nplanes == 0) strain_row(a, out.Lf + 6 * static_cast<size_t>(i), dim, out, i);  // no second pass
  }
  if (nplanes == 0) return;
  // wall images (see Plane): the particle's own image, then those of its candidate
  // neighbours (the list at cut + skin)
  for (int p = 0; p < nplanes; ++p) {
    const Plane &pl = planes[p];
    for_image_pairs(L, xs, pl.axis, pl.pos, kern.support(), [&](int a, int b) {
      double r[3], av[3];
      if (mirror_term(xs + 3 * a, u + 3 * a, xs + 3 * b, u + 3 * b, om[b], pl, kern, dim, acc + NDIV * a, r, av) &&
          images)
        images->push_back(ImageVec{a, b, p, {av[0], av[1], av[2]}});
    });
  }
  for (int i = 0; i < nl; ++i) {
    const double *a = acc + NDIV * static_cast<size_t>(i);
    double M[3][3], Lc[3][3], Ls[6];
    acc_moment(a, M);
    out.lam[i] = min_eigenvalue(M, dim, lam_need);
    invert_moment(M, dim, out.lam[i], Lc);
    store_sym(Lc, Ls);
    strain_row(a, Ls, dim, out, i);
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
    // image of b across the plane, seen from a; a particle outside the fix group (Omega
    // 0) has no row and lends no image (its mobility would make the weight 0/0)
    if (!(om[a] > 0.0) || !(om[b] > 0.0)) return;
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

// First-moment correction of the rows next to a drained wall. The difference Laplacian
// sum_j c_ij (p_j - p_i) is exact for a linear field only where the neighbours' first
// moment B_i = sum_j c_ij (x_j - x_i) vanishes. By a flat wall the grains stand in layers
// and, with their images, leave a gap at the plane, so B_i (along the wall normal) is
// not zero and a linear drop to the wall reads as a spurious source: a column drained
// through a porous platen drained as if the platen sat about a quarter of a grain lower
// (rigid fine column of unittest/water, 1.9% of p0 at T = 0.05, 2.9% at h/d 1.5). Each
// row with images of the plane gets the term k_i (p_w - p_i), k_i = B_i / s_i, s_i its
// distance to the plane: with the one-sided gradient (p_i - p_w) / s_i it subtracts
// B_i . grad p, so pairs + images + this term give zero for any field linear in the
// normal (the first-order consistency of corrected SPH Laplacians near boundaries,
// e.g. Fatehi & Manzari 2011, with the gradient taken from the wall value). img holds
// the image terms of this plane only; Ss are the rows' storages (as in half_apply). It is
// a flux to the wall, like the images, so the fluid exchanged between grains stays
// conserved. |k_i| stays below 0.12 of the row's diagonal in the packs tried; k_i is
// bounded below by -diag/2 so that no row can lose its decay towards p_w.
struct WallMomentTerm {
  int i;
  double k;
  double pw;
};

inline double wall_moment_rate(const WallMomentTerm &t, const double *p) { return t.k * (t.pw - p[t.i]); }

inline void half_wall_moments(const HalfPairList &L, const double *xs, const double *om, const double *Ss,
                              const ImageTerm *img, size_t nimg, const double *diag, int axis, double pos,
                              double pw, double smin, std::vector<WallMomentTerm> &out)
{
  const int nl = L.nlocal;
  std::vector<double> B(nl, 0.0);
  std::vector<char> has(nl, 0);
  for (size_t m = 0; m < nimg; ++m) {
    const ImageTerm &t = img[m];
    B[t.i] += t.c * ((2.0 * pos - xs[3 * t.j + axis]) - xs[3 * t.i + axis]);
    has[t.i] = 1;
  }
  const int *jj = L.j.data();
  const double *cc = L.c.data();
  for (int i = 0; i < nl; ++i) {
    const int mm = L.mid[i], e = L.first[i + 1];
    for (int m = L.first[i]; m < e; ++m) {
      const int k = jj[m];
      const double dz = xs[3 * k + axis] - xs[3 * i + axis];
      if (has[i]) B[i] += om[k] * cc[m] * dz / Ss[i];
      if (m < mm && has[k]) B[k] -= om[i] * cc[m] * dz / Ss[k];
    }
  }
  for (int i = 0; i < nl; ++i) {
    if (!has[i]) continue;
    const double s = xs[3 * i + axis] - pos;
    if (!(std::fabs(s) > smin)) continue;
    out.push_back(WallMomentTerm{i, std::max(B[i] / s, -0.5 * diag[i]), pw});
  }
}

// force_terms for all owned particles, into ga[NFT i ..]: G at FT_G and a at FT_A (3 each),
// G = sum_j Omega_j (p_j - p_i) grad_i W_ij and a = -2 Omega_i sum_j Omega_j grad_i W_ij.
// For j, grad_j W = -v and p_i - p_j = -dp: the same G term, the opposite a term. One
// 4-wide vector (V4, as in half_div_sweep; fourth lanes zero) per sum, pair and end.
// half_gradient: G alone, 4 per owned (an update has a from the strain sweep already).
const int NFT = 8;
enum { FT_G = 0, FT_A = 4 };
template <class V, bool SURF>
inline void half_force_sweep(const HalfPairList &L, const double *xs, const double *om, const double *p,
                             double *ga)
{
  const int nl = L.nlocal;
  constexpr int W = SURF ? NFT : 4;
  const int *jj = L.j.data();
  const double *gg = L.g.data();
  int zeroed = -1;  // rows 0..zeroed initialised (as in half_div_sweep)
  for (int i = 0; i < nl; ++i) {
    zero_rows<W>(ga, zeroed, L.jmax[i]);
    const V xi = make4<V>(xs[3 * i], xs[3 * i + 1], xs[3 * i + 2], 0.0);
    const double pi = p[i], omi = om[i];
    double *gi = ga + W * static_cast<size_t>(i);
    V sg = load4<V>(gi + FT_G), sa = SURF ? load4<V>(gi + FT_A) : sg;  // in registers over the row
    const int mm = L.mid[i], e = L.first[i + 1];
    int m = L.first[i];
    for (; m < mm; ++m) {  // owned k: both ends
      const int k = jj[m];
      const V v = gg[m] * (xi - make4<V>(xs[3 * k], xs[3 * k + 1], xs[3 * k + 2], 0.0)), t = v * (p[k] - pi);
      const double w = om[k];
      double *gk = ga + W * static_cast<size_t>(k);
      sg += w * t;
      store4(gk + FT_G, load4<V>(gk + FT_G) + omi * t);
      if (SURF) {
        sa += w * v;
        store4(gk + FT_A, load4<V>(gk + FT_A) - omi * v);
      }
    }
    for (; m < e; ++m) {  // ghost k: i only
      const int k = jj[m];
      const V v = gg[m] * (xi - make4<V>(xs[3 * k], xs[3 * k + 1], xs[3 * k + 2], 0.0)), t = v * (p[k] - pi);
      const double w = om[k];
      sg += w * t;
      if (SURF) sa += w * v;
    }
    store4(gi + FT_G, sg);
    if (SURF) store4(gi + FT_A, sa);
  }
  zero_rows<W>(ga, zeroed, nl - 1);
  if (SURF)
    for (int i = 0; i < nl; ++i) {
      const double f = -2.0 * om[i];
      double *gi = ga + NFT * static_cast<size_t>(i) + FT_A;
      gi[0] *= f; gi[1] *= f; gi[2] *= f;
    }
}

template <class V = V2x2>
inline void half_force_terms(const HalfPairList &L, const double *xs, const double *om, const double *p,
                             double *ga)
{
  half_force_sweep<V, true>(L, xs, om, p, ga);
}

template <class V = V2x2>
inline void half_gradient(const HalfPairList &L, const double *xs, const double *om, const double *p, double *g4)
{
  half_force_sweep<V, false>(L, xs, om, p, g4);
}

// The fluid force as the transpose of the strain measure (keyword force adjoint): with
// the weights q_i = alpha Omega^_i (u_i - p_ref), F = D^T q, where D is the corrected
// divergence of half_divergence_diag: the pairs, eps_i += Omega_k (du_k - du_i).(L_i v),
// and the wall images, eps_a += (du_b' - du_a).(L_a a_b') with du_b' = du_b along the
// plane and (1 + m) du_w - m du_b,n across it (m = Plane::mirror). The fluid's work
// sum q_i deps_i then equals sum F.du for every displacement, so the coupled stiffness
// -D^T (q/S) D is symmetric: no mode can draw energy from the coupling (the difference
// gradient has an asymmetric part that grows oscillations in soft skeletons).
// Ls (6, upper) and q of owned and ghosts; F (3 per owned) is added to. Every owned end
// of a term is summed on its own rank (a ghost row a lends its term to owned b here),
// so no reverse communication. wallF[p] += the force on plane p along its axis, from
// the owned rows.
inline void half_adjoint_force(const HalfPairList &L, const double *xs, const double *om, const double *q,
                               const double *Ls, int dim, const Plane *planes, int nplanes, const Kernel &kern,
                               double *F, double *wallF, const std::vector<ImageVec> *images = nullptr)
{
  const int nl = L.nlocal;
  const int *jj = L.j.data();
  const double *gg = L.g.data();
  for (int i = 0; i < nl; ++i) {
    const double *xi = xs + 3 * i;
    const int mm = L.mid[i], e = L.first[i + 1];
    for (int m = L.first[i]; m < e; ++m) {
      const int k = jj[m];
      const double g = gg[m];
      const double v[3] = {g * (xi[0] - xs[3 * k]), g * (xi[1] - xs[3 * k + 1]),
                           dim == 3 ? g * (xi[2] - xs[3 * k + 2]) : 0.0};
      double ai[3], ak[3];
      sym_apply(Ls + 6 * static_cast<size_t>(i), v, ai);
      sym_apply(Ls + 6 * static_cast<size_t>(k), v, ak);
      const double wi = q[i] * om[k], wk = q[k] * om[i];
      for (int d = 0; d < dim; ++d) {
        const double t = wi * ai[d] + wk * ak[d];
        F[3 * i + d] -= t;
        if (m < mm) F[3 * k + d] += t;
      }
    }
  }
  for (int p = 0; p < nplanes; ++p) {
    const Plane &pl = planes[p];
    const double mir = pl.mirror;
    // image of b in a's row: -q_a b on a, the transposed mirror on b, (1 + m) q_a b_n on the wall
    auto apply = [&](int a, int b, const double av[3]) {
      double bv[3];
      sym_apply(Ls + 6 * static_cast<size_t>(a), av, bv);
      const double qa = q[a];
      if (a < nl) {
        for (int d = 0; d < dim; ++d) F[3 * a + d] -= qa * bv[d];
        wallF[p] += (1.0 + mir) * qa * bv[pl.axis];
      }
      if (b < nl)
        for (int d = 0; d < dim; ++d) F[3 * b + d] += (d == pl.axis ? -mir : 1.0) * qa * bv[d];
    };
    auto term = [&](int a, int b) {
      double r[3], av[3];
      if (image_vector(xs + 3 * a, xs + 3 * b, om[b], pl, kern, dim, r, av)) apply(a, b, av);
    };
    // the owned rows' images: those the strain sweep kept (the same geometry), in its order
    if (images) {
      for (const ImageVec &im : *images)
        if (im.p == p) apply(im.a, im.b, im.av);
    } else {
      for_image_pairs(L, xs, pl.axis, pl.pos, kern.support(), [&](int a, int b) {
        if (a < nl) term(a, b);
      });
    }
    // the ghost rows' images of owned b (their owners add the rows' own terms)
    for (int b = 0; b < nl; ++b)
      for (int m = L.cfirst[b]; m < L.cfirst[b + 1]; ++m)
        if (L.cj[m] >= nl) term(L.cj[m], b);
  }
}

}  // namespace PoreSP

#endif
