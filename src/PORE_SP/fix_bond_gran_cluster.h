/* PORE_SP package for LIGGGHTS: fix bond/gran/cluster, the grains that still belong to the
   specimen: per atom 1 if the grain is in the largest cluster of grains connected by intact
   bonds of pair_style bond/gran (its fix bond_gran_store), else 0 (f_ID); f_ID[1] is the
   number of grains outside that cluster (spalled grains and fragments).
     fix ID all bond/gran/cluster N
   Current every N steps (and at the start of a run): found again there when the number of
   intact bonds changed (bonds only break during a run), on all ranks from the gathered bond
   list. The rigs weight their
   strain gauges with it (examples/ucs/ucs.in): a grain that spalls off the specimen leaves
   the gauge instead of dragging it. Documentation: doc/pair_bond_gran.md */

#ifdef FIX_CLASS

FixStyle(bond/gran/cluster,FixBondGranCluster)

#else

#ifndef LMP_FIX_BOND_GRAN_CLUSTER_H
#define LMP_FIX_BOND_GRAN_CLUSTER_H

#include "fix.h"

namespace LAMMPS_NS {

class FixBondGranCluster : public Fix {
 public:
  FixBondGranCluster(class LAMMPS *, int, char **);
  ~FixBondGranCluster();
  int setmask();
  void init();
  void setup(int);
  void end_of_step();
  double compute_vector(int);

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  double memory_usage();

 private:
  class FixBondGranStore *store;
  double *member;      // per atom: 1 in the largest bonded cluster, 0 outside
  double nbond_last;   // intact bond rows (all ranks) when the clusters were found
  double nout;         // grains outside the largest cluster
  double local_rows() const;
  void find_clusters();
};

}  // namespace LAMMPS_NS

#endif
#endif
