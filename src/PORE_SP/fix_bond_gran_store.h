/* PORE_SP package for LIGGGHTS: fix bond/gran/store, the per-atom bond and
   contact lists of pair_style bond/gran (created by the pair with ID
   "bond_gran_store"; users only read it: dump/thermo f_bond_gran_store[k]).
   Its own file because LIGGGHTS' Make.sh registers fix styles only from files
   named fix_*.h (a FixStyle line in pair_bond_gran.h was never registered in a
   source-tree build). Documentation: doc/pair_bond_gran.md */

#ifdef FIX_CLASS

FixStyle(bond/gran/store,FixBondGranStore)

#else

#ifndef LMP_FIX_BOND_GRAN_STORE_H
#define LMP_FIX_BOND_GRAN_STORE_H

#include <cstdio>
#include <string>
#include <vector>

#include "fix.h"
#include "bond_gran_cracks.h"
#include "bond_gran_deck.h"
#include "bond_gran_rows.h"

namespace LAMMPS_NS {

// Per-atom layout of the store: BondGranLayout in bond_gran_deck.h (shared by both hosts)

class FixBondGranStore : public Fix {
 public:
  FixBondGranStore(class LAMMPS *, int, char **);
  ~FixBondGranStore();
  int setmask();
  void init();
  void setup_pre_exchange();
  void pre_exchange();
  void min_setup_pre_exchange();
  void min_pre_exchange();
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

  // the pair that holds the current state in its per-rank arrays between two
  // reneighbourings (NULL: the rows below are up to date)
  class PairBondGran *owner;
  void sync_rows();  // rows up to date again (owner's state written back)

  // storage access for the pair
  int maxbond, maxcontact, rowsize;
  double **data;     // per-atom rows
  double **peratom;  // dump columns: intact, broken tension, broken shear, contacts
  int bonds_created; // bonds formed once; kept in restart files
  double *bond(int i, int k) { return BondGran::row_bond(data[i], k); }
  double *contact(int i, int k) { return BondGran::row_contact(data[i], maxbond, k); }

  // Crack records (one per broken bond, BondGran::CR_* fields, bond_gran_cracks.h):
  // events = this rank's since the last flush (every step); records = all of them on
  // rank 0 (from the break file as well after a restart), for the cumulative VTK files.
  std::vector<double> events;
  void flush_events();
  // outputs (set by the pair at each pair_style): CSV file, VTK file prefix and interval
  void set_outputs(const std::string &csv, const std::string &vtk, int vtk_every);
  bool want_events() const { return !event_file.empty() || vtk_every > 0; }

 private:
  std::string event_file, vtk_prefix;
  int vtk_every;
  FILE *evfp;
  bool outputs_open;   // CSV opened (and, after a restart, trimmed) by this process
  bool restarted;      // the store came from a restart file: the break file is continued
  std::vector<double> records;
  void open_outputs();
  void write_vtk();
  int used_size(int i) const;
  void update_peratom();
};

}  // namespace LAMMPS_NS

#endif
#endif
