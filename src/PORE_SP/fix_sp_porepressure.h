/* PORE_SP package for LIGGGHTS: fix sp/porepressure.
   Kernel-smoothed porosity and pore pressure per particle, with the fluid force
   fed back to the skeleton. Physics in sp_kernel.h, sp_poro.h (host-independent);
   this class is the LIGGGHTS adapter: neighbours, communication, restart, output.
   Documentation: doc/fix_sp_porepressure.md */

#ifdef FIX_CLASS

FixStyle(sp/porepressure,FixSPPorePressure)

#else

#ifndef LMP_FIX_SP_POREPRESSURE_H
#define LMP_FIX_SP_POREPRESSURE_H

#include <string>
#include <vector>

#include "fix.h"
#include "sp_kernel.h"
#include "sp_operators.h"
#include "sp_pairlist.h"
#include "sp_simd.h"

namespace LAMMPS_NS {

class FixSPPorePressure : public Fix {
 public:
  // columns of the per-atom array (dump: f_ID[col+1]); this order is the public
  // interface other styles read, so new columns go at the end
  enum Column {
    COL_P = 0,       // pore pressure [Pa]
    COL_N,           // physical porosity [-]
    COL_OMEGA,       // tributary (bulk) volume [m^3]
    COL_EPSDOT,      // volumetric strain rate, dilation positive [1/s]
    COL_FX, COL_FY, COL_FZ,  // fluid force on the particle [N]
    COL_S,           // DEM solid fraction (kernel sum) [-]
    COL_S0,          // reference solid fraction [-]; 0 = not yet initialised
    COL_KAPPA,       // mobility k/mu [m^2/(Pa s)]
    COL_SPREV,       // S at the last pressure update (internal, restart)
    COL_XPX, COL_XPY, COL_XPZ,  // unwrapped position at the last update (internal)
    COL_DX, COL_DY, COL_DZ,     // displacement over the last interval [m]
    NCOL
  };

  FixSPPorePressure(class LAMMPS *, int, char **);
  ~FixSPPorePressure();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);
  void post_run();
  double compute_vector(int);

  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  int pack_restart(int, double *);
  void unpack_restart(int, int);
  int size_restart(int);
  int maxsize_restart();
  void write_restart(FILE *);
  void restart(char *);
  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);
  double memory_usage();

  // read access for other styles (e.g. a servo boundary applying sigma3 - p)
  double **peratom() const { return store_; }
  double reference_pressure() const { return p_ref_; }

 private:
  // ---- user parameters (what the deck said) ----
  PoreSP::KernelType kernel_type_;
  double h_abs_, h_over_d_;      // one of them > 0
  double n0_, n_min_, n_max_;
  double Kf_, mu_, k0_, alpha_, Ks_;
  int kozeny_;                   // permeability model: 0 constant, 1 Kozeny-Carman
  double p_ref_, p_cav_;
  // a pressure given as a number or as v_name (variable name; empty: the number)
  struct Pressure { double value; std::string var; };
  Pressure p_init_;              // p_init: atom- or equal-style variable allowed
  int symmetric_gradient_;
  int strain_divergence_;        // 1: corrected div of displacement, 0: -d ln S
  int surface_auto_;             // 1: surface traction normalised (see compute_forces)
  double surface_scale_;         // fixed scale when !surface_auto_
  int nevery_;
  double geometry_tol_;          // frozen geometry: refresh when neighbours moved tol h apart (0: every update)
  bool simd_;                    // run the AVX2 + FMA twins of the pair sweeps (sp_simd.h)
  double substep_safety_;
  double max_substeps_;
  struct Drained { std::string group; int bit; Pressure p; };
  std::vector<Drained> drained_;
  std::vector<std::string> wall_ids_;   // sp/wall/servo fixes mirrored by the strain measure
  std::vector<class FixSPWallServo *> walls_;
  std::vector<double> wall_prev_;       // wall positions at the last update
  // drained (porous) walls: sp/wall/servo planes held at a pore pressure (Dirichlet)
  struct DrainedWall { std::string id; class FixSPWallServo *wall; Pressure p; };
  std::vector<DrainedWall> drained_walls_;
  std::vector<PoreSP::ImageTerm> img_;  // image terms of the drained walls (scratch)

  // ---- derived ----
  PoreSP::Kernel kernel_;
  double h_;                     // smoothing length in use [m]
  double eta2_;
  int dim_;
  bool h_fixed_;

  // ---- state ----
  double **store_;               // per-atom columns, see Column
  bigint last_update_;
  bool forces_valid_;
  bigint list_lastcall_;
  bool list_valid_;
  std::vector<int> build_tag_;   // the candidate list's build: tags and positions of owned + ghost
  std::vector<double> xbuild_;
  PoreSP::HalfPairList pairs_;   // half list, see sp_pairlist.h
  std::vector<int> active_;
  // Contiguous copies for the pair sweeps (owned + ghost): positions (3 per atom), and
  // the communicated fields, refreshed by forward() (owned copied before the exchange,
  // ghosts by unpack_comm), so they always match the per-atom columns.
  std::vector<double> xs_, om_, kap_, p_, u_;
  std::vector<double> vol_;      // solid volume of owned + ghost
  std::vector<double> S_;        // solid fraction of owned (scratch of half_geometry)
  std::vector<double> ss_;       // storage coefficient of owned
  // cost of the fix in the current run (post_run reports it): wall time inside
  // post_force on this rank, the run's wall time from the end of setup, updates
  double t_fix_ = 0.0, t_run0_ = 0.0;
  long nupd_run_ = 0;
  std::vector<double> diag_;     // diagonal of the diffusion rows (volumetric_strain -> diffuse)
  std::vector<double> div_, divacc_;  // divergence and its 16 sums per owned atom (M, B, diagonal) (scratch)
  std::vector<double> lap_;      // Laplacian sums of owned (scratch)
  std::vector<int> free_;        // owned, in group, not drained (scratch)
  std::vector<double> gradsurf_; // interior gradient and surface vector, 6 per owned atom (scratch)
  int comm_stage_;               // what pack_comm sends
  int last_nsub_;
  double last_dt_limit_;
  bigint stats_step_;
  double stats_[10];
  double last_surface_scale_;
  double dt_fluid_;              // undrained stability limit of the DEM step x every [s]
  // frozen geometry (geometry_tol > 0, see sp_operators.h): the reference state kept
  // between refreshes. xs_, om_, kap_, the pair list and its c, fpairs_, aref_ (plus
  // dA_, to first order) and last_surface_scale_ are those of the reference
  // configuration.
  bool ref_valid_;               // a reference is in place (false after setup: the next update refreshes)
  bool need_refresh_;            // neighbours moved more than tol h apart at the last update
  bool frozen_now_;              // the update in progress runs on the frozen geometry
  std::vector<double> Lsym_;     // correction L_i at the refresh (6 per owned atom)
  std::vector<double> pw_;       // g'(r)/r per pair at the refresh (first-order surface vectors)
  PoreSP::FrozenPairs<float> fpairs_;  // per-pair coefficients of the reference (sp_operators.h)
  std::vector<double> aref_;     // surface vectors a_i at the reference (3 per owned atom)
  std::vector<double> dA_;       // their change since (3 per owned atom, from the strain sweep)
  std::vector<double> fint_;     // interior fluid force -Omega_i G_i of a frozen update (3 per owned atom)
  std::vector<double> diagsum_;  // sum_j Omega_j c_ij of the diffusion rows (before / S_s)
  std::vector<double> Dprev_;    // D_i(U) at the last update (one per owned atom of the reference)
  std::vector<PoreSP::FrozenImage> fimg_;  // wall images of the strain measure
  std::vector<double> wall_ref_, dwall_ref_;  // wall / drained-wall positions at the reference
  long nrefresh_run_ = 0;        // refreshing updates in the current run (post_run line)
  long nkept_run_ = 0;           // host list rebuilds the frozen geometry survived (same indices)
  bigint kept_lastcall_ = -1;    // the host rebuild the frozen geometry was last checked against
  std::vector<int> ref_tag_;     // tags of owned + ghost atoms at the reference (index check)
  double last_rel_ = 0.0;        // largest relative displacement / h at the last frozen update
  bool p_in_sync_ = false;       // p_ holds the owned pressures (inside an update, see volumetric_strain)
  std::vector<double> ff_;       // contiguous copy of the fluid force columns (apply_forces)
  bool ff_valid_;
  bigint ff_lastcall_;
  int ff_n_;

  // ---- helpers ----
  double number(const char *kw, const char *val);
  int positive_int(const char *kw, const char *val);
  int group_bit(const char *kw, const char *name);
  void compute_smoothing_length();
  void refresh_geometry(bool force_rebuild);
  void initialize_new_atoms();
  void diffuse(double dt_total);
  int compute_forces();          // returns this rank's count of non-finite p or force
  double surface_scale();
  bool geometry_frozen();
  bool candidates_valid();
  bool same_slots(const std::vector<int> &tags) const;
  void apply_forces();
  void enforce_pressure_bounds();
  void forward(int stage);
  void check_finite(int bad = -1);
  void update_pressure();
  void volumetric_strain(double dtc);
  void compute_stats();
  Pressure parse_pressure(const char *kw, const char *arg);
  void check_pressure_var(const char *kw, const Pressure &p, bool atom_ok);
  double pressure_value(const Pressure &p);
  class FixSPWallServo *find_wall(const char *kw, const std::string &id);
  void stability_report();
  void log_line(const char *msg);
};

}  // namespace LAMMPS_NS

#endif
#endif
