// sp_testpack.h - particle packs and a serial stand-in host for the core's unit tests.
//
// TestPack holds owned particles, builds the ghosts of periodic axes itself (as a host
// would), and hands PoreSP::Update a Frame, state rows and a Comm whose forward copies
// each ghost's values from its owner. Packs: a simple-cubic lattice, and a dense random
// pack of polydisperse spheres (random positions relaxed until no two overlap), the
// disordered case every coupling test must also pass.
#ifndef PORESP_SP_TESTPACK_H
#define PORESP_SP_TESTPACK_H

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sp_update.h"

namespace PoreSPTest {

struct Vec3 {
  double x, y, z;
};

class SerialComm : public PoreSP::Comm {
 public:
  std::vector<int> src;  // owner of each ghost (ghost k is row nlocal + k)
  int nlocal = 0;
  void forward(double *rows, int width) override
  {
    for (size_t k = 0; k < src.size(); ++k)
      for (int c = 0; c < width; ++c)
        rows[(nlocal + k) * static_cast<size_t>(width) + c] = rows[static_cast<size_t>(src[k]) * width + c];
  }
  void sum(double *, int) override {}
  void max(double *, int) override {}
};

struct TestPack {
  std::vector<double> x, r;  // owned positions (3 per), radii
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // box (periodic axes wrap at these)
  int periodic[3] = {0, 0, 0};
  int dim = 3;

  // built by frame()
  std::vector<double> xa, ra, xu;
  std::vector<int> active, tag, held;
  std::vector<double> held_p;
  std::vector<std::vector<double>> store;
  std::vector<double *> rows;
  SerialComm comm;

  int n() const { return static_cast<int>(r.size()); }
  double mean_diameter() const
  {
    double s = 0.0;
    for (double ri : r) s += 2.0 * ri;
    return s / r.size();
  }

  // owned + ghosts of the periodic axes within cut of the box faces
  PoreSP::Frame frame(double cut, double skin = 0.0)
  {
    const int nl = n();
    xa.assign(x.begin(), x.end());
    ra.assign(r.begin(), r.end());
    comm.src.clear();
    comm.nlocal = nl;
    // images across every combination of periodic axes
    for (int sx = -1; sx <= 1; ++sx)
      for (int sy = -1; sy <= 1; ++sy)
        for (int sz = -1; sz <= 1; ++sz) {
          const int s[3] = {sx, sy, sz};
          bool ok = (sx || sy || sz);
          for (int d = 0; d < 3; ++d)
            if (s[d] && !periodic[d]) ok = false;
          if (!ok) continue;
          for (int i = 0; i < nl; ++i) {
            double y[3];
            bool near = true;
            for (int d = 0; d < 3; ++d) {
              const double L = hi[d] - lo[d];
              y[d] = x[3 * i + d] + s[d] * L;
              if (s[d] && (y[d] < lo[d] - cut || y[d] > hi[d] + cut)) near = false;
            }
            if (!near) continue;
            for (int d = 0; d < 3; ++d) xa.push_back(y[d]);
            ra.push_back(r[i]);
            comm.src.push_back(i);
          }
        }
    const int na = static_cast<int>(ra.size());
    active.assign(na, 1);
    tag.resize(na);
    for (int i = 0; i < nl; ++i) tag[i] = i + 1;
    for (size_t k = 0; k < comm.src.size(); ++k) tag[nl + k] = comm.src[k] + 1;
    if (held.size() != static_cast<size_t>(nl)) held.assign(nl, -1);
    if (store.size() != static_cast<size_t>(nl)) store.assign(nl, std::vector<double>(PoreSP::NCOL, 0.0));
    rows.resize(nl);
    for (int i = 0; i < nl; ++i) rows[i] = store[i].data();
    PoreSP::Frame f;
    f.nlocal = nl;
    f.nall = na;
    f.x = xa.data();
    f.xu = nullptr;
    f.radius = ra.data();
    f.active = active.data();
    f.tag = tag.data();
    f.held = held.data();
    f.held_p = held_p.data();
    f.nheld = static_cast<int>(held_p.size());
    f.skin = skin;
    f.host_rebuilt = true;
    for (int d = 0; d < 3; ++d) {
      f.periodic[d] = periodic[d];
      f.period[d] = hi[d] - lo[d];
    }
    return f;
  }

  void set_all(int col, double v)
  {
    for (auto &s : store) s[col] = v;
  }
};

// Simple-cubic lattice of n[0] x n[1] x n[2] spheres of radius a/2, spacing a, first
// centre at a/2 (box [0, n a]).
inline TestPack lattice(int nx, int ny, int nz, double a, int dim = 3)
{
  TestPack p;
  p.dim = dim;
  if (dim == 2) nz = 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        p.x.push_back((i + 0.5) * a);
        p.x.push_back((j + 0.5) * a);
        p.x.push_back(dim == 3 ? (k + 0.5) * a : 0.0);
        p.r.push_back(0.5 * a);
      }
  p.hi[0] = nx * a;
  p.hi[1] = ny * a;
  p.hi[2] = (dim == 3) ? nz * a : 1.0;
  return p;
}

// Dense random pack in the box [0, L] (per axis), radii uniform in r0 [1 - poly, 1 + poly],
// at solid fraction phi: random centres, then overlaps pushed apart (and centres kept a
// radius inside the non-periodic faces) until the largest overlap is below 1e-4 r0.
// Deterministic for a seed. A random close packing lies near 0.64; 0.58-0.6 relaxes.
inline TestPack random_pack(int n, double r0, double phi, unsigned seed, const int periodic[3] = nullptr,
                            double poly = 0.2, double aspect_z = 1.0)
{
  TestPack p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double vs = 0.0;
  for (int i = 0; i < n; ++i) {
    const double ri = r0 * (1.0 - poly + 2.0 * poly * U(rng));
    p.r.push_back(ri);
    vs += 4.0 / 3.0 * M_PI * ri * ri * ri;
  }
  const double L = std::cbrt(vs / phi / aspect_z);
  const double Lz[3] = {L, L, L * aspect_z};
  for (int d = 0; d < 3; ++d) {
    p.hi[d] = Lz[d];
    p.periodic[d] = periodic ? periodic[d] : 0;
  }
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) p.x.push_back(Lz[d] * U(rng));
  const double rmax = r0 * (1.0 + poly);
  const double cell = 2.0 * rmax;
  int nb[3];
  for (int d = 0; d < 3; ++d) nb[d] = std::max(1, static_cast<int>(Lz[d] / cell));
  std::vector<double> dx(3 * n);
  for (int it = 0; it < 5000; ++it) {
    std::fill(dx.begin(), dx.end(), 0.0);
    std::vector<std::vector<int>> cells(nb[0] * nb[1] * nb[2]);
    auto cidx = [&](int i, int d) {
      int c = static_cast<int>(p.x[3 * i + d] / Lz[d] * nb[d]);
      return std::min(std::max(c, 0), nb[d] - 1);
    };
    for (int i = 0; i < n; ++i) cells[(cidx(i, 2) * nb[1] + cidx(i, 1)) * nb[0] + cidx(i, 0)].push_back(i);
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      const int ci[3] = {cidx(i, 0), cidx(i, 1), cidx(i, 2)};
      for (int oz = -1; oz <= 1; ++oz)
        for (int oy = -1; oy <= 1; ++oy)
          for (int ox = -1; ox <= 1; ++ox) {
            int c[3] = {ci[0] + ox, ci[1] + oy, ci[2] + oz};
            bool skip = false;
            for (int d = 0; d < 3; ++d) {
              if (c[d] < 0 || c[d] >= nb[d]) {
                if (!p.periodic[d]) skip = true;
                c[d] = (c[d] + nb[d]) % nb[d];
              }
            }
            if (skip) continue;
            if (nb[0] < 3 || nb[1] < 3 || nb[2] < 3) {
              // tiny boxes: fall back to a plain loop below
            }
            for (int j : cells[(c[2] * nb[1] + c[1]) * nb[0] + c[0]]) {
              if (j <= i) continue;
              double v[3], d2 = 0.0;
              for (int d = 0; d < 3; ++d) {
                v[d] = p.x[3 * j + d] - p.x[3 * i + d];
                if (p.periodic[d]) v[d] -= Lz[d] * std::round(v[d] / Lz[d]);
                d2 += v[d] * v[d];
              }
              const double s = p.r[i] + p.r[j];
              if (d2 >= s * s || d2 <= 0.0) continue;
              const double dd = std::sqrt(d2), ov = s - dd;
              worst = std::max(worst, ov);
              for (int d = 0; d < 3; ++d) {
                const double m = 0.5 * ov * v[d] / dd;
                dx[3 * i + d] -= m;
                dx[3 * j + d] += m;
              }
            }
          }
    }
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        double &y = p.x[3 * i + d];
        y += 0.6 * dx[3 * i + d];
        if (p.periodic[d]) {
          y -= Lz[d] * std::floor(y / Lz[d]);
        } else {
          if (y < p.r[i]) { worst = std::max(worst, p.r[i] - y); y = p.r[i]; }
          if (y > Lz[d] - p.r[i]) { worst = std::max(worst, y - Lz[d] + p.r[i]); y = Lz[d] - p.r[i]; }
        }
      }
    if (worst < 1e-4 * r0) break;
  }
  return p;
}

// Distance of point i from the nearest non-periodic face of the box.
inline double depth(const TestPack &p, int i)
{
  double d = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (p.periodic[a] || (p.dim == 2 && a == 2)) continue;
    d = std::min(d, std::min(p.x[3 * i + a] - p.lo[a], p.hi[a] - p.x[3 * i + a]));
  }
  return d;
}

}  // namespace PoreSPTest

#endif
