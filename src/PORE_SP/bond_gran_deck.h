/* PORE_SP: the input side of pair_style bond/gran, host-independent (shared by the
   LIGGGHTS adapter ../pair_bond_gran.cpp and the LAMMPS adapter lammps/pair_bond_gran.cpp):
   - the per-atom row layout of the bond/contact store (both hosts' fix bond/gran/store);
   - pair_style keywords (PairSettings) and pair_coeff keywords (PairCoeff), parsed into
     the kernel parameters of bond_gran_kernel.h, with the same ERROR texts on both hosts;
   - the bond file of bond_create file / bond_write (text lines of 13 columns).
   Each parser returns "" or the error message; the host raises it (error->all). */

#ifndef PORESP_BOND_GRAN_DECK_H
#define PORESP_BOND_GRAN_DECK_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "bond_gran_kernel.h"
#include "sp_args.h"

// Per-atom layout of the store (doubles): header, then bond slots, then contact slots.
namespace BondGranLayout {
enum Header { H_NB = 0, H_NC, H_BROKEN_T, H_BROKEN_S, H_SIZE };
// bond slot: partner tag, L0, Fs[3], Mt, Mb[3], N[3] (unit normal of the last step, the
// frame Fs and Mb are stored in; all in the tag-ordered frame, acting on the higher tag)
enum BondSlot { B_TAG = 0, B_L0, B_FS, B_MT = B_FS + 3, B_MB, B_N = B_MB + 3, B_SIZE = B_N + 3 };
// contact slot: partner tag, shear spring[3]
enum ContactSlot { C_TAG = 0, C_SHEAR, C_SIZE = C_SHEAR + 3 };
}  // namespace BondGranLayout

namespace BondGran {

namespace detail {
inline std::string fmt(const char *f, const char *a = "", const char *b = "", const char *c = "")
{
  char msg[1200];
  snprintf(msg, sizeof(msg), f, a, b, c);
  return msg;
}
// "" and v set, or the error of a value that is not a number
inline std::string number(const char *kw, const char *val, double &v)
{
  if (PoreSP::parse_number(val, v)) return "";
  return fmt("Pair bond/gran: keyword '%s' needs a number, got '%s'", kw, val);
}
}  // namespace detail

// ---------------------------------------------------------------- pair_style keywords
// pair_style bond/gran [bond_create first|none|N|file F] [bond_tol t] [maxbond n] [maxcontact n]
//                      [break_file f] [break_vtk prefix N|none] [bond_write f|none] [seed s]
//                      [simd auto|off]
struct PairSettings {
  double bond_tol = 0.01;       // bond when gap < bond_tol * min(ri, rj)
  long long create_step = -1;   // -1: at the first run step; -2: never; else at that step
  int maxbond = 16, maxcontact = 16;
  std::string event_file;       // break_file (CSV)
  std::string vtk_prefix;       // break_vtk prefix, every vtk_every steps (0: none)
  int vtk_every = 0;
  std::string bond_file_in;     // bond_create file: bonds read from this file
  std::string bond_file_out;    // bond_write: bond list written at the end of each run
  long long seed = 0;           // strength scatter
  int simd = 1;                 // simd auto (1) | off (0)
};

// A re-issued pair_style keeps the earlier values of the keywords it does not name, except
// the file outputs and bond_create file, which are cleared first.
inline std::string parse_pair_settings(int narg, char **arg, PairSettings &s)
{
  using detail::fmt;
  s.bond_file_in.clear();
  s.bond_file_out.clear();
  s.event_file.clear();
  s.vtk_prefix.clear();
  s.vtk_every = 0;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const char *kw = arg[iarg];
    if (iarg + 1 >= narg) return fmt("Pair bond/gran: keyword '%s' needs a value", kw);
    const char *val = arg[iarg + 1];
    double v = 0.0;
    std::string err;
    if (strcmp(kw, "bond_create") == 0) {
      if (strcmp(val, "first") == 0)
        s.create_step = -1;
      else if (strcmp(val, "none") == 0)
        s.create_step = -2;
      else if (strcmp(val, "file") == 0) {
        if (iarg + 2 >= narg) return "Pair bond/gran: bond_create file needs a file name";
        s.create_step = -1;
        s.bond_file_in = arg[iarg + 2];
        ++iarg;
      } else {
        if (!PoreSP::parse_number(val, v) || v < 0 || v != std::floor(v))
          return fmt("Pair bond/gran: bond_create must be first, none, file F or a step >= 0, got '%s'", val);
        s.create_step = static_cast<long long>(v);
      }
    } else if (strcmp(kw, "bond_tol") == 0) {
      if (!(err = detail::number(kw, val, v)).empty()) return err;
      if (v < 0.0) return fmt("Pair bond/gran: bond_tol must be >= 0, got '%s'", val);
      s.bond_tol = v;
    } else if (strcmp(kw, "maxbond") == 0 || strcmp(kw, "maxcontact") == 0) {
      if (!(err = detail::number(kw, val, v)).empty()) return err;
      if (v < 1 || v != std::floor(v) || v > 1000)
        return fmt("Pair bond/gran: %s must be an integer in [1,1000], got '%s'", kw, val);
      (strcmp(kw, "maxbond") == 0 ? s.maxbond : s.maxcontact) = static_cast<int>(v);
    } else if (strcmp(kw, "break_file") == 0) {
      s.event_file = val;
    } else if (strcmp(kw, "break_vtk") == 0) {
      if (strcmp(val, "none") == 0) continue;  // break_vtk none: no VTK files (the default)
      if (iarg + 2 >= narg) return fmt("Pair bond/gran: keyword '%s' needs two values", kw);
      s.vtk_prefix = val;
      if (!(err = detail::number(kw, arg[iarg + 2], v)).empty()) return err;
      if (v < 1 || v != std::floor(v))
        return fmt("Pair bond/gran: break_vtk interval must be an integer >= 1, got '%s'", arg[iarg + 2]);
      s.vtk_every = static_cast<int>(v);
      ++iarg;
    } else if (strcmp(kw, "bond_write") == 0) {
      if (strcmp(val, "none") != 0) s.bond_file_out = val;
    } else if (strcmp(kw, "simd") == 0) {
      if (strcmp(val, "auto") == 0)
        s.simd = 1;
      else if (strcmp(val, "off") == 0)
        s.simd = 0;
      else
        return fmt("Pair bond/gran: simd must be auto or off, got '%s'", val);
    } else if (strcmp(kw, "seed") == 0) {
      if (!(err = detail::number(kw, val, v)).empty()) return err;
      if (v < 0 || v != std::floor(v) || v > 9.0e15)
        return fmt("Pair bond/gran: seed must be an integer >= 0, got '%s'", val);
      s.seed = static_cast<long long>(v);
    } else {
      return fmt("Pair bond/gran: unknown keyword '%s'", kw);
    }
  }
  return "";
}

// ---------------------------------------------------------------- pair_coeff keywords
/* pair_coeff I J keyword value ...
   contact: model hertz|linear (hertz), E [Pa], nu, kn [N/m], kt [N/m] (linear), e, mu,
            mu_r (0: no rolling resistance; unbonded contacts)
   bond:    bond parallel|brittle|none (parallel), lambda (1), kn_b [Pa/m] | Eb [Pa],
            ks_b [Pa/m] | kratio, sigma_t [Pa], coh [Pa], phi [deg], damp_b (0), mcf (1),
            strength none|normal|weibull (none), sigma_t_sd [Pa], coh_sd [Pa] (normal),
            weibull_m (weibull) */
struct PairCoeff {
  ContactParams contact;
  BondParams bond;
  // raw user values, kept apart from the derived constants
  double E = 0.0, nu = 0.0, e = 0.0;
};

// arg[0], arg[1]: the type ranges I J (named in messages); keywords from arg[2] on
inline std::string parse_pair_coeff(int narg, char **arg, PairCoeff &c)
{
  using detail::fmt;
  const double PI = 3.14159265358979323846;
  char msg[300];
  const double UNSET = -1.0;
  int model = HERTZ, bmode = BOND_PARALLEL, dist = DIST_NONE;
  double E = UNSET, nu = UNSET, kn = UNSET, kt = UNSET, e = UNSET, mu = UNSET, mu_r = 0.0;
  double lambda = 1.0, knb = UNSET, Eb = UNSET, ksb = UNSET, kratio = UNSET, st = UNSET, coh = UNSET,
         phi = UNSET, damp = 0.0, mcf = 1.0, sd_t = UNSET, sd_c = UNSET, wm = UNSET;
  struct Num { const char *kw; double *dst; double lo; bool open_lo; };
  const Num nums[] = {{"E", &E, 0, true},        {"nu", &nu, -1, true},       {"kn", &kn, 0, true},
                      {"kt", &kt, 0, false},     {"e", &e, 0, true},          {"mu", &mu, 0, false},
                      {"lambda", &lambda, 0, true}, {"kn_b", &knb, 0, true},  {"Eb", &Eb, 0, true},
                      {"ks_b", &ksb, 0, true},   {"kratio", &kratio, 0, true}, {"sigma_t", &st, 0, true},
                      {"coh", &coh, 0, true},    {"phi", &phi, 0, false},     {"damp_b", &damp, 0, false},
                      {"mcf", &mcf, 0, false},
                      {"mu_r", &mu_r, 0, false}, {"sigma_t_sd", &sd_t, 0, false}, {"coh_sd", &sd_c, 0, false},
                      {"weibull_m", &wm, 0, true}};
  for (int iarg = 2; iarg < narg; iarg += 2) {
    const char *kw = arg[iarg];
    if (iarg + 1 >= narg) return fmt("Pair bond/gran: pair_coeff keyword '%s' needs a value", kw);
    const char *val = arg[iarg + 1];
    if (strcmp(kw, "model") == 0) {
      if (strcmp(val, "hertz") == 0) model = HERTZ;
      else if (strcmp(val, "linear") == 0) model = LINEAR;
      else return fmt("Pair bond/gran: model must be hertz or linear, got '%s'", val);
      continue;
    }
    if (strcmp(kw, "strength") == 0) {
      if (strcmp(val, "none") == 0) dist = DIST_NONE;
      else if (strcmp(val, "normal") == 0) dist = DIST_NORMAL;
      else if (strcmp(val, "weibull") == 0) dist = DIST_WEIBULL;
      else return fmt("Pair bond/gran: strength must be none, normal or weibull, got '%s'", val);
      continue;
    }
    if (strcmp(kw, "bond") == 0) {
      if (strcmp(val, "parallel") == 0) bmode = BOND_PARALLEL;
      else if (strcmp(val, "brittle") == 0) bmode = BOND_BRITTLE;
      else if (strcmp(val, "none") == 0) bmode = BOND_NONE;
      else return fmt("Pair bond/gran: bond must be parallel, brittle or none, got '%s'", val);
      continue;
    }
    bool found = false;
    for (const Num &nm : nums)
      if (strcmp(kw, nm.kw) == 0) {
        double v = 0.0;
        const std::string err = detail::number(kw, val, v);
        if (!err.empty()) return err;
        if (v < nm.lo || (nm.open_lo && v == nm.lo)) {
          snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff %s must be %s %g, got '%s'", kw,
                   nm.open_lo ? ">" : ">=", nm.lo, val);
          return msg;
        }
        *nm.dst = v;
        found = true;
      }
    if (!found) return fmt("Pair bond/gran: unknown pair_coeff keyword '%s'", kw);
  }
#define BG_NEED(v, kw) \
  if ((v) == UNSET) return fmt("Pair bond/gran: pair_coeff %s %s needs '%s'", arg[0], arg[1], kw)
  c.E = E;
  c.nu = nu;
  c.e = e;
  BG_NEED(e, "e");
  BG_NEED(mu, "mu");
  if (e > 1.0) {
    snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff e must be in (0,1], got %g", e);
    return msg;
  }
  c.contact.model = model;
  c.contact.beta = beta_from_restitution(e);
  c.contact.mu = mu;
  c.contact.mu_r = mu_r;
  c.contact.Ystar = c.contact.Gstar = c.contact.kn = c.contact.kt = 0.0;
  if (model == HERTZ) {
    BG_NEED(E, "E");
    BG_NEED(nu, "nu");
    if (nu >= 0.5) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff nu must be < 0.5, got %g", nu);
      return msg;
    }
    c.contact.Ystar = ystar(E, nu);
    c.contact.Gstar = gstar(E, nu);
  } else {
    BG_NEED(kn, "kn");
    BG_NEED(kt, "kt");
    c.contact.kn = kn;
    c.contact.kt = kt;
  }
  contact_prepare(c.contact);
  c.bond.mode = bmode;
  c.bond.lambda = lambda;
  c.bond.kn = knb > 0 ? knb : -1.0;
  c.bond.Eb = Eb > 0 ? Eb : 0.0;
  c.bond.ks = ksb > 0 ? ksb : -1.0;
  c.bond.kratio = kratio > 0 ? kratio : 0.0;
  c.bond.damp = damp;
  if (mcf > 1.0) {
    snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff mcf must be in [0,1], got %g", mcf);
    return msg;
  }
  c.bond.mcf = mcf;
  c.bond.sigma_t = c.bond.coh = c.bond.tanphi = 0.0;
  if (bmode != BOND_NONE) {
    if (knb == UNSET && Eb == UNSET) return "Pair bond/gran: a bonded pair_coeff needs 'kn_b' or 'Eb'";
    if (knb != UNSET && Eb != UNSET) return "Pair bond/gran: give either 'kn_b' or 'Eb', not both";
    if (ksb == UNSET && kratio == UNSET) return "Pair bond/gran: a bonded pair_coeff needs 'ks_b' or 'kratio'";
    if (ksb != UNSET && kratio != UNSET) return "Pair bond/gran: give either 'ks_b' or 'kratio', not both";
    BG_NEED(st, "sigma_t");
    BG_NEED(coh, "coh");
    BG_NEED(phi, "phi");
    if (phi >= 90.0) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: pair_coeff phi must be in [0,90) degrees, got %g", phi);
      return msg;
    }
    c.bond.sigma_t = st;
    c.bond.coh = coh;
    c.bond.tanphi = std::tan(phi * PI / 180.0);
  }
#undef BG_NEED
  // strength scatter: each keyword only with its distribution
  if ((sd_t != UNSET || sd_c != UNSET) && dist != DIST_NORMAL)
    return "Pair bond/gran: pair_coeff 'sigma_t_sd' and 'coh_sd' need 'strength normal'";
  if (wm != UNSET && dist != DIST_WEIBULL) return "Pair bond/gran: pair_coeff 'weibull_m' needs 'strength weibull'";
  if (dist == DIST_NORMAL && sd_t == UNSET && sd_c == UNSET)
    return "Pair bond/gran: pair_coeff strength normal needs 'sigma_t_sd' and/or 'coh_sd'";
  if (dist == DIST_WEIBULL && wm == UNSET) return "Pair bond/gran: pair_coeff strength weibull needs 'weibull_m'";
  c.bond.dist = (bmode == BOND_NONE) ? DIST_NONE : dist;
  c.bond.sd_t = sd_t == UNSET ? 0.0 : sd_t;
  c.bond.sd_c = sd_c == UNSET ? 0.0 : sd_c;
  c.bond.weibull_m = wm == UNSET ? 0.0 : wm;
  return "";
}

// ---------------------------------------------------------------- bond files
// bond_create file F: lines "tag_a tag_b [L0 [Fs_x Fs_y Fs_z Mt Mb_x Mb_y Mb_z n_x n_y n_z]]"
// (the format bond_write writes; '#' starts a comment); without L0 the current centre
// distance is the bond's rest length (row[2] = -1), without the state it starts unloaded.
const int BOND_FILE_NCOL = 13;

// Reads the file into rows of BOND_FILE_NCOL (tag_a < tag_b); "" or the error.
inline std::string read_bond_rows(const std::string &path, std::vector<double> &rows)
{
  const int NCOL = BOND_FILE_NCOL;
  char msg[1200];
  rows.clear();
  FILE *fp = fopen(path.c_str(), "r");
  if (!fp) {
    snprintf(msg, sizeof(msg), "Pair bond/gran: cannot open bond file %s (bond_create file)", path.c_str());
    return msg;
  }
  char buf[4096];
  int lineno = 0;
  std::string err;
  while (fgets(buf, sizeof(buf), fp)) {
    ++lineno;
    char *hash = strchr(buf, '#');
    if (hash) *hash = '\0';
    double v[NCOL + 1];
    int n = 0;
    char *p = buf, *end = NULL;
    while (n <= NCOL) {
      v[n] = strtod(p, &end);
      if (end == p) break;
      ++n;
      p = end;
    }
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
    if (n == 0 && *p == '\0') continue;  // blank or comment
    const bool tags_ok = n >= 2 && v[0] >= 1 && v[1] >= 1 && v[0] == std::floor(v[0]) && v[1] == std::floor(v[1]) &&
                         v[0] != v[1];
    if (*p != '\0' || !(n == 2 || n == 3 || n == NCOL) || !tags_ok) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: bond file %s line %d: expected 'tag_a tag_b', 'tag_a tag_b L0' "
               "or the %d columns bond_write writes (two different positive tags)", path.c_str(), lineno, NCOL);
      err = msg;
      break;
    }
    double row[NCOL];
    for (int c = 0; c < NCOL; ++c) row[c] = 0.0;
    row[0] = std::min(v[0], v[1]);
    row[1] = std::max(v[0], v[1]);
    row[2] = (n >= 3) ? v[2] : -1.0;  // -1: rest length from the current distance
    if (n == NCOL) {
      // a file line is in the a < b frame already (written so); swapped tags would flip it
      if (v[0] > v[1]) {
        snprintf(msg, sizeof(msg), "Pair bond/gran: bond file %s line %d: with the bond state, tag_a < tag_b",
                 path.c_str(), lineno);
        err = msg;
        break;
      }
      for (int c = 3; c < NCOL; ++c) row[c] = v[c];
    }
    rows.insert(rows.end(), row, row + NCOL);
  }
  fclose(fp);
  if (!err.empty()) return err;
  // a bond listed twice (in either order)
  std::vector<std::pair<double, double> > pairs;
  for (size_t q = 0; q < rows.size(); q += NCOL) pairs.push_back(std::make_pair(rows[q], rows[q + 1]));
  std::sort(pairs.begin(), pairs.end());
  for (size_t q = 1; q < pairs.size(); ++q)
    if (pairs[q] == pairs[q - 1]) {
      snprintf(msg, sizeof(msg), "Pair bond/gran: bond file %s lists the bond %.0f-%.0f twice", path.c_str(),
               pairs[q].first, pairs[q].second);
      return msg;
    }
  return "";
}

// One row of bond_write from a store bond slot b of the atom with tag ta (< b[B_TAG]).
inline void bond_file_row(double ta, const double *b, double *row)
{
  using namespace BondGranLayout;
  const double r[BOND_FILE_NCOL] = {ta, b[B_TAG], b[B_L0], b[B_FS], b[B_FS + 1], b[B_FS + 2], b[B_MT],
                                    b[B_MB], b[B_MB + 1], b[B_MB + 2], b[B_N], b[B_N + 1], b[B_N + 2]};
  for (int c = 0; c < BOND_FILE_NCOL; ++c) row[c] = r[c];
}

// The store bond slot b (partner tag other) from a file row (the inverse of bond_file_row).
inline void bond_slot_from_row(const double *row, double other, double *b)
{
  using namespace BondGranLayout;
  for (int c = 0; c < B_SIZE; ++c) b[c] = 0.0;
  b[B_TAG] = other;
  b[B_L0] = row[2];
  for (int c = 0; c < 3; ++c) {
    b[B_FS + c] = row[3 + c];
    b[B_MB + c] = row[7 + c];
    b[B_N + c] = row[10 + c];
  }
  b[B_MT] = row[6];
}

// bond_write: all rows (gathered from every rank), sorted by (tag_a, tag_b), 17 digits, so
// that bond_create file reads back the same rest lengths and state on any rank count.
// false: the file cannot be opened.
inline bool write_bond_rows(const std::string &path, long long step, const std::vector<double> &all)
{
  const int NCOL = BOND_FILE_NCOL;
  const int nrow = static_cast<int>(all.size() / NCOL);
  std::vector<int> order(nrow);
  for (int q = 0; q < nrow; ++q) order[q] = q;
  std::sort(order.begin(), order.end(), [&](int p, int q) {
    return all[p * NCOL] < all[q * NCOL] || (all[p * NCOL] == all[q * NCOL] && all[p * NCOL + 1] < all[q * NCOL + 1]);
  });
  FILE *fp = fopen(path.c_str(), "w");
  if (!fp) return false;
  fprintf(fp, "# bond/gran bonds at step %lld, %d bonds (pair_style bond/gran bond_write; read "
              "with bond_create file)\n# tag_a tag_b L0 Fs_x Fs_y Fs_z Mt Mb_x Mb_y Mb_z n_x n_y n_z\n",
          step, nrow);
  for (int q : order) {
    const double *r = &all[q * NCOL];
    fprintf(fp, "%.0f %.0f", r[0], r[1]);
    for (int c = 2; c < NCOL; ++c) fprintf(fp, " %.17g", r[c]);
    fprintf(fp, "\n");
  }
  fclose(fp);
  return true;
}

}  // namespace BondGran

#endif
