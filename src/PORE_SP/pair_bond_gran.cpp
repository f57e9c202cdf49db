/* PORE_SP package for LIGGGHTS: pair_style bond/gran (adapter).
   See pair_bond_gran.h for where the state lives and doc/pair_bond_gran.md. */

#include "pair_bond_gran.h"
#include "bond_gran_deck.h"
#include "sp_ieee.h"

#include <mpi.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace BondGranLayout;

namespace {
const char *STORE_ID = "bond_gran_store";
}  // namespace

/* ======================================================================
   PairBondGran
   ====================================================================== */

PairBondGran::PairBondGran(LAMMPS *lmp)
    : Pair(lmp), create_step_(-1), maxbond_(16), maxcontact_(16), vtk_every_(0),
      simd_(1), simd_on_(false), maxrad_(0.0), list_(NULL), store_(NULL)
{
  single_enable = 0;
  restartinfo = 0;  // pair_style/pair_coeff are re-issued after read_restart; bonds are in the store
  no_virial_fdotr_compute = 1;
}

PairBondGran::~PairBondGran()
{
  // pair styles are replaced between runs only, when the rows are current (post_run)
  if (store_ && store_->owner == this) store_->owner = NULL;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairBondGran::allocate()
{
  allocated = 1;
  const int nt = atom->ntypes;
  core_.ntypes = nt;
  memory->create(setflag, nt + 1, nt + 1, "pair:setflag");
  memory->create(cutsq, nt + 1, nt + 1, "pair:cutsq");
  for (int i = 0; i <= nt; ++i)
    for (int j = 0; j <= nt; ++j) setflag[i][j] = 0;
  core_.coeffs.assign((nt + 1) * (nt + 1), Coeff());
}

// pair_style keywords: parsed by BondGran::parse_pair_settings (bond_gran_deck.h, the same
// on both hosts); a re-issued pair_style keeps the values it does not name.
void PairBondGran::settings(int narg, char **arg)
{
  BondGran::PairSettings s;
  s.bond_tol = core_.bond_tol;
  s.create_step = create_step_;
  s.maxbond = maxbond_;
  s.maxcontact = maxcontact_;
  s.seed = core_.seed;
  s.simd = simd_;
  const std::string err = BondGran::parse_pair_settings(narg, arg, s);
  if (!err.empty()) error->all(FLERR, err.c_str());
  core_.bond_tol = s.bond_tol;
  create_step_ = static_cast<bigint>(s.create_step);
  maxbond_ = s.maxbond;
  maxcontact_ = s.maxcontact;
  event_file_ = s.event_file;
  vtk_prefix_ = s.vtk_prefix;
  vtk_every_ = s.vtk_every;
  bond_file_in_ = s.bond_file_in;
  bond_file_out_ = s.bond_file_out;
  core_.seed = s.seed;
  simd_ = s.simd;
  attach_store();
  store_->set_outputs(event_file_, vtk_prefix_, vtk_every_);
}

// pair_coeff I J keyword value ... (BondGran::parse_pair_coeff, bond_gran_deck.h)
void PairBondGran::coeff(int narg, char **arg)
{
  if (narg < 2) error->all(FLERR, "Pair bond/gran: pair_coeff needs I J and keywords");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  force->bounds(arg[0], atom->ntypes, ilo, ihi);
  force->bounds(arg[1], atom->ntypes, jlo, jhi);
  Coeff c;
  const std::string err = BondGran::parse_pair_coeff(narg, arg, c);
  if (!err.empty()) error->all(FLERR, err.c_str());
  int count = 0;
  for (int i = ilo; i <= ihi; ++i)
    for (int j = (jlo > i ? jlo : i); j <= jhi; ++j) {
      cf(i, j) = c;
      cf(j, i) = c;
      setflag[i][j] = 1;
      ++count;
    }
  if (count == 0) error->all(FLERR, "Pair bond/gran: pair_coeff types out of range");
}

// The store is created by pair_style (so thermo/dump can name it before the first
// run, and so a store read from a restart file gets its per-atom data back), and
// looked up again in init_style.
void PairBondGran::attach_store()
{
  int ifix = modify->find_fix(STORE_ID);
  if (ifix < 0) {
    char mb[32], mc[32];
    snprintf(mb, sizeof(mb), "%d", maxbond_);
    snprintf(mc, sizeof(mc), "%d", maxcontact_);
    char *args[5] = {const_cast<char *>(STORE_ID), const_cast<char *>("all"),
                     const_cast<char *>("bond/gran/store"), mb, mc};
    modify->add_fix(5, args);
    ifix = modify->find_fix(STORE_ID);
  }
  store_ = dynamic_cast<FixBondGranStore *>(modify->fix[ifix]);
  if (!store_) error->all(FLERR, "Pair bond/gran: fix ID bond_gran_store is taken by another fix");
  if (store_->owner != this) {
    if (store_->owner) store_->sync_rows();
    store_->owner = this;
    // (a fresh pair holds no state: core_.live() is false)
  }
}

void PairBondGran::init_style()
{
  if (force->newton_pair)
    error->all(FLERR, "Pair bond/gran requires 'newton off' (per-pair state is kept on both atoms)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair bond/gran requires atom_style granular (radius, rmass, omega, torque)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair bond/gran requires ghost velocities: use 'communicate single vel yes'");
  if (atom->map_style == 0) error->all(FLERR, "Pair bond/gran requires 'atom_modify map array' (or hash)");

#if BG_HAVE_SIMD
  __builtin_cpu_init();
  simd_on_ = simd_ && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  simd_on_ = false;
#endif
  if (comm->me == 0) {
    const char *path = simd_on_ ? "AVX2 + FMA code (simd auto)"
                                : (simd_ ? "baseline x86-64 code (this CPU or build has no AVX2 + FMA)"
                                         : "baseline x86-64 code (simd off)");
    if (screen) fprintf(screen, "Pair bond/gran: force loops run the %s\n", path);
    if (logfile) fprintf(logfile, "Pair bond/gran: force loops run the %s\n", path);
  }

  int irequest = neighbor->request(this);
  neighbor->requests[irequest]->half = 0;
  neighbor->requests[irequest]->gran = 1;

  attach_store();

  double mr = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) mr = std::max(mr, atom->radius[i]);
  MPI_Allreduce(&mr, &maxrad_, 1, MPI_DOUBLE, MPI_MAX, world);
  if (maxrad_ <= 0.0) error->all(FLERR, "Pair bond/gran: no particles with a radius > 0 (create atoms before the run)");
  if (core_.bond_tol * maxrad_ > neighbor->skin && comm->me == 0)
    error->warning(FLERR, "Pair bond/gran: bond_tol * max radius exceeds the neighbour skin; pairs with "
                          "such gaps are not in the list and will not be bonded");
}

void PairBondGran::init_list(int, NeighList *ptr) { list_ = ptr; }

// Ghost cutoff: the largest contact distance plus the largest bond gap allowed at
// creation; bonded partners are found by tag among owned and ghost atoms.
double PairBondGran::init_one(int i, int j)
{
  if (!setflag[i][j] && !setflag[j][i]) {
    char msg[128];
    snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff %d %d is missing", i, j);
    error->all(FLERR, msg);
  }
  if (!setflag[i][j]) cf(i, j) = cf(j, i);
  return 2.0 * maxrad_ * (1.0 + core_.bond_tol);
}

// atom->map without reading past its array for a tag above the largest one (a lost atom,
// a wrong bond file)
int PairBondGran::map_tag(double tag) const
{
  if (!(tag >= 1.0) || tag > atom->map_tag_max) return -1;
  return atom->map(static_cast<int>(tag));
}

void PairBondGran::compute(int eflag, int vflag)
{
  if (eflag || vflag)
    ev_setup(eflag, vflag);
  else
    evflag = vflag_fdotr = eflag_global = vflag_global = eflag_atom = vflag_atom = 0;

  view();
  const bigint step = update->ntimestep;
  if (!store_->bonds_created &&
      ((create_step_ == -1) || (create_step_ >= 0 && step >= create_step_))) {
    sync_to_store();
    if (bond_file_in_.empty())
      core_.create_bonds();
    else
      read_bond_file();
    store_->bonds_created = 1;
  }
  if (core_.live() && neighbor->lastcall != core_.built_lastcall())
    error->one(FLERR, "Pair bond/gran: neighbour list rebuilt without pre_exchange (internal error)");
  if (!core_.live()) core_.build_from_store(neighbor->lastcall);

  // Incremental springs advance only in real steps: the force evaluation of a
  // run's setup (and of each run after read_restart) must not add a v*dt again.
  const double dt = update->setupflag ? 0.0 : update->dt;
  core_.compute(dt, simd_on_);
}

// Rows current again (called by the store before atoms migrate, before restart packing and
// after each run): the state of bonds and springs back into the store rows.
void PairBondGran::sync_to_store()
{
  if (!core_.live()) return;
  view();
  core_.sync_to_store();
}

// The core's view of this rank's arrays, neighbour list and store rows.
void PairBondGran::view()
{
  BondGran::PairArrays &A = core_.A;
  A.nlocal = atom->nlocal;
  A.me = comm->me;
  A.x = atom->x;
  A.v = atom->v;
  A.omega = atom->omega;
  A.f = atom->f;
  A.torque = atom->torque;
  A.radius = atom->radius;
  A.rmass = atom->rmass;
  A.tag = atom->tag;
  A.type = atom->type;
  A.periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  A.ghost_cutoff_cmd = "communicate single cutoff";
  A.inum = list_->inum;
  A.ilist = list_->ilist;
  A.numneigh = list_->numneigh;
  A.firstneigh = list_->firstneigh;
  A.neighmask = NEIGHMASK;
  A.data = store_->data;
  A.peratom = store_->peratom;
  A.maxbond = store_->maxbond;
  A.maxcontact = store_->maxcontact;
  A.events = store_->want_events() ? &store_->events : nullptr;
  A.step = static_cast<long long>(update->ntimestep);
  A.time = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  A.want_energy = eflag_global || eflag_atom;
  A.evflag = evflag != 0;
  core_.host_ = this;
}

int PairBondGran::closest_image(int i, int j) { return domain->closest_image(i, j); }

void PairBondGran::fail_one(const char *msg) { error->one(FLERR, msg); }

void PairBondGran::tally(int i, int j, double energy, double fx, double fy, double fz, double dx, double dy, double dz)
{
  ev_tally_xyz(i, j, atom->nlocal, 0, energy, 0.0, fx, fy, fz, dx, dy, dz);
}


// bond_create file F: bonds from a text file instead of the gap criterion. Lines
// "tag_a tag_b [L0 [Fs_x Fs_y Fs_z Mt Mb_x Mb_y Mb_z n_x n_y n_z]]" (the format bond_write
// writes; '#' starts a comment); without L0 the current centre distance is the bond's rest
// length, without the state it starts unloaded. Rank 0 reads, every rank takes the bonds of
// its owned atoms; each bond must find both of its atoms.
void PairBondGran::read_bond_file()
{
  const int NCOL = BondGran::BOND_FILE_NCOL;
  std::vector<double> rows;  // NCOL per bond; L0 (slot 2) < 0 marks "missing"
  char msg[1200];
  int nbad = 0;
  if (comm->me == 0) {
    const std::string err = BondGran::read_bond_rows(bond_file_in_, rows);
    if (!err.empty()) {
      snprintf(msg, sizeof(msg), "%s", err.c_str());
      nbad = 1;
    }
  }
  MPI_Bcast(&nbad, 1, MPI_INT, 0, world);
  if (nbad) error->all(FLERR, comm->me == 0 ? msg : "Pair bond/gran: bad bond file");
  long long nrow = static_cast<long long>(rows.size() / NCOL);
  MPI_Bcast(&nrow, 1, MPI_LONG_LONG, 0, world);
  rows.resize(nrow * NCOL);
  MPI_Bcast(rows.data(), static_cast<int>(rows.size()), MPI_DOUBLE, 0, world);

  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  // first every bond must find its two atoms (owned somewhere)
  std::vector<int> found(nrow, 0), all(nrow, 0);
  for (long long q = 0; q < nrow; ++q)
    for (int e = 0; e < 2; ++e) {
      const int me = map_tag(rows[q * NCOL + e]);
      if (me >= 0 && me < nlocal) found[q] += 1;
    }
  MPI_Allreduce(found.data(), all.data(), static_cast<int>(nrow), MPI_INT, MPI_SUM, world);
  for (long long q = 0; q < nrow; ++q)
    if (all[q] != 2) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: bond file %s: bond %.0f-%.0f names an atom that does not exist",
               bond_file_in_.c_str(), rows[q * NCOL], rows[q * NCOL + 1]);
      error->all(FLERR, msg);
    }
  for (long long q = 0; q < nrow; ++q) {
    const double *row = &rows[q * NCOL];
    const int ends[2] = {map_tag(row[0]), map_tag(row[1])};
    for (int e = 0; e < 2; ++e) {
      const int me = ends[e];
      if (me < 0 || me >= nlocal) continue;
      const double other = row[1 - e];
      const int nb = static_cast<int>(store_->data[me][H_NB]);
      if (nb >= store_->maxbond) {
        snprintf(msg, sizeof(msg), "Pair bond/gran: atom %.0f would get more than maxbond = %d bonds from the bond "
                 "file; raise maxbond", row[e], store_->maxbond);
        fprintf(stderr, "ERROR on proc %d: %s\n", comm->me, msg);
        error->one(FLERR, msg);
      }
      double *b = store_->bond(me, nb);
      BondGran::bond_slot_from_row(row, other, b);
      if (row[2] < 0.0) {
        // rest length = the current distance to the partner (owned or ghost, closest image)
        const int jm = ends[1 - e];
        if (jm < 0) {
          snprintf(msg, sizeof(msg), "Pair bond/gran: bond file: partner %.0f of atom %.0f is not on this rank nor a "
                   "ghost; raise the ghost cutoff ('communicate single cutoff ...')", other, row[e]);
          fprintf(stderr, "ERROR on proc %d: %s\n", comm->me, msg);  // error->one does not flush the screen file
          error->one(FLERR, msg);
        }
        const int j = periodic ? domain->closest_image(me, jm) : jm;
        double d2 = 0.0;
        for (int c = 0; c < 3; ++c) d2 += (x[j][c] - x[me][c]) * (x[j][c] - x[me][c]);
        b[B_L0] = std::sqrt(d2);
      }
      store_->data[me][H_NB] = nb + 1;
      store_->peratom[me][0] = nb + 1;
    }
  }
  store_->bonds_created = 1;
}

// bond_write F: every intact bond once (from the row of its lower tag), gathered to rank 0,
// sorted by (tag_a, tag_b), written with 17 digits so that bond_create file F reads back
// the same rest lengths and state. Rows are current here (the store calls it after sync).
void PairBondGran::write_bond_file()
{
  if (bond_file_out_.empty()) return;
  const int NCOL = BondGran::BOND_FILE_NCOL;
  int *tag = atom->tag;
  const int nlocal = atom->nlocal;
  std::vector<double> mine;
  for (int i = 0; i < nlocal; ++i) {
    const int nb = static_cast<int>(store_->data[i][H_NB]);
    for (int k = 0; k < nb; ++k) {
      const double *b = store_->bond(i, k);
      if (b[B_TAG] < tag[i]) continue;  // written from the lower tag
      double row[NCOL];
      BondGran::bond_file_row(static_cast<double>(tag[i]), b, row);
      mine.insert(mine.end(), row, row + NCOL);
    }
  }
  int nme = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Gather(&nme, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int nall = 0;
  if (comm->me == 0)
    for (int p = 0; p < comm->nprocs; ++p) {
      displs[p] = nall;
      nall += counts[p];
    }
  std::vector<double> all(comm->me == 0 ? std::max(nall, 1) : 1);
  MPI_Gatherv(mine.empty() ? NULL : mine.data(), nme, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
              MPI_DOUBLE, 0, world);
  if (comm->me != 0) return;
  all.resize(nall);
  if (!BondGran::write_bond_rows(bond_file_out_, static_cast<long long>(update->ntimestep), all)) {
    char msg[1200];
    snprintf(msg, sizeof(msg), "Pair bond/gran: cannot open bond_write file %s", bond_file_out_.c_str());
    error->one(FLERR, msg);
  }
}

