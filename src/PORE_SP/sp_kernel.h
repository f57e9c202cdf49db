// sp_kernel.h - smoothing kernels of the smoothed-particle (SP) interpolation.
//
// Host-independent: needs only <cmath>. Every kernel has compact support R_s = 2h
// and is normalised, int W dV = 1, in its dimension (2 or 3).
//   W(r)       kernel value
//   dWdr(r)    radial derivative W'(r); grad_i W_ij = W'(|r_ij|) r_ij / |r_ij|
// The Wendland C2 kernel is the default: positive Fourier transform, so no pairing
// instability, and a smooth derivative at r = 0. The cubic B-spline (M4) is the
// classic SPH kernel, offered for comparison with the literature.
#ifndef PORESP_SP_KERNEL_H
#define PORESP_SP_KERNEL_H

#include <cmath>

namespace PoreSP {

enum KernelType { KERNEL_WENDLAND_C2 = 0, KERNEL_CUBIC_SPLINE = 1 };

struct Kernel {
  KernelType type;
  int dim;        // 2 or 3
  double h;       // smoothing length
  double sigma;   // normalisation constant (includes 1/h^dim)
  double inv_h;

  Kernel() : type(KERNEL_WENDLAND_C2), dim(3), h(1.0), sigma(0.0), inv_h(1.0) {}
  Kernel(KernelType t, int d, double hh) { set(t, d, hh); }

  void set(KernelType t, int d, double hh)
  {
    type = t;
    dim = d;
    h = hh;
    inv_h = 1.0 / hh;
    const double hd = (d == 3) ? hh * hh * hh : hh * hh;
    if (t == KERNEL_WENDLAND_C2) {
      // Wendland (1995) C2: W = sigma (1 - q/2)^4 (2q + 1), q = r/h in [0,2].
      // sigma = 21/(16 pi h^3) in 3D, 7/(4 pi h^2) in 2D (Dehnen & Aly 2012, table 1
      // rescaled from support H = 2h).
      sigma = (d == 3) ? 21.0 / (16.0 * M_PI * hd) : 7.0 / (4.0 * M_PI * hd);
    } else {
      // Cubic B-spline (Monaghan & Lattanzio 1985): sigma = 1/(pi h^3), 10/(7 pi h^2).
      sigma = (d == 3) ? 1.0 / (M_PI * hd) : 10.0 / (7.0 * M_PI * hd);
    }
  }

  double support() const { return 2.0 * h; }

  double W(double r) const
  {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (type == KERNEL_WENDLAND_C2) {
      const double a = 1.0 - 0.5 * q;
      const double a2 = a * a;
      return sigma * a2 * a2 * (2.0 * q + 1.0);
    }
    if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double b = 2.0 - q;
    return sigma * 0.25 * b * b * b;
  }

  // W and W' together (the per-particle reference pair loop's kernel): W'(r) = g r
  void eval(double r, double &w, double &dw) const
  {
    if (r * inv_h >= 2.0) { w = 0.0; dw = 0.0; return; }
    double g;
    eval_g(r, w, g);
    dw = g * r;
  }

  // W and g = W'(r)/r for r < support (the half-list sweeps' kernel, sp_operators.h).
  // Wendland: W'/r = -5 sigma q a^3 / (h r) = -5 sigma a^3 / h^2 in closed form, so no
  // division by r, and finite at r = 0 (where every pair term carries a factor r or
  // r^2 and vanishes anyway).
  void eval_g(double r, double &w, double &g) const
  {
    const double q = r * inv_h;
    if (type == KERNEL_WENDLAND_C2) {
      wendland_g(r, w, g);
      return;
    }
    w = W(r);
    if (q < 1.0) { g = sigma * (-3.0 + 2.25 * q) * inv_h * inv_h; return; }
    g = (r > 0.0) ? dWdr(r) / r : 0.0;
  }

  // eval_g's Wendland branch, on its own so that batch loops can call it branch-free
  static void wendland_g(double r, double sigma, double inv_h, double &w, double &g)
  {
    const double q = r * inv_h;
    const double a = 1.0 - 0.5 * q;
    const double a3 = a * a * a;
    w = sigma * a3 * a * (2.0 * q + 1.0);
    g = -5.0 * sigma * a3 * inv_h * inv_h;
  }
  void wendland_g(double r, double &w, double &g) const { wendland_g(r, sigma, inv_h, w, g); }

  // eval_g over pairs, r2[t] < support^2: r, W and g per pair. The kernel's type is
  // tested once, not per pair, and its constants are copied, so that the Wendland loop
  // vectorises (its square roots too, where the build lets sqrt skip errno: the stores
  // might otherwise alias the kernel's members); the same values as eval_g.
  void eval_g_row(int n, const double *r2, double *r, double *w, double *g) const
  {
    if (type == KERNEL_WENDLAND_C2) {
      const double sg = sigma, ih = inv_h;
      for (int t = 0; t < n; ++t) {
        const double rt = std::sqrt(r2[t]);
        double wt, gt;
        wendland_g(rt, sg, ih, wt, gt);
        r[t] = rt;
        w[t] = wt;
        g[t] = gt;
      }
      return;
    }
    for (int t = 0; t < n; ++t) {
      r[t] = std::sqrt(r2[t]);
      eval_g(r[t], w[t], g[t]);
    }
  }

  // d/dr (W'(r)/r), for r in (0, 2h) (the frozen geometry's first-order update of the
  // surface vectors, sp_operators.h). Wendland: g = -5 sigma a^3 / h^2, a = 1 - q/2, so
  // g' = 7.5 sigma a^2 / h^3. Cubic: g' = 2.25 sigma / h^3 for q < 1; for q >= 1,
  // g = -0.75 sigma b^2 / (h r), b = 2 - q, g' = 0.75 sigma b (q + 2) / (h^3 q^2).
  double dgdr(double r) const
  {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double h3 = inv_h * inv_h * inv_h;
    if (type == KERNEL_WENDLAND_C2) {
      const double a = 1.0 - 0.5 * q;
      return 7.5 * sigma * a * a * h3;
    }
    if (q < 1.0) return 2.25 * sigma * h3;
    const double b = 2.0 - q;
    return 0.75 * sigma * b * (q + 2.0) * h3 / (q * q);
  }

  double dWdr(double r) const
  {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    if (type == KERNEL_WENDLAND_C2) {
      // d/dq [(1-q/2)^4 (2q+1)] = -5 q (1-q/2)^3
      const double a = 1.0 - 0.5 * q;
      return -5.0 * sigma * q * a * a * a * inv_h;
    }
    if (q < 1.0) return sigma * (-3.0 * q + 2.25 * q * q) * inv_h;
    const double b = 2.0 - q;
    return -0.75 * sigma * b * b * inv_h;
  }
};

}  // namespace PoreSP

#endif
