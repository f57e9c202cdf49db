/* PORE_SP: the per-rank working state of pair_style bond/gran and its loops,
   host-independent (no LIGGGHTS or LAMMPS header): shared by the LIGGGHTS adapter
   (../pair_bond_gran.cpp) and the LAMMPS adapter (lammps/pair_bond_gran.cpp), which only
   fill the view of their arrays (PairArrays) and answer a few questions (PairHost).

   What it does (the pair's "where the state lives", pair_bond_gran.h): from the store rows
   (BondGranLayout, bond_gran_deck.h) it builds, after each neighbour build, each bond once
   per rank (BondRec: partner indices and constants) and the contact springs aligned with
   the neighbour list; the two force loops (contacts of unbonded listed pairs; bonds with
   the contact of a touching bonded pair) call the kernels of bond_gran_kernel.h; broken
   bonds are dropped; before atoms migrate the state goes back into the rows. The bonding
   by gap (create_bonds) is here as well. Every pair is computed in the tag-ordered frame
   (a = lower tag), so a bond straddling two ranks is computed alike on both. */

#ifndef PORESP_BOND_GRAN_PAIRS_H
#define PORESP_BOND_GRAN_PAIRS_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "bond_gran_cracks.h"
#include "bond_gran_deck.h"
#include "bond_gran_kernel.h"

// AVX2 + FMA twin of the force loops, chosen at run time (GCC on x86-64)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(PORESP_NO_SIMD)
#define BG_HAVE_SIMD 1
#else
#define BG_HAVE_SIMD 0
#endif

namespace BondGran {

// The host's arrays at the time of a call (owned atoms first, then ghosts), the pair's
// neighbour list (half, newton off: owned-owned once, owned-ghost under the owned atom)
// and the store's per-atom rows. Filled by the adapter before each call into PairCore.
struct PairArrays {
  int nlocal = 0, me = 0;
  double **x = nullptr, **v = nullptr, **omega = nullptr, **f = nullptr, **torque = nullptr;
  double *radius = nullptr, *rmass = nullptr;
  const int *tag = nullptr, *type = nullptr;
  bool periodic = false;
  const char *ghost_cutoff_cmd = "";  // the host's command for the ghost cutoff (messages)
  // neighbour list
  int inum = 0;
  const int *ilist = nullptr, *numneigh = nullptr;
  int **firstneigh = nullptr;
  int neighmask = ~0;
  // store rows (BondGranLayout) and dump columns, capacities
  double **data = nullptr, **peratom = nullptr;
  int maxbond = 0, maxcontact = 0;
  // crack records of this rank (nullptr: none wanted), step and time of this compute
  std::vector<double> *events = nullptr;
  long long step = 0;
  double time = 0.0;
  // energy and virial
  bool want_energy = false, evflag = false;
};

// What the core asks of the host.
class PairHost {
 public:
  virtual ~PairHost() {}
  // local index (owned or ghost) of the atom with this tag, -1 if none
  virtual int map_tag(double tag) const = 0;
  // the image of j closest to i (periodic axes)
  virtual int closest_image(int i, int j) = 0;
  // stop this rank with an ERROR (the host's error->one; does not return)
  virtual void fail_one(const char *msg) = 0;
  // energy/virial tally of the pair (i, j): force (fx, fy, fz) on i, (dx, dy, dz) = x_i - x_j
  virtual void tally(int i, int j, double energy, double fx, double fy, double fz, double dx, double dy,
                     double dz) = 0;
};

class PairCore {
 public:
  typedef PairCoeff Coeff;
  std::vector<Coeff> coeffs;  // (ntypes+1)^2, index itype*(ntypes+1)+jtype
  int ntypes = 0;
  Coeff &cf(int i, int j) { return coeffs[i * (ntypes + 1) + j]; }
  double bond_tol = 0.01;
  long long seed = 0;

  PairArrays A;               // the view, refreshed by the adapter before each call
  PairHost *host_ = nullptr;

  // store rows
  double *bond(int i, int k) { return A.data[i] + BondGranLayout::H_SIZE + k * BondGranLayout::B_SIZE; }
  double *contact(int i, int k)
  {
    return A.data[i] + BondGranLayout::H_SIZE + A.maxbond * BondGranLayout::B_SIZE + k * BondGranLayout::C_SIZE;
  }
  int find_bond(int i, double tag);
  int find_contact(int i, double tag);
  double *add_contact(int i, double tag);
  void remove_bond(int i, int k);
  void remove_contact(int i, int k);

  // bonding by gap: every listed pair with gap < bond_tol min(ri, rj) of bonded types
  void create_bonds();
  // per-rank state from the rows (after a neighbour build; lastcall: its step)
  void build_from_store(long long lastcall);
  // rows current again; the per-rank state stale
  void sync_to_store();
  bool live() const { return live_; }
  long long built_lastcall() const { return built_lastcall_; }
  // one force evaluation (dt = 0 in a setup: no increments), then the broken bonds dropped
  void compute(double dt, bool simd)
  {
#if BG_HAVE_SIMD
    if (simd)
      force_loops_avx2(dt);
    else
#endif
      force_loops(dt);
    if (!broken_.empty()) remove_broken();
  }

 private:
  // Each bond once per rank: from the lower tag when both atoms are owned, from the owned
  // atom when the partner is a ghost (the partner's rank computes it as well, with the
  // same tag-ordered arithmetic).
  struct BondRec {
    int a, b;   // local indices, tag[a] < tag[b]
    int h;      // neighbour-list entry of the pair (contact history), -1: not listed
    int ci;     // coeffs index of the type pair
    double fa, Reff, meff;  // ra/(ra+rb), ra rb/(ra+rb), ma mb/(ma+mb)
    BondState s;
    BondConst c;  // derived from radii, masses and the pair_coeff
  };
  std::vector<BondRec> bonds_;
  // contact history aligned with the neighbour list: entry hoff_[i] + jj
  std::vector<int> hoff_;
  std::vector<double> hshear_;         // 3 per entry: tangential spring (on b, tag frame)
  std::vector<unsigned char> hflag_;   // HF_CONTACT: spring live; HF_BONDED: done in the bond loop
  enum { HF_CONTACT = 1, HF_BONDED = 2 };
  bool live_ = false;                  // bonds_/hshear_ hold the state (rows are stale)
  long long built_lastcall_ = -1;      // the neighbour build they were made for
  std::vector<std::pair<int, int> > broken_;  // (bonds_ index, break mode) of this compute

  void force_loops(double dt);
#if BG_HAVE_SIMD
  void force_loops_avx2(double dt);
#endif
  void remove_broken();
  double contact_pair(int a, int b, int h, double Reff, double meff, double dt, const Kinematics &k, double F[3],
                      double &energy, const PairRotation *R = 0);
  void record_break(const BondRec &r, const Kinematics &k, const BondResult &br);
  int find_entry(int i, int j) const;
  void apply_pair(int a, int b, int i, int j, const double F[3], const double Ta[3], const double Tb[3],
                  double energy, double dx, double dy, double dz);
};

using namespace BondGranLayout;

inline int PairCore::find_bond(int i, double tag)
{
  const int nb = static_cast<int>(A.data[i][H_NB]);
  for (int k = 0; k < nb; ++k)
    if (bond(i, k)[B_TAG] == tag) return k;
  return -1;
}

inline int PairCore::find_contact(int i, double tag)
{
  const int nc = static_cast<int>(A.data[i][H_NC]);
  for (int k = 0; k < nc; ++k)
    if (contact(i, k)[C_TAG] == tag) return k;
  return -1;
}

inline double *PairCore::add_contact(int i, double tag)
{
  const int nc = static_cast<int>(A.data[i][H_NC]);
  if (nc >= A.maxcontact) {
    char msg[200];
    snprintf(msg, sizeof(msg), "Pair bond/gran: atom %d has more than maxcontact = %d contacts; raise maxcontact",
             A.tag[i], A.maxcontact);
    host_->fail_one(msg);
  }
  double *c = contact(i, nc);
  for (int s = 0; s < C_SIZE; ++s) c[s] = 0.0;
  c[C_TAG] = tag;
  A.data[i][H_NC] = nc + 1;
  return c;
}

// The slots after k move down one (not the last into k): the rows keep the order of
// bonds_, so a rebuild from the rows (after write_restart, at a run's end) computes the
// bonds in the same order as before and the run continues with the same round-off.
inline void PairCore::remove_bond(int i, int k)
{
  const int nb = static_cast<int>(A.data[i][H_NB]);
  if (k != nb - 1) memmove(bond(i, k), bond(i, k + 1), sizeof(double) * B_SIZE * (nb - 1 - k));
  A.data[i][H_NB] = nb - 1;
}

inline void PairCore::remove_contact(int i, int k)
{
  const int nc = static_cast<int>(A.data[i][H_NC]);
  if (k != nc - 1) memcpy(contact(i, k), contact(i, nc - 1), sizeof(double) * C_SIZE);
  A.data[i][H_NC] = nc - 1;
}

// Runs once (first compute of the first run, or at the requested step): bond every
// listed pair whose gap is below bond_tol * min(ri, rj) and whose types are bonded.
// A pair with a ghost partner is bonded on each rank from that rank's owned atom.
inline void PairCore::create_bonds()
{
  double **x = A.x;
  double *radius = A.radius;
  const int *type = A.type;
  const int *tag = A.tag;
  const int nlocal = A.nlocal;
  const int inum = A.inum;
  const int *ilist = A.ilist, *numneigh = A.numneigh;
  int **firstneigh = A.firstneigh;
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    for (int jj = 0; jj < numneigh[i]; ++jj) {
      const int j = firstneigh[i][jj] & A.neighmask;
      if (cf(type[i], type[j]).bond.mode == BondGran::BOND_NONE) continue;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double gap = d - radius[i] - radius[j];
      if (gap >= bond_tol * std::min(radius[i], radius[j])) continue;
      const int ends[2] = {i, j};
      for (int e = 0; e < 2; ++e) {
        const int me = ends[e], other = ends[1 - e];
        if (me >= nlocal) continue;
        if (find_bond(me, tag[other]) >= 0) continue;
        const int nb = static_cast<int>(A.data[me][H_NB]);
        if (nb >= A.maxbond) {
          char msg[200];
          snprintf(msg, sizeof(msg), "Pair bond/gran: atom %d would get more than maxbond = %d bonds; raise maxbond",
                   tag[me], A.maxbond);
          host_->fail_one(msg);
        }
        double *b = bond(me, nb);
        for (int s = 0; s < B_SIZE; ++s) b[s] = 0.0;
        b[B_TAG] = tag[other];
        b[B_L0] = d;
        // unit normal from the lower tag to the higher (x[j] - x[i] is the pair's image)
        const double sg = (tag[i] < tag[j] ? 1.0 : -1.0) / d;
        b[B_N] = sg * dx;
        b[B_N + 1] = sg * dy;
        b[B_N + 2] = sg * dz;
        A.data[me][H_NB] = nb + 1;
        A.peratom[me][0] = nb + 1;
      }
    }
  }
}

// Force F (on b, -F on a) and torques of one pair, tag-ordered a < b, added to the owned
// ones of the two atoms; the virial/energy tally is for the list's i, j (dx = x_i - x_j).
BG_INLINE void PairCore::apply_pair(int a, int b, int i, int j, const double F[3], const double Ta[3],
                              const double Tb[3], double energy, double dx, double dy, double dz)
{
  const int nlocal = A.nlocal;
  double **f = A.f, **torque = A.torque;
  if (a < nlocal)
    for (int c = 0; c < 3; ++c) {
      f[a][c] -= F[c];
      torque[a][c] += Ta[c];
    }
  if (b < nlocal)
    for (int c = 0; c < 3; ++c) {
      f[b][c] += F[c];
      torque[b][c] += Tb[c];
    }
  if (A.evflag) {
    const double sgn = (i == b) ? 1.0 : -1.0;  // force on i
    host_->tally(i, j, energy, sgn * F[0], sgn * F[1], sgn * F[2], dx, dy, dz);
  }
}

// Neighbour-list entry of the pair (i, j), or -1. Entries live under their owned atom.
inline int PairCore::find_entry(int i, int j) const
{
  const int nlocal = A.nlocal;
  const int ends[2][2] = {{i, j}, {j, i}};
  for (int e = 0; e < 2; ++e) {
    const int p = ends[e][0], q = ends[e][1];
    if (p >= nlocal || hoff_[p] < 0) continue;
    const int *jl = A.firstneigh[p];
    for (int jj = 0; jj < A.numneigh[p]; ++jj)
      if ((jl[jj] & A.neighmask) == q) return hoff_[p] + jj;
  }
  return -1;
}

// Per-rank state from the store rows: contact springs onto the neighbour list entries,
// bonds into bonds_ (each once per rank, partner indices resolved once).
inline void PairCore::build_from_store(long long lastcall)
{
  const int *tag = A.tag, *type = A.type;
  double *radius = A.radius, *rmass = A.rmass;
  double **x = A.x;
  const int nlocal = A.nlocal;
  const bool periodic = A.periodic;
  const int inum = A.inum;
  const int *ilist = A.ilist, *numneigh = A.numneigh;
  int **firstneigh = A.firstneigh;

  hoff_.assign(nlocal, -1);
  int total = 0;
  for (int ii = 0; ii < inum; ++ii) {
    hoff_[ilist[ii]] = total;
    total += numneigh[ilist[ii]];
  }
  hshear_.assign(3 * static_cast<size_t>(total), 0.0);
  hflag_.assign(total, 0);
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    if (A.data[i][H_NC] == 0.0) continue;
    for (int jj = 0; jj < numneigh[i]; ++jj) {
      const int j = firstneigh[i][jj] & A.neighmask;
      const int kc = find_contact(i, tag[j]);
      if (kc < 0) continue;
      const int e = hoff_[i] + jj;
      for (int c = 0; c < 3; ++c) hshear_[3 * e + c] = contact(i, kc)[C_SHEAR + c];
      hflag_[e] = HF_CONTACT;
    }
  }

  bonds_.clear();
  // capacity once (an upper bound: bonds between owned atoms are in two rows): growing by
  // doubling copied the 224-byte records of ~10^5 bonds several times at each rebuild
  size_t nrows = 0;
  for (int i = 0; i < nlocal; ++i) nrows += static_cast<size_t>(A.data[i][H_NB]);
  bonds_.reserve(nrows);
  for (int i = 0; i < nlocal; ++i) {
    const int nb = static_cast<int>(A.data[i][H_NB]);
    A.peratom[i][0] = nb;
    A.peratom[i][1] = A.data[i][H_BROKEN_T];
    A.peratom[i][2] = A.data[i][H_BROKEN_S];
    for (int kk = 0; kk < nb; ++kk) {
      const double *bi = bond(i, kk);
      const int jtag = static_cast<int>(bi[B_TAG]);
      const int jm = host_->map_tag(bi[B_TAG]);
      if (jm < 0) {
        char msg[400];
        snprintf(msg, sizeof(msg), "Pair bond/gran: bond partner %d of atom %d is not on this rank nor a ghost; "
                 "raise the ghost cutoff ('%s ...'), or the partner was lost "
                 "through a fixed boundary (use boundary m)", jtag, tag[i], A.ghost_cutoff_cmd);
        // error->one aborts without flushing the screen file: say it on stderr as well
        fprintf(stderr, "ERROR on proc %d: %s\n", A.me, msg);
        host_->fail_one(msg);
      }
      // closest image only matters with periodic axes (it walks the sametag chain)
      const int j = periodic ? host_->closest_image(i, jm) : jm;
      // an owned pair is kept once, from its lower tag
      if (j < nlocal && tag[i] > tag[j]) continue;
      if (j < nlocal && find_bond(j, tag[i]) < 0)
        host_->fail_one("Pair bond/gran: bond stored on one atom only (internal error)");
      BondRec r;
      r.a = (tag[i] < tag[j]) ? i : j;
      r.b = (r.a == i) ? j : i;
      r.h = find_entry(r.a, r.b);
      if (r.h >= 0) hflag_[r.h] |= HF_BONDED;
      r.ci = type[r.a] * (ntypes + 1) + type[r.b];
      r.s.L0 = bi[B_L0];
      for (int c = 0; c < 3; ++c) {
        r.s.Fs[c] = bi[B_FS + c];
        r.s.Mb[c] = bi[B_MB + c];
      }
      r.s.Mt = bi[B_MT];
      for (int c = 0; c < 3; ++c) r.s.n0[c] = bi[B_N + c];
      if (r.s.n0[0] == 0.0 && r.s.n0[1] == 0.0 && r.s.n0[2] == 0.0) {
        // a bond read without its frame (bond file of tags only): the current normal
        double dr[3], dd = 0.0;
        for (int c = 0; c < 3; ++c) {
          dr[c] = x[r.b][c] - x[r.a][c];
          dd += dr[c] * dr[c];
        }
        for (int c = 0; c < 3; ++c) r.s.n0[c] = dr[c] / std::sqrt(dd);
      }
      r.meff = rmass[r.a] * rmass[r.b] / (rmass[r.a] + rmass[r.b]);
      r.fa = radius[r.a] / (radius[r.a] + radius[r.b]);
      r.Reff = radius[r.a] * radius[r.b] / (radius[r.a] + radius[r.b]);
      const BondGran::BondParams &bp = coeffs[r.ci].bond;
      BondGran::bond_prepare(bp, radius[r.a], radius[r.b], rmass[r.a], rmass[r.b], r.c);
      if (bp.dist != BondGran::DIST_NONE) {
        // the same numbers on every rank and after every rebuild: from the tags and the seed
        r.c.sigma_t = BondGran::draw_strength(bp.sigma_t, bp.dist, bp.sd_t, bp.weibull_m, tag[r.a], tag[r.b], seed, 0);
        r.c.coh = BondGran::draw_strength(bp.coh, bp.dist, bp.sd_c, bp.weibull_m, tag[r.a], tag[r.b], seed, 1);
      }
      bonds_.push_back(r);
    }
  }
  live_ = true;
  built_lastcall_ = lastcall;
}

// Rows current again: bond state by tag into both owned rows, contact lists rewritten
// from the neighbour-list springs. The per-rank arrays are stale afterwards.
inline void PairCore::sync_to_store()
{
  if (!live_) return;
  live_ = false;
  const int *tag = A.tag;
  const int nlocal = A.nlocal;
  for (size_t n = 0; n < bonds_.size(); ++n) {
    const BondRec &r = bonds_[n];
    const int ends[2] = {r.a, r.b};
    for (int e = 0; e < 2; ++e) {
      const int me = ends[e];
      if (me >= nlocal) continue;
      const int k = find_bond(me, tag[ends[1 - e]]);
      if (k < 0) host_->fail_one("Pair bond/gran: bond missing from the store (internal error)");
      double *b = bond(me, k);
      for (int c = 0; c < 3; ++c) {
        b[B_FS + c] = r.s.Fs[c];
        b[B_MB + c] = r.s.Mb[c];
        b[B_N + c] = r.s.n0[c];
      }
      b[B_MT] = r.s.Mt;
    }
  }
  for (int i = 0; i < nlocal; ++i) A.data[i][H_NC] = 0.0;
  const int inum = A.inum;
  const int *ilist = A.ilist, *numneigh = A.numneigh;
  int **firstneigh = A.firstneigh;
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    for (int jj = 0; jj < numneigh[i]; ++jj) {
      const int e = hoff_[i] + jj;
      if (!(hflag_[e] & HF_CONTACT)) continue;
      const int j = firstneigh[i][jj] & A.neighmask;
      const double *sh = &hshear_[3 * static_cast<size_t>(e)];
      double *ci = add_contact(i, tag[j]);
      for (int c = 0; c < 3; ++c) ci[C_SHEAR + c] = sh[c];
      if (j < nlocal) {
        double *cj = add_contact(j, tag[i]);
        for (int c = 0; c < 3; ++c) cj[C_SHEAR + c] = sh[c];
      }
    }
  }
  for (int i = 0; i < nlocal; ++i) A.peratom[i][3] = A.data[i][H_NC];
}

// Hertz/linear contact of the tag-ordered pair (a, b) whose spring is list entry h;
// k is the pair's kinematics, overlap > 0. Adds the force on b to F; returns F_n.
BG_INLINE double PairCore::contact_pair(int a, int b, int h, double Reff, double meff, double dt,
                                const BondGran::Kinematics &k, double F[3], double &energy,
                                const BondGran::PairRotation *R)
{
  double *radius = A.radius;
  const int *type = A.type;
  const int nlocal = A.nlocal;
  const double overlap = radius[a] + radius[b] - k.d;
  double *shear = &hshear_[3 * static_cast<size_t>(h)];
  if (!(hflag_[h] & HF_CONTACT)) {
    shear[0] = shear[1] = shear[2] = 0.0;
    hflag_[h] |= HF_CONTACT;
  }
  BondGran::ContactResult cr;
  BondGran::contact(k, overlap, Reff, meff, dt, cf(type[a], type[b]).contact, shear, cr, R);
  for (int c = 0; c < 3; ++c) F[c] += cr.F[c];
  energy += cr.energy;
  double **peratom = A.peratom;
  if (a < nlocal) peratom[a][3] += 1.0;
  if (b < nlocal) peratom[b][3] += 1.0;
  return cr.fn;
}

// The two force loops of compute(): contacts of unbonded listed pairs, then the bonds with
// the contacts of touching bonded pairs.
BG_INLINE void PairCore::force_loops(double dt)
{
  double **x = A.x, **v = A.v, **omega = A.omega;
  double *radius = A.radius, *rmass = A.rmass;
  const int *tag = A.tag, *type = A.type;
  double **peratom = A.peratom;
  const int nlocal = A.nlocal;
  const bool want_energy = A.want_energy;
  const double zero3[3] = {0.0, 0.0, 0.0};
  BondGran::Kinematics k;
  double Ta[3], Tb[3];

  for (int i = 0; i < nlocal; ++i) peratom[i][3] = 0.0;

  // ---------------- contacts of unbonded listed pairs (bonded ones: in the bond loop)
  const int inum = A.inum;
  const int *ilist = A.ilist, *numneigh = A.numneigh;
  int **firstneigh = A.firstneigh;
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // data() + offset: an atom without neighbours may sit at the end (hoff_[i] == size)
    unsigned char *fl = hflag_.data() + hoff_[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2], ri = radius[i];
    for (int jj = 0; jj < jnum; ++jj) {
      if (fl[jj] & HF_BONDED) continue;
      const int j = jlist[jj] & A.neighmask;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = ri + radius[j];
      if (rsq >= radsum * radsum) {  // not touching: the tangential spring is forgotten
        if (fl[jj]) fl[jj] = 0;
        continue;
      }
      const int a = (tag[i] < tag[j]) ? i : j, b = (a == i) ? j : i;
      BondGran::kinematics(x[a], x[b], v[a], v[b], omega[a], omega[b], radius[a], radius[b], k);
      double F[3] = {0.0, 0.0, 0.0}, energy = 0.0;
      const double Reff = radius[a] * radius[b] / radsum;
      const double meff = rmass[a] * rmass[b] / (rmass[a] + rmass[b]);
      const double fn = contact_pair(a, b, hoff_[i] + jj, Reff, meff, dt, k, F, energy);
      const BondGran::ContactParams &cp = cf(type[a], type[b]).contact;
      double Mr[3] = {0.0, 0.0, 0.0};
      if (cp.mu_r > 0.0) BondGran::rolling_torque(k, cp.mu_r, Reff, fn, Mr);
      BondGran::torques(k, F, Mr, Ta, Tb);
      apply_pair(a, b, i, j, F, Ta, Tb, energy, dx, dy, dz);
    }
  }

  // ---------------- bonds (with the contact of a touching bonded pair)
  broken_.clear();
  const int nbonds = static_cast<int>(bonds_.size());
  for (int n = 0; n < nbonds; ++n) {
    BondRec &r = bonds_[n];
    const int a = r.a, b = r.b;
    BondGran::kinematics_f(x[a], x[b], v[a], v[b], omega[a], omega[b], r.fa, k);
    double F[3] = {0.0, 0.0, 0.0}, energy = 0.0;
    // one rotation of the pair's frame for the bond state and the contact spring beside it
    BondGran::PairRotation R;
    BondGran::bond_rotation(k, dt, r.s, R);
    if (r.h >= 0) {
      if (k.d < radius[a] + radius[b])
        contact_pair(a, b, r.h, r.Reff, r.meff, dt, k, F, energy, &R);
      else if (hflag_[r.h] & HF_CONTACT)
        hflag_[r.h] &= ~HF_CONTACT;
    }
    const Coeff &co = coeffs[r.ci];
    BondGran::BondResult br;
    BondGran::bond_step(k, R, r.c, co.bond, dt, r.s, br, want_energy, false);
    const double *M = zero3;
    if (br.B >= 1.0) {
      // broken: no bond force from this step on; the pair carries on as a contact
      broken_.push_back(std::make_pair(n, br.mode));
      if (a < nlocal && A.events) record_break(r, k, br);  // once, by the lower tag's owner
    } else {
      for (int c = 0; c < 3; ++c) F[c] += br.F[c];
      M = br.M;
      energy += br.energy;
    }
    BondGran::torques(k, F, M, Ta, Tb);
    apply_pair(a, b, a, b, F, Ta, Tb, energy, x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]);
  }
  for (int i = 0; i < nlocal; ++i)
    if (peratom[i][3] > A.maxcontact) {
      char msg[200];
      snprintf(msg, sizeof(msg), "Pair bond/gran: atom %d has more than maxcontact = %d contacts; raise maxcontact",
               tag[i], A.maxcontact);
      host_->fail_one(msg);
    }
}

// One crack record (bond_gran_cracks.h) for the store's CSV and VTK files.
inline void PairCore::record_break(const BondRec &r, const BondGran::Kinematics &k, const BondGran::BondResult &br)
{
  using namespace BondGran;
  double **x = A.x;
  double *radius = A.radius;
  const int a = r.a;
  const long long step = A.step;
  double ev[CR_SIZE];
  ev[CR_STEP] = static_cast<double>(step);
  ev[CR_TIME] = A.time;
  for (int c = 0; c < 3; ++c) {
    ev[CR_X + c] = x[a][c] + k.la * k.n[c];
    ev[CR_NX + c] = k.n[c];
  }
  ev[CR_MODE] = static_cast<double>(br.mode);
  ev[CR_TAGA] = static_cast<double>(A.tag[a]);
  ev[CR_TAGB] = static_cast<double>(A.tag[r.b]);
  ev[CR_B] = br.B;
  const double rmin = std::min(radius[a], radius[r.b]);
  ev[CR_RADIUS] = coeffs[r.ci].bond.lambda * rmin;
  ev[CR_AREA] = 1.0 / r.c.invA;
  ev[CR_SIGMA] = br.sigma;
  ev[CR_TAU] = br.tau;
  ev[CR_SIGMA_T] = r.c.sigma_t;
  ev[CR_COH] = r.c.coh;
  ev[CR_ENERGY] = bond_energy(r.c, r.s, k.d);
  A.events->insert(A.events->end(), ev, ev + CR_SIZE);
}

// Broken bonds (marked in compute): counted, dropped from the owned rows and from bonds_.
inline void PairCore::remove_broken()
{
  const int *tag = A.tag;
  const int nlocal = A.nlocal;
  for (size_t q = 0; q < broken_.size(); ++q) {
    BondRec &r = bonds_[broken_[q].first];
    const int mode = broken_[q].second;
    const int col = (mode == BondGran::BROKEN_TENSION) ? H_BROKEN_T : H_BROKEN_S;
    const int pcol = (mode == BondGran::BROKEN_TENSION) ? 1 : 2;
    const int ends[2] = {r.a, r.b};
    for (int e = 0; e < 2; ++e) {
      const int me = ends[e];
      if (me >= nlocal) continue;
      A.data[me][col] += 1.0;
      A.peratom[me][pcol] = A.data[me][col];
      const int k = find_bond(me, tag[ends[1 - e]]);
      if (k < 0) host_->fail_one("Pair bond/gran: bond missing from the store (internal error)");
      remove_bond(me, k);
      A.peratom[me][0] = A.data[me][H_NB];
    }
    if (r.h >= 0) hflag_[r.h] &= ~HF_BONDED;
    r.a = -1;
  }
  size_t w = 0;
  for (size_t n = 0; n < bonds_.size(); ++n)
    if (bonds_[n].a >= 0) bonds_[w++] = bonds_[n];
  bonds_.resize(w);
}

#if BG_HAVE_SIMD
// force_loops compiled a second time for AVX2 + FMA (everything it calls inlined into it):
// the bond and contact arithmetic then takes fused multiply-adds and 4-wide registers.
// Chosen at run time where the CPU has both (simd auto); results differ from the baseline
// code in the last bits only, and runs on one machine take the same path on any rank count.
__attribute__((target("avx2,fma"), flatten)) inline void PairCore::force_loops_avx2(double dt) { force_loops(dt); }
#endif

}  // namespace BondGran

#endif
