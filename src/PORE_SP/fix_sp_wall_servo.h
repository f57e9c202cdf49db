/* PORE_SP package for LIGGGHTS: fix sp/wall/servo.
   One planar, axis-aligned, frictionless Hertz wall, fixed, moving at a prescribed
   velocity, or servo-controlled to a target normal stress. Physics in sp_wall.h
   (host-independent); this class is the LIGGGHTS adapter: parsing, variables, MPI
   sums, restart, output. Documentation: doc/fix_sp_wall_servo.md */

#ifdef FIX_CLASS

FixStyle(sp/wall/servo,FixSPWallServo)

#else

#ifndef LMP_FIX_SP_WALL_SERVO_H
#define LMP_FIX_SP_WALL_SERVO_H

#include <string>
#include <vector>

#include "fix.h"

namespace LAMMPS_NS {

class FixSPWallServo : public Fix {
 public:
  // global vector (thermo: f_ID[k+1])
  enum Output {
    OUT_POSITION = 0,  // wall coordinate [m]
    OUT_FORCE,         // normal force on the wall, compression positive [N]
    OUT_STRESS,        // force / area [Pa]
    OUT_VELOCITY,      // wall velocity over the last step [m/s]
    OUT_NCONTACT,      // particles touching the wall
    OUT_FLUID,         // pore pressure on the wall - p_ref (set by fix sp/porepressure) [Pa]
    NOUT
  };

  FixSPWallServo(class LAMMPS *, int, char **);
  ~FixSPWallServo() {}
  int setmask();
  void init();
  void setup(int);
  void initial_integrate(int);
  void post_force(int);
  double compute_vector(int);
  void write_restart(FILE *);
  void restart(char *);

  // for fix sp/porepressure: the plane it mirrors, the area its face load acts on, and
  // the pore pressure on the wall (above p_ref), which the wall adds to its contact force
  int axis() const { return axis_; }
  double position() const { return xw_; }
  double area();
  // and its undrained stiffness per area [Pa/m], which the servo adds to its contacts'
  void set_fluid_pressure(double p, double k_per_area)
  {
    fluid_p_ = p;
    fluid_k_ = k_per_area;
  }
  // whether the target is a variable whose formula contains text (fix sp/porepressure
  // warns when a target reads its pressure)
  bool target_mentions(const char *text) const;

 private:
  enum Mode { MODE_FIXED = 0, MODE_STRESS, MODE_VELOCITY };
  // a deck value: a number or an equal-style variable v_name
  struct Value {
    double value;
    std::string var;  // empty: constant
    int ivar;
  };

  // ---- user parameters ----
  int axis_;          // 0 x, 1 y, 2 z
  int side_;          // +1: lo face (pushes particles to +axis), -1: hi face
  double x0_;
  Mode mode_;
  Value target_;      // stress [Pa] or velocity [m/s]
  Value area_;        // [m^2]; area_.value <= 0 and no var: box cross-section
  double Ew_, nuw_;   // wall material; <= -1 (unset): the particle's own
  bool Ew_set_, nuw_set_;
  double beta_;       // damping, fraction of critical
  double gain_;       // <= 0: automatic law
  double vmax_;       // <= 0: automatic, 1e-3 r_min / dt
  double alpha_;      // relaxation factor of the automatic law
  double integral_;   // integral share per step (0: proportional only)

  // ---- derived ----
  std::vector<double> Estar_;  // per atom type (index = type)
  double rmin_;

  // ---- state ----
  double xw_;         // wall coordinate
  double vw_;         // velocity over the current step
  double vnext_;      // servo velocity for the next step
  double fluid_p_;    // pore pressure on the wall above p_ref [Pa]
  double fluid_k_;    // its undrained stiffness per area [Pa/m]
  double vint_;       // integral part of the servo velocity [m/s]
  double out_[NOUT];

  double number(const char *kw, const char *val);
  void parse_value(const char *kw, const char *val, Value &v);
  void bind_variable(const char *kw, Value &v);
  double eval(Value &v);
  double vmax_in_use() const;
  void find_rmin();
  void wall_forces();
};

}  // namespace LAMMPS_NS

#endif
#endif
