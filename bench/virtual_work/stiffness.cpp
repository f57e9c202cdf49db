// The undrained coupling stiffness K = dF/dx of a free 250-grain random pack, by finite
// differences through the host-free core (every coordinate, one at a time), written as
// a binary matrix for stiffness.py. Usage: stiffness FORCE(gradient|adjoint) P0 OUT
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>
#include "sp_testpack.h"
using namespace PoreSP; using namespace PoreSPTest;
int main(int argc, char **argv) {
  if (argc < 4) { std::fprintf(stderr, "usage: stiffness gradient|adjoint p0 out.bin\n"); return 1; }
  TestPack base = random_pack(250, 0.4e-3, 0.58, 7);
  double d = 0; for (double r : base.r) d += 2 * r; d /= base.r.size();
  Params P; P.h = 1.2 * d; P.n0 = 0.15; P.k0 = 1e-30; P.Kf = 2.2e9; P.mode = MODE_UNDRAINED;
  P.adjoint = !std::strcmp(argv[1], "adjoint");
  const int n = base.n(); const double del = 1e-9;
  std::vector<double> K(9 * static_cast<size_t>(n) * n), F0(3 * n);
  for (int c = 0; c < 3 * n; ++c) {
    TestPack p = base; Update up(P);
    Frame f = p.frame(2.0 * P.h);
    for (int k = 0; k < n; ++k) p.store[k][COL_P] = std::atof(argv[2]);
    up.prepare(f, p.rows.data(), p.comm);
    if (c == 0) for (int k = 0; k < n; ++k) for (int e = 0; e < 3; ++e) F0[3 * k + e] = p.store[k][COL_FX + e];
    p.x[c] += del; f = p.frame(2.0 * P.h);
    up.advance(f, p.rows.data(), 1e-9, p.comm);
    for (int k = 0; k < n; ++k) for (int e = 0; e < 3; ++e)
      K[static_cast<size_t>(3 * k + e) * 3 * n + c] = (p.store[k][COL_FX + e] - F0[3 * k + e]) / del;
  }
  FILE *fo = std::fopen(argv[3], "wb");
  std::fwrite(K.data(), sizeof(double), K.size(), fo);
  std::fclose(fo);
  return 0;
}
