/* PORE_SP package for LAMMPS: fix bond/gran/store, the per-atom bond and contact lists
   of pair_style bond/gran (created by the pair with ID "bond_gran_store"; users only
   read it: dump/thermo f_bond_gran_store[k]). The LIGGGHTS store (../fix_bond_gran_store.h)
   for LAMMPS: same row layout (BondGranLayout, ../bond_gran_deck.h), exchange, restart
   records and outputs; maxexchange is set (LAMMPS sizes its exchange buffers from it).
   Documentation: doc/pair_bond_gran.md */

#ifdef FIX_CLASS

// clang-format off
FixStyle(bond/gran/store,FixBondGranStore);
// clang-format on

#else

#ifndef LMP_FIX_BOND_GRAN_STORE_LAMMPS_H
#define LMP_FIX_BOND_GRAN_STORE_LAMMPS_H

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
  ~FixBondGranStore() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void min_pre_exchange() override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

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
