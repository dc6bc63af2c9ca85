// What the hyperelastic laws (Ogden 077_O, polynomial 077_H, Mooney-Rivlin 027, simplified rubber
// 181) share: the calling convention of their evaluation, the result type, parameter errors, and
// the small-strain-accurate kinematics they are built on.
//
// Calling convention (all four laws):
//   PointResult evaluate(const real_t F[9], real_t dt, const real_t* hist_n, real_t* hist_np1,
//                        real_t sigma[6]) const;
//   F        deformation gradient from the reference configuration, row-major: F[3*i + j] = F_ij
//   dt       time step from n to n+1 (used by the Prony terms only; 0 at set-up)
//   hist_n   history_size() reals at n (Prony internal variables), may be nullptr if size is 0
//   hist_np1 history_size() reals at n+1, written; may equal hist_n (in-place update)
//   sigma    Cauchy stress at n+1, Voigt xx yy zz xy yz zx (tensor components, symmetric)
// History starts as all zeros (stress-free reference state). Nothing is allocated.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "core/types.hpp"
#include "material/eigen_sym3.hpp"

namespace myodyn::material {

// Outcome of one material-point evaluation.
struct PointResult {
    // P-wave modulus estimate M (stress units) at the current state: the element's wave speed is
    // c = sqrt(M / rho) with rho = RO / J the current density. M = K_t + 4/3 G_t with the current
    // volumetric and (upper-estimate) shear tangents, including the instantaneous Prony moduli.
    real_t wave_modulus = 0;
    // false when J <= 0 or the stress is not finite; the kernel records the element and stops.
    bool ok = true;
};

// A parameter outside its valid range: the deck field (as named in the keyword manual) and why.
struct ParameterError {
    std::string field;    // e.g. "PR", "MU1", "ALPHA3", "GI(2)"
    std::string message;  // e.g. "Poisson's ratio must lie in [0, 0.5), got 0.5"
};
using Validation = std::optional<ParameterError>;

// Bulk modulus from the small-strain shear modulus and Poisson's ratio (linear isotropic
// elasticity: K = 2 G (1 + nu) / (3 (1 - 2 nu))), the relation LS-DYNA documents for PR.
inline real_t bulk_from_poisson(real_t shear, real_t poisson) {
    return 2.0 * shear * (1.0 + poisson) / (3.0 * (1.0 - 2.0 * poisson));
}

// Kinematics computed from H = F - I so that small strains keep all their digits (F_ii - 1 is
// exact for F_ii in [0.5, 2] by Sterbenz' lemma; b - I is then formed without cancellation).
struct Kinematics {
    real_t h[9];     // F - I, row-major
    real_t bm[6];    // b - I = H + H^T + H H^T, b = F F^T (Voigt xx yy zz xy yz zx)
    real_t jm1;      // J - 1 = tr H + I2(H) + det H
    real_t j;        // J = det F
};

// compute_kinematics for one point (T = real_t) or two lanes (material/lanes.hpp): the same steps.
template <class T>
inline void lane_kinematics(const T F[9], T h[9], T bm[6], T& jm1, T& j) {
    for (int i = 0; i < 9; ++i) h[i] = F[i];
    h[0] = h[0] - 1.0;
    h[4] = h[4] - 1.0;
    h[8] = h[8] - 1.0;
    auto hht = [h](int a, int b) { return h[3 * a] * h[3 * b] + h[3 * a + 1] * h[3 * b + 1] + h[3 * a + 2] * h[3 * b + 2]; };
    bm[0] = 2.0 * h[0] + hht(0, 0);
    bm[1] = 2.0 * h[4] + hht(1, 1);
    bm[2] = 2.0 * h[8] + hht(2, 2);
    bm[3] = h[1] + h[3] + hht(0, 1);
    bm[4] = h[5] + h[7] + hht(1, 2);
    bm[5] = h[6] + h[2] + hht(2, 0);
    const T tr = h[0] + h[4] + h[8];
    const T i2 = h[0] * h[4] + h[4] * h[8] + h[8] * h[0] - h[1] * h[3] - h[5] * h[7] - h[2] * h[6];
    const T det = h[0] * (h[4] * h[8] - h[5] * h[7]) - h[1] * (h[3] * h[8] - h[5] * h[6]) +
                  h[2] * (h[3] * h[7] - h[4] * h[6]);
    jm1 = tr + i2 + det;
    j = 1.0 + jm1;
}

inline Kinematics compute_kinematics(const real_t F[9]) {
    Kinematics k;
    lane_kinematics(F, k.h, k.bm, k.jm1, k.j);
    return k;
}

// Green-Lagrange strain E = (F^T F - I) / 2 = (H + H^T + H^T H) / 2, Voigt with tensor shears.
inline void green_strain(const real_t h[9], real_t e[6]) {
    auto hth = [h](int i, int j) { return h[i] * h[j] + h[3 + i] * h[3 + j] + h[6 + i] * h[6 + j]; };
    e[0] = h[0] + 0.5 * hth(0, 0);
    e[1] = h[4] + 0.5 * hth(1, 1);
    e[2] = h[8] + 0.5 * hth(2, 2);
    e[3] = 0.5 * (h[1] + h[3] + hth(0, 1));
    e[4] = 0.5 * (h[5] + h[7] + hth(1, 2));
    e[5] = 0.5 * (h[6] + h[2] + hth(2, 0));
}

// sigma += J^-1 F S F^T for a symmetric second Piola-Kirchhoff stress S (Voigt).
inline void add_push_forward(const real_t F[9], real_t inv_j, const real_t s[6], real_t sigma[6]) {
    const real_t S[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
    real_t FS[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) FS[i][j] = F[3 * i] * S[0][j] + F[3 * i + 1] * S[1][j] + F[3 * i + 2] * S[2][j];
    auto fsft = [&](int i, int j) { return FS[i][0] * F[3 * j] + FS[i][1] * F[3 * j + 1] + FS[i][2] * F[3 * j + 2]; };
    sigma[0] += inv_j * fsft(0, 0);
    sigma[1] += inv_j * fsft(1, 1);
    sigma[2] += inv_j * fsft(2, 2);
    sigma[3] += inv_j * fsft(0, 1);
    sigma[4] += inv_j * fsft(1, 2);
    sigma[5] += inv_j * fsft(2, 0);
}

// sigma = sum_k s_k n_k n_k^T + p I (spectral form of an isotropic stress).
inline void assemble_spectral(const SymEigen3& e, const real_t s[3], real_t p, real_t sigma[6]) {
    for (int c = 0; c < 6; ++c) sigma[c] = 0;
    for (int k = 0; k < 3; ++k) {
        const real_t* n = e.vector[k];
        sigma[0] += s[k] * n[0] * n[0];
        sigma[1] += s[k] * n[1] * n[1];
        sigma[2] += s[k] * n[2] * n[2];
        sigma[3] += s[k] * n[0] * n[1];
        sigma[4] += s[k] * n[1] * n[2];
        sigma[5] += s[k] * n[2] * n[0];
    }
    sigma[0] += p;
    sigma[1] += p;
    sigma[2] += p;
}

// Coefficient of the linear viscous stress the solid kernels add for a law (the *MAT_181 damping
// coefficient MU, see docs/materials/rubber.md); 0 for laws without one.
template <class Law>
real_t viscous_damping_coefficient(const Law& law) {
    if constexpr (requires { law.damping; }) return law.damping;
    else return 0;
}

inline bool all_finite(const real_t sigma[6]) {
    for (int c = 0; c < 6; ++c)
        if (!std::isfinite(sigma[c])) return false;
    return true;
}

}  // namespace myodyn::material
