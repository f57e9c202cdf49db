// sp_implicit.h - the backward-Euler diffusion step of fix sp/porepressure (keyword
// diffusion implicit), host-independent.
//
// Over the update interval dt the rows take u_new = u_old + dt R(u_new), R(u) = A u + b
// the diffusion rate (sp_update.cpp: the pairs, the drained walls' images and their
// first-moment terms; b holds the walls' values). A is symmetric in the inner product
// sum_i w_i x_i y_i, w_i = Omega_i S_i: the pair fluxes Omega_i Omega_j c_ij are, and so
// are the image terms (|x_i - x_j'| = |x_i' - x_j|) and the diagonal first-moment terms.
// Rows multiplied by w give the symmetric system
//   W (I/dt - A) d = W R(u_old),   d = u_new - u_old on the free rows, 0 on held ones,
// positive definite where -A is positive semi-definite. Jacobi-preconditioned conjugate
// gradients solve it with one forward communication and two reductions per iteration.
//
// Stopping test: the backward-Euler defect F(u) = u - u_old - dt R(u) of the iterate is
// dt W^-1 r (r the residual), so the iteration stops when its W-norm has fallen by tol
// from that of u_old (dt R(u_old), the explicit one-step change). With -A semi-definite
// the result then lies within tol ||dt R(u_old)||_W of the exact backward-Euler state.
#ifndef PORESP_SP_IMPLICIT_H
#define PORESP_SP_IMPLICIT_H

#include <cmath>
#include <vector>

#include "sp_comm.h"

namespace PoreSP {

struct CGResult {
  int iterations = 0;
  double defect = 0.0;      // ||F||_W / ||dt R(u_old)||_W at exit
  bool converged = true;
  bool indefinite = false;  // met p.Mp <= 0 (or NaN): the system is not positive definite
};

struct CGWork {
  std::vector<double> r, z, p, q;
};

// Solves the system above for d (owned rows; non-free rows stay 0). free[i]: row i is
// solved; w: the weights Omega S; dg: a positive estimate of -A_ii (the Jacobi diagonal
// is w (1/dt + dg)); g: R(u_old) of the owned rows; apply(v, out): out = A v on the owned
// rows, v of owned + ghost rows (forwarded here before each call).
template <class Apply>
CGResult backward_euler_cg(int nlocal, int nall, const int *free, const double *w, const double *dg, double dt,
                           const double *g, Apply apply, Comm &c, double tol, int maxiter, CGWork &k, double *d)
{
  CGResult res;
  k.r.assign(nlocal, 0.0);
  k.z.assign(nlocal, 0.0);
  k.q.assign(nlocal, 0.0);
  k.p.assign(nall, 0.0);
  for (int i = 0; i < nlocal; ++i) d[i] = 0.0;
  auto jacobi = [&](int i) { return w[i] * (1.0 / dt + dg[i]); };
  double s[2] = {0.0, 0.0};  // r.z and r.W^-1.r
  for (int i = 0; i < nlocal; ++i) {
    if (!free[i]) continue;
    k.r[i] = w[i] * g[i];
    k.z[i] = k.r[i] / jacobi(i);
    k.p[i] = k.z[i];
    s[0] += k.r[i] * k.z[i];
    s[1] += k.r[i] * k.r[i] / w[i];
  }
  c.sum(s, 2);
  const double e0 = s[1];
  if (!(e0 > 0.0)) return res;  // at rest (or NaN: the caller's finiteness check)
  double rz = s[0];
  for (int it = 1; it <= maxiter; ++it) {
    c.forward(k.p.data(), 1);
    apply(k.p.data(), k.q.data());
    double pq = 0.0;
    for (int i = 0; i < nlocal; ++i) {
      if (!free[i]) continue;
      k.q[i] = w[i] * (k.p[i] / dt - k.q[i]);
      pq += k.p[i] * k.q[i];
    }
    c.sum(&pq, 1);
    res.iterations = it;
    if (!(pq > 0.0)) {
      res.converged = false;
      res.indefinite = true;
      return res;
    }
    const double a = rz / pq;
    s[0] = s[1] = 0.0;
    for (int i = 0; i < nlocal; ++i) {
      if (!free[i]) continue;
      d[i] += a * k.p[i];
      k.r[i] -= a * k.q[i];
      k.z[i] = k.r[i] / jacobi(i);
      s[0] += k.r[i] * k.z[i];
      s[1] += k.r[i] * k.r[i] / w[i];
    }
    c.sum(s, 2);
    res.defect = std::sqrt(s[1] / e0);
    if (res.defect <= tol) return res;
    const double beta = s[0] / rz;
    rz = s[0];
    for (int i = 0; i < nlocal; ++i)
      if (free[i]) k.p[i] = k.z[i] + beta * k.p[i];
  }
  res.converged = false;
  return res;
}

}  // namespace PoreSP

#endif
