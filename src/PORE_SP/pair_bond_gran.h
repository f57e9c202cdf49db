/* PORE_SP package for LIGGGHTS: pair_style bond/gran.
   Hertz-Mindlin (or linear) frictional contacts plus breakable parallel bonds
   (Potyondy & Cundall 2004). Physics in bond_gran_kernel.h (host-independent);
   this file is the LIGGGHTS adapter: neighbour loop, per-pair state, output.

   Where the per-pair state lives: in FixBondGranStore (created by the pair, ID
   "bond_gran_store"), a fixed-size list per atom of bonds (partner tag + bond
   state) and of contacts (partner tag + shear spring). Each pair is stored on
   both atoms in the tag-ordered frame, packed on exchange and in restart files.
   Not LIGGGHTS' fix contact/history: that one keeps a pair only while it is in the
   granular neighbour list, so a bond opened in tension beyond the skin would be
   lost silently; bond partners here are found through atom->map(tag) instead.
   Documentation: doc/pair_bond_gran.md */

#if defined(PAIR_CLASS)

PairStyle(bond/gran,PairBondGran)

#elif defined(FIX_CLASS)

FixStyle(bond/gran/store,FixBondGranStore)

#else

#ifndef LMP_PAIR_BOND_GRAN_H
#define LMP_PAIR_BOND_GRAN_H

#include <cstdio>
#include <string>
#include <vector>

#include "bond_gran_kernel.h"
#include "fix.h"
#include "pair.h"

namespace LAMMPS_NS {

// Per-atom layout of the store (doubles): header, then bond slots, then contact slots.
namespace BondGranLayout {
enum Header { H_NB = 0, H_NC, H_BROKEN_T, H_BROKEN_S, H_SIZE };
// bond slot: partner tag, L0, Fs[3], Mt, Mb[3]
enum BondSlot { B_TAG = 0, B_L0, B_FS, B_MT = B_FS + 3, B_MB, B_SIZE = B_MB + 3 };
// contact slot: partner tag, shear spring[3], stamp of the last compute that saw it
enum ContactSlot { C_TAG = 0, C_SHEAR, C_STAMP = C_SHEAR + 3, C_SIZE };
}  // namespace BondGranLayout

class FixBondGranStore : public Fix {
 public:
  FixBondGranStore(class LAMMPS *, int, char **);
  ~FixBondGranStore();
  int setmask();
  void init();
  void end_of_step();
  void post_run();
  double compute_vector(int);

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  void write_restart(FILE *);
  void restart(char *);
  double memory_usage();

  // storage access for the pair
  int maxbond, maxcontact, rowsize;
  double **data;     // per-atom rows
  double **peratom;  // dump columns: intact, broken tension, broken shear, contacts
  int bonds_created; // bonds formed once; kept in restart files
  double *bond(int i, int k) { return data[i] + BondGranLayout::H_SIZE + k * BondGranLayout::B_SIZE; }
  double *contact(int i, int k)
  {
    return data[i] + BondGranLayout::H_SIZE + maxbond * BondGranLayout::B_SIZE +
           k * BondGranLayout::C_SIZE;
  }

  // break events of this rank since the last flush: step, time, x, y, z, mode, tag a, tag b, B
  enum { EV_STEP = 0, EV_TIME, EV_X, EV_Y, EV_Z, EV_MODE, EV_TAGA, EV_TAGB, EV_B, EV_SIZE };
  std::vector<double> events;
  std::string event_file;
  void flush_events();

 private:
  FILE *evfp;
  int used_size(int i) const;
  void update_peratom();
};

class PairBondGran : public Pair {
 public:
  PairBondGran(class LAMMPS *);
  ~PairBondGran();
  void compute(int, int);
  void settings(int, char **);
  void coeff(int, char **);
  void init_style();
  double init_one(int, int);
  void init_list(int, class NeighList *);

 private:
  struct Coeff {
    BondGran::ContactParams contact;
    BondGran::BondParams bond;
    // raw user values, kept apart from the derived constants
    double E, nu, e;
  };
  std::vector<Coeff> coeffs_;  // (ntypes+1)^2, index itype*(ntypes+1)+jtype
  Coeff &cf(int i, int j) { return coeffs_[i * (ntypes_ + 1) + j]; }
  int ntypes_;

  // settings
  double bond_tol_;       // bond when gap < bond_tol * min(ri, rj)
  bigint create_step_;    // -1: at the first run step; -2: never; else at that step
  int maxbond_, maxcontact_;
  std::string event_file_;
  double maxrad_;

  class NeighList *list_;
  FixBondGranStore *store_;
  double stamp_;          // counts compute() calls: marks contacts seen this call

  void allocate();
  void create_bonds();
  void attach_store();
  int find_bond(int i, double tag);
  int find_contact(int i, double tag);
  double *add_contact(int i, double tag);
  void apply_pair(int a, int b, int i, int j, const double F[3], const double Ta[3], const double Tb[3],
                  double energy, double dx, double dy, double dz);
  void remove_bond(int i, int k);
  void remove_contact(int i, int k);
  double number(const char *kw, const char *val);
};

}  // namespace LAMMPS_NS

#endif
#endif
