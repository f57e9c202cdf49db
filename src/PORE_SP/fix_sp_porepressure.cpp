/* PORE_SP package for LIGGGHTS: fix sp/porepressure (see doc/fix_sp_porepressure.md).

   The adapter around PoreSP::Update (sp_update.h): every N steps, in post_force
   (positions and ghosts are current there), it hands the core a Frame of the owned and
   ghost particles and the per-atom state rows, and the core runs one update; the fluid
   force is added to the particles at every step. The core asks for ghost copies
   through forward_comm_fix (PoreSPHostComm) and for reductions through MPI. */

#include "fix_sp_porepressure.h"
#include "sp_ieee.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_gravity.h"
#include "fix_sp_wall_servo.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"
#include "variable.h"

#include "sp_adapter.h"
#include "sp_deck.h"
#include "sp_poro.h"
#include "sp_simd.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using PoreSP::NCOL;

namespace LAMMPS_NS {
// The core's ghost copies and reductions, through LIGGGHTS' forward communication and MPI.
class PoreSPHostComm : public PoreSP::Comm {
 public:
  explicit PoreSPHostComm(FixSPPorePressure *f) : fix_(f) {}
  void forward(double *rows, int width) override
  {
    fix_->comm_data_ = rows;
    fix_->comm_width_ = width;
    fix_->comm->forward_comm_fix(fix_);
  }
  void sum(double *v, int n) override { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, fix_->world); }
  void max(double *v, int n) override { MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, fix_->world); }

 private:
  FixSPPorePressure *fix_;
};
}  // namespace LAMMPS_NS

/* ---------------------------------------------------------------------- */

FixSPPorePressure::FixSPPorePressure(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), h_abs_(0.0), h_over_d_(1.2), p_init_(), nevery_(1), h_fixed_(false), store_(NULL),
      last_update_(-1), host_lastcall_(-1), dt_fluid_(0.0), rho_min_(1e300), comm_data_(NULL), comm_width_(1),
      ff_lastcall_(-1), ff_n_(-1), t_fix_(0.0), t_run0_(0.0), nupd_run_(0), nrefresh0_(0), mixed_warned_(false)
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix sp/porepressure requires an atom style with per-particle "
                      "radius and mass (atom_style sphere or granular)");
  P_.simd = PoreSP::simd_available();
  P_.dim = domain->dimension;
  parse(narg, arg);

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  peratom_flag = 1;
  size_peratom_cols = NCOL;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = PoreSP::NTHERMO;
  global_freq = 1;
  extvector = 0;
  comm_forward = 3;

  grow_arrays(atom->nmax);
  atom->add_callback(0);
  atom->add_callback(1);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixSPPorePressure::~FixSPPorePressure()
{
  atom->delete_callback(id, 0);
  atom->delete_callback(id, 1);
  memory->destroy(store_);
}

int FixSPPorePressure::setmask() { return POST_FORCE; }

void FixSPPorePressure::log_line(const char *msg)
{
  if (comm->me != 0) return;
  if (screen) fprintf(screen, "%s\n", msg);
  if (logfile) fprintf(logfile, "%s\n", msg);
}

/* ---------------------------------------------------------------------- */
// Keywords: parsed by the core (sp_deck.h, the same on both hosts); the groups named by
// 'drained' are resolved here.
void FixSPPorePressure::parse(int narg, char **arg)
{
  PoreSP::Deck d;
  d.P = P_;
  const std::string err = PoreSP::parse_keywords(narg - 3, arg + 3, d);
  if (!err.empty()) error->all(FLERR, ("Fix sp/porepressure: " + err).c_str());
  P_ = d.P;
  h_abs_ = d.h_abs;
  h_over_d_ = d.h_over_d;
  p_init_ = d.p_init;
  gravity_fix_ = d.gravity_fix;
  nevery_ = d.nevery;
  for (const PoreSP::DrainedSpec &g : d.drained) {
    const int ig = group->find(g.group.c_str());
    if (ig < 0)
      error->all(FLERR, ("Fix sp/porepressure: keyword 'drained': group '" + g.group + "' does not exist").c_str());
    drained_.push_back(Drained{g.group, group->bitmask[ig], g.p});
  }
  for (const PoreSP::WallSpec &w : d.walls)
    walls_.push_back(Wall{w.id, NULL, w.drained, w.p, std::numeric_limits<double>::quiet_NaN()});
}

// At init: a variable given to kw must exist and be equal-style (one value for all), or
// also atom-style where a value per particle makes sense (atom_ok: p_init).
void FixSPPorePressure::check_pressure_var(const char *kw, const Pressure &p, bool atom_ok)
{
  if (p.var.empty()) return;
  const int iv = input->variable->find(const_cast<char *>(p.var.c_str()));
  if (iv >= 0 && (input->variable->equalstyle(iv) || (atom_ok && input->variable->atomstyle(iv)))) return;
  error->all(FLERR, (std::string("Fix sp/porepressure: ") + kw + (atom_ok ? " v_" : " pressure v_") + p.var +
                     " is not an " + (atom_ok ? "atom- or equal-style" : "equal-style") + " variable").c_str());
}

double FixSPPorePressure::pressure_value(const Pressure &p)
{
  if (p.var.empty()) return p.value;
  return input->variable->compute_equal(input->variable->find(const_cast<char *>(p.var.c_str())));
}

FixSPWallServo *FixSPPorePressure::find_wall(const char *kw, const std::string &wid)
{
  const int ifix = modify->find_fix(wid.c_str());
  FixSPWallServo *w = (ifix >= 0) ? dynamic_cast<FixSPWallServo *>(modify->fix[ifix]) : NULL;
  if (!w)
    error->all(FLERR, ("Fix sp/porepressure: " + std::string(kw) + " '" + wid + "' is not a fix sp/wall/servo").c_str());
  return w;
}

bool FixSPPorePressure::carries(const FixSPWallServo *w) const
{
  for (const Wall &o : walls_)
    if (o.fix == w) return true;
  return false;
}

/* ---------------------------------------------------------------------- */

void FixSPPorePressure::init()
{
  if (P_.dim != domain->dimension)
    error->all(FLERR, "Fix sp/porepressure: dimension changed since the fix was defined");
  for (Drained &d : drained_) {
    const int ig = group->find(d.group.c_str());
    if (ig < 0) error->all(FLERR, "Fix sp/porepressure: a drained group no longer exists");
    d.bit = group->bitmask[ig];
    check_pressure_var("drained", d.p, false);
  }
  check_pressure_var("p_init", p_init_, true);
  for (Wall &w : walls_) {
    w.fix = find_wall(w.drained ? "drained_wall" : "wall", w.id);
    if (w.drained) check_pressure_var("drained_wall", w.p, false);
    if (!std::isfinite(w.prev)) w.prev = w.fix->position();
  }
  if (!gravity_fix_.empty()) {
    const int ig = modify->find_fix(gravity_fix_.c_str());
    FixGravity *g = (ig >= 0) ? dynamic_cast<FixGravity *>(modify->fix[ig]) : NULL;
    if (!g) error->all(FLERR, ("Fix sp/porepressure: gravity '" + gravity_fix_ + "' is not a fix gravity").c_str());
    g->get_gravity(P_.g);
  }
  // h from the deck, or h_over_d x the mean diameter of the group at the first init
  // (later runs and restarts keep it, so the kernel does not change under the state)
  if (!h_fixed_) {
    double loc[2] = {0.0, 0.0}, glob[2];  // sum of diameters, count
    for (int i = 0; i < atom->nlocal; ++i)
      if (atom->mask[i] & groupbit) { loc[0] += 2.0 * atom->radius[i]; loc[1] += 1.0; }
    MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_SUM, world);
    const PoreSP::KernelLength k = PoreSP::kernel_length(h_over_d_, h_abs_, glob[0], glob[1]);
    if (!k.error.empty()) error->all(FLERR, k.error.c_str());
    P_.h = k.h;
    h_fixed_ = true;
    if (!k.warning.empty() && comm->me == 0) error->warning(FLERR, k.warning.c_str());
  }
  core_.reset(new PoreSP::Update(P_));
  // Ghosts must reach 2h + skin. LIGGGHTS' granular border exchange (Comm::decide,
  // comm_I.h) sends the atoms within half the ghost cutoff plus their radius of a
  // sub-domain face, so the cutoff it is given is twice that reach.
  const double need = 2.0 * (core_->kernel().support() + neighbor->skin);
  if (comm->cutghostuser < need) {
    comm->cutghostuser = need;
    char msg[320];
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: ghost cutoff raised to %g = 2 (2h + skin) (LIGGGHTS sends granular ghosts "
             "within half the cutoff plus their radius); set it with 'communicate single vel yes cutoff %g'",
             need, need);
    log_line(msg);
  }
  host_lastcall_ = -1;
  stability_report();
  warn_mixed_convention();
}

// Walls given to the fix carry the fluid's push (p - p_ref) A themselves, so their
// targets are total stresses; a target computed from the fix's pressure (sigma - p)
// would count the pore pressure twice.
void FixSPPorePressure::warn_mixed_convention()
{
  if (mixed_warned_ || comm->me != 0) return;
  const std::string ref = std::string("f_") + id;
  for (int k = 0; k < modify->nfix; ++k) {
    FixSPWallServo *w = dynamic_cast<FixSPWallServo *>(modify->fix[k]);
    if (!w || !w->target_mentions(ref.c_str())) continue;
    error->warning(FLERR, PoreSP::mixed_convention_warning(w->id, ref, carries(w)).c_str());
    mixed_warned_ = true;
  }
}

// The undrained stability limit (P5) for the log, and a WARNING when the deck's step x
// every exceeds it. The lightest grain material sets it.
void FixSPPorePressure::stability_report()
{
  const int *act = PoreSP::group_flags(atom->nlocal, atom->mask, groupbit, active_);
  double rho = PoreSP::min_grain_density(atom->nlocal, act, atom->radius, atom->rmass, P_.dim);
  MPI_Allreduce(MPI_IN_PLACE, &rho, 1, MPI_DOUBLE, MPI_MIN, world);
  rho_min_ = rho;
  if (rho >= 1e300) return;
  const PoreSP::StepLimit lim = PoreSP::step_limit(P_, rho, update->dt, nevery_);
  dt_fluid_ = lim.dt_fluid;
  log_line(lim.line.c_str());
  if (!lim.warning.empty() && comm->me == 0) error->warning(FLERR, lim.warning.c_str());
}

/* ---------------------------------------------------------------------- */

PoreSP::Frame FixSPPorePressure::frame()
{
  PoreSP::Frame f;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  f.nlocal = nlocal;
  f.nall = nall;
  f.x = nall ? &atom->x[0][0] : NULL;
  f.radius = atom->radius;
  f.tag = atom->tag;
  f.active = PoreSP::group_flags(nall, atom->mask, groupbit, active_);
  held_.assign(nlocal, -1);
  held_p_.resize(drained_.size());
  for (size_t k = 0; k < drained_.size(); ++k) {
    held_p_[k] = pressure_value(drained_[k].p);
    for (int i = 0; i < nlocal; ++i)
      if (held_[i] < 0 && (atom->mask[i] & drained_[k].bit)) held_[i] = static_cast<int>(k);
  }
  f.held = held_.data();
  f.held_p = held_p_.data();
  f.nheld = static_cast<int>(held_p_.size());
  f.skin = neighbor->skin;
  f.host_rebuilt = neighbor->lastcall != host_lastcall_;
  host_lastcall_ = neighbor->lastcall;
  for (int d = 0; d < 3; ++d) {
    f.periodic[d] = domain->periodicity[d];
    f.period[d] = domain->prd[d];
  }
  if (domain->xperiodic || domain->yperiodic || domain->zperiodic) {
    xu_.resize(3 * static_cast<size_t>(nlocal));
    for (int i = 0; i < nlocal; ++i) domain->unmap(atom->x[i], atom->image[i], &xu_[3 * i]);
    f.xu = xu_.data();
  }
  for (Wall &w : walls_) {
    const double pos = w.fix->position();
    f.walls.push_back(PoreSP::Plane{w.fix->axis(), pos, pos - w.prev});
    f.wall_area.push_back(w.fix->area());
    if (w.drained) f.drained_walls.push_back(PoreSP::DrainedPlane{w.fix->axis(), pos, pressure_value(w.p)});
  }
  return f;
}

// Atoms without a reference state get their initial pressure (p_init) in COL_P; the
// core initialises the rest of their state.
void FixSPPorePressure::new_atom_pressures()
{
  const int nlocal = atom->nlocal;
  int any = PoreSP::any_new_particle(nlocal, PoreSP::group_flags(nlocal, atom->mask, groupbit, active_), store_);
  int anyall = 0;
  MPI_Allreduce(&any, &anyall, 1, MPI_INT, MPI_MAX, world);
  if (!anyall) return;
  std::vector<double> p(nlocal, p_init_.value);
  if (!p_init_.var.empty()) {
    const int iv = input->variable->find(const_cast<char *>(p_init_.var.c_str()));
    if (input->variable->atomstyle(iv)) input->variable->compute_atom(iv, igroup, p.data(), 1, 0);
    else p.assign(nlocal, input->variable->compute_equal(iv));
  }
  for (int i = 0; i < nlocal; ++i)
    if (active_[i] && store_[i][PoreSP::COL_S0] <= 0.0) store_[i][PoreSP::COL_P] = p[i];
}

void FixSPPorePressure::check(const PoreSP::Status &s)
{
  if (s.code == PoreSP::Status::OK) return;
  error->all(FLERR, PoreSP::error_text(s, update->ntimestep, update->dt * nevery_, nevery_, dt_fluid_).c_str());
}

// Each wall given to the fix carries the fluid's push (p_wall - p_ref) A itself.
void FixSPPorePressure::push_wall_pressures()
{
  const std::vector<double> &pw = core_->wall_pressure();
  const std::vector<double> &kw = core_->wall_stiffness();
  for (size_t k = 0; k < walls_.size() && k < pw.size(); ++k)
    walls_[k].fix->set_fluid_pressure(pw[k] - P_.p_ref, kw[k]);
}

void FixSPPorePressure::setup(int vflag)
{
  new_atom_pressures();
  PoreSPHostComm c(this);
  PoreSP::Frame f = frame();
  check(core_->prepare(f, store_, c));
  const std::string uw = scene_.start(P_, *core_, f, c, update->ntimestep, wall_samples(),
                                      (update->laststep - update->ntimestep) * update->dt);
  if (!uw.empty() && comm->me == 0) error->warning(FLERR, uw.c_str());
  push_wall_pressures();
  if (last_update_ < 0) last_update_ = update->ntimestep;
  ff_n_ = -1;
  apply_forces();
  t_fix_ = 0.0;
  nupd_run_ = 0;
  nrefresh0_ = core_->refreshes();
  t_run0_ = MPI_Wtime();
}

void FixSPPorePressure::post_force(int vflag)
{
  const double t0 = MPI_Wtime();
  if (update->ntimestep % nevery_ == 0 && update->ntimestep > last_update_) {
    new_atom_pressures();
    PoreSPHostComm c(this);
    PoreSP::Frame f = frame();
    check(core_->advance(f, store_, (update->ntimestep - last_update_) * update->dt, c));
    for (Wall &w : walls_) w.prev = w.fix->position();
    push_wall_pressures();
    last_update_ = update->ntimestep;
    ff_n_ = -1;
    ++nupd_run_;
  }
  apply_forces();
  t_fix_ += MPI_Wtime() - t0;
}

// Runs every step: a contiguous copy of the force columns, refreshed after each update
// and after every host rebuild (atoms are reordered only then), added in one flat loop.
void FixSPPorePressure::apply_forces()
{
  const int nlocal = atom->nlocal;
  if (ff_n_ != nlocal || ff_lastcall_ != neighbor->lastcall) {
    ff_.resize(3 * static_cast<size_t>(nlocal));
    for (int i = 0; i < nlocal; ++i)
      for (int d = 0; d < 3; ++d) ff_[3 * i + d] = store_[i][PoreSP::COL_FX + d];
    ff_lastcall_ = neighbor->lastcall;
    ff_n_ = nlocal;
  }
  double *fl = nlocal ? &atom->f[0][0] : NULL;
  // rows outside the group hold zero force
  for (size_t k = 0; k < 3 * static_cast<size_t>(nlocal); ++k) fl[k] += ff_[k];
}

// The fix's share of the run's wall time (the largest over the ranks), next to
// LIGGGHTS' own breakdown, which books fixes under "Other".
void FixSPPorePressure::post_run()
{
  const double trun = MPI_Wtime() - t_run0_;
  double loc[2] = {t_fix_, trun}, glob[2];
  MPI_Allreduce(loc, glob, 2, MPI_DOUBLE, MPI_MAX, world);
  if (glob[1] <= 0.0) return;
  log_line(PoreSP::run_time_lines(P_, *core_, nupd_run_, nrefresh0_, glob[0], glob[1], "LIGGGHTS").c_str());
  PoreSPHostComm c(this);
  // the late step-limit WARNING, the scene line (Pi, t_d, the run in t_d, B) and its
  // WARNING where a cheaper mode would do or the chosen limit mode misfits (sp_scene.h)
  for (const auto &m : scene_.after_run(P_, *core_, frame(), store_, c, rho_min_, update->dt, nevery_, dt_fluid_,
                                        update->ntimestep, wall_samples(), t_fix_)) {
    if (!m.first) log_line(m.second.c_str());
    else if (comm->me == 0) error->warning(FLERR, m.second.c_str());
  }
}

// the walls' positions and contact (effective) stresses: total stress less the fluid's
std::vector<PoreSP::WallSample> FixSPPorePressure::wall_samples()
{
  std::vector<PoreSP::WallSample> w;
  for (Wall &x : walls_)
    w.push_back(PoreSP::WallSample{x.fix->axis(), x.fix->position(), x.fix->compute_vector(2) - x.fix->compute_vector(5)});
  return w;
}

/* ---------------------------------------------------------------------- */
// Thermo: PoreSP::thermo_value (sp_adapter.h). Collective (the stats are reduced).
double FixSPPorePressure::compute_vector(int n)
{
  PoreSPHostComm c(this);
  PoreSP::Frame f;
  f.nlocal = atom->nlocal;
  f.active = PoreSP::group_flags(f.nlocal, atom->mask, groupbit, active_);
  const PoreSP::Stats s = core_ ? core_->stats(f, store_, c) : PoreSP::Stats();
  return PoreSP::thermo_value(s, core_ ? core_->body_volume() : 0.0, n);
}

/* ---------------------------------------------------------------------- */
// Per-atom storage follows the atoms (exchange) and goes into restart files.

void FixSPPorePressure::grow_arrays(int nmax)
{
  memory->grow(store_, nmax, NCOL, "sp/porepressure:store");
  array_atom = store_;
}

void FixSPPorePressure::copy_arrays(int i, int j, int) { PoreSP::copy_row(store_, i, j); }

void FixSPPorePressure::set_arrays(int i) { PoreSP::clear_row(store_, i); }

int FixSPPorePressure::pack_exchange(int i, double *buf) { return PoreSP::pack_row(store_, i, buf); }

int FixSPPorePressure::unpack_exchange(int nlocal, double *buf) { return PoreSP::unpack_row(store_, nlocal, buf); }

int FixSPPorePressure::pack_restart(int i, double *buf) { return PoreSP::pack_restart_row(store_, i, buf); }

void FixSPPorePressure::unpack_restart(int nlocal, int nth)
{
  PoreSP::unpack_restart_row(store_, nlocal, atom->extra[nlocal], nth);
}

int FixSPPorePressure::size_restart(int) { return PoreSP::RESTART_ROW; }
int FixSPPorePressure::maxsize_restart() { return PoreSP::RESTART_ROW; }

// The core's forward communication: rows of comm_width_ values of comm_data_. The
// values are scalars or displacements, so periodic images take them unshifted.
int FixSPPorePressure::pack_comm(int n, int *list, double *buf, int, int *)
{
  PoreSP::pack_strided(n, list, comm_data_, comm_width_, buf);
  return comm_width_;  // LIGGGHTS 3.8 (LAMMPS 2013) expects the values per atom here
}

void FixSPPorePressure::unpack_comm(int n, int first, double *buf)
{
  PoreSP::unpack_strided(n, first, buf, comm_data_, comm_width_);
}

// Global restart record: PoreSP::RestartRecord (sp_rows.h), the same on both hosts.
void FixSPPorePressure::write_restart(FILE *fp)
{
  std::vector<double> prev;
  for (const Wall &w : walls_) prev.push_back(w.prev);
  const std::vector<double> list =
      PoreSP::restart_record(P_, static_cast<double>(last_update_), nevery_, prev).pack();
  if (comm->me == 0) {
    const int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixSPPorePressure::restart(char *buf)
{
  const PoreSP::RestartRecord r = PoreSP::RestartRecord::unpack(reinterpret_cast<double *>(buf));
  P_.h = r.h;
  h_fixed_ = true;
  last_update_ = static_cast<bigint>(r.last_update);
  std::string warn;
  const std::string err = PoreSP::restart_mismatch(P_, r, &warn);
  if (!err.empty()) error->all(FLERR, err.c_str());
  if (!warn.empty() && comm->me == 0) error->warning(FLERR, warn.c_str());
  if (r.wall_prev.size() == walls_.size())
    for (size_t k = 0; k < walls_.size(); ++k) walls_[k].prev = r.wall_prev[k];
}

double FixSPPorePressure::memory_usage()
{
  return static_cast<double>(atom->nmax) * NCOL * sizeof(double) + (core_ ? core_->memory_bytes() : 0.0);
}
