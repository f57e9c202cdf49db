// The implicit diffusion step (keyword diffusion implicit; sp_implicit.h) through the whole
// update, without a host (sp_testpack.h): the backward-Euler state of a dense solve of the
// same operator, the fluid content, agreement with the explicit sub-cycles as dt -> 0 and
// a 1-D analytic solution on a lattice, and stability far above the explicit limit.
//
// The CG's stopping test bounds the error of the state: ||u - u_BE||_W <= cg_tol
// ||dt R(u_old)||_W (W = Omega S, the weights in which the operator is symmetric), and the
// tolerances below are that bound, not fitted numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "sp_testpack.h"

using namespace PoreSP;
using namespace PoreSPTest;

namespace {

Params water(const TestPack &p, bool implicit)
{
  Params P;
  P.h = 1.2 * p.mean_diameter();
  P.n0 = 0.39;
  P.k0 = 1e-15;
  P.mu = 1e-3;
  P.Kf = 2.2e9;
  P.implicit = implicit;
  return P;
}

// the plane z = z0 as a drained wall at value pw (and a wall of the frame, as the fix has it)
void drained_wall(const TestPack &p, Frame &f, double z0, double pw)
{
  f.walls.push_back(Plane{2, z0, 0.0});
  f.wall_area.push_back((p.hi[0] - p.lo[0]) * (p.hi[1] - p.lo[1]));
  f.drained_walls.push_back(DrainedPlane{2, z0, pw});
}

// a smooth field with structure along every axis
double field(const TestPack &p, int i, double mean, double amp)
{
  const double *x = &p.x[3 * i];
  const double L = p.hi[0] - p.lo[0];
  return mean + amp * std::sin(2.0 * M_PI * x[0] / L + 0.3) * std::cos(M_PI * x[1] / L) +
         0.5 * amp * std::cos(1.7 * M_PI * x[2] / L);
}

std::vector<double> pressures(const TestPack &p)
{
  std::vector<double> v(p.n());
  for (int i = 0; i < p.n(); ++i) v[i] = p.store[i][COL_P];
  return v;
}

// W-norm over the free rows
double wnorm(const Update &up, const TestPack &p, const std::vector<double> &v)
{
  double s = 0.0;
  for (int i = 0; i < p.n(); ++i)
    if (p.held[i] < 0) s += up.om[i] * up.ssd[i] * v[i] * v[i];
  return std::sqrt(s);
}

// x = M^-1 b by Gaussian elimination with partial pivoting (M dense, n x n, row major)
std::vector<double> dense_solve(std::vector<double> M, std::vector<double> b, int n)
{
  for (int k = 0; k < n; ++k) {
    int piv = k;
    for (int i = k + 1; i < n; ++i)
      if (std::fabs(M[i * n + k]) > std::fabs(M[piv * n + k])) piv = i;
    if (piv != k) {
      for (int j = 0; j < n; ++j) std::swap(M[k * n + j], M[piv * n + j]);
      std::swap(b[k], b[piv]);
    }
    for (int i = k + 1; i < n; ++i) {
      const double m = M[i * n + k] / M[k * n + k];
      if (m == 0.0) continue;
      for (int j = k; j < n; ++j) M[i * n + j] -= m * M[k * n + j];
      b[i] -= m * b[k];
    }
  }
  std::vector<double> x(n);
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int j = i + 1; j < n; ++j) s -= M[i * n + j] * x[j];
    x[i] = s / M[i * n + i];
  }
  return x;
}

// Prepared update of a pack at rest; returns the explicit limit (an update of 1e-30 s
// with no effect on the field sets it).
double start(Update &up, TestPack &p, Frame &f)
{
  EXPECT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  f.host_rebuilt = false;
  EXPECT_EQ(up.advance(f, p.rows.data(), 1e-30, p.comm).code, Status::OK);
  return up.last_dt_limit();
}

}  // namespace

// (1) One implicit update of a disordered pack with a drained wall (images and first-moment
// terms) and a held group equals the backward-Euler state of the same operator, assembled
// column by column from unit vectors and solved densely, within the CG's bound; and the
// operator with the wall terms is symmetric in the weights Omega S.
TEST(Implicit, EqualsDenseBackwardEuler)
{
  TestPack p = random_pack(400, 0.5e-3, 0.58, 31);
  Params P = water(p, true);
  p.held_p = {3e5};
  p.held.assign(p.n(), -1);
  for (int i = 0; i < p.n(); ++i)
    if (p.x[3 * i + 2] > p.hi[2] - 0.7e-3) p.held[i] = 0;
  Frame f = p.frame(2.0 * P.h);
  drained_wall(p, f, p.lo[2], 1e5);
  for (int i = 0; i < p.n(); ++i) p.store[i][COL_P] = p.held[i] >= 0 ? 3e5 : field(p, i, 2e5, 1e5);
  Update up(P);
  const double lim = start(up, p, f);
  const int n = p.n();
  ASSERT_EQ(f.nall, n);  // no ghosts: the operator's columns are the owned rows
  const std::vector<double> u0 = pressures(p);
  const double dt = 30.0 * lim;
  ASSERT_EQ(up.advance(f, p.rows.data(), dt, p.comm).code, Status::OK);
  const std::vector<double> u1 = pressures(p);
  // the operator: A e_j column by column, b = R(0)
  std::vector<double> A(static_cast<size_t>(n) * n), e(n, 0.0), col(n), b(n);
  for (int j = 0; j < n; ++j) {
    e[j] = 1.0;
    up.diffusion_rate(e.data(), false, col.data());
    for (int i = 0; i < n; ++i) A[static_cast<size_t>(i) * n + j] = col[i];
    e[j] = 0.0;
  }
  up.diffusion_rate(e.data(), true, b.data());
  double bmax = 0.0;
  for (int i = 0; i < n; ++i) bmax = std::max(bmax, std::fabs(b[i]));
  ASSERT_GT(bmax, 0.0) << "the drained wall lent no image terms";
  // symmetry of W A (pairs, images, first-moment terms)
  double smax = 0.0, asym = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double sij = up.om[i] * up.ssd[i] * A[static_cast<size_t>(i) * n + j];
      const double sji = up.om[j] * up.ssd[j] * A[static_cast<size_t>(j) * n + i];
      smax = std::max(smax, std::fabs(sij));
      asym = std::max(asym, std::fabs(sij - sji));
    }
  std::printf("W A: largest entry %.3g, largest asymmetry %.3g\n", smax, asym);
  EXPECT_LT(asym, 1e-13 * smax);
  // (I/dt - A_ff) u_f = u0_f / dt + b_f + A_fh u_h
  std::vector<int> fr;
  for (int i = 0; i < n; ++i)
    if (p.held[i] < 0) fr.push_back(i);
  const int m = static_cast<int>(fr.size());
  std::vector<double> M(static_cast<size_t>(m) * m), rhs(m);
  for (int a = 0; a < m; ++a) {
    const int i = fr[a];
    rhs[a] = u0[i] / dt + b[i];
    for (int j = 0; j < n; ++j)
      if (p.held[j] >= 0) rhs[a] += A[static_cast<size_t>(i) * n + j] * u0[j];
    for (int c = 0; c < m; ++c) M[static_cast<size_t>(a) * m + c] = -A[static_cast<size_t>(i) * n + fr[c]];
    M[static_cast<size_t>(a) * m + a] += 1.0 / dt;
  }
  const std::vector<double> x = dense_solve(M, rhs, m);
  std::vector<double> err(n, 0.0), step(n, 0.0), rate(n);
  up.diffusion_rate(u0.data(), true, rate.data());
  double emax = 0.0, range = 0.0, wmin = 1e300;
  for (int i = 0; i < n; ++i) wmin = std::min(wmin, up.om[i] * up.ssd[i]);
  for (int a = 0; a < m; ++a) {
    const int i = fr[a];
    err[i] = u1[i] - x[a];
    step[i] = dt * rate[i];
    emax = std::max(emax, std::fabs(err[i]));
    range = std::max(range, std::fabs(x[a] - u0[i]));
  }
  for (int i = 0; i < n; ++i)
    if (p.held[i] >= 0) EXPECT_EQ(u1[i], 3e5);
  const double bound = P.cg_tol * wnorm(up, p, step) + 1e-14 * wnorm(up, p, u1);
  std::printf("dt = 30 explicit limits: %d CG iterations, |u - u_BE|_W %.3g (bound %.3g), max %.3g Pa (%.2g of "
              "the change, up to %.3g Pa)\n",
              up.last_substeps(), wnorm(up, p, err), bound, emax, emax / range, range);
  EXPECT_LE(wnorm(up, p, err), bound);
  EXPECT_LE(emax, bound / std::sqrt(wmin));  // |e_i| <= ||e||_W / sqrt(w_i)
}

// (2) A closed pack exchanges fluid between its grains only: sum Omega S_s p is conserved
// to round-off (the step is in flux form, whatever cg_tol), here over 10 updates of
// 100 explicit limits each.
TEST(Implicit, ConservesFluidInClosedPack)
{
  for (double pcav : {-std::numeric_limits<double>::infinity(), -9e4}) {
    TestPack p = random_pack(800, 0.5e-3, 0.58, 32);
    Params P = water(p, true);
    P.p_cav = pcav;
    Frame f = p.frame(2.0 * P.h);
    for (int i = 0; i < p.n(); ++i) p.store[i][COL_P] = field(p, i, 0.0, 2e5);
    Update up(P);
    const double lim = start(up, p, f);
    // sum Omega (S_s p - c): the cavity holds what p cannot (cavitation conserves it too)
    auto content = [&](double *scale) {
      double q = 0.0, s = 0.0;
      for (int i = 0; i < p.n(); ++i) {
        const double *r = p.store[i].data();
        const double w = r[COL_OMEGA] * P.storage(r[COL_N]);
        q += w * r[COL_P] - r[COL_OMEGA] * r[COL_CAV];
        s += w * std::fabs(r[COL_P]) + r[COL_OMEGA] * r[COL_CAV];
      }
      *scale = s;
      return q;
    };
    double s0, s1, cav = 0.0;
    const double q0 = content(&s0);
    for (int i = 0; i < p.n(); ++i) cav += p.store[i][COL_CAV];
    EXPECT_EQ(cav > 0.0, std::isfinite(pcav));  // the start has cavities where it can
    for (int k = 0; k < 10; ++k) ASSERT_EQ(up.advance(f, p.rows.data(), 100.0 * lim, p.comm).code, Status::OK);
    const double q1 = content(&s1);
    std::printf("closed pack, p_cav %g: content change %.3g of sum |Omega S_s p| + cavities (%.3g -> %.3g as the "
                "field evens out)\n",
                pcav, (q1 - q0) / s0, s0, s1);
    EXPECT_LT(std::fabs(q1 - q0), 1e-12 * s0);
    EXPECT_LT(s1, 0.5 * s0);  // it did diffuse
  }
}

// (3a) With a drained wall, implicit and explicit agree as dt -> 0 at first order: the
// difference at a fixed time halves with dt (backward Euler's error; the explicit
// reference runs at a tenth of its limit, so its own error is at least 47x smaller).
TEST(Implicit, FirstOrderAgainstExplicit)
{
  const TestPack base = random_pack(600, 0.5e-3, 0.58, 33, nullptr, 0.2, 2.0);
  const double T_steps[3] = {16, 32, 64};
  std::vector<double> ref;
  double T = 0.0;
  auto run = [&](bool implicit, int nsteps, double lim_factor) {
    TestPack p = base;
    Params P = water(p, implicit);
    Frame f = p.frame(2.0 * P.h);
    drained_wall(p, f, p.lo[2], 0.0);
    for (int i = 0; i < p.n(); ++i)
      p.store[i][COL_P] = 1e6 * std::sin(0.5 * M_PI * (p.x[3 * i + 2] - p.lo[2]) / (p.hi[2] - p.lo[2])) +
                          field(p, i, 0.0, 1e5);
    Update up(P);
    const double lim = start(up, p, f);
    if (T == 0.0) T = 300.0 * lim;
    const int nupd = nsteps > 0 ? nsteps : static_cast<int>(std::ceil(T / (lim_factor * lim)));
    for (int k = 0; k < nupd; ++k) EXPECT_EQ(up.advance(f, p.rows.data(), T / nupd, p.comm).code, Status::OK);
    return pressures(p);
  };
  ref = run(false, 0, 0.1);
  double d[3];
  for (int k = 0; k < 3; ++k) {
    const std::vector<double> u = run(true, static_cast<int>(T_steps[k]), 0.0);
    double s = 0.0;
    for (size_t i = 0; i < u.size(); ++i) s = std::max(s, std::fabs(u[i] - ref[i]));
    d[k] = s;
    std::printf("dt = T/%.0f (%.1f explicit limits): max |implicit - explicit| %.4g Pa\n", T_steps[k],
                300.0 / T_steps[k], d[k]);
  }
  // first order: each halving halves the difference (2 + O(dt): the step's second-order
  // term, below 10% here where lambda dt of the excited modes is small)
  EXPECT_NEAR(d[0] / d[1], 2.0, 0.2);
  EXPECT_NEAR(d[1] / d[2], 2.0, 0.2);
}

// (3b) 1-D diffusion on a lattice column (periodic in x and y), drained at z = 0 by a wall,
// sealed at z = H, from a uniform p0: the Terzaghi series with a rigid skeleton,
// p/p0 = sum_m 2/M sin(M z/H) exp(-M^2 T), M = (2m+1) pi/2, T = D t / H^2, at T = 0.05,
// 0.2, 0.5 within 1% of p0 (the rigid-column deck test's figure), in steps of dT = 0.001
// (2.7 explicit limits). Measured 0.45/0.62/0.85%: the explicit sub-cycles read
// 0.10/0.59/0.77% on the same column (this lattice's Laplacian), backward Euler adds its
// first-order error (0.72/0.64/0.90% at dT = 0.002).
TEST(Implicit, LatticeColumnAnalytic)
{
  const int nz = 24;
  const double a = 1e-3;
  TestPack p = lattice(3, 3, nz, a);
  p.periodic[0] = p.periodic[1] = 1;
  Params P = water(p, true);
  Frame f = p.frame(2.0 * P.h);
  drained_wall(p, f, 0.0, 0.0);
  const double p0 = 1e6;
  p.set_all(COL_P, p0);
  Update up(P);
  const double lim = start(up, p, f);
  const double H = nz * a, D = P.mobility(P.n0) / P.storage(P.n0);
  const double dT = 0.001, dt = dT * H * H / D;
  std::printf("lattice column: dt = %.2f explicit limits\n", dt / lim);
  auto series = [&](double z, double T) {
    double s = 0.0;
    for (int m = 0; m < 200; ++m) {
      const double M = (2 * m + 1) * M_PI / 2.0;
      s += 2.0 / M * std::sin(M * z / H) * std::exp(-M * M * T);
    }
    return s;
  };
  int k = 0;
  for (double Tc : {0.05, 0.2, 0.5}) {
    for (; (k + 0.5) * dT < Tc; ++k) ASSERT_EQ(up.advance(f, p.rows.data(), dt, p.comm).code, Status::OK);
    const double T = k * dT;
    double e = 0.0;
    for (int i = 0; i < p.n(); ++i)
      e = std::max(e, std::fabs(p.store[i][COL_P] / p0 - series(p.x[3 * i + 2], T)));
    std::printf("T = %.3f: max |p - p_series| = %.3f%% of p0 (%d CG iterations per update)\n", T, 100.0 * e,
                up.last_substeps());
    EXPECT_LT(e, 0.01) << "T = " << T;
  }
}

// (4) Unconditional stability at dt = 1000 explicit limits: with held groups (an M-matrix:
// the discrete maximum principle) every update stays within the previous update's range
// and the held values, so the range never widens; with a drained wall (its
// images couple with negative weights, so no maximum principle) the W-norm distance to
// the wall's steady state never grows. Slack: the CG's bound, ||e||_W / sqrt(min w).
TEST(Implicit, StableFarAboveExplicitLimit)
{
  for (int wall = 0; wall < 2; ++wall) {
    TestPack p = random_pack(600, 0.5e-3, 0.58, 34);
    Params P = water(p, true);
    p.held.assign(p.n(), -1);
    if (!wall) {
      p.held_p = {1e5, 5e5};
      for (int i = 0; i < p.n(); ++i) {
        if (p.x[3 * i + 2] < p.lo[2] + 0.7e-3) p.held[i] = 0;
        if (p.x[3 * i + 2] > p.hi[2] - 0.7e-3) p.held[i] = 1;
      }
    }
    Frame f = p.frame(2.0 * P.h);
    const double pw = 1e5;
    if (wall) drained_wall(p, f, p.lo[2], pw);
    // a rough start: random values in [1e5, 5e5]
    for (int i = 0; i < p.n(); ++i)
      p.store[i][COL_P] = p.held[i] >= 0 ? p.held_p[p.held[i]] : 3e5 + 2e5 * std::sin(1e3 * i * i + 0.1 * i);
    Update up(P);
    const double lim = start(up, p, f);
    double wmin = 1e300;
    for (int i = 0; i < p.n(); ++i) wmin = std::min(wmin, up.om[i] * up.ssd[i]);
    auto range = [&](double &lo, double &hi) {
      lo = 1e300;
      hi = -1e300;
      for (int i = 0; i < p.n(); ++i)
        if (p.held[i] < 0) {
          lo = std::min(lo, p.store[i][COL_P]);
          hi = std::max(hi, p.store[i][COL_P]);
        }
    };
    auto energy = [&]() {
      std::vector<double> v(p.n());
      for (int i = 0; i < p.n(); ++i) v[i] = p.store[i][COL_P] - pw;
      return wnorm(up, p, v);
    };
    double lo, hi;
    range(lo, hi);
    double E = energy();
    for (int k = 0; k < 10; ++k) {
      const std::vector<double> u0 = pressures(p);
      std::vector<double> rate(p.n()), step(p.n(), 0.0);
      up.diffusion_rate(u0.data(), true, rate.data());
      const double dt = 1000.0 * lim;
      for (int i = 0; i < p.n(); ++i)
        if (p.held[i] < 0) step[i] = dt * rate[i];
      const double slack = P.cg_tol * wnorm(up, p, step) / std::sqrt(wmin);
      ASSERT_EQ(up.advance(f, p.rows.data(), dt, p.comm).code, Status::OK) << "wall " << wall;
      double lo1, hi1;
      range(lo1, hi1);
      const double E1 = energy();
      if (!wall) {
        EXPECT_GE(lo1, std::min(lo, 1e5) - slack) << k;
        EXPECT_LE(hi1, std::max(hi, 5e5) + slack) << k;
      } else {
        EXPECT_LE(E1, E + std::sqrt(wmin) * slack) << k;
      }
      if (k == 0 || k == 9)
        std::printf("%s, dt = 1000 explicit limits, update %d: %d CG iterations, p in [%.6g, %.6g], |p - p_w|_W "
                    "%.4g\n",
                    wall ? "drained wall" : "held groups", k + 1, up.last_substeps(), lo1, hi1, E1);
      lo = lo1;
      hi = hi1;
      E = E1;
    }
  }
}

// A solve that needs more than cg_maxiter iterations stops the update with the CG error
// (both hosts print error_text), and the status reports the iterations it took.
TEST(Implicit, ErrorBeyondMaxiter)
{
  TestPack p = random_pack(400, 0.5e-3, 0.58, 35);
  Params P = water(p, true);
  P.cg_maxiter = 3;
  Frame f = p.frame(2.0 * P.h);
  for (int i = 0; i < p.n(); ++i) p.store[i][COL_P] = field(p, i, 0.0, 2e5);
  Update up(P);
  const double lim = start(up, p, f);
  const Status s = up.advance(f, p.rows.data(), 100.0 * lim, p.comm);
  ASSERT_EQ(s.code, Status::CG);
  const std::string e = error_text(s, 42, 1e-6, 5, 1e-5);
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("CG did not converge in 3 iterations"), std::string::npos);
  EXPECT_NE(e.find("at step 42; raise cg_maxiter or cg_tol"), std::string::npos);
  EXPECT_EQ(up.stats(f, p.rows.data(), p.comm).substeps, 3.0);
}
