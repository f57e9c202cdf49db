// Virtual-work check of the fluid force against the strain measure (bench/virtual_work/run.sh):
// trials 0, 1 random grain displacements of 1e-9 m, trial 2 an affine dilation of 1e-7.
// Usage: virtual_work gradient|adjoint
#include <cstdio>
#include <cstring>
#include <random>
#include "sp_testpack.h"
using namespace PoreSP; using namespace PoreSPTest;
int main(int argc, char **argv) {
  const bool adj = argc > 1 && !std::strcmp(argv[1], "adjoint");
  TestPack base = random_pack(1500, 0.5e-3, 0.58, 31);
  double d = 0; for (double r : base.r) d += 2 * r; d /= base.r.size();
  for (int noise = 0; noise < 3; ++noise)
  for (int trial = 0; trial < 3; ++trial) {
    TestPack p = base;
    Params P; P.h = 1.2 * d; P.n0 = 0.15; P.k0 = 1e-30; P.Kf = 2.2e9; P.adjoint = adj;
    Update up(P);
    Frame f = p.frame(2.0 * P.h);
    std::mt19937 rng(100 + trial); std::normal_distribution<double> N(0, 1);
    for (int i = 0; i < p.n(); ++i)
      p.store[i][COL_P] = 5e6 + 1e8 * p.x[3*i+2] + (noise == 0 ? 0.0 : noise == 1 ? 1e5 : 1e6) * N(rng);
    up.prepare(f, p.rows.data(), p.comm);
    std::vector<double> F(3 * p.n()), pold(p.n()), om(p.n()), e0(p.n());
    for (int i = 0; i < p.n(); ++i) { for (int k = 0; k < 3; ++k) F[3*i+k] = p.store[i][COL_FX+k];
      pold[i] = p.store[i][COL_P]; om[i] = p.store[i][COL_OMEGA]; e0[i] = p.store[i][COL_EPSV]; }
    double WF = 0, Wp = 0, Wabs = 0;
    const double s = 1e-9;
    for (int i = 0; i < p.n(); ++i) for (int k = 0; k < 3; ++k) {
      const double dx = s * N(rng) * (trial == 2 ? 0.0 : 1.0) + (trial == 2 ? 1e-7 * p.x[3*i+k] : 0.0);
      p.x[3*i+k] += dx; WF += F[3*i+k] * dx; }
    f = p.frame(2.0 * P.h);
    up.advance(f, p.rows.data(), 1e-9, p.comm);
    for (int i = 0; i < p.n(); ++i) { const double de = p.store[i][COL_EPSV] - e0[i];
      Wp += om[i] * pold[i] * de; Wabs += std::fabs(om[i] * pold[i] * de); }
    printf("%s noise %d trial %d (%s): W_force %.6g  W_pdV %.6g  diff/|sum| %.3g\n", adj ? "adjoint " : "gradient", noise, trial,
           trial == 2 ? "affine" : "random", WF, Wp, (WF - Wp) / Wabs);
  }
}
