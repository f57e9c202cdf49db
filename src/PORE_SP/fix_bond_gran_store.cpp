/* PORE_SP package for LIGGGHTS: fix bond/gran/store (per-atom bond and contact
   lists of pair_style bond/gran). See fix_bond_gran_store.h. */

#include "fix_bond_gran_store.h"
#include "sp_ieee.h"
#include "pair_bond_gran.h"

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
  if (narg != 5) error->all(FLERR, "Illegal fix bond/gran/store command (created by pair bond/gran)");
  maxbond = atoi(arg[3]);
  maxcontact = atoi(arg[4]);
  if (maxbond < 1 || maxcontact < 1) error->all(FLERR, "Fix bond/gran/store: maxbond and maxcontact must be >= 1");
  rowsize = H_SIZE + maxbond * B_SIZE + maxcontact * C_SIZE;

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

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixBondGranStore::~FixBondGranStore()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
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

// Rank 0 opens the break file before the first run that uses it. A fresh store starts
// it anew; a store read from a restart file continues it: the records up to the restart
// step are kept (also in memory, so the VTK files stay cumulative), later ones (from a
// run that went on past the restart and is being redone) dropped.
void FixBondGranStore::open_outputs()
{
  if (outputs_open || event_file.empty()) return;
  outputs_open = true;
  if (comm->me != 0) return;
  std::vector<std::string> kept;
  if (restarted) {
    FILE *in = fopen(event_file.c_str(), "r");
    if (in) {
      char buf[4096];
      bool header_ok = false;
      if (fgets(buf, sizeof(buf), in)) header_ok = strncmp(buf, BondGran::crack_csv_header(),
                                                           strlen(BondGran::crack_csv_header())) == 0;
      if (!header_ok) {
        char msg[600];
        snprintf(msg, sizeof(msg), "Pair bond/gran: break_file %s has another format; it is started anew",
                 event_file.c_str());
        error->warning(FLERR, msg);
      }
      while (header_ok && fgets(buf, sizeof(buf), in)) {
        std::string line(buf);
        while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
        double r[BondGran::CR_SIZE];
        if (!BondGran::crack_csv_parse(line, r) || r[BondGran::CR_STEP] > update->ntimestep) continue;
        kept.push_back(line);
        records.insert(records.end(), r, r + BondGran::CR_SIZE);
      }
      fclose(in);
    }
  }
  evfp = fopen(event_file.c_str(), "w");
  if (!evfp) {
    char msg[600];
    snprintf(msg, sizeof(msg), "Pair bond/gran: cannot open break_file %s for writing", event_file.c_str());
    error->one(FLERR, msg);
  }
  fprintf(evfp, "%s\n", BondGran::crack_csv_header());
  for (const std::string &l : kept) fprintf(evfp, "%s\n", l.c_str());
  fflush(evfp);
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
void FixBondGranStore::min_setup_pre_exchange() { sync_rows(); }
void FixBondGranStore::min_pre_exchange() { sync_rows(); }

// per-atom dump columns: kept current by the pair (bond counts when bonds form or break,
// contacts at every compute) and by unpack_exchange
void FixBondGranStore::update_peratom()
{
  for (int i = 0; i < atom->nlocal; ++i) {
    peratom[i][0] = data[i][H_NB];
    peratom[i][1] = data[i][H_BROKEN_T];
    peratom[i][2] = data[i][H_BROKEN_S];
    peratom[i][3] = data[i][H_NC];
  }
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
  char name[1024];
  snprintf(name, sizeof(name), "%s_" BIGINT_FORMAT ".vtp", vtk_prefix.c_str(), update->ntimestep);
  FILE *fp = fopen(name, "w");
  if (!fp) {
    char msg[1200];
    snprintf(msg, sizeof(msg), "Pair bond/gran: cannot open break_vtk file %s for writing", name);
    error->one(FLERR, msg);
  }
  const double time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  BondGran::crack_vtp(fp, records.data(), records.size() / BondGran::CR_SIZE, time,
                      static_cast<double>(update->ntimestep));
  fclose(fp);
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

// Only the used slots are copied and only the header is cleared: no slot beyond the
// counts is ever read (slots are filled when a bond or contact is added), and touching
// whole rows (2.3 KB per atom at maxbond 14, maxcontact 20) made the start-up and LIGGGHTS'
// atom sorting move tens of MB for nothing.
void FixBondGranStore::copy_arrays(int i, int j, int)
{
  const int nb = static_cast<int>(data[i][H_NB]), nc = static_cast<int>(data[i][H_NC]);
  memcpy(data[j], data[i], sizeof(double) * (H_SIZE + nb * B_SIZE));
  memcpy(contact(j, 0), contact(i, 0), sizeof(double) * nc * C_SIZE);
  memcpy(peratom[j], peratom[i], sizeof(double) * 4);
}

void FixBondGranStore::set_arrays(int i)
{
  memset(data[i], 0, sizeof(double) * H_SIZE);
  memset(peratom[i], 0, sizeof(double) * 4);
}

int FixBondGranStore::used_size(int i) const
{
  return H_SIZE + static_cast<int>(data[i][H_NB]) * B_SIZE + static_cast<int>(data[i][H_NC]) * C_SIZE;
}

// exchange/restart buffers carry only the used slots: header, bonds, contacts
int FixBondGranStore::pack_exchange(int i, double *buf)
{
  if (owner && owner->state_live())
    error->one(FLERR, "Pair bond/gran: atoms migrate while the pair holds the bond state (internal error: "
                      "no pre_exchange before this exchange)");
  const int nb = static_cast<int>(data[i][H_NB]), nc = static_cast<int>(data[i][H_NC]);
  int m = 0;
  for (int c = 0; c < H_SIZE; ++c) buf[m++] = data[i][c];
  for (int k = 0; k < nb * B_SIZE; ++k) buf[m++] = bond(i, 0)[k];
  for (int k = 0; k < nc * C_SIZE; ++k) buf[m++] = contact(i, 0)[k];
  return m;
}

int FixBondGranStore::unpack_exchange(int nlocal, double *buf)
{
  set_arrays(nlocal);
  int m = 0;
  for (int c = 0; c < H_SIZE; ++c) data[nlocal][c] = buf[m++];
  const int nb = static_cast<int>(data[nlocal][H_NB]), nc = static_cast<int>(data[nlocal][H_NC]);
  if (nb > maxbond || nc > maxcontact) error->one(FLERR, "Pair bond/gran: atom arrived with more bonds/contacts than maxbond/maxcontact");
  for (int k = 0; k < nb * B_SIZE; ++k) bond(nlocal, 0)[k] = buf[m++];
  for (int k = 0; k < nc * C_SIZE; ++k) contact(nlocal, 0)[k] = buf[m++];
  peratom[nlocal][0] = nb;
  peratom[nlocal][1] = data[nlocal][H_BROKEN_T];
  peratom[nlocal][2] = data[nlocal][H_BROKEN_S];
  peratom[nlocal][3] = nc;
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

// Global restart data: a tag, the layout version of the per-atom rows, the "bonds formed"
// flag. The tag lets a file from an earlier row layout (which began with the flag, 0 or
// 1) stop with an ERROR instead of being read as garbage.
namespace {
const double RESTART_TAG = 731.0e6;  // any value a 0/1 flag cannot be
const double LAYOUT_VERSION = 2.0;   // 2: bond slot with its normal (B_N), contact slot without a stamp
}  // namespace

void FixBondGranStore::write_restart(FILE *fp)
{
  double list[3] = {RESTART_TAG, LAYOUT_VERSION, static_cast<double>(bonds_created)};
  if (comm->me == 0) {
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 3, fp);
  }
}

void FixBondGranStore::restart(char *buf)
{
  double *list = reinterpret_cast<double *>(buf);
  if (list[0] != RESTART_TAG || list[1] != LAYOUT_VERSION)
    error->all(FLERR, "Pair bond/gran: the restart file holds bonds in an older layout (written before the "
                      "bond frame was stored); rebond from the data file, or rerun with the version that wrote it");
  bonds_created = static_cast<int>(list[2]);
  restarted = true;
}

double FixBondGranStore::memory_usage() { return atom->nmax * (rowsize + 4) * sizeof(double); }

