// The general Ogden path (non-integer exponents) for one element or two at a time (lanes.hpp), in
// three stages so that a kernel can run each over a batch of elements (the latency chains of
// consecutive elements then overlap, and the library calls run on plain numbers):
//   1. ogden_spectrum (lanes): kinematics from H = F - I, the eigenvalues of b - I from the
//      closed-form cubic;
//   2. ogden_stretch_powers (one element): x_ik = lb_k^alpha_i - 1 from log1p/expm1 (glibc);
//   3. ogden_stress (lanes): the stress from the spectral projectors (Sylvester), the wave modulus.
// The same steps as Ogden::prepare + Ogden::finish on their separated path (hyperelastic_common.hpp,
// ogden.cpp).
//
// Only the regular case is handled: the deviator of b - I in 1e-60 .. 1e60 and nonzero, its two
// closest eigenvalues separated (k_min_separation), every stretch finite, J > 0 (the mask of
// stage 1), and the expm1 arguments in range (stage 2's result). An element where one of them
// fails must be evaluated by Ogden::evaluate instead (the eigenvector path); its outputs here are
// meaningless. Prony terms are not applied (the caller adds them, or uses Ogden::evaluate).
#pragma once

#include <algorithm>
#include <cmath>

#include "material/fast_cbrt.hpp"
#include "material/lanes.hpp"
#include "material/smith_root.hpp"
#include "material/ogden.hpp"

namespace myodyn::material {

// Largest |alpha ln lb| for which expm1 is evaluated on the regular path.
inline constexpr real_t k_ogden_expm1_max = 700;

template <class T>
inline void ogden_spectrum(const T F[9], OgdenSpectrum<T>& sp) {
    using lanes::abs;
    using lanes::both;
    using lanes::max;
    // Kinematics (compute_kinematics): H = F - I, b - I = H + H^T + H H^T, J - 1.
    T h[9], bm[6];
    lane_kinematics(F, h, bm, sp.jm1, sp.j);

    // Eigenvalues of b - I: deviator d (scaling is left out: it only keeps d^3 in range, which the
    // regular path asks for), its eigenvalues rs t_k from the scaled cubic t^3 - 3t - 2 cos3 = 0.
    const T mean = (bm[0] + bm[1] + bm[2]) * (1.0 / 3.0);
    T* d = sp.d;
    d[0] = bm[0] - mean;
    d[1] = bm[1] - mean;
    d[2] = bm[2] - mean;
    for (int c = 3; c < 6; ++c) d[c] = bm[c];
    T scale = abs(d[0]);
    for (int c = 1; c < 6; ++c) scale = max(scale, abs(d[c]));
    auto regular = both(scale > 1e-60, scale < 1e60);
    const T tr3 = (d[0] + d[1] + d[2]) * (1.0 / 3.0);
    d[0] = d[0] - tr3;
    d[1] = d[1] - tr3;
    d[2] = d[2] - tr3;
    auto nonzero = d[0] != 0.0;
    for (int c = 1; c < 6; ++c) nonzero = lanes::either(nonzero, d[c] != 0.0);
    regular = both(regular, nonzero);
    const T j2 = 0.5 * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + d[3] * d[3] + d[4] * d[4] + d[5] * d[5];
    const T j3 = d[0] * (d[1] * d[2] - d[4] * d[4]) - d[3] * (d[3] * d[2] - d[4] * d[5]) +
                 d[5] * (d[3] * d[4] - d[1] * d[5]);
    sp.rs = lanes::sqrt(j2 * (1.0 / 3.0));
    const T rs = sp.rs;
    T cos3 = 0.5 * j3 / (rs * rs * rs);
    cos3 = lanes::select(cos3 < -1.0, T{} - 1.0, lanes::select(1.0 < cos3, T{} + 1.0, cos3));  // std::clamp
    const T ac = abs(cos3);
    const T t1 = largest_smith_root(ac);
    const T disc = 12.0 - 3.0 * t1 * t1;
    regular = both(regular, disc >= k_min_separation);
    T t2 = 0.5 * (lanes::sqrt(max(disc, T{})) - t1);
    t2 = t2 - (t2 * (t2 * t2 - 3.0) - 2.0 * ac) / (3.0 * (t2 * t2 - 1.0));
    const T t3 = -t1 - t2;
    const T sign = lanes::select(cos3 >= 0.0, T{} + 1.0, T{} - 1.0);
    sp.t[0] = sign * t1;
    sp.t[1] = sign * t2;
    sp.t[2] = sign * t3;
    for (int k = 0; k < 3; ++k) {
        sp.beta[k] = mean + (tr3 + rs * sp.t[k]);
        regular = both(regular, both(sp.beta[k] > -1.0, sp.beta[k] < 1e300));
    }
    sp.regular = both(regular, sp.j > 0.0);
}

// Stage 2, one element: x[3 i + k] = lb_k^alpha_i - 1 = expm1(alpha_i ln lb_k) with
// ln lb_k = log1p(beta_k) / 2 - mean; false when an argument is beyond k_ogden_expm1_max (then x
// is not set) unless checked is false (then expm1 of any argument: huge stretches give inf, which
// the caller's finiteness test catches). beta > -1.
inline bool ogden_stretch_powers(const Ogden& o, const real_t beta[3], real_t* x, bool checked = true) {
    real_t l[3];
    for (int k = 0; k < 3; ++k) l[k] = 0.5 * std::log1p(beta[k]);
    const real_t lmean = (l[0] + l[1] + l[2]) * (1.0 / 3.0);
    const real_t lb[3] = {l[0] - lmean, l[1] - lmean, l[2] - lmean};
    const real_t lmax = std::max(std::fabs(lb[0]), std::max(std::fabs(lb[1]), std::fabs(lb[2])));
    real_t amax = 0;
    for (int i = 0; i < o.n_terms; ++i) amax = std::max(amax, std::fabs(o.alpha[i]));
    if (checked && !(amax * lmax <= k_ogden_expm1_max)) return false;
    for (int i = 0; i < o.n_terms; ++i)
        for (int k = 0; k < 3; ++k) x[3 * i + k] = std::expm1(o.alpha[i] * lb[k]);
    return true;
}

// Deviatoric principal Kirchhoff stress tau_k = sum_i mu_i (lb_k^a_i - mean_m lb_m^a_i) from the
// stretch powers x (stage 2), formed from expm1 so that the O(strain) differences are exact at
// small strain, and an upper estimate of the current shear tangent (Kirchhoff).
template <class T>
inline void ogden_principal_kirchhoff(const Ogden& o, const T* x, T tau[3], T& shear_t) {
    using lanes::max;
    tau[0] = tau[1] = tau[2] = T{};
    shear_t = T{};
    for (int i = 0; i < o.n_terms; ++i) {
        const T* xi = x + 3 * i;
        const T xm = (xi[0] + xi[1] + xi[2]) * (1.0 / 3.0);
        tau[0] = tau[0] + o.mu[i] * (xi[0] - xm);
        tau[1] = tau[1] + o.mu[i] * (xi[1] - xm);
        tau[2] = tau[2] + o.mu[i] * (xi[2] - xm);
        shear_t = shear_t + 0.5 * std::fabs(o.mu[i] * o.alpha[i]) * (1.0 + max(xi[0], max(xi[1], xi[2])));
    }
}

// Stage 3: sigma (Cauchy, Voigt, without Prony terms) and the P-wave modulus from the spectrum
// and the stretch powers x (3 per term, as stage 2 writes them).
template <class T>
inline void ogden_stress(const Ogden& o, const OgdenSpectrum<T>& sp, const T* x, T sigma[6], T& modulus) {
    T tau[3], shear_t;
    ogden_principal_kirchhoff(o, x, tau, shear_t);
    const T inv_j = 1.0 / sp.j;
    const T p = o.bulk * sp.jm1 * inv_j;

    // sigma = sum_k s_k n_k n_k^T + p I from the projectors n_k n_k^T = (d^2 + t_k rs d + (t_k^2 - 3) rs^2 I)
    // / (3 (t_k^2 - 1) rs^2) (Sylvester, in units of rs: J2 = 3); with
    // D_k = 3 (t_k^2 - 1) and r = 1 / (D_0 D_1 D_2 rs), 1/D_0 = D_1 D_2 rs r, ..., 1/rs = D_0 D_1 D_2 r.
    const T* t = sp.t;
    const T* d = sp.d;
    T den[3];
    for (int k = 0; k < 3; ++k) den[k] = 3.0 * (t[k] * t[k] - 1.0);
    const T d01 = den[0] * den[1];
    const T r = 1.0 / (d01 * den[2] * sp.rs);
    const T inv_rs = d01 * den[2] * r;
    const T rs_r = sp.rs * r;
    const T inv_den[3] = {den[1] * den[2] * rs_r, den[0] * den[2] * rs_r, d01 * rs_r};
    T ca = T{}, cb = T{}, cc = T{};
    for (int k = 0; k < 3; ++k) {
        const T w = tau[k] * inv_j * inv_den[k];
        ca = ca + w;
        cb = cb + w * t[k];
        cc = cc + w * (t[k] * t[k] - 3.0);
    }
    ca = ca * (inv_rs * inv_rs);  // multiplies d^2
    cb = cb * inv_rs;             // multiplies d
    cc = cc + p;
    const T q[6] = {d[0] * d[0] + d[3] * d[3] + d[5] * d[5], d[3] * d[3] + d[1] * d[1] + d[4] * d[4],
                    d[5] * d[5] + d[4] * d[4] + d[2] * d[2], d[0] * d[3] + d[3] * d[1] + d[5] * d[4],
                    d[3] * d[5] + d[1] * d[4] + d[4] * d[2], d[5] * d[0] + d[4] * d[3] + d[2] * d[5]};
    for (int c = 0; c < 6; ++c) sigma[c] = ca * q[c] + cb * d[c];
    sigma[0] = sigma[0] + cc;
    sigma[1] = sigma[1] + cc;
    sigma[2] = sigma[2] + cc;
    // Dilatational tangent of the Cauchy pressure, dp/d ln J = K / J (stiffens in compression).
    modulus = o.bulk * inv_j + 4.0 / 3.0 * (shear_t * inv_j + o.prony.instantaneous_shear());
}

// ---- Even integer exponents alpha = 2m, 1 <= |m| <= 8 (Ogden::all_even): no eigen-solve ----
// The lb_k^alpha are the eigenvalues of bbar^m = J^(-2m/3) b^m (same eigenvectors), so the term's
// deviatoric Kirchhoff stress sum_k mu (lb_k^alpha - mean) n_k n_k^T is mu J^(-2m/3) dev(b^m).
// To keep small strains exact, b^m is carried as P_m = b^m - I (P_1 = b - I from H = F - I):
//   b^(p+q) - I = P_p + P_q + P_p P_q,  b^-1 - I = -b^-1 (b - I) = -adj(b) (b - I) / J^2,
// where the products are of commuting symmetric matrices (powers of b), hence symmetric.
// The VIVA+ muscle set (alpha = 8: m = 4) costs two symmetric squarings and one cbrt.
namespace even_powers {

// x^n for an integer n >= 0 by repeated squaring (unrolled: N is a constant).
template <unsigned N, class T>
inline T int_power(T x) {
    T r = x * 0.0 + 1.0;
    unsigned n = N;
    bool first = true;
    while (n) {
        if (n & 1u) {
            r = first ? x : r * x;
            first = false;
        }
        n >>= 1u;
        if (n) x = x * x;
    }
    return r;
}

// c = a b for commuting symmetric a, b (Voigt xx yy zz xy yz zx): c is symmetric.
template <class T>
inline void sym_product(const T a[6], const T b[6], T c[6]) {
    c[0] = a[0] * b[0] + a[3] * b[3] + a[5] * b[5];
    c[1] = a[3] * b[3] + a[1] * b[1] + a[4] * b[4];
    c[2] = a[5] * b[5] + a[4] * b[4] + a[2] * b[2];
    c[3] = a[0] * b[3] + a[3] * b[1] + a[5] * b[4];
    c[4] = a[3] * b[5] + a[1] * b[4] + a[4] * b[2];
    c[5] = a[5] * b[0] + a[4] * b[3] + a[2] * b[5];
}

// r = P_p + P_q + P_p P_q = b^(p+q) - I (r may alias neither input).
template <class T>
inline void combine_powers(const T pp[6], const T pq[6], T r[6]) {
    sym_product(pp, pq, r);
    for (int c = 0; c < 6; ++c) r[c] = r[c] + (pp[c] + pq[c]);
}

// P_n = b^n - I (n = N >= 1) by repeated squaring from P_1 (or P_-1 for b^-n).
template <unsigned N, class T>
inline void power_minus_identity(const T first[6], T out[6]) {
    T base[6], tmp[6];
    for (int c = 0; c < 6; ++c) base[c] = first[c];
    unsigned n = N;
    bool have = false;
    while (true) {
        if (n & 1u) {
            if (have) {
                combine_powers(out, base, tmp);
                for (int c = 0; c < 6; ++c) out[c] = tmp[c];
            } else {
                for (int c = 0; c < 6; ++c) out[c] = base[c];
                have = true;
            }
        }
        n >>= 1u;
        if (n == 0) break;
        combine_powers(base, base, tmp);
        for (int c = 0; c < 6; ++c) base[c] = tmp[c];
    }
}

// One term's P_m (m != 0) and its scale J^(-2m/3) = t^(-2m), from scale_base = t^-2 (m > 0) or t^2 (m < 0).
template <unsigned N, class T>
[[gnu::always_inline]] inline T term_power(const T first[6], T scale_base, T p[6]) {
    power_minus_identity<N>(first, p);
    return int_power<N>(scale_base);
}

template <class T>
[[gnu::always_inline]] inline T term_power(unsigned n, const T first[6], T scale_base, T p[6]) {
    switch (n) {
        case 1: return term_power<1>(first, scale_base, p);
        case 2: return term_power<2>(first, scale_base, p);
        case 3: return term_power<3>(first, scale_base, p);
        case 4: return term_power<4>(first, scale_base, p);
        case 5: return term_power<5>(first, scale_base, p);
        case 6: return term_power<6>(first, scale_base, p);
        case 7: return term_power<7>(first, scale_base, p);
        default: return term_power<8>(first, scale_base, p);
    }
}

}  // namespace even_powers

// sigma (Cauchy, Voigt, without Prony terms) and the P-wave modulus for an all-even set from
// b - I (bm) and J; regular where J > 0 (else the outputs are meaningless).
template <class T>
inline lanes::mask_t<T> ogden_even_stress(const Ogden& o, const T bm[6], T jm1, T j, T sigma[6], T& modulus) {
    using namespace even_powers;
    const auto regular = j > 0.0;
    // P_-1 = b^-1 - I = -adj(b) (b - I) / J^2, needed only for negative exponents.
    T pm1[6] = {T{}, T{}, T{}, T{}, T{}, T{}};
    bool negative = false;
    for (int i = 0; i < o.n_terms; ++i) negative = negative || o.even_m[i] < 0;
    if (negative) {
        const T b[6] = {1.0 + bm[0], 1.0 + bm[1], 1.0 + bm[2], bm[3], bm[4], bm[5]};
        const T adj[6] = {b[1] * b[2] - b[4] * b[4], b[0] * b[2] - b[5] * b[5], b[0] * b[1] - b[3] * b[3],
                          b[4] * b[5] - b[3] * b[2], b[3] * b[5] - b[0] * b[4], b[3] * b[4] - b[1] * b[5]};
        const T inv_j2 = 1.0 / (j * j);
        sym_product(adj, bm, pm1);
        for (T& c : pm1) c = c * -inv_j2;
    }
    // J^(-2m/3) = t^(-2m), t = J^(1/3).
    const T t = cbrt_positive_lanes(lanes::select(regular, j, T{} + 1.0));
    const T t2 = t * t;
    const T inv_t2 = 1.0 / t2;
    T tau[6] = {T{}, T{}, T{}, T{}, T{}, T{}};  // deviatoric Kirchhoff stress
    T shear_t = T{};                              // upper estimate of the current shear tangent (Kirchhoff)
    for (int i = 0; i < o.n_terms; ++i) {
        const int m = o.even_m[i];
        T p[6];
        const T scale = m > 0 ? term_power(static_cast<unsigned>(m), bm, inv_t2, p)
                              : term_power(static_cast<unsigned>(-m), pm1, t2, p);
        const T mean = (p[0] + p[1] + p[2]) * (1.0 / 3.0);
        const T dev[6] = {p[0] - mean, p[1] - mean, p[2] - mean, p[3], p[4], p[5]};
        const T ms = o.mu[i] * scale;
        for (int c = 0; c < 6; ++c) tau[c] = tau[c] + ms * dev[c];
        // Largest lb_k^alpha = scale * (1 + largest eigenvalue of P_m), bounded rotation-invariantly
        // by the mean plus sqrt(2/3 |dev P|^2) (exact when two stretches are equal, e.g. at F = I).
        const T dev2 = dev[0] * dev[0] + dev[1] * dev[1] + dev[2] * dev[2] +
                       2.0 * (dev[3] * dev[3] + dev[4] * dev[4] + dev[5] * dev[5]);
        shear_t = shear_t + 0.5 * std::fabs(o.mu[i] * o.alpha[i]) * scale * (1.0 + mean + lanes::sqrt(2.0 / 3.0 * dev2));
    }
    const T inv_j = 1.0 / j;
    // Volumetric: U = K (J - 1 - ln J), p = dU/dJ = K (J - 1) / J.
    const T pressure = o.bulk * jm1 * inv_j;
    for (int c = 0; c < 6; ++c) sigma[c] = tau[c] * inv_j;
    for (int c = 0; c < 3; ++c) sigma[c] = sigma[c] + pressure;
    modulus = o.bulk * inv_j + 4.0 / 3.0 * (shear_t * inv_j + o.prony.instantaneous_shear());
    return regular;
}

}  // namespace myodyn::material
