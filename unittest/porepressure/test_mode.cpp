// The scene numbers and the limit modes of the pressure update (sp_update.h, sp_scene.h):
// mode undrained is coupled without flow, mode drained holds every grain at the drained
// boundary's value, the drainage length is the path to the nearest drained boundary, and
// the scene report gives t_d, Pi and the WARNINGs at the documented limits. Disordered
// packs (sp_testpack.h: dense random), water (K_f 2.2e9), MPa pressures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sp_scene.h"
#include "sp_testpack.h"

using namespace PoreSP;
using namespace PoreSPTest;

namespace {

Params water(const TestPack &p)
{
  double d = 0.0;
  for (double r : p.r) d += 2.0 * r;
  Params P;
  P.h = 1.2 * d / p.r.size();
  P.n0 = 0.15;
  P.Kf = 2.2e9;
  P.mu = 1e-3;
  P.k0 = 1e-12;  // fast enough that coupled diffusion visibly drains within the step
  return P;
}

// the bottom layer (z below lo + 2 r0) as a drained group at p
void drain_bottom(TestPack &p, double p_b)
{
  p.held.assign(p.n(), -1);
  for (int i = 0; i < p.n(); ++i)
    if (p.x[3 * i + 2] < p.lo[2] + 1.0e-3) p.held[i] = 0;
  p.held_p = {p_b};
}

void compress(TestPack &p, double e)
{
  for (double &x : p.x) x *= std::cbrt(1.0 - e);
}

}  // namespace

// Undrained = coupled without flow: the same step with mode undrained at k = 1e-12 and with
// mode coupled at k = 1e-30 give the same pressures (1e-9), the drained grains stay at
// their value, and mode undrained runs no sub-cycle.
TEST(Mode, UndrainedIsCoupledWithoutFlow)
{
  const TestPack base = random_pack(1500, 0.5e-3, 0.58, 21);
  double res[2][1500];
  for (int m = 0; m < 2; ++m) {
    TestPack p = base;
    drain_bottom(p, 5e6);
    Params P = water(p);
    if (m == 0) P.mode = MODE_UNDRAINED;
    else P.k0 = 1e-30;
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    p.set_all(COL_P, 5e6);
    ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
    compress(p, 1e-5);
    f = p.frame(2.0 * P.h);
    ASSERT_EQ(up.advance(f, p.rows.data(), 1e-5, p.comm).code, Status::OK);
    if (m == 0) EXPECT_EQ(up.last_substeps(), 0);
    int rise = 0;
    for (int i = 0; i < p.n(); ++i) {
      res[m][i] = p.store[i][COL_P];
      if (p.held[i] >= 0) EXPECT_EQ(res[m][i], 5e6);
      else if (res[m][i] > 5e6 + 1e5) ++rise;  // 1e-5 of water-stiff compression: ~1.5 MPa
    }
    EXPECT_GT(rise, p.n() / 2);
  }
  double worst = 0.0;
  for (int i = 0; i < base.n(); ++i) worst = std::max(worst, std::fabs(res[0][i] - res[1][i]) / 5e6);
  std::printf("undrained vs coupled at k = 1e-30: largest difference %.3g of p0\n", worst);
  EXPECT_LT(worst, 1e-9);
}

// Drained: every grain at the boundary value after compression (+ rho_f g.x with gravity),
// no cavity, no net force on the body without gravity; the wall stiffness is zero.
TEST(Mode, DrainedHoldsTheBoundaryValue)
{
  for (int grav = 0; grav < 2; ++grav) {
    TestPack p = random_pack(1200, 0.5e-3, 0.58, 22);
    drain_bottom(p, 3e6);
    Params P = water(p);
    P.mode = MODE_DRAINED;
    if (grav) { P.rho_f = 1000.0; P.g[2] = -9.81; }
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    p.set_all(COL_P, 0.0);
    ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
    for (int k = 0; k < 3; ++k) {
      compress(p, 1e-4);
      f = p.frame(2.0 * P.h);
      ASSERT_EQ(up.advance(f, p.rows.data(), 1e-5, p.comm).code, Status::OK);
    }
    double worst = 0.0, F[3] = {0, 0, 0}, Fs = 0.0;
    for (int i = 0; i < p.n(); ++i) {
      const double want = 3e6 - (grav ? P.rho_f * 9.81 * p.x[3 * i + 2] : 0.0);
      worst = std::max(worst, std::fabs(p.store[i][COL_P] - want));
      EXPECT_EQ(p.store[i][COL_CAV], 0.0);
      for (int d = 0; d < 3; ++d) F[d] += p.store[i][COL_FX + d];
      Fs += std::fabs(p.store[i][COL_FZ]);
    }
    std::printf("drained (gravity %d): largest |p - value| %.3g Pa; net force %.3g %.3g %.3g N (sum |Fz| %.3g)\n",
                grav, worst, F[0], F[1], F[2], Fs);
    EXPECT_LT(worst, 1e-6);
    if (!grav)
      for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(F[d]), 1e-9 * Fs);
  }
}

TEST(Mode, DrainedNeedsOneBoundaryValue)
{
  TestPack p = random_pack(600, 0.5e-3, 0.58, 23);
  Params P = water(p);
  P.mode = MODE_DRAINED;
  {
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    const Status s = up.prepare(f, p.rows.data(), p.comm);
    EXPECT_EQ(s.code, Status::MODE);
    EXPECT_NE(s.message.find("needs a drained boundary"), std::string::npos) << s.message;
  }
  drain_bottom(p, 1e6);
  p.held_p.push_back(2e6);
  for (int i = 0; i < p.n(); ++i)
    if (p.x[3 * i + 2] > p.hi[2] - 1.0e-3) p.held[i] = 1;
  Update up(P);
  Frame f = p.frame(2.0 * P.h);
  const Status s = up.prepare(f, p.rows.data(), p.comm);
  EXPECT_EQ(s.code, Status::MODE);
  EXPECT_NE(s.message.find("different pressures"), std::string::npos) << s.message;
}

// Drainage length: to a drained plane, exactly the largest distance to it; to a drained
// group, the path along kernel pairs, within 15% above the straight-line distance to the
// nearest drained grain (brute force); sealed, half the largest extent.
TEST(Mode, DrainageLength)
{
  TestPack p = random_pack(1500, 0.5e-3, 0.58, 24, nullptr, 0.2, 3.0);
  Params P = water(p);
  double zmin = 1e300, zmax = -1e300, ext = 0.0;
  for (int d = 0; d < 3; ++d) {
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < p.n(); ++i) { lo = std::min(lo, p.x[3 * i + d]); hi = std::max(hi, p.x[3 * i + d]); }
    ext = std::max(ext, 0.5 * (hi - lo));
    if (d == 2) { zmin = lo; zmax = hi; }
  }
  {
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
    bool sealed = false;
    EXPECT_NEAR(up.drainage_length(f, p.comm, &sealed), ext, 1e-12 * ext);
    EXPECT_TRUE(sealed);
    f.drained_walls.push_back(DrainedPlane{2, p.lo[2], 0.0});
    EXPECT_NEAR(up.drainage_length(f, p.comm, &sealed), zmax - p.lo[2], 1e-12);
    EXPECT_FALSE(sealed);
  }
  drain_bottom(p, 0.0);
  Update up(P);
  Frame f = p.frame(2.0 * P.h);
  ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  bool sealed = true;
  const double L = up.drainage_length(f, p.comm, &sealed);
  double Le = 0.0;
  for (int i = 0; i < p.n(); ++i) {
    double dm = 1e300;
    for (int j = 0; j < p.n(); ++j)
      if (p.held[j] >= 0) {
        const double dx = p.x[3 * i] - p.x[3 * j], dy = p.x[3 * i + 1] - p.x[3 * j + 1], dz = p.x[3 * i + 2] - p.x[3 * j + 2];
        dm = std::min(dm, std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    Le = std::max(Le, dm);
  }
  std::printf("drainage length to the bottom group: %.4g m along pairs, %.4g m straight (column %.4g m)\n", L, Le,
              zmax - zmin);
  EXPECT_FALSE(sealed);
  EXPECT_GE(L, Le * (1.0 - 1e-12));
  EXPECT_LE(L, 1.15 * Le);
}

// The scene numbers and the limits at which the report warns (sp_scene.h).
TEST(Mode, SceneReport)
{
  // walls: z pair 10 mm apart, shortened by 1e-5 m in 1 ms while its contact stress rose by
  // 2 MPa (M = 2e6 / 1e-3 = 2 GPa); a lone x wall is no pair
  std::vector<WallSample> w0 = {{2, 0.0, 1e6}, {2, 10e-3, 1e6}, {0, 1.0, 0.0}}, w1 = w0;
  w1[1].pos = 9.99e-3;
  w1[0].stress = w1[1].stress = 3e6;
  double erate, M;
  wall_scene(w0, w1, 1e-3, &erate, &M);
  EXPECT_NEAR(erate, 1.0, 1e-9);
  EXPECT_NEAR(M, 2e9, 1e-3);
  wall_scene(w0, w0, 1e-3, &erate, &M);
  EXPECT_EQ(erate, 0.0);
  EXPECT_TRUE(std::isnan(M));
  w1[0].stress = w1[1].stress = 0.0;  // unloaded while shortening: no modulus
  wall_scene(w0, w1, 1e-3, &erate, &M);
  EXPECT_TRUE(std::isnan(M));

  Params P;
  P.n0 = 0.15;
  P.k0 = 1e-17;
  P.Kd = 1e10;
  Scene s;
  s.L = 5e-3;
  // t_d with the skeleton's compliance alpha^2/K_d added to the storage
  const double td = s.L * s.L * (0.15 / 2.2e9 + 1.0 / 1e10) / (1e-17 / 1e-3);
  s.erate = 2.0;
  s.t_run = 1e-3 * td;
  SceneReport r = scene_report(P, s);
  EXPECT_NEAR(r.td, td, 1e-12 * td);
  EXPECT_NEAR(r.Pi, 2.0 * td, 1e-12 * td);
  EXPECT_NEAR(r.B, 1.0 / (1.0 + 1e10 * 0.15 / 2.2e9), 1e-12);
  EXPECT_NEAR(r.stiffening, 1.0 + 2.2e9 / (0.15 * 1e10), 1e-12);
  EXPECT_NE(r.warning.find("undrained"), std::string::npos) << r.warning;
  EXPECT_NE(r.line.find("Pi ="), std::string::npos) << r.line;
  s.t_run = td;  // between the limits: coupled is the model
  EXPECT_TRUE(scene_report(P, s).warning.empty());
  s.t_run = 1e3 * td;
  s.erate = 1e-6 / td;
  r = scene_report(P, s);
  EXPECT_NE(r.warning.find("mode drained gives"), std::string::npos) << r.warning;
  s.sealed = true;  // a sealed body never drains
  EXPECT_TRUE(scene_report(P, s).warning.empty());
  s.sealed = false;
  // without a skeleton modulus t_d is only a lower bound: no drained advice
  P.Kd = NAN;
  EXPECT_TRUE(scene_report(P, s).warning.empty());
  EXPECT_NE(scene_report(P, s).line.find("lower bound"), std::string::npos);
  s.M = 1e10;  // the same modulus from the walls
  EXPECT_NE(scene_report(P, s).warning.find("mode drained gives"), std::string::npos);
  EXPECT_NEAR(scene_report(P, s).td, td, 1e-12 * td);
  P.mode = MODE_UNDRAINED;
  EXPECT_NE(scene_report(P, s).warning.find("use mode coupled"), std::string::npos);
  s.t_run = 1e-3 * td;
  EXPECT_TRUE(scene_report(P, s).warning.empty());
  P.mode = MODE_DRAINED;
  EXPECT_NE(scene_report(P, s).warning.find("use mode coupled"), std::string::npos);
  s.t_run = 1e3 * td;
  EXPECT_TRUE(scene_report(P, s).warning.empty());
}

// SceneLog (what the fix keeps between runs): a line when the time since the first run has
// doubled since the last line, each kind of WARNING once.
TEST(Mode, SceneLogDoublesAndWarnsOnce)
{
  TestPack p = random_pack(400, 0.5e-3, 0.58, 25);
  drain_bottom(p, 5e6);
  Params P = water(p);
  P.k0 = 1e-19;  // t_d ~ 1 s: runs of microseconds are undrained
  Update up(P);
  Frame f = p.frame(2.0 * P.h);
  p.set_all(COL_P, 5e6);
  ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  SceneLog log;
  const std::vector<WallSample> w;
  std::string line, warn;
  log.start(P, up, f, p.comm, 0, w);
  ASSERT_TRUE(log.finish(P, up, p.comm, 100, 1e-8, w, 0.1, &line, &warn));
  EXPECT_NE(line.find("drainage length"), std::string::npos) << line;
  EXPECT_NE(warn.find("is undrained"), std::string::npos) << warn;
  log.start(P, up, f, p.comm, 100, w);
  EXPECT_FALSE(log.finish(P, up, p.comm, 150, 1e-8, w, 0.1, &line, &warn));  // 1.5x: no line
  log.start(P, up, f, p.comm, 150, w);
  ASSERT_TRUE(log.finish(P, up, p.comm, 200, 1e-8, w, 0.1, &line, &warn));  // 2x: a line
  EXPECT_TRUE(warn.empty()) << warn;                                         // warned already
}

// mode undrained over a planned run longer than 0.1 t_d: a WARNING at the start, once;
// none for a short run or another mode.
TEST(Mode, UndrainedWarnsAtTheStart)
{
  TestPack p = random_pack(400, 0.5e-3, 0.58, 25);
  drain_bottom(p, 5e6);
  Params P = water(p);
  P.k0 = 1e-19;
  P.Kd = 1e10;
  Update up(P);
  Frame f = p.frame(2.0 * P.h);
  ASSERT_EQ(up.prepare(f, p.rows.data(), p.comm).code, Status::OK);
  const std::vector<WallSample> w;
  Scene sc;
  bool sealed = false;
  sc.L = up.drainage_length(f, p.comm, &sealed);
  sc.sealed = sealed;
  const double td = scene_report(P, sc).td;
  ASSERT_TRUE(td > 0.0 && std::isfinite(td));
  SceneLog coupled;
  EXPECT_TRUE(coupled.start(P, up, f, p.comm, 0, w, td).empty());  // mode coupled: no advice here
  P.mode = MODE_UNDRAINED;
  SceneLog log;
  EXPECT_TRUE(log.start(P, up, f, p.comm, 0, w, 0.05 * td).empty());
  const std::string warn = log.start(P, up, f, p.comm, 0, w, 0.2 * td);
  EXPECT_NE(warn.find("mode undrained, but the run lasts 0.2 t_d"), std::string::npos) << warn;
  EXPECT_NE(warn.find("planned run"), std::string::npos) << warn;
  EXPECT_TRUE(log.start(P, up, f, p.comm, 0, w, 0.2 * td).empty());  // once
}

// The kernel length at the first init (kernel_length): h_over_d x the mean diameter, or the
// deck's h; no particles is an ERROR for h_over_d; below 1.15 mean diameters a WARNING.
TEST(Mode, KernelLength)
{
  KernelLength k = kernel_length(1.2, 0.0, 2.0e-3 * 100, 100.0);  // 100 grains of 2 mm
  EXPECT_NEAR(k.h, 2.4e-3, 1e-15);
  EXPECT_TRUE(k.error.empty());
  EXPECT_TRUE(k.warning.empty());
  EXPECT_FALSE(kernel_length(1.2, 0.0, 0.0, 0.0).error.empty());
  k = kernel_length(0.0, 2.1e-3, 2.0e-3 * 100, 100.0);  // h given: 1.05 d
  EXPECT_EQ(k.h, 2.1e-3);
  EXPECT_NE(k.warning.find("1.05 mean diameters"), std::string::npos) << k.warning;
  EXPECT_TRUE(kernel_length(0.0, 2.1e-3, 0.0, 0.0).warning.empty());  // no grains yet: nothing to compare
}
