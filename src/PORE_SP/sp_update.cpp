// sp_update.cpp - the pressure update of fix sp/porepressure (sp_update.h), host-independent.
#include "sp_update.h"
#include "sp_ieee.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "sp_poro.h"
#include "sp_simd.h"

namespace PoreSP {

namespace {
// Only interior grains (the moment matrix near the identity, no surface: psi = 0) count
// as evidence of an unstable coupling, which grows in the interior first. Grains at a
// free face, on a crack or in a small fragment measure their strain poorly and can
// compact legitimately (a grain crossing an open crack and hitting the other face).
const double WELL_CONDITIONED = 0.75;
const int CALIBRATE_EVERY = 40;
const double PSI_FULL = 0.05;  // calibrate: the psi at which a neighbour excludes in full

double smoothstep(double lo, double hi, double x)
{
  if (x <= lo) return 1.0;
  if (x >= hi) return 0.0;
  const double t = (x - lo) / (hi - lo);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}
}  // namespace

double Params::storage(double n) const { return PoreSP::storage(n, Kf, Ks); }
double Params::mobility(double n) const { return (kozeny ? kozeny_carman(k0, n0, n, k_cap) : k0) / mu; }

Update::Update(const Params &p) : P_(p)
{
  kern_.set(P_.kernel, P_.dim, P_.h);
  eta2_ = eta2_factor() * P_.h * P_.h;
  for (int a = 0; a < 3; ++a) {
    abar[a] = 0.0;
    for (int b = 0; b < 3; ++b) C[a][b] = 0.0;
  }
}

double Update::gx(const double *x) const
{
  return P_.rho_f * (P_.g[0] * x[0] + P_.g[1] * x[1] + P_.g[2] * x[2]);
}

void Update::invalidate()
{
  frozen_.invalidate();
  list_valid_ = false;
}

/* ---------------------------------------------------------------------- */
// Full geometry: candidates (kept while valid), kernel sums, Omega and the mobility,
// forwarded to the ghosts.
void Update::refresh(const Frame &f, double *const *rows, Comm &c)
{
  nlocal = f.nlocal;
  nall = f.nall;
  xs.assign(f.x, f.x + 3 * static_cast<size_t>(nall));
  bool build = !list_valid_ || pairs.nlocal != nlocal;
  if (!build && f.host_rebuilt) build = !candidates_valid(f, c);
  if (build) {
    pairs.build(nlocal, nall, xs.data(), f.active, kern_.support() + f.skin);
    list_valid_ = true;
    build_tag_.assign(f.tag, f.tag + nall);
    build_active_.assign(f.active, f.active + nall);
    xbuild_ = xs;
  }
  vol.resize(nall);
  const double fd = (P_.dim == 3) ? 4.0 / 3.0 * M_PI : M_PI;
  for (int i = 0; i < nall; ++i) {
    const double r = f.radius[i];
    vol[i] = (P_.dim == 3) ? fd * r * r * r : fd * r * r;
  }
  // With a constant permeability every kappa is k0/mu, so kappa_ij is one constant,
  // folded into the Laplacian weights here; Kozeny-Carman multiplies per pair later.
  const double kc = P_.k0 / P_.mu;
  S.resize(nlocal);
  SP_SWEEP(P_.simd, half_geometry, pairs, xs.data(), kern_, eta2_, P_.kozeny ? 1.0 : kc, vol.data(), S.data(),
           P_.geometry_tol > 0.0 ? &frozen_.pw_ : nullptr);
  om.assign(nall, 0.0);
  kap.assign(nall, 0.0);
  ss.assign(nlocal, 1.0);
  for (int i = 0; i < nlocal; ++i) {
    if (!f.active[i]) continue;
    double *r = rows[i];
    r[COL_S] = S[i];
    om[i] = vol[i] / S[i];
    const double n = (r[COL_S0] > 0.0) ? r[COL_N] : P_.n0;
    kap[i] = P_.mobility(n);
    ss[i] = P_.storage(n);
    r[COL_KAPPA] = kap[i];
  }
  c.forward(om.data(), 1);
  c.forward(kap.data(), 1);
}

// After a host list rebuild: whether the candidates (cut 2h + skin at the positions of
// their build) still hold every pair inside 2h. They do while the same atoms sit in the
// same slots, owned and ghost, and none has moved skin/2 since the build.
bool Update::candidates_valid(const Frame &f, Comm &c) const
{
  double bad = (f.nall != static_cast<int>(build_tag_.size())) ? 1.0 : 0.0;
  const double lim2 = 0.25 * f.skin * f.skin;
  for (int i = 0; i < f.nall && bad == 0.0; ++i) {
    if (f.tag[i] != build_tag_[i] || (f.active[i] != 0) != (build_active_[i] != 0)) bad = 1.0;
    const double *xb = &xbuild_[3 * static_cast<size_t>(i)], *x = f.x + 3 * static_cast<size_t>(i);
    const double d0 = x[0] - xb[0], d1 = x[1] - xb[1], d2 = x[2] - xb[2];
    if (d0 * d0 + d1 * d1 + d2 * d2 >= lim2) bad = 1.0;
  }
  c.max(&bad, 1);
  return bad == 0.0;
}

// Reference state of atoms that have none yet (first run, or inserted later). The host
// has put their initial pressure into COL_P.
void Update::init_new(const Frame &f, double *const *rows)
{
  for (int i = 0; i < nlocal; ++i) {
    double *r = rows[i];
    if (!f.active[i] || r[COL_S0] > 0.0) continue;
    r[COL_S0] = S[i];
    r[COL_N] = P_.n0;
    r[COL_EPSDOT] = r[COL_EPSV] = r[COL_CAV] = r[COL_EPSB] = 0.0;
    r[COL_P0] = r[COL_P];
    // an initial pressure below p_cav is a cavitated start
    cavitation(r[COL_P], r[COL_CAV], P_.storage(P_.n0), P_.p_cav);
    const double *xu = (f.xu ? f.xu : f.x) + 3 * static_cast<size_t>(i);
    for (int d = 0; d < 3; ++d) r[COL_XPX + d] = xu[d];
  }
}

// Displacement of the owned over the interval (unwrapped), to the ghosts when the
// strain sweep needs it.
void Update::displacement(const Frame &f, double *const *rows, Comm &c, bool need)
{
  if (need) disp.assign(3 * static_cast<size_t>(f.nall), 0.0);
  for (int i = 0; i < f.nlocal; ++i) {
    if (!f.active[i]) continue;
    double *r = rows[i];
    const double *xu = (f.xu ? f.xu : f.x) + 3 * static_cast<size_t>(i);
    for (int d = 0; d < 3; ++d) {
      if (need) disp[3 * i + d] = xu[d] - r[COL_XPX + d];
      r[COL_XPX + d] = xu[d];
    }
  }
  if (need) c.forward(disp.data(), 3);
}

/* ---------------------------------------------------------------------- */

void FullGeometry::strain(Update &u, const Frame &f, Comm &c)
{
  const Params &P = u.P_;
  const int nl = u.nlocal;
  const bool keep = P.geometry_tol > 0.0;
  u.acc.resize(NDIV * static_cast<size_t>(nl));
  u.div.resize(nl);
  u.diag.resize(nl);
  u.Lf.resize(6 * static_cast<size_t>(nl));
  u.lam.resize(nl);
  u.shep.resize(nl);
  u.mtr.resize(nl);
  if (keep) {
    u.frozen_.Ls_.resize(6 * static_cast<size_t>(nl));
    u.frozen_.diagsum_.resize(nl);
  }
  if (P.adjoint) u.lsx.resize(6 * static_cast<size_t>(u.nall));
  u.images_.clear();
  u.images_ready_ = P.adjoint;
  u.asurf.resize(3 * static_cast<size_t>(nl));
  DivOut out{u.div.data(),  u.diag.data(), u.Lf.data(), u.lam.data(), u.shep.data(), u.mtr.data(),
             keep ? u.frozen_.Ls_.data() : (P.adjoint ? u.lsx.data() : nullptr),
             keep ? u.frozen_.diagsum_.data() : nullptr, u.asurf.data()};
  // lam decides the correction floor, the surface weight and the stability count only:
  // above their thresholds, and between the floor and surf_lo, a stand-in will do
  LamNeed lam_need;
  lam_need.above = std::max(CORRECTION_FLOOR, std::max(P.surf_hi, WELL_CONDITIONED));
  if (P.surf_lo > CORRECTION_FLOOR) {
    lam_need.flat_lo = CORRECTION_FLOOR;
    lam_need.flat_hi = P.surf_lo;
  }
  SP_SWEEP(P.simd, half_divergence_diag, u.pairs, u.xs.data(), u.om.data(), u.disp.data(), P.dim,
           u.planes_.data(), static_cast<int>(u.planes_.size()), u.kern_,
           P.kozeny ? u.kap.data() : nullptr, u.ss.data(), u.acc.data(), out, lam_need,
           P.adjoint ? &u.images_ : nullptr);
  u.omh.resize(nl);
  u.psi.resize(nl);
  for (int i = 0; i < nl; ++i) {
    u.omh[i] = u.om[i] * u.shep[i];
    u.psi[i] = (P.traction && f.active[i]) ? smoothstep(P.surf_lo, P.surf_hi, u.lam[i]) : 0.0;
  }
  // the calibration is a statistic of the whole pack, which changes slowly: at the start
  // of a run and every CALIBRATE_EVERY full geometries (at every geometry it would cost
  // about as much as the strain sweep); counted from the run's start, so a restarted run
  // repeats it. Measured on the sealed dilatancy rig to past its peak: phi changes by a
  // median 1.5e-6 (99%: 8e-5) relative over 30 geometries.
  if (u.since_calibration_ == 0 || u.since_calibration_ >= CALIBRATE_EVERY) {
    u.calibrate(f, c);
    u.since_calibration_ = 0;
  }
  ++u.since_calibration_;
  // The diffusion rows on the calibrated scale, with the fluid volume of row i on Omega^:
  // Omega^_i S_s dp_i = sum_k Omega_i Omega_k c_ik (p_k - p_i) / mbar, a symmetric flux,
  // so the fluid content sum Omega^ S_s p is what is conserved (diag came with the sweep)
  u.ssd.resize(nl);
  for (int i = 0; i < nl; ++i) {
    const double s = (u.shep[i] > 0.0) ? u.mbar_ * u.shep[i] : 1.0;  // (0: not in the group)
    u.ssd[i] = u.ss[i] * s;
    u.diag[i] /= s;
  }
}

void FullGeometry::force_terms(Update &u)
{
  const int nl = u.nlocal;
  // G alone: the surface vectors came with the strain sweep of this geometry
  u.ga.resize(4 * static_cast<size_t>(nl));
  SP_SWEEP(u.P_.simd, half_gradient, u.pairs, u.xs.data(), u.om.data(), u.u.data(), u.ga.data());
  u.fint.resize(3 * static_cast<size_t>(nl));
  for (int i = 0; i < nl; ++i) {
    double LG[3];
    sym_apply(&u.Lf[6 * static_cast<size_t>(i)], &u.ga[4 * static_cast<size_t>(i)], LG);
    for (int d = 0; d < 3; ++d) u.fint[3 * i + d] = -u.omh[i] * LG[d];
  }
}

/* ---------------------------------------------------------------------- */
// Frozen geometry: the reference of the last full update, while usable.

void FrozenGeometry::capture(Update &u, const Frame &f)
{
  const int nl = u.nlocal;
  nall_ref_ = f.nall;
  xref_ = u.xs;
  Dprev_.assign(nl, 0.0);
  aref_ = u.asurf;
  img_.clear();
  frozen_images(u.pairs, u.xs.data(), u.om.data(), f.walls.data(), static_cast<int>(f.walls.size()),
                u.kern_, u.P_.dim, Ls_.data(), img_);
  SP_SWEEP(u.P_.simd, frozen_pair_data, u.pairs, u.xs.data(), pw_.data(), u.om.data(), Ls_.data(), pairs_);
  wall_ref_.clear();
  for (const Plane &p : f.walls) wall_ref_.push_back(p.pos);
  for (const DrainedPlane &p : f.drained_walls) wall_ref_.push_back(p.pos);
  valid_ = true;
  need_refresh_ = false;
}

// Usable while a reference is in place, no two neighbours moved tol h apart since
// (need_refresh_), and the host has not rebuilt its lists. Indices change only at a
// rebuild (atoms migrate, are sorted, inserted or deleted, ghosts come out in another
// order, periodic images are remapped), and a rebuild migrates atoms on one number of
// ranks and not on another: ending the reference at every rebuild (a global decision of
// the host) keeps the refreshes, and so the fields, the same on any number of ranks.
bool FrozenGeometry::usable(Update &u, const Frame &f, Comm &c)
{
  double change = (!valid_ || need_refresh_ || f.host_rebuilt || f.nall != nall_ref_ ||
                   f.nlocal != static_cast<int>(Dprev_.size()) ||
                   f.walls.size() + f.drained_walls.size() != wall_ref_.size())
                      ? 1.0
                      : 0.0;
  c.max(&change, 1);
  return change == 0.0;
}

void FrozenGeometry::strain(Update &u, const Frame &f, Comm &c)
{
  const int nl = u.nlocal, na = u.nall;
  U_.assign(3 * static_cast<size_t>(na), 0.0);
  for (int i = 0; i < nl; ++i)
    if (f.active[i])
      for (int d = 0; d < 3; ++d) U_[3 * i + d] = f.x[3 * i + d] - xref_[3 * i + d];
  c.forward(U_.data(), 3);
  std::vector<Plane> planes = f.walls;
  std::vector<double> du(planes.size());
  for (size_t k = 0; k < planes.size(); ++k) du[k] = planes[k].pos - wall_ref_[k];
  u.div.resize(nl);
  dA_.resize(3 * static_cast<size_t>(nl));
  double mx = SP_SWEEP(u.P_.simd, frozen_strain_surface, u.pairs, pairs_, U_.data(), img_.data(), img_.size(),
                       planes.data(), du.data(), u.div.data(), dA_.data());
  for (int i = 0; i < nl; ++i) {
    const double D = u.div[i];
    u.div[i] = D - Dprev_[i];
    Dprev_[i] = D;
  }
  c.max(&mx, 1);
  last_rel_ = std::sqrt(mx) / u.P_.h;
  if (last_rel_ > u.P_.geometry_tol) need_refresh_ = true;
  u.diag.resize(nl);
  u.ssd.resize(nl);
  for (int i = 0; i < nl; ++i) {
    u.ssd[i] = u.ss[i] * ((u.shep[i] > 0.0) ? u.mbar_ * u.shep[i] : 1.0);
    u.diag[i] = f.active[i] ? diagsum_[i] / u.ssd[i] : 0.0;
  }
}

void FrozenGeometry::force_terms(Update &u)
{
  const int nl = u.nlocal;
  u.fint.resize(3 * static_cast<size_t>(nl));
  SP_SWEEP(u.P_.simd, frozen_interior_force, u.pairs, pairs_, u.u.data(), u.fint.data());
  u.asurf.resize(3 * static_cast<size_t>(nl));
  for (int i = 0; i < nl; ++i) {
    // frozen_interior_force gives -Omega_i G_i with the reference Omega
    double *F = &u.fint[3 * static_cast<size_t>(i)];
    const double s = (u.om[i] > 0.0) ? u.omh[i] / u.om[i] : 0.0;
    double LG[3];
    sym_apply(&u.Lf[6 * static_cast<size_t>(i)], F, LG);
    for (int d = 0; d < 3; ++d) {
      F[d] = s * LG[d];
      u.asurf[3 * i + d] = aref_[3 * i + d] + dA_[3 * i + d];
    }
  }
}

/* ---------------------------------------------------------------------- */

// The working pressure u = p - rho_f g.x (the excess over hydrostatic; p itself without
// gravity), owned from the rows, then to the ghosts.
void Update::working_pressure(const Frame &f, double *const *rows, Comm &c)
{
  u.assign(nall, 0.0);
  const bool grav = P_.gravity();
  for (int i = 0; i < nlocal; ++i)
    if (f.active[i]) u[i] = rows[i][COL_P] - (grav ? gx(f.x + 3 * i) : 0.0);
  c.forward(u.data(), 1);
}

// Drained particles (Dirichlet): the group's value (+ rho_f g.x with gravity).
void Update::pressure_bounds(const Frame &f, double *const *rows)
{
  if (!f.held) return;
  const bool grav = P_.gravity();
  for (int i = 0; i < nlocal; ++i)
    if (f.active[i] && f.held[i] >= 0) {
      rows[i][COL_P] = f.held_p[f.held[i]] + (grav ? gx(f.x + 3 * i) : 0.0);
      rows[i][COL_CAV] = 0.0;
    }
}

// Mode drained: every grain at the drained boundaries' one value (+ rho_f g.x with
// gravity), the steady state of a uniformly drained body. Different boundary values
// would drive a steady flow, which this mode does not solve.
Status Update::drained_state(const Frame &f, double *const *rows)
{
  Status s;
  double v = 0.0;
  int nv = 0;
  auto take = [&](double x) {
    if (nv && std::fabs(x - v) > 1e-12 * std::max(std::fabs(x), std::fabs(v))) {
      s.code = Status::MODE;
      char msg[256];
      snprintf(msg, sizeof(msg), "mode drained: the drained boundaries hold different pressures (%g and %g Pa); "
               "the steady flow between them is not modelled, use mode coupled", v, x);
      s.message = msg;
    }
    v = x;
    ++nv;
  };
  for (int k = 0; k < f.nheld; ++k) take(f.held_p[k]);
  for (const DrainedPlane &w : f.drained_walls) take(w.value);
  if (s.code != Status::OK) return s;
  if (!nv) {
    s.code = Status::MODE;
    s.message = "mode drained needs a drained boundary (keyword drained or drained_wall)";
    return s;
  }
  const bool grav = P_.gravity();
  for (int i = 0; i < nlocal; ++i)
    if (f.active[i]) {
      rows[i][COL_P] = v + (grav ? gx(f.x + 3 * i) : 0.0);
      rows[i][COL_CAV] = 0.0;
    }
  return s;
}

double Update::drainage_length(const Frame &f, Comm &c, bool *sealed)
{
  const double INF = std::numeric_limits<double>::infinity();
  std::vector<double> d(nall, INF);
  for (int i = 0; i < nlocal; ++i) {
    if (!f.active[i]) continue;
    if (f.held && f.held[i] >= 0) d[i] = 0.0;
    for (const DrainedPlane &w : f.drained_walls) d[i] = std::min(d[i], std::fabs(f.x[3 * i + w.axis] - w.pos));
  }
  double any = 0.0;
  for (int i = 0; i < nlocal; ++i)
    if (d[i] < INF) any = 1.0;
  c.max(&any, 1);
  *sealed = any == 0.0;
  if (*sealed) {
    double ext[6] = {-1e300, -1e300, -1e300, -1e300, -1e300, -1e300};  // max x, max -x
    for (int i = 0; i < nlocal; ++i)
      if (f.active[i])
        for (int k = 0; k < 3; ++k) {
          ext[k] = std::max(ext[k], f.x[3 * i + k]);
          ext[3 + k] = std::max(ext[3 + k], -f.x[3 * i + k]);
        }
    c.max(ext, 6);
    double L = 0.0;
    for (int k = 0; k < P_.dim; ++k)
      if (ext[k] > -1e300) L = std::max(L, 0.5 * (ext[k] + ext[3 + k]));
    return L;
  }
  // Bellman-Ford relaxation along the kernel pairs: each rank improves its owned grains
  // from their neighbours (the half list holds every pair of an owned grain on its rank),
  // then forwards to the ghosts, until nothing changes anywhere
  for (int it = 0; it < 100000; ++it) {
    c.forward(d.data(), 1);
    double changed = 0.0;
    for (int i = 0; i < nlocal; ++i)
      for (int q = pairs.first[i]; q < pairs.first[i + 1]; ++q) {
        const int j = pairs.j[q];
        const double *a = &xs[3 * static_cast<size_t>(i)], *b = &xs[3 * static_cast<size_t>(j)];
        const double r = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                   (a[2] - b[2]) * (a[2] - b[2]));
        if (d[j] + r < d[i] * (1.0 - 1e-12)) { d[i] = d[j] + r; changed = 1.0; }
        if (j < nlocal && d[i] + r < d[j] * (1.0 - 1e-12)) { d[j] = d[i] + r; changed = 1.0; }
      }
    c.max(&changed, 1);
    if (changed == 0.0) break;
  }
  double L = 0.0;
  for (int i = 0; i < nlocal; ++i)
    if (f.active[i] && d[i] < INF) L = std::max(L, d[i]);
  c.max(&L, 1);
  return L;
}

// Source over the interval: porosity, strains, and dp = -alpha deps / S_s (S_s of the
// porosity before the increment), with the cavity taking what p cannot.
Status Update::source(const Frame &f, double *const *rows, double dt, Comm &c)
{
  // 0: largest compaction of an interior grain, 1: interior grains compacting more than
  // max_compaction, 2: interior grains (sums and the max in separate reductions)
  double worst = 0.0, cnt[2] = {0.0, 0.0};
  for (int i = 0; i < nlocal; ++i) {
    if (!f.active[i]) continue;
    double *r = rows[i];
    const double deps = div[i];
    int clamped;
    r[COL_N] = porosity_after(r[COL_N], deps, P_.n_min, P_.n_max, &clamped);
    r[COL_EPSV] += deps;
    r[COL_EPSDOT] = (dt > 0.0) ? deps / dt : 0.0;
    if (!(f.held && f.held[i] >= 0) && P_.mode != MODE_DRAINED) {
      r[COL_P] -= P_.alpha * deps / ss[i];
      cavitation(r[COL_P], r[COL_CAV], ss[i], P_.p_cav);
    }
    if (!std::isfinite(deps)) worst = std::numeric_limits<double>::infinity();
    if (lam[i] > WELL_CONDITIONED) {
      worst = std::max(worst, -deps);
      cnt[1] += 1.0;
      if (-deps > P_.max_compaction) cnt[0] += 1.0;
    }
  }
  c.max(&worst, 1);
  c.sum(cnt, 2);
  Status s;
  // A quasi-static skeleton compacts by far less than 5% between two updates; where many
  // interior grains do, the explicit fluid-solid coupling has gone unstable (undrained
  // stiffening, P5), which grows everywhere at once. A few grains can compact that much
  // legitimately (a grain of a fragment hitting another), and dilation is not checked:
  // fragments separate.
  if (!std::isfinite(worst) || cnt[0] > std::max(3.0, 0.01 * cnt[1])) {
    s.code = Status::UNSTABLE;
    char msg[256];
    snprintf(msg, sizeof(msg), "volumetric compaction up to %g in one update on %.0f interior particles", worst,
             cnt[0]);
    s.message = msg;
  }
  return s;
}

Status Update::diffuse(const Frame &f, double *const *rows, double dt, Comm &c)
{
  Status st;
  free_.assign(nlocal, 0);
  for (int i = 0; i < nlocal; ++i) free_[i] = f.active[i] && !(f.held && f.held[i] >= 0);
  // drained walls: image terms of the rows next to each plane (on the geometry in use,
  // so on the reference plane while frozen); they join the diagonal
  img_.clear();
  wmom_.clear();
  const size_t nsw = f.walls.size(), ndw = f.drained_walls.size();
  auto plane = [&](size_t k) { return frozen_now_ ? frozen_.wall_ref_[nsw + k] : f.drained_walls[k].pos; };
  std::vector<size_t> img_first(ndw + 1);
  for (size_t k = 0; k < ndw; ++k) {
    const DrainedPlane &w = f.drained_walls[k];
    img_first[k] = img_.size();
    half_dirichlet_images(pairs, xs.data(), om.data(), kap.data(), ssd.data(), eta2_, kern_, w.axis, plane(k),
                          w.value, img_);
  }
  img_first[ndw] = img_.size();
  for (const ImageTerm &t : img_) diag[t.i] += t.c;
  // and their rows' first-moment terms (sp_sweeps.h), each plane with its own images
  for (size_t k = 0; k < ndw; ++k) {
    const DrainedPlane &w = f.drained_walls[k];
    half_wall_moments(pairs, xs.data(), om.data(), ssd.data(), img_.data() + img_first[k],
                      img_first[k + 1] - img_first[k], diag.data(), w.axis, plane(k), w.value, 1e-3 * P_.h, wmom_);
  }
  for (const WallMomentTerm &t : wmom_)
    if (t.k > 0.0) diag[t.i] += t.k;
  double dmax = 0.0;
  for (int i = 0; i < nlocal; ++i)
    if (free_[i]) dmax = std::max(dmax, diag[i]);
  c.max(&dmax, 1);
  dt_limit_ = (dmax > 0.0) ? 1.0 / dmax : std::numeric_limits<double>::infinity();
  nsub_ = 0;
  cg_defect_ = 0.0;
  if (dt <= 0.0 || dmax <= 0.0) return st;
  if (!std::isfinite(dmax)) {
    st.code = Status::NONFINITE;
    st.message = "non-finite diffusion coefficients (porosity, Omega or permeability out of range)";
    return st;
  }
  return P_.implicit ? implicit_step(f, rows, dt, c) : explicit_cycles(f, rows, dt, c);
}

void Update::diffusion_rate(const double *v, bool affine, double *out) const
{
  SP_SWEEP(P_.simd, half_apply, pairs, om.data(), v, ssd.data(), out);
  for (const ImageTerm &t : img_) out[t.i] += affine ? image_rate(t, v) : -t.c * (v[t.j] + v[t.i]);
  for (const WallMomentTerm &t : wmom_) out[t.i] += affine ? wall_moment_rate(t, v) : -t.k * v[t.i];
}

// Cavitation of owned row i on the working pressure (p = u + rho_f g.x with gravity).
void Update::cavitate(const Frame &f, double *const *rows, int i)
{
  const double h = P_.gravity() ? gx(f.x + 3 * i) : 0.0;
  double p = u[i] + h;
  cavitation(p, rows[i][COL_CAV], ss[i], P_.p_cav);
  u[i] = p - h;
}

// Explicit Euler sub-cycles below the stability limit, cavitation after each.
Status Update::explicit_cycles(const Frame &f, double *const *rows, double dt, Comm &c)
{
  Status st;
  const double want = std::ceil(dt / (P_.substep_safety * dt_limit_));
  if (want > P_.max_substeps) {
    st.code = Status::SUBSTEPS;
    char msg[256];
    snprintf(msg, sizeof(msg), "diffusion needs %g sub-cycles per update (explicit limit %g s, interval %g s)",
             want, dt_limit_, dt);
    st.message = msg;
    return st;
  }
  nsub_ = std::max(1, static_cast<int>(want));
  const double dts = dt / nsub_;
  const bool grav = P_.gravity(), cav = std::isfinite(P_.p_cav);
  lap_.resize(nlocal);
  for (int sub = 0; sub < nsub_; ++sub) {
    if (sub > 0) c.forward(u.data(), 1);
    diffusion_rate(u.data(), true, lap_.data());
    for (int i = 0; i < nlocal; ++i) {
      if (!free_[i]) continue;
      u[i] += dts * lap_[i];
      if (cav) cavitate(f, rows, i);
    }
  }
  for (int i = 0; i < nlocal; ++i)
    if (free_[i]) rows[i][COL_P] = u[i] + (grav ? gx(f.x + 3 * i) : 0.0);
  c.forward(u.data(), 1);
  return st;
}

// Backward Euler over the whole interval (sp_implicit.h), then cavitation once: the
// cavity is a constraint on p, not part of the linear system, so it is split off as the
// explicit step splits it off per sub-cycle (first order in dt either way).
Status Update::implicit_step(const Frame &f, double *const *rows, double dt, Comm &c)
{
  Status st;
  std::vector<double> &w = cgw_, &d = cgd_;  // kept between updates: no allocation per update
  w.resize(nlocal);
  d.resize(nlocal);
  for (int i = 0; i < nlocal; ++i) w[i] = om[i] * ssd[i];
  lap_.resize(nlocal);
  diffusion_rate(u.data(), true, lap_.data());  // R(u_old); u is forwarded
  u0_.assign(u.begin(), u.end());
  const CGResult r = backward_euler_cg(
      nlocal, nall, free_.data(), w.data(), diag.data(), dt, lap_.data(),
      [this](const double *v, double *out) { diffusion_rate(v, false, out); }, c, P_.cg_tol, P_.cg_maxiter, cg_,
      d.data());
  nsub_ = r.iterations;
  cg_defect_ = r.defect;
  if (!r.converged) {
    st.code = Status::CG;
    char msg[320];
    if (r.indefinite)
      snprintf(msg, sizeof(msg), "implicit diffusion: the system is not positive definite at CG iteration %d "
               "(non-finite coefficients, or drained-wall first-moment terms below -A_ii)", r.iterations);
    else
      snprintf(msg, sizeof(msg), "implicit diffusion: CG did not converge in %d iterations (relative defect %g, "
               "cg_tol %g; explicit limit %g s, interval %g s)", r.iterations, r.defect, P_.cg_tol, dt_limit_, dt);
    st.message = msg;
    return st;
  }
  // The fluxes of the interval evaluated at the solution u*: u_new = u_old + dt R(u*) is
  // in flux form, so the fluid leaving one row enters another to round-off whatever
  // cg_tol, and u_new - u* = -F(u*) is within the stopping test's bound.
  for (int i = 0; i < nlocal; ++i)
    if (free_[i]) u[i] = u0_[i] + d[i];
  c.forward(u.data(), 1);
  diffusion_rate(u.data(), true, lap_.data());
  const bool grav = P_.gravity(), cav = std::isfinite(P_.p_cav);
  for (int i = 0; i < nlocal; ++i) {
    if (!free_[i]) continue;
    u[i] = u0_[i] + dt * lap_[i];
    if (cav) cavitate(f, rows, i);
    rows[i][COL_P] = u[i] + (grav ? gx(f.x + 3 * i) : 0.0);
  }
  c.forward(u.data(), 1);
  return st;
}

// Volume (area in 2D) of the part of a sphere (disc) of radius a at centre distance d
// inside a ball of radius R: the lens of two intersecting spheres (discs).
static double sphere_in_ball(double d, double R, double a, int dim)
{
  const double small = std::min(a, R);
  const double vs = (dim == 3) ? 4.0 / 3.0 * M_PI * small * small * small : M_PI * small * small;
  if (d >= R + a) return 0.0;
  if (d <= std::fabs(R - a)) return vs;
  if (dim == 2) {
    const double c1 = (d * d + a * a - R * R) / (2.0 * d * a), c2 = (d * d + R * R - a * a) / (2.0 * d * R);
    const double s = (-d + a + R) * (d + a - R) * (d - a + R) * (d + a + R);
    return a * a * std::acos(c1) + R * R * std::acos(c2) - 0.5 * std::sqrt(s > 0.0 ? s : 0.0);
  }
  const double t = R + a - d;
  return M_PI * t * t * (d * d + 2.0 * d * (R + a) - 3.0 * (R - a) * (R - a)) / (12.0 * d);
}

// Calibration of the kernel sums on the pack's own interior (at the start of a run and
// every CALIBRATE_EVERY full geometries), from the grains with no surface grain among
// their kernel neighbours ("deep"; weighted, see wd below, so the sums are continuous):
//  - the interior solid fraction phi, measured exactly: the solid volume inside balls of
//    radius R (lens volumes) centred on the points of a fixed grid (spacing R, turned,
//    anchored at the origin) that lie within D of a deep grain and are nearest to it
//    (ties to the lower tag): every point has the same chance whatever the packing, and
//    counts once on any number of ranks. Why not the kernel sum S:
//    centred on a grain it counts the grain's own volume at the kernel's peak and reads
//    4-9% above the true solid fraction on dense random packs (h/d 1.0-1.5, measured);
//    a ball centred on a grain is biased the same way (3-8%). The body's volume
//    (traction_normalisation) is the solid volume over phi.
//  - mbar, the mean of tr M / dim: M is the identity for exact quadrature, and the
//    Brookshaw Laplacian of x^2 is 2 M_xx, so dividing the diffusion rows by mbar puts
//    the disordered pack's diffusivity on scale (it reads 2-10% low uncorrected: M sees
//    the same grain-centred bias as S). One global, symmetric factor: the fluid volume
//    stays exactly conserved.
// phi = 0 and mbar = 1 when the deep weights sum to less than one grain (a thin body):
// the kernel sums stand.
void Update::calibrate(const Frame &f, Comm &c)
{
  // surface weight g of owned and ghosts (a grain outside the group counts as surface)
  std::vector<double> gs(nall, 0.0);
  for (int i = 0; i < nlocal; ++i) gs[i] = f.active[i] ? std::min(1.0, psi[i] / PSI_FULL) : 1.0;
  c.forward(gs.data(), 1);
  double rmax = 0.0;
  for (int i = 0; i < nlocal; ++i)
    if (f.active[i]) rmax = std::max(rmax, f.radius[i]);
  c.max(&rmax, 1);
  // points up to D from their grain, balls of radius R: every grain a ball touches lies
  // within D + R + r_max = 2h of the claiming grain, in its pair list. D must exceed the
  // largest distance of any point from its nearest centre (about 0.7 d in a dense pack),
  // or points deep in the pores would be missed.
  const double D = std::max(0.5 * (kern_.support() - rmax), 1.5 * rmax);
  const double R = kern_.support() - D - rmax, dg = R;
  // the grid is turned (by 0.5 rad about z, then 0.3 rad about x), so that it never
  // lines up with a lattice pack: an aligned grid samples a lattice with a bias
  const double c1 = std::cos(0.5), s1 = std::sin(0.5), c2 = (P_.dim == 3) ? std::cos(0.3) : 1.0,
               s2 = (P_.dim == 3) ? std::sin(0.3) : 0.0;
  const double Q[3][3] = {{c1, -s1 * c2, s1 * s2}, {s1, c1 * c2, -c1 * s2}, {0.0, s2, c2}};
  // How deep each grain is, as a weight in [0, 1]: the product over itself and its kernel
  // neighbours k of 1 - g_k s_ik (g_k = min(1, psi_k / PSI_FULL); s_ik = 1 out to 1.9 h,
  // falling with W to 0 at 2h), and the same ramp in the distance from each wall given to
  // the fix (the Laplacian has no images there). The grains of full weight are those with
  // no surface grain within 2h, as before; continuous so that one grain's psi leaving 0
  // does not take its ~30 neighbours out at once (phi jumped by 1.6% on a small prism).
  const double h = P_.h, R2 = kern_.support(), r_full = 1.9 * h;
  const double Wr = kern_.W(r_full);
  std::vector<double> wd(nlocal, 0.0);
  for (int i = 0; i < nlocal; ++i) wd[i] = 1.0 - gs[i];
  // the full neighbourhood of each owned grain: its row, and the rows it appears in
  std::vector<int> rfirst(nlocal + 1, 0), rj;
  for (int i = 0; i < nlocal; ++i) {
    for (int m = pairs.first[i]; m < pairs.first[i + 1]; ++m) {
      const int k = pairs.j[m];
      const double sik = std::min(1.0, pairs.w[m] / Wr);
      wd[i] *= 1.0 - gs[k] * sik;
      if (m < pairs.mid[i]) {
        wd[k] *= 1.0 - gs[i] * sik;
        rfirst[k + 1]++;
      }
    }
  }
  for (int i = 0; i < nlocal; ++i)
    for (const Plane &w : f.walls) {
      const double t = (std::fabs(xs[3 * i + w.axis] - w.pos) - r_full) / (R2 - r_full);
      wd[i] *= std::min(1.0, std::max(0.0, t));
    }
  for (int i = 0; i < nlocal; ++i) rfirst[i + 1] += rfirst[i];
  rj.resize(rfirst[nlocal]);
  std::vector<int> fill(rfirst.begin(), rfirst.end() - 1);
  for (int i = 0; i < nlocal; ++i)
    for (int m = pairs.first[i]; m < pairs.mid[i]; ++m) rj[fill[pairs.j[m]]++] = i;
  // 0: solid volume in the balls, 1: their number, 2: sum tr M / dim, 3: deep grains
  // (each sum weighted by wd)
  double q[4] = {0.0, 0.0, 0.0, 0.0};
  const int dim = P_.dim;
  std::vector<int> nb;
  for (int i = 0; i < nlocal; ++i) {
    const double wi = f.active[i] ? wd[i] : 0.0;
    if (!(wi > 0.0)) continue;
    q[2] += wi * mtr[i];
    q[3] += wi;
    if (!(R > 0.25 * rmax)) continue;
    nb.clear();
    for (int m = pairs.first[i]; m < pairs.first[i + 1]; ++m) nb.push_back(pairs.j[m]);
    for (int m = rfirst[i]; m < rfirst[i + 1]; ++m) nb.push_back(rj[m]);
    const double *xi = &xs[3 * i];
    double yi[3];  // x_i in grid coordinates
    for (int d = 0; d < 3; ++d) yi[d] = Q[0][d] * xi[0] + Q[1][d] * xi[1] + Q[2][d] * xi[2];
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = (d < dim) ? static_cast<int>(std::ceil((yi[d] - D) / dg)) : 0;
      hi[d] = (d < dim) ? static_cast<int>(std::floor((yi[d] + D) / dg)) : 0;
    }
    for (int gz = lo[2]; gz <= hi[2]; ++gz)
      for (int gy = lo[1]; gy <= hi[1]; ++gy)
        for (int gx = lo[0]; gx <= hi[0]; ++gx) {
          const double k[3] = {gx * dg, gy * dg, gz * dg};
          double g[3];
          for (int d = 0; d < 3; ++d) g[d] = Q[d][0] * k[0] + Q[d][1] * k[1] + Q[d][2] * k[2];
          if (dim == 2) g[2] = xi[2];
          auto dist2 = [&](int k) {
            const double *y = &xs[3 * k];
            return (y[0] - g[0]) * (y[0] - g[0]) + (y[1] - g[1]) * (y[1] - g[1]) + (y[2] - g[2]) * (y[2] - g[2]);
          };
          const double di = dist2(i);
          if (di >= D * D) continue;
          bool mine = true;
          for (int k : nb) {
            const double dk = dist2(k);
            if (dk < di || (dk == di && f.tag[k] < f.tag[i])) { mine = false; break; }
          }
          if (!mine) continue;
          double solid = sphere_in_ball(std::sqrt(di), R, f.radius[i], dim);
          // a grain beyond R + r of the point adds exactly 0: skipped without its root
          // (the test has a margin, so no grain whose lens the root would see is skipped)
          for (int k : nb) {
            const double dk = dist2(k), ra = R + f.radius[k];
            if (dk >= ra * ra * (1.0 + 1e-12)) continue;
            solid += sphere_in_ball(std::sqrt(dk), R, f.radius[k], dim);
          }
          q[0] += wi * solid;
          q[1] += wi;
        }
  }
  c.sum(q, 4);
  // a body too thin to hold one whole deep grain keeps the kernel sums
  const bool deep = q[3] >= 1.0;
  const double vball = (dim == 3) ? 4.0 / 3.0 * M_PI * R * R * R : M_PI * R * R;
  phi_int_ = (deep && q[1] > 0.0) ? q[0] / (q[1] * vball) : 0.0;
  mbar_ = (deep && q[2] > 0.0) ? q[2] / q[3] : 1.0;
}

// Traction normalisation and the body's volume. The detected surface's vectors a_i
// (half_force_terms: minus twice Omega_i times the kernel deficiency gradient) point
// outwards with about the grain's share of the surface, but their sum over a body only
// approximates its surface: the kernel weights the outer layers by their position, not
// their area. A closed surface obeys sum x (x) n dA = V I; so the traction vectors
// psi_i (a_i - a~) are mapped by the C that makes
//   sum_i y_i (x) C psi_i (a_i - a~) = V_body I
// over the free axes, with y_i = x_i + r_i a_i/|a_i| the grain's outer point (the
// surface lies a radius beyond the outer centres). a~, the mean over the surface, keeps
// the net traction of a uniform pressure zero (the interior vectors removed by psi
// summed to minus the surface's). C transforms as a tensor, so a rotated body gets the
// rotated traction. Free axes: neither periodic nor bounded by a wall given to the fix
// (those walls carry the fluid's push themselves, their images hide the surface there).
// V_body = sum V_i / phi + delta A: the solid volume at the interior solid fraction
// (calibrate), and a layer delta = 0.1 r (mean radius) over the free surface's area A =
// sum_i |C psi_i (a_i - a~)| and the walls'. The layer at a face packs as the
// preparation left it, not as the interior: measured delta = +0.18..+0.23 r on random
// packs generated against flat walls (looser there), -0.07..-0.10 r on a pack that servo
// walls compressed in LIGGGHTS (denser there), 0 on a lattice; 0.1 r keeps the face
// loads within 3% of (p - p_ref) A on all of them (doc/validation_porepressure.md). The
// interior force is normalised to the same V_body, so a linear field gives no net force
// on a closed body.
void Update::traction_normalisation(const Frame &f, Comm &c, bool scale)
{
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; ++i) {
    if (psi[i] <= 0.0) continue;
    for (int d = 0; d < 3; ++d) s[d] += psi[i] * asurf[3 * i + d];
    s[3] += psi[i];
  }
  c.sum(s, 4);
  for (int d = 0; d < 3; ++d) abar[d] = (s[3] > 0.0) ? s[d] / s[3] : 0.0;
  if (!scale) return;
  int bounded[3], nb = 0;
  for (int d = 0; d < 3; ++d) {
    bounded[d] = (d < P_.dim && !f.periodic[d]) ? 1 : 0;
    for (const Plane &w : f.walls)
      if (w.axis == d) bounded[d] = 0;
    nb += bounded[d];
  }
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) C[a][b] = 0.0;
  // 0-8: A = sum psi y (x) (a - a~), 9: solid volume, 10: sum Omega^, 11: sum r, 12: count
  double q[13] = {0};
  for (int i = 0; i < nlocal; ++i) {
    if (!f.active[i]) continue;
    q[9] += vol[i];
    q[10] += omh[i];
    q[11] += f.radius[i];
    q[12] += 1.0;
    if (psi[i] <= 0.0) continue;
    const double *a = &asurf[3 * i];
    const double an = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double rr = (an > 0.0) ? f.radius[i] / an : 0.0;
    for (int p = 0; p < 3; ++p) {
      const double y = f.x[3 * i + p] + rr * a[p];
      for (int r = 0; r < 3; ++r) q[3 * p + r] += psi[i] * y * (a[r] - abar[r]);
    }
  }
  c.sum(q, 13);
  // A^-T on the free axes
  int ax[3], k = 0;
  for (int d = 0; d < 3; ++d)
    if (bounded[d]) ax[k++] = d;
  double Ai[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  bool closed = false;
  if (nb > 0 && s[3] > 0.0) {
    double A[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int p = 0; p < nb; ++p)
      for (int r = 0; r < nb; ++r) A[p][r] = q[3 * ax[p] + ax[r]];
    closed = invert_correction(A, nb, Ai);
  }
  // sigma = sum |A^-T psi (a - a~)|: the free surface's area is V_body sigma
  double sigma = 0.0, awall = 0.0;
  if (closed && P_.surface_scale < 0.0) {
    for (int i = 0; i < nlocal; ++i) {
      if (psi[i] <= 0.0) continue;
      double t2 = 0.0;
      for (int p = 0; p < nb; ++p) {
        double t = 0.0;
        for (int r = 0; r < nb; ++r) t += Ai[r][p] * psi[i] * (asurf[3 * i + ax[r]] - abar[ax[r]]);
        t2 += t * t;
      }
      sigma += std::sqrt(t2);
    }
    c.sum(&sigma, 1);
  }
  for (double a : f.wall_area) awall += a;
  // a body too thin for an interior (no deep grain: phi_int_ = 0) keeps the kernel's volume
  vbody_ = q[10];
  const double delta = (q[12] > 0.0) ? 0.1 * q[11] / q[12] : 0.0, den = 1.0 - delta * sigma;
  if (phi_int_ > 0.0 && den > 0.5) vbody_ = (q[9] / phi_int_ + delta * awall) / den;
  vscale_ = (vbody_ > 0.0 && q[10] > 0.0) ? vbody_ / q[10] : 1.0;
  if (P_.surface_scale >= 0.0) {
    for (int d = 0; d < 3; ++d) C[d][d] = bounded[d] ? P_.surface_scale : 0.0;
    return;
  }
  if (!closed || vbody_ <= 0.0) return;  // no free surface, or none to normalise by
  for (int p = 0; p < nb; ++p)
    for (int r = 0; r < nb; ++r) C[ax[p]][ax[r]] = vbody_ * Ai[r][p];
}

// Pore pressure on each wall: the Omega^-weighted mean of the working pressure u = p -
// rho_f g.x over the grains within a diameter of the plane (a drained wall: its value,
// which the diffusion holds on the plane). With gravity that is the push on the wall
// beyond the exterior's hydrostatic pressure there, p_ref + rho_f g.x_wall: the servo
// targets are total stresses less the exterior fluid's. Also the wall's undrained fluid
// stiffness per area, the mean alpha^2/S_s of those grains over h (a wall step dx
// strains the grains within about h of it by dx/h); zero on a drained wall.
void Update::wall_pressures(const Frame &f, double *const *rows, Comm &c)
{
  // per wall: sum Omega^ u, sum Omega^, sum Omega^ alpha^2/S_s, sum Omega^ u extrapolated
  // to the plane with the corrected gradient
  const size_t nw = f.walls.size();
  std::vector<double> q(5 * nw, 0.0);
  for (size_t k = 0; k < nw; ++k) {
    const Plane &w = f.walls[k];
    for (int i = 0; i < nlocal; ++i) {
      if (!f.active[i]) continue;
      if (std::fabs(f.x[3 * i + w.axis] - w.pos) > 2.0 * f.radius[i]) continue;
      const double ga = (omh[i] > 0.0) ? -fint[3 * i + w.axis] / omh[i] : 0.0;  // du/dx_axis
      q[5 * k] += omh[i] * u[i];
      q[5 * k + 1] += omh[i];
      q[5 * k + 4] += f.x[3 * i + w.axis] - w.pos;  // (the body's side of the plane)
      q[5 * k + 2] += omh[i] * P_.alpha * P_.alpha / P_.storage(rows[i][COL_N]);
      q[5 * k + 3] += omh[i] * (u[i] + ga * (w.pos - f.x[3 * i + w.axis]));
    }
  }
  if (nw) c.sum(q.data(), static_cast<int>(5 * nw));
  wall_p_.assign(nw, P_.p_ref);
  wall_k_.assign(nw, 0.0);
  for (size_t k = 0; k < nw; ++k)
    if (q[5 * k + 1] > 0.0) {
      wall_p_[k] = q[5 * k] / q[5 * k + 1];
      wall_k_[k] = q[5 * k + 2] / q[5 * k + 1] / P_.h;
    }
  if (P_.mode == MODE_DRAINED) wall_k_.assign(nw, 0.0);  // the water flows away: no stiffness
  // A drained wall takes the pressure its grains' field extrapolates to at its plane: its
  // value where the kernel resolves the drop to it (a linear field through the wall), the
  // grains' own pressure where it does not (an undrained sample, k 1e-19 on the rig: with
  // the value the platen missed (p - p0) A, q 2.0 instead of 8.1 MPa at strain 1e-3). The
  // unresolved drop is a seepage force onto the platen in reality; carried by the wall
  // here, the same total (applied to the first grain layer instead it is unstable: its
  // own compaction against the wall raises its pressure, which pushes it further).
  for (const DrainedPlane &d : f.drained_walls)
    for (size_t k = 0; k < nw; ++k)
      if (f.walls[k].axis == d.axis && f.walls[k].pos == d.pos) {
        wall_p_[k] = q[5 * k + 1] > 0.0 ? q[5 * k + 3] / q[5 * k + 1] : d.value;
        wall_k_[k] = 0.0;
      }
  // force adjoint: the wall takes the transposed strain's force on it (the images' share
  // of the fluid's work), as the pressure that pushes its area away from the body
  if (P_.adjoint)
    for (size_t k = 0; k < nw && k < wall_fadj_.size(); ++k)
      if (k < f.wall_area.size() && f.wall_area[k] > 0.0)
        wall_p_[k] = P_.p_ref + (q[5 * k + 4] < 0.0 ? 1.0 : -1.0) * wall_fadj_[k] / f.wall_area[k];
}

// force adjoint: F = D^T q with q_i = alpha Omega^_i (u_i - p_ref) (half_adjoint_force),
// into fadj; the strain correction and the weights of the ghosts come first
void Update::adjoint_force(const Frame &f, Comm &c)
{
  qw.assign(nall, 0.0);
  for (int i = 0; i < nlocal; ++i)
    if (f.active[i]) qw[i] = P_.alpha * vscale_ * omh[i] * (u[i] - P_.p_ref);
  c.forward(qw.data(), 1);
  // 6 values per atom in two forward calls of 3 (the hosts size their buffers for 3)
  std::vector<double> half(3 * static_cast<size_t>(nall));
  for (int h = 0; h < 2; ++h) {
    for (int i = 0; i < nlocal; ++i)
      for (int d = 0; d < 3; ++d) half[3 * i + d] = lsx[6 * i + 3 * h + d];
    c.forward(half.data(), 3);
    for (int i = nlocal; i < nall; ++i)
      for (int d = 0; d < 3; ++d) lsx[6 * i + 3 * h + d] = half[3 * i + d];
  }
  fadj.assign(3 * static_cast<size_t>(nlocal), 0.0);
  wall_fadj_.assign(f.walls.size(), 0.0);
  half_adjoint_force(pairs, xs.data(), om.data(), qw.data(), lsx.data(), P_.dim, planes_.data(),
                     static_cast<int>(planes_.size()), kern_, fadj.data(), wall_fadj_.data(),
                     images_ready_ ? &images_ : nullptr);
  images_ready_ = false;  // a later force without a new strain sweep finds its own images
  if (!wall_fadj_.empty()) c.sum(wall_fadj_.data(), static_cast<int>(wall_fadj_.size()));
}

Status Update::forces(const Frame &f, double *const *rows, Comm &c, bool scale)
{
  Geometry &geo = frozen_now_ ? static_cast<Geometry &>(frozen_) : static_cast<Geometry &>(full_);
  geo.force_terms(*this);
  traction_normalisation(f, c, scale);
  if (P_.adjoint) adjoint_force(f, c);  // (it carries the traction itself: no psi term)
  force_.assign(3 * static_cast<size_t>(nlocal), 0.0);
  double bad = 0.0;
  const double wg[3] = {P_.rho_f * P_.g[0], P_.rho_f * P_.g[1], P_.rho_f * P_.g[2]};
  for (int i = 0; i < nlocal; ++i) {
    double F[3] = {0.0, 0.0, 0.0};
    if (f.active[i]) {
      const double *a = &asurf[3 * i];
      // the traction is the pressure on the surface, a radius out along a_i from the
      // centre: extrapolated with the corrected gradient, G = -fint / Omega^ (exact for a
      // linear field, which then gives no net force on a closed body)
      double t = 0.0;
      if (psi[i] > 0.0 && !P_.adjoint) {
        const double an = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        const double gr = (an > 0.0 && omh[i] > 0.0)
                              ? -(fint[3 * i] * a[0] + fint[3 * i + 1] * a[1] + fint[3 * i + 2] * a[2]) / (omh[i] * an)
                              : 0.0;
        t = psi[i] * (u[i] + f.radius[i] * gr - P_.p_ref);
      }
      const double ta[3] = {t * (a[0] - abar[0]), t * (a[1] - abar[1]), t * (a[2] - abar[2])};
      for (int d = 0; d < P_.dim; ++d)
        F[d] = (P_.adjoint ? fadj[3 * i + d] : vscale_ * fint[3 * i + d]) + C[d][0] * ta[0] + C[d][1] * ta[1] + C[d][2] * ta[2] - vol[i] * wg[d];
      if (!(std::isfinite(rows[i][COL_P]) && std::isfinite(F[0]) && std::isfinite(F[1]) && std::isfinite(F[2])))
        bad += 1.0;
      rows[i][COL_OMEGA] = vscale_ * omh[i];
      rows[i][COL_SURF] = psi[i];
      const double iKs = std::isfinite(P_.Ks) ? 1.0 / P_.Ks : 0.0;
      rows[i][COL_EPSB] = rows[i][COL_EPSV] - (rows[i][COL_P] - rows[i][COL_P0]) * iKs;
    }
    for (int d = 0; d < 3; ++d) rows[i][COL_FX + d] = force_[3 * i + d] = F[d];
  }
  c.sum(&bad, 1);
  wall_pressures(f, rows, c);
  Status s;
  if (bad > 0.0) {
    s.code = Status::NONFINITE;
    char msg[128];
    snprintf(msg, sizeof(msg), "non-finite pore pressure or fluid force on %.0f particle(s)", bad);
    s.message = msg;
  }
  return s;
}

/* ---------------------------------------------------------------------- */

// The walls of the strain images: the frame's, with the exact mirror for force adjoint
// (sp_sweeps.h: WALL_IMAGE_MIRROR).
void Update::set_planes(const Frame &f)
{
  planes_ = f.walls;
  if (P_.adjoint)
    for (Plane &p : planes_) p.mirror = 1.0;
}

Status Update::prepare(const Frame &f, double *const *rows, Comm &c)
{
  set_planes(f);
  frozen_.invalidate();
  frozen_now_ = false;
  since_calibration_ = 0;
  refresh(f, rows, c);
  init_new(f, rows);
  pressure_bounds(f, rows);
  if (P_.mode == MODE_DRAINED) {
    const Status s = drained_state(f, rows);
    if (s.code != Status::OK) return s;
  }
  // the strain sweep with no displacement: the force needs its correction and surface
  disp.assign(3 * static_cast<size_t>(nall), 0.0);
  full_.strain(*this, f, c);
  working_pressure(f, rows, c);
  return forces(f, rows, c, true);
}

Status Update::advance(const Frame &f, double *const *rows, double dt, Comm &c)
{
  set_planes(f);
  frozen_now_ = P_.geometry_tol > 0.0 && frozen_.usable(*this, f, c);
  if (!frozen_now_) {
    refresh(f, rows, c);
    init_new(f, rows);
    if (P_.geometry_tol > 0.0) ++nrefresh_;
  } else {
    for (int i = 0; i < nlocal; ++i)
      if (f.active[i]) ss[i] = P_.storage(rows[i][COL_N]);
  }
  displacement(f, rows, c, !frozen_now_);
  Geometry &geo = frozen_now_ ? static_cast<Geometry &>(frozen_) : static_cast<Geometry &>(full_);
  geo.strain(*this, f, c);
  Status s = source(f, rows, dt, c);
  if (s.code != Status::OK) return s;
  pressure_bounds(f, rows);
  if (P_.mode == MODE_DRAINED) {
    s = drained_state(f, rows);
    if (s.code != Status::OK) return s;
  }
  working_pressure(f, rows, c);
  if (P_.mode == MODE_COUPLED) {
    const auto t0 = std::chrono::steady_clock::now();
    s = diffuse(f, rows, dt, c);
    t_diffuse_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (s.code != Status::OK) return s;
  } else {
    nsub_ = 0;
    dt_limit_ = 0.0;
  }
  s = forces(f, rows, c, !frozen_now_);
  if (s.code != Status::OK) return s;
  if (!frozen_now_ && P_.geometry_tol > 0.0) frozen_.capture(*this, f);
  return s;
}

std::string error_text(const Status &s, long step, double dt_every, int every, double dt_fluid)
{
  char msg[640];
  const char *m = s.message.c_str();
  // near the undrained step limit (a third of it: held forces for every > 1 lower it
  // 2.3-2.9x, bench/stability) the step is the suspect; well below, a local collapse
  if (s.code == Status::UNSTABLE && dt_every > dt_fluid / 3.0)
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: unstable coupling at step %ld: %s; the DEM step x 'every' must stay below the "
             "undrained stability limit %g s: use timestep <= %g with every %d",
             step, m, dt_fluid, dt_fluid / every, every);
  else if (s.code == Status::UNSTABLE)
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: unstable coupling at step %ld: %s, with the DEM step x 'every' (%g s) well below "
             "the undrained limit %g s: the skeleton collapsed locally under grain-scale pressure differences (a "
             "sample undrained at the grain scale); a larger h_over_d or a higher permeability (time scaling, "
             "doc/howto_saturated_rock.md) spreads them",
             step, m, dt_every, dt_fluid);
  else if (s.code == Status::MODE)
    snprintf(msg, sizeof(msg), "Fix sp/porepressure: %s (step %ld)", m, step);
  else if (s.code == Status::CG)
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: %s at step %ld; raise cg_maxiter or cg_tol, use a smaller 'every', or diffusion "
             "explicit",
             m, step);
  else if (s.code == Status::SUBSTEPS)
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: %s at step %ld; lower the permeability (or scale time, see the doc) or use a "
             "smaller 'every'",
             m, step);
  else
    snprintf(msg, sizeof(msg),
             "Fix sp/porepressure: %s at step %ld; the DEM step is probably above the undrained stability limit "
             "(see the limit reported at the start of the run) or particles overlap badly",
             m, step);
  return msg;
}

double Update::min_storage(const Frame &f, double *const *rows, Comm &c) const
{
  double m = -std::numeric_limits<double>::infinity();  // max of -S_s
  for (int i = 0; i < f.nlocal; ++i)
    if (f.active[i]) m = std::max(m, -P_.storage(rows[i][COL_N]));
  c.max(&m, 1);
  return -m;
}

double Update::surface_scale() const
{
  double t = 0.0;
  int n = 0;
  for (int d = 0; d < 3; ++d)
    if (C[d][d] != 0.0) { t += C[d][d]; ++n; }
  return n ? t / n : 0.0;
}

Stats Update::stats(const Frame &f, double *const *rows, Comm &c) const
{
  // sums: 0 p, 1 count, 2 cavitated, 3 clamped, 4 n, 5 fluid volume, 6 cavity volume,
  // 7 epsv, 8 epsb, 9 psi
  double s[10] = {0};
  double mx[2] = {-1e300, -1e300};  // max p, -min p
  for (int i = 0; i < f.nlocal; ++i) {
    if (!f.active[i]) continue;
    const double *r = rows[i];
    const double p = r[COL_P];
    s[0] += p;
    s[1] += 1.0;
    mx[0] = std::max(mx[0], p);
    mx[1] = std::max(mx[1], -p);
    if (r[COL_CAV] > 0.0) s[2] += 1.0;
    if (r[COL_N] <= P_.n_min || r[COL_N] >= P_.n_max) s[3] += 1.0;
    s[4] += r[COL_N];
    s[5] += r[COL_OMEGA] * (P_.storage(r[COL_N]) * (p - P_.p_ref) - r[COL_CAV]);
    s[6] += r[COL_OMEGA] * r[COL_CAV];
    s[7] += r[COL_EPSV];
    s[8] += r[COL_EPSB];
    s[9] += r[COL_SURF];
  }
  c.sum(s, 10);
  c.max(mx, 2);
  Stats t;
  const double n = s[1] > 0.0 ? s[1] : 1.0;
  t.p_mean = s[0] / n;
  t.p_max = s[1] > 0.0 ? mx[0] : 0.0;
  t.p_min = s[1] > 0.0 ? -mx[1] : 0.0;
  t.n_cavitated = s[2];
  t.n_clamped = s[3];
  t.n_mean = s[4] / n;
  t.substeps = nsub_;
  t.dt_limit = std::isfinite(dt_limit_) ? dt_limit_ : 0.0;
  t.fluid_volume = s[5];
  t.cavity_volume = s[6];
  t.surface_scale = surface_scale();
  t.epsv_mean = s[7] / n;
  t.epsb_mean = s[8] / n;
  t.n_surface = s[9];
  t.cg_defect = cg_defect_;
  return t;
}

size_t Update::memory_bytes() const
{
  size_t b = pairs.cj.capacity() * sizeof(int) + pairs.j.capacity() * (sizeof(int) + 3 * sizeof(double));
  b += (xs.capacity() + vol.capacity() + om.capacity() + kap.capacity() + u.capacity() + disp.capacity()) *
       sizeof(double);
  b += (acc.capacity() + Lf.capacity() + ga.capacity()) * sizeof(double);
  b += (frozen_.pairs_.strain.capacity() + frozen_.pairs_.force.capacity()) * sizeof(float);
  return b;
}

}  // namespace PoreSP
