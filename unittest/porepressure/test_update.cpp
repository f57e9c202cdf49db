// The whole pressure update (sp_update.h) without a host: the serial stand-in of
// sp_testpack.h hands PoreSP::Update a pack, its ghosts and state rows, as LIGGGHTS does.
// Exact answers (PHYSICS.md section 6) on disordered packs (a generated dense random
// pack, and a DEM pack compressed by walls in LIGGGHTS: data/box_pack.txt) and lattices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "sp_poro.h"
#include "sp_testpack.h"

using namespace PoreSP;
using namespace PoreSPTest;

namespace {

// The LIGGGHTS pack with its wall box (the file's third line).
TestPack dem_box_pack()
{
  TestPack p;
  std::ifstream in(PORESP_TEST_DATA "/box_pack.txt");
  std::string line;
  for (int k = 0; k < 4; ++k) {
    std::getline(in, line);
    if (k == 2) {
      std::istringstream s(line.substr(1));
      s >> p.lo[0] >> p.hi[0] >> p.lo[1] >> p.hi[1] >> p.lo[2] >> p.hi[2];
    }
  }
  int id;
  double x, y, z, r;
  while (in >> id >> x >> y >> z >> r) {
    p.x.insert(p.x.end(), {x, y, z});
    p.r.push_back(r);
  }
  return p;
}

Params params(const TestPack &p, double hod)
{
  Params P;
  P.h = hod * p.mean_diameter();
  P.n0 = 0.1;
  P.k0 = 1e-15;
  P.mu = 1e-3;
  P.Kf = 2.2e9;
  return P;
}

double box_volume(const TestPack &p)
{
  double v = 1.0;
  for (int d = 0; d < 3; ++d) v *= p.hi[d] - p.lo[d];
  return v;
}

// Force on the half of the body beyond its centre plane normal to axis a: for a
// uniform pressure, the load on that face, (p - p_ref) A.
double half_body_force(const TestPack &p, int a)
{
  const double c = 0.5 * (p.lo[a] + p.hi[a]);
  double F = 0.0;
  for (int i = 0; i < p.n(); ++i)
    if (p.x[3 * i + a] > c) F += p.store[i][COL_FX + a];
  return F;
}

struct Packs {
  const char *name;
  TestPack pack;
};

// The packs are made once per test program (relaxing a random pack is most of its time).
const TestPack &cached_random_pack(int n, unsigned seed)
{
  static std::map<std::pair<int, unsigned>, TestPack> made;
  auto key = std::make_pair(n, seed);
  if (!made.count(key)) made[key] = random_pack(n, 0.5e-3, 0.58, seed);
  return made[key];
}

std::vector<Packs> disordered()
{
  static const TestPack dem = dem_box_pack();
  return {{"random", cached_random_pack(3000, 7)}, {"dem_box", dem}};
}

}  // namespace

// PHYSICS 6.1 and the coupling issue's first requirement: a grain surrounded by fluid at
// one pressure feels no net force, on disordered packs, for +-1 and +-10 MPa, with a new
// geometry and on the frozen one.
TEST(Update, UniformPressureNoInteriorForce)
{
  for (auto &pk : disordered())
    for (double hod : {1.2, 1.5, 2.0})
      for (double tol : {0.0, 0.05}) {
        TestPack p = pk.pack;
        Params P = params(p, hod);
        P.geometry_tol = tol;
        P.p_ref = 2e5;
        Update up(P);
        Frame f = p.frame(2.0 * P.h);
        for (double dp : {1e6, -1e6, 1e7, -1e7}) {
          p.set_all(COL_P, P.p_ref + dp);
          p.set_all(COL_S0, 0.0);  // a fresh start at this pressure
          ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
          // two updates of a pack at rest: with geometry_tol the second runs frozen
          for (int k = 0; k < 2; ++k) {
            f.host_rebuilt = false;
            ASSERT_EQ(up.advance(f, p.rows.data(), 1e-6, p.comm).code, Status::OK);
          }
          double mean = 0.0, mx = 0.0;
          int n = 0;
          for (int i = 0; i < p.n(); ++i) {
            if (depth(p, i) < 2.0 * P.h) continue;
            const double *F = &p.store[i][COL_FX];
            const double a = std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]) /
                             (std::fabs(dp) * M_PI * p.r[i] * p.r[i]);
            mean += a;
            mx = std::max(mx, a);
            ++n;
          }
          ASSERT_GT(n, 30) << pk.name;
          mean /= n;
          EXPECT_LT(mean, 0.01) << pk.name << " h/d " << hod << " dp " << dp << " tol " << tol;
          EXPECT_LT(mx, 0.05) << pk.name << " h/d " << hod << " dp " << dp << " tol " << tol;
        }
      }
}

// Where the fluid meets the outside: a free body at uniform p feels on each face the
// outward load (p - p_ref) A (5%), and no net force (round-off).
TEST(Update, FreeFaceLoads)
{
  std::vector<Packs> packs = disordered();
  packs.push_back({"lattice", lattice(14, 14, 14, 1e-3)});
  for (auto &pk : packs)
    for (double hod : {1.2, 1.5, 2.0}) {
      TestPack p = pk.pack;
      Params P = params(p, hod);
      Update up(P);
      Frame f = p.frame(2.0 * P.h);
      const double dp = 1e6;
      p.set_all(COL_P, dp);
      ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
      const double V = box_volume(p);
      double net[3] = {0, 0, 0};
      for (int i = 0; i < p.n(); ++i)
        for (int d = 0; d < 3; ++d) net[d] += p.store[i][COL_FX + d];
      for (int a = 0; a < 3; ++a) {
        const double A = V / (p.hi[a] - p.lo[a]);
        const double load = half_body_force(p, a) / (dp * A);
        std::printf("%s h/d %.1f: face load / (dp A) along %d: %.4f\n", pk.name, hod, a, load);
        EXPECT_NEAR(load, 1.0, 0.05) << pk.name << " h/d " << hod << " axis " << a;
        EXPECT_LT(std::fabs(net[a]), 1e-10 * dp * A) << pk.name;
      }
    }
}

// A linear pressure field: the interior force adds up to -V grad p, and with the
// traction the body, closed, feels no net force (1%). V is the body's volume at its
// interior solid fraction, so the surface layer's packing enters: 5% on these packs
// (doc/validation_porepressure.md).
TEST(Update, LinearFieldBodyForce)
{
  for (auto &pk : disordered())
    for (double hod : {1.2, 1.5, 2.0}) {
      TestPack p = pk.pack;
      Params P = params(p, hod);
      Update up(P);
      Frame f = p.frame(2.0 * P.h);
      const double g[3] = {1e8, 2e8, -1e8};  // Pa/m
      for (int i = 0; i < p.n(); ++i) {
        double v = 1e6;
        for (int d = 0; d < 3; ++d) v += g[d] * (p.x[3 * i + d] - p.lo[d]);
        p.store[i][COL_P] = v;
      }
      ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
      const double V = box_volume(p), gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      for (int d = 0; d < 3; ++d) {
        double Fi = 0.0, Ft = 0.0;
        for (int i = 0; i < p.n(); ++i) {
          Fi += up.interior_force(i, d);
          Ft += p.store[i][COL_FX + d];
        }
        std::printf("%s h/d %.1f axis %d: interior force / (-V grad p) %.4f, total / (V |grad p|) %.2e\n", pk.name,
                    hod, d, Fi / (-V * g[d]), Ft / (V * gn));
        EXPECT_NEAR(Fi / (-V * g[d]), 1.0, 0.05) << pk.name << " h/d " << hod << " axis " << d;
        EXPECT_LT(std::fabs(Ft), 0.01 * V * gn) << pk.name << " h/d " << hod << " axis " << d;
      }
    }
}

// The calibrated Laplacian (mbar): the diffusion rate of p = |x|^2 is 6 D in the
// interior of a disordered pack (2%); uncorrected it reads 2-10% low.
TEST(Update, LaplacianOnDisorderedPack)
{
  for (auto &pk : disordered())
    for (double hod : {1.2, 1.5, 2.0}) {
      TestPack p = pk.pack;
      Params P = params(p, hod);
      P.k0 = 1e-20;  // slow: one sub-step, the rate at t = 0
      Update up(P);
      Frame f = p.frame(2.0 * P.h);
      for (int i = 0; i < p.n(); ++i) {
        double s = 0.0;
        for (int d = 0; d < 3; ++d) s += std::pow(p.x[3 * i + d] - p.lo[d], 2);
        p.store[i][COL_P] = 1e10 * s;
      }
      ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
      std::vector<double> p0(p.n());
      for (int i = 0; i < p.n(); ++i) p0[i] = p.store[i][COL_P];
      const double dt = 1e-3;
      f.host_rebuilt = false;
      ASSERT_EQ(up.advance(f, p.rows.data(), dt, p.comm).code, Status::OK);
      ASSERT_EQ(up.last_substeps(), 1);
      const double D = P.mobility(P.n0) / P.storage(P.n0);
      double rate = 0.0;
      int n = 0;
      for (int i = 0; i < p.n(); ++i)
        if (depth(p, i) > 2.0 * P.h) {
          rate += (p.store[i][COL_P] - p0[i]) / dt;
          ++n;
        }
      rate /= n;
      const double ratio = rate / (6.0 * 1e10 * D);
      std::printf("%s h/d %.1f: Laplacian of |x|^2 / 6 = %.4f (scale mbar %.4f)\n", pk.name, hod, ratio,
                  up.laplacian_scale());
      EXPECT_NEAR(ratio, 1.0, 0.02) << pk.name << " h/d " << hod;
    }
}

// PHYSICS 6.4 in the core: an affine compression of a sealed pack raises p by
// alpha eps / S_s at every particle, on the DEM form of the storage with finite Ks.
TEST(Update, UndrainedAffineCompression)
{
  TestPack p = cached_random_pack(2000, 3);
  Params P = params(p, 1.2);
  P.Ks = 3.7e10;
  P.alpha = 0.7;
  P.k0 = 1e-30;  // undrained: no flow evens out the floored grains' pressures into others
  Update up(P);
  Frame f = p.frame(2.0 * P.h);
  p.set_all(COL_P, 0.0);
  ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  const double e = 2e-5;  // volumetric strain of the step (compression)
  for (double &x : p.x) x *= std::cbrt(1.0 - e);
  f = p.frame(2.0 * P.h);
  ASSERT_EQ(up.advance(f, p.rows.data(), 1e-6, p.comm).code, Status::OK);
  // the corrected divergence of the step's displacement u = (1 - 1/s) x on the geometry
  // at its end (the update's): tr = 3 (1 - 1/s), s = (1 - e)^(1/3)
  const double deps = 3.0 * (1.0 - 1.0 / std::cbrt(1.0 - e));
  const double expect = -P.alpha * deps / P.storage(P.n0);
  // exact wherever the correction is inverted as it is (lambda_min >= CORRECTION_FLOOR:
  // the interior and flat faces); at edges and corners the floored correction reads a
  // damped strain (sp_sweeps.h), bounded, on a few per cent of the grains
  int low = 0;
  double lo = 1e300, hi = -1e300;
  for (int i = 0; i < p.n(); ++i) {
    const double r = p.store[i][COL_P] / expect;
    if (up.lam[i] >= CORRECTION_FLOOR) {
      ASSERT_NEAR(r, 1.0, 1e-6) << i;
    } else {
      ++low;
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  }
  std::printf("affine compression: exact on %d of %d grains; %d below the correction floor read %.3f-%.3f\n",
              p.n() - low, p.n(), low, lo, hi);
  EXPECT_LT(low, 0.05 * p.n());
  if (low) {
    EXPECT_GT(lo, 0.5);
    EXPECT_LT(hi, 1.5);
  }
}

// Cavitation with memory (PHYSICS 2): a sealed pack dilated past p_cav and compressed
// back follows the analytic path: p stays at p_cav while the cavity exists, then rises
// with the undrained stiffness; stored fluid + cavity volume is what the strain says.
TEST(Update, CavitationPath)
{
  TestPack p = cached_random_pack(1500, 5);
  Params P = params(p, 1.2);
  P.p_cav = -1e5;
  P.p_ref = 0.0;
  Update up(P);
  const double p0 = 2e6;
  Frame f = p.frame(2.0 * P.h);
  p.set_all(COL_P, p0);
  ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  const std::vector<double> x0 = p.x;
  // p(eps) = p0 - (alpha/s) ln((e^eps - 1 + n0) / n0) undrained, s = 1/Kf - 1/Ks
  const double s = 1.0 / P.Kf, n0 = P.n0;
  auto undrained = [&](double eps) { return p0 - (P.alpha / s) * std::log((std::exp(eps) - 1.0 + n0) / n0); };
  // eps at which p reaches p_cav
  const double ecav = std::log(n0 * std::exp((p0 - P.p_cav) * s / P.alpha) + 1.0 - n0);
  const int nstep = 200;
  const double emax = 3.0 * ecav;
  double worst = 0.0;
  for (int k = 1; k <= 2 * nstep; ++k) {
    const double eps = (k <= nstep) ? emax * k / nstep : emax * (2 * nstep - k) / nstep;
    const double sc = std::exp(eps / 3.0);
    for (size_t q = 0; q < p.x.size(); ++q) p.x[q] = x0[q] * sc;
    f = p.frame(2.0 * P.h);
    ASSERT_EQ(up.advance(f, p.rows.data(), 1e-6, p.comm).code, Status::OK);
    // the analytic path: at p_cav with a cavity of volume fraction alpha (eps - ecav)
    // per unit porosity change, else undrained
    const double pa = (eps >= ecav) ? P.p_cav : undrained(eps);
    double pm = 0.0;
    for (int i = 0; i < p.n(); ++i) pm += p.store[i][COL_P];
    pm /= p.n();
    worst = std::max(worst, std::fabs(pm - pa) / (p0 - P.p_cav));
    if (k % 50 == 0) std::printf("step %d eps %.4g p %.6g analytic %.6g cav %.3g\n", k, eps, pm, pa, p.store[0][COL_CAV]);
  }
  std::printf("cavitation path: largest deviation %.3g of p0 - p_cav\n", worst);
  EXPECT_LT(worst, 0.02);
  // back at the start: the cavity has refilled and p is p0 again
  for (int i = 0; i < p.n(); ++i) EXPECT_NEAR(p.store[i][COL_CAV], 0.0, 1e-12);
}

// Diffusion and cavitation exchange fluid, never create or delete it: on a pack at rest
// with some particles below p_cav, sum Omega (S_s p - c) is conserved to 1e-10.
TEST(Update, CavitationConservesFluid)
{
  TestPack p = cached_random_pack(1500, 9);
  Params P = params(p, 1.2);
  P.p_cav = -9e4;
  P.k0 = 1e-16;
  Update up(P);
  Frame f = p.frame(2.0 * P.h);
  for (int i = 0; i < p.n(); ++i) p.store[i][COL_P] = 2e5 * std::sin(3e3 * p.x[3 * i]) - 1e5;
  ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  auto content = [&]() {
    double q = 0.0;
    for (int i = 0; i < p.n(); ++i)
      q += p.store[i][COL_OMEGA] * (P.storage(p.store[i][COL_N]) * p.store[i][COL_P] - p.store[i][COL_CAV]);
    return q;
  };
  double cav0 = 0.0;
  for (int i = 0; i < p.n(); ++i) cav0 += p.store[i][COL_CAV];
  ASSERT_GT(cav0, 0.0);  // the initial field had particles below p_cav
  const double q0 = content();
  double scale = 0.0;
  for (int i = 0; i < p.n(); ++i) scale += p.store[i][COL_OMEGA] * P.storage(P.n0) * 2e5;
  for (int k = 0; k < 20; ++k) {
    f.host_rebuilt = false;
    ASSERT_EQ(up.advance(f, p.rows.data(), 2e-3, p.comm).code, Status::OK);
  }
  double cav1 = 0.0;
  for (int i = 0; i < p.n(); ++i) cav1 += p.store[i][COL_CAV];
  std::printf("fluid content change %.3g of its scale; cavity %.3g -> %.3g\n", (content() - q0) / scale, cav0,
              cav1);
  EXPECT_LT(std::fabs(content() - q0), 1e-10 * scale);
  EXPECT_LT(cav1, cav0);  // the flow from the high-pressure particles refills cavities
}

// Gravity: a hydrostatic field is an equilibrium (no flow, to round-off, over 10^4
// updates), and the grains feel Archimedes' buoyancy, V rho_f g each.
TEST(Update, GravityHydrostatic)
{
  TestPack p = cached_random_pack(600, 11);
  Params P = params(p, 1.2);
  P.rho_f = 1000.0;
  P.g[2] = -9.81;
  P.k0 = 1e-14;
  P.p_ref = 3e5;  // the exterior (hydrostatic) pressure at z = 0
  Update up(P);
  Frame f = p.frame(2.0 * P.h);
  for (int i = 0; i < p.n(); ++i) p.store[i][COL_P] = P.p_ref - P.rho_f * 9.81 * p.x[3 * i + 2];
  ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  std::vector<double> pin(p.n());
  for (int i = 0; i < p.n(); ++i) pin[i] = p.store[i][COL_P];
  for (int k = 0; k < 10000; ++k) {
    f.host_rebuilt = false;
    ASSERT_EQ(up.advance(f, p.rows.data(), 1e-5, p.comm).code, Status::OK);
  }
  // Darcy velocity scale kappa rho_f g; the flow since the start is measured by the
  // pressure change over the time, against what that flow would give in 1 s
  double dpmax = 0.0, Fz = 0.0, W = 0.0;
  for (int i = 0; i < p.n(); ++i) {
    dpmax = std::max(dpmax, std::fabs(p.store[i][COL_P] - pin[i]));
    Fz += p.store[i][COL_FZ];
    W += 4.0 / 3.0 * M_PI * std::pow(p.r[i], 3) * P.rho_f * 9.81;
  }
  const double L = p.hi[2] - p.lo[2];
  std::printf("hydrostatic: largest pressure change %.3g Pa of rho g L = %.3g Pa; buoyancy / (V rho g) %.6f\n",
              dpmax, P.rho_f * 9.81 * L, Fz / W);
  EXPECT_LT(dpmax, 1e-6 * P.rho_f * 9.81 * L);
  EXPECT_NEAR(Fz / W, 1.0, 0.01);
}

// surface_scale (fixed): the traction is the raw surface vectors times the factor, so
// doubling it doubles every face load, and the net force stays zero.
TEST(Update, FixedSurfaceScale)
{
  double load[2][3];
  for (int k = 0; k < 2; ++k) {
    TestPack p = cached_random_pack(2000, 13);
    Params P = params(p, 1.2);
    P.surface_scale = (k == 0) ? 0.8 : 1.6;
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    p.set_all(COL_P, 1e6);
    ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
    for (int a = 0; a < 3; ++a) load[k][a] = half_body_force(p, a);
    double net = 0.0;
    for (int i = 0; i < p.n(); ++i) net += p.store[i][COL_FX];
    EXPECT_LT(std::fabs(net), 1e-10 * load[k][0]);
  }
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(load[1][a] / load[0][a], 2.0, 1e-9) << a;
}

// Kozeny-Carman through the whole update: a pack compacted affinely to a known porosity
// carries k0 (n/n0)^3 ((1 - n0)/(1 - n))^2 / mu in every particle (capped at k_max),
// and its diffusion rate (p = |x|^2) is 6 kappa(n) / S_s(n) (2%).
TEST(Update, KozenyCarmanCompactedPack)
{
  for (double e : {0.02, 0.04}) {  // (more than 5% in one update is taken as unstable)
    TestPack p = cached_random_pack(3000, 7);
    Params P = params(p, 1.2);
    P.kozeny = true;
    P.n0 = 0.2;
    P.k0 = 1e-20;
    P.k_cap = 1e-18;
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
    for (double &x : p.x) x *= std::cbrt(1.0 - e);
    f = p.frame(2.0 * P.h);
    ASSERT_EQ(up.advance(f, p.rows.data(), 1e-9, p.comm).code, Status::OK);
    // the porosity the strain gave (exact for the affine step), then the law at the
    // next geometry
    const double deps = 3.0 * (1.0 - 1.0 / std::cbrt(1.0 - e));
    const double n = 1.0 - (1.0 - P.n0) * std::exp(-deps);
    for (int i = 0; i < p.n(); ++i) {
      double s = 0.0;
      for (int d = 0; d < 3; ++d) s += p.x[3 * i + d] * p.x[3 * i + d];
      p.store[i][COL_P] = 1e10 * s;
    }
    std::vector<double> p0(p.n());
    for (int i = 0; i < p.n(); ++i) p0[i] = p.store[i][COL_P];
    f.host_rebuilt = false;
    const double dt = 1e-3;
    ASSERT_EQ(up.advance(f, p.rows.data(), dt, p.comm).code, Status::OK);
    const double kappa = kozeny_carman(P.k0, P.n0, n, P.k_cap) / P.mu;
    double rate = 0.0;
    int m = 0, floored = 0;
    for (int i = 0; i < p.n(); ++i) {
      // the porosity follows the measured strain: exact where the correction is not floored
      if (up.lam[i] >= CORRECTION_FLOOR) ASSERT_NEAR(p.store[i][COL_KAPPA], kappa, 1e-9 * kappa) << i;
      else ++floored;
      if (depth(p, i) > 2.0 * P.h) {
        rate += (p.store[i][COL_P] - p0[i]) / dt;
        ++m;
      }
    }
    rate /= m;
    EXPECT_LT(floored, 0.05 * p.n()) << "grains below the correction floor (edges, corners)";
    const double ratio = rate / (6.0 * 1e10 * kappa / P.storage(n));
    std::printf("compaction %.2f: n %.4f, kappa / kappa0 %.4f, diffusion rate / law %.4f\n", e, n,
                kappa / (P.k0 / P.mu), ratio);
    EXPECT_NEAR(ratio, 1.0, 0.02) << e;
  }
  EXPECT_DOUBLE_EQ(kozeny_carman(1e-20, 0.2, 0.9, 1e-18), 1e-18);  // the cap
}

// The calibration follows the grains' positions without jumps: a random pack with free
// faces on all sides, deformed smoothly in 60 small steps (a shear wave of amplitude
// 0.03 d moving through it). The Laplacian scale, a sum over the deep grains, has no step
// far beyond its typical one: with the yes/no deep-grain test it had (largest step 220x
// the median, 6e-5, where one grain's surface weight left 0). The solid fraction is also
// sampled on a grid fixed in space, whose points change owner as grains move: its steps
// stay small (1.2e-4 largest, 2e-4 with the yes/no test) but not uniform.
TEST(Update, CalibrationContinuous)
{
  const TestPack base = cached_random_pack(3000, 7);
  const double d = base.mean_diameter(), A = 0.03 * d, lam = 12.0 * d;
  std::vector<double> phi, mb;
  for (int k = 0; k <= 60; ++k) {
    TestPack p = base;
    const double ph = 2.0 * M_PI * k / 60.0 * 0.25;
    for (int i = 0; i < p.n(); ++i) {
      const double *x0 = &base.x[3 * i];
      p.x[3 * i] = x0[0] + A * std::sin(2.0 * M_PI * x0[2] / lam + ph);
      p.x[3 * i + 1] = x0[1] + A * std::sin(2.0 * M_PI * x0[0] / lam + 1.3 * ph);
    }
    Params P = params(p, 1.2);
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
    phi.push_back(up.interior_solid_fraction());
    mb.push_back(up.laplacian_scale());
  }
  auto check = [](const std::vector<double> &v, const char *name, double ratio) {
    std::vector<double> dv;
    for (size_t k = 1; k < v.size(); ++k) dv.push_back(std::fabs(v[k] - v[k - 1]) / v[k]);
    std::vector<double> s(dv);
    std::sort(s.begin(), s.end());
    const double med = s[s.size() / 2], mx = s.back();
    std::printf("%s: %.6f ... %.6f, step median %.2e, largest %.2e\n", name, v.front(), v.back(), med, mx);
    EXPECT_GT(v.front(), 0.0) << name;
    EXPECT_LT(mx, ratio * med) << name;
    EXPECT_LT(mx, 5e-4) << name;
  };
  check(phi, "phi", 1e30);
  check(mb, "mbar", 8.0);
}
