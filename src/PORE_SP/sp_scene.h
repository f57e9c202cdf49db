// sp_scene.h - the numbers that decide which model a scene needs, host-independent.
//
// After each run the fix logs the drainage length L it found (sp_update.h:
// drainage_length), the diffusion (consolidation) time t_d = L^2 (S_s + alpha^2/M)/kappa
// with the skeleton's modulus M (K_d if given, else from the walls; without either t_d is
// the rigid-skeleton lower bound L^2 S_s/kappa), the loading number
// Pi = erate t_d (erate from the walls' travel; PHYSICS.md section 7), the run time in
// units of t_d, Skempton's B and the undrained stiffening K_u/K_d (when K_d is given),
// and warns when the scene sits far inside a limit that a cheaper mode models, or
// outside the limit the chosen mode assumes.
#ifndef PORESP_SP_SCENE_H
#define PORESP_SP_SCENE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sp_poro.h"
#include "sp_update.h"

namespace PoreSP {

// A wall of the fix at one instant: its axis, position and the stress its contacts carry
// (the effective stress there; compression positive) [Pa].
struct WallSample {
  int axis;
  double pos, stress;
};

// From two snapshots of the fix's walls (same walls, same order) over a time t: the
// largest axial strain rate of the sample (for each axis with walls on both sides, the
// change of their separation over the first one and t; 0 when no pair moved), and the
// skeleton's tangent modulus along the most strained axis, -d(sigma')/d(eps) of the
// pair's mean contact stress (NaN where it cannot be told: no pair, no strain, or the
// contacts unloaded while the sample shortened).
inline void wall_scene(const std::vector<WallSample> &w0, const std::vector<WallSample> &w1, double t, double *erate,
                       double *M)
{
  *erate = 0.0;
  *M = NAN;
  if (!(t > 0.0) || w0.size() != w1.size()) return;
  double emax = 0.0;
  for (int a = 0; a < 3; ++a) {
    int lo = -1, hi = -1;
    for (size_t k = 0; k < w0.size(); ++k) {
      if (w0[k].axis != a) continue;
      if (lo < 0 || w0[k].pos < w0[lo].pos) lo = static_cast<int>(k);
      if (hi < 0 || w0[k].pos > w0[hi].pos) hi = static_cast<int>(k);
    }
    if (lo < 0 || lo == hi) continue;
    const double s0 = w0[hi].pos - w0[lo].pos, s1 = w1[hi].pos - w1[lo].pos;
    if (!(s0 > 0.0)) continue;
    const double eps = (s1 - s0) / s0;  // extension positive
    *erate = std::max(*erate, std::fabs(eps) / t);
    if (std::fabs(eps) > emax && std::fabs(eps) > 1e-9) {
      emax = std::fabs(eps);
      const double ds = 0.5 * (w1[hi].stress - w0[hi].stress + w1[lo].stress - w0[lo].stress);
      *M = (-ds / eps > 0.0) ? -ds / eps : NAN;
    }
  }
}

struct Scene {
  double L = 0.0;          // drainage length [m]
  bool sealed = false;     // no drained boundary (L: half the body's extent)
  double erate = 0.0;      // loading strain rate [1/s] (0: no wall pair moved)
  double M = NAN;          // skeleton modulus from the walls [Pa] (NaN: unknown; Kd if given)
  double t_run = 0.0;      // simulated time of the run [s]
  double diffusion_share = 0.0;  // share of the fix's time spent in the diffusion sub-cycles
};

struct SceneReport {
  double Ss = 0, kappa = 0, td = 0, Pi = 0, B = NAN, stiffening = NAN;
  std::string line;     // for the log
  std::string warning;  // empty, or a WARNING text
};

inline SceneReport scene_report(const Params &P, const Scene &s)
{
  SceneReport r;
  r.Ss = P.storage(P.n0);
  r.kappa = P.mobility(P.n0);
  // the skeleton's compliance stores fluid as the pores shrink: with water and a soft
  // skeleton it, not S_s, sets the consolidation time (Terzaghi: c_v = kappa M)
  const double M = std::isfinite(P.Kd) ? P.Kd : s.M;
  const double store = r.Ss + (std::isfinite(M) && M > 0.0 ? P.alpha * P.alpha / M : 0.0);
  r.td = (r.kappa > 0.0) ? s.L * s.L * store / r.kappa : INFINITY;
  r.Pi = s.erate * r.td;
  const double trel = (r.td > 0.0) ? s.t_run / r.td : INFINITY;  // run time / t_d
  char b[160] = "B and K_u/K_d need Kd";
  if (std::isfinite(P.Kd)) {
    r.B = skempton_B(P.Kd, P.Kf, P.Ks, P.n0);
    r.stiffening = 1.0 + P.alpha * P.alpha / (r.Ss * P.Kd);
    snprintf(b, sizeof(b), "Skempton B = %.3g, undrained stiffening K_u/K_d = %.3g", r.B, r.stiffening);
  }
  const char *mode = P.mode == MODE_COUPLED ? "coupled" : P.mode == MODE_UNDRAINED ? "undrained" : "drained";
  char pi[96];
  if (s.erate > 0.0) snprintf(pi, sizeof(pi), "Pi = erate t_d = %.3g (erate %.3g 1/s from the walls)", r.Pi, s.erate);
  else snprintf(pi, sizeof(pi), "Pi: no wall pair moved");
  char mod[96];
  if (std::isfinite(P.Kd)) snprintf(mod, sizeof(mod), "M = Kd = %.3g Pa", P.Kd);
  else if (std::isfinite(s.M)) snprintf(mod, sizeof(mod), "skeleton modulus M = %.3g Pa from the walls", s.M);
  else snprintf(mod, sizeof(mod), "skeleton modulus unknown (give Kd): t_d is a lower bound");
  char msg[768];
  snprintf(msg, sizeof(msg),
           "Fix sp/porepressure: scene (mode %s): drainage length L = %.4g m (%s), diffusion time t_d = L^2 (S_s + "
           "alpha^2/M)/kappa = %.4g s (%s), run = %.3g t_d, %s; %s; diffusion %.0f%% of the fix's time",
           mode, s.L, s.sealed ? "sealed: half the body's extent" : "to the nearest drained boundary", r.td, mod, trel,
           pi, b, 100.0 * s.diffusion_share);
  r.line = msg;
  // limits: undrained when the run is far shorter than t_d (nothing drains), drained when
  // it is far longer and the loading slow (the pressure follows the boundary at once)
  const bool undrained = trel < 0.01;
  const bool drained = !s.sealed && std::isfinite(M) && trel > 100.0 && r.Pi < 0.01;
  if (P.mode == MODE_COUPLED && (undrained || drained)) {
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: the scene is %s (run = %.3g t_d%s%s): mode %s gives the same without the diffusion "
             "sub-cycles, %.0f%% of this fix's time",
             undrained ? "undrained" : "drained", trel, drained ? ", " : "", drained ? pi : "",
             undrained ? "undrained" : "drained", 100.0 * s.diffusion_share);
    r.warning = msg;
  } else if (P.mode == MODE_UNDRAINED && trel > 0.1) {
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: mode undrained, but the run lasts %.3g t_d: the fluid %s meanwhile; use mode coupled",
             trel, s.sealed ? "evens out pressures inside the body" : "drains");
    r.warning = msg;
  } else if (P.mode == MODE_DRAINED && (trel < 10.0 || r.Pi > 0.1)) {
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: mode drained, but the run lasts only %.3g t_d (%s): the pore pressure lags the "
             "boundary; use mode coupled",
             trel, pi);
    r.warning = msg;
  }
  return r;
}

// The undrained step limit again with the smallest S_s a run left (the porosity falls as
// a sample compacts): the WARNING text when the DEM step x every (within the limit at
// init, dt_init) now exceeds it, else "". Mode drained has no fluid stiffness.
inline std::string late_step_warning(const Params &P, double rho, double Ss_min, double dt_every, double dt_init,
                                     int every)
{
  if (P.mode == MODE_DRAINED) return std::string();
  const double dtf = fluid_stable_dt(P.h, rho, P.alpha, Ss_min);
  if (!(dt_every > dtf && dt_every <= dt_init)) return std::string();
  char msg[320];
  snprintf(msg, sizeof(msg), "Fix sp/porepressure: the porosity fell during the run (smallest S_s %g 1/Pa): the "
           "undrained limit is now %g s, below the DEM step x every %g s; use timestep <= %g", Ss_min, dtf, dt_every,
           dtf / every);
  return msg;
}

// The kernel length at the fix's first init: h from the deck (h_abs, when h_over_d <= 0)
// or h_over_d x the mean diameter of the group (sum_d / count over all ranks). error is
// set when h_over_d finds no particle; warning when h is below 1.15 mean diameters, where
// a kernel holds too few neighbours in a random pack and the surface detection mistakes
// interior grains for surface ones (measured at h/d = 1.0).
struct KernelLength {
  double h = 0.0;
  std::string error, warning;
};
inline KernelLength kernel_length(double h_over_d, double h_abs, double sum_d, double count)
{
  KernelLength k;
  if (h_over_d > 0.0) {
    if (count == 0.0) {
      k.error = "Fix sp/porepressure: h_over_d needs particles in the fix group at the first run (or give h in "
                "length units)";
      return k;
    }
    k.h = h_over_d * sum_d / count;
  } else {
    k.h = h_abs;
  }
  if (count > 0.0 && k.h < 1.15 * sum_d / count) {
    char msg[256];
    snprintf(msg, sizeof(msg), "Fix sp/porepressure: h = %g is %.2f mean diameters; below 1.2 the surface "
             "detection and the kernel sums are unreliable on a random pack", k.h, k.h * count / sum_d);
    k.warning = msg;
  }
  return k;
}

// The undrained stability limit (P5) at init, from the lightest grain material (density
// rho): the limit on dt x every, the log line, and the WARNING text when the deck's step
// x every exceeds it ("" otherwise; mode drained adds no fluid stiffness).
struct StepLimit {
  double dt_fluid;
  std::string line, warning;
};
inline StepLimit step_limit(const Params &P, double rho, double dt, int every)
{
  StepLimit r;
  const double Ss = P.storage(P.n0);
  r.dt_fluid = fluid_stable_dt(P.h, rho, P.alpha, Ss);
  const double D = P.mobility(P.n0) / Ss;
  char msg[512];
  snprintf(msg, sizeof(msg),
           "Fix sp/porepressure: h = %g, diffusivity D = %g m^2/s, diffusion time h^2/D = %g s, coupling interval "
           "%d x %g s; alpha = %g, undrained stiffening alpha^2/S_s = %g Pa allows a DEM step of about %g s",
           P.h, D, P.h * P.h / D, every, dt, P.alpha, P.alpha * P.alpha / Ss, r.dt_fluid);
  r.line = msg;
  if (P.mode != MODE_DRAINED && dt * every > r.dt_fluid) {
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: DEM step x coupling interval (%g s) exceeds the undrained stability limit %g s "
             "(fluid stiffness); use timestep <= %g or a smaller 'every'",
             dt * every, r.dt_fluid, r.dt_fluid / every);
    r.warning = msg;
  }
  return r;
}

// The fix's share of a run's wall time (t_fix and t_run, the largest over the ranks)
// and, with geometry_tol, how often the geometry was refreshed; host names the host.
inline std::string run_time_lines(const Params &P, const Update &core, long nupd, long nrefresh0, double t_fix,
                                  double t_run, const char *host)
{
  char msg[320];
  snprintf(msg, sizeof(msg),
           "Fix sp/porepressure: %ld pressure updates, %.4g s in the fix of %.4g s run time (%.1f%%; %.3g ms per "
           "update incl. the per-step forces; pair sweeps %s)",
           nupd, t_fix, t_run, 100.0 * t_fix / t_run, nupd > 0 ? 1e3 * t_fix / nupd : 0.0,
           P.simd ? "AVX2+FMA" : "baseline");
  std::string out = msg;
  if (P.geometry_tol > 0.0 && nupd > 0) {
    snprintf(msg, sizeof(msg),
             "\nFix sp/porepressure: geometry refreshed at %ld of %ld updates (geometry_tol %g; largest relative "
             "displacement at the last frozen update %.3g h; and at every list rebuild of %s)",
             core.refreshes() - nrefresh0, nupd, P.geometry_tol, core.last_rel(), host);
    out += msg;
  }
  return out;
}

// What the fix keeps between runs for its scene line: the state at its first run, the
// time spent since, and the WARNINGs given (each kind once, the late step limit too).
// Decks that run in chunks get a line whenever the time since the first run has doubled.
class SceneLog {
 public:
  // at each run's setup, after core.prepare (the core is new at each init); t_planned: the
  // run's length [s]. Returns a WARNING (once) for mode undrained over more than 0.1 t_d:
  // said before the run, since grain-scale pressures can make it unstable before its end.
  std::string start(const Params &P, Update &core, const Frame &f, Comm &c, long step,
                    const std::vector<WallSample> &w, double t_planned = 0.0)
  {
    L_ = core.drainage_length(f, c, &sealed_);
    tdiff0_ = core.diffusion_seconds();
    if (step0_ < 0) {
      step0_ = step;
      w0_ = w;
    }
    if (P.mode != MODE_UNDRAINED || (warned_ & 8) || !(t_planned > 0.0)) return std::string();
    Scene sc;
    sc.L = L_;
    sc.sealed = sealed_;
    sc.t_run = t_planned;
    const SceneReport r = scene_report(P, sc);
    if (r.warning.find("mode undrained") == std::string::npos) return std::string();
    warned_ |= 8 | 4;  // the run's end would say the same again
    char msg[640];
    snprintf(msg, sizeof(msg), "%s (planned run: %.3g s against t_d = %.3g s%s)", r.warning.c_str(), t_planned,
             r.td, std::isfinite(P.Kd) ? "" : ", a lower bound without Kd: the run may be shorter in t_d");
    return msg;
  }
  // after each run (collective): true with the line, and a warning to issue or "", when due
  bool finish(const Params &P, const Update &core, Comm &c, long step, double dt, const std::vector<WallSample> &w,
              double tfix_run, std::string *line, std::string *warning)
  {
    tfix_all_ += tfix_run;
    tdiff_all_ += core.diffusion_seconds() - tdiff0_;
    Scene sc;
    sc.L = L_;
    sc.sealed = sealed_;
    sc.t_run = (step - step0_) * dt;
    if (!(sc.t_run > 0.0) || sc.t_run < 2.0 * shown_t_) return false;
    shown_t_ = sc.t_run;
    wall_scene(w0_, w, sc.t_run, &sc.erate, &sc.M);
    double t[2] = {tdiff_all_, tfix_all_};
    c.max(t, 2);
    sc.diffusion_share = t[1] > 0.0 ? std::min(1.0, t[0] / t[1]) : 0.0;
    const SceneReport r = scene_report(P, sc);
    *line = r.line;
    const int kind = r.warning.empty() ? 0
                     : r.warning.find("is undrained") != std::string::npos ? 1
                     : r.warning.find("is drained") != std::string::npos   ? 2
                                                                            : 4;
    *warning = (kind && !(warned_ & kind)) ? r.warning : std::string();
    warned_ |= kind;
    return true;
  }

  // after each run (collective): the late step-limit WARNING (late_step_warning, with the
  // smallest S_s the run left) the first time it applies, else ""; rho >= 1e300: no grains
  std::string late_warning(const Params &P, const Update &core, const Frame &f, double *const *rows, Comm &c,
                           double rho, double dt_every, double dt_init, int every)
  {
    if (late_warned_ || !(rho < 1e300)) return std::string();
    const std::string w = late_step_warning(P, rho, core.min_storage(f, rows, c), dt_every, dt_init, every);
    late_warned_ = !w.empty();
    return w;
  }

  // after each run (collective), what the adapters give, in order: {false, a line to log}
  // or {true, a WARNING}: the late step-limit warning, the scene line, its warning
  std::vector<std::pair<bool, std::string>> after_run(const Params &P, const Update &core, const Frame &f,
                                                      double *const *rows, Comm &c, double rho, double dt, int every,
                                                      double dt_init, long step, const std::vector<WallSample> &w,
                                                      double tfix_run)
  {
    std::vector<std::pair<bool, std::string>> out;
    const std::string late = late_warning(P, core, f, rows, c, rho, dt * every, dt_init, every);
    if (!late.empty()) out.push_back({true, late});
    std::string line, warn;
    if (finish(P, core, c, step, dt, w, tfix_run, &line, &warn)) {
      out.push_back({false, line});
      if (!warn.empty()) out.push_back({true, warn});
    }
    return out;
  }

 private:
  double L_ = 0.0, tdiff0_ = 0.0, tdiff_all_ = 0.0, tfix_all_ = 0.0, shown_t_ = 0.0;
  bool sealed_ = false, late_warned_ = false;
  int warned_ = 0;  // 1 undrained, 2 drained, 4 a limit mode misfits, 8 undrained at the start
  long step0_ = -1;
  std::vector<WallSample> w0_;
};

}  // namespace PoreSP

#endif
