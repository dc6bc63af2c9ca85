#include "material/eigen_sym3.hpp"

#include "material/hyperelastic_common.hpp"
#include "material/smith_root.hpp"

#include <algorithm>
#include <cmath>
#include <utility>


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

}  // namespace

SymEigen3 eigen_sym3(const real_t a[6]) {
    SymEigen3 r{};
    const real_t mean = (a[0] + a[1] + a[2]) * (1.0 / 3.0);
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
    const real_t tr3 = (d[0] + d[1] + d[2]) * (1.0 / 3.0);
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
    const real_t rs = std::sqrt(j2 * (1.0 / 3.0));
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
