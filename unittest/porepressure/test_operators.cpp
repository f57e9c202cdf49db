// Operator tests on a lattice (sp_pairlist.h, sp_operators.h): the same functions the
// fix calls. Exact answers: S = pi/6 (simple cubic, touching spheres), grad(3x) = 3,
// lap(x^2) = 2, lap(linear) = 0 in the interior; fluid volume conserved everywhere;
// uniform excess pressure gives no interior force, no net force, outward surface load.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sp_args.h"
#include "sp_reference.h"
#include "sp_frozen.h"
#include "sp_sweeps.h"
#include "sp_poro.h"
#include "sp_simd.h"

using namespace PoreSP;

// The strain sweep with the outputs these tests do not read in scratch arrays.
static void div_sweep(bool avx2, HalfPairList &H, const double *xs, const double *om, const double *u, int dim,
                      const Plane *pl, int npl, const Kernel &k, const double *kap, const double *ss, double *acc,
                      double *div, double *diag, double *Ls = nullptr, double *dsum = nullptr)
{
  const int nl = H.nlocal;
  std::vector<double> Lf(6 * nl), lam(nl), shep(nl), mtr(nl);
  DivOut out{div, diag, Lf.data(), lam.data(), shep.data(), mtr.data(), Ls, dsum};
  if (avx2) half_divergence_diag_avx2(H, xs, om, u, dim, pl, npl, k, kap, ss, acc, out);
  else half_divergence_diag(H, xs, om, u, dim, pl, npl, k, kap, ss, acc, out);
}
#define DIV_SWEEP(...) div_sweep(false, __VA_ARGS__)
#define DIV_SWEEP_AVX2(...) div_sweep(true, __VA_ARGS__)

namespace {

struct Lattice {
  int nside, dim;
  double a;
  std::vector<std::vector<double>> x;
  std::vector<double> vol;
  std::vector<int> active;
  Lattice(int n, double spacing, int d) : nside(n), dim(d), a(spacing)
  {
    const int nz = (d == 3) ? n : 1;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          x.push_back({i * a, j * a, k * a});
          const double r = 0.5 * a;
          vol.push_back(d == 3 ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r);
        }
    active.assign(x.size(), 1);
  }
  int size() const { return static_cast<int>(x.size()); }
  // at least `layers` spacings away from every face
  bool interior(int i, int layers) const
  {
    for (int d = 0; d < dim; ++d) {
      const int c = static_cast<int>(std::lround(x[i][d] / a));
      if (c < layers || c > nside - 1 - layers) return false;
    }
    return true;
  }
};

struct PackSetup {
  Lattice lat;
  Kernel k;
  PairList L;
  std::vector<double> S, omega;
  PackSetup(int n, double h_over_a, int dim, KernelType t = KERNEL_WENDLAND_C2)
      : lat(n, 1.0e-3, dim), k(t, dim, h_over_a * 1.0e-3)
  {
    L.build(lat.size(), lat.size(), lat.x, lat.active.data(), k.support());
    L.update_geometry(lat.x, k);
    S.resize(lat.size());
    omega.resize(lat.size());
    for (int i = 0; i < lat.size(); ++i) {
      S[i] = solid_fraction(L, i, lat.vol.data(), k.W(0.0));
      omega[i] = lat.vol[i] / S[i];
    }
  }
  int layers() const { return static_cast<int>(std::ceil(k.support() / lat.a)) + 1; }
  // div(grad p) with kappa = 1, S_s = 1
  double laplacian(int i, const std::vector<double> &p) const
  {
    std::vector<double> one(lat.size(), 1.0), coef(L.size());
    diffusion_row(L, i, Field(omega.data()), Field(one.data()), 1.0, eta2_factor() * k.h * k.h, coef.data());
    return apply_row(L, i, coef.data(), Field(p.data()));
  }
};

TEST(Lattice3D, SolidFractionInterior)
{
  PackSetup s(14, 1.5, 3);
  int n = 0;
  for (int i = 0; i < s.lat.size(); ++i)
    if (s.lat.interior(i, s.layers())) {
      EXPECT_NEAR(s.S[i], M_PI / 6.0, 0.01 * M_PI / 6.0);
      ++n;
    }
  EXPECT_GT(n, 0);
}

TEST(Lattice3D, GradientOfLinearField)
{
  for (bool sym : {false, true}) {
    PackSetup s(14, 1.5, 3);
    std::vector<double> p(s.lat.size());
    for (int i = 0; i < s.lat.size(); ++i) p[i] = 3.0 * s.lat.x[i][0] - 2.0 * s.lat.x[i][1] + 1.0;
    for (int i = 0; i < s.lat.size(); ++i) {
      if (!s.lat.interior(i, s.layers())) continue;
      double G[3];
      gradient(s.L, i, s.lat.x, Field(s.omega.data()), Field(p.data()), 0.0, sym, G);
      EXPECT_NEAR(G[0], 3.0, 0.03) << "symmetric " << sym;
      EXPECT_NEAR(G[1], -2.0, 0.02) << "symmetric " << sym;
      EXPECT_NEAR(G[2], 0.0, 0.01) << "symmetric " << sym;
    }
  }
}

TEST(Lattice3D, LaplacianOfQuadraticAndLinear)
{
  for (double hoa : {1.5, 2.0}) {
    PackSetup s(16, hoa, 3);
    const double a = s.lat.a;
    std::vector<double> q(s.lat.size()), lin(s.lat.size());
    for (int i = 0; i < s.lat.size(); ++i) {
      const double xx = s.lat.x[i][0] / a, yy = s.lat.x[i][1] / a;
      q[i] = xx * xx + 0.5 * yy * yy;  // lap = (2 + 1) / a^2
      lin[i] = 4.0 * xx - yy;
    }
    int n = 0;
    for (int i = 0; i < s.lat.size(); ++i) {
      if (!s.lat.interior(i, s.layers())) continue;
      EXPECT_NEAR(s.laplacian(i, q) * a * a, 3.0, 0.03) << "h/a = " << hoa;
      // not exactly 0: the neighbours' Omega_j feel the surface one support further out
      EXPECT_NEAR(s.laplacian(i, lin) * a * a, 0.0, 1e-3) << "h/a = " << hoa;
      ++n;
    }
    EXPECT_GT(n, 0);
  }
}

// Drained wall (dirichlet_row / apply_images): with the plane half a spacing below the
// bottom layer, real particles and their antisymmetric images form one unbroken lattice,
// so a field linear in z with p = p_w on the plane has zero Laplacian also next to the
// wall, exactly (uniform Omega: the property is the geometry's). Without the images the
// truncated kernel is a no-flux face and the same field gives a non-zero Laplacian.
// A uniform p above p_w drains into the wall (negative rate), at a rate
// that does not depend on the offset of the plane along it.
TEST(Lattice3D, DrainedWallImagesContinueLinearField)
{
  PackSetup s(14, 1.5, 3);
  const double a = s.lat.a, zw = -0.5 * a, pw = 3.0e3, G = 2.0e5;
  const int n = s.lat.size();
  std::vector<double> om(n, a * a * a), one(n, 1.0), p(n), pu(n, pw + 100.0), coef(s.L.size());
  for (int i = 0; i < n; ++i) p[i] = pw + G * (s.lat.x[i][2] - zw);
  const double eta2 = eta2_factor() * s.k.h * s.k.h;
  int tested = 0;
  for (int i = 0; i < n; ++i) {
    const int cx = static_cast<int>(std::lround(s.lat.x[i][0] / a));
    const int cy = static_cast<int>(std::lround(s.lat.x[i][1] / a));
    const int cz = static_cast<int>(std::lround(s.lat.x[i][2] / a));
    const int L = s.layers();
    if (cx < L || cx > 13 - L || cy < L || cy > 13 - L || (cz + 0.5) * a >= s.k.support()) continue;
    const double diag = diffusion_row(s.L, i, Field(om.data()), Field(one.data()), 1.0, eta2, coef.data());
    const double lap_real = apply_row(s.L, i, coef.data(), Field(p.data()));
    std::vector<ImageTerm> img;
    const double dimg = dirichlet_row(s.L, i, s.lat.x, Field(om.data()), Field(one.data()), 1.0, eta2, s.k, 2, zw, img, pw);
    const double lap = lap_real + apply_images(img.data(), static_cast<int>(img.size()), Field(p.data()));
    const double scale = (diag + dimg) * G * a;  // size of one term
    if (cz == 0) ASSERT_GT(dimg, 0.0) << "particle " << i;
    EXPECT_NEAR(lap / scale, 0.0, 1e-12) << "particle " << i << " layer " << cz;
    if (cz == 0) EXPECT_GT(std::fabs(lap_real) / scale, 0.05) << "truncated kernel should not see the wall";
    // uniform excess over p_w: only the images act, and they drain
    const double lu = apply_row(s.L, i, coef.data(), Field(pu.data())) +
                      apply_images(img.data(), static_cast<int>(img.size()), Field(pu.data()));
    EXPECT_NEAR(lu, -2.0 * 100.0 * dimg, 1e-9 * 200.0 * (diag + dimg));
    ++tested;
  }
  EXPECT_GT(tested, 10);
  // far from the plane: no image terms
  std::vector<ImageTerm> none;
  EXPECT_EQ(dirichlet_row(s.L, 0, s.lat.x, Field(om.data()), Field(one.data()), 1.0, eta2, s.k, 2, zw - 10 * a, none), 0.0);
  EXPECT_TRUE(none.empty());
}

// A drained wall on a disordered pack (half_wall_moments): pairs + images alone leave a
// spurious Laplacian of a field linear in the wall normal (the layered grains' first
// moment B_i is not zero); with the first-moment terms every row next to the wall reads
// zero for it, to round-off, also for a varying mobility; exactly the rows with images get
// a term. The terms are a flux to the wall: none for p = p_w.
TEST(HalfList, DrainedWallMomentsExactForLinearField)
{
  Lattice lat(10, 1.0e-3, 3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jit(-0.25e-3, 0.25e-3);
  for (auto &x : lat.x)
    for (int d = 0; d < 3; ++d) x[d] += jit(rng);
  const int n = lat.size();
  const Kernel k(KERNEL_WENDLAND_C2, 3, 1.3e-3);
  const double eta2 = eta2_factor() * k.h * k.h, pos = -0.55e-3, pw = 2e5, G = 3e7;
  std::vector<double> xs(3 * n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) xs[3 * i + d] = lat.x[i][d];
  HalfPairList H;
  H.build(n, n, xs.data(), lat.active.data(), k.support() + 0.1e-3);
  std::vector<double> S(n), om(n), kap(n), ss(n), p(n), flat(n, pw), lap(n), acc(NDIV * n), div(n), diag(n),
      u(3 * n, 0.0);
  half_geometry(H, xs.data(), k, eta2, 1.0, lat.vol.data(), S.data());
  for (int i = 0; i < n; ++i) {
    om[i] = lat.vol[i] / 0.6;
    kap[i] = 1e-14 * (1.0 + 0.5 * std::cos(2e3 * lat.x[i][1]));
    ss[i] = 1e-9;
    p[i] = pw + G * (lat.x[i][2] - pos);
  }
  DIV_SWEEP(H, xs.data(), om.data(), u.data(), 3, nullptr, 0, k, kap.data(), ss.data(), acc.data(), div.data(),
            diag.data());
  std::vector<ImageTerm> img;
  half_dirichlet_images(H, xs.data(), om.data(), kap.data(), ss.data(), eta2, k, 2, pos, pw, img);
  for (const ImageTerm &t : img) diag[t.i] += t.c;
  std::vector<WallMomentTerm> wm;
  half_wall_moments(H, xs.data(), om.data(), ss.data(), img.data(), img.size(), diag.data(), 2, pos, pw,
                    1e-3 * k.h, wm);
  half_apply(H, om.data(), p.data(), ss.data(), lap.data());
  std::vector<double> without(lap);
  for (const ImageTerm &t : img) {
    lap[t.i] += image_rate(t, p.data());
    without[t.i] += image_rate(t, p.data());
  }
  for (const WallMomentTerm &t : wm) {
    lap[t.i] += wall_moment_rate(t, p.data());
    EXPECT_EQ(wall_moment_rate(t, flat.data()), 0.0);
    EXPECT_LT(std::fabs(t.k), 0.5 * diag[t.i]) << t.i;
  }
  std::vector<char> near(n, 0), has_img(n, 0);
  for (const WallMomentTerm &t : wm) near[t.i] = 1;
  for (const ImageTerm &t : img) has_img[t.i] = 1;
  int tested = 0;
  double worst_without = 0.0;
  for (int i = 0; i < n; ++i) {
    const int cx = static_cast<int>(std::lround(lat.x[i][0] / 1e-3));
    const int cy = static_cast<int>(std::lround(lat.x[i][1] / 1e-3));
    if (cx < 2 || cx > 7 || cy < 2 || cy > 7) continue;  // away from the other faces
    EXPECT_EQ(near[i], has_img[i]) << "particle " << i;  // a term exactly where images are
    if (!has_img[i]) continue;
    const double scale = diag[i] * G * 1e-3;  // size of one term
    EXPECT_NEAR(lap[i] / scale, 0.0, 1e-10) << "particle " << i;
    worst_without = std::max(worst_without, std::fabs(without[i]) / scale);
    ++tested;
  }
  EXPECT_GT(tested, 20);
  EXPECT_GT(worst_without, 1e-3) << "pairs + images alone should not be exact on a disordered pack";
}

TEST(Lattice3D, DiffusionConservesFluidVolume)
{
  PackSetup s(10, 1.5, 3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> p(s.lat.size()), kap(s.lat.size()), ss(s.lat.size());
  for (int i = 0; i < s.lat.size(); ++i) {
    p[i] = u(rng);
    kap[i] = 1.0 + 0.9 * u(rng);  // heterogeneous mobility
    ss[i] = 1.0 + 0.5 * u(rng);
  }
  double flux = 0.0, scale = 0.0;
  std::vector<double> coef(s.L.size());
  for (int i = 0; i < s.lat.size(); ++i) {
    diffusion_row(s.L, i, Field(s.omega.data()), Field(kap.data()), ss[i], 0.01 * s.k.h * s.k.h, coef.data());
    const double dpdt = apply_row(s.L, i, coef.data(), Field(p.data()));
    flux += s.omega[i] * ss[i] * dpdt;
    scale += std::fabs(s.omega[i] * ss[i] * dpdt);
  }
  EXPECT_LT(std::fabs(flux), 1e-12 * scale);
}

TEST(Lattice3D, UniformExcessPressureLoadsOnlyTheSurface)
{
  PackSetup s(12, 1.5, 3);
  const double dp = 1.0e5;
  std::vector<double> p(s.lat.size(), dp);
  double net[3] = {0, 0, 0}, fmax = 0.0, virial = 0.0;
  const double c = 0.5 * (s.lat.nside - 1) * s.lat.a;
  for (int i = 0; i < s.lat.size(); ++i) {
    double G[3];
    gradient(s.L, i, s.lat.x, Field(s.omega.data()), Field(p.data()), 0.0, true, G);
    double F[3];
    for (int d = 0; d < 3; ++d) {
      F[d] = -s.omega[i] * G[d];
      net[d] += F[d];
      fmax = std::max(fmax, std::fabs(F[d]));
      virial += F[d] * (s.lat.x[i][d] - c);
    }
    if (s.lat.interior(i, s.layers())) {
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(F[d], 0.0, 1e-10 * dp * s.lat.a * s.lat.a);
    }
  }
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(net[d], 0.0, 1e-10 * fmax);
  // outward: the virial sum F.(x - c) is positive, of the size 3 dp V
  const double V = std::pow(s.lat.nside * s.lat.a, 3);
  EXPECT_GT(virial, 0.0);
  EXPECT_NEAR(virial / (3.0 * dp * V), 1.0, 0.1);
  // p = p_ref: exactly no force
  std::vector<double> pr(s.lat.size(), 2.5e5);
  for (int i = 0; i < s.lat.size(); ++i) {
    double G[3];
    gradient(s.L, i, s.lat.x, Field(s.omega.data()), Field(pr.data()), 2.5e5, true, G);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(G[d], 0.0);
  }
}

// The corrected divergence is exact for an affine displacement at every particle,
// surface and corner particles included (that is why it is the default strain measure).
TEST(Lattice3D, CorrectedDivergenceExactForAffineDisplacement)
{
  PackSetup s(8, 1.2, 3);
  const double A[3][3] = {{-2e-3, 3e-4, 0.0}, {1e-4, 5e-4, -2e-4}, {0.0, 7e-4, -1e-3}};
  std::vector<double> u(3 * s.lat.size());
  for (int i = 0; i < s.lat.size(); ++i)
    for (int p = 0; p < 3; ++p) {
      u[3 * i + p] = 1e-6;  // rigid shift: no strain
      for (int q = 0; q < 3; ++q) u[3 * i + p] += A[p][q] * s.lat.x[i][q];
    }
  auto uf = [&u](int j, int p) { return u[3 * j + p]; };
  const double trA = A[0][0] + A[1][1] + A[2][2];
  for (int i = 0; i < s.lat.size(); ++i)
    EXPECT_NEAR(corrected_divergence(s.L, i, s.lat.x, Field(s.omega.data()), uf, 3), trA, 1e-12)
        << "particle " << i;
}

// Wall images of the strain measure (`wall` keyword; sp_operators.h, Plane): attached to
// the wall, so (1) a rigid translation of pack and walls gives zero strain everywhere,
// reference and half-list forms alike; (2) a wall advancing into a lattice at rest is
// read as a compression of the layers at it whose sum is a fixed share of the swept
// volume, below 1 (attached images under-read it; mirror images, 2 du - u_n, would read
// more than the swept volume) and well above 0 (without images nothing would be seen).
TEST(Lattice3D, WallImagesRigidTranslation)
{
  Lattice lat(8, 1.0e-3, 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jit(-0.15e-3, 0.15e-3);
  for (auto &x : lat.x)
    for (int d = 0; d < 3; ++d) x[d] += jit(rng);
  const int n = lat.size();
  const Kernel k(KERNEL_WENDLAND_C2, 3, 1.2e-3);
  const double b[3] = {1e-6, -2e-6, 3e-6};
  std::vector<double> u(3 * n), xs(3 * n);
  for (int i = 0; i < n; ++i)
    for (int p = 0; p < 3; ++p) { xs[3 * i + p] = lat.x[i][p]; u[3 * i + p] = b[p]; }
  const Plane pl[2] = {{2, -0.5e-3, b[2]}, {0, 7.5e-3, b[0]}};  // floor and a side wall
  PairList F;
  F.build(n, n, lat.x, lat.active.data(), k.support() + 0.1e-3);
  F.update_geometry(lat.x, k);
  HalfPairList H;
  H.build(n, n, xs.data(), lat.active.data(), k.support() + 0.1e-3);
  std::vector<double> S(n), om(n), ss(n, 1.0), acc(NDIV * n), div(n), diag(n);
  half_geometry(H, xs.data(), k, eta2_factor() * k.h * k.h, 1.0, lat.vol.data(), S.data());
  for (int i = 0; i < n; ++i) om[i] = lat.vol[i] / S[i];
  DIV_SWEEP(H, xs.data(), om.data(), u.data(), 3, pl, 2, k, NULL, ss.data(), acc.data(), div.data(),
                       diag.data());
  auto uf = [&u](int j, int p) { return u[3 * j + p]; };
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(corrected_divergence(F, i, lat.x, Field(om.data()), uf, 3, pl, 2, &k), 0.0, 1e-12) << i;
    EXPECT_NEAR(div[i], 0.0, 1e-12) << i;
  }
}

TEST(Lattice3D, WallImagesAdvancingWall)
{
  const int n = 10;
  const double a = 1.0e-3, du = 1e-7;
  Lattice lat(n, a, 3);
  for (double hoa : {1.0, 1.2, 1.5}) {
    const Kernel k(KERNEL_WENDLAND_C2, 3, hoa * a);
    PairList L;
    L.build(lat.size(), lat.size(), lat.x, lat.active.data(), k.support() + 0.1e-3);
    L.update_geometry(lat.x, k);
    std::vector<double> om(lat.size());
    for (int i = 0; i < lat.size(); ++i) om[i] = lat.vol[i] / solid_fraction(L, i, lat.vol.data(), k.W(0.0));
    const Plane pl{2, -0.5 * a, du};  // the floor moves up by du, the lattice stays
    auto still = [](int, int) { return 0.0; };
    // columns away from the side faces (whose truncated kernels would mix in)
    double sum = 0.0;
    int cols = 0;
    for (int c = 3; c < n - 3; ++c) ++cols;
    for (int i = 0; i < lat.size(); ++i) {
      const bool inner = lat.x[i][0] > 2.5 * a && lat.x[i][0] < (n - 3.5) * a && lat.x[i][1] > 2.5 * a &&
                         lat.x[i][1] < (n - 3.5) * a;
      const double d = corrected_divergence(L, i, lat.x, Field(om.data()), still, 3, &pl, 1, &k);
      if (lat.x[i][2] > 3.0 * k.support()) EXPECT_EQ(d, 0.0) << i;  // beyond the images' reach
      if (inner) sum += om[i] * d;
    }
    const double swept = -du * a * a * cols * cols;
    std::printf("advancing wall, h/a %.1f: strain of the layers / swept volume = %.3f\n", hoa, sum / swept);
    // between the two limits of the images (attached: 0.59-0.73; mirror: 1.18-1.46)
    EXPECT_GT(sum / swept, 0.73) << "h/a " << hoa;
    EXPECT_LT(sum / swept, 1.18) << "h/a " << hoa;
  }
}

// What the fix computes (force_terms: difference gradient + surface vector) is exactly
// the symmetric gradient the tests above verify: -Omega G_sym = -Omega G_diff + (p - p_ref) a.
TEST(Lattice3D, ForceTermsSplitTheSymmetricGradient)
{
  PackSetup s(9, 1.5, 3);
  std::vector<double> p(s.lat.size());
  for (int i = 0; i < s.lat.size(); ++i) p[i] = 1e5 + 3e7 * s.lat.x[i][0] - 1e7 * s.lat.x[i][2];
  const double pref = 2e4;
  for (int i = 0; i < s.lat.size(); ++i) {
    double Gs[3], Gd[3], a[3];
    gradient(s.L, i, s.lat.x, Field(s.omega.data()), Field(p.data()), pref, true, Gs);
    force_terms(s.L, i, s.lat.x, Field(s.omega.data()), Field(p.data()), Gd, a);
    for (int d = 0; d < 3; ++d) {
      const double lhs = -s.omega[i] * Gs[d];
      const double rhs = -s.omega[i] * Gd[d] + (p[i] - pref) * a[d];
      EXPECT_NEAR(lhs, rhs, 1e-9 * (std::fabs(lhs) + 1e-6));
    }
  }
}

TEST(Lattice2D, SolidFractionGradientLaplacian)
{
  PackSetup s(30, 1.5, 2);
  const double a = s.lat.a;
  std::vector<double> q(s.lat.size()), lin(s.lat.size());
  for (int i = 0; i < s.lat.size(); ++i) {
    const double xx = s.lat.x[i][0] / a, yy = s.lat.x[i][1] / a;
    q[i] = xx * xx + yy * yy;  // lap = 4 / a^2
    lin[i] = 3.0 * s.lat.x[i][0];
  }
  int n = 0;
  for (int i = 0; i < s.lat.size(); ++i) {
    if (!s.lat.interior(i, s.layers())) continue;
    EXPECT_NEAR(s.S[i], M_PI / 4.0, 0.01 * M_PI / 4.0);
    EXPECT_NEAR(s.laplacian(i, q) * a * a, 4.0, 0.04);
    double G[3];
    gradient(s.L, i, s.lat.x, Field(s.omega.data()), Field(lin.data()), 0.0, false, G);
    EXPECT_NEAR(G[0], 3.0, 0.03);
    EXPECT_NEAR(G[1], 0.0, 0.01);
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(Args, StrictNumbers)
{
  double v;
  int k;
  EXPECT_TRUE(parse_number("1e5", v));
  EXPECT_EQ(v, 1e5);
  EXPECT_TRUE(parse_number("-2.5", v));
  for (const char *bad : {"", "1e5x", "abc", "nan", "inf", "1e999"}) EXPECT_FALSE(parse_number(bad, v)) << bad;
  EXPECT_TRUE(parse_positive_int("10", k));
  EXPECT_EQ(k, 10);
  for (const char *bad : {"0", "-3", "2.5", "x", ""}) EXPECT_FALSE(parse_positive_int(bad, k)) << bad;
}

TEST(Physics, PorosityAndPermeability)
{
  int cl;
  // D ln(1 - n) = -deps, exactly: compaction of 1% by volume takes 1% of the solid's room
  EXPECT_NEAR(porosity_after(0.1, std::log(0.99), 1e-4, 0.95, &cl), 1.0 - 0.9 / 0.99, 1e-15);
  EXPECT_EQ(cl, 0);
  EXPECT_EQ(porosity_after(0.1, 5.0, 1e-4, 0.95, &cl), 0.95);
  EXPECT_EQ(cl, 1);
  EXPECT_DOUBLE_EQ(kozeny_carman(1e-15, 0.1, 0.1, 1e-12), 1e-15);
  EXPECT_NEAR(kozeny_carman(1e-15, 0.1, 0.2, 1e-12), 1e-15 * 8.0 * std::pow(0.9 / 0.8, 2), 1e-28);
  EXPECT_DOUBLE_EQ(kozeny_carman(1e-15, 0.1, 0.9, 1e-14), 1e-14);  // capped
  EXPECT_DOUBLE_EQ(storage(0.1, 2.2e9, INFINITY), 0.1 / 2.2e9);
  EXPECT_DOUBLE_EQ(storage(0.1, 2.2e9, 3.7e10), 0.1 * (1.0 / 2.2e9 - 1.0 / 3.7e10));
  EXPECT_DOUBLE_EQ(harmonic(1.0, 0.0), 0.0);
  EXPECT_NEAR(terzaghi_degree(0.0, 20000), 0.0, 1e-4);
  EXPECT_NEAR(terzaghi_degree(1.0), 1.0 - 8.0 / (M_PI * M_PI) * std::exp(-M_PI * M_PI / 4.0), 1e-6);
  EXPECT_NEAR(terzaghi_pressure(1.0, 1.0, 1.0, 1e-3), 1.0, 1e-6);
  EXPECT_NEAR(terzaghi_pressure(1.0, 0.0, 1.0, 0.1), 0.0, 1e-12);
}

}  // namespace

// The fix runs the half-list sweeps (half_geometry, half_divergence_diag, half_apply,
// half_force_terms); they must give the per-particle sums above to round-off, also for
// owned particles with ghost neighbours (the last points play ghosts: no row of their
// own, no scatter to them), with a varying kappa and with a mirror wall.
namespace {
void check_half_against_reference(int dim, int nside, int nghost, KernelType kt)
{
  Lattice lat(nside, 1.0e-3, dim);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jit(-0.2e-3, 0.2e-3);
  for (auto &x : lat.x)
    for (int d = 0; d < dim; ++d) x[d] += jit(rng);
  const int nall = lat.size(), nl = nall - nghost;
  const Kernel k(kt, dim, 1.3e-3);
  const double eta2 = eta2_factor() * k.h * k.h, skin = 0.1e-3;
  PairList F;  // reference: full list at cut + skin, as the fix used to
  F.build(nl, nall, lat.x, lat.active.data(), k.support() + skin);
  F.update_geometry(lat.x, k);
  std::vector<double> xs(3 * nall);
  for (int i = 0; i < nall; ++i)
    for (int d = 0; d < 3; ++d) xs[3 * i + d] = lat.x[i][d];
  HalfPairList H;
  H.build(nl, nall, xs.data(), lat.active.data(), k.support() + skin);
  std::vector<double> S(nl);
  half_geometry(H, xs.data(), k, eta2, 1.0, lat.vol.data(), S.data());
  // fields on owned + ghost
  std::vector<double> om(nall), kap(nall), ss(nall), p(nall), u(3 * nall);
  for (int i = 0; i < nall; ++i) {
    om[i] = lat.vol[i] / (0.5 + 0.1 * std::sin(1e3 * lat.x[i][0]));
    kap[i] = 1e-14 * (1.0 + 0.5 * std::cos(2e3 * lat.x[i][1]));
    ss[i] = 1e-6 * (1.0 + 0.2 * std::sin(3e3 * lat.x[i][0]));
    p[i] = 1e5 + 3e7 * lat.x[i][0] - 1e7 * lat.x[i][1] + 5e3 * std::sin(4e3 * lat.x[i][0]);
    for (int d = 0; d < 3; ++d) u[3 * i + d] = 1e-6 * std::sin(2e3 * lat.x[i][d] + d);
  }
  const Plane pl[1] = {{0, -0.4e-3, 2e-7}};
  std::vector<double> acc(NDIV * nl), div(nl), diag(nl), lap(nl), ga(NFT * nl);
  DIV_SWEEP(H, xs.data(), om.data(), u.data(), dim, pl, 1, k, kap.data(), ss.data(), acc.data(),
                       div.data(), diag.data());
  half_apply(H, om.data(), p.data(), ss.data(), lap.data());
  half_force_terms(H, xs.data(), om.data(), p.data(), ga.data());
  std::vector<double> coef(F.size());
  auto uf = [&u](int j, int d) { return u[3 * j + d]; };
  auto rel = [](double a, double b) { return std::fabs(a - b) / (std::fabs(a) + std::fabs(b) + 1e-300); };
  for (int i = 0; i < nl; ++i) {
    EXPECT_LT(rel(S[i], solid_fraction(F, i, lat.vol.data(), k.W(0.0))), 1e-13) << i;
    const double dg = diffusion_row(F, i, Field(om.data()), Field(kap.data()), ss[i], eta2, coef.data());
    EXPECT_LT(rel(diag[i], dg), 1e-13) << i;
    const double ap = apply_row(F, i, coef.data(), Field(p.data()));
    EXPECT_NEAR(lap[i], ap, 1e-12 * dg * 1e5) << i;
    const double dv = corrected_divergence(F, i, lat.x, Field(om.data()), uf, dim, pl, 1, &k);
    EXPECT_NEAR(div[i], dv, 1e-12 * 1e-3) << i;
    double G[3], a[3];
    force_terms(F, i, lat.x, Field(om.data()), Field(p.data()), G, a);
    for (int d = 0; d < dim; ++d) {
      EXPECT_NEAR(ga[NFT * i + FT_G + d], G[d], 1e-11 * (std::fabs(G[d]) + 1e-3 * 3e7)) << i;
      EXPECT_NEAR(ga[NFT * i + FT_A + d], a[d], 1e-12 * (std::fabs(a[d]) + 1e-6)) << i;
    }
  }
  // drained wall on the x = -0.4 mm plane: the half-list images give each owned row the
  // same diagonal share and the same image sum as the per-particle form
  const double pw = 2e5;
  std::vector<ImageTerm> himg;
  half_dirichlet_images(H, xs.data(), om.data(), kap.data(), ss.data(), eta2, k, 0, -0.4e-3, pw, himg);
  std::vector<double> hdiag(nl, 0.0), hsum(nl, 0.0);
  for (const ImageTerm &t : himg) {
    hdiag[t.i] += t.c;
    hsum[t.i] += image_rate(t, p.data());
  }
  int with_images = 0;
  for (int i = 0; i < nl; ++i) {
    std::vector<ImageTerm> ref;
    const double dref = dirichlet_row(F, i, lat.x, Field(om.data()), Field(kap.data()), ss[i], eta2, k, 0, -0.4e-3, ref, pw);
    const double sref = apply_images(ref.data(), static_cast<int>(ref.size()), Field(p.data()));
    EXPECT_LT(rel(hdiag[i], dref), 1e-13) << i;
    EXPECT_NEAR(hsum[i], sref, 1e-12 * (dref + 1e-300) * 1e5) << i;
    with_images += dref > 0.0;
  }
  EXPECT_GT(with_images, 0);
}
}  // namespace

TEST(HalfList, MatchesPerParticleSums3D) { check_half_against_reference(3, 9, 0, KERNEL_WENDLAND_C2); }
TEST(HalfList, MatchesPerParticleSums3DGhosts) { check_half_against_reference(3, 9, 150, KERNEL_WENDLAND_C2); }
TEST(HalfList, MatchesPerParticleSumsCubic) { check_half_against_reference(3, 8, 60, KERNEL_CUBIC_SPLINE); }
TEST(HalfList, MatchesPerParticleSums2D) { check_half_against_reference(2, 20, 40, KERNEL_WENDLAND_C2); }

// Frozen geometry (fix keyword geometry_tol; sp_operators.h): on the geometry it was
// taken from, the frozen divergence and gradient are the full sweeps' results (fewer
// sums, other order); on a frozen geometry the divergence is linear in U, exact for
// any affine U also at the truncated free surface, and blind to rigid motion, as is
// the relative-displacement measure that decides the refresh.
namespace {
struct FrozenSetup {
  int dim, nall, nl;
  Lattice lat;
  Kernel k;
  HalfPairList H;
  std::vector<double> xs, S, om, ss, Lsym, diagsum, acc, div, diag, pw;
  std::vector<FrozenImage> img;
  FrozenPairs<double> fp;  // the sweeps verified in double
  FrozenPairs<float> ff;   // the fix's store
  FrozenSetup(int d, int nside, int nghost, const Plane *pl, int npl)
      : dim(d), lat(nside, 1.0e-3, d), k(KERNEL_WENDLAND_C2, d, 1.3e-3)
  {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jit(-0.2e-3, 0.2e-3);
    for (auto &x : lat.x)
      for (int q = 0; q < d; ++q) x[q] += jit(rng);
    nall = lat.size();
    nl = nall - nghost;
    xs.resize(3 * nall);
    for (int i = 0; i < nall; ++i)
      for (int q = 0; q < 3; ++q) xs[3 * i + q] = lat.x[i][q];
    H.build(nl, nall, xs.data(), lat.active.data(), k.support() + 0.1e-3);
    S.resize(nl);
    half_geometry(H, xs.data(), k, eta2_factor() * k.h * k.h, 1.0, lat.vol.data(), S.data(), &pw);
    om.resize(nall);
    ss.resize(nall);
    for (int i = 0; i < nall; ++i) {
      om[i] = lat.vol[i] / (i < nl ? S[i] : 0.55);
      ss[i] = 1e-6 * (1.0 + 0.2 * std::sin(3e3 * lat.x[i][0]));
    }
    // the refresh: the full sweep with the reference outputs, pair vectors, images
    std::vector<double> u0(3 * nall, 0.0);
    Lsym.resize(6 * nl);
    diagsum.resize(nl);
    acc.resize(NDIV * nl);
    div.resize(nl);
    diag.resize(nl);
    DIV_SWEEP(H, xs.data(), om.data(), u0.data(), d, pl, npl, k, NULL, ss.data(), acc.data(),
                         div.data(), diag.data(), Lsym.data(), diagsum.data());
    frozen_images(H, xs.data(), om.data(), pl, npl, k, d, Lsym.data(), img);
    pair_data();
  }
  void pair_data()
  {
    frozen_pair_data(H, xs.data(), pw.data(), om.data(), Lsym.data(), fp);
    frozen_pair_data(H, xs.data(), pw.data(), om.data(), Lsym.data(), ff);
  }
  // D_i(U) into out (and the surface vectors' change into dA); float: the fix's store
  double D(const std::vector<double> &U, const Plane *pl, const double *du, std::vector<double> &out,
           bool flt = false, std::vector<double> *dA = nullptr)
  {
    out.resize(nl);
    std::vector<double> a(3 * nl);
    const double mx = flt ? frozen_strain_surface(H, ff, U.data(), img.data(), img.size(), pl, du, out.data(), a.data())
                          : frozen_strain_surface(H, fp, U.data(), img.data(), img.size(), pl, du, out.data(), a.data());
    if (dA) *dA = a;
    return mx;
  }
};

void check_frozen_matches_full(int dim, int nside, int nghost)
{
  const Plane pl[2] = {{0, -0.4e-3, 2e-7}, {1, (nside - 0.6) * 1e-3, -3e-7}};
  FrozenSetup f(dim, nside, nghost, pl, 2);
  EXPECT_GT(f.img.size(), 0u);
  std::vector<double> u(3 * f.nall, 0.0), p(f.nall);
  for (int i = 0; i < f.nall; ++i) {
    p[i] = 1e5 + 3e7 * f.lat.x[i][0] - 1e7 * f.lat.x[i][1] + 5e3 * std::sin(4e3 * f.lat.x[i][0]);
    for (int q = 0; q < dim; ++q) u[3 * i + q] = 1e-6 * std::sin(2e3 * f.lat.x[i][q] + q);
  }
  std::vector<double> div(f.nl), diag(f.nl), acc(NDIV * f.nl), ga(NFT * f.nl), D, Df, dA, dAf;
  DIV_SWEEP(f.H, f.xs.data(), f.om.data(), u.data(), dim, pl, 2, f.k, NULL, f.ss.data(), acc.data(),
                       div.data(), diag.data());
  half_force_terms(f.H, f.xs.data(), f.om.data(), p.data(), ga.data());
  const double du[2] = {pl[0].du, pl[1].du};
  f.D(u, pl, du, D);
  f.D(u, pl, du, Df, true);
  // on the reference (U = 0) the surface vectors have not changed
  std::vector<double> zero(3 * f.nall, 0.0), Dz, fi(3 * f.nl), fif(3 * f.nl);
  f.D(zero, pl, du, Dz, false, &dA);
  f.D(zero, pl, du, Dz, true, &dAf);
  frozen_interior_force(f.H, f.fp, p.data(), fi.data());
  frozen_interior_force(f.H, f.ff, p.data(), fif.data());
  double dmax = 0.0, fmax = 0.0;
  for (int i = 0; i < f.nl; ++i) {
    dmax = std::max(dmax, std::fabs(div[i]));
    for (int q = 0; q < dim; ++q) fmax = std::max(fmax, std::fabs(f.om[i] * ga[NFT * i + FT_G + q]));
  }
  for (int i = 0; i < f.nl; ++i) {
    EXPECT_NEAR(D[i], div[i], 1e-12 * 1e-3) << i;
    EXPECT_NEAR(Df[i], div[i], 1e-6 * dmax) << i;  // float store: its rounding only
    EXPECT_NEAR(f.diagsum[i] / f.ss[i], diag[i], 1e-13 * std::fabs(diag[i])) << i;
    for (int q = 0; q < dim; ++q) {
      const double F = -f.om[i] * ga[NFT * i + FT_G + q];
      EXPECT_NEAR(fi[3 * i + q], F, 1e-11 * (std::fabs(F) + 3e4 * f.om[i])) << i;
      EXPECT_NEAR(fif[3 * i + q], F, 1e-6 * fmax) << i;
      EXPECT_EQ(dA[3 * i + q], 0.0) << i;
      EXPECT_EQ(dAf[3 * i + q], 0.0) << i;
    }
  }
}
}  // namespace

TEST(Frozen, MatchesFullSweepsOnTheReference3D) { check_frozen_matches_full(3, 8, 100); }
TEST(Frozen, MatchesFullSweepsOnTheReference2D) { check_frozen_matches_full(2, 18, 30); }

TEST(Frozen, LinearExactForAffineBlindToRigidMotion)
{
  FrozenSetup f(3, 8, 0, NULL, 0);
  const double A[3][3] = {{-2e-3, 3e-4, 0.0}, {1e-4, 5e-4, -2e-4}, {0.0, 7e-4, -1e-3}};
  const double trA = A[0][0] + A[1][1] + A[2][2];
  std::vector<double> U(3 * f.nall), U0(3 * f.nall), dU(3 * f.nall), D, D0, dD;
  for (int i = 0; i < f.nall; ++i)
    for (int p = 0; p < 3; ++p) {
      U[3 * i + p] = 1e-6;  // rigid shift on top
      for (int q = 0; q < 3; ++q) U[3 * i + p] += A[p][q] * f.xs[3 * i + q];
      U0[3 * i + p] = 1e-7 * std::sin(2e3 * f.xs[3 * i + p] + p);
      dU[3 * i + p] = U[3 * i + p] - U0[3 * i + p];
    }
  f.D(U, NULL, NULL, D);
  f.D(U0, NULL, NULL, D0);
  f.D(dU, NULL, NULL, dD);
  // affine: exact, also on the faces; at edges and corners, where the smallest eigenvalue
  // of M is below CORRECTION_FLOOR, the floored correction reads a damped strain
  std::vector<char> floored(f.nl);
  int nfl = 0;
  for (int i = 0; i < f.nl; ++i) {
    double M[3][3];
    acc_moment(&f.acc[NDIV * static_cast<size_t>(i)], M);
    floored[i] = min_eigenvalue(M, 3) < CORRECTION_FLOOR;
    nfl += floored[i];
  }
  std::printf("affine strain: %d of %d lattice grains (edges, corners) below the correction floor\n", nfl, f.nl);
  EXPECT_LT(nfl, f.nl / 4);
  for (int i = 0; i < f.nl; ++i) {
    if (!floored[i]) EXPECT_NEAR(D[i], trA, 1e-12) << i;
    else EXPECT_TRUE(D[i] < 0.0 && D[i] > 2.0 * trA) << i << " " << D[i];  // the right sign, bounded
    EXPECT_NEAR(D[i] - D0[i], dD[i], 1e-15) << i;       // linear: one interval = D(now) - D(last)
  }
  // the fix's float store: exact for affine U to its rounding (|A| 2e-3, 6e-8 relative)
  f.D(U, NULL, NULL, D, true);
  for (int i = 0; i < f.nl; ++i)
    if (!floored[i]) EXPECT_NEAR(D[i], trA, 1e-9) << i;
  // rigid motion: no strain, no relative displacement (no refresh)
  std::vector<double> R(3 * f.nall);
  for (int i = 0; i < f.nall; ++i)
    for (int p = 0; p < 3; ++p) R[3 * i + p] = 1e-5 * (p + 1);
  EXPECT_EQ(f.D(R, NULL, NULL, D), 0.0);
  for (int i = 0; i < f.nl; ++i) EXPECT_NEAR(D[i], 0.0, 1e-15) << i;
  // one particle moved by delta: the relative measure reads delta
  std::vector<double> Z(3 * f.nall, 0.0);
  Z[3 * 100 + 1] = 2e-7;
  EXPECT_DOUBLE_EQ(std::sqrt(f.D(Z, NULL, NULL, D)), 2e-7);
}

// Wall images on the frozen geometry: particles and walls translating together is no
// strain and no relative displacement; a wall moving alone is seen by the rows at it.
TEST(Frozen, WallImagesFollowTheWall)
{
  const Plane pl[1] = {{2, -0.5e-3, 0.0}};
  FrozenSetup f(3, 8, 0, pl, 1);
  ASSERT_GT(f.img.size(), 0u);
  std::vector<double> U(3 * f.nall), D;
  const double b[3] = {1e-6, -2e-6, 3e-6};
  for (int i = 0; i < f.nall; ++i)
    for (int p = 0; p < 3; ++p) U[3 * i + p] = b[p];
  double du = b[2];
  EXPECT_EQ(f.D(U, pl, &du, D), 0.0);
  for (int i = 0; i < f.nl; ++i) EXPECT_NEAR(D[i], 0.0, 1e-15) << i;
  std::vector<double> Z(3 * f.nall, 0.0);
  du = 1e-7;  // the floor moves up into the pack at rest: compression at the floor
  EXPECT_NEAR(std::sqrt(f.D(Z, pl, &du, D)), (1.0 + WALL_IMAGE_MIRROR) * 1e-7, 1e-20);
  int compressed = 0;
  for (int i = 0; i < f.nl; ++i) {
    if (f.xs[3 * i + 2] > -0.5e-3 + f.k.support()) EXPECT_EQ(D[i], 0.0) << i;
    else compressed += D[i] < 0.0;
  }
  EXPECT_GT(compressed, 0);
}

// The surface vectors on the frozen geometry follow the displacement to first order:
// after random relative displacements of 1% and 2% of the spacing, the error against
// the surface vectors recomputed at the new positions is second order (it falls by
// about 4 when the displacement halves) and a twentieth of that of keeping them frozen.
TEST(Frozen, SurfaceVectorsFirstOrder)
{
  for (KernelType kt : {KERNEL_WENDLAND_C2, KERNEL_CUBIC_SPLINE}) {
    FrozenSetup f(3, 8, 0, NULL, 0);
    f.k.set(kt, 3, f.k.h);
    half_geometry(f.H, f.xs.data(), f.k, eta2_factor() * f.k.h * f.k.h, 1.0, f.lat.vol.data(), f.S.data(), &f.pw);
    f.pair_data();  // (the strain coefficients keep the first kernel's L: not used here)
    const int n = f.nall;
    std::vector<double> p(n, 1e5), ga0(NFT * n), aref(3 * n), ga1(NFT * n), gl(NFT * n);
    half_force_terms(f.H, f.xs.data(), f.om.data(), p.data(), ga0.data());
    for (int i = 0; i < n; ++i)
      for (int q = 0; q < 3; ++q) aref[3 * i + q] = ga0[NFT * i + FT_A + q];
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> un(-1.0, 1.0);
    std::vector<double> dir(3 * n);
    for (double &d : dir) d = un(rng);
    double err[2], frozen[2];
    const double eps[2] = {0.02e-3, 0.01e-3};
    for (int t = 0; t < 2; ++t) {
      std::vector<double> U(3 * n), x1(3 * n);
      for (int q = 0; q < 3 * n; ++q) { U[q] = eps[t] * dir[q]; x1[q] = f.xs[q] + U[q]; }
      // exact: the same pairs (the compacted list of the reference) at the new positions
      HalfPairList H1 = f.H;
      for (int i = 0; i < n; ++i)
        for (int m = H1.first[i]; m < H1.first[i + 1]; ++m) {
          const int k = H1.j[m];
          double rr = 0.0;
          for (int d = 0; d < 3; ++d) rr += (x1[3 * i + d] - x1[3 * k + d]) * (x1[3 * i + d] - x1[3 * k + d]);
          H1.g[m] = f.k.dWdr(std::sqrt(rr)) / std::sqrt(rr);
        }
      half_force_terms(H1, x1.data(), f.om.data(), p.data(), ga1.data());
      std::vector<double> D, dA, dAf;
      f.D(U, NULL, NULL, D, false, &dA);
      f.D(U, NULL, NULL, D, true, &dAf);
      err[t] = frozen[t] = 0.0;
      double ferr = 0.0, amax = 0.0;
      for (int i = 0; i < n; ++i)
        for (int q = 0; q < 3; ++q) {
          gl[NFT * i + FT_A + q] = aref[3 * i + q] + dA[3 * i + q];
          ferr = std::max(ferr, std::fabs(dAf[3 * i + q] - dA[3 * i + q]));
          amax = std::max(amax, std::fabs(dA[3 * i + q]));
          err[t] = std::max(err[t], std::fabs(gl[NFT * i + FT_A + q] - ga1[NFT * i + FT_A + q]));
          frozen[t] = std::max(frozen[t], std::fabs(aref[3 * i + q] - ga1[NFT * i + FT_A + q]));
        }
      EXPECT_LT(ferr, 1e-6 * amax);  // the fix's float store: its rounding only
    }
    std::printf("surface vectors, kernel %d: first-order error %.3g -> %.3g (ratio %.2f), frozen %.3g -> %.3g\n",
                static_cast<int>(kt), err[0], err[1], err[0] / err[1], frozen[0], frozen[1]);
    EXPECT_LT(err[0], 0.1 * frozen[0]);  // measured 0.05 at 2% of the spacing (0.015 h)
    EXPECT_GT(err[0] / err[1], 3.0);  // second order: 4 for a smooth kernel
    EXPECT_LT(err[0] / err[1], 5.0);
  }
}

namespace {
double max_abs(const std::vector<double> &a)
{
  double m = 0.0;
  for (double v : a) m = std::max(m, std::fabs(v));
  return m;
}
// max |a - b| / max |b| (or max |a - b| when b is zero)
double max_rel(const std::vector<double> &a, const std::vector<double> &b)
{
  double d = 0.0;
  for (size_t q = 0; q < a.size(); ++q) d = std::max(d, std::fabs(a[q] - b[q]));
  const double n = max_abs(b);
  return n > 0.0 ? d / n : d;
}
}  // namespace

// A pair 2h apart to within 1e-9 h (g -> 0 at the support edge): every stored
// coefficient is finite in single precision and the frozen sweeps give what they give in
// double. (Stored with the factor g'/(r g^2), which diverges there as (1 - r/2h)^-4, the
// bench pack's force once came out non-finite.)
TEST(Frozen, PairAtTheSupportEdge)
{
  const Kernel k(KERNEL_WENDLAND_C2, 3, 1.0e-3);
  const double r = k.support() * (1.0 - 1e-9);
  // three spheres: a near-edge pair (0, 1) and a third one close to both
  std::vector<double> xs = {0.0, 0.0, 0.0, r, 0.0, 0.0, 0.5 * r, 0.3e-3, 0.2e-3};
  std::vector<int> act(3, 1);
  std::vector<double> vol(3, 4.0 / 3.0 * M_PI * 1.25e-10), S(3), om(3), ss(3, 1e-9), pw;
  HalfPairList H;
  H.build(3, 3, xs.data(), act.data(), k.support() + 1e-4);
  half_geometry(H, xs.data(), k, eta2_factor() * k.h * k.h, 1.0, vol.data(), S.data(), &pw);
  ASSERT_EQ(H.size(), 3u);  // all three pairs inside the support
  for (int i = 0; i < 3; ++i) om[i] = vol[i] / S[i];
  std::vector<double> u0(9, 0.0), acc(NDIV * 3), div(3), diag(3), Lsym(18), dsum(3);
  DIV_SWEEP(H, xs.data(), om.data(), u0.data(), 3, NULL, 0, k, NULL, ss.data(), acc.data(), div.data(),
                       diag.data(), Lsym.data(), dsum.data());
  FrozenPairs<float> ff;
  FrozenPairs<double> fd;
  frozen_pair_data(H, xs.data(), pw.data(), om.data(), Lsym.data(), ff);
  frozen_pair_data(H, xs.data(), pw.data(), om.data(), Lsym.data(), fd);
  for (float v : ff.strain) EXPECT_TRUE(std::isfinite(v));
  for (float v : ff.force) EXPECT_TRUE(std::isfinite(v));
  const std::vector<double> U = {1e-7, -2e-7, 3e-8, -1e-7, 2e-7, 0.0, 5e-8, 1e-7, -3e-7};
  const std::vector<double> p = {1e5, 2e5, 1.5e5};
  std::vector<double> Df(3), Dd(3), Af(9), Ad(9), Ff(9), Fd(9);
  frozen_strain_surface(H, ff, U.data(), NULL, 0, NULL, NULL, Df.data(), Af.data());
  frozen_strain_surface(H, fd, U.data(), NULL, 0, NULL, NULL, Dd.data(), Ad.data());
  frozen_interior_force(H, ff, p.data(), Ff.data());
  frozen_interior_force(H, fd, p.data(), Fd.data());
  for (int q = 0; q < 9; ++q) {
    EXPECT_TRUE(std::isfinite(Af[q]) && std::isfinite(Ff[q])) << q;
    EXPECT_NEAR(Af[q], Ad[q], 1e-6 * max_abs(Ad)) << q;
    EXPECT_NEAR(Ff[q], Fd[q], 1e-6 * max_abs(Fd)) << q;
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(Df[i], Dd[i], 1e-6 * max_abs(Dd)) << i;
}

// The AVX2 + FMA twins of the sweeps (sp_simd.h), which the fix runs where the CPU has
// them, compute what the baseline sweeps compute: FMA rounds once where the baseline
// rounds twice, so they agree to round-off (and the float store to its rounding), on a
// jittered lattice with ghosts and two walls.

TEST(Simd, TwinsMatchBaseline)
{
  if (!simd_available()) GTEST_SKIP() << "this CPU has no AVX2 + FMA: the fix runs the baseline sweeps";
  const Plane pl[2] = {{0, -0.4e-3, 2e-7}, {1, 7.4e-3, -3e-7}};
  FrozenSetup f(3, 8, 100, pl, 2);
  const int nl = f.nl, na = f.nall;
  std::vector<double> u(3 * na), p(na);
  for (int i = 0; i < na; ++i) {
    p[i] = 1e5 + 3e7 * f.lat.x[i][0] + 5e3 * std::sin(4e3 * f.lat.x[i][1]);
    for (int q = 0; q < 3; ++q) u[3 * i + q] = 1e-6 * std::sin(2e3 * f.lat.x[i][q] + q);
  }
  const double eta2 = eta2_factor() * f.k.h * f.k.h;
  // geometry: the same compacted list, S, g and c
  HalfPairList H2 = f.H;
  std::vector<double> S1(nl), S2(nl), pw1, pw2;
  half_geometry(f.H, f.xs.data(), f.k, eta2, 1.0, f.lat.vol.data(), S1.data(), &pw1);
  half_geometry_avx2(H2, f.xs.data(), f.k, eta2, 1.0, f.lat.vol.data(), S2.data(), &pw2);
  ASSERT_EQ(H2.j, f.H.j);
  EXPECT_LT(max_rel(S2, S1), 1e-14);
  EXPECT_LT(max_rel(H2.g, f.H.g), 1e-14);
  EXPECT_LT(max_rel(H2.c, f.H.c), 1e-14);
  EXPECT_LT(max_rel(pw2, pw1), 1e-13);
  // divergence + diagonal (+ the reference outputs)
  std::vector<double> acc(NDIV * nl), d1(nl), d2(nl), g1(nl), g2(nl), L1(6 * nl), L2(6 * nl), s1(nl), s2(nl);
  DIV_SWEEP(f.H, f.xs.data(), f.om.data(), u.data(), 3, pl, 2, f.k, NULL, f.ss.data(), acc.data(),
                       d1.data(), g1.data(), L1.data(), s1.data());
  DIV_SWEEP_AVX2(f.H, f.xs.data(), f.om.data(), u.data(), 3, pl, 2, f.k, nullptr, f.ss.data(),
                            acc.data(), d2.data(), g2.data(), L2.data(), s2.data());
  EXPECT_LT(max_rel(d2, d1), 1e-12);
  EXPECT_LT(max_rel(g2, g1), 1e-13);
  EXPECT_LT(max_rel(L2, L1), 1e-12);
  EXPECT_LT(max_rel(s2, s1), 1e-13);
  // diffusion apply, force terms
  std::vector<double> a1(nl), a2(nl), f1(NFT * nl), f2(NFT * nl);
  half_apply(f.H, f.om.data(), p.data(), f.ss.data(), a1.data());
  half_apply_avx2(f.H, f.om.data(), p.data(), f.ss.data(), a2.data());
  EXPECT_LT(max_rel(a2, a1), 1e-12);
  half_force_terms(f.H, f.xs.data(), f.om.data(), p.data(), f1.data());
  half_force_terms_avx2(f.H, f.xs.data(), f.om.data(), p.data(), f2.data());
  EXPECT_LT(max_rel(f2, f1), 1e-12);
  // the frozen store and sweeps
  FrozenPairs<float> z1, z2;
  frozen_pair_data(f.H, f.xs.data(), f.pw.data(), f.om.data(), f.Lsym.data(), z1);
  frozen_pair_data_avx2(f.H, f.xs.data(), f.pw.data(), f.om.data(), f.Lsym.data(), z2);
  ASSERT_EQ(z1.strain.size(), z2.strain.size());
  double zs = 0.0, zf = 0.0, ns = 0.0, nf = 0.0;
  for (size_t q = 0; q < z1.strain.size(); ++q) {
    zs = std::max(zs, std::fabs(static_cast<double>(z2.strain[q]) - z1.strain[q]));
    ns = std::max(ns, std::fabs(static_cast<double>(z1.strain[q])));
  }
  for (size_t q = 0; q < z1.force.size(); q += 5)
    for (int c = 0; c < 3; ++c) {
      zf = std::max(zf, std::fabs(static_cast<double>(z2.force[q + c]) - z1.force[q + c]));
      nf = std::max(nf, std::fabs(static_cast<double>(z1.force[q + c])));
    }
  EXPECT_LT(zs, 1e-6 * ns);
  EXPECT_LT(zf, 1e-6 * nf);
  const double du[2] = {pl[0].du, pl[1].du};
  std::vector<double> D1(nl), D2(nl), A1(3 * nl), A2(3 * nl), F1(3 * nl), F2(3 * nl);
  const double m1 = frozen_strain_surface(f.H, z1, u.data(), f.img.data(), f.img.size(), pl, du, D1.data(), A1.data());
  const double m2 =
      frozen_strain_surface_avx2(f.H, z1, u.data(), f.img.data(), f.img.size(), pl, du, D2.data(), A2.data());
  EXPECT_NEAR(m2, m1, 1e-14 * m1);
  EXPECT_LT(max_rel(D2, D1), 1e-12);
  EXPECT_LT(max_rel(A2, A1), 1e-12);
  frozen_interior_force(f.H, z1, p.data(), F1.data());
  frozen_interior_force_avx2(f.H, z1, p.data(), F2.data());
  EXPECT_LT(max_rel(F2, F1), 1e-12);
  std::printf("twins against baseline (max relative): S %.2g, div %.2g, diag %.2g, apply %.2g, force %.2g, "
              "frozen strain %.2g, surface %.2g, interior force %.2g\n",
              max_rel(S2, S1), max_rel(d2, d1), max_rel(g2, g1), max_rel(a2, a1), max_rel(f2, f1), max_rel(D2, D1),
              max_rel(A2, A1), max_rel(F2, F1));
}

// min_eigenvalue's stand-ins (LamNeed): on random symmetric matrices of known spectrum,
// with the smallest eigenvalue on both sides of, and within 1e-9 of, each threshold, the
// stand-in lies on the same side of every threshold as the exact value, above `above`
// stays a lower bound, and outside the flat band it is the exact value.
TEST(Eigen, StandInsKeepEveryThresholdDecision)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  LamNeed need;
  need.above = 0.75;
  need.flat_lo = 0.3;
  need.flat_hi = 0.55;
  const double marks[] = {0.3, 0.55, 0.75};
  int n_flat = 0, n_above = 0, n_exact = 0;
  for (int t = 0; t < 20000; ++t) {
    double lmin = 1.3 * u01(rng);
    if (t % 4 == 0) lmin = marks[t % 3] + (u01(rng) - 0.5) * 2e-9;  // near a threshold
    const double lam[3] = {lmin, lmin + 0.8 * u01(rng), lmin + 0.8 * u01(rng)};
    // a random rotation (QR of a Gaussian matrix by Gram-Schmidt)
    std::normal_distribution<double> g(0.0, 1.0);
    double Q[3][3];
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r) Q[r][c] = g(rng);
      for (int k = 0; k < c; ++k) {
        double d = 0.0;
        for (int r = 0; r < 3; ++r) d += Q[r][c] * Q[r][k];
        for (int r = 0; r < 3; ++r) Q[r][c] -= d * Q[r][k];
      }
      double nn = 0.0;
      for (int r = 0; r < 3; ++r) nn += Q[r][c] * Q[r][c];
      for (int r = 0; r < 3; ++r) Q[r][c] /= std::sqrt(nn);
    }
    double M[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        M[a][b] = 0.0;
        for (int k = 0; k < 3; ++k) M[a][b] += Q[a][k] * lam[k] * Q[b][k];
      }
    const double exact = min_eigenvalue(M, 3), s = min_eigenvalue(M, 3, need);
    ASSERT_NEAR(exact, lmin, 1e-12);
    // decisions within round-off of a threshold may go either way
    bool near = false;
    for (double m : marks) near = near || std::fabs(exact - m) < 1e-12;
    if (near) continue;
    for (double m : marks) ASSERT_EQ(s > m, exact > m) << "lambda " << exact << " threshold " << m;
    ASSERT_EQ(s < 0.3, exact < 0.3);
    if (exact > need.above) {
      ASSERT_LE(s, exact + 1e-12);
      ++n_above;
    } else if (exact > need.flat_lo && exact < need.flat_hi) {
      ASSERT_EQ(s, need.flat_hi);
      ++n_flat;
    } else {
      ASSERT_NEAR(s, exact, 1e-12);
      ++n_exact;
    }
  }
  EXPECT_GT(n_flat, 1000);
  EXPECT_GT(n_above, 1000);
  EXPECT_GT(n_exact, 1000);
}
