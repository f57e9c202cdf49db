// core_update.cpp - the fix's own cost per pressure update, without a host.
//
// Reads the bench pack (pack.xyzr, written by run.sh), sets up PoreSP::Update as the
// bench deck's fix (n0 0.4, permeability 1e-17, h_over_d, Kf; every 10 DEM steps of
// 4e-6 s) and times Update::advance over reps updates, the grains moved a little between
// two (a new pair geometry each time) and the host's lists rebuilt at one update in
// twelve (the bench deck rebuilds at 8-13 in 100). Reported: the mean over the updates
// (what a run pays: the calibration's and the rebuilds' updates included), and the
// minimum and median (an update of the sweeps alone). Pinned to one core (core_update.sh:
// taskset), two builds compared side by side show a change of a few per cent that whole-
// run timings cannot resolve. The checksum says whether they computed the same fields.
// Usage: core_update pack.xyzr [h_over_d=1.0] [reps=60] [Kf=2e3]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "sp_simd.h"
#include "sp_update.h"

namespace {
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class SerialComm : public PoreSP::Comm {
 public:
  void forward(double *, int) override {}  // one rank, no ghosts
  void sum(double *, int) override {}
  void max(double *, int) override {}
};
}  // namespace

int main(int argc, char **argv)
{
  if (argc < 2) { std::fprintf(stderr, "usage: core_update pack.xyzr [h_over_d] [reps] [Kf]\n"); return 2; }
  const double hod = argc > 2 ? std::atof(argv[2]) : 1.0;
  const int reps = argc > 3 ? std::atoi(argv[3]) : 60;
  const double Kf = argc > 4 ? std::atof(argv[4]) : 2e3;
  std::ifstream in(argv[1]);
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
  std::vector<double> x0, rad;
  double id, x, y, z, r;
  while (in >> id >> x >> y >> z >> r) { x0.push_back(x); x0.push_back(y); x0.push_back(z); rad.push_back(r); }
  const int n = static_cast<int>(rad.size());
  if (n == 0) { std::fprintf(stderr, "no atoms read from %s\n", argv[1]); return 1; }
  double dsum = 0.0;
  for (double q : rad) dsum += 2.0 * q;

  PoreSP::Params P;
  P.h = hod * dsum / n;
  P.n0 = 0.4;
  P.k0 = 1e-17;
  P.Kf = Kf;
  P.simd = PoreSP::simd_available();
  std::vector<double> xs(x0);
  std::vector<int> active(n, 1), tag(n), held(n, -1);
  for (int i = 0; i < n; ++i) tag[i] = i + 1;
  std::vector<std::vector<double>> store(n, std::vector<double>(PoreSP::NCOL, 0.0));
  std::vector<double *> rows(n);
  for (int i = 0; i < n; ++i) rows[i] = store[i].data();
  PoreSP::Frame f;
  f.nlocal = f.nall = n;
  f.x = xs.data();
  f.radius = rad.data();
  f.active = active.data();
  f.tag = tag.data();
  f.held = held.data();
  f.skin = 1e-4;  // the bench deck's neighbour skin
  SerialComm comm;
  PoreSP::Update up(P);
  if (up.prepare(f, rows.data(), comm).code != PoreSP::Status::OK) { std::fprintf(stderr, "prepare failed\n"); return 1; }

  const double dt = 10 * 4e-6;
  std::vector<double> t;
  for (int k = 1; k <= reps; ++k) {
    // a compaction wave of amplitude 1e-7 m (1e-4 d), a new shape at every update
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) xs[3 * i + d] = x0[3 * i + d] + 1e-7 * std::sin(400.0 * x0[3 * i + d] + 0.7 * k);
    f.host_rebuilt = (k % 12 == 0);
    const double t0 = now();
    const PoreSP::Status s = up.advance(f, rows.data(), dt, comm);
    t.push_back(now() - t0);
    if (s.code != PoreSP::Status::OK) { std::fprintf(stderr, "update %d failed: %s\n", k, s.message.c_str()); return 1; }
  }
  std::vector<double> ts(t);
  std::sort(ts.begin(), ts.end());
  double cs = 0.0;
  for (int i = 0; i < n; ++i)
    cs += store[i][PoreSP::COL_P] + 1e6 * (store[i][PoreSP::COL_FX] + store[i][PoreSP::COL_FX + 1] + store[i][PoreSP::COL_FX + 2]);
  double mean = 0.0;
  for (double q : t) mean += q / reps;
  std::printf("atoms %d, h %.6g m, Kf %g, %d updates (%s sweeps): mean %.3f, min %.3f, median %.3f ms per update; "
              "checksum %.15e\n",
              n, P.h, Kf, reps, P.simd ? "AVX2+FMA" : "baseline", 1e3 * mean, 1e3 * ts.front(), 1e3 * ts[ts.size() / 2],
              cs);
  return 0;
}
