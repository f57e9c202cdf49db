// GoogleTest on bond_gran_kernel.h (no LIGGGHTS): objectivity of the stored bond
// state under rigid rotation of the pair, and of the contact spring.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bond_gran_kernel.h"

using namespace BondGran;

namespace {
const double PI = 3.14159265358979323846;

// rotation matrix about unit axis u by angle a
void rotmat(const double *u, double a, double R[3][3])
{
  const double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
  R[0][0] = c + u[0] * u[0] * t;        R[0][1] = u[0] * u[1] * t - u[2] * s; R[0][2] = u[0] * u[2] * t + u[1] * s;
  R[1][0] = u[1] * u[0] * t + u[2] * s; R[1][1] = c + u[1] * u[1] * t;        R[1][2] = u[1] * u[2] * t - u[0] * s;
  R[2][0] = u[2] * u[0] * t - u[1] * s; R[2][1] = u[2] * u[1] * t + u[0] * s; R[2][2] = c + u[2] * u[2] * t;
}
void matvec(const double R[3][3], const double *v, double *w)
{
  for (int i = 0; i < 3; ++i) w[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
}
void mattvec(const double R[3][3], const double *v, double *w)  // R^T v: lab -> body frame
{
  for (int i = 0; i < 3; ++i) w[i] = R[0][i] * v[0] + R[1][i] * v[1] + R[2][i] * v[2];
}
double dist3(const double *a, const double *b)
{
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return norm3(d);
}

struct Pair {
  double ra = 1e-3, rb = 0.8e-3, ma = 1e-5, mb = 0.6e-5;
  double xa0[3] = {0.0, 0.0, 0.0}, xb0[3] = {1.8e-3, 0.0, 0.0};  // body-frame positions
  BondParams p;
  BondConst c;
  BondState s;
  Pair()
  {
    p.mode = BOND_PARALLEL;
    p.lambda = 1.0;
    p.kn = 5e12;
    p.ks = 2e12;
    p.Eb = p.kratio = 0.0;
    p.sigma_t = 1e30;  // never breaks here
    p.coh = 1e30;
    p.tanphi = 0.5;
    p.damp = 0.3;  // dashpots present, but a rigid motion has no relative velocity
    bond_prepare(p, ra, rb, ma, mb, c);
    s.L0 = dist3(xa0, xb0);
    // built-up shear force and bending moment in the tangent plane of n = e_x, and a twist
    s.Fs[0] = 0.0; s.Fs[1] = 3.0; s.Fs[2] = -1.5;
    s.Mb[0] = 0.0; s.Mb[1] = -2e-3; s.Mb[2] = 4e-3;
    s.Mt = 1e-3;
    s.n0[0] = 1.0; s.n0[1] = s.n0[2] = 0.0;
  }
};

// Rotate the pair rigidly by `angle` about the unit axis u through point p0 in nsteps
// steps (exact positions, v = Omega x (x - p0), omega = Omega on both grains, as
// `fix move rotate` gives them), calling bond_step every step. Returns the largest
// relative deviation of Fs, Mb (and the force/couple output) in the body frame.
double rigid_rotation_error(const double *u, const double *p0, double angle, int nsteps, double *Mt_out = 0)
{
  Pair P;
  const double Fs0[3] = {P.s.Fs[0], P.s.Fs[1], P.s.Fs[2]}, Mb0[3] = {P.s.Mb[0], P.s.Mb[1], P.s.Mb[2]};
  const double T = 1e-3, dt = T / nsteps, W = angle / T;
  const double Om[3] = {W * u[0], W * u[1], W * u[2]};
  double err = 0.0;
  for (int n = 1; n <= nsteps; ++n) {
    double R[3][3];
    rotmat(u, W * n * dt, R);
    double xa[3], xb[3], va[3], vb[3], ra[3], rb[3];
    for (int q = 0; q < 3; ++q) {
      ra[q] = P.xa0[q] - p0[q];
      rb[q] = P.xb0[q] - p0[q];
    }
    double Ra[3], Rb[3];
    matvec(R, ra, Ra);
    matvec(R, rb, Rb);
    for (int q = 0; q < 3; ++q) {
      xa[q] = p0[q] + Ra[q];
      xb[q] = p0[q] + Rb[q];
    }
    cross3(Om, Ra, va);
    cross3(Om, Rb, vb);
    Kinematics k;
    kinematics(xa, xb, va, vb, Om, Om, P.ra, P.rb, k);
    BondResult out;
    bond_step(k, P.c, P.p, dt, P.s, out);
    if (n == nsteps) {
      double fs[3], mb[3], F[3], M[3];
      mattvec(R, P.s.Fs, fs);
      mattvec(R, P.s.Mb, mb);
      mattvec(R, out.F, F);
      mattvec(R, out.M, M);
      const double Mref[3] = {Mb0[0] + P.s.Mt, Mb0[1], Mb0[2]};  // Mt along n = e_x in the body
      err = std::max(dist3(fs, Fs0) / norm3(Fs0), dist3(mb, Mb0) / norm3(Mb0));
      err = std::max(err, dist3(F, Fs0) / norm3(Fs0));  // no stretch: F = Fs
      err = std::max(err, dist3(M, Mref) / norm3(Mref));
      if (Mt_out) *Mt_out = P.s.Mt;
    }
  }
  return err;
}
}  // namespace

// 90 degrees about the bond axis: only the mean spin turns the pair; a projection into
// the tangent plane alone would leave Fs and Mb behind in the lab frame (error ~1.4).
TEST(BondObjectivity, RigidSpinAboutBondAxis)
{
  const double u[3] = {1.0, 0.0, 0.0}, p0[3] = {0.9e-3, 0.0, 0.0};
  double Mt = 0.0;
  const double err = rigid_rotation_error(u, p0, 0.5 * PI, 1000, &Mt);
  EXPECT_LT(err, 1e-6);
  EXPECT_NEAR(Mt, 1e-3, 1e-15);  // no relative twist
  // and through an axis parallel to the bond but off it (grains moving on circles)
  const double p1[3] = {0.3e-3, 2e-3, -1e-3};
  EXPECT_LT(rigid_rotation_error(u, p1, 0.5 * PI, 1000), 1e-6);
}

// 90 degrees about an axis perpendicular to the bond: n turns, the tilt carries Fs and Mb.
TEST(BondObjectivity, RigidRotationPerpendicular)
{
  const double uz[3] = {0.0, 0.0, 1.0}, uy[3] = {0.0, 1.0, 0.0}, p0[3] = {0.9e-3, 0.0, 0.0};
  EXPECT_LT(rigid_rotation_error(uz, p0, 0.5 * PI, 1000), 1e-6);
  EXPECT_LT(rigid_rotation_error(uy, p0, 0.5 * PI, 1000), 1e-6);
  // in a few large steps too (each step's tilt is an exact rotation, not a projection)
  EXPECT_LT(rigid_rotation_error(uz, p0, 0.5 * PI, 3), 1e-12);
}

// An oblique axis mixes tilt and spin within each step; the split is second-order:
// the error falls 4x per halving of the step.
TEST(BondObjectivity, RigidRotationObliqueSecondOrder)
{
  double u[3] = {1.0, 2.0, 3.0};
  const double nu = norm3(u);
  for (double &q : u) q /= nu;
  const double p0[3] = {0.2e-3, -0.5e-3, 0.4e-3};
  const double e1 = rigid_rotation_error(u, p0, 0.5 * PI, 250);
  const double e2 = rigid_rotation_error(u, p0, 0.5 * PI, 500);
  const double e3 = rigid_rotation_error(u, p0, 0.5 * PI, 1000);
  printf("oblique axis: errors %.3e %.3e %.3e (250, 500, 1000 steps)\n", e1, e2, e3);
  EXPECT_LT(e3, 1e-6);
  EXPECT_NEAR(e1 / e2, 4.0, 0.4);
  EXPECT_NEAR(e2 / e3, 4.0, 0.4);
}

// A contact spring turns with the pair's spin about n as well.
TEST(ContactObjectivity, SpringTurnsWithSpin)
{
  ContactParams cp;
  cp.model = LINEAR;
  cp.kn = 1e6;
  cp.kt = 5e5;
  cp.beta = 0.0;
  cp.mu = 10.0;  // no sliding
  cp.mu_r = 0.0;
  cp.Ystar = cp.Gstar = 0.0;
  contact_prepare(cp);
  const double xa[3] = {0, 0, 0}, xb[3] = {1.9e-3, 0, 0}, v0[3] = {0, 0, 0};
  double shear[3] = {0.0, 2e-6, 1e-6};
  const double s0[3] = {shear[0], shear[1], shear[2]};
  const int N = 1000;
  const double T = 1e-3, dt = T / N, W = 0.5 * PI / T;
  const double Om[3] = {W, 0.0, 0.0};
  for (int n = 0; n < N; ++n) {
    Kinematics k;
    kinematics(xa, xb, v0, v0, Om, Om, 1e-3, 1e-3, k);
    ContactResult cr;
    contact(k, 1e-4, 0.5e-3, 1e-5, dt, cp, shear, cr);
  }
  // body frame after +90 degrees about x: (y, z) -> (z, -y) in body coordinates
  const double body[3] = {shear[0], shear[2], -shear[1]};
  EXPECT_LT(dist3(body, s0) / norm3(s0), 1e-9);
}

// ---------------------------------------------------------------- strength scatter
namespace {
struct Moments {
  double mean, sd, skew;
};
Moments sample(int dist, double mean, double par, long long seed, int which, int N)
{
  double s1 = 0, s2 = 0, s3 = 0;
  std::vector<double> v(N);
  for (int i = 0; i < N; ++i) {
    // bonds of a chain and of a lattice-like pattern of tags
    const long long a = 1 + i, b = 2 + i + (i % 7) * 1000;
    v[i] = draw_strength(mean, dist, dist == DIST_NORMAL ? par : 0.0, par, a, b, seed, which);
    s1 += v[i];
  }
  const double m = s1 / N;
  for (double x : v) {
    s2 += (x - m) * (x - m);
    s3 += (x - m) * (x - m) * (x - m);
  }
  const double sd = std::sqrt(s2 / (N - 1));
  return {m, sd, s3 / N / (sd * sd * sd)};
}
}  // namespace

// PC04's normal scatter: mean and standard deviation of 2e5 draws within 5 standard errors
TEST(StrengthScatter, NormalMoments)
{
  const int N = 200000;
  const Moments t = sample(DIST_NORMAL, 2e7, 4e6, 11, 0, N);
  EXPECT_NEAR(t.mean, 2e7, 5 * 4e6 / std::sqrt(N));
  EXPECT_NEAR(t.sd, 4e6, 5 * 4e6 / std::sqrt(2.0 * N));
  EXPECT_NEAR(t.skew, 0.0, 5 * std::sqrt(6.0 / N));
}

TEST(StrengthScatter, WeibullMoments)
{
  const int N = 200000;
  for (double m : {3.0, 8.0}) {
    const double lam = 2e7 / std::tgamma(1 + 1 / m);
    const double g1 = std::tgamma(1 + 1 / m), g2 = std::tgamma(1 + 2 / m), g3 = std::tgamma(1 + 3 / m);
    const double sd = lam * std::sqrt(g2 - g1 * g1);
    const double skew = (g3 - 3 * g1 * g2 + 2 * g1 * g1 * g1) / std::pow(g2 - g1 * g1, 1.5);
    const Moments t = sample(DIST_WEIBULL, 2e7, m, 3, 1, N);
    EXPECT_NEAR(t.mean, 2e7, 5 * sd / std::sqrt(N)) << "m = " << m;
    EXPECT_NEAR(t.sd, sd, 5 * sd / std::sqrt(N)) << "m = " << m;  // generous SE of sd (kurtosis < 4)
    EXPECT_NEAR(t.skew, skew, 0.05) << "m = " << m;
  }
}

// Kolmogorov-Smirnov distance of 1e5 Weibull draws to the Weibull CDF below the 0.1% critical value
TEST(StrengthScatter, WeibullDistribution)
{
  const int N = 100000;
  const double m = 5.0, lam = 2e7 / std::tgamma(1 + 1 / m);
  std::vector<double> v(N);
  for (int i = 0; i < N; ++i) v[i] = draw_strength(2e7, DIST_WEIBULL, 0.0, m, 5 + i, 100000000 + 3 * i, 99, 0);
  std::sort(v.begin(), v.end());
  double D = 0.0;
  for (int i = 0; i < N; ++i) {
    const double F = 1.0 - std::exp(-std::pow(v[i] / lam, m));
    D = std::max(D, std::max(std::fabs(F - double(i) / N), std::fabs(F - double(i + 1) / N)));
  }
  EXPECT_LT(D, 1.95 / std::sqrt(N));
}

// the same bond gets the same numbers whichever end asks; seed and stream change them;
// sigma_t and coh are uncorrelated; a wide normal is truncated at zero
TEST(StrengthScatter, DeterministicAndIndependent)
{
  EXPECT_EQ(draw_strength(2e7, DIST_NORMAL, 5e6, 0, 17, 42, 5, 0), draw_strength(2e7, DIST_NORMAL, 5e6, 0, 42, 17, 5, 0));
  EXPECT_NE(draw_strength(2e7, DIST_NORMAL, 5e6, 0, 17, 42, 5, 0), draw_strength(2e7, DIST_NORMAL, 5e6, 0, 17, 42, 6, 0));
  EXPECT_NE(draw_strength(2e7, DIST_NORMAL, 5e6, 0, 17, 42, 5, 0), draw_strength(2e7, DIST_NORMAL, 5e6, 0, 17, 42, 5, 1));
  EXPECT_EQ(draw_strength(2e7, DIST_NONE, 5e6, 0, 17, 42, 5, 0), 2e7);
  const int N = 100000;
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, minv = 1e300;
  for (int i = 0; i < N; ++i) {
    const double a = draw_strength(1.0, DIST_NORMAL, 1.0, 0, i + 1, i + 2, 1, 0);
    const double b = draw_strength(1.0, DIST_NORMAL, 1.0, 0, i + 1, i + 2, 1, 1);
    sa += a; sb += b; saa += a * a; sbb += b * b; sab += a * b;
    minv = std::min(minv, std::min(a, b));
  }
  const double r = (sab / N - sa / N * sb / N) /
                   std::sqrt((saa / N - sa * sa / N / N) * (sbb / N - sb * sb / N / N));
  EXPECT_LT(std::fabs(r), 5.0 / std::sqrt(N));
  EXPECT_GT(minv, 0.0);  // sd = mean: truncated normal, redrawn below zero
}

// The moment contribution factor scales the moments' share of the peak stresses (PC04
// eq. 5): at rest with no stretch and no shear force, sigma = mcf |Mb| R/I and
// tau = mcf |Mt| R/J exactly; the quick screen (exact = false) keeps the same decision.
TEST(MomentContribution, ScalesPeakStresses)
{
  for (double mcf : {1.0, 0.5, 0.0}) {
    Pair P;
    P.p.sigma_t = 1e7;
    P.p.coh = 3e7;
    P.p.tanphi = 0.0;
    P.p.mcf = mcf;
    bond_prepare(P.p, P.ra, P.rb, P.ma, P.mb, P.c);
    const double R = P.rb, I = 0.25 * PI * R * R * R * R, J = 2.0 * I;
    // bending stress 1.5 sigma_t at mcf 1; twisting stress 0.5 coh; no shear force
    P.s.Fs[0] = P.s.Fs[1] = P.s.Fs[2] = 0.0;
    P.s.Mb[0] = 0.0; P.s.Mb[1] = 0.6 * 1.5e7 * I / R; P.s.Mb[2] = -0.8 * 1.5e7 * I / R;
    P.s.Mt = 0.5 * 3e7 * J / R;
    BondState s0 = P.s;
    const double zero[3] = {0.0, 0.0, 0.0};
    Kinematics k;
    kinematics(P.xa0, P.xb0, zero, zero, zero, zero, P.ra, P.rb, k);
    BondResult ex, quick;
    bond_step(k, P.c, P.p, 1e-9, P.s, ex, true, true);
    EXPECT_NEAR(ex.sigma, mcf * 1.5e7, 1e-9 * 1.5e7) << "mcf " << mcf;
    EXPECT_NEAR(ex.tau, mcf * 1.5e7, 1e-9 * 1.5e7) << "mcf " << mcf;
    EXPECT_NEAR(ex.B, mcf * 1.5, 1e-9) << "mcf " << mcf;
    EXPECT_EQ(ex.mode, BROKEN_TENSION);
    P.s = s0;
    bond_step(k, P.c, P.p, 1e-9, P.s, quick, true, false);
    EXPECT_EQ(quick.B >= 1.0, ex.B >= 1.0) << "mcf " << mcf;
    if (mcf == 1.0) EXPECT_NEAR(quick.B, 1.5, 1e-9);
    // the moments themselves act in full: mcf only enters the strength check
    for (int q = 0; q < 3; ++q) EXPECT_NEAR(ex.M[q], s0.Mb[q] + s0.Mt * k.n[q], 1e-12 * std::fabs(s0.Mt));
  }
}
