/* PORE_SP package for LIGGGHTS: fix sp/porepressure (see doc/fix_sp_porepressure.md).

   One pressure update, every N DEM steps, in post_force (positions and ghosts are
   current there):
     1. kernel sums: S_i = sum_j V_j W_ij (self included), Omega_i = V_i / S_i,
        porosity n_i from S_i / S0_i, mobility kappa_i; forward Omega, kappa to ghosts
     2. volumetric source over the interval: dp_i = -(alpha / S_s) d(eps_v),
        d(eps_v) = -(ln S_i - ln S_i,prev)
     3. diffusion dp/dt = div(kappa grad p) / S_s, explicit, sub-cycled under the
        exact (Gershgorin) limit of the discrete operator; forward p each sub-step
     4. drained particles reset to their pressure, cavitation clamp
     5. gradient and fluid force F_i = -Omega_i G_i, stored and added every step
   Every owned particle gets its complete sums on its own rank (half list: owned pairs
   once, added to both ends; pairs with a ghost counted from the owned side, see
   sp_pairlist.h), so nothing is reverse-communicated and the fields do not depend on
   the number of ranks beyond the order of summation.
   Cost (bench/porepressure/RESULTS.md): four pair sweeps per update (geometry + S,
   divergence + diffusion diagonal, diffusion x nsub, force terms), each over the
   compacted half list on contiguous copies of x and the fields. */

#include "fix_sp_porepressure.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "fix_sp_wall_servo.h"
#include "variable.h"

#include "sp_args.h"
#include "sp_operators.h"
#include "sp_poro.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// STAGE_U: the displacement since the frozen reference (u_ only, no per-atom column)
enum { STAGE_OMEGA_KAPPA = 0, STAGE_P = 1, STAGE_DISP = 2, STAGE_U = 3 };
const int NSTATS = 10;
}

/* ---------------------------------------------------------------------- */

FixSPPorePressure::FixSPPorePressure(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg),
      kernel_type_(PoreSP::KERNEL_WENDLAND_C2),
      h_abs_(0.0), h_over_d_(1.0),
      n0_(-1.0), n_min_(1.0e-4), n_max_(0.95),
      Kf_(2.2e9), mu_(1.0e-3), k0_(-1.0), alpha_(1.0),
      Ks_(std::numeric_limits<double>::infinity()), kozeny_(0),
      p_ref_(0.0), p_cav_(-std::numeric_limits<double>::infinity()),
      p_init_{0.0, std::string()}, symmetric_gradient_(1), strain_divergence_(1), surface_auto_(1),
      surface_scale_(1.0), nevery_(1), geometry_tol_(0.0), simd_(PoreSP::simd_available()),
      substep_safety_(0.9), max_substeps_(1.0e4),
      h_(0.0), eta2_(0.0), dim_(3), h_fixed_(false),
      store_(NULL), last_update_(-1), forces_valid_(false), list_lastcall_(-1),
      list_valid_(false), comm_stage_(STAGE_P), last_nsub_(0), last_dt_limit_(0.0),
      stats_step_(-1), last_surface_scale_(1.0), dt_fluid_(0.0), ref_valid_(false), need_refresh_(false),
      frozen_now_(false), ff_valid_(false), ff_lastcall_(-1),
      ff_n_(-1)
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix sp/porepressure requires an atom style with per-particle "
                      "radius and mass (atom_style sphere or granular)");

  int iarg = 3;
  bool have_h_abs = false, have_h_over_d = false;
  while (iarg < narg) {
    const char *kw = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg) {
        char msg[256];
        snprintf(msg, sizeof(msg), "Fix sp/porepressure: keyword '%s' needs %d value(s)", kw, n);
        error->all(FLERR, msg);
      }
    };
    if (strcmp(kw, "kernel") == 0) {
      need(1);
      if (strcmp(arg[iarg + 1], "wendland") == 0) kernel_type_ = PoreSP::KERNEL_WENDLAND_C2;
      else if (strcmp(arg[iarg + 1], "cubic") == 0) kernel_type_ = PoreSP::KERNEL_CUBIC_SPLINE;
      else {
        char msg[256];
        snprintf(msg, sizeof(msg), "Fix sp/porepressure: kernel '%s' unknown (wendland or cubic)",
                 arg[iarg + 1]);
        error->all(FLERR, msg);
      }
      iarg += 2;
    } else if (strcmp(kw, "h") == 0) {
      need(1);
      h_abs_ = number(kw, arg[iarg + 1]);
      if (h_abs_ <= 0.0) error->all(FLERR, "Fix sp/porepressure: h must be > 0");
      have_h_abs = true;
      iarg += 2;
    } else if (strcmp(kw, "h_over_d") == 0) {
      need(1);
      h_over_d_ = number(kw, arg[iarg + 1]);
      if (h_over_d_ <= 0.0) error->all(FLERR, "Fix sp/porepressure: h_over_d must be > 0");
      have_h_over_d = true;
      iarg += 2;
    } else if (strcmp(kw, "n0") == 0) {
      need(1);
      n0_ = number(kw, arg[iarg + 1]);
      if (!(n0_ > 0.0 && n0_ < 1.0)) {
        char msg[256];
        snprintf(msg, sizeof(msg), "Fix sp/porepressure: n0 = %s must lie in (0,1)", arg[iarg + 1]);
        error->all(FLERR, msg);
      }
      iarg += 2;
    } else if (strcmp(kw, "porosity_clamp") == 0) {
      need(2);
      n_min_ = number(kw, arg[iarg + 1]);
      n_max_ = number(kw, arg[iarg + 2]);
      if (!(n_min_ > 0.0 && n_min_ < n_max_ && n_max_ < 1.0))
        error->all(FLERR, "Fix sp/porepressure: porosity_clamp needs 0 < n_min < n_max < 1");
      iarg += 3;
    } else if (strcmp(kw, "Kf") == 0) {
      need(1);
      Kf_ = number(kw, arg[iarg + 1]);
      if (Kf_ <= 0.0) error->all(FLERR, "Fix sp/porepressure: fluid bulk modulus Kf must be > 0");
      iarg += 2;
    } else if (strcmp(kw, "viscosity") == 0) {
      need(1);
      mu_ = number(kw, arg[iarg + 1]);
      if (mu_ <= 0.0) error->all(FLERR, "Fix sp/porepressure: viscosity must be > 0");
      iarg += 2;
    } else if (strcmp(kw, "permeability") == 0) {
      need(1);
      k0_ = number(kw, arg[iarg + 1]);
      if (k0_ <= 0.0) error->all(FLERR, "Fix sp/porepressure: permeability must be > 0");
      iarg += 2;
      if (iarg < narg && strcmp(arg[iarg], "constant") == 0) { kozeny_ = 0; iarg++; }
      else if (iarg < narg && strcmp(arg[iarg], "kozeny_carman") == 0) { kozeny_ = 1; iarg++; }
    } else if (strcmp(kw, "biot") == 0) {
      need(1);
      alpha_ = number(kw, arg[iarg + 1]);
      if (!(alpha_ > 0.0 && alpha_ <= 1.0))
        error->all(FLERR, "Fix sp/porepressure: biot coefficient must lie in (0,1]");
      iarg += 2;
    } else if (strcmp(kw, "Ks") == 0) {
      need(1);
      if (strcmp(arg[iarg + 1], "inf") == 0) Ks_ = std::numeric_limits<double>::infinity();
      else Ks_ = number(kw, arg[iarg + 1]);
      if (Ks_ <= 0.0) error->all(FLERR, "Fix sp/porepressure: grain bulk modulus Ks must be > 0");
      iarg += 2;
    } else if (strcmp(kw, "p_ref") == 0) {
      need(1);
      p_ref_ = number(kw, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "p_init") == 0) {
      need(1);
      p_init_ = parse_pressure(kw, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "cavitation") == 0) {
      need(1);
      if (strcmp(arg[iarg + 1], "none") == 0) p_cav_ = -std::numeric_limits<double>::infinity();
      else p_cav_ = number(kw, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "drained") == 0) {
      need(2);
      Drained d;
      d.group = arg[iarg + 1];
      d.bit = group_bit(kw, arg[iarg + 1]);
      d.p = parse_pressure(kw, arg[iarg + 2]);
      drained_.push_back(d);
      iarg += 3;
    } else if (strcmp(kw, "every") == 0) {
      need(1);
      nevery_ = positive_int(kw, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "geometry_tol") == 0) {
      need(1);
      geometry_tol_ = number(kw, arg[iarg + 1]);
      if (geometry_tol_ < 0.0)
        error->all(FLERR, "Fix sp/porepressure: geometry_tol must be >= 0 (0: new geometry at every update)");
      iarg += 2;
    } else if (strcmp(kw, "simd") == 0) {
      need(1);
      if (strcmp(arg[iarg + 1], "auto") == 0) simd_ = PoreSP::simd_available();
      else if (strcmp(arg[iarg + 1], "off") == 0) simd_ = false;
      else error->all(FLERR, "Fix sp/porepressure: simd must be auto or off");
      iarg += 2;
    } else if (strcmp(kw, "gradient") == 0) {
      need(1);
      if (strcmp(arg[iarg + 1], "symmetric") == 0) symmetric_gradient_ = 1;
      else if (strcmp(arg[iarg + 1], "difference") == 0) symmetric_gradient_ = 0;
      else error->all(FLERR, "Fix sp/porepressure: gradient must be symmetric or difference");
      iarg += 2;
    } else if (strcmp(kw, "drained_wall") == 0) {
      need(2);
      DrainedWall d;
      d.id = arg[iarg + 1];
      d.wall = NULL;
      d.p = parse_pressure(kw, arg[iarg + 2]);
      drained_walls_.push_back(d);
      iarg += 3;
    } else if (strcmp(kw, "wall") == 0) {
      need(1);
      wall_ids_.push_back(arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(kw, "strain") == 0) {
      need(1);
      if (strcmp(arg[iarg + 1], "divergence") == 0) strain_divergence_ = 1;
      else if (strcmp(arg[iarg + 1], "solid_fraction") == 0) strain_divergence_ = 0;
      else error->all(FLERR, "Fix sp/porepressure: strain must be divergence or solid_fraction");
      iarg += 2;
    } else if (strcmp(kw, "surface_scale") == 0) {
      need(1);
      if (strcmp(arg[iarg + 1], "auto") == 0) surface_auto_ = 1;
      else {
        surface_auto_ = 0;
        surface_scale_ = number(kw, arg[iarg + 1]);
        if (surface_scale_ < 0.0) error->all(FLERR, "Fix sp/porepressure: surface_scale must be auto or >= 0");
      }
      iarg += 2;
    } else {
      char msg[256];
      snprintf(msg, sizeof(msg), "Fix sp/porepressure: unknown keyword '%s'", kw);
      error->all(FLERR, msg);
    }
  }
  if (have_h_abs && have_h_over_d)
    error->all(FLERR, "Fix sp/porepressure: give either h or h_over_d, not both");
  if (have_h_abs) h_over_d_ = 0.0;
  if (n0_ < 0.0) error->all(FLERR, "Fix sp/porepressure: keyword n0 (initial porosity) is required");
  if (k0_ < 0.0) error->all(FLERR, "Fix sp/porepressure: keyword permeability is required");
  if (p_cav_ > p_ref_ && std::isfinite(p_cav_))
    error->all(FLERR, "Fix sp/porepressure: cavitation pressure must not exceed p_ref");
  if (n0_ < n_min_ || n0_ > n_max_)
    error->all(FLERR, "Fix sp/porepressure: n0 lies outside porosity_clamp");
  if (geometry_tol_ > 0.0 && !strain_divergence_)
    error->all(FLERR, "Fix sp/porepressure: geometry_tol needs strain divergence (strain solid_fraction "
                      "reads the kernel sums at every update)");

  dim_ = domain->dimension;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  peratom_flag = 1;
  size_peratom_cols = NCOL;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = NSTATS;
  global_freq = 1;
  extvector = 0;
  comm_forward = 3;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
  for (int k = 0; k < NSTATS; ++k) stats_[k] = 0.0;
}

FixSPPorePressure::~FixSPPorePressure()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(store_);
}

// One line to screen and log from rank 0, without the file:line tag of Error::message.
void FixSPPorePressure::log_line(const char *msg)
{
  if (comm->me != 0) return;
  if (screen) fprintf(screen, "%s\n", msg);
  if (logfile) fprintf(logfile, "%s\n", msg);
}

int FixSPPorePressure::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */
// Parse a number and name the keyword when it is not one (force->numeric would
// only say "Expected floating point parameter").
double FixSPPorePressure::number(const char *kw, const char *val)
{
  double v = 0.0;
  if (!PoreSP::parse_number(val, v)) {
    char msg[256];
    snprintf(msg, sizeof(msg), "Fix sp/porepressure: keyword '%s' expects a number, got '%s'", kw, val);
    error->all(FLERR, msg);
  }
  return v;
}

int FixSPPorePressure::positive_int(const char *kw, const char *val)
{
  int v = 0;
  if (!PoreSP::parse_positive_int(val, v)) {
    char msg[256];
    snprintf(msg, sizeof(msg), "Fix sp/porepressure: keyword '%s' expects a positive integer, got '%s'",
             kw, val);
    error->all(FLERR, msg);
  }
  return v;
}

int FixSPPorePressure::group_bit(const char *kw, const char *name)
{
  int ig = group->find(name);
  if (ig < 0) {
    char msg[256];
    snprintf(msg, sizeof(msg), "Fix sp/porepressure: keyword '%s': group '%s' does not exist", kw, name);
    error->all(FLERR, msg);
  }
  return group->bitmask[ig];
}

/* ---------------------------------------------------------------------- */

void FixSPPorePressure::init()
{
  if (dim_ != domain->dimension)
    error->all(FLERR, "Fix sp/porepressure: dimension changed since the fix was defined");
  for (size_t k = 0; k < drained_.size(); ++k) {
    drained_[k].bit = group_bit("drained", drained_[k].group.c_str());
    check_pressure_var("drained", drained_[k].p, false);
  }
  check_pressure_var("p_init", p_init_, true);

  walls_.clear();
  for (size_t k = 0; k < wall_ids_.size(); ++k) walls_.push_back(find_wall("wall", wall_ids_[k]));
  for (size_t k = 0; k < drained_walls_.size(); ++k) {
    drained_walls_[k].wall = find_wall("drained_wall", drained_walls_[k].id);
    check_pressure_var("drained_wall", drained_walls_[k].p, false);
  }
  if (wall_prev_.size() != walls_.size()) {
    wall_prev_.resize(walls_.size());
    for (size_t k = 0; k < walls_.size(); ++k) wall_prev_[k] = walls_[k]->position();
  }

  // measured: with the difference gradient the force does not see the drained wall that
  // the diffusion sees, and a loaded column then oscillates with growing amplitude
  if (!drained_walls_.empty() && !symmetric_gradient_ && comm->me == 0)
    error->warning(FLERR, "Fix sp/porepressure: 'gradient difference' with 'drained_wall' was seen to go "
                          "unstable in a loaded column; use the default 'gradient symmetric'");

  compute_smoothing_length();

  // The kernel needs ghosts out to 2h, and they must stay valid while atoms move up
  // to skin/2 between host re-neighbourings: raise the ghost cutoff if it is short.
  // (Comm::setup, which runs after Fix::init, takes MAX(cutneighmax, cutghostuser).)
  // LIGGGHTS' granular border optimisation (Comm::decide, comm.cpp) sends only atoms
  // within cutghost/2 + skin/2 + radius of a sub-domain face, so the ghost cutoff must
  // be twice the reach: 2 (2h + skin) (the radius is left as margin).
  const double need = 2.0 * (kernel_.support() + neighbor->skin);
  if (comm->cutghostuser < need) {
    comm->cutghostuser = need;
    if (comm->me == 0) {
      char msg[256];
      snprintf(msg, sizeof(msg),
               "Fix sp/porepressure: ghost cutoff raised to %g = 2 (2h + skin), 2h = %g, skin %g "
               "(LIGGGHTS sends granular ghosts within cutoff/2 + skin/2 + radius); "
               "set it yourself with 'communicate single vel yes cutoff %g'",
               need, kernel_.support(), neighbor->skin, need);
      log_line(msg);
    }
  }
  list_valid_ = false;
  stability_report();
}

// h from the deck (absolute) or h_over_d x mean diameter of the group, fixed at the
// first init so that later runs and restarts keep the same kernel.
void FixSPPorePressure::compute_smoothing_length()
{
  if (!h_fixed_) {
    if (h_over_d_ > 0.0) {
      double loc[2] = {0.0, 0.0}, glob[2];
      for (int i = 0; i < atom->nlocal; ++i)
        if (atom->mask[i] & groupbit) { loc[0] += 2.0 * atom->radius[i]; loc[1] += 1.0; }
      MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_SUM, world);
      if (glob[1] == 0.0)
        error->all(FLERR, "Fix sp/porepressure: h_over_d needs particles in the fix group at the "
                          "first run (or give h in length units)");
      h_ = h_over_d_ * glob[0] / glob[1];
    } else {
      h_ = h_abs_;
    }
    h_fixed_ = true;
  }
  kernel_.set(kernel_type_, dim_, h_);
  eta2_ = PoreSP::eta2_factor() * h_ * h_;
}

// Log the two time limits: explicit diffusion (sets the sub-cycling) and undrained
// stiffening (sets the DEM step), PHYSICS 5.
void FixSPPorePressure::stability_report()
{
  // the lightest grain material sets the limit (the estimate needs h, not the radius)
  double rhomin = 1e300;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;
    double r = atom->radius[i];
    double V = (dim_ == 3) ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r;
    rhomin = std::min(rhomin, atom->rmass[i] / V);
  }
  double rho = 1e300;
  MPI_Allreduce(&rhomin, &rho, 1, MPI_DOUBLE, MPI_MIN, world);
  if (rho >= 1e300) return;  // no particle in the group
  const double Ss = PoreSP::storage(n0_, Kf_, alpha_, Ks_);
  const double dt_fluid = PoreSP::fluid_stable_dt(h_, rho, alpha_, Ss);
  dt_fluid_ = dt_fluid;
  const double dt_couple = update->dt * nevery_;
  // simple-cubic estimate of the diffusion limit for the log; the update uses the
  // exact limit of the discrete operator on the current pack
  const double D = (k0_ / mu_) / Ss;
  if (comm->me == 0) {
    char msg[512];
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: h = %g, diffusivity D = %g m^2/s, diffusion time h^2/D = %g s, "
             "coupling interval %d x %g s; undrained stiffening K_f/n = %g Pa allows a DEM step "
             "of about %g s",
             h_, D, h_ * h_ / D, nevery_, update->dt, alpha_ * alpha_ / Ss, dt_fluid);
    log_line(msg);
  }
  if (dt_couple > dt_fluid) {
    char msg[512];
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: DEM step x coupling interval (%g s) exceeds the undrained stability "
             "limit %g s (fluid stiffness K_f/n); use timestep <= %g or a smaller 'every'",
             dt_couple, dt_fluid, dt_fluid / nevery_);
    error->warning(FLERR, msg);
  }
}

/* ---------------------------------------------------------------------- */

void FixSPPorePressure::setup(int vflag)
{
  ff_valid_ = false;
  // setup recomputes the geometry for the forces but keeps no reference state (atoms
  // may have been added, moved or read from a restart): the first update refreshes
  ref_valid_ = false;
  refresh_geometry(true);
  initialize_new_atoms();
  if (!forces_valid_) {
    forward(STAGE_P);
    compute_forces();
    forces_valid_ = true;
  }
  if (last_update_ < 0) last_update_ = update->ntimestep;
  apply_forces();
  t_fix_ = 0.0;
  nupd_run_ = 0;
  nrefresh_run_ = 0;
  nkept_run_ = 0;
  t_run0_ = MPI_Wtime();
}

void FixSPPorePressure::post_force(int vflag)
{
  const double t0 = MPI_Wtime();
  if (update->ntimestep % nevery_ == 0 && update->ntimestep > last_update_) {
    update_pressure();
    ++nupd_run_;
  }
  apply_forces();
  t_fix_ += MPI_Wtime() - t0;
}

// What the fluid cost in this run, measured inside the run: the fix's share of the wall
// time (the largest over the ranks), so a user (and bench/porepressure/run.sh) sees the
// price of the coupling next to LIGGGHTS' own timing breakdown, which books fixes under
// "Other". A ratio inside one process is immune to the machine getting slower or faster
// between two runs.
void FixSPPorePressure::post_run()
{
  const double trun = MPI_Wtime() - t_run0_;
  double loc[2] = {t_fix_, trun}, glob[2];
  MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_MAX, world);
  if (glob[1] <= 0.0) return;
  char msg[256];
  snprintf(msg, sizeof(msg),
           "Fix sp/porepressure: %ld pressure updates, %.4g s in the fix of %.4g s run time (%.1f%%; "
           "%.3g ms per update incl. the per-step forces; pair sweeps %s)",
           nupd_run_, glob[0], glob[1], 100.0 * glob[0] / glob[1],
           nupd_run_ > 0 ? 1e3 * glob[0] / nupd_run_ : 0.0, simd_ ? "AVX2+FMA" : "baseline");
  log_line(msg);
  if (geometry_tol_ > 0.0 && nupd_run_ > 0) {
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: geometry refreshed at %ld of %ld updates (geometry_tol %g; largest "
             "relative displacement at the last frozen update %.3g h; kept over %ld list rebuilds "
             "of LIGGGHTS)",
             nrefresh_run_, nupd_run_, geometry_tol_, last_rel_, nkept_run_);
    log_line(msg);
  }
}

void FixSPPorePressure::update_pressure()
{
  const double dtc = (update->ntimestep - last_update_) * update->dt;
  p_in_sync_ = false;  // until volumetric_strain has written the pressures
  frozen_now_ = geometry_frozen();
  if (!frozen_now_) {
    refresh_geometry(false);
    initialize_new_atoms();
    if (geometry_tol_ > 0.0) ++nrefresh_run_;
  }

  volumetric_strain(dtc);
  enforce_pressure_bounds();
  // 3.-4. diffusion, with drained particles and the cavitation clamp each sub-step
  diffuse(dtc);
  // 5. force
  forward(STAGE_P);
  check_finite(compute_forces());
  p_in_sync_ = false;
  last_update_ = update->ntimestep;
  if (geometry_tol_ > 0.0 && !frozen_now_) {
    // this update's geometry is the new reference (volumetric_strain kept L_i, the
    // diagonal sums and the wall images; compute_forces the surface vectors)
    ref_valid_ = true;
    need_refresh_ = false;
    ref_tag_.assign(atom->tag, atom->tag + atom->nlocal + atom->nghost);
    Dprev_.assign(atom->nlocal, 0.0);
    aref_.resize(3 * static_cast<size_t>(atom->nlocal));
    for (int i = 0; i < atom->nlocal; ++i)
      for (int d = 0; d < 3; ++d) aref_[3 * i + d] = gradsurf_[6 * i + 3 + d];
    dwall_ref_.resize(drained_walls_.size());
    for (size_t k = 0; k < drained_walls_.size(); ++k) dwall_ref_[k] = drained_walls_[k].wall->position();
  }
  frozen_now_ = false;
}

// Whether this update can run on the frozen geometry: a reference is in place, no pair
// of neighbours has moved tol h relative to each other since, and every atom, owned or
// ghost, still has the index it had at the reference. The host's list rebuilds are for
// its contacts (skin), not for the kernel geometry, which only needs the indices: they
// change when atoms migrate between ranks, are sorted, inserted or deleted, or when the
// ghosts come out in another order (checked once per rebuild). An atom wrapped across a
// periodic boundary keeps its index but jumps by a box length from its reference position.
bool FixSPPorePressure::geometry_frozen()
{
  if (!(geometry_tol_ > 0.0) || !ref_valid_ || need_refresh_) return false;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  int change = (nlocal != static_cast<int>(Dprev_.size()) || nall != static_cast<int>(ref_tag_.size())) ? 1 : 0;
  const bool check = neighbor->lastcall != list_lastcall_ && neighbor->lastcall != kept_lastcall_;
  if (!change && check) {
    change = same_slots(ref_tag_) ? 0 : 1;
    const int per[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
    const double prd[3] = {domain->xprd, domain->yprd, domain->zprd};
    double **x = atom->x;
    for (int i = 0; i < nall && !change; ++i)
      for (int d = 0; d < 3; ++d)
        if (per[d] && std::fabs(x[i][d] - xs_[3 * i + d]) > 0.5 * prd[d]) change = 1;
  }
  int any = 0;
  MPI_Allreduce(&change, &any, 1, MPI_INT, MPI_MAX, world);
  if (!any && check) {
    ++nkept_run_;
    kept_lastcall_ = neighbor->lastcall;
  }
  return !any;
}

// The same atoms (tags) in the same owned and ghost slots as recorded in tags.
bool FixSPPorePressure::same_slots(const std::vector<int> &tags) const
{
  const int nall = atom->nlocal + atom->nghost;
  if (nall != static_cast<int>(tags.size())) return false;
  for (int i = 0; i < nall; ++i)
    if (atom->tag[i] != tags[i]) return false;
  return true;
}

// 2. Volumetric strain increment over the interval, porosity and volumetric source
// dp = -(alpha / S_s) d(eps_v). Two measures (keyword strain):
//  divergence (default): d(eps_v) = corrected divergence of the displacement since the
//    last update, exact for any affine deformation also at walls and free surfaces,
//    where the truncated kernel makes -d ln S miss part of the volume change;
//    porosity then follows D(ln(1-n)) = -d(eps_v), integrated exactly;
//  solid_fraction: d(eps_v) = -(ln S - ln S_prev), n from 1 - n = (1 - n0) S/S0.
void FixSPPorePressure::volumetric_strain(double dtc)
{
  double **s = store_;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int *mask = atom->mask;
  double **x = atom->x;
  if (strain_divergence_) {
    if (frozen_now_) u_.resize(3 * static_cast<size_t>(nall));
    // with no periodic axis every image flag is 0: the unwrapped position is x itself
    const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
    for (int i = 0; i < nlocal; ++i) {
      if (!(mask[i] & groupbit)) {
        if (frozen_now_) u_[3 * i] = u_[3 * i + 1] = u_[3 * i + 2] = 0.0;
        continue;
      }
      double xu[3] = {x[i][0], x[i][1], x[i][2]};
      if (periodic) domain->unmap(x[i], atom->image[i], xu);
      for (int d = 0; d < 3; ++d) {
        s[i][COL_DX + d] = xu[d] - s[i][COL_XPX + d];
        s[i][COL_XPX + d] = xu[d];
      }
      // since the reference: an atom wrapped back into a periodic box changes its image
      // flag, which ends the frozen geometry (geometry_frozen), so x - x_ref is continuous
      if (frozen_now_)
        for (int d = 0; d < 3; ++d) u_[3 * i + d] = x[i][d] - xs_[3 * i + d];
    }
    forward(frozen_now_ ? STAGE_U : STAGE_DISP);
  }
  std::vector<PoreSP::Plane> planes(walls_.size());
  std::vector<double> du_ref(walls_.size());
  for (size_t k = 0; k < walls_.size(); ++k) {
    planes[k].axis = walls_[k]->axis();
    planes[k].pos = walls_[k]->position();
    planes[k].du = planes[k].pos - wall_prev_[k];
    wall_prev_[k] = planes[k].pos;
    if (frozen_now_) du_ref[k] = planes[k].pos - wall_ref_[k];
  }
  div_.resize(nlocal);
  diag_.resize(nlocal);
  if (frozen_now_) {
    // the divergence of the displacement since the reference, on the reference
    // geometry (the interval's strain is its change since the last update), and in the
    // same pass the surface vectors' change for compute_forces
    dA_.resize(3 * static_cast<size_t>(nlocal));
    const double mx = SP_SWEEP(simd_, frozen_strain_surface, pairs_, fpairs_, u_.data(), fimg_.data(),
                               fimg_.size(), planes.data(), du_ref.data(), div_.data(), dA_.data());
    for (int i = 0; i < nlocal; ++i) {
      const double D = div_[i];
      div_[i] = D - Dprev_[i];
      Dprev_[i] = D;
    }
    double mxall = 0.0;
    MPI_Allreduce(&mx, &mxall, 1, MPI_DOUBLE, MPI_MAX, world);
    last_rel_ = std::sqrt(mxall) / h_;
    if (last_rel_ > geometry_tol_) need_refresh_ = true;
  } else {
    // one sweep: the corrected divergence and, for diffuse(), the diagonal of the
    // diffusion rows (times kappa_ij first, when the permeability varies); with
    // geometry_tol also the reference state the frozen updates read
    const bool keep = geometry_tol_ > 0.0;
    if (keep) {
      Lsym_.resize(6 * static_cast<size_t>(nlocal));
      diagsum_.resize(nlocal);
    }
    divacc_.resize(strain_divergence_ ? 16 * static_cast<size_t>(nlocal) : 0);
    SP_SWEEP(simd_, half_divergence_diag, pairs_, xs_.data(), om_.data(), u_.data(), dim_, planes.data(),
             static_cast<int>(planes.size()), kernel_, kozeny_ ? kap_.data() : NULL, ss_.data(), divacc_.data(),
             strain_divergence_ ? div_.data() : NULL, diag_.data(), keep ? Lsym_.data() : NULL,
             keep ? diagsum_.data() : NULL);
    if (keep) {
      fimg_.clear();
      PoreSP::frozen_images(pairs_, xs_.data(), om_.data(), planes.data(), static_cast<int>(planes.size()),
                            kernel_, dim_, Lsym_.data(), fimg_);
      SP_SWEEP(simd_, frozen_pair_data, pairs_, xs_.data(), pw_.data(), om_.data(), Lsym_.data(), fpairs_);
      wall_ref_.resize(walls_.size());
      for (size_t k = 0; k < walls_.size(); ++k) wall_ref_[k] = planes[k].pos;
    }
  }
  double deps_max = 0.0;
  if (frozen_now_) ss_.assign(nlocal, 0.0);
  // from here to the end of the update every change of a pressure column is also made
  // in p_, so forward(STAGE_P) need not copy the owned values again (p_in_sync_)
  p_.resize(nall);
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) {
      if (frozen_now_) diag_[i] = 0.0;
      p_[i] = s[i][COL_P];
      continue;
    }
    if (frozen_now_) {
      // S_s from the porosity before this interval's strain (as refresh_geometry does),
      // and the diffusion diagonal with it, in the pass that reads the row anyway
      ss_[i] = PoreSP::storage(s[i][COL_N], Kf_, alpha_, Ks_);
      diag_[i] = diagsum_[i] / ss_[i];
    }
    double deps;
    if (strain_divergence_) {
      deps = div_[i];
      const double n = 1.0 - (1.0 - s[i][COL_N]) * std::exp(-deps);
      s[i][COL_N] = std::min(std::max(n, n_min_), n_max_);
    } else {
      deps = -std::log(s[i][COL_S] / s[i][COL_SPREV]);
    }
    // S itself is kept (not ln S): the divergence measure needs no logarithm per atom
    s[i][COL_SPREV] = s[i][COL_S];
    s[i][COL_EPSDOT] = (dtc > 0.0) ? deps / dtc : 0.0;
    s[i][COL_P] -= alpha_ * deps / ss_[i];
    p_[i] = s[i][COL_P];
    deps_max = std::max(deps_max, std::fabs(deps));
  }
  p_in_sync_ = true;
  // A quasi-static skeleton strains by far less than 5% between two updates; more means
  // the explicit fluid-solid coupling has gone unstable (undrained stiffening, PHYSICS 5).
  // Stop before the particles fly apart (LIGGGHTS would go on with lost atoms).
  double deps_all = 0.0;
  MPI_Allreduce(&deps_max, &deps_all, 1, MPI_DOUBLE, MPI_MAX, world);
  if (!(deps_all <= 0.05)) {
    char msg[512];
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: unstable coupling at step " BIGINT_FORMAT
             ": volumetric strain %g in one update; the DEM step x 'every' must stay below the "
             "undrained stability limit %g s (fluid stiffness K_f/n): use timestep <= %g with every %d",
             update->ntimestep, deps_all, dt_fluid_, dt_fluid_ / nevery_, nevery_);
    error->all(FLERR, msg);
  }
}

// Rebuild the pair list if the host rebuilt its lists (ghost indices change), then
// refresh pair geometry, S, Omega, n, kappa, S_s of owned atoms and send Omega,
// kappa to the ghosts.
void FixSPPorePressure::refresh_geometry(bool force_rebuild)
{
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;

  xs_.resize(3 * static_cast<size_t>(nall));
  for (int i = 0; i < nall; ++i)
    for (int d = 0; d < 3; ++d) xs_[3 * i + d] = x[i][d];
  bool build = force_rebuild || !list_valid_;
  if (!build && neighbor->lastcall != list_lastcall_) build = !candidates_valid();
  if (build) {
    active_.resize(nall);
    for (int i = 0; i < nall; ++i) active_[i] = (mask[i] & groupbit) ? 1 : 0;
    pairs_.build(nlocal, nall, xs_.data(), active_.data(), kernel_.support() + neighbor->skin);
    list_valid_ = true;
    build_tag_.assign(atom->tag, atom->tag + nall);
    xbuild_ = xs_;
  }
  list_lastcall_ = neighbor->lastcall;

  vol_.resize(nall);
  for (int i = 0; i < nall; ++i) {
    const double r = radius[i];
    vol_[i] = (dim_ == 3) ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r;
  }
  // pair geometry and S in one sweep. With a constant permeability every kappa is
  // k0/mu (refresh below, initialize_new_atoms), so kappa_ij is one constant, folded
  // into the stored Laplacian weights here; Kozeny-Carman multiplies per pair later.
  const double kc = k0_ / mu_;
  S_.resize(nlocal);
  SP_SWEEP(simd_, half_geometry, pairs_, xs_.data(), kernel_, eta2_, kozeny_ ? 1.0 : PoreSP::harmonic(kc, kc),
           vol_.data(), S_.data(), geometry_tol_ > 0.0 ? &pw_ : NULL);
  ss_.assign(nlocal, 0.0);
  double **s = store_;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double S = S_[i];
    s[i][COL_S] = S;
    s[i][COL_OMEGA] = vol_[i] / S;
    if (s[i][COL_S0] > 0.0) {
      int clamped;
      const double n = strain_divergence_ ? s[i][COL_N]
                                          : PoreSP::porosity(n0_, S, s[i][COL_S0], n_min_, n_max_, &clamped);
      s[i][COL_N] = n;
      s[i][COL_KAPPA] = (kozeny_ ? PoreSP::kozeny_carman(k0_, n0_, n) : k0_) / mu_;
      ss_[i] = PoreSP::storage(n, Kf_, alpha_, Ks_);
    }
  }
  forward(STAGE_OMEGA_KAPPA);
}

// After a list rebuild of LIGGGHTS: whether the fix's candidate pairs (cut 2h + skin, at
// the positions of their build) still hold every pair inside 2h. They do while the same
// atoms sit in the same slots, owned and ghost (tags, group), and none has moved skin/2
// since the build: two atoms 2h apart now were then at most 2h + skin apart. LIGGGHTS
// counts the same skin/2 from its own last build, which can be later than the fix's
// (the fix builds at its updates only), so this saves a build on some of LIGGGHTS'.
bool FixSPPorePressure::candidates_valid()
{
  const int nall = atom->nlocal + atom->nghost;
  int bad = (atom->nlocal != pairs_.nlocal || !same_slots(build_tag_)) ? 1 : 0;
  const int *mask = atom->mask;
  double **x = atom->x;
  const double lim2 = 0.25 * neighbor->skin * neighbor->skin;
  for (int i = 0; i < nall && !bad; ++i) {
    if (active_[i] != ((mask[i] & groupbit) ? 1 : 0)) { bad = 1; break; }
    const double *xb = &xbuild_[3 * static_cast<size_t>(i)];
    const double d0 = x[i][0] - xb[0], d1 = x[i][1] - xb[1], d2 = x[i][2] - xb[2];
    if (d0 * d0 + d1 * d1 + d2 * d2 >= lim2) bad = 1;
  }
  int any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, world);
  return !any;
}

// Reference state of atoms that have none yet (first run, or inserted later):
// S0 = S, S_prev = S, p = p_init.
void FixSPPorePressure::initialize_new_atoms()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **s = store_;
  int any = 0;
  for (int i = 0; i < nlocal; ++i)
    if ((mask[i] & groupbit) && s[i][COL_S0] <= 0.0) { any = 1; break; }
  int anyall = 0;
  MPI_Allreduce(&any, &anyall, 1, MPI_INT, MPI_MAX, world);
  if (!anyall) return;

  std::vector<double> pinit;
  if (!p_init_.var.empty()) {
    int iv = input->variable->find(const_cast<char *>(p_init_.var.c_str()));
    if (input->variable->atomstyle(iv)) {
      pinit.assign(nlocal, 0.0);
      input->variable->compute_atom(iv, igroup, pinit.data(), 1, 0);
    } else {
      pinit.assign(nlocal, input->variable->compute_equal(iv));
    }
  }
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit) || s[i][COL_S0] > 0.0) continue;
    const double S = s[i][COL_S];
    s[i][COL_S0] = S;
    s[i][COL_SPREV] = S;
    s[i][COL_EPSDOT] = 0.0;
    s[i][COL_P] = pinit.empty() ? p_init_.value : pinit[i];
    s[i][COL_N] = n0_;
    s[i][COL_KAPPA] = k0_ / mu_;
    double xu[3];
    domain->unmap(atom->x[i], atom->image[i], xu);
    for (int d = 0; d < 3; ++d) {
      s[i][COL_XPX + d] = xu[d];
      s[i][COL_DX + d] = 0.0;
    }
    ss_[i] = PoreSP::storage(n0_, Kf_, alpha_, Ks_);
  }
  enforce_pressure_bounds();
  forward(STAGE_OMEGA_KAPPA);
}

// A pressure argument: a number, or v_name of a variable evaluated when used.
FixSPPorePressure::Pressure FixSPPorePressure::parse_pressure(const char *kw, const char *a)
{
  Pressure p{0.0, std::string()};
  if (strncmp(a, "v_", 2) == 0) p.var = a + 2;
  else p.value = number(kw, a);
  return p;
}

// At init: a variable given to kw must exist and be equal-style (one value for all), or
// also atom-style where a value per particle makes sense (atom_ok: p_init).
void FixSPPorePressure::check_pressure_var(const char *kw, const Pressure &p, bool atom_ok)
{
  if (p.var.empty()) return;
  int iv = input->variable->find(const_cast<char *>(p.var.c_str()));
  const bool ok = iv >= 0 && (input->variable->equalstyle(iv) || (atom_ok && input->variable->atomstyle(iv)));
  if (!ok) {
    char msg[256];
    if (atom_ok)
      snprintf(msg, sizeof(msg), "Fix sp/porepressure: %s v_%s is not an atom- or equal-style variable", kw,
               p.var.c_str());
    else
      snprintf(msg, sizeof(msg), "Fix sp/porepressure: %s pressure v_%s is not an equal-style variable", kw,
               p.var.c_str());
    error->all(FLERR, msg);
  }
}

double FixSPPorePressure::pressure_value(const Pressure &p)
{
  if (p.var.empty()) return p.value;
  int iv = input->variable->find(const_cast<char *>(p.var.c_str()));
  return input->variable->compute_equal(iv);
}

// The fix sp/wall/servo named by keyword kw, or an ERROR.
FixSPWallServo *FixSPPorePressure::find_wall(const char *kw, const std::string &id)
{
  const int ifix = modify->find_fix(id.c_str());
  FixSPWallServo *w = (ifix >= 0) ? dynamic_cast<FixSPWallServo *>(modify->fix[ifix]) : NULL;
  if (!w) {
    char msg[256];
    snprintf(msg, sizeof(msg), "Fix sp/porepressure: %s '%s' is not a fix sp/wall/servo", kw, id.c_str());
    error->all(FLERR, msg);
  }
  return w;
}

// Drained particles (Dirichlet) and the cavitation clamp.
void FixSPPorePressure::enforce_pressure_bounds()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **s = store_;
  for (size_t k = 0; k < drained_.size(); ++k) {
    const double pb = pressure_value(drained_[k].p);
    for (int i = 0; i < nlocal; ++i)
      if ((mask[i] & groupbit) && (mask[i] & drained_[k].bit)) {
        s[i][COL_P] = pb;
        if (p_in_sync_) p_[i] = pb;
      }
  }
  if (std::isfinite(p_cav_))
    for (int i = 0; i < nlocal; ++i)
      if ((mask[i] & groupbit) && s[i][COL_P] < p_cav_) {
        s[i][COL_P] = p_cav_;
        if (p_in_sync_) p_[i] = p_cav_;
      }
}

// Explicit diffusion over dt_total. The discrete operator is
//   dp_i/dt = (1/S_s,i) sum_j Omega_j kappa_ij lap_ij (p_j - p_i),   lap_ij >= 0,
// and a forward-Euler step keeps p_i a convex combination of old values (no overshoot,
// hence stable) while dt * diag_i <= 1, diag_i = (1/S_s,i) sum_j Omega_j kappa_ij lap_ij.
// The step is that exact limit times a safety factor, minimised over all ranks.
void FixSPPorePressure::diffuse(double dt_total)
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **s = store_;
  // drained particles are held: they need no row (and must not set the step limit)
  int heldbits = 0;
  for (size_t k = 0; k < drained_.size(); ++k) heldbits |= drained_[k].bit;
  free_.assign(nlocal, 0);
  for (int i = 0; i < nlocal; ++i) free_[i] = (mask[i] & groupbit) && !(mask[i] & heldbits);
  // drained walls: image terms of the rows next to each plane, at this update's
  // positions and pressures; they join the diagonal (the explicit step limit)
  img_.clear();
  for (size_t k = 0; k < drained_walls_.size(); ++k)
    PoreSP::half_dirichlet_images(pairs_, xs_.data(), om_.data(), kap_.data(), ss_.data(), eta2_, kernel_,
                                  drained_walls_[k].wall->axis(),
                                  frozen_now_ ? dwall_ref_[k] : drained_walls_[k].wall->position(),
                                  pressure_value(drained_walls_[k].p), img_);
  for (size_t t = 0; t < img_.size(); ++t) diag_[img_[t].i] += img_[t].c;
  // row diagonals: computed with the strain sweep (volumetric_strain)
  double diag_max = 0.0;
  for (int i = 0; i < nlocal; ++i)
    if (free_[i]) diag_max = std::max(diag_max, diag_[i]);
  double diag_all = 0.0;
  MPI_Allreduce(&diag_max, &diag_all, 1, MPI_DOUBLE, MPI_MAX, world);
  last_dt_limit_ = (diag_all > 0.0) ? 1.0 / diag_all : std::numeric_limits<double>::infinity();
  if (dt_total <= 0.0 || diag_all <= 0.0) { last_nsub_ = 0; return; }
  if (!std::isfinite(diag_all)) {
    check_finite();
    error->all(FLERR, "Fix sp/porepressure: non-finite diffusion coefficients (porosity, Omega or "
                      "permeability out of range)");
  }
  const double want = std::ceil(dt_total / (substep_safety_ * last_dt_limit_));
  if (want > max_substeps_) {
    char msg[512];
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: diffusion needs %g sub-cycles per update (explicit limit %g s, "
             "interval %g s); lower the permeability (or scale time, see the doc) or use a "
             "smaller 'every'",
             want, last_dt_limit_, dt_total);
    error->all(FLERR, msg);
  }
  int nsub = static_cast<int>(want);
  if (nsub < 1) nsub = 1;
  last_nsub_ = nsub;
  const double dts = dt_total / nsub;

  lap_.resize(nlocal);
  for (int sub = 0; sub < nsub; ++sub) {
    forward(STAGE_P);
    // rows of held / non-group particles are computed too (their neighbours need the
    // pair terms anyway) and ignored
    SP_SWEEP(simd_, half_apply, pairs_, om_.data(), p_.data(), ss_.data(), lap_.data());
    for (size_t t = 0; t < img_.size(); ++t) lap_[img_[t].i] += PoreSP::image_rate(img_[t], p_.data());
    for (int i = 0; i < nlocal; ++i)
      if (free_[i]) {
        s[i][COL_P] += dts * lap_[i];
        p_[i] = s[i][COL_P];  // in step (p_in_sync_ holds here: set by volumetric_strain)
      }
    enforce_pressure_bounds();
  }
}

// Fluid force F_i = -Omega_i G_i (PHYSICS 3). Symmetric form relative to p_ref:
//   G_i = sum_j Omega_j [(p_j - p_ref) + (p_i - p_ref)] grad_i W_ij,
// which is grad p in the interior and adds the traction (p_i - p_ref) n dA at free
// surfaces and walls; pairwise antisymmetric, so the fluid adds no net force for a
// uniform pressure. Difference form: (p_j - p_i) instead (no surface traction).
//
// Surface normalisation (surface_scale auto): the symmetric form splits exactly into
// an interior gradient term and the traction (p_i - p_ref) a_i (sp_operators.h). On a
// discrete pack the surface vectors a_i do not add up to the true boundary area (by
// -25% on the test packs, +4% on a lattice), because the truncated kernel sums weight
// the outer layer by its position, not by the surface. A closed body obeys
// sum over its surface of x (x) n dA = V I, so the traction part is scaled by
//   c = m V_body / sum_i sum_{bounded a} x_ia a_ia,   V_body = sum_i V_i / S_bulk,
// m the number of non-periodic axes (periodic axes have no surface),
// S_bulk the mean solid fraction of particles with no surface vector (interior).
// sum_i a_i = 0 exactly, so c keeps the net force of a uniform pressure zero.
int FixSPPorePressure::compute_forces()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **s = store_;
  if (frozen_now_) {
    // the interior force on the reference geometry; the surface vectors are the
    // reference's plus their first-order change (dA_, from volumetric_strain), their
    // scale c that of the reference (sp_operators.h: frozen_pair_data)
    fint_.resize(3 * static_cast<size_t>(nlocal));
    SP_SWEEP(simd_, frozen_interior_force, pairs_, fpairs_, p_.data(), fint_.data());
  } else {
    // interior gradient (difference form) and surface vector of all owned particles
    gradsurf_.resize(6 * static_cast<size_t>(nlocal));
    SP_SWEEP(simd_, half_force_terms, pairs_, xs_.data(), om_.data(), p_.data(), gradsurf_.data());
    if (symmetric_gradient_) last_surface_scale_ = surface_scale();
  }
  // one pass over the rows: the force columns, apply_forces' contiguous copy and the
  // count for check_finite
  const double c = last_surface_scale_;
  ff_.resize(3 * static_cast<size_t>(nlocal));
  int bad = 0;
  for (int i = 0; i < nlocal; ++i) {
    double F[3] = {0.0, 0.0, 0.0};
    if (mask[i] & groupbit) {
      const double p = s[i][COL_P], dp = c * (p - p_ref_);
      if (frozen_now_) {
        const double *Fi = &fint_[3 * i], *a0 = &aref_[3 * i], *da = &dA_[3 * i];
        for (int d = 0; d < dim_; ++d) {
          F[d] = Fi[d];
          if (symmetric_gradient_) F[d] += dp * (a0[d] + da[d]);
        }
      } else {
        const double *G = &gradsurf_[6 * i], *a = G + 3;
        const double om = s[i][COL_OMEGA];
        for (int d = 0; d < dim_; ++d) {
          F[d] = -om * G[d];
          if (symmetric_gradient_) F[d] += dp * a[d];
        }
      }
      if (!(std::isfinite(p) && std::isfinite(F[0]) && std::isfinite(F[1]) && std::isfinite(F[2]))) ++bad;
    }
    for (int d = 0; d < 3; ++d) s[i][COL_FX + d] = ff_[3 * i + d] = F[d];
  }
  ff_lastcall_ = neighbor->lastcall;
  ff_n_ = nlocal;
  ff_valid_ = true;
  return bad;
}

// The scale c of the surface traction (surface_scale auto: the closed-body identity
// above, from the surface vectors in gradsurf_; else the user's factor).
double FixSPPorePressure::surface_scale()
{
  if (!surface_auto_) return surface_scale_;
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **x = atom->x;
  double **s = store_;
  // sums: 0 x.a, 1 interior S, 2 interior count, 3 solid volume
  double loc[4] = {0.0, 0.0, 0.0, 0.0};
  double smax = 0.0;
  // with no periodic axis every image flag is 0: the unwrapped position is x itself
  const bool periodic = domain->xperiodic || domain->yperiodic || domain->zperiodic;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double *a = &gradsurf_[6 * i + 3];
    const double om = s[i][COL_OMEGA];
    double xu[3] = {x[i][0], x[i][1], x[i][2]};
    if (periodic) domain->unmap(x[i], atom->image[i], xu);
    // only non-periodic axes have a surface: the identity holds per bounded axis
    for (int d = 0; d < dim_; ++d)
      if (!domain->periodicity[d]) loc[0] += xu[d] * a[d];
    // interior: |a| < 0.05 Omega^((d-1)/d), compared in powers (no cbrt per atom):
    // |a|^3 < 0.05^3 Omega^2 (3D), |a|^2 < 0.05^2 Omega (2D)
    const double a2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    const bool interior = (dim_ == 3) ? (a2 * std::sqrt(a2) < 1.25e-4 * om * om) : (a2 < 2.5e-3 * om);
    if (interior) { loc[1] += s[i][COL_S]; loc[2] += 1.0; }
    loc[3] += vol_[i];
    smax = std::max(smax, s[i][COL_S]);
  }
  double glob[4], gsmax;
  MPI_Allreduce(loc, glob, 4, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&smax, &gsmax, 1, MPI_DOUBLE, MPI_MAX, world);
  const double Sbulk = (glob[2] > 0.0) ? glob[1] / glob[2] : gsmax;
  int nbounded = 0;
  for (int d = 0; d < dim_; ++d) nbounded += domain->periodicity[d] ? 0 : 1;
  return (glob[0] > 0.0 && Sbulk > 0.0 && nbounded > 0) ? nbounded * (glob[3] / Sbulk) / glob[0] : 1.0;
}

// Runs every step, so it reads a contiguous copy of the force columns (a 20,000-atom
// sweep over the 17-column rows costs about a tenth of an update). Atoms are reordered
// (exchange, sort) only on steps where the host rebuilds its neighbour lists, so the
// copy is refreshed from the columns after every such build (compute_forces writes it too).
void FixSPPorePressure::apply_forces()
{
  const int nlocal = atom->nlocal;
  double **f = atom->f;
  const int *mask = atom->mask;
  if (!ff_valid_ || ff_lastcall_ != neighbor->lastcall || ff_n_ != nlocal) {
    ff_.resize(3 * static_cast<size_t>(nlocal));
    for (int i = 0; i < nlocal; ++i)
      for (int d = 0; d < 3; ++d) ff_[3 * i + d] = store_[i][COL_FX + d];
    ff_lastcall_ = neighbor->lastcall;
    ff_n_ = nlocal;
    ff_valid_ = true;
  }
  const double *ff = ff_.data();
  if (igroup == 0 && nlocal > 0) {
    // group all: LIGGGHTS' f rows are one contiguous block, so one flat loop the
    // compiler vectorises (this runs every DEM step)
    double *fl = &f[0][0];
    for (size_t k = 0; k < 3 * static_cast<size_t>(nlocal); ++k) fl[k] += ff[k];
    return;
  }
  for (int i = 0; i < nlocal; ++i)
    if (mask[i] & groupbit) {
      f[i][0] += ff[3 * i];
      f[i][1] += ff[3 * i + 1];
      f[i][2] += ff[3 * i + 2];
    }
}

// Never a silent NaN: stop with the likely cause.
// bad >= 0: this rank's count is known already (compute_forces returns it)
void FixSPPorePressure::check_finite(int bad)
{
  if (bad < 0) {
    bad = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if ((atom->mask[i] & groupbit) &&
          !(std::isfinite(store_[i][COL_P]) && std::isfinite(store_[i][COL_FX]) &&
            std::isfinite(store_[i][COL_FY]) && std::isfinite(store_[i][COL_FZ])))
        bad++;
  }
  int badall = 0;
  MPI_Allreduce(&bad, &badall, 1, MPI_INT, MPI_SUM, world);
  if (badall) {
    char msg[512];
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: non-finite pore pressure or fluid force on %d particle(s) at step "
             BIGINT_FORMAT "; the DEM step is probably above the undrained stability limit "
             "(see the limit reported at the start of the run) or particles overlap badly",
             badall, update->ntimestep);
    error->all(FLERR, msg);
  }
}

void FixSPPorePressure::forward(int stage)
{
  // owned values into the contiguous copies; unpack_comm fills the ghosts
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **s = store_;
  if (stage == STAGE_OMEGA_KAPPA) {
    om_.resize(nall);
    kap_.resize(nall);
    for (int i = 0; i < nlocal; ++i) { om_[i] = s[i][COL_OMEGA]; kap_[i] = s[i][COL_KAPPA]; }
  } else if (stage == STAGE_U) {
    // u_ holds the owned values already (volumetric_strain)
  } else if (stage == STAGE_DISP) {
    u_.resize(3 * static_cast<size_t>(nall));
    for (int i = 0; i < nlocal; ++i)
      for (int d = 0; d < 3; ++d) u_[3 * i + d] = s[i][COL_DX + d];
  } else {
    p_.resize(nall);
    if (!p_in_sync_)
      for (int i = 0; i < nlocal; ++i) p_[i] = s[i][COL_P];
  }
  comm_stage_ = stage;
  comm->forward_comm_fix(this);
}

int FixSPPorePressure::pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  int m = 0;
  if (comm_stage_ == STAGE_OMEGA_KAPPA) {
    for (int k = 0; k < n; ++k) {
      buf[m++] = store_[list[k]][COL_OMEGA];
      buf[m++] = store_[list[k]][COL_KAPPA];
    }
  } else if (comm_stage_ == STAGE_DISP) {
    // displacements are differences of positions: no periodic shift
    for (int k = 0; k < n; ++k) {
      buf[m++] = store_[list[k]][COL_DX];
      buf[m++] = store_[list[k]][COL_DY];
      buf[m++] = store_[list[k]][COL_DZ];
    }
  } else if (comm_stage_ == STAGE_U) {
    // list holds owned atoms and ghosts received in earlier swaps: u_ has both
    for (int k = 0; k < n; ++k)
      for (int d = 0; d < 3; ++d) buf[m++] = u_[3 * static_cast<size_t>(list[k]) + d];
  } else {
    for (int k = 0; k < n; ++k) buf[m++] = store_[list[k]][COL_P];
  }
  // LIGGGHTS 3.8 (LAMMPS 2013) expects the number of values *per atom* here
  return (comm_stage_ == STAGE_OMEGA_KAPPA) ? 2 : ((comm_stage_ == STAGE_DISP || comm_stage_ == STAGE_U) ? 3 : 1);
}

void FixSPPorePressure::unpack_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage_ == STAGE_OMEGA_KAPPA) {
    for (int i = first; i < first + n; ++i) {
      store_[i][COL_OMEGA] = om_[i] = buf[m++];
      store_[i][COL_KAPPA] = kap_[i] = buf[m++];
    }
  } else if (comm_stage_ == STAGE_DISP) {
    for (int i = first; i < first + n; ++i) {
      store_[i][COL_DX] = u_[3 * i] = buf[m++];
      store_[i][COL_DY] = u_[3 * i + 1] = buf[m++];
      store_[i][COL_DZ] = u_[3 * i + 2] = buf[m++];
    }
  } else if (comm_stage_ == STAGE_U) {
    for (int i = first; i < first + n; ++i)
      for (int d = 0; d < 3; ++d) u_[3 * static_cast<size_t>(i) + d] = buf[m++];
  } else {
    for (int i = first; i < first + n; ++i) store_[i][COL_P] = p_[i] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */
// Thermo: 1 mean p, 2 min p, 3 max p, 4 particles at the cavitation clamp,
// 5 particles at the porosity clamp, 6 mean porosity, 7 sub-cycles of the last
// update, 8 explicit diffusion limit [s], 9 stored fluid volume sum Omega S_s (p - p_ref),
// 10 surface traction scale c (compute_forces).

void FixSPPorePressure::compute_stats()
{
  if (stats_step_ == update->ntimestep) return;
  double sum[5] = {0, 0, 0, 0, 0}, mn = 1e300, mx = -1e300;
  const int *mask = atom->mask;
  double **s = store_;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double p = s[i][COL_P];
    sum[0] += p;
    sum[1] += 1.0;
    mn = std::min(mn, p);
    mx = std::max(mx, p);
    if (std::isfinite(p_cav_) && p <= p_cav_) sum[2] += 1.0;
    if (s[i][COL_S0] > 0.0) {
      const double nraw = strain_divergence_ ? s[i][COL_N] : 1.0 - (1.0 - n0_) * s[i][COL_S] / s[i][COL_S0];
      if (nraw <= n_min_ || nraw >= n_max_) sum[3] += 1.0;
    }
    sum[4] += s[i][COL_N];
  }
  double gs[5], gmn, gmx;
  MPI_Allreduce(sum, gs, 5, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&mn, &gmn, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&mx, &gmx, 1, MPI_DOUBLE, MPI_MAX, world);
  // stored fluid volume (conserved by the diffusion operator)
  double vloc = 0.0, vglob = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit)
      vloc += s[i][COL_OMEGA] * PoreSP::storage(s[i][COL_N], Kf_, alpha_, Ks_) * (s[i][COL_P] - p_ref_);
  MPI_Allreduce(&vloc, &vglob, 1, MPI_DOUBLE, MPI_SUM, world);
  const double cnt = gs[1] > 0.0 ? gs[1] : 1.0;
  stats_[0] = gs[0] / cnt;
  stats_[1] = gs[1] > 0.0 ? gmn : 0.0;
  stats_[2] = gs[1] > 0.0 ? gmx : 0.0;
  stats_[3] = gs[2];
  stats_[4] = gs[3];
  stats_[5] = gs[4] / cnt;
  stats_[6] = last_nsub_;
  stats_[7] = std::isfinite(last_dt_limit_) ? last_dt_limit_ : 0.0;
  stats_[8] = vglob;
  stats_[9] = last_surface_scale_;
  stats_step_ = update->ntimestep;
}

double FixSPPorePressure::compute_vector(int n)
{
  compute_stats();
  return stats_[n];
}

/* ---------------------------------------------------------------------- */
// Per-atom storage follows the atoms (exchange) and goes into restart files.

void FixSPPorePressure::grow_arrays(int nmax)
{
  memory->grow(store_, nmax, NCOL, "sp/porepressure:store");
  array_atom = store_;
}

void FixSPPorePressure::copy_arrays(int i, int j, int delflag)
{
  for (int c = 0; c < NCOL; ++c) store_[j][c] = store_[i][c];
}

void FixSPPorePressure::set_arrays(int i)
{
  for (int c = 0; c < NCOL; ++c) store_[i][c] = 0.0;  // S0 = 0: not yet initialised
}

int FixSPPorePressure::pack_exchange(int i, double *buf)
{
  for (int c = 0; c < NCOL; ++c) buf[c] = store_[i][c];
  return NCOL;
}

int FixSPPorePressure::unpack_exchange(int nlocal, double *buf)
{
  for (int c = 0; c < NCOL; ++c) store_[nlocal][c] = buf[c];
  return NCOL;
}

int FixSPPorePressure::pack_restart(int i, double *buf)
{
  buf[0] = NCOL + 1;
  for (int c = 0; c < NCOL; ++c) buf[c + 1] = store_[i][c];
  return NCOL + 1;
}

void FixSPPorePressure::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int c = 0; c < NCOL; ++c) store_[nlocal][c] = extra[nlocal][m++];
}

int FixSPPorePressure::size_restart(int) { return NCOL + 1; }
int FixSPPorePressure::maxsize_restart() { return NCOL + 1; }

// Global restart record: the smoothing length in use, the step of the last update, the
// parameters whose change would silently invalidate the stored state (n0, every,
// kernel), then the number of strain-measure walls and their positions at the last
// update (the wall images displace by the wall's travel since then, so the first
// update after a restart needs them).
void FixSPPorePressure::write_restart(FILE *fp)
{
  std::vector<double> list = {h_, static_cast<double>(last_update_), n0_, static_cast<double>(nevery_),
                              static_cast<double>(kernel_type_), static_cast<double>(wall_prev_.size())};
  list.insert(list.end(), wall_prev_.begin(), wall_prev_.end());
  if (comm->me == 0) {
    int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixSPPorePressure::restart(char *buf)
{
  double *list = reinterpret_cast<double *>(buf);
  h_ = list[0];
  h_fixed_ = true;
  last_update_ = static_cast<bigint>(list[1]);
  if (list[2] != n0_ && comm->me == 0)
    error->warning(FLERR, "Fix sp/porepressure: n0 differs from the restart file; stored porosities "
                          "keep their reference, new ones use the deck's n0");
  if (static_cast<int>(list[4]) != static_cast<int>(kernel_type_))
    error->all(FLERR, "Fix sp/porepressure: kernel differs from the one in the restart file");
  // wall positions at the last update; init() keeps them if the deck names as many walls
  const int nw = static_cast<int>(list[5]);
  wall_prev_.assign(list + 6, list + 6 + nw);
  forces_valid_ = true;
}

double FixSPPorePressure::memory_usage()
{
  double bytes = static_cast<double>(atom->nmax) * NCOL * sizeof(double);
  bytes += pairs_.cj.capacity() * sizeof(int) + pairs_.j.capacity() * (sizeof(int) + 2 * sizeof(double));
  bytes += pw_.capacity() * sizeof(double) +
           (fpairs_.strain.capacity() + fpairs_.force.capacity()) * sizeof(float);
  return bytes;
}
