// Unit tests of the host-independent kernels of fix sp/wall/servo (sp_wall.h).
#include <cmath>

#include <gtest/gtest.h>

#include "sp_wall.h"

using namespace PoreSP;

TEST(SPWall, EffectiveModulus)
{
  // same material on both sides: E* = E / (2 (1 - nu^2))
  EXPECT_NEAR(effective_modulus(1e8, 0.25, 1e8, 0.25), 1e8 / (2 * (1 - 0.0625)), 1e-6);
  // rigid wall: E* = E / (1 - nu^2)
  EXPECT_NEAR(effective_modulus(7e10, 0.3, 1e300, 0.0), 7e10 / 0.91, 1e-3);
}

TEST(SPWall, HertzForceAndStiffness)
{
  const double Es = 5e7, r = 2e-3, m = 1e-4, d = 1e-5;
  PlaneContact c = hertz_plane(Es, r, m, d, 0.0, 0.1);
  const double F = 4.0 / 3.0 * Es * std::sqrt(r) * std::pow(d, 1.5);
  EXPECT_NEAR(c.f_elastic, F, 1e-12 * F);
  EXPECT_NEAR(c.fn, F, 1e-12 * F);  // no relative velocity: no damping force
  // tangent stiffness = dF/d(delta) by central differences
  const double h = 1e-9;
  const double kfd = (hertz_plane(Es, r, m, d + h, 0, 0).f_elastic -
                      hertz_plane(Es, r, m, d - h, 0, 0).f_elastic) / (2 * h);
  EXPECT_NEAR(c.kn, kfd, 1e-6 * kfd);
  EXPECT_NEAR(c.damp, 2 * 0.1 * std::sqrt(c.kn * m), 1e-12 * c.damp);
  // inverse: overlap under the load F
  EXPECT_NEAR(hertz_plane_overlap(Es, r, F), d, 1e-12 * d);
}

TEST(SPWall, HertzDampingSignAndNoTension)
{
  const double Es = 5e7, r = 2e-3, m = 1e-4, d = 1e-5;
  PlaneContact rest = hertz_plane(Es, r, m, d, 0.0, 0.3);
  PlaneContact in = hertz_plane(Es, r, m, d, -0.01, 0.3);   // approaching: more force
  PlaneContact out = hertz_plane(Es, r, m, d, +0.01, 0.3);  // separating: less force
  EXPECT_GT(in.fn, rest.fn);
  EXPECT_LT(out.fn, rest.fn);
  EXPECT_NEAR(in.fn - rest.fn, rest.damp * 0.01, 1e-9 * rest.fn);
  PlaneContact fast = hertz_plane(Es, r, m, d, +100.0, 0.3);  // would be tensile
  EXPECT_EQ(fast.fn, 0.0);
  PlaneContact none = hertz_plane(Es, r, m, -1e-6, -1.0, 0.3);
  EXPECT_EQ(none.fn, 0.0);
  EXPECT_EQ(none.kn, 0.0);
}

TEST(SPWall, DampingIsFractionOfCritical)
{
  // linearised contact of a mass on the spring kn with c = 2 beta sqrt(kn m):
  // integrate the free oscillation of a small perturbation and compare the decay of
  // the amplitude over one period with exp(-2 pi beta / sqrt(1 - beta^2)).
  const double Es = 5e7, r = 2e-3, m = 1e-4, beta = 0.1, F0 = 1.0;
  const double d0 = hertz_plane_overlap(Es, r, F0);
  const double k = hertz_plane(Es, r, m, d0, 0, beta).kn;
  const double w = std::sqrt(k / m), T = 2 * M_PI / (w * std::sqrt(1 - beta * beta));
  const double dt = T / 20000;
  double x = 1e-4 * d0, v = 0.0;  // extra overlap, its rate
  double peak = x;
  const int n = static_cast<int>(T / dt + 0.5);
  for (int s = 0; s < n; ++s) {  // velocity Verlet with the force at the current state
    PlaneContact c = hertz_plane(Es, r, m, d0 + x, -v, beta);
    double a = -(c.fn - F0) / m;
    v += 0.5 * dt * a;
    x += dt * v;
    c = hertz_plane(Es, r, m, d0 + x, -v, beta);
    a = -(c.fn - F0) / m;
    v += 0.5 * dt * a;
  }
  const double expect = std::exp(-2 * M_PI * beta / std::sqrt(1 - beta * beta));
  EXPECT_NEAR(x / peak, expect, 0.01 * expect);
}

TEST(SPWall, ServoSignAndClamp)
{
  const double dt = 1e-6, vmax = 0.5;
  // hi face (opening = +1): too much force opens (+), too little closes (-)
  EXPECT_GT(servo_velocity(2.0, 1.0, +1, 0.0, 1e5, 0.0, dt, 0.5, vmax), 0.0);
  EXPECT_LT(servo_velocity(0.5, 1.0, +1, 0.0, 1e5, 0.0, dt, 0.5, vmax), 0.0);
  // lo face: mirrored
  EXPECT_LT(servo_velocity(2.0, 1.0, -1, 0.0, 1e5, 0.0, dt, 0.5, vmax), 0.0);
  EXPECT_GT(servo_velocity(0.5, 1.0, -1, 0.0, 1e5, 0.0, dt, 0.5, vmax), 0.0);
  EXPECT_EQ(servo_velocity(1.0, 1.0, +1, 0.0, 1e5, 0.0, dt, 0.5, vmax), 0.0);
  // no contact: close at vmax
  EXPECT_EQ(servo_velocity(0.0, 1.0, +1, 0.0, 0.0, 0.0, dt, 0.5, vmax), -vmax);
  EXPECT_EQ(servo_velocity(0.0, 1.0, -1, 0.0, 0.0, 0.0, dt, 0.5, vmax), vmax);
  // clamp
  EXPECT_EQ(servo_velocity(1e6, 1.0, +1, 0.0, 1.0, 0.0, dt, 0.5, vmax), vmax);
}

TEST(SPWall, ServoAutomaticLaw)
{
  const double K = 2e5, C = 3.0, dt = 1e-6;
  const double v = servo_velocity(1.2, 1.0, +1, 0.0, K, C, dt, 0.5, 1e9);
  EXPECT_NEAR(v, 0.5 * 0.2 / (K * dt + C), 1e-15);
}

TEST(SPWall, ServoFixedGainLawAndCap)
{
  const double dt = 1e-6;
  // v = g (F - Ft) / |Ft|, well below the cap
  EXPECT_NEAR(servo_velocity(1.1, 1.0, +1, 0.01, 1e5, 0.0, dt, 0.5, 1.0), 0.01 * 0.1, 1e-15);
  EXPECT_NEAR(servo_velocity(0.9, 1.0, -1, 0.01, 1e5, 0.0, dt, 0.5, 1.0), 0.01 * 0.1, 1e-15);
  // gain above the stability cap |F - Ft| / (K dt + C): capped
  const double K = 1e8, C = 0.0;
  EXPECT_NEAR(servo_velocity(1.1, 1.0, +1, 100.0, K, C, dt, 0.5, 1e9), 0.1 / (K * dt), 1e-15);
  // zero target: finite, clamped
  EXPECT_EQ(servo_velocity(1.0, 0.0, +1, 0.01, 0.0, 0.0, dt, 0.5, 0.3), 0.3);
}

// The automatic law against a linear specimen (wall contacts K in series with a
// softer specimen Ks, quasi-static): the force converges to the target monotonically.
TEST(SPWall, ServoConvergesOnSeriesSprings)
{
  const double K = 1e6, Ks = 2e5, dt = 1e-6, Ft = 10.0;
  const double keff = K * Ks / (K + Ks);
  double x = 0.0, F = 0.0, prev_err = Ft;
  for (int s = 0; s < 200; ++s) {
    F = keff * (x > 0 ? x : 0.0);
    const double err = std::fabs(F - Ft);
    EXPECT_LE(err, prev_err + 1e-12);
    prev_err = err;
    x -= servo_velocity(F, Ft, +1, 0.0, K, 0.0, dt, 0.5, 1.0) * dt;  // closing = +x here
  }
  EXPECT_NEAR(F, Ft, 1e-6 * Ft);
}

// A specimen that creeps away from the wall (series springs whose far end moves at u,
// as a consolidating column does): the proportional law lags by u dt K / alpha (its
// steady state, C = 0); the integral part removes the lag and does not wind up while the
// wall is out of contact.
TEST(SPWall, ServoIntegralRemovesCreepLag)
{
  const double K = 1e6, Ks = 2e5, dt = 1e-6, Ft = 10.0, u = 1e-4, alpha = 0.5;
  const double keff = K * Ks / (K + Ks);
  auto run = [&](double ki, int nstep) {
    double x = Ft / keff, y = 0.0, vint = 0.0, F = Ft;
    for (int s = 0; s < nstep; ++s) {
      F = keff * (x - y > 0 ? x - y : 0.0);
      double v = servo_velocity(F, Ft, +1, 0.0, K, 0.0, dt, alpha, 1.0);
      v = servo_integral(v, vint, ki, true, 1.0);
      x -= v * dt;  // closing = +x here
      y += u * dt;
    }
    return Ft - F;
  };
  const double lag = u * dt * K / alpha;
  EXPECT_NEAR(run(0.0, 20000), lag, 1e-3 * lag);
  EXPECT_LT(std::fabs(run(0.003, 20000)), 1e-3 * lag);
  EXPECT_LT(std::fabs(run(0.02, 20000)), 1e-3 * lag);
  // ki = 0 is the proportional law itself; out of contact the integral is held
  double vint = 0.25;
  EXPECT_EQ(servo_integral(0.1, vint, 0.0, true, 1.0), 0.1);
  EXPECT_EQ(servo_integral(0.1, vint, 0.5, false, 1.0), 0.35);
  EXPECT_EQ(vint, 0.25);
  EXPECT_EQ(servo_integral(0.9, vint, 0.5, true, 1.0), 1.0);  // within vmax
  EXPECT_EQ(vint, 0.7);
}
