// The root of Smith's cubic that the closed-form symmetric 3x3 eigenvalue solvers share
// (eigen_sym3.cpp, ogden_lanes.hpp), for one number or two lanes (lanes.hpp).
#pragma once

#include "core/types.hpp"

namespace myodyn::material {

// The largest root t in [sqrt 3, 2] of t^3 - 3 t - 2 a = 0 for a in [0, 1] (= 2 cos(acos(a) / 3)):
// a degree-8 least-squares fit in Chebyshev nodes (error <= 8.6e-9) by Estrin's scheme and one
// Newton step (f' = 3 t^2 - 3 >= 6: the error squares, <= 3 ulp against the trigonometric form on
// 200,001 points). Shared with eigen_sym3.cpp.
template <class T>
inline T largest_smith_root(T a) {
    const T a2 = a * a, a4 = a2 * a2;
    const T p01 = 1.7320508160771473 + 0.33333253545436259 * a;
    const T p23 = -0.096206550931572959 + 0.049197679400481059 * a;
    const T p45 = -0.030190566774003863 + 0.018744179736914713 * a;
    const T p67 = -0.0098590655213992105 + 0.0035427642388999045 * a;
    const T p03 = p01 + p23 * a2, p47 = p45 + p67 * a2;
    T t = p03 + (p47 + -0.00061179793006451084 * a4) * a4;
    t = t - (t * (t * t - 3.0) - 2.0 * a) / (3.0 * (t * t - 1.0));
    return t;
}

// (t_2 - t_3)^2 = 12 - 3 t_1^2 below which the spectral projectors are not used (ogden_lanes.hpp):
// then |t_k^2 - 1| >= 0.3 for every root (the projector denominators) and t_2 is found to round-off.
inline constexpr real_t k_min_separation = 0.3;

}  // namespace myodyn::material
