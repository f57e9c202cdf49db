// sp_simd.h - the fix's pair sweeps compiled a second time for x86-64 CPUs with AVX2
// and FMA, chosen at run time; host-independent.
//
// Why: the sweeps are bound by arithmetic (per-sweep timings with cold and warm caches
// were the same: bench/porepressure/RESULTS.md, notes), and the package is built for the
// baseline x86-64 that any Debian machine runs, which has neither 4-wide double vectors
// nor fused multiply-add.
// Built with them (-march=x86-64-v3, measured side by side on the bench pack) the
// sweeps of an update take 13-15% less time, the refresh sweeps up to 24% less. A
// -march flag for the whole package would make the binary fail on older CPUs, so each
// sweep gets a twin here, compiled with target("avx2,fma"), into which the sweep itself
// is inlined (flatten); sp::simd_available() says whether this CPU can run the twins.
//
// What changes: FMA rounds a*b + c once instead of twice, so the twins' results differ
// from the baseline's in the last bits (the unit test Simd.* bounds it; the deck tests
// run the twins). Runs on 1 or N ranks of one machine take the same path. For results
// bit-identical across machines with and without AVX2, fix sp/porepressure has
// `simd off`.
#ifndef PORESP_SP_SIMD_H
#define PORESP_SP_SIMD_H

#include <utility>

#include "sp_frozen.h"
#include "sp_sweeps.h"

#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__)) && \
    !defined(PORESP_NO_SIMD)
#define PORESP_HAVE_SIMD 1
#else
#define PORESP_HAVE_SIMD 0
#endif

namespace PoreSP {

#if PORESP_HAVE_SIMD
inline bool simd_available()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
#define PORESP_SIMD_TARGET __attribute__((target("avx2,fma"), flatten))
#else
inline bool simd_available() { return false; }
#define PORESP_SIMD_TARGET  // no twin: the baseline code under the twin's name
#endif

// name_avx2(args...): name(args...) compiled for AVX2 + FMA
#define PORESP_SIMD_TWIN(name)                                                                 \
  template <class... A>                                                                        \
  PORESP_SIMD_TARGET auto name##_avx2(A &&... a)->decltype(name(std::forward<A>(a)...))        \
  {                                                                                            \
    return name(std::forward<A>(a)...);                                                        \
  }

// the sweeps on 4-wide sums (sp_vec4.h): one AVX2 register per four in the twin
#if PORESP_HAVE_SIMD
#define PORESP_SIMD_TWIN_V4(name)                                                              \
  template <class... A>                                                                        \
  PORESP_SIMD_TARGET auto name##_avx2(A &&... a)->decltype(name<V4>(std::forward<A>(a)...))    \
  {                                                                                            \
    return name<V4>(std::forward<A>(a)...);                                                    \
  }
#else
#define PORESP_SIMD_TWIN_V4(name) PORESP_SIMD_TWIN(name)
#endif

PORESP_SIMD_TWIN(half_geometry)
PORESP_SIMD_TWIN_V4(half_divergence_diag)
PORESP_SIMD_TWIN(half_apply)
PORESP_SIMD_TWIN_V4(half_force_terms)
PORESP_SIMD_TWIN_V4(half_gradient)
PORESP_SIMD_TWIN(frozen_pair_data)
PORESP_SIMD_TWIN(frozen_strain_surface)
PORESP_SIMD_TWIN(frozen_interior_force)

#undef PORESP_SIMD_TWIN
#undef PORESP_SIMD_TWIN_V4
#undef PORESP_SIMD_TARGET

}  // namespace PoreSP

// SP_SWEEP(on, name, args...): the twin when on, else the baseline sweep
#define SP_SWEEP(on, name, ...) ((on) ? PoreSP::name##_avx2(__VA_ARGS__) : PoreSP::name(__VA_ARGS__))

#endif
