// sp_ieee.h - PORE_SP needs IEEE infinities and NaNs, so it refuses -ffast-math.
//
// The package uses inf and NaN as "not set" values (Ks = inf: incompressible grains;
// Kd, alpha = NaN: not given; p_cav = -inf: no cavitation; k_cap = inf: no cap) and
// tests them with std::isfinite and x != x. Under -ffinite-math-only, which -ffast-math
// implies, GCC folds those tests to constants (std::isfinite(inf) is 1). Measured with
// LIGGGHTS 3.8.0 and PORE_SP built with -ffast-math: 5 of 12 deck tests went wrong
// (the force of a uniform pressure, Skempton's B, cavitation, and two input errors that
// were not raised), with no message. LIGGGHTS' own CMake build (its src/CMakeLists.txt)
// puts -ffast-math into the flags for gcc; configure it with
//   -DCMAKE_CXX_FLAGS_RELEASE="-O3 -DNDEBUG -fno-fast-math"
// (the build-type flags come after the general ones, so -fno-fast-math wins).
// `make auto` and this project's CMake build do not use -ffast-math.
// Included by every .cpp file of the package.
#ifndef PORESP_SP_IEEE_H
#define PORESP_SP_IEEE_H

#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "PORE_SP needs IEEE inf and NaN: compile it without -ffast-math / -ffinite-math-only (LIGGGHTS' CMake build: -DCMAKE_CXX_FLAGS_RELEASE=\"-O3 -DNDEBUG -fno-fast-math\"); see sp_ieee.h"
#endif

#endif
