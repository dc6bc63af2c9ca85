// Code written once for one element (T = real_t) and for two at a time (T = lanes::d2, the two
// lanes of an SSE2 register, GCC vector extensions): the kernels that evaluate pairs of elements
// (element/tet4_hyper.cpp, element/hex8.cpp) use the same template for the pair and for a single element, so every
// element gets the same bits whichever partner it had (a lane of a packed IEEE operation rounds as
// the scalar operation does; CMakeLists.txt sets -ffp-contract=off, without which GCC fuses a * b + c
// on FMA targets in either form, differently).
// Only element-wise arithmetic, comparisons and selects are used: no horizontal operation, no
// reassociation.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/types.hpp"

namespace myodyn::lanes {

using d2 = double __attribute__((vector_size(16)));
using m2 = std::int64_t __attribute__((vector_size(16)));  // a lane-wise comparison: all ones or zero

// The mask type of T's comparisons: bool for a number, m2 for a pair.
template <class T>
struct mask_of {
    using type = bool;
};
template <>
struct mask_of<d2> {
    using type = m2;
};
template <class T>
using mask_t = typename mask_of<T>::type;

inline real_t select(bool c, real_t a, real_t b) { return c ? a : b; }
inline d2 select(m2 c, d2 a, d2 b) { return c ? a : b; }

// std::max / std::min semantics (the second argument when the comparison is false, e.g. NaN).
inline real_t max(real_t a, real_t b) { return a < b ? b : a; }
inline d2 max(d2 a, d2 b) { return a < b ? b : a; }
inline real_t min(real_t a, real_t b) { return b < a ? b : a; }
inline d2 min(d2 a, d2 b) { return b < a ? b : a; }

inline real_t abs(real_t x) { return std::fabs(x); }
inline d2 abs(d2 x) { return reinterpret_cast<d2>(reinterpret_cast<m2>(x) & 0x7fffffffffffffffLL); }

inline real_t sqrt(real_t x) { return std::sqrt(x); }
inline d2 sqrt(d2 x) { return __builtin_ia32_sqrtpd(x); }

// Library functions lane by lane (glibc's scalar functions: the same result in every lane).
inline real_t expm1(real_t x) { return std::expm1(x); }
inline d2 expm1(d2 x) { return d2{std::expm1(x[0]), std::expm1(x[1])}; }
inline real_t log1p(real_t x) { return std::log1p(x); }
inline d2 log1p(d2 x) { return d2{std::log1p(x[0]), std::log1p(x[1])}; }

// Logical and / or of masks, and "every lane true".
inline bool both(bool a, bool b) { return a && b; }
inline m2 both(m2 a, m2 b) { return a & b; }
inline bool either(bool a, bool b) { return a || b; }
inline m2 either(m2 a, m2 b) { return a | b; }
inline bool lane(bool m, int) { return m; }
inline bool lane(m2 m, int l) { return m[l] != 0; }

// A pair from two numbers, and a lane of it.
inline d2 pack(real_t lane0, real_t lane1) { return d2{lane0, lane1}; }
inline real_t lane(real_t x, int) { return x; }
inline real_t lane(d2 x, int l) { return x[l]; }

}  // namespace myodyn::lanes
