// sp_update.h - the pressure update of fix sp/porepressure, host-independent.
//
// PoreSP::Update owns the per-update arrays and the half pair list and runs one update
//   geometry -> strain -> source -> diffusion -> force
// on the particles a host hands it (Frame) and on the per-atom state rows the host
// stores for it (they migrate with the atoms and go into restart files; Column). The
// host supplies ghost copies and reductions through sp_comm.h and nothing else, so the
// whole update runs in a unit test without LIGGGHTS or LAMMPS, and both host adapters
// (fix_sp_porepressure.cpp) are only keywords, communication, restart and output.
//
// The pair geometry an update runs on is one of two implementations of Geometry: a new
// one at every update (FullGeometry), or a reference kept between refreshes
// (FrozenGeometry, keyword geometry_tol), captured from a full update.
//
// Formulation (doc/fix_sp_porepressure.md, PHYSICS.md sections 2-4):
//   strain     deps_i = tr(L_i B_i(du)), the corrected divergence of the displacement
//              since the last update, with wall images (exact for affine motion)
//   source     n (1/K_f - 1/K_s) dp = -alpha deps  (DEM form of Biot's storage)
//   diffusion  S_s dp/dt = div(kappa grad (p - rho_f g.x)), explicit and sub-cycled, or
//              backward Euler over the interval (keyword diffusion implicit, sp_implicit.h)
//   cavitation p >= p_cav, the deficit kept as a cavity volume that refills first
//   modes      undrained: no diffusion; drained: p = the drained boundaries' value
//   force      F_i = -Omega^_i L_i G_i                  (corrected difference gradient)
//                    + psi_i (u_i - p_ref) C (a_i - a~)  (traction at detected surfaces)
//                    - V_i rho_f g                       (Archimedes)
//              or, keyword force adjoint, F = D^T (alpha Omega^ (u - p_ref)) - V rho_f g:
//              the strain's transpose, whose coupling stiffness is symmetric (no energy
//              drawn from it: stable undrained loading of soft, fracturing skeletons)
#ifndef PORESP_SP_UPDATE_H
#define PORESP_SP_UPDATE_H

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sp_comm.h"
#include "sp_frozen.h"
#include "sp_implicit.h"
#include "sp_kernel.h"
#include "sp_pairlist.h"
#include "sp_sweeps.h"

namespace PoreSP {

// Per-atom state columns (the host's per-atom array; dump f_ID[col + 1]). The order is
// the public interface other styles read, so new columns go at the end.
enum Column {
  COL_P = 0,                 // pore pressure [Pa]
  COL_N,                     // physical porosity [-]
  COL_OMEGA,                 // tributary (bulk) volume Omega^ [m^3]
  COL_EPSDOT,                // volumetric (DEM) strain rate, dilation positive [1/s]
  COL_FX, COL_FY, COL_FZ,    // fluid force on the particle [N]
  COL_S,                     // DEM solid fraction (kernel sum) [-]
  COL_S0,                    // reference solid fraction [-]; 0 = not yet initialised
  COL_KAPPA,                 // mobility k/mu [m^2/(Pa s)]
  COL_EPSV,                  // DEM volumetric strain since initialisation [-]
  COL_CAV,                   // cavity (vapour) volume per bulk volume [-]
  COL_SURF,                  // surface indicator psi in [0, 1] (traction weight)
  COL_EPSB,                  // bulk volumetric strain eps_DEM - (p - p_0)/K_s [-]
  COL_P0,                    // pressure at initialisation [Pa]
  COL_XPX, COL_XPY, COL_XPZ, // unwrapped position at the last update (internal)
  NCOL
};

// What the fix models (keyword mode): the full storage-diffusion equation, its undrained
// limit (storage and force, no flow: Pi >> 1), or its drained limit (p held at the
// drained boundaries' value everywhere: Pi << 1).
enum Mode { MODE_COUPLED = 0, MODE_UNDRAINED, MODE_DRAINED };

struct Params {
  Mode mode = MODE_COUPLED;
  KernelType kernel = KERNEL_WENDLAND_C2;
  int dim = 3;
  double h = 0.0;                 // smoothing length [m], fixed by the host
  double n0 = 0.1, n_min = 1.0e-4, n_max = 0.95;
  double Kf = 2.2e9, Ks = std::numeric_limits<double>::infinity();
  double alpha = 1.0;             // Biot, 1 - K_d/K_s (sp_poro.h: biot_from)
  double Kd = std::numeric_limits<double>::quiet_NaN();  // drained modulus if given (scene numbers)
  double mu = 1.0e-3, k0 = 1.0e-15;
  bool kozeny = false;
  double k_cap = std::numeric_limits<double>::infinity();  // Kozeny-Carman bound [m^2]
  double p_ref = 0.0;             // exterior pressure (at the origin, with gravity) [Pa]
  double p_cav = -std::numeric_limits<double>::infinity();
  bool traction = true;           // surface traction on detected surface grains
  bool adjoint = false;           // force adjoint: F = D^T q, the strain's transpose (no traction term)
  double surface_scale = -1.0;    // < 0: closed-body normalisation, else this factor
  double surf_lo = 0.55, surf_hi = 0.75;  // psi = 1 below, 0 above (eigenvalue of M)
  double geometry_tol = 0.0;      // frozen geometry (0: new geometry at every update)
  bool simd = false;              // AVX2 + FMA twins of the sweeps (sp_simd.h)
  double substep_safety = 0.9;
  double max_substeps = 1.0e4;
  bool implicit = false;          // diffusion implicit: backward Euler by CG (sp_implicit.h)
  double cg_tol = 1.0e-10;        // its relative defect (sp_implicit.h: stopping test)
  int cg_maxiter = 10000;
  double rho_f = 0.0;             // fluid density for gravity [kg/m^3]
  double g[3] = {0.0, 0.0, 0.0};  // gravity [m/s^2]
  double max_compaction = 0.05;   // compressive strain per update taken as unstable

  double storage(double n) const;
  double mobility(double n) const;
  bool gravity() const { return rho_f != 0.0 && (g[0] != 0.0 || g[1] != 0.0 || g[2] != 0.0); }
};

// A drained (porous) wall: the plane held at pressure value (+ rho_f g.x with gravity).
struct DrainedPlane {
  int axis;
  double pos;
  double value;
};

// What the host gives for one call.
struct Frame {
  int nlocal = 0, nall = 0;
  const double *x = nullptr;       // positions, 3 per particle, owned then ghosts
  const double *xu = nullptr;      // unwrapped positions of the owned (nullptr: x)
  const double *radius = nullptr;  // owned + ghost
  const int *active = nullptr;     // owned + ghost: 1 in the fix group
  const int *tag = nullptr;        // owned + ghost
  const int *held = nullptr;       // owned: -1 free, else index into held_p (drained group)
  const double *held_p = nullptr;  // pressures of the drained groups
  int nheld = 0;                   // number of drained groups (entries of held_p)
  double skin = 0.0;
  bool host_rebuilt = true;        // the host rebuilt its lists: indices may have changed
  int periodic[3] = {0, 0, 0};
  double period[3] = {0.0, 0.0, 0.0};  // box lengths of the periodic axes
  // Walls given to the fix (fix sp/wall/servo planes; du: travel since the last update).
  // They bound the fluid: their images complete the strain measure and the surface
  // detection there, and each carries the fluid's push itself (wall_pressure()).
  std::vector<Plane> walls;
  std::vector<double> wall_area;            // their areas (the body's face there) [m^2]
  std::vector<DrainedPlane> drained_walls;  // porous walls (also in walls), held at value
};

struct Status {
  enum Code { OK = 0, UNSTABLE, NONFINITE, SUBSTEPS, MODE, CG } code = OK;
  std::string message;
};

// The ERROR text (with the style's prefix) for a failed update at step, with the DEM step
// x every (dt_every) and the undrained limit on it (dt_fluid), the same on both hosts.
std::string error_text(const Status &s, long step, double dt_every, int every, double dt_fluid);

// Global figures of the last update and of the state (thermo output).
struct Stats {
  double p_mean = 0, p_min = 0, p_max = 0;
  double n_cavitated = 0;   // particles with a cavity
  double n_clamped = 0;     // particles at the porosity clamp
  double n_mean = 0;
  double substeps = 0, dt_limit = 0;  // substeps: CG iterations with diffusion implicit
  double fluid_volume = 0;  // sum Omega^ (S_s (p - p_ref) - c) [m^3]
  double cavity_volume = 0; // sum Omega^ c [m^3]
  double surface_scale = 0; // mean diagonal of C over the bounded axes
  double epsv_mean = 0, epsb_mean = 0;
  double n_surface = 0;     // sum of psi
  double cg_defect = 0;     // relative defect of the last CG solve (diffusion implicit)
};

class Update;

// The pair geometry one update runs on.
class Geometry {
 public:
  virtual ~Geometry() {}
  // the interval's volumetric strain (u.div) and the diffusion diagonal (u.diag) of the
  // owned particles, from the displacement u.disp (owned + ghost)
  virtual void strain(Update &u, const Frame &f, Comm &c) = 0;
  // interior force -Omega^ L G (u.fint) and surface vectors (u.asurf) from u.u
  virtual void force_terms(Update &u) = 0;
};

class FullGeometry : public Geometry {
 public:
  void strain(Update &u, const Frame &f, Comm &c) override;
  void force_terms(Update &u) override;
};

// The reference of the frozen geometry (sp_frozen.h): captured by a full update, valid
// while the same atoms sit in the same slots and no two neighbours moved tol h apart.
class FrozenGeometry : public Geometry {
 public:
  void strain(Update &u, const Frame &f, Comm &c) override;
  void force_terms(Update &u) override;
  void capture(Update &u, const Frame &f);
  bool usable(Update &u, const Frame &f, Comm &c);
  void invalidate() { valid_ = false; }
  double last_rel() const { return last_rel_; }

 private:
  bool valid_ = false, need_refresh_ = false;
  int nall_ref_ = -1;            // owned + ghost count at the reference
  std::vector<double> xref_;     // positions at the reference
  std::vector<double> Ls_;       // strain correction (with images), 6 per owned
  std::vector<double> diagsum_;  // sum_j Omega_j c_ij per owned
  std::vector<double> Dprev_;    // D_i(U) at the last update
  std::vector<double> aref_, dA_;
  std::vector<double> U_;        // displacement since the reference, owned + ghost
  std::vector<double> pw_;       // g'(r)/r per pair
  FrozenPairs<float> pairs_;
  std::vector<FrozenImage> img_;
  std::vector<double> wall_ref_;
  double last_rel_ = 0.0;
  friend class Update;
  friend class FullGeometry;
};

class Update {
 public:
  explicit Update(const Params &p);
  const Params &params() const { return P_; }
  const Kernel &kernel() const { return kern_; }

  // Geometry and forces of the current configuration with the stored pressures, no
  // strain and no diffusion (the host's setup). New atoms are initialised.
  Status prepare(const Frame &f, double *const *rows, Comm &c);
  // One pressure update over the interval dt since the last one.
  Status advance(const Frame &f, double *const *rows, double dt, Comm &c);
  // The next update refreshes the geometry (after a restart, a deleted atom, ...).
  void invalidate();

  // Stats of the state in rows (collective).
  Stats stats(const Frame &f, double *const *rows, Comm &c) const;
  // sub-cycles of the last update's diffusion, or its CG iterations (diffusion implicit)
  int last_substeps() const { return nsub_; }
  // diffusion implicit: the relative defect the last solve reached (sp_implicit.h)
  double last_defect() const { return cg_defect_; }
  // The last update's diffusion rate out = A v (+ b with affine) on the owned rows, for
  // v of owned + ghost rows: the operator both steps apply (unit tests assemble it).
  void diffusion_rate(const double *v, bool affine, double *out) const;
  double last_dt_limit() const { return dt_limit_; }
  long refreshes() const { return nrefresh_; }
  double last_rel() const { return frozen_.last_rel(); }
  double surface_scale() const;
  // Pore pressure on each wall of Frame::walls at the last update: the mean over the
  // grains touching it (a drained wall: their field extrapolated to its plane, its value
  // where the field is resolved), less rho_f g.x with gravity. The wall adds (p - p_ref) A.
  const std::vector<double> &wall_pressure() const { return wall_p_; }
  // The undrained fluid stiffness of each wall per area [Pa/m] (0 on a drained wall): a
  // stress servo counts it with its contacts' stiffness, or the fluid's delayed push
  // makes it overshoot (water: alpha^2/S_s ~ 15 GPa, above the contacts').
  const std::vector<double> &wall_stiffness() const { return wall_k_; }
  // force adjoint: the transposed strain's force on each wall along its axis [N]
  const std::vector<double> &wall_adjoint_force() const { return wall_fadj_; }
  double body_volume() const { return vbody_; }
  double interior_solid_fraction() const { return phi_int_; }
  double laplacian_scale() const { return mbar_; }
  // the interior force of owned i as applied: -Omega^_i L_i G_i, normalised to V_body
  double interior_force(int i, int d) const { return vscale_ * fint[3 * static_cast<size_t>(i) + d]; }
  size_t memory_bytes() const;
  // Drainage length [m] (collective; after prepare): the longest path through the pack
  // from a grain to a drained boundary (drained groups and drained walls), along kernel
  // pairs. Without a drained boundary (*sealed = true) half the body's largest extent,
  // the length over which the flow evens out pressures inside it.
  double drainage_length(const Frame &f, Comm &c, bool *sealed);
  // smallest storage coefficient S_s(n) over the group (collective): the undrained step
  // limit falls with it as the sample compacts
  double min_storage(const Frame &f, double *const *rows, Comm &c) const;
  // wall time spent in the diffusion sub-cycles since construction [s]
  double diffusion_seconds() const { return t_diffuse_; }

  // ---- arrays shared with the geometries (owned rows unless noted) ----
  int nlocal = 0, nall = 0;
  HalfPairList pairs;
  std::vector<double> xs;        // positions of owned + ghost at this update
  std::vector<double> vol;       // solid volume, owned + ghost
  std::vector<double> om, kap;   // Omega = V/S and mobility, owned + ghost (forwarded)
  std::vector<double> omh;       // Omega^ = Omega x Shepard sum (the force's bulk volume)
  std::vector<double> S, ss;     // kernel solid fraction, storage coefficient
  std::vector<double> disp;      // displacement over the interval, 3 per owned + ghost
  std::vector<double> div, diag; // strain increment, diffusion diagonal
  std::vector<double> Lf, lam, shep, mtr;  // gradient correction (6), eigenvalue, Shepard sum, tr M/dim
  std::vector<double> ssd;       // storage of the diffusion rows, S_s x mbar
  std::vector<double> psi;       // surface indicator
  std::vector<double> acc;       // sweep scratch
  std::vector<double> u;         // working pressure p - rho_f g.x, owned + ghost (forwarded)
  std::vector<double> fint, asurf;  // interior force, surface vectors (3 per owned)
  std::vector<double> ga;        // force sweep scratch (G, 4 per owned)
  std::vector<double> lsx, qw;   // force adjoint: strain correction (6) and weights, owned + ghost
  std::vector<ImageVec> images_; // force adjoint: the strain sweep's wall images of the owned rows
  bool images_ready_ = false;    // images_ are this geometry's (set by the strain sweep)
  std::vector<double> fadj;      // force adjoint: D^T q (3 per owned)
  double C[3][3];                // traction normalisation (closed-body identity)
  double abar[3];                // mean surface vector of the detected surface

 private:
  Params P_;
  Kernel kern_;
  double eta2_;
  FullGeometry full_;
  FrozenGeometry frozen_;
  bool list_valid_ = false;
  std::vector<int> build_tag_, build_active_;
  std::vector<double> xbuild_;
  std::vector<int> free_;
  std::vector<ImageTerm> img_;
  std::vector<WallMomentTerm> wmom_;
  std::vector<Plane> planes_;         // the frame's walls for the strain images (m: Plane)  // first-moment terms of the drained walls' rows
  std::vector<double> lap_;
  std::vector<double> force_;    // fluid force of the owned, 3 per particle
  std::vector<double> wall_p_, wall_k_;
  std::vector<double> wall_fadj_;  // force adjoint: the fluid's force on each wall along its axis [N]
  double vbody_ = 0.0;   // the body's bulk volume (traction, force normalisation)
  double phi_int_ = 0.0; // interior solid fraction
  double mbar_ = 1.0;    // interior mean of tr M / dim (Laplacian scale)
  double vscale_ = 1.0;  // V_body / sum Omega^ (force normalisation)
  int since_calibration_ = 0;  // full geometries since the last calibrate()
  int nsub_ = 0;
  double dt_limit_ = 0.0;
  long nrefresh_ = 0;
  bool frozen_now_ = false;
  double t_diffuse_ = 0.0;
  double cg_defect_ = 0.0;
  CGWork cg_;
  std::vector<double> u0_;       // implicit step: u at the start of the interval
  std::vector<double> cgw_, cgd_; // implicit step: the weights Omega S_s and the solved change

  void refresh(const Frame &f, double *const *rows, Comm &c);
  bool candidates_valid(const Frame &f, Comm &c) const;
  void init_new(const Frame &f, double *const *rows);
  void displacement(const Frame &f, double *const *rows, Comm &c, bool need);
  Status source(const Frame &f, double *const *rows, double dt, Comm &c);
  Status diffuse(const Frame &f, double *const *rows, double dt, Comm &c);
  Status explicit_cycles(const Frame &f, double *const *rows, double dt, Comm &c);
  Status implicit_step(const Frame &f, double *const *rows, double dt, Comm &c);
  void cavitate(const Frame &f, double *const *rows, int i);
  void traction_normalisation(const Frame &f, Comm &c, bool scale);
  void calibrate(const Frame &f, Comm &c);
  void wall_pressures(const Frame &f, double *const *rows, Comm &c);
  Status forces(const Frame &f, double *const *rows, Comm &c, bool scale);
  void adjoint_force(const Frame &f, Comm &c);
  void set_planes(const Frame &f);
  void working_pressure(const Frame &f, double *const *rows, Comm &c);
  void pressure_bounds(const Frame &f, double *const *rows);
  Status drained_state(const Frame &f, double *const *rows);
  double gx(const double *x) const;  // rho_f g . x

  friend class FullGeometry;
  friend class FrozenGeometry;
};

}  // namespace PoreSP

#endif
