/* PORE_SP: host-independent kernels of pair_style bond/gran.
   Only <cmath>: both hosts' adapters (pair_bond_gran.cpp, lammps/pair_bond_gran.cpp,
   through the shared loops of bond_gran_pairs.h) and the unit tests call the same
   expressions.

   Frame convention, used by every function here: the pair is ordered by atom tag,
   a = lower tag, b = higher tag; n is the unit vector from a to b; all vector
   state (shear spring, bond shear force, bending moment) is stored as the quantity
   acting ON b. Both ranks holding a bond that straddles a subdomain boundary then
   do the same arithmetic and keep identical state (STYLE.md item 5).

   References: Potyondy & Cundall (2004), "A bonded-particle model for rock",
   IJRMMS 41:1329 (PC04); Tsuji et al. (1992) / LIGGGHTS hertz damping (DEM). */

#ifndef PORESP_BOND_GRAN_KERNEL_H
#define PORESP_BOND_GRAN_KERNEL_H

#include <cmath>

// The per-pair kernels are small and called once per pair per step: inline them
// always (GCC otherwise keeps bond_step and kinematics as calls at -O2).
#if defined(__GNUC__)
#define BG_INLINE inline __attribute__((always_inline))
#else
#define BG_INLINE inline
#endif

namespace BondGran {

// ---------------------------------------------------------------- small vector algebra
BG_INLINE double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
BG_INLINE void cross3(const double *a, const double *b, double *c)
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
inline double norm3(const double *a) { return std::sqrt(dot3(a, a)); }

// Keep a stored tangential vector in the current tangent plane: drop its normal
// component and restore its length (the frame rotated, the spring did not stretch).
// The first-order tilt LIGGGHTS and LAMMPS use for the shear history; here only for the
// springs of unbonded contacts, which store no previous normal (bonds: rotate_pair).
BG_INLINE void rotate_into_plane(double *s, const double *n)
{
  const double m0sq = dot3(s, s);
  if (m0sq == 0.0) return;
  const double sn = dot3(s, n);
  if (sn == 0.0) return;
  for (int k = 0; k < 3; ++k) s[k] -= sn * n[k];
  const double m1sq = dot3(s, s);
  if (m1sq > 0.0) {
    // scale = |s| before / after = sqrt(1 + y), y = sn^2 / m1sq; for the small turns of
    // one step (y <= 1e-6) the series to y^2 is exact to double precision (error < y^3/16)
    const double sn2 = sn * sn;
    double scale;
    if (sn2 <= 1e-6 * m1sq) {
      const double y = sn2 / m1sq;
      scale = 1.0 + y * (0.5 - 0.125 * y);
    } else {
      scale = std::sqrt(m0sq / m1sq);
    }
    for (int k = 0; k < 3; ++k) s[k] *= scale;
  }
}

// cos and sin of the small angle of one step: for |a| <= 1e-4 the series are exact to
// double precision (first omitted terms: a^6/720 in cos, a^5/120 in sin, i.e. 1e-27
// absolute and 1e-18 relative); larger angles (a spin faster than 1e-4/dt) take the
// library functions.
BG_INLINE void cos_sin(double a, double &c, double &s)
{
  if (std::fabs(a) <= 1e-4) {
    const double a2 = a * a;
    c = 1.0 - a2 * (0.5 - a2 * (1.0 / 24.0));
    s = a * (1.0 - a2 * (1.0 / 6.0));
  } else {
    c = std::cos(a);
    s = std::sin(a);
  }
}

// The rigid rotation of a pair over one step, for vectors in its tangent plane (shear
// force, bending moment): the tilt taking the old unit normal n0 to the new one n (the
// smallest turn, about n0 x n), then a spin about n by the pair's mean spin times dt.
// Both are exact rotations, so stored vectors keep their length and their angle to the
// pair's body frame for any step (PFC turns them by the same two parts to first order;
// LAMMPS BPM and ESyS by quaternions of the grains).
struct PairRotation {
  double n[3];    // new normal
  double cs, sn;  // cos, sin of the spin angle
  double g[3];    // (sn (n0 x n) - cs (n0 + n)) / (1 + e), e = n0 . n = cos(tilt)
};

// The spin angle uses the axis halfway between n0 and n, (n0+n)/|n0+n|: that keeps the
// split of a rigid rotation into tilt and spin exact to second order (error 4x smaller
// per halving of dt, unit test BondObjectivity.RigidRotationObliqueSecondOrder).
BG_INLINE void pair_rotation(const double *n0, const double *n, const double *wmean, double dt,
                             PairRotation &R)
{
  double m[3], c[3];
  for (int q = 0; q < 3; ++q) {
    m[q] = n0[q] + n[q];
    R.n[q] = n[q];
  }
  cross3(n0, n, c);
  const double e = dot3(n0, n);  // > -1: a bond does not flip within one step
  // small tilt (t = 1 - e <= 1e-6, as in any DEM step): series instead of a division and a
  // square root, 1/(1+e) = (1 + t/2 + t^2/4)/2 and 1/|m| = 1/sqrt(2(1+e)) = (1 + t/4 +
  // 3t^2/32)/2, both to 1e-18 relative
  const double t = 1.0 - e;
  double inv1pe, inv_m;
  if (t <= 1e-6) {
    inv1pe = 0.5 * (1.0 + t * (0.5 + 0.25 * t));
    inv_m = 0.5 * (1.0 + t * (0.25 + 0.09375 * t));
  } else {
    inv1pe = 1.0 / (1.0 + e);
    inv_m = 1.0 / std::sqrt(2.0 * (1.0 + e));
  }
  cos_sin(dot3(wmean, m) * inv_m * dt, R.cs, R.sn);
  for (int q = 0; q < 3; ++q) R.g[q] = (R.sn * c[q] - R.cs * m[q]) * inv1pe;
}

// v <- Spin(n) Tilt(n0 -> n) v for v in the tangent plane of n0, as one linear map.
// Tilt: the smallest rotation is I - m m^T/(1+e) + 2 n n0^T (m = n0 + n); n0.v = 0
// leaves T v = v - m (n.v)/(1+e). Spin about n of a vector w in the plane of n:
// cos w + sin n x w. With n x m = n x n0 = -c: Spin T v = cos v + sin n x v + g (n.v).
// (A normal component that round-off left in v is not kept.)
BG_INLINE void rotate_pair(const PairRotation &R, double *v)
{
  double nv[3];
  cross3(R.n, v, nv);
  const double f = dot3(R.n, v);
  for (int q = 0; q < 3; ++q) v[q] = R.cs * v[q] + R.sn * nv[q] + f * R.g[q];
}

// Spin a tangential vector about n by the angle whose cos, sin are given (contact springs:
// their tilt is taken by rotate_into_plane).
BG_INLINE void spin_about(const double *n, double cs, double sn, double *v)
{
  double nv[3];
  cross3(n, v, nv);
  for (int q = 0; q < 3; ++q) v[q] = cs * v[q] + sn * nv[q];
}

// ---------------------------------------------------------------- pair kinematics
// Relative motion of b with respect to a at the contact point, which divides the
// centre distance in the ratio of the radii (la = d ra/(ra+rb) from a).
struct Kinematics {
  double n[3];      // unit normal a -> b
  double d;         // centre distance
  double la, lb;    // lever arms from a and b to the contact point
  double vn;        // normal relative velocity (separating > 0)
  double vt[3];     // tangential relative velocity of b at the contact point
  double wn;        // relative spin about n (twist rate)
  double ws[3];     // relative rotation rate perpendicular to n (bending rate)
  double wm[3];     // mean spin (wa + wb)/2: the pair's rigid rotation rate
};

// fa = ra / (ra + rb): the share of d on a's side (constant for a pair of grains)
BG_INLINE void kinematics_f(const double *xa, const double *xb, const double *va, const double *vb,
                            const double *wa, const double *wb, double fa, Kinematics &k)
{
  double r[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
  k.d = norm3(r);
  const double inv_d = 1.0 / k.d;
  for (int c = 0; c < 3; ++c) k.n[c] = r[c] * inv_d;
  k.la = k.d * fa;
  k.lb = k.d - k.la;
  // vrel = (vb + wb x (-lb n)) - (va + wa x (la n)) = (vb - va) - (la wa + lb wb) x n
  double wl[3], wxn[3], vrel[3];
  for (int c = 0; c < 3; ++c) wl[c] = k.la * wa[c] + k.lb * wb[c];
  cross3(wl, k.n, wxn);
  for (int c = 0; c < 3; ++c) vrel[c] = (vb[c] - va[c]) - wxn[c];
  k.vn = dot3(vrel, k.n);
  for (int c = 0; c < 3; ++c) k.vt[c] = vrel[c] - k.vn * k.n[c];
  double wrel[3] = {wb[0] - wa[0], wb[1] - wa[1], wb[2] - wa[2]};
  k.wn = dot3(wrel, k.n);
  for (int c = 0; c < 3; ++c) k.ws[c] = wrel[c] - k.wn * k.n[c];
  for (int c = 0; c < 3; ++c) k.wm[c] = 0.5 * (wa[c] + wb[c]);
}

BG_INLINE void kinematics(const double *xa, const double *xb, const double *va, const double *vb,
                          const double *wa, const double *wb, double ra, double rb, Kinematics &k)
{
  kinematics_f(xa, xb, va, vb, wa, wb, ra / (ra + rb), k);
}

// Force F_b and torques on a and b from a force acting at the contact point plus a
// pure couple M_b on b (-M_b on a). Angular momentum is conserved exactly:
// (x_b - x_a) x F_b + (la + lb)(-n) x F_b = 0 because la + lb = d.
BG_INLINE void torques(const Kinematics &k, const double *Fb, const double *Mb, double *Ta, double *Tb)
{
  // T_a = (la n) x (-F_b) - M_b,  T_b = (-lb n) x F_b + M_b
  double nF[3];
  cross3(k.n, Fb, nF);
  for (int c = 0; c < 3; ++c) {
    Ta[c] = -k.la * nF[c] - Mb[c];
    Tb[c] = -k.lb * nF[c] + Mb[c];
  }
}

// ---------------------------------------------------------------- contact model
enum ContactModel { HERTZ = 0, LINEAR = 1 };

struct ContactParams {
  int model;
  double Ystar, Gstar;  // Hertz: effective Young's and shear modulus [Pa]
  double kn, kt;        // linear: spring constants [N/m]
  double beta;          // damping from restitution: ln e / sqrt(ln^2 e + pi^2) (<= 0)
  double mu;            // Coulomb friction coefficient
  double mu_r;          // rolling resistance coefficient (0: none), unbonded contacts only
  // derived by contact_prepare(): dashpot gamma = cgn sqrt(a m*) (Hertz, a = contact
  // radius) or cgn sqrt(m*) (linear); the same with cgt for the tangential one
  double cgn, cgt;
};

// Fill the derived constants of p (call after setting model, Ystar, Gstar, kn, kt, beta).
inline void contact_prepare(ContactParams &p)
{
  if (p.model == HERTZ) {
    const double c = -2.0 * std::sqrt(5.0 / 6.0) * p.beta;
    p.cgn = c * std::sqrt(2.0 * p.Ystar);  // sqrt(Sn m*) = sqrt(2 Y* a m*)
    p.cgt = c * std::sqrt(8.0 * p.Gstar);  // sqrt(St m*) = sqrt(8 G* a m*)
  } else {
    p.cgn = -2.0 * p.beta * std::sqrt(p.kn);
    p.cgt = -2.0 * p.beta * std::sqrt(p.kt);
  }
}

// Effective moduli for two grains of the same material (E, nu), as in LIGGGHTS:
// Y* = E / (2 (1 - nu^2)),  G* = G / (2 (2 - nu)) with G = E / (2 (1 + nu)).
inline double ystar(double E, double nu) { return E / (2.0 * (1.0 - nu * nu)); }
inline double gstar(double E, double nu) { return E / (4.0 * (1.0 + nu) * (2.0 - nu)); }
inline double beta_from_restitution(double e)
{
  const double pi = 3.14159265358979323846;
  const double le = std::log(e);
  return le / std::sqrt(le * le + pi * pi);
}

struct ContactResult {
  double F[3];    // force on b
  double fn;      // normal force (>= 0)
  double energy;  // elastic energy (normal + tangential spring)
};

// Hertz-Mindlin (or linear) contact with Coulomb friction; shear[] is the
// tangential spring displacement of b, updated in place. Damping: normal and
// tangential dashpots of Tsuji type, 2 sqrt(5/6) |beta| sqrt(S m*) for Hertz,
// 2 |beta| sqrt(k m*) for linear springs; e = 1 gives none.
// R: the pair's rotation over the step when its previous normal is known (a bonded pair:
// the spring lies in the bond's stored frame, and turns exactly with it); NULL: the spring
// is projected into the new tangent plane and spun by the mean spin about n.
BG_INLINE void contact(const Kinematics &k, double overlap, double Reff, double meff, double dt,
                       const ContactParams &p, double *shear, ContactResult &out,
                       const PairRotation *R = 0)
{
  double kn, kt, gn, gt, fel;
  if (p.model == HERTZ) {
    const double a = std::sqrt(Reff * overlap);  // contact radius
    kn = 4.0 / 3.0 * p.Ystar * a;  // F = kn * overlap = 4/3 Y* sqrt(R) d^1.5
    kt = 8.0 * p.Gstar * a;        // St
    const double sam = std::sqrt(a * meff);
    gn = p.cgn * sam;
    gt = p.cgt * sam;
    fel = kn * overlap;
    out.energy = 0.4 * fel * overlap;  // integral of kn(d) d  =  2/5 F d
  } else {
    kn = p.kn;
    kt = p.kt;
    const double sm = std::sqrt(meff);
    gn = p.cgn * sm;
    gt = p.cgt * sm;
    fel = kn * overlap;
    out.energy = 0.5 * fel * overlap;
  }
  // the normal force never pulls (no cohesion outside bonds)
  double fn = fel - gn * k.vn;
  if (fn < 0.0) fn = 0.0;

  if (R) {
    rotate_pair(*R, shear);
  } else {
    rotate_into_plane(shear, k.n);
    // the pair's mean spin about n turns the spring with the pair (its tilt: above)
    double cs, sn;
    cos_sin(dot3(k.wm, k.n) * dt, cs, sn);
    spin_about(k.n, cs, sn, shear);
  }
  for (int c = 0; c < 3; ++c) shear[c] += k.vt[c] * dt;
  double ft[3];
  for (int c = 0; c < 3; ++c) ft[c] = -kt * shear[c] - gt * k.vt[c];
  const double ftsq = dot3(ft, ft);
  const double fcrit = p.mu * fn;
  if (ftsq > fcrit * fcrit) {
    // sliding: cap at the Coulomb limit; set the spring to what the capped force implies
    const double ftmag = std::sqrt(ftsq);
    const double s = (ftmag > 0.0) ? fcrit / ftmag : 0.0;
    for (int c = 0; c < 3; ++c) {
      ft[c] *= s;
      shear[c] = (kt > 0.0) ? -(ft[c] + gt * k.vt[c]) / kt : 0.0;
    }
  }
  const double s2 = dot3(shear, shear);
  out.energy += 0.5 * kt * s2;
  for (int c = 0; c < 3; ++c) out.F[c] = fn * k.n[c] + ft[c];
  out.fn = fn;
}

// Constant-torque rolling resistance: a couple of magnitude mu_r R* F_n against the
// relative rolling rate ws (rotation of b relative to a perpendicular to n), on b
// (-Mb on a); none while ws = 0. Dissipative only (no spring, no stored energy).
BG_INLINE void rolling_torque(const Kinematics &k, double mu_r, double Reff, double fn, double *Mb)
{
  const double wsq = dot3(k.ws, k.ws);
  if (wsq == 0.0 || fn <= 0.0) {
    Mb[0] = Mb[1] = Mb[2] = 0.0;
    return;
  }
  const double s = -mu_r * Reff * fn / std::sqrt(wsq);
  for (int c = 0; c < 3; ++c) Mb[c] = s * k.ws[c];
}

// ---------------------------------------------------------------- per-bond random numbers
// Strength scatter must give every bond the same value on any rank count and after any
// restart, without storing it: each bond's numbers are a hash of its two atom tags (in
// either order), the user's seed and a stream index (splitmix64 finaliser, Steele et al.
// 2014), not a generator whose state depends on the order in which ranks visit bonds.
inline unsigned long long mix64(unsigned long long z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// uniform in (0, 1), never 0 or 1: 53 random bits at the centre of their interval
inline double bond_uniform(long long tag_a, long long tag_b, long long seed, unsigned stream)
{
  const unsigned long long lo = static_cast<unsigned long long>(tag_a < tag_b ? tag_a : tag_b);
  const unsigned long long hi = static_cast<unsigned long long>(tag_a < tag_b ? tag_b : tag_a);
  unsigned long long h = mix64(static_cast<unsigned long long>(seed) ^ (0x5851f42d4c957f2dULL * stream));
  h = mix64(h ^ lo);
  h = mix64(h ^ (hi * 0x2545f4914f6cdd1dULL));
  return (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

enum StrengthDist { DIST_NONE = 0, DIST_NORMAL = 1, DIST_WEIBULL = 2 };

// One bond's strength drawn around `mean`; which = 0 (sigma_t) or 1 (coh) picks
// independent streams.
//  normal (PC04: mean and standard deviation sd), truncated at zero: a draw <= 0 is
//    redrawn from the next streams (Box-Muller), so sd/mean should stay below ~1/3 for
//    the truncation to leave mean and sd unchanged (P(draw <= 0) = 0.13% there);
//  Weibull with modulus m and the scale that keeps `mean` the mean: mean / Gamma(1 + 1/m).
inline double draw_strength(double mean, int dist, double sd, double m, long long tag_a, long long tag_b,
                            long long seed, int which)
{
  const double pi = 3.14159265358979323846;
  if (dist == DIST_NORMAL) {
    if (sd <= 0.0) return mean;
    for (unsigned k = 0; k < 64; ++k) {
      const unsigned st = 2u * (32u * static_cast<unsigned>(which) + k);
      const double u1 = bond_uniform(tag_a, tag_b, seed, st), u2 = bond_uniform(tag_a, tag_b, seed, st + 1);
      const double x = mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
      if (x > 0.0) return x;
    }
    return mean;  // 64 non-positive draws in a row: sd >> mean, an input the doc warns against
  }
  if (dist == DIST_WEIBULL) {
    const double u = bond_uniform(tag_a, tag_b, seed, 1000u + static_cast<unsigned>(which));
    return mean / std::tgamma(1.0 + 1.0 / m) * std::pow(-std::log(u), 1.0 / m);
  }
  return mean;
}

// ---------------------------------------------------------------- parallel bond
enum BondMode { BOND_NONE = 0, BOND_PARALLEL = 1, BOND_BRITTLE = 2 };
enum BreakMode { INTACT = 0, BROKEN_TENSION = 1, BROKEN_SHEAR = 2 };

struct BondParams {
  int mode;        // BondMode
  double lambda;   // bond radius multiplier: Rb = lambda min(ra, rb)
  double kn, ks;   // normal, shear stiffness per unit area [Pa/m]; kn < 0: from Eb
  double Eb;       // bond modulus [Pa] (kn = Eb / (ra + rb)) when kn is not given
  double kratio;   // kn / ks when ks is not given
  double sigma_t;  // tensile strength [Pa]
  double coh;      // cohesion [Pa]
  double tanphi;   // tan of the bond friction angle
  double damp;     // bond dashpots as a fraction of critical damping of each of the four modes
  double mcf = 1.0;  // moment contribution factor: share of |Mb|, |Mt| in the peak stresses (PFC's pb_mcf)
  // strength scatter (bond_strengths): sigma_t and coh are the means of the distribution
  int dist;        // StrengthDist
  double sd_t, sd_c;  // DIST_NORMAL: standard deviations of sigma_t and coh [Pa]
  double weibull_m;   // DIST_WEIBULL: Weibull modulus (shape), the same for both
};

// Geometry of a bond (PC04 eq. 3): radius, area, moments of inertia.
struct BondGeom {
  double R, A, I, J;  // I = pi R^4/4 (bending), J = pi R^4/2 (polar)
  double kn, ks;      // stiffness per unit area in use
};

inline void bond_geometry(const BondParams &p, double ra, double rb, BondGeom &g)
{
  const double pi = 3.14159265358979323846;
  g.R = p.lambda * (ra < rb ? ra : rb);
  g.A = pi * g.R * g.R;
  g.I = 0.25 * pi * g.R * g.R * g.R * g.R;
  g.J = 2.0 * g.I;
  g.kn = (p.kn > 0.0) ? p.kn : p.Eb / (ra + rb);
  g.ks = (p.ks > 0.0) ? p.ks : g.kn / p.kratio;
}

// Stored state of one bond (all on b, in the tag-ordered frame).
struct BondState {
  double L0;     // centre distance when the bond formed
  double Fs[3];  // shear force
  double Mt;     // twisting moment (scalar along n)
  double Mb[3];  // bending moment
  double n0[3];  // unit normal of the last step: the frame Fs and Mb were stored in
};

struct BondResult {
  double F[3];      // force on b (elastic + dashpot)
  double M[3];      // couple on b
  double sigma;     // largest tensile stress on the bond periphery [Pa] (PC04 eq. 5)
  double tau;       // largest shear stress [Pa] (PC04 eq. 5)
  double strength_s;// shear strength c - sigma_bar tan(phi) with sigma_bar tension positive
  double B;         // breaking measure max(sigma/sigma_t, tau/strength_s); break at B >= 1
  int mode;         // the mode that B came from (BROKEN_TENSION or BROKEN_SHEAR; INTACT: not evaluated)
  double energy;    // elastic energy stored in the bond
};

// Per-bond constants: everything of PC04 eq. 2-5 that depends only on the two grains
// (radii, masses) and the type-pair parameters. The adapter computes them when its bond
// list is built (each reneighbouring) instead of every step.
struct BondConst {
  double knA, ksA;   // normal, shear stiffness of the bond [N/m]
  double knI, ksJ;   // bending, twisting stiffness [N m]
  double cn, cs;     // normal, shear dashpots 2 damp sqrt(k A m*) [N s/m]
  double cb, ct;     // bending, twisting dashpots 2 damp sqrt(k I I*), 2 damp sqrt(k J I*) [N m s]
  double invA, R_I;  // 1/A and mcf R/I for the stresses of eq. 5 (mcf R/J = R_I / 2)
  double sigma_t, coh;  // this bond's strengths (the pair_coeff values, or drawn per bond)
};

// meff = ma mb/(ma+mb) and Ieff = Ia Ib/(Ia+Ib) (Ia = 2/5 ma ra^2): each dashpot is
// `damp` times the critical damping of its own two-grain mode. Normal and shear act on
// the relative translation (reduced mass m*), bending and twisting on the relative
// rotation (reduced inertia I*); exact for the axial, twisting and (equal grains)
// bending modes of a pair, which do not couple to the others.
inline void bond_prepare(const BondParams &p, const BondGeom &g, double meff, double Ieff, BondConst &c)
{
  c.knA = g.kn * g.A;
  c.ksA = g.ks * g.A;
  c.knI = g.kn * g.I;
  c.ksJ = g.ks * g.J;
  c.cn = 2.0 * p.damp * std::sqrt(c.knA * meff);
  c.cs = 2.0 * p.damp * std::sqrt(c.ksA * meff);
  c.cb = 2.0 * p.damp * std::sqrt(c.knI * Ieff);
  c.ct = 2.0 * p.damp * std::sqrt(c.ksJ * Ieff);
  c.invA = 1.0 / g.A;
  c.R_I = p.mcf * (g.R / g.I);
  c.sigma_t = p.sigma_t;
  c.coh = p.coh;
}

// reduced rotational inertia of two solid spheres
inline double reduced_inertia(double ma, double ra, double mb, double rb)
{
  const double Ia = 0.4 * ma * ra * ra, Ib = 0.4 * mb * rb * rb;
  return Ia * Ib / (Ia + Ib);
}

inline void bond_prepare(const BondParams &p, double ra, double rb, double ma, double mb, BondConst &c)
{
  BondGeom g;
  bond_geometry(p, ra, rb, g);
  bond_prepare(p, g, ma * mb / (ma + mb), reduced_inertia(ma, ra, mb, rb), c);
}

// Elastic energy stored in a bond (what a break releases): normal, shear, twist, bending.
inline double bond_energy(const BondConst &c, const BondState &s, double d)
{
  const double fn = c.knA * (d - s.L0);
  return 0.5 * fn * fn / c.knA + 0.5 * dot3(s.Fs, s.Fs) / c.ksA + 0.5 * s.Mt * s.Mt / c.ksJ +
         0.5 * dot3(s.Mb, s.Mb) / c.knI;
}

// Advance one bond by one step (PC04 eq. 2-4): the normal force follows the
// total stretch (equal to the increments for a straight bond, and free of drift),
// shear force, twisting and bending moments are incremental in the rotating frame:
// the stored Fs and Mb first turn with the pair (tilt of n and mean spin about it,
// pair_rotation), then take this step's increments.
// energy = false skips the elastic energy (out.energy = 0): only needed for compute pe.
// exact = false: sigma, tau and B are evaluated only for a bond that may break; for
// the others out.B = 0 (B < 1 for certain), out.sigma = out.tau = 0, out.mode = INTACT.
// The bond's rotation over this step (from its stored normal to the current one); the
// stored normal becomes the current one. Call once per step, before contact and bond_step.
BG_INLINE void bond_rotation(const Kinematics &k, double dt, BondState &s, PairRotation &R)
{
  pair_rotation(s.n0, k.n, k.wm, dt, R);
  for (int q = 0; q < 3; ++q) s.n0[q] = k.n[q];
}

BG_INLINE void bond_step(const Kinematics &k, const PairRotation &R, const BondConst &c, const BondParams &p,
                         double dt, BondState &s, BondResult &out, bool energy = true, bool exact = true)
{
  const double stretch = k.d - s.L0;     // > 0 in tension
  const double fn_el = -c.knA * stretch;  // along n, on b
  rotate_pair(R, s.Fs);
  const double ksAdt = c.ksA * dt;
  for (int q = 0; q < 3; ++q) s.Fs[q] -= ksAdt * k.vt[q];
  if (p.mode == BOND_PARALLEL) {
    rotate_pair(R, s.Mb);
    s.Mt -= c.ksJ * k.wn * dt;
    const double knIdt = c.knI * dt;
    for (int q = 0; q < 3; ++q) s.Mb[q] -= knIdt * k.ws[q];
  } else {
    s.Mt = 0.0;
    s.Mb[0] = s.Mb[1] = s.Mb[2] = 0.0;
  }
  // dashpots on all four modes (not stored, not part of the strength check)
  const double fn = fn_el - c.cn * k.vn;
  const double mt = (p.mode == BOND_PARALLEL) ? s.Mt - c.ct * k.wn : 0.0;
  const double cb = (p.mode == BOND_PARALLEL) ? c.cb : 0.0;
  for (int q = 0; q < 3; ++q) {
    out.F[q] = fn * k.n[q] + s.Fs[q] - c.cs * k.vt[q];
    out.M[q] = mt * k.n[q] + s.Mb[q] - cb * k.ws[q];
  }

  const double Fs_sq = dot3(s.Fs, s.Fs);
  const double Mb_sq = dot3(s.Mb, s.Mb);
  out.energy = energy ? 0.5 * fn_el * fn_el / c.knA + 0.5 * Fs_sq / c.ksA + 0.5 * s.Mt * s.Mt / c.ksJ +
                            0.5 * Mb_sq / c.knI
                      : 0.0;

  // PC04 eq. 5: sigma_max = -Fn/A + mcf |Mb| R / I, tau_max = |Fs|/A + mcf |Mt| R / J
  const double sigma_bar = -fn_el * c.invA;  // mean normal stress, tension > 0
  out.strength_s = c.coh - sigma_bar * p.tanphi;
  if (!exact) {
    // Most bonds are far from breaking: decide that without square roots or divisions
    // (squared comparisons, with a relative margin of 1e-9 for rounding); only a bond
    // that may reach B >= 1 gets the exact measure below.
    const double m = 1.0 - 1e-9;
    const double ts = m * c.sigma_t - sigma_bar;  // |Mb| R/I must reach this in tension
    const bool tension = ts <= 0.0 || Mb_sq * c.R_I * c.R_I >= ts * ts;
    bool shear = out.strength_s <= 0.0;
    if (!shear) {
      const double tt = m * out.strength_s - std::fabs(s.Mt) * (0.5 * c.R_I);  // |Fs|/A must reach this
      shear = tt <= 0.0 || Fs_sq * c.invA * c.invA >= tt * tt;
    }
    if (!tension && !shear) {
      out.sigma = out.tau = 0.0;  // not evaluated
      out.B = 0.0;
      out.mode = INTACT;
      return;
    }
  }
  const double Fs_mag = std::sqrt(Fs_sq);
  const double Mb_mag = std::sqrt(Mb_sq);
  out.sigma = sigma_bar + Mb_mag * c.R_I;
  out.tau = Fs_mag * c.invA + std::fabs(s.Mt) * (0.5 * c.R_I);
  const double Bt = out.sigma / c.sigma_t;
  double Bs;
  if (out.strength_s > 0.0)
    Bs = out.tau / out.strength_s;
  else
    Bs = (out.tau > 0.0) ? HUGE_VAL : 0.0;  // tension took all shear strength
  if (Bt >= Bs) {
    out.B = Bt;
    out.mode = BROKEN_TENSION;
  } else {
    out.B = Bs;
    out.mode = BROKEN_SHEAR;
  }
}

// bond_step with its own rotation (a bond without a contact beside it)
BG_INLINE void bond_step(const Kinematics &k, const BondConst &c, const BondParams &p, double dt, BondState &s,
                         BondResult &out, bool energy = true, bool exact = true)
{
  PairRotation R;
  bond_rotation(k, dt, s, R);
  bond_step(k, R, c, p, dt, s, out, energy, exact);
}

}  // namespace BondGran

#endif
