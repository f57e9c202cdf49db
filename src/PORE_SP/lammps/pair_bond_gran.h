/* PORE_SP package for LAMMPS: pair_style bond/gran.
   Hertz-Mindlin (or linear) frictional contacts plus breakable parallel bonds
   (Potyondy & Cundall 2004), the same keywords, semantics and output as the LIGGGHTS
   style (../pair_bond_gran.h). Physics in ../bond_gran_kernel.h, keywords and bond files
   in ../bond_gran_deck.h (host-independent); this file is the LAMMPS adapter: neighbour
   loop, per-pair state, output.

   Where the per-pair state lives: in FixBondGranStore (lammps/fix_bond_gran_store.h,
   created by the pair, ID "bond_gran_store"), a fixed-size list per atom of bonds
   (partner tag + bond state) and of contacts (partner tag + shear spring), each pair on
   both atoms in the tag-ordered frame, packed on exchange and in restart files. Between
   two reneighbourings the pair works on a per-rank copy (bonds_, contact springs next to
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
#include "bond_gran_kernel.h"

// AVX2 + FMA twin of the force loops, chosen at run time (GCC on x86-64)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(PORESP_NO_SIMD)
#define BG_HAVE_SIMD 1
#else
#define BG_HAVE_SIMD 0
#endif
#include "fix_bond_gran_store.h"
#include "pair.h"

namespace LAMMPS_NS {

class PairBondGran : public Pair {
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
  bool state_live() const { return live_; }
  // bond_write: the bond list (tags, L0, stored state) to bond_file_out_, by rank 0,
  // sorted by tags (the same file on any rank count). Called by the store after each run.
  void write_bond_file();

 private:
  typedef BondGran::PairCoeff Coeff;  // bond_gran_deck.h
  std::vector<Coeff> coeffs_;  // (ntypes+1)^2, index itype*(ntypes+1)+jtype
  Coeff &cf(int i, int j) { return coeffs_[i * (ntypes_ + 1) + j]; }
  int ntypes_;

  // settings
  double bond_tol_;       // bond when gap < bond_tol * min(ri, rj)
  bigint create_step_;    // -1: at the first run step; -2: never; else at that step
  int maxbond_, maxcontact_;
  std::string event_file_;   // break_file (CSV)
  std::string vtk_prefix_;   // break_vtk prefix, every vtk_every_ steps (0: none)
  int vtk_every_;
  std::string bond_file_in_;   // bond_create file: bonds read from this file
  std::string bond_file_out_;  // bond_write: bond list written at the end of each run
  long long seed_;             // strength scatter
  int simd_;                   // simd auto (1) | off (0)
  bool simd_on_;               // this run takes force_loops_avx2
  double maxrad_;

  class NeighList *list_;
  FixBondGranStore *store_;

  // Per-rank working state, rebuilt from the store rows after each reneighbouring
  // (local indices are fixed in between) and written back before atoms move.
  // Each bond once per rank: from the lower tag when both atoms are owned, from the
  // owned atom when the partner is a ghost (the partner's rank computes it as well,
  // with the same tag-ordered arithmetic).
  struct BondRec {
    int a, b;   // local indices, tag[a] < tag[b]
    int h;      // neighbour-list entry of the pair (contact history), -1: not listed
    int ci;     // coeffs_ index of the type pair
    double fa, Reff, meff;  // ra/(ra+rb), ra rb/(ra+rb), ma mb/(ma+mb)
    BondGran::BondState s;
    BondGran::BondConst c;  // derived from radii, masses and the pair_coeff
  };
  std::vector<BondRec> bonds_;
  // contact history aligned with the granular neighbour list: entry hoff_[i] + jj
  std::vector<int> hoff_;
  std::vector<double> hshear_;         // 3 per entry: tangential spring (on b, tag frame)
  std::vector<unsigned char> hflag_;   // HF_CONTACT: spring live; HF_BONDED: done in the bond loop
  enum { HF_CONTACT = 1, HF_BONDED = 2 };
  bool live_;                 // bonds_/hshear_ hold the state (rows are stale)
  bigint built_lastcall_;     // neighbor->lastcall when they were built
  std::vector<std::pair<int, int> > broken_;  // (bonds_ index, break mode) of this compute

  void build_from_store();
  void force_loops(double dt);
#if BG_HAVE_SIMD
  void force_loops_avx2(double dt);
#endif
  void remove_broken();
  double contact_pair(int a, int b, int h, double Reff, double meff, double dt, const BondGran::Kinematics &k,
                    double F[3], double &energy, const BondGran::PairRotation *R = 0);

  void allocate();
  void create_bonds();
  void read_bond_file();
  void record_break(const BondRec &r, const BondGran::Kinematics &k, const BondGran::BondResult &br);
  void attach_store();
  int find_bond(int i, double tag);
  int map_tag(double tag) const;
  int find_contact(int i, double tag);
  double *add_contact(int i, double tag);
  int find_entry(int i, int j) const;
  void apply_pair(int a, int b, int i, int j, const double F[3], const double Ta[3], const double Tb[3],
                  double energy, double dx, double dy, double dz);
  void remove_bond(int i, int k);
  void remove_contact(int i, int k);
};

}  // namespace LAMMPS_NS

#endif
#endif
