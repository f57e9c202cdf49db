/* PORE_SP package for LIGGGHTS: fix bond/gran/cluster (the grains in the largest cluster
   connected by intact bonds). See fix_bond_gran_cluster.h. */

#include "fix_bond_gran_cluster.h"
#include "sp_ieee.h"
#include "fix_bond_gran_store.h"

#include <mpi.h>
#include <algorithm>
#include <cstdlib>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "modify.h"

using namespace LAMMPS_NS;
using namespace BondGranLayout;

FixBondGranCluster::FixBondGranCluster(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), store(NULL), member(NULL), nbond_last(-1.0), nout(0.0)
{
  if (narg != 4) error->all(FLERR, "Illegal fix bond/gran/cluster command (fix ID group bond/gran/cluster N)");
  nevery = atoi(arg[3]);
  if (nevery < 1) error->all(FLERR, "Fix bond/gran/cluster: N must be >= 1");
  // current on multiples of N only: a gauge evaluated there uses the members of that step
  // with their whole displacements, so nothing between two evaluations matters, and a
  // collective every step (slow on oversubscribed ranks) is avoided
  peratom_flag = 1;
  size_peratom_cols = 0;
  peratom_freq = nevery;
  // a global vector, not a scalar: an atom-style variable reads f_ID as the scalar when
  // there is one; f_ID is the per-atom flag, f_ID[1] the count outside
  vector_flag = 1;
  size_vector = 1;
  global_freq = nevery;
  extvector = 0;
  grow_arrays(atom->nmax);
  atom->add_callback(0);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixBondGranCluster::~FixBondGranCluster()
{
  atom->delete_callback(id, 0);
  memory->destroy(member);
}

int FixBondGranCluster::setmask() { return FixConst::END_OF_STEP; }

void FixBondGranCluster::init()
{
  const int k = modify->find_fix("bond_gran_store");
  if (k < 0) error->all(FLERR, "Fix bond/gran/cluster needs pair_style bond/gran (its fix bond_gran_store)");
  store = static_cast<FixBondGranStore *>(modify->fix[k]);
  nbond_last = -1.0;  // a new run (bonds may have been created or read): find them anew
}

// after the setup force computation, where pair bond/gran creates its bonds (a run starts
// on any step: the flags are current at its first step as well)
void FixBondGranCluster::setup(int) { end_of_step(); }

double FixBondGranCluster::local_rows() const
{
  double n = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) n += store->data[i][H_NB];
  return n;
}

// Every N steps. The topology changes only where a bond broke (the pair removes it from both
// rows at once), so the clusters are found again only when the bond count changed.
void FixBondGranCluster::end_of_step()
{
  const double mine = local_rows();
  double all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (all == nbond_last) return;
  nbond_last = all;
  find_clusters();
}

namespace {
std::vector<int> gather_all(const std::vector<int> &mine, MPI_Comm world, int nprocs)
{
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), displs(nprocs);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  int tot = 0;
  for (int p = 0; p < nprocs; ++p) {
    displs[p] = tot;
    tot += counts[p];
  }
  std::vector<int> all(std::max(tot, 1));
  MPI_Allgatherv(n ? const_cast<int *>(mine.data()) : NULL, n, MPI_INT, all.data(), counts.data(),
                 displs.data(), MPI_INT, world);
  all.resize(tot);
  return all;
}

int root_of(std::vector<int> &parent, int a)
{
  while (parent[a] != a) {
    parent[a] = parent[parent[a]];
    a = parent[a];
  }
  return a;
}
}  // namespace

// Every rank gathers the owned tags and the intact bonds (each bond once: from the row of
// its lower tag) and labels the components by union-find, so the result does not depend
// on the decomposition. The largest component is the specimen (a tie goes to the one
// with the smallest tag).
void FixBondGranCluster::find_clusters()
{
  const int nlocal = atom->nlocal;
  const int *tag = atom->tag;
  std::vector<int> mytags(nlocal), mybonds;
  for (int i = 0; i < nlocal; ++i) {
    mytags[i] = tag[i];
    const int nb = static_cast<int>(store->data[i][H_NB]);
    for (int k = 0; k < nb; ++k) {
      const int t = static_cast<int>(store->bond(i, k)[B_TAG]);
      if (tag[i] < t) {
        mybonds.push_back(tag[i]);
        mybonds.push_back(t);
      }
    }
  }
  std::vector<int> tags = gather_all(mytags, world, comm->nprocs);
  const std::vector<int> bonds = gather_all(mybonds, world, comm->nprocs);
  std::sort(tags.begin(), tags.end());
  const int n = static_cast<int>(tags.size());
  auto index = [&tags](int t) {
    auto it = std::lower_bound(tags.begin(), tags.end(), t);
    return (it != tags.end() && *it == t) ? static_cast<int>(it - tags.begin()) : -1;
  };
  std::vector<int> parent(n), size(n, 1);
  for (int a = 0; a < n; ++a) parent[a] = a;
  for (size_t q = 0; q + 1 < bonds.size(); q += 2) {
    const int a = index(bonds[q]), b = index(bonds[q + 1]);
    if (a < 0 || b < 0) continue;  // a partner no longer in the system
    int ra = root_of(parent, a), rb = root_of(parent, b);
    if (ra == rb) continue;
    if (size[ra] < size[rb]) std::swap(ra, rb);
    parent[rb] = ra;
    size[ra] += size[rb];
  }
  // the largest component; tags are sorted, so the first root reached of a size has the
  // smallest tag of its component
  int best = -1;
  for (int a = 0; a < n; ++a) {
    const int r = root_of(parent, a);
    if (best < 0 || size[r] > size[best]) best = r;
  }
  for (int i = 0; i < nlocal; ++i) {
    const int a = index(tag[i]);
    member[i] = (a >= 0 && best >= 0 && root_of(parent, a) == best) ? 1.0 : 0.0;
  }
  nout = best < 0 ? 0.0 : static_cast<double>(n - size[best]);
}

double FixBondGranCluster::compute_vector(int) { return nout; }

void FixBondGranCluster::grow_arrays(int nmax)
{
  memory->grow(member, nmax, "bond/gran/cluster:member");
  vector_atom = member;
}

void FixBondGranCluster::copy_arrays(int i, int j, int) { member[j] = member[i]; }

void FixBondGranCluster::set_arrays(int i) { member[i] = 1.0; }

int FixBondGranCluster::pack_exchange(int i, double *buf)
{
  buf[0] = member[i];
  return 1;
}

int FixBondGranCluster::unpack_exchange(int nlocal, double *buf)
{
  member[nlocal] = buf[0];
  return 1;
}

double FixBondGranCluster::memory_usage() { return static_cast<double>(atom->nmax) * sizeof(double); }
