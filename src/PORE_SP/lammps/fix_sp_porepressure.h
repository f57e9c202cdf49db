/* PORE_SP package for LAMMPS: fix sp/porepressure.
   Kernel-smoothed porosity and pore pressure per particle, with the fluid force fed back
   to the skeleton. The update itself is host-independent (../sp_update.h,
   PoreSP::Update); this class is the LAMMPS adapter: keywords, the per-atom state,
   ghost communication, restart, thermo and dump output. It mirrors the LIGGGHTS
   adapter (../fix_sp_porepressure.h) method for method; the differences are listed at
   the top of the .cpp. Documentation: doc/fix_sp_porepressure.md (section LAMMPS) */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sp/porepressure,FixSPPorePressure);
// clang-format on
#else

#ifndef LMP_FIX_SP_POREPRESSURE_H
#define LMP_FIX_SP_POREPRESSURE_H

#include <memory>
#include <string>
#include <vector>

#include "fix.h"
#include "sp_deck.h"
#include "sp_scene.h"
#include "sp_update.h"

namespace LAMMPS_NS {

class FixSPPorePressure : public Fix {
 public:
  FixSPPorePressure(class LAMMPS *, int, char **);
  ~FixSPPorePressure() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_run() override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // read access for other styles: the per-atom columns (PoreSP::Column) and p_ref
  double **peratom() const { return store_; }
  double reference_pressure() const { return P_.p_ref; }
  bool carries(const class FixSPWallServo *w) const;

 private:
  using Pressure = PoreSP::PressureSpec;  // a number or v_name
  struct Drained {
    std::string group;
    int bit;
    Pressure p;
  };
  struct Wall {
    std::string id;
    class FixSPWallServo *fix;
    bool drained;
    Pressure p;
    double prev;  // position at the last update (strain images; restart state)
  };

  // ---- deck ----
  PoreSP::Params P_;
  double h_abs_, h_over_d_;
  Pressure p_init_;
  std::vector<Drained> drained_;
  std::vector<Wall> walls_;
  std::string gravity_fix_;      // fix gravity whose acceleration is used (empty: the deck's)
  int nevery_;

  // ---- state ----
  std::unique_ptr<PoreSP::Update> core_;
  bool h_fixed_;
  double **store_;               // per-atom columns, PoreSP::Column
  bigint last_update_;
  bigint host_lastcall_;         // neighbor->lastcall at the last call of the core
  double dt_fluid_;              // undrained stability limit of the DEM step x every [s]
  double rho_min_;               // lightest grain material (the limit's density)
  // what pack_forward_comm sends: rows of width comm_width_ of the core's array comm_data_
  double *comm_data_;
  int comm_width_;
  // frame scratch
  std::vector<int> active_, held_, tag_;
  std::vector<double> held_p_, xu_;
  // the fluid force of the owned as one contiguous block (added every step)
  std::vector<double> ff_;
  bigint ff_lastcall_;
  int ff_n_;
  // cost of the run (post_run line)
  double t_fix_, t_run0_;
  long nupd_run_, nrefresh0_;
  bool mixed_warned_;
  PoreSP::SceneLog scene_;  // the scene line after runs (sp_scene.h)

  [[noreturn]] void fail(const std::string &msg);
  void parse(int narg, char **arg);
  PoreSP::Frame frame();
  void new_atom_pressures();
  void check(const PoreSP::Status &s);
  void push_wall_pressures();
  void apply_forces();
  void stability_report();
  std::vector<PoreSP::WallSample> wall_samples();
  void warn_mixed_convention();
  void read_gravity();
  void check_pressure_var(const char *kw, const Pressure &p, bool atom_ok);
  double pressure_value(const Pressure &p);
  class FixSPWallServo *find_wall(const char *kw, const std::string &id);
  void log_line(const std::string &msg);
  friend class PoreSPLammpsComm;
};

}  // namespace LAMMPS_NS

#endif
#endif
