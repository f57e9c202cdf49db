/* PORE_SP package for LAMMPS: fix bond/gran/store (per-atom bond and contact lists of
   pair_style bond/gran). See fix_bond_gran_store.h; the LIGGGHTS store
   (../fix_bond_gran_store.cpp) method for method. */

#include "fix_bond_gran_store.h"
#include "sp_ieee.h"
#include "pair_bond_gran.h"
#include "bond_gran_rows.h"

#include <mpi.h>
#include <cstdlib>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace BondGranLayout;

/* ======================================================================
   FixBondGranStore: per-atom bond and contact lists
   fix bond_gran_store all bond/gran/store maxbond maxcontact
   Created by pair bond/gran; users only read it (dump f_bond_gran_store[k],
   thermo f_bond_gran_store[k]).
   ====================================================================== */

FixBondGranStore::FixBondGranStore(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), owner(NULL), data(NULL), peratom(NULL), bonds_created(0), vtk_every(0), evfp(NULL),
      outputs_open(false), restarted(false)
{
  if (narg != 5) error->all(FLERR, std::string("Illegal fix bond/gran/store command (created by pair bond/gran)"));
  maxbond = atoi(arg[3]);
  maxcontact = atoi(arg[4]);
  if (maxbond < 1 || maxcontact < 1) error->all(FLERR, std::string("Fix bond/gran/store: maxbond and maxcontact must be >= 1"));
  rowsize = BondGran::row_size(maxbond, maxcontact);

  restart_global = 1;
  restart_peratom = 1;
  peratom_flag = 1;
  size_peratom_cols = 4;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
  nevery = 1;
  create_attribute = 1;     // atoms created later start with empty lists (set_arrays)
  maxexchange = rowsize;    // the most pack_exchange sends per atom

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixBondGranStore::~FixBondGranStore()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(data);
  memory->destroy(peratom);
  if (evfp) fclose(evfp);
}

int FixBondGranStore::setmask()
{
  return FixConst::END_OF_STEP | FixConst::PRE_EXCHANGE | FixConst::MIN_PRE_EXCHANGE;
}

void FixBondGranStore::init() { open_outputs(); }

void FixBondGranStore::set_outputs(const std::string &csv, const std::string &vtk, int every)
{
  if (csv != event_file) {
    if (evfp) fclose(evfp);
    evfp = NULL;
    outputs_open = false;
    event_file = csv;
  }
  vtk_prefix = vtk;
  vtk_every = every;
}

// Rank 0 opens the break file before the first run that uses it, anew, or continued after a
// restart (BondGran::crack_csv_open, bond_gran_rows.h).
void FixBondGranStore::open_outputs()
{
  if (outputs_open || event_file.empty()) return;
  outputs_open = true;
  if (comm->me != 0) return;
  std::string warning;
  const std::string err = BondGran::crack_csv_open(event_file, restarted, static_cast<long long>(update->ntimestep),
                                                   records, evfp, warning);
  if (!warning.empty()) error->warning(FLERR, warning);
  if (!err.empty()) error->one(FLERR, err);
}

// Between two reneighbourings the pair keeps the state in its own per-rank arrays; the
// rows are brought up to date before atoms migrate or sort (pre_exchange), before
// restart packing, and after each run (so commands between runs see current rows).
void FixBondGranStore::sync_rows()
{
  if (owner && owner->state_live()) owner->sync_to_store();
}
void FixBondGranStore::setup_pre_exchange() { sync_rows(); }
void FixBondGranStore::pre_exchange() { sync_rows(); }

void FixBondGranStore::min_pre_exchange() { sync_rows(); }

// per-atom dump columns: kept current by the pair (bond counts when bonds form or break,
// contacts at every compute) and by unpack_exchange
void FixBondGranStore::update_peratom()
{
  for (int i = 0; i < atom->nlocal; ++i) BondGran::row_peratom(data[i], peratom[i]);
}

void FixBondGranStore::end_of_step()
{
  flush_events();
  if (vtk_every > 0 && update->ntimestep % vtk_every == 0) write_vtk();
}

void FixBondGranStore::post_run()
{
  sync_rows();
  flush_events();
  if (owner) owner->write_bond_file();
}

// Break events are gathered on rank 0 at every step: appended to the CSV file and kept
// for the VTK files.
void FixBondGranStore::flush_events()
{
  if (!want_events()) {
    events.clear();
    return;
  }
  int nme = static_cast<int>(events.size()), nall = 0;
  MPI_Allreduce(&nme, &nall, 1, MPI_INT, MPI_SUM, world);
  if (nall == 0) return;
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs);
  MPI_Gather(&nme, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all(comm->me == 0 ? nall : 1);
  if (comm->me == 0)
    for (int p = 0, off = 0; p < comm->nprocs; ++p) {
      displs[p] = off;
      off += counts[p];
    }
  MPI_Gatherv(events.empty() ? NULL : events.data(), nme, MPI_DOUBLE, all.data(), counts.data(),
              displs.data(), MPI_DOUBLE, 0, world);
  events.clear();
  if (comm->me != 0) return;
  for (int k = 0; k + BondGran::CR_SIZE <= nall; k += BondGran::CR_SIZE) {
    if (evfp) BondGran::crack_csv_line(evfp, &all[k]);
    if (vtk_every > 0) records.insert(records.end(), &all[k], &all[k] + BondGran::CR_SIZE);
  }
  if (evfp) fflush(evfp);
}

// PREFIX_<step>.vtp with every crack so far (rank 0)
void FixBondGranStore::write_vtk()
{
  if (comm->me != 0) return;
  const double time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  const std::string err = BondGran::crack_vtk_write(vtk_prefix, static_cast<long long>(update->ntimestep), time, records);
  if (!err.empty()) error->one(FLERR, err);
}

// [1] intact bonds, [2] bonds broken in tension, [3] in shear, [4] contacts.
// Each pair is stored on both of its atoms, hence the halving.
double FixBondGranStore::compute_vector(int n)
{
  double mine = 0.0, all = 0.0;
  if (!owner) update_peratom();  // no pair computing: the rows are the reference
  for (int i = 0; i < atom->nlocal; ++i) mine += peratom[i][n];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return 0.5 * all;
}

void FixBondGranStore::grow_arrays(int nmax)
{
  memory->grow(data, nmax, rowsize, "bond/gran/store:data");
  memory->grow(peratom, nmax, 4, "bond/gran/store:peratom");
  array_atom = peratom;
}

// rows by their used slots only (bond_gran_rows.h)
void FixBondGranStore::copy_arrays(int i, int j, int)
{
  BondGran::row_copy(data[i], data[j], maxbond);
  memcpy(peratom[j], peratom[i], sizeof(double) * 4);
}

void FixBondGranStore::set_arrays(int i)
{
  BondGran::row_clear(data[i]);
  memset(peratom[i], 0, sizeof(double) * 4);
}

int FixBondGranStore::used_size(int i) const { return BondGran::row_used(data[i]); }

int FixBondGranStore::pack_exchange(int i, double *buf)
{
  if (owner && owner->state_live())
    error->one(FLERR, std::string("Pair bond/gran: atoms migrate while the pair holds the bond state (internal error: "
                      "no pre_exchange before this exchange)"));
  return BondGran::row_pack(data[i], maxbond, buf);
}

int FixBondGranStore::unpack_exchange(int nlocal, double *buf)
{
  const int m = BondGran::row_unpack(data[nlocal], maxbond, maxcontact, buf);
  if (m < 0) error->one(FLERR, std::string("Pair bond/gran: atom arrived with more bonds/contacts than maxbond/maxcontact"));
  BondGran::row_peratom(data[nlocal], peratom[nlocal]);
  return m;
}

int FixBondGranStore::pack_restart(int i, double *buf)
{
  sync_rows();
  const int m = pack_exchange(i, buf + 1);
  buf[0] = m + 1;
  return m + 1;
}

void FixBondGranStore::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  m++;
  unpack_exchange(nlocal, &extra[nlocal][m]);
}

int FixBondGranStore::size_restart(int i)
{
  sync_rows();
  return used_size(i) + 1;
}
int FixBondGranStore::maxsize_restart() { return rowsize + 1; }

// Global restart data: BondGran::store_restart_record (bond_gran_rows.h)
void FixBondGranStore::write_restart(FILE *fp)
{
  double list[BondGran::STORE_RESTART_N];
  BondGran::store_restart_record(bonds_created, list);
  if (comm->me == 0) {
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), BondGran::STORE_RESTART_N, fp);
  }
}

void FixBondGranStore::restart(char *buf)
{
  const std::string err = BondGran::store_restart_read(reinterpret_cast<double *>(buf), bonds_created);
  if (!err.empty()) error->all(FLERR, err);
  restarted = true;
}

double FixBondGranStore::memory_usage() { return atom->nmax * (rowsize + 4) * sizeof(double); }

