// GoogleTest on bond_gran_pairs.h (BondGran::PairCore, no LIGGGHTS or LAMMPS): the per-rank
// state and force loops that both hosts' pair_style bond/gran run. A bonded pair is driven
// in shear (positions fixed, one atom moving sideways, as case_shear.in) on one "rank" that
// owns both atoms, and on two "ranks" that each own one and see the other as a ghost: the
// forces and torques must equal the closed form and be bit-identical between the two
// decompositions, across a rebuild from the store rows (a reneighbouring), and the tension
// break must come on the same step on both.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "bond_gran_pairs.h"

using namespace BondGran;

namespace {
const double PI = 3.14159265358979323846;
const double R = 1.0e-3, GAP = 1.0e-6, RHO = 2650.0, KNB = 5.0e12, KSB = 2.0e12, DT = 1.0e-8;

// One rank's arrays: atoms in slots (owned first, then ghosts), a half list, store rows.
class Rank : public PairHost {
 public:
  Rank(const std::vector<int> &tags, int nlocal) : tags_(tags), nlocal_(nlocal)
  {
    const int n = static_cast<int>(tags.size());
    rowsize_ = H_SIZE + MAXB * B_SIZE + MAXC * C_SIZE;
    xs_.assign(3 * n, 0.0);
    vs_.assign(3 * n, 0.0);
    ws_.assign(3 * n, 0.0);
    fs_.assign(3 * n, 0.0);
    ts_.assign(3 * n, 0.0);
    rows_.assign(static_cast<size_t>(n) * rowsize_, 0.0);
    pa_.assign(4 * n, 0.0);
    radius_.assign(n, R);
    rmass_.assign(n, RHO * 4.0 / 3.0 * PI * R * R * R);
    type_.assign(n, 1);
    for (int i = 0; i < n; ++i) {
      x_.push_back(&xs_[3 * i]);
      v_.push_back(&vs_[3 * i]);
      w_.push_back(&ws_[3 * i]);
      f_.push_back(&fs_[3 * i]);
      t_.push_back(&ts_[3 * i]);
      data_.push_back(&rows_[static_cast<size_t>(i) * rowsize_]);
      peratom_.push_back(&pa_[4 * i]);
    }
    // half list, newton off: owned-owned once (i < j), owned-ghost under the owned atom
    firstneigh_.resize(nlocal);
    for (int i = 0; i < nlocal; ++i) {
      ilist_.push_back(i);
      for (int j = i + 1; j < n; ++j) nb_.push_back(j);
    }
    for (int i = 0, off = 0; i < nlocal; ++i) {
      numneigh_.push_back(n - 1 - i);
      firstneigh_[i] = nb_.data() + off;
      off += n - 1 - i;
    }
    PairCoeff c;
    const char *args[] = {"*", "*", "model", "hertz", "E", "1e9", "nu", "0.25", "e", "0.5", "mu", "0.5",
                          "bond", "parallel", "lambda", "1.0", "kn_b", "5e12", "ks_b", "2e12",
                          "sigma_t", "1e7", "coh", "2e7", "phi", "30"};
    const std::string err = parse_pair_coeff(26, const_cast<char **>(args), c);
    if (!err.empty()) throw std::runtime_error(err);
    core.ntypes = 1;
    core.coeffs.assign(4, c);
    core.bond_tol = 0.01;
  }
  double *x(int i) { return x_[i]; }
  double *v(int i) { return v_[i]; }
  double *f(int i) { return f_[i]; }
  double *torque(int i) { return t_[i]; }
  double nbonds(int i) { return data_[i][H_NB]; }

  // the adapter's view() and one compute (forces cleared first, as the host does)
  void view()
  {
    PairArrays &A = core.A;
    A.nlocal = nlocal_;
    A.x = x_.data();
    A.v = v_.data();
    A.omega = w_.data();
    A.f = f_.data();
    A.torque = t_.data();
    A.radius = radius_.data();
    A.rmass = rmass_.data();
    A.tag = tags_.data();
    A.type = type_.data();
    A.inum = nlocal_;
    A.ilist = ilist_.data();
    A.numneigh = numneigh_.data();
    A.firstneigh = firstneigh_.data();
    A.data = data_.data();
    A.peratom = peratom_.data();
    A.maxbond = MAXB;
    A.maxcontact = MAXC;
    A.step = step_;
    core.host_ = this;
  }
  void step(double dt)
  {
    for (double &q : fs_) q = 0.0;
    for (double &q : ts_) q = 0.0;
    view();
    if (!core.live()) core.build_from_store(0);
    core.compute(dt, false);
    ++step_;
  }
  void create()
  {
    view();
    core.create_bonds();
  }
  void reneighbour()
  {
    view();
    core.sync_to_store();
  }

  // PairHost
  int map_tag(double tag) const override
  {
    for (size_t i = 0; i < tags_.size(); ++i)
      if (tags_[i] == tag) return static_cast<int>(i);
    return -1;
  }
  int closest_image(int, int j) override { return j; }
  void fail_one(const char *msg) override { throw std::runtime_error(msg); }
  void tally(int, int, double, double, double, double, double, double, double) override {}

  PairCore core;

 private:
  static const int MAXB = 4, MAXC = 4;
  std::vector<int> tags_;
  int nlocal_, rowsize_ = 0;
  long long step_ = 0;
  std::vector<double> xs_, vs_, ws_, fs_, ts_, rows_, pa_, radius_, rmass_;
  std::vector<double *> x_, v_, w_, f_, t_, data_, peratom_;
  std::vector<int> type_, ilist_, numneigh_, nb_;
  std::vector<int *> firstneigh_;
};

// the same physical pair on each rank: tag 1 at the origin, tag 2 at 2r + gap along x
void place(Rank &rk, int slot, int tag)
{
  rk.x(slot)[0] = (tag == 1) ? 0.0 : 2 * R + GAP;
}
}  // namespace

TEST(PairCore, ShearOnOneAndTwoRanks)
{
  Rank serial({1, 2}, 2);   // owns both
  Rank ra({1, 2}, 1);       // owns tag 1, tag 2 a ghost
  Rank rb({2, 1}, 1);       // owns tag 2, tag 1 a ghost
  place(serial, 0, 1);
  place(serial, 1, 2);
  place(ra, 0, 1);
  place(ra, 1, 2);
  place(rb, 0, 2);
  place(rb, 1, 1);
  for (Rank *r : {&serial, &ra, &rb}) r->create();
  EXPECT_EQ(serial.nbonds(0), 1.0);
  EXPECT_EQ(serial.nbonds(1), 1.0);
  EXPECT_EQ(ra.nbonds(0), 1.0);
  EXPECT_EQ(rb.nbonds(0), 1.0);
  // tag 2 slides along y at 0.01 m/s, positions fixed (no integrator): us = v n dt
  serial.v(1)[1] = ra.v(1)[1] = rb.v(0)[1] = 0.01;
  for (int n = 0; n < 100; ++n) {
    if (n == 50)  // a reneighbouring: the state through the store rows and back
      for (Rank *r : {&serial, &ra, &rb}) r->reneighbour();
    for (Rank *r : {&serial, &ra, &rb}) r->step(DT);
  }
  // the forces of step 100 (the state after 100 increments, as case_shear's run 0)
  for (Rank *r : {&serial, &ra, &rb}) r->step(0.0);
  const double A = PI * R * R, us = 0.01 * 100 * DT;
  EXPECT_NEAR(serial.f(1)[1], -KSB * A * us, 1e-9 * KSB * A * us);
  EXPECT_NEAR(serial.f(0)[1], KSB * A * us, 1e-9 * KSB * A * us);
  EXPECT_NEAR(serial.torque(1)[2], KSB * A * us * (2 * R + GAP) / 2, 1e-9 * KSB * A * us * R);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(serial.f(0)[c], ra.f(0)[c]) << c;  // tag 1
    EXPECT_EQ(serial.f(1)[c], rb.f(0)[c]) << c;  // tag 2
    EXPECT_EQ(serial.torque(0)[c], ra.torque(0)[c]) << c;
    EXPECT_EQ(serial.torque(1)[c], rb.torque(0)[c]) << c;
    // nothing is added to a ghost's force
    EXPECT_EQ(ra.f(1)[c], 0.0);
    EXPECT_EQ(rb.f(1)[c], 0.0);
  }
}

TEST(PairCore, TensionBreakOnTheSameStep)
{
  Rank serial({1, 2}, 2), ra({1, 2}, 1), rb({2, 1}, 1);
  place(serial, 0, 1);
  place(serial, 1, 2);
  place(ra, 0, 1);
  place(ra, 1, 2);
  place(rb, 0, 2);
  place(rb, 1, 1);
  for (Rank *r : {&serial, &ra, &rb}) r->create();
  // pull tag 2 along x: sigma = knb v t reaches sigma_t = 1e7 Pa at step 1000.5
  const double vpull = 1.0e7 / (KNB * DT * 1000.5);
  int broke[3] = {-1, -1, -1};
  Rank *ranks[3] = {&serial, &ra, &rb};
  double *x2[3] = {serial.x(1), ra.x(1), rb.x(0)};
  double *v2[3] = {serial.v(1), ra.v(1), rb.v(0)};
  for (int n = 1; n <= 1100; ++n)
    for (int q = 0; q < 3; ++q) {
      v2[q][0] = vpull;
      x2[q][0] += vpull * DT;  // the move of fix move linear before the forces
      ranks[q]->step(DT);
      const double nb = ranks[q]->nbonds(0);  // slot 0: an owned atom on every rank
      if (nb == 0.0 && broke[q] < 0) broke[q] = n;
    }
  EXPECT_EQ(broke[0], 1001);
  EXPECT_EQ(broke[1], broke[0]);
  EXPECT_EQ(broke[2], broke[0]);
  EXPECT_EQ(serial.nbonds(1), 0.0);
}
