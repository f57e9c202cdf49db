// sp_vec4.h - four doubles as one value, for the pair sweeps that add whole groups of
// four sums per pair (sp_sweeps.h: half_div_sweep, half_force_terms); host-independent.
//
// Two types with the same operations, lane by lane (IEEE, so each lane computes exactly
// what scalar code would, FMA contraction aside):
//  - V4, a 32-byte GCC/clang vector: one AVX2 register in the twins of sp_simd.h;
//  - V2x2, two 16-byte vectors: two SSE2 registers in the baseline x86-64 build, where a
//    32-byte vector would be expanded lane by lane through memory (measured 3x slower).
// The sweeps are templates on the type; the baseline instantiates V2x2, the twins V4.
// Loads and stores are unaligned and may alias the double arrays they read. The V4
// instances are only ever inlined into the twins, so GCC's -Wpsabi note on 32-byte
// vectors without -mavx is moot (CMakeLists.txt turns it off).
#ifndef PORESP_SP_VEC4_H
#define PORESP_SP_VEC4_H

namespace PoreSP {

typedef double V4 __attribute__((vector_size(32), aligned(8), may_alias));
typedef double V2 __attribute__((vector_size(16), aligned(8), may_alias));

struct V2x2 {
  V2 lo, hi;
  double operator[](int i) const { return i < 2 ? lo[i] : hi[i - 2]; }
  V2x2 &operator+=(const V2x2 &b) { lo += b.lo; hi += b.hi; return *this; }
  V2x2 &operator-=(const V2x2 &b) { lo -= b.lo; hi -= b.hi; return *this; }
};
inline V2x2 operator+(const V2x2 &a, const V2x2 &b) { return V2x2{a.lo + b.lo, a.hi + b.hi}; }
inline V2x2 operator-(const V2x2 &a, const V2x2 &b) { return V2x2{a.lo - b.lo, a.hi - b.hi}; }
inline V2x2 operator-(const V2x2 &a) { return V2x2{-a.lo, -a.hi}; }
inline V2x2 operator*(double s, const V2x2 &a) { return V2x2{s * a.lo, s * a.hi}; }
inline V2x2 operator*(const V2x2 &a, double s) { return V2x2{a.lo * s, a.hi * s}; }
inline V2x2 operator*(const V2x2 &a, const V2x2 &b) { return V2x2{a.lo * b.lo, a.hi * b.hi}; }

// make4<V>(a, b, c, d), load4<V>(p), store4(p, v) for either type
template <class V> V make4(double a, double b, double c, double d);
template <> inline V4 make4<V4>(double a, double b, double c, double d) { return V4{a, b, c, d}; }
template <> inline V2x2 make4<V2x2>(double a, double b, double c, double d) { return V2x2{V2{a, b}, V2{c, d}}; }

template <class V> V load4(const double *p);
template <> inline V4 load4<V4>(const double *p) { return *reinterpret_cast<const V4 *>(p); }
template <> inline V2x2 load4<V2x2>(const double *p)
{
  return V2x2{*reinterpret_cast<const V2 *>(p), *reinterpret_cast<const V2 *>(p + 2)};
}

// lanes (v[A], v[B], v[C], v[D]) (constant lanes: one permute in AVX2)
template <int A, int B, int C, int D>
inline V4 perm4(const V4 &v)
{
#if defined(__clang__)
  return __builtin_shufflevector(v, v, A, B, C, D);
#else
  typedef long long M4 __attribute__((vector_size(32)));
  return __builtin_shuffle(v, M4{A, B, C, D});
#endif
}
template <int A, int B, int C, int D>
inline V2x2 perm4(const V2x2 &v)
{
  return V2x2{V2{v[A], v[B]}, V2{v[C], v[D]}};
}

// v with its fourth lane set to s (a blend in AVX2)
inline V4 with_lane3(const V4 &v, double s)
{
  const V4 b = {s, s, s, s};
#if defined(__clang__)
  return __builtin_shufflevector(v, b, 0, 1, 2, 7);
#else
  typedef long long M4 __attribute__((vector_size(32)));
  return __builtin_shuffle(v, b, M4{0, 1, 2, 7});
#endif
}
inline V2x2 with_lane3(V2x2 v, double s)
{
  v.hi[1] = s;
  return v;
}

inline void store4(double *p, const V4 &v) { *reinterpret_cast<V4 *>(p) = v; }
inline void store4(double *p, const V2x2 &v)
{
  *reinterpret_cast<V2 *>(p) = v.lo;
  *reinterpret_cast<V2 *>(p + 2) = v.hi;
}

}  // namespace PoreSP

#endif
