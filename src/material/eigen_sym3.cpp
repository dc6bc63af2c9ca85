#include "material/eigen_sym3.hpp"

#include "material/hyperelastic_common.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace myodyn::material {

namespace {

inline void cross3(const real_t a[3], const real_t b[3], real_t c[3]) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

inline real_t dot3(const real_t a[3], const real_t b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// y = D x for the symmetric D stored as {d00, d11, d22, d01, d12, d20}.
inline void sym_apply(const real_t d[6], const real_t x[3], real_t y[3]) {
    y[0] = d[0] * x[0] + d[3] * x[1] + d[5] * x[2];
    y[1] = d[3] * x[0] + d[1] * x[1] + d[4] * x[2];
    y[2] = d[5] * x[0] + d[4] * x[1] + d[2] * x[2];
}

// Unit eigenvector of the (well separated) eigenvalue eta of D: the largest cross product of two
// rows of D - eta I, which has rank 2.
inline void distinct_eigenvector(const real_t d[6], real_t eta, real_t v[3]) {
    const real_t r0[3] = {d[0] - eta, d[3], d[5]};
    const real_t r1[3] = {d[3], d[1] - eta, d[4]};
    const real_t r2[3] = {d[5], d[4], d[2] - eta};
    real_t c[3][3];
    cross3(r0, r1, c[0]);
    cross3(r0, r2, c[1]);
    cross3(r1, r2, c[2]);
    int best = 0;
    real_t best_n2 = dot3(c[0], c[0]);
    for (int k = 1; k < 3; ++k) {
        const real_t n2 = dot3(c[k], c[k]);
        if (n2 > best_n2) {
            best = k;
            best_n2 = n2;
        }
    }
    if (best_n2 > 0) {
        const real_t inv = 1.0 / std::sqrt(best_n2);
        for (int j = 0; j < 3; ++j) v[j] = c[best][j] * inv;
        return;
    }
    // D - eta I of rank 1 (eta a double root: only reachable through round-off): D - eta I is a
    // multiple of w w^T with w the distinct eigenvector, so take its largest row.
    const real_t* rows[3] = {r0, r1, r2};
    best = 0;
    best_n2 = dot3(r0, r0);
    for (int k = 1; k < 3; ++k) {
        const real_t n2 = dot3(rows[k], rows[k]);
        if (n2 > best_n2) {
            best = k;
            best_n2 = n2;
        }
    }
    if (!(best_n2 > 0)) {  // D = eta I: any vector
        v[0] = 1;
        v[1] = v[2] = 0;
        return;
    }
    const real_t inv = 1.0 / std::sqrt(best_n2);
    for (int j = 0; j < 3; ++j) v[j] = rows[best][j] * inv;
}

// A unit vector u orthogonal to the unit vector v: v crossed with the axis it is least aligned to.
inline void orthogonal_unit(const real_t v[3], real_t u[3]) {
    const real_t ax = std::fabs(v[0]), ay = std::fabs(v[1]), az = std::fabs(v[2]);
    if (ax <= ay && ax <= az) {  // e0 x v
        const real_t inv = 1.0 / std::sqrt(v[1] * v[1] + v[2] * v[2]);
        u[0] = 0;
        u[1] = -v[2] * inv;
        u[2] = v[1] * inv;
    } else if (ay <= az) {  // e1 x v
        const real_t inv = 1.0 / std::sqrt(v[0] * v[0] + v[2] * v[2]);
        u[0] = v[2] * inv;
        u[1] = 0;
        u[2] = -v[0] * inv;
    } else {  // e2 x v
        const real_t inv = 1.0 / std::sqrt(v[0] * v[0] + v[1] * v[1]);
        u[0] = -v[1] * inv;
        u[1] = v[0] * inv;
        u[2] = 0;
    }
}

// The largest root t in [sqrt 3, 2] of t^3 - 3 t - 2 a = 0 for a in [0, 1], i.e. 2 cos(acos(a) / 3),
// without acos and cos: a degree-8 least-squares fit of that function on [0, 1] in Chebyshev
// nodes (error <= 8.6e-9), evaluated by Estrin's scheme (short dependency chain), and one Newton
// step (the root is simple, f' = 3 t^2 - 3 >= 6, so the error squares: <= 3 ulp against the
// trigonometric form on 200,001 points, as the former cubic fit with two Newton steps; one
// division less on the latency chain).
inline real_t largest_smith_root(real_t a) {
    const real_t a2 = a * a, a4 = a2 * a2;
    const real_t p01 = 1.7320508160771473 + 0.33333253545436259 * a;
    const real_t p23 = -0.096206550931572959 + 0.049197679400481059 * a;
    const real_t p45 = -0.030190566774003863 + 0.018744179736914713 * a;
    const real_t p67 = -0.0098590655213992105 + 0.0035427642388999045 * a;
    const real_t p03 = p01 + p23 * a2, p47 = p45 + p67 * a2;
    real_t t = p03 + (p47 + -0.00061179793006451084 * a4) * a4;
    t -= (t * (t * t - 3.0) - 2.0 * a) / (3.0 * (t * t - 1.0));
    return t;
}

// (t_2 - t_3)^2 = 12 - 3 t_1^2 below which spectrum_sym3 leaves the pair to eigen_sym3's rotation:
// then |t_k^2 - 1| >= 0.3 for every root (projector denominators) and t_2 is found to round-off.
constexpr real_t k_min_separation = 0.3;

}  // namespace

bool spectrum_sym3(const real_t a[6], SymSpectrum3& sp) {
    sp.separated = false;
    // The steps of eigen_sym3 up to the scaled invariants (see there).
    const real_t mean = (a[0] + a[1] + a[2]) / 3.0;
    real_t* d = sp.d;
    d[0] = a[0] - mean;
    d[1] = a[1] - mean;
    d[2] = a[2] - mean;
    d[3] = a[3];
    d[4] = a[4];
    d[5] = a[5];
    real_t scale = 0;
    for (int c = 0; c < 6; ++c) scale = std::max(scale, std::fabs(d[c]));
    if (!(scale > 1e-290)) return false;
    // Scaling only keeps d^3 in range: where it is (every strain a solid sees), it is left out,
    // and with it two divisions on the latency chain of the kernels' spectrum.
    const bool scaled = !(scale > 1e-60 && scale < 1e60);
    const real_t inv_scale = scaled ? 1.0 / scale : 1.0;
    if (!scaled) scale = 1;
    for (int c = 0; c < 6; ++c) d[c] *= inv_scale;
    const real_t tr3 = (d[0] + d[1] + d[2]) * (1.0 / 3.0);
    d[0] -= tr3;
    d[1] -= tr3;
    d[2] -= tr3;
    real_t rescale = 1;
    if (scaled) {
        rescale = 0;
        for (int c = 0; c < 6; ++c) rescale = std::max(rescale, std::fabs(d[c]));
        if (!(rescale > 0)) return false;
        const real_t inv_rescale = 1.0 / rescale;
        for (int c = 0; c < 6; ++c) d[c] *= inv_rescale;
    } else if (d[0] == 0 && d[1] == 0 && d[2] == 0 && d[3] == 0 && d[4] == 0 && d[5] == 0) {
        return false;
    }
    const real_t j2 = 0.5 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + d[3] * d[3] + d[4] * d[4] + d[5] * d[5];
    const real_t j3 = d[0] * (d[1] * d[2] - d[4] * d[4]) - d[3] * (d[3] * d[2] - d[4] * d[5]) +
                      d[5] * (d[3] * d[4] - d[1] * d[5]);
    const real_t rs = std::sqrt(j2 * (1.0 / 3.0));
    const real_t cos3 = std::clamp(0.5 * j3 / (rs * rs * rs), -1.0, 1.0);
    const real_t ac = std::fabs(cos3);
    // Roots of t^3 - 3t - 2 ac: t1 (largest), t2 = (sqrt(12 - 3 t1^2) - t1) / 2 (middle, refined by
    // one Newton step: simple root, |f'| >= 1.5 here), t3 = -t1 - t2 (trace 0).
    const real_t t1 = largest_smith_root(ac);
    const real_t disc = 12.0 - 3.0 * t1 * t1;
    if (!(disc >= k_min_separation)) return false;
    real_t t2 = 0.5 * (std::sqrt(disc) - t1);
    t2 -= (t2 * (t2 * t2 - 3.0) - 2.0 * ac) / (3.0 * (t2 * t2 - 1.0));
    const real_t t3 = -t1 - t2;
    const real_t sign = cos3 >= 0 ? 1.0 : -1.0;  // the roots change sign with cos3
    const real_t t[3] = {sign * t1, sign * t2, sign * t3};
    for (int k = 0; k < 3; ++k) {
        sp.t[k] = t[k];
        sp.value[k] = mean + scale * (tr3 + rescale * (rs * t[k]));
    }
    sp.rs = rs;
    sp.separated = true;
    return true;
}

void spectrum_sym3_pair(const real_t a0[6], const real_t a1[6], SymSpectrum3& s0, SymSpectrum3& s1) {
#if defined(__SSE2__)
    // spectrum_sym3's unscaled path for two matrices in the two lanes: the same operations in the
    // same order (packed and scalar SSE2 arithmetic round alike), so each lane equals the scalar
    // result bit for bit. A lane outside that path (deviator out of 1e-60 .. 1e60, zero, or two
    // roots closer than k_min_separation) is redone by spectrum_sym3 itself.
    auto pack = [&](int c) { return _mm_set_pd(a1[c], a0[c]); };
    const __m128d third = _mm_set1_pd(1.0 / 3.0), three = _mm_set1_pd(3.0), half = _mm_set1_pd(0.5);
    const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
    const __m128d mean = _mm_div_pd(_mm_add_pd(_mm_add_pd(pack(0), pack(1)), pack(2)), three);
    __m128d d[6] = {_mm_sub_pd(pack(0), mean), _mm_sub_pd(pack(1), mean), _mm_sub_pd(pack(2), mean),
                    pack(3), pack(4), pack(5)};
    __m128d scale = _mm_setzero_pd();
    for (int c = 0; c < 6; ++c) scale = _mm_max_pd(scale, _mm_and_pd(d[c], abs_mask));
    const __m128d in_range = _mm_and_pd(_mm_cmpgt_pd(scale, _mm_set1_pd(1e-60)), _mm_cmplt_pd(scale, _mm_set1_pd(1e60)));
    const __m128d tr3 = _mm_mul_pd(_mm_add_pd(_mm_add_pd(d[0], d[1]), d[2]), third);
    for (int c = 0; c < 3; ++c) d[c] = _mm_sub_pd(d[c], tr3);
    __m128d nonzero = _mm_setzero_pd();
    for (int c = 0; c < 6; ++c) nonzero = _mm_or_pd(nonzero, _mm_cmpneq_pd(d[c], _mm_setzero_pd()));
    const __m128d j2 = _mm_add_pd(
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(half, _mm_add_pd(_mm_add_pd(_mm_mul_pd(d[0], d[0]), _mm_mul_pd(d[1], d[1])),
                                                          _mm_mul_pd(d[2], d[2]))),
                              _mm_mul_pd(d[3], d[3])),
                   _mm_mul_pd(d[4], d[4])),
        _mm_mul_pd(d[5], d[5]));
    const __m128d j3 = _mm_add_pd(
        _mm_sub_pd(_mm_mul_pd(d[0], _mm_sub_pd(_mm_mul_pd(d[1], d[2]), _mm_mul_pd(d[4], d[4]))),
                   _mm_mul_pd(d[3], _mm_sub_pd(_mm_mul_pd(d[3], d[2]), _mm_mul_pd(d[4], d[5])))),
        _mm_mul_pd(d[5], _mm_sub_pd(_mm_mul_pd(d[3], d[4]), _mm_mul_pd(d[1], d[5]))));
    const __m128d rs = _mm_sqrt_pd(_mm_mul_pd(j2, third));
    const __m128d one = _mm_set1_pd(1.0);
    __m128d cos3 = _mm_div_pd(_mm_mul_pd(half, j3), _mm_mul_pd(_mm_mul_pd(rs, rs), rs));
    cos3 = _mm_max_pd(_mm_set1_pd(-1.0), _mm_min_pd(cos3, one));  // std::clamp for a number
    const __m128d ac = _mm_and_pd(cos3, abs_mask);
    // largest_smith_root, lane-wise
    const __m128d ac2 = _mm_mul_pd(ac, ac), ac4 = _mm_mul_pd(ac2, ac2);
    auto lin = [&](real_t c0, real_t c1) { return _mm_add_pd(_mm_set1_pd(c0), _mm_mul_pd(_mm_set1_pd(c1), ac)); };
    const __m128d p01 = lin(1.7320508160771473, 0.33333253545436259);
    const __m128d p23 = lin(-0.096206550931572959, 0.049197679400481059);
    const __m128d p45 = lin(-0.030190566774003863, 0.018744179736914713);
    const __m128d p67 = lin(-0.0098590655213992105, 0.0035427642388999045);
    const __m128d p03 = _mm_add_pd(p01, _mm_mul_pd(p23, ac2)), p47 = _mm_add_pd(p45, _mm_mul_pd(p67, ac2));
    __m128d t1 = _mm_add_pd(p03, _mm_mul_pd(_mm_add_pd(p47, _mm_mul_pd(_mm_set1_pd(-0.00061179793006451084), ac4)), ac4));
    const __m128d two = _mm_set1_pd(2.0);
    auto newton = [&](__m128d t) {
        const __m128d tt = _mm_mul_pd(t, t);
        const __m128d f = _mm_sub_pd(_mm_mul_pd(t, _mm_sub_pd(tt, three)), _mm_mul_pd(two, ac));
        return _mm_sub_pd(t, _mm_div_pd(f, _mm_mul_pd(three, _mm_sub_pd(tt, one))));
    };
    t1 = newton(t1);
    const __m128d disc = _mm_sub_pd(_mm_set1_pd(12.0), _mm_mul_pd(_mm_mul_pd(three, t1), t1));
    const __m128d separated = _mm_cmpge_pd(disc, _mm_set1_pd(k_min_separation));
    __m128d t2 = _mm_mul_pd(half, _mm_sub_pd(_mm_sqrt_pd(_mm_max_pd(disc, _mm_setzero_pd())), t1));
    t2 = newton(t2);
    const __m128d t3 = _mm_sub_pd(_mm_sub_pd(_mm_setzero_pd(), t1), t2);
    const __m128d sign = _mm_or_pd(_mm_and_pd(_mm_cmpge_pd(cos3, _mm_setzero_pd()), one),
                                   _mm_andnot_pd(_mm_cmpge_pd(cos3, _mm_setzero_pd()), _mm_set1_pd(-1.0)));
    const __m128d t[3] = {_mm_mul_pd(sign, t1), _mm_mul_pd(sign, t2), _mm_mul_pd(sign, t3)};
    const int ok = _mm_movemask_pd(_mm_and_pd(_mm_and_pd(in_range, nonzero), separated));
    alignas(16) real_t lane[2];
    SymSpectrum3* out[2] = {&s0, &s1};
    const real_t* in[2] = {a0, a1};
    for (int l = 0; l < 2; ++l) {
        if (!(ok & (1 << l))) {
            spectrum_sym3(in[l], *out[l]);
            continue;
        }
        SymSpectrum3& sp = *out[l];
        for (int c = 0; c < 6; ++c) {
            _mm_store_pd(lane, d[c]);
            sp.d[c] = lane[l];
        }
        for (int k = 0; k < 3; ++k) {
            _mm_store_pd(lane, t[k]);
            sp.t[k] = lane[l];
            _mm_store_pd(lane, _mm_add_pd(mean, _mm_add_pd(tr3, _mm_mul_pd(rs, t[k]))));
            sp.value[k] = lane[l];
        }
        _mm_store_pd(lane, rs);
        sp.rs = lane[l];
        sp.separated = true;
    }
#else
    spectrum_sym3(a0, s0);
    spectrum_sym3(a1, s1);
#endif
}

void assemble_from_projectors(const SymSpectrum3& sp, const real_t sk[3], real_t p, real_t sigma[6]) {
    // In units of rs: dt = d / rs has eigenvalues t_k and J2 = 3, so n_k n_k^T =
    // (dt^2 + t_k dt + (t_k^2 - 3) I) / (3 (t_k^2 - 1)).
    real_t ca = 0, cb = 0, cc = 0;
    for (int k = 0; k < 3; ++k) {
        const real_t t = sp.t[k], t2 = t * t;
        const real_t w = sk[k] / (3.0 * (t2 - 1.0));
        ca += w;
        cb += w * t;
        cc += w * (t2 - 3.0);
    }
    const real_t inv_rs = 1.0 / sp.rs;
    ca *= inv_rs * inv_rs;  // multiplies d^2
    cb *= inv_rs;           // multiplies d
    cc += p;
    const real_t* d = sp.d;
    const real_t q[6] = {d[0] * d[0] + d[3] * d[3] + d[5] * d[5], d[3] * d[3] + d[1] * d[1] + d[4] * d[4],
                         d[5] * d[5] + d[4] * d[4] + d[2] * d[2], d[0] * d[3] + d[3] * d[1] + d[5] * d[4],
                         d[3] * d[5] + d[1] * d[4] + d[4] * d[2], d[5] * d[0] + d[4] * d[3] + d[2] * d[5]};
    for (int c = 0; c < 6; ++c) sigma[c] = ca * q[c] + cb * d[c];
    sigma[0] += cc;
    sigma[1] += cc;
    sigma[2] += cc;
}

SymEigen3 eigen_sym3(const real_t a[6]) {
    SymEigen3 r{};
    const real_t mean = (a[0] + a[1] + a[2]) / 3.0;
    real_t d[6] = {a[0] - mean, a[1] - mean, a[2] - mean, a[3], a[4], a[5]};
    real_t scale = 0;
    for (real_t x : d) scale = std::max(scale, std::fabs(x));
    // A multiple of the identity (or below any meaningful magnitude): every vector is an eigenvector.
    if (!(scale > 1e-290)) {
        for (int k = 0; k < 3; ++k) {
            r.value[k] = mean;
            for (int j = 0; j < 3; ++j) r.vector[k][j] = (j == k) ? 1.0 : 0.0;
        }
        return r;
    }
    const real_t inv_scale = 1.0 / scale;
    for (real_t& x : d) x *= inv_scale;
    // When the deviator is at round-off level of the mean, subtracting the rounded mean leaves a
    // trace as large as the deviator itself (e.g. {a, b, a} one ulp apart gives {1, 0, 1} after
    // scaling); Smith's formula needs a traceless D, so centre once more (exact to round-off now).
    const real_t tr3 = (d[0] + d[1] + d[2]) / 3.0;
    d[0] -= tr3;
    d[1] -= tr3;
    d[2] -= tr3;
    // Re-scale what is left (it may be all of D, or nothing: {x, x, x} with a rounded mean).
    real_t rescale = 0;
    for (real_t x : d) rescale = std::max(rescale, std::fabs(x));
    if (!(rescale > 0)) {
        for (int k = 0; k < 3; ++k) {
            r.value[k] = mean + scale * tr3;
            for (int j = 0; j < 3; ++j) r.vector[k][j] = (j == k) ? 1.0 : 0.0;
        }
        return r;
    }
    const real_t inv_rescale = 1.0 / rescale;
    for (real_t& x : d) x *= inv_rescale;

    // Deviatoric invariants of the scaled D (|D_ij| <= 1, so J2 >= 1/2: no underflow, no 0/0).
    const real_t j2 = 0.5 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + d[3] * d[3] + d[4] * d[4] + d[5] * d[5];
    const real_t j3 = d[0] * (d[1] * d[2] - d[4] * d[4]) - d[3] * (d[3] * d[2] - d[4] * d[5]) +
                      d[5] * (d[3] * d[4] - d[1] * d[5]);
    // Eigenvalues rs t_k with rs = sqrt(J2 / 3), t_k the roots of t^3 - 3 t - 2 cos3 = 0,
    // cos3 = J3 / (2 rs^3) (Smith: t_k = 2 cos(acos(cos3) / 3 - 2 pi k / 3)).
    const real_t rs = std::sqrt(j2 / 3.0);
    const real_t cos3 = std::clamp(0.5 * j3 / (rs * rs * rs), -1.0, 1.0);
    // cos3 >= 0: the largest eigenvalue is the one farthest from the others; else the smallest,
    // which is minus the largest root for -cos3 (the roots change sign with cos3).
    const real_t eta = cos3 >= 0 ? rs * largest_smith_root(cos3) : -rs * largest_smith_root(-cos3);

    real_t v[3], u[3], w[3];
    distinct_eigenvector(d, eta, v);
    orthogonal_unit(v, u);
    cross3(v, u, w);

    // The 2x2 problem in span(u, w), solved by one Jacobi rotation.
    real_t du[3], dw[3];
    sym_apply(d, u, du);
    sym_apply(d, w, dw);
    const real_t a11 = dot3(u, du), a12 = dot3(w, du), a22 = dot3(w, dw);
    real_t t = 0;
    if (a12 != 0) {
        const real_t tau = (a22 - a11) / (2.0 * a12);
        t = (tau >= 0 ? 1.0 : -1.0) / (std::fabs(tau) + std::sqrt(1.0 + tau * tau));
    }
    const real_t c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
    real_t vals[3] = {eta, a11 - t * a12, a22 + t * a12};
    real_t vecs[3][3];
    for (int j = 0; j < 3; ++j) {
        vecs[0][j] = v[j];
        vecs[1][j] = c * u[j] - s * w[j];
        vecs[2][j] = s * u[j] + c * w[j];
    }

    // Sort descending (three compare-and-swaps).
    int order[3] = {0, 1, 2};
    if (vals[order[0]] < vals[order[1]]) std::swap(order[0], order[1]);
    if (vals[order[1]] < vals[order[2]]) std::swap(order[1], order[2]);
    if (vals[order[0]] < vals[order[1]]) std::swap(order[0], order[1]);
    for (int k = 0; k < 2; ++k) {
        r.value[k] = mean + scale * (tr3 + rescale * vals[order[k]]);
        for (int j = 0; j < 3; ++j) r.vector[k][j] = vecs[order[k]][j];
    }
    r.value[2] = mean + scale * (tr3 + rescale * vals[order[2]]);
    cross3(r.vector[0], r.vector[1], r.vector[2]);  // right-handed; same line as vecs[order[2]]
    return r;
}

}  // namespace myodyn::material
