/* PORE_SP package for LAMMPS: pair_style bond/gran.
   Hertz-Mindlin (or linear) frictional contacts plus breakable parallel bonds
   (Potyondy & Cundall 2004), the same keywords, semantics and output as the LIGGGHTS
   style (../pair_bond_gran.h). Host-independent and shared with it: the kernels
   (../bond_gran_kernel.h), the per-rank state and force loops (../bond_gran_pairs.h,
   BondGran::PairCore), keywords and bond files (../bond_gran_deck.h); this file is the
   LAMMPS adapter: the neighbour list request, the view of the host's arrays, the store,
   MPI of the bond files, output.

   Where the per-pair state lives: in FixBondGranStore (lammps/fix_bond_gran_store.h,
   created by the pair, ID "bond_gran_store"), a fixed-size list per atom of bonds
   (partner tag + bond state) and of contacts (partner tag + shear spring), each pair on
   both atoms in the tag-ordered frame, packed on exchange and in restart files. Between
   two reneighbourings the pair works on a per-rank copy (PairCore: bonds, contact springs next to
   the neighbour-list entries), rebuilt from the store after each neighbour build and
   written back before atoms migrate (the store's pre_exchange), before restart packing
   and after each run. Bond partners are found through atom->map(tag), so a bond opened
   beyond the neighbour cutoff keeps its partner while it is a ghost.
   Documentation: doc/pair_bond_gran.md */

#if defined(PAIR_CLASS)

// clang-format off
PairStyle(bond/gran,PairBondGran);
// clang-format on

#else

#ifndef LMP_PAIR_BOND_GRAN_LAMMPS_H
#define LMP_PAIR_BOND_GRAN_LAMMPS_H

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "bond_gran_deck.h"
#include "bond_gran_pairs.h"

#include "fix_bond_gran_store.h"
#include "pair.h"

namespace LAMMPS_NS {

class PairBondGran : public Pair, public BondGran::PairHost {
 public:
  PairBondGran(class LAMMPS *);
  ~PairBondGran() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void init_list(int, class NeighList *) override;

  // Write the per-rank state (bonds_, contact history) back into the store rows and
  // mark it stale, so the next compute rebuilds it from the rows. Called by the store
  // before atoms migrate (pre_exchange), before restart packing, and after each run.
  void sync_to_store();
  bool state_live() const { return core_.live(); }
  // bond_write: the bond list (tags, L0, stored state) to bond_file_out_, by rank 0,
  // sorted by tags (the same file on any rank count). Called by the store after each run.
  void write_bond_file();

 private:
  // the per-rank state and its loops (host-independent, bond_gran_pairs.h): pair_coeff
  // tables, bonds, contact springs
  BondGran::PairCore core_;
  typedef BondGran::PairCoeff Coeff;
  Coeff &cf(int i, int j) { return core_.cf(i, j); }

  // settings
  bigint create_step_;    // -1: at the first run step; -2: never; else at that step
  int maxbond_, maxcontact_;
  std::string event_file_;   // break_file (CSV)
  std::string vtk_prefix_;   // break_vtk prefix, every vtk_every_ steps (0: none)
  int vtk_every_;
  std::string bond_file_in_;   // bond_create file: bonds read from this file
  std::string bond_file_out_;  // bond_write: bond list written at the end of each run
  int simd_;                   // simd auto (1) | off (0)
  bool simd_on_;               // this run takes force_loops_avx2
  double maxrad_;

  class NeighList *list_;
  FixBondGranStore *store_;

  void allocate();
  void read_bond_file();
  void attach_store();
  void view();  // core_.A from the host's arrays, list and store

  // BondGran::PairHost
  int map_tag(double tag) const override;
  int closest_image(int i, int j) override;
  void fail_one(const char *msg) override;
  void tally(int i, int j, double energy, double fx, double fy, double fz, double dx, double dy, double dz) override;
};

}  // namespace LAMMPS_NS

#endif
#endif
