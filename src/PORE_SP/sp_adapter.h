// sp_adapter.h - what the two host adapters of fix sp/porepressure share and what needs
// no host: the thermo vector, the restart record of the fix's own state and its checks,
// the texts of the adapters' WARNINGs, the lightest grain material (the undrained step
// limit's density) and the tags as the core reads them. The adapters only gather the
// host's arrays and call these.
#ifndef PORESP_SP_ADAPTER_H
#define PORESP_SP_ADAPTER_H

#include <algorithm>
#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "sp_rows.h"
#include "sp_update.h"

namespace PoreSP {

// Thermo/variable vector f_ID[1..NTHERMO] of the fix: 1 mean p, 2 min p, 3 max p, 4
// particles with a cavity, 5 at the porosity clamp, 6 mean porosity, 7 sub-cycles of the
// last update (its CG iterations with diffusion implicit), 8 explicit diffusion limit [s],
// 9 stored fluid volume sum Omega (S_s (p - p_ref) - c), 10 traction scale, 11 cavity
// volume, 12 mean DEM volumetric strain, 13 mean bulk strain, 14 body volume, 15 surface
// grains (sum of the surface indicator), 16 relative defect of the last CG solve (0 with
// diffusion explicit; sp_implicit.h).
const int NTHERMO = 16;
inline double thermo_value(const Stats &s, double body_volume, int n)
{
  const double v[NTHERMO] = {s.p_mean,       s.p_min,        s.p_max,        s.n_cavitated, s.n_clamped,
                             s.n_mean,       s.substeps,     s.dt_limit,     s.fluid_volume, s.surface_scale,
                             s.cavity_volume, s.epsv_mean,   s.epsb_mean,    body_volume,    s.n_surface,
                             s.cg_defect};
  return (n >= 0 && n < NTHERMO) ? v[n] : 0.0;
}

// The global restart record of the fix (the same on both hosts).
inline RestartRecord restart_record(const Params &P, double last_update, int every, const std::vector<double> &wall_prev)
{
  RestartRecord r;
  r.h = P.h;
  r.last_update = last_update;
  r.n0 = P.n0;
  r.every = every;
  r.kernel = static_cast<int>(P.kernel);
  r.wall_prev = wall_prev;
  return r;
}

// A restart record against the deck: the ERROR text (a different kernel cannot carry the
// stored state) or "", and in *warning the WARNING text (another n0) or "".
inline std::string restart_mismatch(const Params &P, const RestartRecord &r, std::string *warning)
{
  *warning = (r.n0 != P.n0) ? "Fix sp/porepressure: n0 differs from the restart file; stored porosities keep their "
                              "reference, new ones use the deck's n0"
                            : "";
  return (r.kernel != static_cast<int>(P.kernel)) ? "Fix sp/porepressure: kernel differs from the one in the restart file"
                                                  : "";
}

// A servo target that reads this fix's output (sigma - p) counts the pore pressure twice.
inline std::string mixed_convention_warning(const std::string &wall_id, const std::string &ref, bool carried)
{
  return "Fix sp/porepressure: the target of fix " + wall_id + " reads " + ref +
         ", but sp/wall/servo targets are total stresses (the fluid's push is " +
         (carried ? "added to the wall by this fix" : "applied to the boundary grains") +
         "): servo to sigma, not sigma - p";
}

// The lightest grain material of the active particles (1e300 when there is none): the
// undrained step limit (sp_scene.h: step_limit) is set by it. Reduce with MPI_MIN.
inline double min_grain_density(int n, const int *active, const double *radius, const double *rmass, int dim)
{
  double rho = 1e300;
  for (int i = 0; i < n; ++i) {
    if (!active[i]) continue;
    const double r = radius[i];
    const double V = (dim == 3) ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r;
    rho = std::min(rho, rmass[i] / V);
  }
  return rho;
}

// flags[i] = 1 for the first n particles whose host mask has the group's bit; returns
// flags.data() (the Frame's active array)
inline const int *group_flags(int n, const int *mask, int bit, std::vector<int> &flags)
{
  flags.resize(n);
  for (int i = 0; i < n; ++i) flags[i] = (mask[i] & bit) ? 1 : 0;
  return flags.data();
}

// Whether an active particle has no reference state yet (its p_init is due).
inline bool any_new_particle(int n, const int *active, double *const *rows)
{
  for (int i = 0; i < n; ++i)
    if (active[i] && rows[i][COL_S0] <= 0.0) return true;
  return false;
}

// The core compares tags for equality (has an atom changed slot?). With 32-bit tags the
// host's array is used as is; wider ones are copied, and a tag beyond int becomes -1 (an
// error rather than an alias).
inline const int *tags_as_int(const int *tag, int, std::vector<int> &) { return tag; }
template <typename T>
const int *tags_as_int(const T *tag, int n, std::vector<int> &buf)
{
  buf.resize(n);
  for (int i = 0; i < n; ++i) buf[i] = (tag[i] > INT_MAX) ? -1 : static_cast<int>(tag[i]);
  return buf.data();
}

}  // namespace PoreSP

#endif
