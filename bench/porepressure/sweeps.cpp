// sweeps.cpp - time each half-list sweep of fix sp/porepressure on the bench pack.
//
// Reads the bench pack's positions (pack.xyzr, written by run.sh), builds the fix's
// half pair list at 2h + skin as the fix does on one rank, and times the per-update
// sweeps (geometry + S, divergence + diffusion diagonal, diffusion apply, force terms)
// and the pair build, and on the frozen geometry (geometry_tol) the pass of a refresh
// that folds the reference into per-pair coefficients and the two sweeps that replace
// the per-update ones (strain + surface change, interior force). Each is repeated REPS times; the minimum is reported, because on
// a shared 2-core machine other work only ever adds time. Between two updates of a
// real run the DEM steps evict the fix's arrays; with flush = 1 a 64 MB buffer is swept
// before each timed call to reproduce that (measured: warm and cold differ little, the
// sweeps are bound by arithmetic, not by memory).
// Usage: sweeps pack.xyzr [h_over_d=1.0] [reps=20] [flush=1]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sp_operators.h"

using namespace PoreSP;

namespace {
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<char> junk(64 << 20);
volatile long sink = 0;
void flush_caches()
{
  long s = 0;
  for (size_t q = 0; q < junk.size(); q += 64) { junk[q] += 1; s += junk[q]; }
  sink += s;
}
}  // namespace

int main(int argc, char **argv)
{
  if (argc < 2) { std::fprintf(stderr, "usage: sweeps pack.xyzr [h_over_d] [reps] [flush]\n"); return 2; }
  const double hod = argc > 2 ? std::atof(argv[2]) : 1.0;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 20;
  const bool flush = argc > 4 ? std::atoi(argv[4]) != 0 : true;
  std::ifstream in(argv[1]);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
  std::vector<double> xs, rad;
  double id, x, y, z, r;
  while (in >> id >> x >> y >> z >> r) { xs.push_back(x); xs.push_back(y); xs.push_back(z); rad.push_back(r); }
  const int n = static_cast<int>(rad.size());
  if (n == 0) { std::fprintf(stderr, "no atoms read from %s\n", argv[1]); return 1; }
  double dsum = 0.0;
  for (double q : rad) dsum += 2.0 * q;
  const Kernel k(KERNEL_WENDLAND_C2, 3, hod * dsum / n);
  const double eta2 = eta2_factor() * k.h * k.h, skin = 1e-4;
  std::vector<int> active(n, 1);
  std::vector<double> vol(n), S(n), om(n), ss(n, 1e-6), p(n), u(3 * n), acc(16 * n), div(n), diag(n),
      lap(n), ga(6 * n), Lsym(6 * n), diagsum(n), D(n), pw, dA(3 * n), fint(3 * n);
  FrozenPairs<float> fp;
  for (int i = 0; i < n; ++i) {
    vol[i] = 4.0 / 3.0 * M_PI * rad[i] * rad[i] * rad[i];
    p[i] = 1e3 * std::sin(300.0 * xs[3 * i]);
    for (int d = 0; d < 3; ++d) u[3 * i + d] = 1e-7 * std::sin(500.0 * xs[3 * i + d] + d);
  }
  HalfPairList L;
  struct T { const char *name; double best, sum; };
  const int NT = 8;
  T t[NT] = {{"pair build", 1e30, 0}, {"geometry+S", 1e30, 0}, {"divergence+diag", 1e30, 0},
            {"diffusion apply", 1e30, 0}, {"force terms", 1e30, 0}, {"frozen strain", 1e30, 0},
            {"frozen force", 1e30, 0}, {"frozen pair data", 1e30, 0}};
  double mx = 0.0;
  for (int rep = 0; rep < reps; ++rep) {
    double t0;
    auto stop = [&](int q) { const double dt = now() - t0; t[q].best = std::min(t[q].best, dt); t[q].sum += dt; };
    if (flush) flush_caches();
    t0 = now(); L.build(n, n, xs.data(), active.data(), k.support() + skin); stop(0);
    if (flush) flush_caches();
    t0 = now(); half_geometry(L, xs.data(), k, eta2, 1.0, vol.data(), S.data()); stop(1);
    half_geometry(L, xs.data(), k, eta2, 1.0, vol.data(), S.data(), &pw);  // as at a refresh (untimed)
    for (int i = 0; i < n; ++i) om[i] = vol[i] / S[i];
    if (flush) flush_caches();
    t0 = now();
    half_divergence_diag(L, xs.data(), om.data(), u.data(), 3, NULL, 0, k, NULL, ss.data(), acc.data(), div.data(),
                         diag.data(), Lsym.data(), diagsum.data());
    stop(2);
    if (flush) flush_caches();
    t0 = now(); half_apply(L, om.data(), p.data(), ss.data(), lap.data()); stop(3);
    if (flush) flush_caches();
    t0 = now(); half_force_terms(L, xs.data(), om.data(), p.data(), ga.data()); stop(4);
    if (flush) flush_caches();
    t0 = now(); frozen_pair_data(L, xs.data(), pw.data(), om.data(), Lsym.data(), fp); stop(7);
    if (flush) flush_caches();
    t0 = now(); mx = frozen_strain_surface(L, fp, u.data(), NULL, 0, NULL, NULL, D.data(), dA.data()); stop(5);
    if (flush) flush_caches();
    t0 = now(); frozen_interior_force(L, fp, p.data(), fint.data()); stop(6);
  }
  const double npairs = L.first[n];
  std::printf("atoms %d, h = %g, pairs in support %.0f (%.1f per atom), candidates %zu, reps %d, %s caches\n", n,
              k.h, npairs, npairs / n, L.cj.size(), reps, flush ? "cold" : "warm");
  double tot = 0.0;
  for (int q = 1; q <= 4; ++q)
    tot += t[q].best;
  const double tfrozen = t[5].best + t[3].best + t[6].best;
  for (const T &q : t)
    std::printf("%-16s min %7.3f ms  mean %7.3f ms  %6.2f ns/pair\n", q.name, 1e3 * q.best, 1e3 * q.sum / reps,
                1e9 * q.best / npairs);
  std::printf("%-16s min %7.3f ms (one update with one diffusion sub-step, without the build)\n", "sum", 1e3 * tot);
  std::printf("%-16s min %7.3f ms (frozen strain + apply + frozen force)\n", "sum frozen", 1e3 * tfrozen);
  // on the same geometry the frozen divergence is the full one (float coefficients)
  double dd = 0.0, dn = 0.0;
  for (int i = 0; i < n; ++i) { dd = std::max(dd, std::fabs(D[i] - div[i])); dn = std::max(dn, std::fabs(div[i])); }
  std::printf("frozen vs full divergence: max difference %.3g of max |div| %.3g; max relative displacement %.3g h\n",
              dd, dn, std::sqrt(mx) / k.h);
  // checksum so that nothing is optimised away, and a sanity check of the sums
  double cs = 0.0;
  for (int i = 0; i < n; ++i) cs += S[i] + div[i] + lap[i] * 1e-9 + ga[6 * i];
  std::printf("checksum %.6e\n", cs);
  return 0;
}
