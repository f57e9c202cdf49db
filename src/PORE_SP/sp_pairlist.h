// sp_pairlist.h - neighbour pairs at the kernel radius, host-independent.
//
// Why its own list: the kernel support (2h, a few diameters) is much longer than the
// granular contact list (sum of radii + skin), and neither Debian's LIGGGHTS nor its
// LAMMPS lets a fix request a list at its own cutoff. So the core bins owned + ghost
// particles itself, into a half list (HalfPairList below): every owned particle still
// gets its complete sums on its own rank without reverse communication, which makes the
// fields independent of the decomposition (up to the order of summation) and of newton.
//
// The candidates are found at cutoff + skin and reused while the same atoms sit in the
// same slots and none moved skin/2 (sp_update.cpp); the pairs inside the support are
// compacted from them at every geometry refresh (sp_sweeps.h: half_geometry).
#ifndef PORESP_SP_PAIRLIST_H
#define PORESP_SP_PAIRLIST_H

#include <cmath>
#include <vector>
#include <algorithm>

#include "sp_kernel.h"

namespace PoreSP {

// Cells of edge >= cut over the bounding box of n points (pos(i, d): coordinate d of
// point i), so that the 3 x 3 x 3 block of cells around a point's cell holds every
// point closer than cut. Shared by both list builds below.
struct CellGrid {
  int nb[3];
  double lo[3], inv[3];

  template <class P>
  void init(int n, const P &pos, double cut)
  {
    double hi[3];
    for (int d = 0; d < 3; ++d) lo[d] = hi[d] = pos(0, d);
    for (int i = 1; i < n; ++i)
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], pos(i, d));
        hi[d] = std::max(hi[d], pos(i, d));
      }
    for (int d = 0; d < 3; ++d) {
      // cap the cell count so that a very sparse set (free fragments far apart)
      // cannot ask for an absurd number of empty cells
      const long cnt = static_cast<long>((hi[d] - lo[d]) / cut) + 1;
      nb[d] = static_cast<int>(std::min<long>(cnt, 1024));
      double edge = (hi[d] - lo[d]) / nb[d];
      if (edge < cut) edge = cut;  // cells at least cut wide: 27 cells suffice
      inv[d] = 1.0 / edge;
    }
  }
  long ncell() const { return static_cast<long>(nb[0]) * nb[1] * nb[2]; }
  template <class P>
  long cell_of(const P &pos, int i) const
  {
    int c[3];
    for (int d = 0; d < 3; ++d) {
      c[d] = static_cast<int>((pos(i, d) - lo[d]) * inv[d]);
      if (c[d] >= nb[d]) c[d] = nb[d] - 1;
      if (c[d] < 0) c[d] = 0;
    }
    return (static_cast<long>(c[2]) * nb[1] + c[1]) * nb[0] + c[0];
  }
  // f(c) for each cell c of the block around cell id, z outermost, x innermost
  template <class F>
  void for_block(long id, F f) const
  {
    const int cx = id % nb[0], cy = (id / nb[0]) % nb[1], cz = id / (static_cast<long>(nb[0]) * nb[1]);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= nb[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= nb[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = cx + dx;
          if (xx < 0 || xx >= nb[0]) continue;
          f((static_cast<long>(z) * nb[1] + y) * nb[0] + xx);
        }
      }
    }
  }
};

// ---------------------------------------------------------------------------------
// Half list: what the fix runs. Every quantity of the fix is a sum over pairs of a
// term that is the same (or the same up to sign) seen from either end (r^2, W, W'/r,
// the Laplacian weight), so an owned-owned pair is stored once (i < j) and each sweep
// evaluates its pair term once and scatters it to both ends: half the sqrt/kernel
// evaluations and half the pair data streamed from memory, which is what an update
// costs. A pair with a ghost j is stored for its owned i only and scattered to i only:
// the ghost's own rank holds the mirror pair (its j is owned there), so every owned
// particle still gets its complete sum locally, without reverse communication and
// independent of newton and of the decomposition (up to the order of summation).
// Because ghosts are indexed after all owned particles, "j > i" selects exactly this.
//
// Two levels: candidates at cut + skin (rebuilt only when the host rebuilds its lists,
// ghost indices change then), and the pairs inside the kernel support, compacted by
// each geometry sweep (sp_sweeps.h: half_geometry). Pairs in the skin shell
// contribute exactly zero to every sum, so dropping them changes no result; the
// compact list spares every later sweep their ~15 % of the list.
struct HalfPairList {
  int nlocal = 0, nall = 0;     // owned, owned + ghost particles at the build
  std::vector<int> cfirst, cj;  // candidates of owned i: cj[cfirst[i] .. cfirst[i+1]), all > i
  std::vector<int> first, j;    // pairs inside the support (refreshed by half_geometry)
  std::vector<int> mid;         // [first[i], mid[i]) owned j (scatter), [mid[i], first[i+1]) ghosts
  std::vector<int> jmax;        // max(i, largest owned j of i): rows a scatter sweep touches
  std::vector<double> g;        // W'(r)/r, grad_i W_ij = g (x_i - x_j)
  std::vector<double> w;        // W(r) (Shepard sums)
  std::vector<double> c;        // Laplacian weight lap_ij, then kappa_ij lap_ij (symmetric)
  std::vector<double> x4, u4;   // sweep scratch (sp_sweeps.h: pad4), kept between updates

  size_t size() const { return j.size(); }
  size_t candidates() const { return cj.size(); }

  // CellGrid cells, points counting-sorted by cell; xs is a contiguous copy x[3 k + d] of the
  // n_all points (owned first, then ghosts).
  void build(int n_local, int n_all, const double *xs, const int *active, double cut)
  {
    nlocal = n_local;
    nall = n_all;
    cfirst.assign(n_local + 1, 0);
    cj.clear();
    first.assign(n_local + 1, 0);
    mid.assign(n_local, 0);
    jmax.assign(n_local, 0);
    j.clear();
    if (n_all == 0) return;
    auto coord = [xs](int i, int d) { return xs[3 * i + d]; };
    CellGrid grid;
    grid.init(n_all, coord, cut);
    // counting sort of the active points by cell: each cell's points contiguous, in
    // ascending index, with their positions alongside (no linked-list pointer chase)
    const long ncell = grid.ncell();
    std::vector<int> cell(n_all), cstart(ncell + 1, 0);
    for (int i = 0; i < n_all; ++i) {
      if (!active[i]) { cell[i] = -1; continue; }
      const long id = grid.cell_of(coord, i);
      cell[i] = static_cast<int>(id);
      cstart[id + 1]++;
    }
    for (long c = 0; c < ncell; ++c) cstart[c + 1] += cstart[c];
    const int nact = cstart[ncell];
    std::vector<int> order(nact), fill(cstart.begin(), cstart.end() - 1);
    std::vector<double> pos(3 * static_cast<size_t>(nact));
    for (int i = 0; i < n_all; ++i) {
      if (cell[i] < 0) continue;
      const int q = fill[cell[i]]++;
      order[q] = i;
      for (int d = 0; d < 3; ++d) pos[3 * q + d] = xs[3 * i + d];
    }
    // cur[c]: first entry of cell c with index > the current i (i only grows)
    std::vector<int> &cur = fill;
    for (long c = 0; c < ncell; ++c) cur[c] = cstart[c];
    // per i, the owned candidates fill own from the front, the ghosts from the back
    // (owned first in the list, see mid); the index is written whether or not the
    // point is inside and the count advanced by the test, so no branch mispredicts
    // on the 5 in 6 points of the block that are outside cut (measured 1.4x faster)
    std::vector<int> own(nact + 1);
    const double cut2 = cut * cut;
    for (int i = 0; i < n_local; ++i) {
      cfirst[i] = static_cast<int>(cj.size());
      if (!active[i]) continue;
      const double xi = xs[3 * i], yi = xs[3 * i + 1], zi = xs[3 * i + 2];
      int no = 0, ng = nact;
      grid.for_block(cell[i], [&](long c) {
        // half: only k > i (owned-owned once; ghosts, k >= n_local, always)
        int q = cur[c];
        const int e = cstart[c + 1];
        while (q < e && order[q] <= i) ++q;
        cur[c] = q;
        for (; q < e; ++q) {
          const double ddx = xi - pos[3 * q], ddy = yi - pos[3 * q + 1], ddz = zi - pos[3 * q + 2];
          const int k = order[q];
          const int in = (ddx * ddx + ddy * ddy + ddz * ddz < cut2) ? 1 : 0;
          const int ghost = (k >= n_local) ? 1 : 0;
          own[no] = k;
          no += in & (ghost ^ 1);
          own[ng] = k;
          ng -= in & ghost;
        }
      });
      cj.insert(cj.end(), own.begin(), own.begin() + no);
      for (int q = nact; q > ng; --q) cj.push_back(own[q]);
    }
    cfirst[n_local] = static_cast<int>(cj.size());
    j.resize(cj.size());
    g.resize(cj.size());
    w.resize(cj.size());
    c.resize(cj.size());
  }
};

}  // namespace PoreSP

#endif
