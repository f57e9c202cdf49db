/* PORE_SP package: host-independent kernels of fix sp/wall/servo.
   Hertz sphere-plane contact with viscous normal damping, and the servo law that
   moves a stress-controlled wall. Only <cmath>; every function is pure, so the unit
   test (unittest/servowall/test_sp_wall.cpp) calls them without a simulation.
   Documentation: doc/fix_sp_wall_servo.md */

#ifndef PORESP_SP_WALL_H
#define PORESP_SP_WALL_H

#include <cmath>

namespace PoreSP {

// Effective modulus of a sphere (E1, nu1) on a plane (E2, nu2):
//   1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2     (Johnson 1985, eq. 4.22)
inline double effective_modulus(double E1, double nu1, double E2, double nu2)
{
  return 1.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
}

struct PlaneContact {
  double fn;         // normal force on the particle, >= 0 (pushes it away from the wall) [N]
  double f_elastic;  // Hertz part 4/3 E* sqrt(r) delta^1.5 [N]
  double kn;         // tangent stiffness dF/d(delta) = 2 E* sqrt(r delta) [N/m]
  double damp;       // damping coefficient c = 2 beta sqrt(kn m) [N s/m]
};

// Hertz sphere (radius r, mass m) on a rigid-or-elastic plane, overlap delta > 0,
// vn = rate of separation (relative normal velocity along the wall normal that
// points into the particle; > 0 when the particle moves away from the wall).
//   F_el = 4/3 E* sqrt(r) delta^{3/2}                          (Hertz)
//   F    = F_el - c vn,   c = 2 beta sqrt(kn m),  kn = 2 E* sqrt(r delta)
// beta is the fraction of critical damping of the linearised contact. A wall cannot
// pull: F is clamped at 0 when the damping term would make it tensile.
// delta <= 0 gives an all-zero contact.
inline PlaneContact hertz_plane(double Estar, double r, double m, double delta, double vn,
                                double beta)
{
  PlaneContact c = {0.0, 0.0, 0.0, 0.0};
  if (!(delta > 0.0)) return c;
  const double sr = std::sqrt(r * delta);
  c.f_elastic = 4.0 / 3.0 * Estar * sr * delta;   // = 4/3 E* sqrt(r) delta^1.5
  c.kn = 2.0 * Estar * sr;
  c.damp = 2.0 * beta * std::sqrt(c.kn * m);
  const double f = c.f_elastic - c.damp * vn;
  c.fn = f > 0.0 ? f : 0.0;
  return c;
}

// Overlap of a sphere of radius r carrying load F on a plane (inverse of Hertz):
//   delta = (3 F / (4 E* sqrt(r)))^{2/3}
inline double hertz_plane_overlap(double Estar, double r, double F)
{
  if (!(F > 0.0)) return 0.0;
  return std::pow(3.0 * F / (4.0 * Estar * std::sqrt(r)), 2.0 / 3.0);
}

// Servo velocity of a stress-controlled wall along its axis.
//   F        measured compressive normal force on the wall (elastic + damping) [N]
//   Ft       target force S*A [N]
//   opening  +1 if opening the wall means moving towards +axis (hi faces), -1 for lo
//   gain     g [m/s per unit relative force error]; g <= 0 selects the automatic law
//   K        sum of the contact tangent stiffnesses kn on the wall [N/m]
//   C        sum of the contact damping coefficients c on the wall [N s/m]
//   dt       time step [s]; alpha relaxation factor of the automatic law, 0 < alpha < 1
//   vmax     |v| limit [m/s]
// A wall velocity v held over one step changes the wall force by about
// -(K dt + C) v through the wall contacts alone (elastic overlap K v dt, damping C v),
// with the particles behind them not yet moving. Hence
//   automatic:  v = opening * alpha (F - Ft) / (K dt + C)
//     removes the fraction alpha of the force error per step and never overshoots
//     (the specimen behind the wall contacts is softer than they are);
//   fixed gain: v = opening * g (F - Ft) / max(|Ft|, tiny)
//     as asked, but capped at |v| <= |F - Ft| / (K dt + C) (alpha = 1), the limit
//     beyond which the discrete loop overshoots and can go unstable.
// With no contact (K = C = 0) the fixed-gain law applies as is; the automatic law
// closes or opens at vmax. Too much force opens the wall, too little closes it;
// always |v| <= vmax.
inline double servo_velocity(double F, double Ft, int opening, double gain, double K,
                             double C, double dt, double alpha, double vmax)
{
  const double tiny = 1.0e-300;
  const double err = F - Ft;
  const double imp = K * dt + C;  // wall-contact impedance [N s/m]
  double v;
  if (gain > 0.0) {
    const double ref = std::fabs(Ft) > tiny ? std::fabs(Ft) : tiny;
    v = gain * (err / ref);
    if (imp > 0.0) {
      const double cap = std::fabs(err) / imp;
      if (v > cap) v = cap;
      if (v < -cap) v = -cap;
    }
  } else if (imp > 0.0) {
    v = alpha * err / imp;
  } else {
    v = err > 0.0 ? vmax : (err < 0.0 ? -vmax : 0.0);
  }
  if (v > vmax) v = vmax;
  if (v < -vmax) v = -vmax;
  if (v != v) v = 0.0;  // NaN force: hold the wall (the fix reports it)
  return opening * v;
}

// Integral part of the servo: a wall that must keep moving to hold its stress (a
// consolidating or creeping specimen) lags by v (K dt + C) / alpha under the proportional
// law alone; vint accumulates the share `ki` of the proportional velocity vp per step
// while the wall has contacts (no wind-up in free flight), and the wall moves at
// vp + vint, both within vmax. ki = 0 returns vp.
inline double servo_integral(double vp, double &vint, double ki, bool in_contact, double vmax)
{
  if (!(ki > 0.0)) return vp;
  if (in_contact) vint += ki * vp;
  if (vint > vmax) vint = vmax;
  if (vint < -vmax) vint = -vmax;
  double v = vp + vint;
  if (v > vmax) v = vmax;
  if (v < -vmax) v = -vmax;
  return v;
}

}  // namespace PoreSP

#endif
