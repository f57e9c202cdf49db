/* PORE_SP package for LAMMPS: fix sp/wall/servo (see doc/fix_sp_wall_servo.md).

   Per DEM step:
     initial_integrate  the wall moves: x_w += v dt, with v the prescribed velocity
                        (evaluated now) or the servo velocity found in the previous
                        post_force; together with the particles' position update, so
                        the forces of this step see the new wall
     post_force         Hertz + damping contact on every owned particle of the group
                        (sp_wall.h), summed over ranks with MPI_Allreduce; the servo
                        evaluates the target and sets the velocity of the next step
   Thermo at step n therefore reports the position, force and stress of the same
   configuration. The wall state is identical on all ranks (rank 0's servo velocity is
   broadcast), and it goes into restart files.

   The LIGGGHTS adapter (../fix_sp_wall_servo.cpp) with two differences: the contact
   material comes from the keywords E and nu, required here, because LAMMPS keeps the
   particles' material in the pair style's coefficients (no property/global fixes), and
   error messages go through the std::string overloads of Error (compat/fmt). */

#include "fix_sp_wall_servo.h"
#include "sp_ieee.h"
#include "sp_args.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include "sp_wall.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// automatic servo: fraction of the force error removed per step (sp_wall.h)
const double AUTO_ALPHA = 0.5;
// automatic vmax: the wall travels at most this fraction of the smallest radius per step
const double AUTO_VMAX_FRACTION = 1.0e-3;
}

/* ---------------------------------------------------------------------- */

FixSPWallServo::FixSPWallServo(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg),
      axis_(-1), side_(0), x0_(0.0), mode_(MODE_FIXED),
      Ew_(0.0), nuw_(0.0), Ew_set_(false), nuw_set_(false),
      beta_(0.1), gain_(0.0), vmax_(0.0), alpha_(AUTO_ALPHA), integral_(0.0),
      Estar_(0.0), rmin_(0.0), xw_(0.0), vw_(0.0), vnext_(0.0), fluid_p_(0.0), fluid_k_(0.0), vint_(0.0)
{
  if (!atom->radius_flag || !atom->rmass_flag)
    fail("Fix sp/wall/servo requires an atom style with per-particle radius and "
                      "mass (atom_style sphere)");

  target_.value = 0.0; target_.ivar = -1;
  area_.value = 0.0; area_.ivar = -1;
  bool have_face = false, have_pos = false, have_stress = false, have_vel = false;
  char msg[512];

  int iarg = 3;
  while (iarg < narg) {
    const char *kw = arg[iarg];
    if (iarg + 1 >= narg) {
      snprintf(msg, sizeof(msg), "Fix sp/wall/servo: keyword '%s' needs a value", kw);
      fail(msg);
    }
    const char *val = arg[iarg + 1];
    if (strcmp(kw, "face") == 0) {
      static const char *faces[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
      int f = -1;
      for (int k = 0; k < 6; ++k)
        if (strcmp(val, faces[k]) == 0) f = k;
      if (f < 0) {
        snprintf(msg, sizeof(msg),
                 "Fix sp/wall/servo: face '%s' unknown (xlo, xhi, ylo, yhi, zlo or zhi)", val);
        fail(msg);
      }
      axis_ = f / 2;
      side_ = (f % 2 == 0) ? 1 : -1;
      have_face = true;
    } else if (strcmp(kw, "position") == 0) {
      x0_ = number(kw, val);
      have_pos = true;
    } else if (strcmp(kw, "stress") == 0) {
      parse_value(kw, val, target_);
      have_stress = true;
    } else if (strcmp(kw, "velocity") == 0) {
      parse_value(kw, val, target_);
      have_vel = true;
    } else if (strcmp(kw, "area") == 0) {
      parse_value(kw, val, area_);
      if (area_.var.empty() && !(area_.value > 0.0)) {
        snprintf(msg, sizeof(msg), "Fix sp/wall/servo: area = %s must be > 0", val);
        fail(msg);
      }
    } else if (strcmp(kw, "E") == 0) {
      Ew_ = number(kw, val);
      if (!(Ew_ > 0.0)) {
        snprintf(msg, sizeof(msg), "Fix sp/wall/servo: E = %s must be > 0", val);
        fail(msg);
      }
      Ew_set_ = true;
    } else if (strcmp(kw, "nu") == 0) {
      nuw_ = number(kw, val);
      if (!(nuw_ > -1.0 && nuw_ < 0.5)) {
        snprintf(msg, sizeof(msg), "Fix sp/wall/servo: nu = %s must lie in (-1, 0.5)", val);
        fail(msg);
      }
      nuw_set_ = true;
    } else if (strcmp(kw, "damping") == 0) {
      beta_ = number(kw, val);
      if (beta_ < 0.0) {
        snprintf(msg, sizeof(msg), "Fix sp/wall/servo: damping = %s must be >= 0", val);
        fail(msg);
      }
    } else if (strcmp(kw, "gain") == 0) {
      if (strcmp(val, "auto") == 0) gain_ = 0.0;
      else {
        gain_ = number(kw, val);
        if (!(gain_ > 0.0)) {
          snprintf(msg, sizeof(msg), "Fix sp/wall/servo: gain = %s must be > 0 (or auto)", val);
          fail(msg);
        }
      }
    } else if (strcmp(kw, "vmax") == 0) {
      if (strcmp(val, "auto") == 0) vmax_ = 0.0;
      else {
        vmax_ = number(kw, val);
        if (!(vmax_ > 0.0)) {
          snprintf(msg, sizeof(msg), "Fix sp/wall/servo: vmax = %s must be > 0 (or auto)", val);
          fail(msg);
        }
      }
    } else if (strcmp(kw, "integral") == 0) {
      integral_ = number(kw, val);
      if (!(integral_ >= 0.0 && integral_ < 1.0)) {
        snprintf(msg, sizeof(msg), "Fix sp/wall/servo: integral = %s must lie in [0, 1)", val);
        fail(msg);
      }
    } else {
      snprintf(msg, sizeof(msg), "Fix sp/wall/servo: unknown keyword '%s'", kw);
      fail(msg);
    }
    iarg += 2;
  }
  if (!have_face) fail("Fix sp/wall/servo: keyword 'face' is required");
  if (!have_pos) fail("Fix sp/wall/servo: keyword 'position' is required");
  // LAMMPS keeps the particles' material inside the pair style's coefficients, out of
  // a fix's reach, so the contact material is part of the wall's command
  if (!Ew_set_ || !nuw_set_)
    fail(std::string("Fix sp/wall/servo: on LAMMPS the keywords 'E' and 'nu' are required (Young's modulus "
                     "and Poisson ratio of particles and wall; missing: ") +
         (!Ew_set_ && !nuw_set_ ? "E, nu" : (!Ew_set_ ? "E" : "nu")) + ")");
  if (have_stress && have_vel)
    fail("Fix sp/wall/servo: give either 'stress' or 'velocity', not both");
  mode_ = have_stress ? MODE_STRESS : (have_vel ? MODE_VELOCITY : MODE_FIXED);
  if (domain->periodicity[axis_]) {
    snprintf(msg, sizeof(msg), "Fix sp/wall/servo: face %s%s lies on a periodic axis",
             axis_ == 0 ? "x" : (axis_ == 1 ? "y" : "z"), side_ > 0 ? "lo" : "hi");
    fail(msg);
  }
  if (domain->dimension == 2 && axis_ == 2)
    fail("Fix sp/wall/servo: face zlo/zhi in a 2d simulation");

  xw_ = x0_;
  vw_ = (mode_ == MODE_VELOCITY && target_.var.empty()) ? target_.value : 0.0;
  for (int k = 0; k < NOUT; ++k) out_[k] = 0.0;
  out_[OUT_POSITION] = xw_;

  restart_global = 1;
  vector_flag = 1;
  size_vector = NOUT;
  global_freq = 1;
  extvector = 0;
}

int FixSPWallServo::setmask()
{
  return INITIAL_INTEGRATE | POST_FORCE;
}

/* ---------------------------------------------------------------------- */
// Error::all with the message as std::string (the char-array overload is fmt's template)
void FixSPWallServo::fail(const std::string &msg)
{
  error->all(FLERR, msg);
}

// Parse a number and name the keyword when it is not one.
double FixSPWallServo::number(const char *kw, const char *val)
{
  double v = 0.0;
  if (!PoreSP::parse_number(val, v)) {
    char msg[512];
    snprintf(msg, sizeof(msg), "Fix sp/wall/servo: keyword '%s' expects a number, got '%s'", kw, val);
    fail(msg);
  }
  return v;
}

void FixSPWallServo::parse_value(const char *kw, const char *val, Value &v)
{
  v.ivar = -1;
  if (strncmp(val, "v_", 2) == 0) {
    v.var = val + 2;
    v.value = 0.0;
    if (v.var.empty()) {
      char msg[512];
      snprintf(msg, sizeof(msg), "Fix sp/wall/servo: keyword '%s': empty variable name '%s'", kw, val);
      fail(msg);
    }
  } else {
    v.var.clear();
    v.value = number(kw, val);
  }
}

// Variables may be defined after the fix; they are looked up (and their style
// checked) at every init().
void FixSPWallServo::bind_variable(const char *kw, Value &v)
{
  if (v.var.empty()) return;
  v.ivar = input->variable->find(v.var.c_str());
  char msg[512];
  if (v.ivar < 0) {
    snprintf(msg, sizeof(msg), "Fix sp/wall/servo: keyword '%s': variable v_%s does not exist", kw,
             v.var.c_str());
    fail(msg);
  }
  if (!input->variable->equalstyle(v.ivar)) {
    snprintf(msg, sizeof(msg), "Fix sp/wall/servo: keyword '%s': variable v_%s is not equal-style", kw,
             v.var.c_str());
    fail(msg);
  }
}

double FixSPWallServo::eval(Value &v)
{
  if (v.var.empty()) return v.value;
  modify->clearstep_compute();
  const double r = input->variable->compute_equal(v.ivar);
  modify->addstep_compute(update->ntimestep + 1);
  return r;
}

// Area for stress = F / A: the keyword's value, else the current box cross-section
// perpendicular to the wall axis.
double FixSPWallServo::area()
{
  if (!area_.var.empty() || area_.value > 0.0) {
    const double a = eval(area_);
    if (!(a > 0.0)) {
      char msg[512];
      snprintf(msg, sizeof(msg), "Fix sp/wall/servo: area v_%s = %g must be > 0", area_.var.c_str(), a);
      fail(msg);
    }
    return a;
  }
  if (domain->dimension == 2) return domain->prd[1 - axis_];  // length per unit depth
  return domain->prd[(axis_ + 1) % 3] * domain->prd[(axis_ + 2) % 3];
}

double FixSPWallServo::vmax_in_use() const
{
  if (vmax_ > 0.0) return vmax_;
  return AUTO_VMAX_FRACTION * rmin_ / update->dt;
}

/* ---------------------------------------------------------------------- */

void FixSPWallServo::init()
{
  bind_variable(mode_ == MODE_STRESS ? "stress" : "velocity", target_);
  bind_variable("area", area_);

  // One material for particles and wall: 1/E* = 2 (1 - nu^2)/E (Johnson 1985, eq. 4.22
  // with both sides alike), the LIGGGHTS default when the wall takes the particle's.
  Estar_ = PoreSP::effective_modulus(Ew_, nuw_, Ew_, nuw_);
}

// Smallest radius of the group, for the automatic vmax (collective). 0 if the group
// is empty; then it is looked for again each step until particles appear (insertion).
void FixSPWallServo::find_rmin()
{
  double rmin = 1.0e300;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && atom->radius[i] > 0.0 && atom->radius[i] < rmin)
      rmin = atom->radius[i];
  MPI_Allreduce(&rmin, &rmin_, 1, MPI_DOUBLE, MPI_MIN, world);
  if (rmin_ >= 1.0e300) rmin_ = 0.0;
}

void FixSPWallServo::setup(int vflag)
{
  find_rmin();
  if (mode_ == MODE_VELOCITY) vw_ = eval(target_);
  post_force(vflag);
}

// Move the wall with the particles, before this step's forces.
void FixSPWallServo::initial_integrate(int vflag)
{
  if (mode_ == MODE_VELOCITY) vw_ = eval(target_);
  else if (mode_ == MODE_STRESS) vw_ = vnext_;
  else vw_ = 0.0;
  xw_ += vw_ * update->dt;
}

void FixSPWallServo::post_force(int vflag)
{
  wall_forces();
}

// Contact forces on the owned particles of the group, the global sums, and the
// servo velocity for the next step.
void FixSPWallServo::wall_forces()
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int a = axis_;
  // sums: force on the wall (compression +), stiffness K, damping C, contacts
  double loc[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    // distance from the wall along its normal (which points into the particles)
    const double d = side_ * (x[i][a] - xw_);
    const double delta = radius[i] - d;
    if (!(delta > 0.0)) continue;
    const double vn = side_ * (v[i][a] - vw_);  // rate of separation
    const PoreSP::PlaneContact c =
        PoreSP::hertz_plane(Estar_, radius[i], rmass[i], delta, vn, beta_);
    f[i][a] += side_ * c.fn;
    loc[0] += c.fn;
    loc[1] += c.kn;
    loc[2] += c.damp;
    loc[3] += 1.0;
  }
  double glob[4];
  MPI_Allreduce(loc, glob, 4, MPI_DOUBLE, MPI_SUM, world);

  // the wall feels the pore fluid's push directly (a wall given to fix sp/porepressure):
  // the contacts carry the effective stress, contacts + fluid the total
  const double A = area();
  const double Fw = glob[0] + fluid_p_ * A;
  out_[OUT_POSITION] = xw_;
  out_[OUT_FORCE] = Fw;
  out_[OUT_STRESS] = Fw / A;
  out_[OUT_FLUID] = fluid_p_;
  out_[OUT_VELOCITY] = vw_;
  out_[OUT_NCONTACT] = glob[3];

  if (!std::isfinite(Fw)) {
    char msg[512];
    snprintf(msg, sizeof(msg), "Fix sp/wall/servo: non-finite wall force at step " BIGINT_FORMAT,
             update->ntimestep);
    fail(msg);
  }

  if (mode_ == MODE_STRESS) {
    const double Ft = eval(target_) * A;
    if (vmax_ <= 0.0 && rmin_ <= 0.0) find_rmin();
    // opening moves a lo face to -axis, a hi face to +axis
    // the fluid's stiffness counts with the contacts' (set by fix sp/porepressure)
    double vn = PoreSP::servo_velocity(Fw, Ft, -side_, gain_, glob[1] + fluid_k_ * A, glob[2], update->dt,
                                       alpha_, vmax_in_use());
    vn = PoreSP::servo_integral(vn, vint_, integral_, glob[1] + glob[2] > 0.0, vmax_in_use());
    // one wall on every rank, bit for bit
    MPI_Bcast(&vn, 1, MPI_DOUBLE, 0, world);
    vnext_ = vn;
  }
}

double FixSPWallServo::compute_vector(int n)
{
  return out_[n];
}

/* ---------------------------------------------------------------------- */
// Global restart: wall position, velocity of the last step, servo velocity of the next,
// the pore pressure on the wall and its fluid stiffness (the wall's setup servos on them
// before the fluid's fix has run its own).

void FixSPWallServo::write_restart(FILE *fp)
{
  double list[6] = {xw_, vw_, vnext_, fluid_p_, fluid_k_, vint_};
  if (comm->me == 0) {
    int size = 6 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 6, fp);
  }
}

void FixSPWallServo::restart(char *buf)
{
  const double *list = reinterpret_cast<const double *>(buf);
  xw_ = list[0];
  vw_ = list[1];
  vnext_ = list[2];
  fluid_p_ = list[3];
  fluid_k_ = list[4];
  vint_ = list[5];
  out_[OUT_POSITION] = xw_;
}

// Variable::data (each variable's formula strings) is private in LAMMPS too; standard
// C++ lets an explicit template instantiation name a private member, and the friend
// defined there hands out the member pointer (as the driver does for Modify::fix_map).
namespace {
typedef char ***Variable::*VarDataPtr;
struct VarDataTag {
  friend VarDataPtr var_data_ptr(VarDataTag);
};
template <VarDataPtr P> struct VarDataRobber {
  friend VarDataPtr var_data_ptr(VarDataTag) { return P; }
};
template struct VarDataRobber<&Variable::data>;
}  // namespace

bool FixSPWallServo::target_mentions(const char *text) const
{
  if (target_.var.empty() || mode_ != MODE_STRESS) return false;
  const int iv = input->variable->find(target_.var.c_str());
  if (iv < 0) return false;
  char ***data = input->variable->*var_data_ptr(VarDataTag());
  return data && data[iv] && data[iv][0] && strstr(data[iv][0], text) != nullptr;
}
