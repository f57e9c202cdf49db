// Kernel unit tests: normalisation, derivative, support (sp_kernel.h).
#include <gtest/gtest.h>

#include <cmath>

#include "sp_kernel.h"

using PoreSP::Kernel;

namespace {

// int_0^{2h} W(r) * measure(r) dr by composite Simpson, measure 4 pi r^2 (3D) or 2 pi r (2D)
double integral(const Kernel &k)
{
  const int n = 20000;
  const double R = k.support(), dr = R / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double meas = (k.dim == 3) ? 4.0 * M_PI * r * r : 2.0 * M_PI * r;
    const double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += wgt * k.W(r) * meas;
  }
  return s * dr / 3.0;
}

struct Case { PoreSP::KernelType t; int dim; };

class KernelTest : public ::testing::TestWithParam<Case> {};

TEST_P(KernelTest, NormalisedToOne)
{
  for (double h : {1e-3, 0.37, 2.0}) {
    Kernel k(GetParam().t, GetParam().dim, h);
    EXPECT_NEAR(integral(k), 1.0, 1e-9) << "h = " << h;
  }
}

TEST_P(KernelTest, DerivativeMatchesFiniteDifference)
{
  Kernel k(GetParam().t, GetParam().dim, 0.5);
  for (double r = 0.01; r < 0.999; r += 0.0137) {
    const double e = 1e-6;
    const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
    EXPECT_NEAR(k.dWdr(r), fd, 1e-6 * (1.0 + std::fabs(fd))) << "r = " << r;
  }
}

// d/dr (W'/r), used by the frozen geometry's surface vectors: central differences of
// g = W'/r over the support (away from r = 0 and from the cubic spline's kink at q = 1)
TEST_P(KernelTest, GDerivativeMatchesFiniteDifference)
{
  const Kernel k(GetParam().t, GetParam().dim, 1.3e-3);
  auto g = [&k](double r) { return k.dWdr(r) / r; };
  for (double q = 0.05; q < 1.99; q += 0.037) {
    if (std::fabs(q - 1.0) < 0.01) continue;
    const double r = q * k.h, e = 1e-6 * k.h;
    const double fd = (g(r + e) - g(r - e)) / (2.0 * e);
    EXPECT_NEAR(k.dgdr(r), fd, 1e-6 * (std::fabs(fd) + k.sigma / (k.h * k.h * k.h))) << "q = " << q;
  }
  EXPECT_EQ(k.dgdr(2.0 * k.h), 0.0);
}

TEST_P(KernelTest, EvalEqualsSeparateCalls)
{
  Kernel k(GetParam().t, GetParam().dim, 0.5);
  for (double r = 0.0; r < 1.2; r += 0.0173) {
    double w, dw;
    k.eval(r, w, dw);
    EXPECT_NEAR(w, k.W(r), 1e-14 * k.W(0.0));
    EXPECT_NEAR(dw, k.dWdr(r), 1e-14 * k.W(0.0));
  }
}

TEST_P(KernelTest, CompactSupportPositiveDecreasing)
{
  Kernel k(GetParam().t, GetParam().dim, 0.5);
  EXPECT_EQ(k.W(1.0), 0.0);
  EXPECT_EQ(k.W(1.5), 0.0);
  EXPECT_EQ(k.dWdr(1.2), 0.0);
  double prev = k.W(0.0);
  for (double r = 0.001; r < 1.0; r += 0.001) {
    EXPECT_GE(k.W(r), 0.0);
    EXPECT_LE(k.W(r), prev + 1e-15);
    EXPECT_LE(k.dWdr(r), 0.0);
    prev = k.W(r);
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest,
                         ::testing::Values(Case{PoreSP::KERNEL_WENDLAND_C2, 3},
                                           Case{PoreSP::KERNEL_WENDLAND_C2, 2},
                                           Case{PoreSP::KERNEL_CUBIC_SPLINE, 3},
                                           Case{PoreSP::KERNEL_CUBIC_SPLINE, 2}));

}  // namespace
