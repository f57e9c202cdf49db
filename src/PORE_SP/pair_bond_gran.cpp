/* PORE_SP package for LIGGGHTS: pair_style bond/gran (adapter).
   See pair_bond_gran.h for where the state lives and doc/pair_bond_gran.md. */

#include "pair_bond_gran.h"
#include "sp_ieee.h"
#include "sp_args.h"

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
const double PI = 3.14159265358979323846;
}  // namespace

/* ======================================================================
   PairBondGran
   ====================================================================== */

PairBondGran::PairBondGran(LAMMPS *lmp)
    : Pair(lmp), ntypes_(0), bond_tol_(0.01), create_step_(-1), maxbond_(16), maxcontact_(16), vtk_every_(0),
      seed_(0), simd_(1), simd_on_(false), maxrad_(0.0), list_(NULL), store_(NULL), live_(false), built_lastcall_(-1)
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
  ntypes_ = atom->ntypes;
  memory->create(setflag, ntypes_ + 1, ntypes_ + 1, "pair:setflag");
  memory->create(cutsq, ntypes_ + 1, ntypes_ + 1, "pair:cutsq");
  for (int i = 0; i <= ntypes_; ++i)
    for (int j = 0; j <= ntypes_; ++j) setflag[i][j] = 0;
  coeffs_.assign((ntypes_ + 1) * (ntypes_ + 1), Coeff());
}

double PairBondGran::number(const char *kw, const char *val)
{
  double v = 0.0;
  if (!PoreSP::parse_number(val, v)) {
    char msg[256];
    snprintf(msg, sizeof(msg), "Pair bond/gran: keyword '%s' needs a number, got '%s'", kw, val);
    error->all(FLERR, msg);
  }
  return v;
}

// pair_style bond/gran [bond_create first|none|N|file F] [bond_tol t] [maxbond n] [maxcontact n]
//                      [break_file f] [break_vtk prefix N|none] [bond_write f|none] [seed s]
//                      [simd auto|off]
void PairBondGran::settings(int narg, char **arg)
{
  char msg[600];
  bond_file_in_.clear();
  bond_file_out_.clear();
  event_file_.clear();
  vtk_prefix_.clear();
  vtk_every_ = 0;
  auto need_values = [&](int iarg, int n) {
    if (iarg + n >= narg) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: keyword '%s' needs %s", arg[iarg],
               n == 1 ? "a value" : "two values");
      error->all(FLERR, msg);
    }
  };
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const char *kw = arg[iarg];
    need_values(iarg, 1);
    const char *val = arg[iarg + 1];
    if (strcmp(kw, "bond_create") == 0) {
      if (strcmp(val, "first") == 0)
        create_step_ = -1;
      else if (strcmp(val, "none") == 0)
        create_step_ = -2;
      else if (strcmp(val, "file") == 0) {
        if (iarg + 2 >= narg) error->all(FLERR, "Pair bond/gran: bond_create file needs a file name");
        create_step_ = -1;
        bond_file_in_ = arg[iarg + 2];
        ++iarg;
      } else {
        double s = -1.0;
        if (!PoreSP::parse_number(val, s) || s < 0 || s != std::floor(s)) {
          snprintf(msg, sizeof(msg), "Pair bond/gran: bond_create must be first, none, file F or a step >= 0, got '%s'",
                   val);
          error->all(FLERR, msg);
        }
        create_step_ = static_cast<bigint>(s);
      }
    } else if (strcmp(kw, "bond_tol") == 0) {
      bond_tol_ = number(kw, val);
      if (bond_tol_ < 0.0) {
        snprintf(msg, sizeof(msg), "Pair bond/gran: bond_tol must be >= 0, got '%s'", val);
        error->all(FLERR, msg);
      }
    } else if (strcmp(kw, "maxbond") == 0 || strcmp(kw, "maxcontact") == 0) {
      const double v = number(kw, val);
      if (v < 1 || v != std::floor(v) || v > 1000) {
        snprintf(msg, sizeof(msg), "Pair bond/gran: %s must be an integer in [1,1000], got '%s'", kw, val);
        error->all(FLERR, msg);
      }
      (strcmp(kw, "maxbond") == 0 ? maxbond_ : maxcontact_) = static_cast<int>(v);
    } else if (strcmp(kw, "break_file") == 0) {
      event_file_ = val;
    } else if (strcmp(kw, "break_vtk") == 0) {
      if (strcmp(val, "none") == 0) continue;  // break_vtk none: no VTK files (the default)
      need_values(iarg, 2);
      vtk_prefix_ = val;
      const double v = number(kw, arg[iarg + 2]);
      if (v < 1 || v != std::floor(v)) {
        snprintf(msg, sizeof(msg), "Pair bond/gran: break_vtk interval must be an integer >= 1, got '%s'", arg[iarg + 2]);
        error->all(FLERR, msg);
      }
      vtk_every_ = static_cast<int>(v);
      ++iarg;
    } else if (strcmp(kw, "bond_write") == 0) {
      if (strcmp(val, "none") != 0) bond_file_out_ = val;
    } else if (strcmp(kw, "simd") == 0) {
      if (strcmp(val, "auto") == 0)
        simd_ = 1;
      else if (strcmp(val, "off") == 0)
        simd_ = 0;
      else {
        snprintf(msg, sizeof(msg), "Pair bond/gran: simd must be auto or off, got '%s'", val);
        error->all(FLERR, msg);
      }
    } else if (strcmp(kw, "seed") == 0) {
      const double v = number(kw, val);
      if (v < 0 || v != std::floor(v) || v > 9.0e15) {
        snprintf(msg, sizeof(msg), "Pair bond/gran: seed must be an integer >= 0, got '%s'", val);
        error->all(FLERR, msg);
      }
      seed_ = static_cast<long long>(v);
    } else {
      snprintf(msg, sizeof(msg), "Pair bond/gran: unknown keyword '%s'", kw);
      error->all(FLERR, msg);
    }
  }
  attach_store();
  store_->set_outputs(event_file_, vtk_prefix_, vtk_every_);
}

/* pair_coeff I J keyword value ...
   contact: model hertz|linear (hertz), E [Pa], nu, kn [N/m], kt [N/m] (linear), e, mu,
            mu_r (0: no rolling resistance; unbonded contacts)
   bond:    bond parallel|brittle|none (parallel), lambda (1), kn_b [Pa/m] | Eb [Pa],
            ks_b [Pa/m] | kratio, sigma_t [Pa], coh [Pa], phi [deg], damp_b (0),
            strength none|normal|weibull (none), sigma_t_sd [Pa], coh_sd [Pa] (normal),
            weibull_m (weibull) */
void PairBondGran::coeff(int narg, char **arg)
{
  if (narg < 2) error->all(FLERR, "Pair bond/gran: pair_coeff needs I J and keywords");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  force->bounds(arg[0], atom->ntypes, ilo, ihi);
  force->bounds(arg[1], atom->ntypes, jlo, jhi);
  char msg[300];

  const double UNSET = -1.0;
  int model = BondGran::HERTZ, bmode = BondGran::BOND_PARALLEL, dist = BondGran::DIST_NONE;
  double E = UNSET, nu = UNSET, kn = UNSET, kt = UNSET, e = UNSET, mu = UNSET, mu_r = 0.0;
  double lambda = 1.0, knb = UNSET, Eb = UNSET, ksb = UNSET, kratio = UNSET, st = UNSET, coh = UNSET,
         phi = UNSET, damp = 0.0, sd_t = UNSET, sd_c = UNSET, wm = UNSET;
  struct Num { const char *kw; double *dst; double lo; bool open_lo; };
  const Num nums[] = {{"E", &E, 0, true},        {"nu", &nu, -1, true},       {"kn", &kn, 0, true},
                      {"kt", &kt, 0, false},     {"e", &e, 0, true},          {"mu", &mu, 0, false},
                      {"lambda", &lambda, 0, true}, {"kn_b", &knb, 0, true},  {"Eb", &Eb, 0, true},
                      {"ks_b", &ksb, 0, true},   {"kratio", &kratio, 0, true}, {"sigma_t", &st, 0, true},
                      {"coh", &coh, 0, true},    {"phi", &phi, 0, false},     {"damp_b", &damp, 0, false},
                      {"mu_r", &mu_r, 0, false}, {"sigma_t_sd", &sd_t, 0, false}, {"coh_sd", &sd_c, 0, false},
                      {"weibull_m", &wm, 0, true}};
  for (int iarg = 2; iarg < narg; iarg += 2) {
    const char *kw = arg[iarg];
    if (iarg + 1 >= narg) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff keyword '%s' needs a value", kw);
      error->all(FLERR, msg);
    }
    const char *val = arg[iarg + 1];
    if (strcmp(kw, "model") == 0) {
      if (strcmp(val, "hertz") == 0) model = BondGran::HERTZ;
      else if (strcmp(val, "linear") == 0) model = BondGran::LINEAR;
      else {
        snprintf(msg, sizeof(msg), "Pair bond/gran: model must be hertz or linear, got '%s'", val);
        error->all(FLERR, msg);
      }
      continue;
    }
    if (strcmp(kw, "strength") == 0) {
      if (strcmp(val, "none") == 0) dist = BondGran::DIST_NONE;
      else if (strcmp(val, "normal") == 0) dist = BondGran::DIST_NORMAL;
      else if (strcmp(val, "weibull") == 0) dist = BondGran::DIST_WEIBULL;
      else {
        snprintf(msg, sizeof(msg), "Pair bond/gran: strength must be none, normal or weibull, got '%s'", val);
        error->all(FLERR, msg);
      }
      continue;
    }
    if (strcmp(kw, "bond") == 0) {
      if (strcmp(val, "parallel") == 0) bmode = BondGran::BOND_PARALLEL;
      else if (strcmp(val, "brittle") == 0) bmode = BondGran::BOND_BRITTLE;
      else if (strcmp(val, "none") == 0) bmode = BondGran::BOND_NONE;
      else {
        snprintf(msg, sizeof(msg), "Pair bond/gran: bond must be parallel, brittle or none, got '%s'", val);
        error->all(FLERR, msg);
      }
      continue;
    }
    bool found = false;
    for (const Num &nm : nums)
      if (strcmp(kw, nm.kw) == 0) {
        const double v = number(kw, val);
        if (v < nm.lo || (nm.open_lo && v == nm.lo)) {
          snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff %s must be %s %g, got '%s'", kw,
                   nm.open_lo ? ">" : ">=", nm.lo, val);
          error->all(FLERR, msg);
        }
        *nm.dst = v;
        found = true;
      }
    if (!found) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: unknown pair_coeff keyword '%s'", kw);
      error->all(FLERR, msg);
    }
  }
  auto need = [&](double v, const char *kw, const char *why) {
    if (v == UNSET) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff %s %s needs '%s'", arg[0], arg[1], kw);
      (void)why;
      error->all(FLERR, msg);
    }
  };
  Coeff c;
  c.E = E;
  c.nu = nu;
  c.e = e;
  need(e, "e", "restitution");
  need(mu, "mu", "friction");
  if (e > 1.0) {
    snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff e must be in (0,1], got %g", e);
    error->all(FLERR, msg);
  }
  c.contact.model = model;
  c.contact.beta = BondGran::beta_from_restitution(e);
  c.contact.mu = mu;
  c.contact.mu_r = mu_r;
  c.contact.Ystar = c.contact.Gstar = c.contact.kn = c.contact.kt = 0.0;
  if (model == BondGran::HERTZ) {
    need(E, "E", "");
    need(nu, "nu", "");
    if (nu >= 0.5) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff nu must be < 0.5, got %g", nu);
      error->all(FLERR, msg);
    }
    c.contact.Ystar = BondGran::ystar(E, nu);
    c.contact.Gstar = BondGran::gstar(E, nu);
  } else {
    need(kn, "kn", "");
    need(kt, "kt", "");
    c.contact.kn = kn;
    c.contact.kt = kt;
  }
  BondGran::contact_prepare(c.contact);
  c.bond.mode = bmode;
  c.bond.lambda = lambda;
  c.bond.kn = knb > 0 ? knb : -1.0;
  c.bond.Eb = Eb > 0 ? Eb : 0.0;
  c.bond.ks = ksb > 0 ? ksb : -1.0;
  c.bond.kratio = kratio > 0 ? kratio : 0.0;
  c.bond.damp = damp;
  c.bond.sigma_t = c.bond.coh = c.bond.tanphi = 0.0;
  if (bmode != BondGran::BOND_NONE) {
    if (knb == UNSET && Eb == UNSET)
      error->all(FLERR, "Pair bond/gran: a bonded pair_coeff needs 'kn_b' or 'Eb'");
    if (knb != UNSET && Eb != UNSET)
      error->all(FLERR, "Pair bond/gran: give either 'kn_b' or 'Eb', not both");
    if (ksb == UNSET && kratio == UNSET)
      error->all(FLERR, "Pair bond/gran: a bonded pair_coeff needs 'ks_b' or 'kratio'");
    if (ksb != UNSET && kratio != UNSET)
      error->all(FLERR, "Pair bond/gran: give either 'ks_b' or 'kratio', not both");
    need(st, "sigma_t", "");
    need(coh, "coh", "");
    need(phi, "phi", "");
    if (phi >= 90.0) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff phi must be in [0,90) degrees, got %g", phi);
      error->all(FLERR, msg);
    }
    c.bond.sigma_t = st;
    c.bond.coh = coh;
    c.bond.tanphi = std::tan(phi * PI / 180.0);
  }
  // strength scatter: each keyword only with its distribution
  if ((sd_t != UNSET || sd_c != UNSET) && dist != BondGran::DIST_NORMAL)
    error->all(FLERR, "Pair bond/gran: pair_coeff 'sigma_t_sd' and 'coh_sd' need 'strength normal'");
  if (wm != UNSET && dist != BondGran::DIST_WEIBULL)
    error->all(FLERR, "Pair bond/gran: pair_coeff 'weibull_m' needs 'strength weibull'");
  if (dist == BondGran::DIST_NORMAL && sd_t == UNSET && sd_c == UNSET)
    error->all(FLERR, "Pair bond/gran: pair_coeff strength normal needs 'sigma_t_sd' and/or 'coh_sd'");
  if (dist == BondGran::DIST_WEIBULL && wm == UNSET)
    error->all(FLERR, "Pair bond/gran: pair_coeff strength weibull needs 'weibull_m'");
  c.bond.dist = (bmode == BondGran::BOND_NONE) ? BondGran::DIST_NONE : dist;
  c.bond.sd_t = sd_t == UNSET ? 0.0 : sd_t;
  c.bond.sd_c = sd_c == UNSET ? 0.0 : sd_c;
  c.bond.weibull_m = wm == UNSET ? 0.0 : wm;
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
    live_ = false;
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
  if (bond_tol_ * maxrad_ > neighbor->skin && comm->me == 0)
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
  return 2.0 * maxrad_ * (1.0 + bond_tol_);
}

// atom->map without reading past its array for a tag above the largest one (a lost atom,
// a wrong bond file)
int PairBondGran::map_tag(double tag) const
{
  if (!(tag >= 1.0) || tag > atom->map_tag_max) return -1;
  return atom->map(static_cast<int>(tag));
}

int PairBondGran::find_bond(int i, double tag)
{
  const int nb = static_cast<int>(store_->data[i][H_NB]);
  for (int k = 0; k < nb; ++k)
    if (store_->bond(i, k)[B_TAG] == tag) return k;
  return -1;
}

int PairBondGran::find_contact(int i, double tag)
{
  const int nc = static_cast<int>(store_->data[i][H_NC]);
  for (int k = 0; k < nc; ++k)
    if (store_->contact(i, k)[C_TAG] == tag) return k;
  return -1;
}

double *PairBondGran::add_contact(int i, double tag)
{
  const int nc = static_cast<int>(store_->data[i][H_NC]);
  if (nc >= store_->maxcontact) {
    char msg[200];
    snprintf(msg, sizeof(msg), "Pair bond/gran: atom %d has more than maxcontact = %d contacts; raise maxcontact",
             static_cast<int>(atom->tag[i]), store_->maxcontact);
    error->one(FLERR, msg);
  }
  double *c = store_->contact(i, nc);
  for (int s = 0; s < C_SIZE; ++s) c[s] = 0.0;
  c[C_TAG] = tag;
  store_->data[i][H_NC] = nc + 1;
  return c;
}

// The slots after k move down one (not the last into k): the rows keep the order of
// bonds_, so a rebuild from the rows (after write_restart, at a run's end) computes the
// bonds in the same order as before and the run continues with the same round-off.
void PairBondGran::remove_bond(int i, int k)
{
  const int nb = static_cast<int>(store_->data[i][H_NB]);
  if (k != nb - 1) memmove(store_->bond(i, k), store_->bond(i, k + 1), sizeof(double) * B_SIZE * (nb - 1 - k));
  store_->data[i][H_NB] = nb - 1;
}

void PairBondGran::remove_contact(int i, int k)
{
  const int nc = static_cast<int>(store_->data[i][H_NC]);
  if (k != nc - 1) memcpy(store_->contact(i, k), store_->contact(i, nc - 1), sizeof(double) * C_SIZE);
  store_->data[i][H_NC] = nc - 1;
}

// Runs once (first compute of the first run, or at the requested step): bond every
// listed pair whose gap is below bond_tol * min(ri, rj) and whose types are bonded.
// A pair with a ghost partner is bonded on each rank from that rank's owned atom.
void PairBondGran::create_bonds()
{
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  int *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int inum = list_->inum;
  int *ilist = list_->ilist, *numneigh = list_->numneigh, **firstneigh = list_->firstneigh;
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    for (int jj = 0; jj < numneigh[i]; ++jj) {
      const int j = firstneigh[i][jj] & NEIGHMASK;
      if (cf(type[i], type[j]).bond.mode == BondGran::BOND_NONE) continue;
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double gap = d - radius[i] - radius[j];
      if (gap >= bond_tol_ * std::min(radius[i], radius[j])) continue;
      const int ends[2] = {i, j};
      for (int e = 0; e < 2; ++e) {
        const int me = ends[e], other = ends[1 - e];
        if (me >= nlocal) continue;
        if (find_bond(me, tag[other]) >= 0) continue;
        const int nb = static_cast<int>(store_->data[me][H_NB]);
        if (nb >= store_->maxbond) {
          char msg[200];
          snprintf(msg, sizeof(msg), "Pair bond/gran: atom %d would get more than maxbond = %d bonds; raise maxbond",
                   tag[me], store_->maxbond);
          error->one(FLERR, msg);
        }
        double *b = store_->bond(me, nb);
        for (int s = 0; s < B_SIZE; ++s) b[s] = 0.0;
        b[B_TAG] = tag[other];
        b[B_L0] = d;
        // unit normal from the lower tag to the higher (x[j] - x[i] is the pair's image)
        const double sg = (tag[i] < tag[j] ? 1.0 : -1.0) / d;
        b[B_N] = sg * dx;
        b[B_N + 1] = sg * dy;
        b[B_N + 2] = sg * dz;
        store_->data[me][H_NB] = nb + 1;
        store_->peratom[me][0] = nb + 1;
      }
    }
  }
  store_->bonds_created = 1;
}

// Force F (on b, -F on a) and torques of one pair, tag-ordered a < b, added to the owned
// ones of the two atoms; the virial/energy tally is for the list's i, j (dx = x_i - x_j).
BG_INLINE void PairBondGran::apply_pair(int a, int b, int i, int j, const double F[3], const double Ta[3],
                              const double Tb[3], double energy, double dx, double dy, double dz)
{
  const int nlocal = atom->nlocal;
  double **f = atom->f, **torque = atom->torque;
  if (a < nlocal)
    for (int c = 0; c < 3; ++c) {
      f[a][c] -= F[c];
      torque[a][c] += Ta[c];
    }
  if (b < nlocal)
    for (int c = 0; c < 3; ++c) {
      f[b][c] += F[c];
      torque[b][c] += Tb[c];
    }
  if (evflag) {
    const double sgn = (i == b) ? 1.0 : -1.0;  // force on i
    ev_tally_xyz(i, j, nlocal, 0, energy, 0.0, sgn * F[0], sgn * F[1], sgn * F[2], dx, dy, dz);
  }
}

// Neighbour-list entry of the pair (i, j), or -1. Entries live under their owned atom.
int PairBondGran::find_entry(int i, int j) const
{
  const int nlocal = atom->nlocal;
  const int ends[2][2] = {{i, j}, {j, i}};
  for (int e = 0; e < 2; ++e) {
    const int p = ends[e][0], q = ends[e][1];
    if (p >= nlocal || hoff_[p] < 0) continue;
    const int *jl = list_->firstneigh[p];
    for (int jj = 0; jj < list_->numneigh[p]; ++jj)
      if ((jl[jj] & NEIGHMASK) == q) return hoff_[p] + jj;
  }
  return -1;
}

// Per-rank state from the store rows: contact springs onto the neighbour list entries,
// bonds into bonds_ (each once per rank, partner indices resolved once).
void PairBondGran::build_from_store()
{
  int *tag = atom->tag, *type = atom->type;
  double *radius = atom->radius, *rmass = atom->rmass;
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  const int inum = list_->inum;
  int *ilist = list_->ilist, *numneigh = list_->numneigh, **firstneigh = list_->firstneigh;

  hoff_.assign(nlocal, -1);
  int total = 0;
  for (int ii = 0; ii < inum; ++ii) {
    hoff_[ilist[ii]] = total;
    total += numneigh[ilist[ii]];
  }
  hshear_.assign(3 * static_cast<size_t>(total), 0.0);
  hflag_.assign(total, 0);
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    if (store_->data[i][H_NC] == 0.0) continue;
    for (int jj = 0; jj < numneigh[i]; ++jj) {
      const int j = firstneigh[i][jj] & NEIGHMASK;
      const int kc = find_contact(i, tag[j]);
      if (kc < 0) continue;
      const int e = hoff_[i] + jj;
      for (int c = 0; c < 3; ++c) hshear_[3 * e + c] = store_->contact(i, kc)[C_SHEAR + c];
      hflag_[e] = HF_CONTACT;
    }
  }

  bonds_.clear();
  // capacity once (an upper bound: bonds between owned atoms are in two rows): growing by
  // doubling copied the 224-byte records of ~10^5 bonds several times at each rebuild
  size_t nrows = 0;
  for (int i = 0; i < nlocal; ++i) nrows += static_cast<size_t>(store_->data[i][H_NB]);
  bonds_.reserve(nrows);
  for (int i = 0; i < nlocal; ++i) {
    const int nb = static_cast<int>(store_->data[i][H_NB]);
    store_->peratom[i][0] = nb;
    store_->peratom[i][1] = store_->data[i][H_BROKEN_T];
    store_->peratom[i][2] = store_->data[i][H_BROKEN_S];
    for (int kk = 0; kk < nb; ++kk) {
      const double *bi = store_->bond(i, kk);
      const int jtag = static_cast<int>(bi[B_TAG]);
      const int jm = map_tag(bi[B_TAG]);
      if (jm < 0) {
        char msg[400];
        snprintf(msg, sizeof(msg), "Pair bond/gran: bond partner %d of atom %d is not on this rank nor a ghost; "
                 "raise the ghost cutoff ('communicate single cutoff ...'), or the partner was lost "
                 "through a fixed boundary (use boundary m)", jtag, tag[i]);
        // error->one aborts without flushing the screen file: say it on stderr as well
        fprintf(stderr, "ERROR on proc %d: %s\n", comm->me, msg);
        error->one(FLERR, msg);
      }
      // closest image only matters with periodic axes (it walks the sametag chain)
      const int j = periodic ? domain->closest_image(i, jm) : jm;
      // an owned pair is kept once, from its lower tag
      if (j < nlocal && tag[i] > tag[j]) continue;
      if (j < nlocal && find_bond(j, tag[i]) < 0)
        error->one(FLERR, "Pair bond/gran: bond stored on one atom only (internal error)");
      BondRec r;
      r.a = (tag[i] < tag[j]) ? i : j;
      r.b = (r.a == i) ? j : i;
      r.h = find_entry(r.a, r.b);
      if (r.h >= 0) hflag_[r.h] |= HF_BONDED;
      r.ci = type[r.a] * (ntypes_ + 1) + type[r.b];
      r.s.L0 = bi[B_L0];
      for (int c = 0; c < 3; ++c) {
        r.s.Fs[c] = bi[B_FS + c];
        r.s.Mb[c] = bi[B_MB + c];
      }
      r.s.Mt = bi[B_MT];
      for (int c = 0; c < 3; ++c) r.s.n0[c] = bi[B_N + c];
      if (r.s.n0[0] == 0.0 && r.s.n0[1] == 0.0 && r.s.n0[2] == 0.0) {
        // a bond read without its frame (bond file of tags only): the current normal
        double dr[3], dd = 0.0;
        for (int c = 0; c < 3; ++c) {
          dr[c] = x[r.b][c] - x[r.a][c];
          dd += dr[c] * dr[c];
        }
        for (int c = 0; c < 3; ++c) r.s.n0[c] = dr[c] / std::sqrt(dd);
      }
      r.meff = rmass[r.a] * rmass[r.b] / (rmass[r.a] + rmass[r.b]);
      r.fa = radius[r.a] / (radius[r.a] + radius[r.b]);
      r.Reff = radius[r.a] * radius[r.b] / (radius[r.a] + radius[r.b]);
      const BondGran::BondParams &bp = coeffs_[r.ci].bond;
      BondGran::bond_prepare(bp, radius[r.a], radius[r.b], rmass[r.a], rmass[r.b], r.c);
      if (bp.dist != BondGran::DIST_NONE) {
        // the same numbers on every rank and after every rebuild: from the tags and the seed
        r.c.sigma_t = BondGran::draw_strength(bp.sigma_t, bp.dist, bp.sd_t, bp.weibull_m, tag[r.a], tag[r.b], seed_, 0);
        r.c.coh = BondGran::draw_strength(bp.coh, bp.dist, bp.sd_c, bp.weibull_m, tag[r.a], tag[r.b], seed_, 1);
      }
      bonds_.push_back(r);
    }
  }
  live_ = true;
  built_lastcall_ = neighbor->lastcall;
}

// Rows current again: bond state by tag into both owned rows, contact lists rewritten
// from the neighbour-list springs. The per-rank arrays are stale afterwards.
void PairBondGran::sync_to_store()
{
  if (!live_) return;
  live_ = false;
  int *tag = atom->tag;
  const int nlocal = atom->nlocal;
  for (size_t n = 0; n < bonds_.size(); ++n) {
    const BondRec &r = bonds_[n];
    const int ends[2] = {r.a, r.b};
    for (int e = 0; e < 2; ++e) {
      const int me = ends[e];
      if (me >= nlocal) continue;
      const int k = find_bond(me, tag[ends[1 - e]]);
      if (k < 0) error->one(FLERR, "Pair bond/gran: bond missing from the store (internal error)");
      double *b = store_->bond(me, k);
      for (int c = 0; c < 3; ++c) {
        b[B_FS + c] = r.s.Fs[c];
        b[B_MB + c] = r.s.Mb[c];
        b[B_N + c] = r.s.n0[c];
      }
      b[B_MT] = r.s.Mt;
    }
  }
  for (int i = 0; i < nlocal; ++i) store_->data[i][H_NC] = 0.0;
  const int inum = list_->inum;
  int *ilist = list_->ilist, *numneigh = list_->numneigh, **firstneigh = list_->firstneigh;
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    for (int jj = 0; jj < numneigh[i]; ++jj) {
      const int e = hoff_[i] + jj;
      if (!(hflag_[e] & HF_CONTACT)) continue;
      const int j = firstneigh[i][jj] & NEIGHMASK;
      const double *sh = &hshear_[3 * static_cast<size_t>(e)];
      double *ci = add_contact(i, tag[j]);
      for (int c = 0; c < 3; ++c) ci[C_SHEAR + c] = sh[c];
      if (j < nlocal) {
        double *cj = add_contact(j, tag[i]);
        for (int c = 0; c < 3; ++c) cj[C_SHEAR + c] = sh[c];
      }
    }
  }
  for (int i = 0; i < nlocal; ++i) store_->peratom[i][3] = store_->data[i][H_NC];
}

// Hertz/linear contact of the tag-ordered pair (a, b) whose spring is list entry h;
// k is the pair's kinematics, overlap > 0. Adds the force on b to F; returns F_n.
BG_INLINE double PairBondGran::contact_pair(int a, int b, int h, double Reff, double meff, double dt,
                                const BondGran::Kinematics &k, double F[3], double &energy,
                                const BondGran::PairRotation *R)
{
  double *radius = atom->radius;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double overlap = radius[a] + radius[b] - k.d;
  double *shear = &hshear_[3 * static_cast<size_t>(h)];
  if (!(hflag_[h] & HF_CONTACT)) {
    shear[0] = shear[1] = shear[2] = 0.0;
    hflag_[h] |= HF_CONTACT;
  }
  BondGran::ContactResult cr;
  BondGran::contact(k, overlap, Reff, meff, dt, cf(type[a], type[b]).contact, shear, cr, R);
  for (int c = 0; c < 3; ++c) F[c] += cr.F[c];
  energy += cr.energy;
  double **peratom = store_->peratom;
  if (a < nlocal) peratom[a][3] += 1.0;
  if (b < nlocal) peratom[b][3] += 1.0;
  return cr.fn;
}

void PairBondGran::compute(int eflag, int vflag)
{
  if (eflag || vflag)
    ev_setup(eflag, vflag);
  else
    evflag = vflag_fdotr = eflag_global = vflag_global = eflag_atom = vflag_atom = 0;

  const bigint step = update->ntimestep;
  if (!store_->bonds_created &&
      ((create_step_ == -1) || (create_step_ >= 0 && step >= create_step_))) {
    sync_to_store();
    if (bond_file_in_.empty())
      create_bonds();
    else
      read_bond_file();
  }
  if (live_ && neighbor->lastcall != built_lastcall_)
    error->one(FLERR, "Pair bond/gran: neighbour list rebuilt without pre_exchange (internal error)");
  if (!live_) build_from_store();

  // Incremental springs advance only in real steps: the force evaluation of a
  // run's setup (and of each run after read_restart) must not add a v*dt again.
  const double dt = update->setupflag ? 0.0 : update->dt;
#if BG_HAVE_SIMD
  if (simd_on_)
    force_loops_avx2(dt);
  else
#endif
    force_loops(dt);
  if (!broken_.empty()) remove_broken();
}

#if BG_HAVE_SIMD
// force_loops compiled a second time for AVX2 + FMA (everything it calls inlined into it):
// the bond and contact arithmetic then takes fused multiply-adds and 4-wide registers.
// Chosen at run time where the CPU has both (simd auto); results differ from the baseline
// code in the last bits only, and runs on one machine take the same path on any rank count.
__attribute__((target("avx2,fma"), flatten)) void PairBondGran::force_loops_avx2(double dt) { force_loops(dt); }
#endif

// The two force loops of compute(): contacts of unbonded listed pairs, then the bonds with
// the contacts of touching bonded pairs.
BG_INLINE void PairBondGran::force_loops(double dt)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double *radius = atom->radius, *rmass = atom->rmass;
  int *tag = atom->tag, *type = atom->type;
  double **peratom = store_->peratom;
  const int nlocal = atom->nlocal;
  const bool want_energy = eflag_global || eflag_atom;
  const double zero3[3] = {0.0, 0.0, 0.0};
  BondGran::Kinematics k;
  double Ta[3], Tb[3];

  for (int i = 0; i < nlocal; ++i) peratom[i][3] = 0.0;

  // ---------------- contacts of unbonded listed pairs (bonded ones: in the bond loop)
  const int inum = list_->inum;
  int *ilist = list_->ilist, *numneigh = list_->numneigh, **firstneigh = list_->firstneigh;
  for (int ii = 0; ii < inum; ++ii) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // data() + offset: an atom without neighbours may sit at the end (hoff_[i] == size)
    unsigned char *fl = hflag_.data() + hoff_[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2], ri = radius[i];
    for (int jj = 0; jj < jnum; ++jj) {
      if (fl[jj] & HF_BONDED) continue;
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = ri + radius[j];
      if (rsq >= radsum * radsum) {  // not touching: the tangential spring is forgotten
        if (fl[jj]) fl[jj] = 0;
        continue;
      }
      const int a = (tag[i] < tag[j]) ? i : j, b = (a == i) ? j : i;
      BondGran::kinematics(x[a], x[b], v[a], v[b], omega[a], omega[b], radius[a], radius[b], k);
      double F[3] = {0.0, 0.0, 0.0}, energy = 0.0;
      const double Reff = radius[a] * radius[b] / radsum;
      const double meff = rmass[a] * rmass[b] / (rmass[a] + rmass[b]);
      const double fn = contact_pair(a, b, hoff_[i] + jj, Reff, meff, dt, k, F, energy);
      const BondGran::ContactParams &cp = cf(type[a], type[b]).contact;
      double Mr[3] = {0.0, 0.0, 0.0};
      if (cp.mu_r > 0.0) BondGran::rolling_torque(k, cp.mu_r, Reff, fn, Mr);
      BondGran::torques(k, F, Mr, Ta, Tb);
      apply_pair(a, b, i, j, F, Ta, Tb, energy, dx, dy, dz);
    }
  }

  // ---------------- bonds (with the contact of a touching bonded pair)
  broken_.clear();
  const int nbonds = static_cast<int>(bonds_.size());
  for (int n = 0; n < nbonds; ++n) {
    BondRec &r = bonds_[n];
    const int a = r.a, b = r.b;
    BondGran::kinematics_f(x[a], x[b], v[a], v[b], omega[a], omega[b], r.fa, k);
    double F[3] = {0.0, 0.0, 0.0}, energy = 0.0;
    // one rotation of the pair's frame for the bond state and the contact spring beside it
    BondGran::PairRotation R;
    BondGran::bond_rotation(k, dt, r.s, R);
    if (r.h >= 0) {
      if (k.d < radius[a] + radius[b])
        contact_pair(a, b, r.h, r.Reff, r.meff, dt, k, F, energy, &R);
      else if (hflag_[r.h] & HF_CONTACT)
        hflag_[r.h] &= ~HF_CONTACT;
    }
    const Coeff &co = coeffs_[r.ci];
    BondGran::BondResult br;
    BondGran::bond_step(k, R, r.c, co.bond, dt, r.s, br, want_energy, false);
    const double *M = zero3;
    if (br.B >= 1.0) {
      // broken: no bond force from this step on; the pair carries on as a contact
      broken_.push_back(std::make_pair(n, br.mode));
      if (a < nlocal && store_->want_events()) record_break(r, k, br);  // once, by the lower tag's owner
    } else {
      for (int c = 0; c < 3; ++c) F[c] += br.F[c];
      M = br.M;
      energy += br.energy;
    }
    BondGran::torques(k, F, M, Ta, Tb);
    apply_pair(a, b, a, b, F, Ta, Tb, energy, x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]);
  }
  for (int i = 0; i < nlocal; ++i)
    if (peratom[i][3] > store_->maxcontact) {
      char msg[200];
      snprintf(msg, sizeof(msg), "Pair bond/gran: atom %d has more than maxcontact = %d contacts; raise maxcontact",
               tag[i], store_->maxcontact);
      error->one(FLERR, msg);
    }
}

// One crack record (bond_gran_cracks.h) for the store's CSV and VTK files.
void PairBondGran::record_break(const BondRec &r, const BondGran::Kinematics &k, const BondGran::BondResult &br)
{
  using namespace BondGran;
  double **x = atom->x;
  double *radius = atom->radius;
  const int a = r.a;
  const bigint step = update->ntimestep;
  double ev[CR_SIZE];
  ev[CR_STEP] = static_cast<double>(step);
  ev[CR_TIME] = update->atime + (step - update->atimestep) * update->dt;
  for (int c = 0; c < 3; ++c) {
    ev[CR_X + c] = x[a][c] + k.la * k.n[c];
    ev[CR_NX + c] = k.n[c];
  }
  ev[CR_MODE] = static_cast<double>(br.mode);
  ev[CR_TAGA] = static_cast<double>(atom->tag[a]);
  ev[CR_TAGB] = static_cast<double>(atom->tag[r.b]);
  ev[CR_B] = br.B;
  const double rmin = std::min(radius[a], radius[r.b]);
  ev[CR_RADIUS] = coeffs_[r.ci].bond.lambda * rmin;
  ev[CR_AREA] = 1.0 / r.c.invA;
  ev[CR_SIGMA] = br.sigma;
  ev[CR_TAU] = br.tau;
  ev[CR_SIGMA_T] = r.c.sigma_t;
  ev[CR_COH] = r.c.coh;
  ev[CR_ENERGY] = bond_energy(r.c, r.s, k.d);
  store_->events.insert(store_->events.end(), ev, ev + CR_SIZE);
}

// bond_create file F: bonds from a text file instead of the gap criterion. Lines
// "tag_a tag_b [L0 [Fs_x Fs_y Fs_z Mt Mb_x Mb_y Mb_z n_x n_y n_z]]" (the format bond_write
// writes; '#' starts a comment); without L0 the current centre distance is the bond's rest
// length, without the state it starts unloaded. Rank 0 reads, every rank takes the bonds of
// its owned atoms; each bond must find both of its atoms.
void PairBondGran::read_bond_file()
{
  const int NCOL = 13;
  std::vector<double> rows;  // NCOL per bond; the number of columns read in slot 2 < 0 marks "missing"
  char msg[1200];
  int nbad = 0;
  if (comm->me == 0) {
    FILE *fp = fopen(bond_file_in_.c_str(), "r");
    if (!fp) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: cannot open bond file %s (bond_create file)", bond_file_in_.c_str());
      nbad = 1;
    }
    char buf[4096];
    int lineno = 0;
    while (fp && fgets(buf, sizeof(buf), fp)) {
      ++lineno;
      char *hash = strchr(buf, '#');
      if (hash) *hash = '\0';
      double v[NCOL + 1];
      int n = 0;
      char *p = buf, *end = NULL;
      while (n <= NCOL) {
        v[n] = strtod(p, &end);
        if (end == p) break;
        ++n;
        p = end;
      }
      while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
      if (n == 0 && *p == '\0') continue;  // blank or comment
      const bool tags_ok = n >= 2 && v[0] >= 1 && v[1] >= 1 && v[0] == std::floor(v[0]) && v[1] == std::floor(v[1]) &&
                           v[0] != v[1];
      if (*p != '\0' || !(n == 2 || n == 3 || n == NCOL) || !tags_ok) {
        snprintf(msg, sizeof(msg), "Pair bond/gran: bond file %s line %d: expected 'tag_a tag_b', 'tag_a tag_b L0' "
                 "or the %d columns bond_write writes (two different positive tags)", bond_file_in_.c_str(), lineno, NCOL);
        nbad = 1;
        break;
      }
      double row[NCOL];
      for (int c = 0; c < NCOL; ++c) row[c] = 0.0;
      row[0] = std::min(v[0], v[1]);
      row[1] = std::max(v[0], v[1]);
      row[2] = (n >= 3) ? v[2] : -1.0;  // -1: rest length from the current distance
      if (n == NCOL) {
        // a file line is in the a < b frame already (written so); swapped tags would flip it
        if (v[0] > v[1]) {
          snprintf(msg, sizeof(msg), "Pair bond/gran: bond file %s line %d: with the bond state, tag_a < tag_b",
                   bond_file_in_.c_str(), lineno);
          nbad = 1;
          break;
        }
        for (int c = 3; c < NCOL; ++c) row[c] = v[c];
      }
      rows.insert(rows.end(), row, row + NCOL);
    }
    if (fp) fclose(fp);
    // a bond listed twice (in either order)
    std::vector<std::pair<double, double> > pairs;
    for (size_t q = 0; q < rows.size(); q += NCOL) pairs.push_back(std::make_pair(rows[q], rows[q + 1]));
    std::sort(pairs.begin(), pairs.end());
    for (size_t q = 1; q < pairs.size() && !nbad; ++q)
      if (pairs[q] == pairs[q - 1]) {
        snprintf(msg, sizeof(msg), "Pair bond/gran: bond file %s lists the bond %.0f-%.0f twice", bond_file_in_.c_str(),
                 pairs[q].first, pairs[q].second);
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
      for (int c = 0; c < B_SIZE; ++c) b[c] = 0.0;
      b[B_TAG] = other;
      b[B_L0] = row[2];
      for (int c = 0; c < 3; ++c) {
        b[B_FS + c] = row[3 + c];
        b[B_MB + c] = row[7 + c];
        b[B_N + c] = row[10 + c];
      }
      b[B_MT] = row[6];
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
  const int NCOL = 13;
  int *tag = atom->tag;
  const int nlocal = atom->nlocal;
  std::vector<double> mine;
  for (int i = 0; i < nlocal; ++i) {
    const int nb = static_cast<int>(store_->data[i][H_NB]);
    for (int k = 0; k < nb; ++k) {
      const double *b = store_->bond(i, k);
      if (b[B_TAG] < tag[i]) continue;  // written from the lower tag
      const double row[NCOL] = {static_cast<double>(tag[i]), b[B_TAG], b[B_L0], b[B_FS], b[B_FS + 1], b[B_FS + 2],
                                b[B_MT], b[B_MB], b[B_MB + 1], b[B_MB + 2], b[B_N], b[B_N + 1], b[B_N + 2]};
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
  const int nrow = nall / NCOL;
  std::vector<int> order(nrow);
  for (int q = 0; q < nrow; ++q) order[q] = q;
  std::sort(order.begin(), order.end(), [&](int p, int q) {
    return all[p * NCOL] < all[q * NCOL] || (all[p * NCOL] == all[q * NCOL] && all[p * NCOL + 1] < all[q * NCOL + 1]);
  });
  FILE *fp = fopen(bond_file_out_.c_str(), "w");
  if (!fp) {
    char msg[1200];
    snprintf(msg, sizeof(msg), "Pair bond/gran: cannot open bond_write file %s", bond_file_out_.c_str());
    error->one(FLERR, msg);
  }
  fprintf(fp, "# bond/gran bonds at step " BIGINT_FORMAT ", %d bonds (pair_style bond/gran bond_write; read "
              "with bond_create file)\n# tag_a tag_b L0 Fs_x Fs_y Fs_z Mt Mb_x Mb_y Mb_z n_x n_y n_z\n",
          update->ntimestep, nrow);
  for (int q : order) {
    const double *r = &all[q * NCOL];
    fprintf(fp, "%.0f %.0f", r[0], r[1]);
    for (int c = 2; c < NCOL; ++c) fprintf(fp, " %.17g", r[c]);
    fprintf(fp, "\n");
  }
  fclose(fp);
}

// Broken bonds (marked in compute): counted, dropped from the owned rows and from bonds_.
void PairBondGran::remove_broken()
{
  int *tag = atom->tag;
  const int nlocal = atom->nlocal;
  for (size_t q = 0; q < broken_.size(); ++q) {
    BondRec &r = bonds_[broken_[q].first];
    const int mode = broken_[q].second;
    const int col = (mode == BondGran::BROKEN_TENSION) ? H_BROKEN_T : H_BROKEN_S;
    const int pcol = (mode == BondGran::BROKEN_TENSION) ? 1 : 2;
    const int ends[2] = {r.a, r.b};
    for (int e = 0; e < 2; ++e) {
      const int me = ends[e];
      if (me >= nlocal) continue;
      store_->data[me][col] += 1.0;
      store_->peratom[me][pcol] = store_->data[me][col];
      const int k = find_bond(me, tag[ends[1 - e]]);
      if (k < 0) error->one(FLERR, "Pair bond/gran: bond missing from the store (internal error)");
      remove_bond(me, k);
      store_->peratom[me][0] = store_->data[me][H_NB];
    }
    if (r.h >= 0) hflag_[r.h] &= ~HF_BONDED;
    r.a = -1;
  }
  size_t w = 0;
  for (size_t n = 0; n < bonds_.size(); ++n)
    if (bonds_[n].a >= 0) bonds_[w++] = bonds_[n];
  bonds_.resize(w);
}
