// sp_deck.cpp - the keywords of fix sp/porepressure (see sp_deck.h).
#include "sp_deck.h"
#include "sp_ieee.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "sp_args.h"
#include "sp_poro.h"
#include "sp_simd.h"

namespace PoreSP {

namespace {
// the first error ends the parse: thrown here, caught in parse_keywords
struct DeckError {
  std::string what;
};

[[noreturn]] void fail(const char *fmt, const char *a = "", const char *b = "")
{
  char msg[512];
  snprintf(msg, sizeof(msg), fmt, a, b);
  throw DeckError{msg};
}

double number(const char *kw, const char *v)
{
  double x = 0.0;
  if (!parse_number(v, x)) fail("keyword '%s' expects a number, got '%s'", kw, v);
  return x;
}

double positive(const char *kw, const char *v)
{
  const double x = number(kw, v);
  if (!(x > 0.0)) fail("%s must be > 0, got '%s'", kw, v);
  return x;
}

PressureSpec pressure(const char *kw, const char *a)
{
  PressureSpec p;
  if (std::strncmp(a, "v_", 2) == 0) p.var = a + 2;
  else p.value = number(kw, a);
  return p;
}

bool choice(const char *kw, const char *v, const char *yes, const char *no)
{
  if (!std::strcmp(v, yes)) return true;
  if (!std::strcmp(v, no)) return false;
  char msg[128];
  snprintf(msg, sizeof(msg), "%%s must be %s or %s", yes, no);
  fail(msg, kw);
}

void parse(int narg, const char *const *arg, Deck &d)
{
  const double INF = std::numeric_limits<double>::infinity();
  Params &P = d.P;
  P.n0 = -1.0;  // required
  P.k0 = -1.0;  // required
  double alpha_in = std::numeric_limits<double>::quiet_NaN(), Kd_in = alpha_in;
  bool have_h = false, have_hod = false, have_cg = false;
  for (int iarg = 0; iarg < narg;) {
    const char *kw = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg) {
        char num[16];
        snprintf(num, sizeof(num), "%d", n);
        fail("keyword '%s' needs %s value(s)", kw, num);
      }
    };
    auto is = [&](const char *name) { return std::strcmp(kw, name) == 0; };
    const char *v = (iarg + 1 < narg) ? arg[iarg + 1] : "";
    int used = 2;
    if (is("mode")) {
      need(1);
      if (!std::strcmp(v, "coupled")) P.mode = MODE_COUPLED;
      else if (!std::strcmp(v, "undrained")) P.mode = MODE_UNDRAINED;
      else if (!std::strcmp(v, "drained")) P.mode = MODE_DRAINED;
      else fail("mode '%s' unknown (coupled, undrained or drained)", v);
    } else if (is("kernel")) {
      need(1);
      if (!std::strcmp(v, "wendland")) P.kernel = KERNEL_WENDLAND_C2;
      else if (!std::strcmp(v, "cubic")) P.kernel = KERNEL_CUBIC_SPLINE;
      else fail("kernel '%s' unknown (wendland or cubic)", v);
    } else if (is("h")) {
      need(1); d.h_abs = positive(kw, v); have_h = true;
    } else if (is("h_over_d")) {
      need(1); d.h_over_d = positive(kw, v); have_hod = true;
    } else if (is("n0")) {
      need(1);
      P.n0 = number(kw, v);
      if (!(P.n0 > 0.0 && P.n0 < 1.0)) fail("n0 = %s must lie in (0,1)", v);
    } else if (is("porosity_clamp")) {
      need(2);
      P.n_min = number(kw, v);
      P.n_max = number(kw, arg[iarg + 2]);
      if (!(P.n_min > 0.0 && P.n_min < P.n_max && P.n_max < 1.0)) fail("porosity_clamp needs 0 < n_min < n_max < 1");
      used = 3;
    } else if (is("Kf")) {
      need(1); P.Kf = positive("fluid bulk modulus Kf", v);
    } else if (is("viscosity")) {
      need(1); P.mu = positive("viscosity", v);
    } else if (is("permeability")) {
      need(1);
      P.k0 = positive("permeability", v);
      const char *law = (iarg + 2 < narg) ? arg[iarg + 2] : "";
      if (!std::strcmp(law, "constant")) { P.kozeny = false; used = 3; }
      else if (!std::strcmp(law, "kozeny_carman")) { P.kozeny = true; used = 3; }
    } else if (is("k_max")) {
      need(1); P.k_cap = positive("k_max", v);
    } else if (is("biot")) {
      need(1);
      alpha_in = number(kw, v);
      if (!(alpha_in > 0.0 && alpha_in <= 1.0)) fail("biot coefficient must lie in (0,1], got %s", v);
    } else if (is("Ks")) {
      need(1); P.Ks = !std::strcmp(v, "inf") ? INF : positive("grain bulk modulus Ks", v);
    } else if (is("Kd")) {
      need(1); Kd_in = positive("drained bulk modulus Kd", v);
    } else if (is("p_ref")) {
      need(1); P.p_ref = number(kw, v);
    } else if (is("p_init")) {
      need(1); d.p_init = pressure(kw, v);
    } else if (is("cavitation")) {
      need(1); P.p_cav = !std::strcmp(v, "none") ? -INF : number(kw, v);
    } else if (is("drained")) {
      need(2);
      d.drained.push_back(DrainedSpec{v, pressure(kw, arg[iarg + 2])});
      used = 3;
    } else if (is("drained_wall") || is("wall")) {
      WallSpec w;
      w.id = v;
      w.drained = is("drained_wall");
      need(w.drained ? 2 : 1);
      if (w.drained) w.p = pressure(kw, arg[iarg + 2]);
      bool dup = false;
      for (WallSpec &o : d.walls)
        if (o.id == w.id) {
          dup = true;
          if (w.drained) o = w;
        }
      if (!dup) d.walls.push_back(w);
      used = w.drained ? 3 : 2;
    } else if (is("every")) {
      need(1);
      if (!parse_positive_int(v, d.nevery)) fail("keyword '%s' expects a positive integer, got '%s'", kw, v);
    } else if (is("diffusion")) {
      need(1);
      P.implicit = !choice(kw, v, "explicit", "implicit");
    } else if (is("cg_tol")) {
      need(1);
      P.cg_tol = number(kw, v);
      if (!(P.cg_tol > 0.0 && P.cg_tol < 1.0)) fail("cg_tol must lie in (0,1), got '%s'", v);
      have_cg = true;
    } else if (is("cg_maxiter")) {
      need(1);
      if (!parse_positive_int(v, P.cg_maxiter)) fail("keyword '%s' expects a positive integer, got '%s'", kw, v);
      have_cg = true;
    } else if (is("geometry_tol")) {
      need(1);
      P.geometry_tol = number(kw, v);
      if (P.geometry_tol < 0.0) fail("geometry_tol must be >= 0 (0: new geometry at every update)");
    } else if (is("simd")) {
      need(1);
      P.simd = choice(kw, v, "auto", "off") && simd_available();
    } else if (is("traction")) {
      need(1);
      P.traction = choice(kw, v, "yes", "no");
    } else if (is("force")) {
      need(1);
      P.adjoint = !choice(kw, v, "gradient", "adjoint");
    } else if (is("surface_scale")) {
      need(1);
      const bool aut = !std::strcmp(v, "auto");
      P.surface_scale = aut ? -1.0 : number(kw, v);
      if (!aut && P.surface_scale < 0.0) fail("surface_scale must be auto or >= 0");
    } else if (is("gravity")) {
      need(2);
      P.rho_f = number("gravity (fluid density)", v);
      if (P.rho_f < 0.0) fail("gravity: the fluid density must be >= 0");
      double g0;
      if (parse_number(arg[iarg + 2], g0)) {
        need(4);
        for (int k = 0; k < 3; ++k) P.g[k] = number("gravity", arg[iarg + 2 + k]);
        used = 5;
      } else {
        d.gravity_fix = arg[iarg + 2];
        used = 3;
      }
    } else if (is("gradient") || is("strain")) {
      fail("keyword '%s' was removed: the fix uses the corrected difference gradient with a traction at free "
           "surfaces (keyword traction) and the corrected divergence strain", kw);
    } else {
      fail("unknown keyword '%s'", kw);
    }
    iarg += used;
  }
  if (have_h && have_hod) fail("give either h or h_over_d, not both");
  if (have_cg && !P.implicit) fail("cg_tol and cg_maxiter need diffusion implicit");
  if (P.adjoint && P.geometry_tol > 0.0) fail("force adjoint needs geometry_tol 0 (a new geometry at every update)");
  if (have_h) d.h_over_d = 0.0;
  if (P.n0 < 0.0) fail("keyword n0 (initial porosity) is required");
  if (P.k0 < 0.0) fail("keyword permeability is required");
  if (std::isfinite(P.p_cav) && P.p_cav > P.p_ref) fail("cavitation pressure must not exceed p_ref");
  if (P.n0 < P.n_min || P.n0 > P.n_max) fail("n0 lies outside porosity_clamp");
  if (!std::isfinite(P.k_cap)) P.k_cap = 100.0 * P.k0;
  if (P.k_cap < P.k0) fail("k_max must not be below the permeability");
  Biot b;
  if (const char *why = biot_from(P.Kf, P.Ks, alpha_in, Kd_in, b)) fail("%s", why);
  P.alpha = b.alpha;
  P.Kd = b.Kd;
  if (P.mode == MODE_DRAINED) {
    bool any = !d.drained.empty();
    for (const WallSpec &w : d.walls) any = any || w.drained;
    if (!any) fail("mode drained needs a drained boundary (keyword drained or drained_wall)");
  }
}
}  // namespace

std::string parse_keywords(int narg, const char *const *arg, Deck &d)
{
  try {
    parse(narg, arg, d);
  } catch (const DeckError &e) {
    return e.what;
  }
  return std::string();
}

}  // namespace PoreSP
