// force adjoint (sp_sweeps.h: half_adjoint_force): the fluid force as the transpose of the
// strain measure. Checked without a host on dense random packs with free faces, periodic
// ghosts and wall images, water (K_f 2.2e9), MPa pressures:
// - virtual work: the force's work over any small displacement (grains and walls) equals
//   the pressure's work on the volume change the strain measure reads;
// - the undrained coupling stiffness is symmetric and negative semi-definite (no mode can
//   draw energy from the coupling), where the difference gradient's is neither;
// - what it costs: a uniform pressure in a disordered interior pushes single grains.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sp_testpack.h"

using namespace PoreSP;
using namespace PoreSPTest;

namespace {

Params water(const TestPack &p, double hod, bool adjoint)
{
  Params P;
  P.h = hod * p.mean_diameter();
  P.n0 = 0.15;
  P.Kf = 2.2e9;
  P.k0 = 1e-30;
  P.mode = MODE_UNDRAINED;
  P.adjoint = adjoint;
  return P;
}

// the planes z = lo and z = hi as walls of the frame, moved by du
void add_walls(const TestPack &p, Frame &f, double du_lo, double du_hi)
{
  f.walls = {Plane{2, p.lo[2], du_lo}, Plane{2, p.hi[2], du_hi}};
  const double A = (p.hi[0] - p.lo[0]) * (p.hi[1] - p.lo[1]);
  f.wall_area = {A, A};
}

struct Work {
  double force, pressure, scale;  // sum F.dx (+ walls), sum q deps, sum |q deps|
};

// The two works of one displacement dx (grains) and du (walls) from a state at p.
Work virtual_work(TestPack p, const Params &P, const std::vector<double> &pfield, const std::vector<double> &dx,
                  bool walls, const double du[2])
{
  Update up(P);
  Frame f = p.frame(2.0 * P.h);
  if (walls) add_walls(p, f, 0.0, 0.0);
  for (int i = 0; i < p.n(); ++i) p.store[i][COL_P] = pfield[i];
  EXPECT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  std::vector<double> F(3 * p.n()), q(p.n()), e0(p.n());
  for (int i = 0; i < p.n(); ++i) {
    for (int d = 0; d < 3; ++d) F[3 * i + d] = p.store[i][COL_FX + d];
    q[i] = P.alpha * p.store[i][COL_OMEGA] * (p.store[i][COL_P] - P.p_ref);
    e0[i] = p.store[i][COL_EPSV];
  }
  const std::vector<double> Fw = up.wall_adjoint_force();
  Work w{0.0, 0.0, 0.0};
  for (size_t k = 0; k < dx.size(); ++k) {
    p.x[k] += dx[k];
    w.force += F[k] * dx[k];
  }
  // the walls' work: the adjoint force, or the gradient form's push (p_w - p_ref) A outward
  if (walls) {
    const double A = f.wall_area[0];
    const double F0 = P.adjoint ? Fw[0] : -(up.wall_pressure()[0] - P.p_ref) * A;
    const double F1 = P.adjoint ? Fw[1] : (up.wall_pressure()[1] - P.p_ref) * A;
    w.force += F0 * du[0] + F1 * du[1];
  }
  f = p.frame(2.0 * P.h);
  if (walls) add_walls(p, f, du[0], du[1]);
  EXPECT_EQ(up.advance(f, p.rows.data(), 1e-9, p.comm).code, Status::OK);
  for (int i = 0; i < p.n(); ++i) {
    const double t = q[i] * (p.store[i][COL_EPSV] - e0[i]);
    w.pressure += t;
    w.scale += std::fabs(t);
  }
  return w;
}

}  // namespace

// Sum F.dx + sum F_w du_w = sum q deps to first order in the displacement (relative to
// the sum of the magnitudes: 1e-5; steps of 1e-6 d leave a second-order remainder of a
// few 1e-6, a thousandth of that at 1e-3 d) for random grain and wall moves, on a free pack, with walls, and with periodic
// ghosts (the ghost rows' terms), for a pressure field with grain-scale noise. The
// difference gradient misses by more than 1e-3 on the same moves.
TEST(Adjoint, VirtualWorkExact)
{
  const int per[3] = {1, 1, 0};
  for (int variant = 0; variant < 3; ++variant) {
    const TestPack base = random_pack(1200, 0.4e-3, 0.58, 17, variant == 2 ? per : nullptr);
    const double d = base.mean_diameter();
    std::mt19937 rng(5 + variant);
    std::normal_distribution<double> N(0.0, 1.0);
    std::vector<double> pf(base.n()), dx(3 * base.n());
    for (int i = 0; i < base.n(); ++i) pf[i] = 5e6 + 1e9 * base.x[3 * i + 2] + 1e6 * N(rng);
    for (double &v : dx) v = 1e-6 * d * N(rng);
    const bool walls = variant >= 1;
    const double du[2] = {2e-6 * d, -1e-6 * d};
    for (double hod : {1.2, 1.5}) {
      const Work a = virtual_work(base, water(base, hod, true), pf, dx, walls, du);
      const Work g = virtual_work(base, water(base, hod, false), pf, dx, walls, du);
      const double ra = (a.force - a.pressure) / a.scale, rg = (g.force - g.pressure) / g.scale;
      std::printf("variant %d h/d %.1f: (W_F - W_p)/sum|W_p|: adjoint %.2e, gradient %.2e\n", variant, hod, ra, rg);
      EXPECT_LT(std::fabs(ra), 1e-5) << "variant " << variant << " h/d " << hod;
      EXPECT_GT(std::fabs(rg), 1e-3) << "variant " << variant << " h/d " << hod;
    }
  }
}

// The undrained coupling stiffness K = dF/dx (finite differences, every coordinate of a
// 150-grain free pack between two walls, at p = p_ref so that no pre-stress enters):
// symmetric to 1e-4 and negative semi-definite (a Cholesky factorisation of -K + 1e-6 max|K|
// exists). The difference gradient: asymmetric by more than 10% (measured 24% on a free
// 250-grain pack, with eigenvalues of positive real part up to 1e5 N/m and imaginary parts
// up to 1.4e5 N/m: growing oscillations of a soft skeleton).
TEST(Adjoint, UndrainedStiffnessSymmetric)
{
  const TestPack base = random_pack(150, 0.4e-3, 0.58, 23);
  const int n = 3 * base.n();
  for (int adj = 1; adj >= 0; --adj) {
    const Params P = water(base, 1.2, adj == 1);
    const double del = 1e-9;
    std::vector<double> K(static_cast<size_t>(n) * n), F0(n);
    for (int c = 0; c < n; ++c) {
      TestPack p = base;
      Update up(P);
      Frame f = p.frame(2.0 * P.h);
      add_walls(p, f, 0.0, 0.0);
      ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
      if (c == 0)
        for (int k = 0; k < p.n(); ++k)
          for (int d = 0; d < 3; ++d) F0[3 * k + d] = p.store[k][COL_FX + d];
      p.x[c] += del;
      f = p.frame(2.0 * P.h);
      add_walls(p, f, 0.0, 0.0);
      ASSERT_EQ(up.advance(f, p.rows.data(), 1e-9, p.comm).code, Status::OK);
      for (int k = 0; k < p.n(); ++k)
        for (int d = 0; d < 3; ++d) K[static_cast<size_t>(3 * k + d) * n + c] = (p.store[k][COL_FX + d] - F0[3 * k + d]) / del;
    }
    double sym = 0.0, asym = 0.0, kmax = 0.0;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const double a = K[static_cast<size_t>(r) * n + c], b = K[static_cast<size_t>(c) * n + r];
        sym += 0.25 * (a + b) * (a + b);
        asym += 0.25 * (a - b) * (a - b);
        kmax = std::max(kmax, std::fabs(a));
      }
    const double ratio = std::sqrt(asym / sym);
    // Cholesky of A = -(K + K^T)/2 + 1e-6 kmax I
    std::vector<double> A(static_cast<size_t>(n) * n);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c)
        A[static_cast<size_t>(r) * n + c] =
            -0.5 * (K[static_cast<size_t>(r) * n + c] + K[static_cast<size_t>(c) * n + r]) + (r == c ? 1e-5 * kmax : 0.0);
    bool spd = true;
    for (int j = 0; j < n && spd; ++j) {
      double s = A[static_cast<size_t>(j) * n + j];
      for (int k = 0; k < j; ++k) s -= A[static_cast<size_t>(j) * n + k] * A[static_cast<size_t>(j) * n + k];
      if (!(s > 0.0)) { spd = false; break; }
      const double l = std::sqrt(s);
      A[static_cast<size_t>(j) * n + j] = l;
      for (int i = j + 1; i < n; ++i) {
        double t = A[static_cast<size_t>(i) * n + j];
        for (int k = 0; k < j; ++k) t -= A[static_cast<size_t>(i) * n + k] * A[static_cast<size_t>(j) * n + k];
        A[static_cast<size_t>(i) * n + j] = t / l;
      }
    }
    std::printf("%s: |asym K| / |sym K| %.3g, max |K| %.3g N/m, -K semi-definite: %s\n", adj ? "adjoint" : "gradient",
                ratio, kmax, spd ? "yes" : "no");
    if (adj) {
      EXPECT_LT(ratio, 1e-4);
      EXPECT_TRUE(spd);
    } else {
      EXPECT_GT(ratio, 0.1);
    }
  }
}

// The price: the strain measure of a disordered pack reads a volume change when a single
// grain moves, so a uniform pressure above p_ref pushes single grains (the gradient form
// pushes none). On a periodic pack (no surface) at 5 MPa the net force is zero (round-off)
// and the per-grain force falls as the kernel widens; measured rms |F| / (p pi r^2) 0.19,
// 0.10, 0.044 at h/d 1.2, 1.5, 2.0. A rig at a back pressure sets p_ref to it.
TEST(Adjoint, UniformPressureGrainForces)
{
  const int per[3] = {1, 1, 1};
  const TestPack base = random_pack(1500, 0.4e-3, 0.6, 11, per);
  double last = 1e300;
  for (double hod : {1.2, 1.5, 2.0}) {
    TestPack p = base;
    const Params P = water(p, hod, true);
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    p.set_all(COL_P, 5e6);
    ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
    double s2 = 0.0, net[3] = {0, 0, 0}, fabs_sum = 0.0;
    for (int i = 0; i < p.n(); ++i) {
      double F2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        F2 += p.store[i][COL_FX + d] * p.store[i][COL_FX + d];
        net[d] += p.store[i][COL_FX + d];
      }
      fabs_sum += std::sqrt(F2);
      const double rel = std::sqrt(F2) / (5e6 * M_PI * p.r[i] * p.r[i]);
      s2 += rel * rel;
    }
    const double rms = std::sqrt(s2 / p.n());
    std::printf("h/d %.1f: rms |F_i| / (p pi r^2) %.3f\n", hod, rms);
    for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(net[d]), 1e-12 * fabs_sum);
    EXPECT_LT(rms, last);
    last = rms;
  }
}

// Where the fluid meets the outside, as the transposed strain gives it: a body at a
// uniform p between two walls (z) with free faces (x, y). The walls and the grains
// balance exactly (the strain of a rigid translation of all is zero), and each face
// takes (p - p_ref) A within 10% (the strain measure's volume near a face; the gradient
// form normalises its traction to the body instead).
TEST(Adjoint, FaceLoads)
{
  for (unsigned seed : {7u, 29u}) {
    const TestPack base = random_pack(2000, 0.4e-3, 0.58, seed);
    for (double hod : {1.2, 1.5}) {
      TestPack p = base;
      const Params P = water(p, hod, true);
      Update up(P);
      Frame f = p.frame(2.0 * P.h);
      add_walls(p, f, 0.0, 0.0);
      const double dp = 1e6;
      p.set_all(COL_P, dp);
      ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
      double net = 0.0, scale = 0.0, half[3] = {0, 0, 0};
      for (int i = 0; i < p.n(); ++i) {
        net += p.store[i][COL_FX + 2];
        scale += std::fabs(p.store[i][COL_FX + 2]);
        for (int a = 0; a < 3; ++a)
          if (p.x[3 * i + a] > 0.5 * (p.lo[a] + p.hi[a])) half[a] += p.store[i][COL_FX + a];
      }
      const std::vector<double> &Fw = up.wall_adjoint_force();
      net += Fw[0] + Fw[1];
      const double Az = f.wall_area[0];
      const double wl = up.wall_pressure()[0] / dp, wh = up.wall_pressure()[1] / dp;
      const double ax = half[0] / (dp * (p.hi[1] - p.lo[1]) * (p.hi[2] - p.lo[2]));
      const double ay = half[1] / (dp * (p.hi[0] - p.lo[0]) * (p.hi[2] - p.lo[2]));
      std::printf("seed %u h/d %.1f: walls p/dp %.4f %.4f (force %.4g %.4g N, dp A %.4g), free faces x %.4f y %.4f\n",
                  seed, hod, wl, wh, Fw[0], Fw[1], dp * Az, ax, ay);
      EXPECT_LT(std::fabs(net), 1e-10 * scale);
      EXPECT_NEAR(wl, 1.0, 0.1);
      EXPECT_NEAR(wh, 1.0, 0.1);
      EXPECT_NEAR(ax, 1.0, 0.1);
      EXPECT_NEAR(ay, 1.0, 0.1);
    }
  }
}
