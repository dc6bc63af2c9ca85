// Geometry of the trilinear 8-node hexahedron shared by the hex8 kernels (inline: they run per
// element). Node order as LS-DYNA *ELEMENT_SOLID N1..N8: N1-N4 one face counter-clockwise seen
// from the outside opposite N5-N8, N5-N8 above N1-N4. In the parent cube [-1,1]^3 node a sits at
// (xi_a, eta_a, zeta_a) = (-,-,-) (+,-,-) (+,+,-) (-,+,-) (-,-,+) (+,-,+) (+,+,+) (-,+,+).
//
// The map is written in the polynomial basis of Flanagan & Belytschko (IJNME 17 (1981) 679-706):
//   x(xi) = c0 + c1 xi + c2 eta + c3 zeta + c4 xi eta + c5 eta zeta + c6 zeta xi + c7 xi eta zeta,
//   c_k = 1/8 sum_a s_ka x_a,  s_k = (1, xi_a, eta_a, zeta_a, xi_a eta_a, eta_a zeta_a, zeta_a xi_a,
//   xi_a eta_a zeta_a).
// Integrating det(dx/dxi) over the cube exactly (done symbolically, see docs/elements.md) gives
//   V = 8 [c1,c2,c3] + 8/3 ([c1,c4,c6] - [c2,c4,c5] - [c3,c5,c6]),   [a,b,c] = a . (b x c),
// and the Flanagan-Belytschko uniform gradient B_a = dV/dx_a = 1/8 sum_k s_ka dV/dc_k (their
// "exact volume integration": b_a = B_a / V = (1/V) int dN_a/dx dV). s_4..s_7 are the hourglass
// base vectors Gamma_1..Gamma_4. The one-point (centroid) alternative uses J(0) = [c1 c2 c3]:
// V_1 = 8 det J(0), B1_a = cof J(0) (xi_a, eta_a, zeta_a).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/types.hpp"
#include "material/fast_cbrt.hpp"
#include "material/lanes.hpp"

namespace myodyn::element {

inline constexpr real_t k_hex_xi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
inline constexpr real_t k_hex_eta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
inline constexpr real_t k_hex_zeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

// Hourglass base vector alpha (0..3: xi eta, eta zeta, zeta xi, xi eta zeta) at node a.
inline real_t hex_gamma_base(int alpha, int a) {
    switch (alpha) {
        case 0: return k_hex_xi[a] * k_hex_eta[a];
        case 1: return k_hex_eta[a] * k_hex_zeta[a];
        case 2: return k_hex_zeta[a] * k_hex_xi[a];
        default: return k_hex_xi[a] * k_hex_eta[a] * k_hex_zeta[a];
    }
}

template <class T>
inline void hex_cross(const T a[3], const T b[3], T c[3]) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

template <class T>
inline T hex_dot(const T a[3], const T b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Polynomial coefficients c[k][i] of the trilinear map (k = 0..7, i = x y z): the 8-point
// Walsh-Hadamard transform of the corner values, in three butterfly stages (zeta, eta, xi pairs;
// 24 additions per component instead of 56).
template <class T>
inline void hex_coefficients(const T p[8][3], T c[8][3]) {
    for (int i = 0; i < 3; ++i) {
        T s[4], d[4];  // zeta stage: bottom + top, top - bottom (nodes a, a + 4)
        for (int a = 0; a < 4; ++a) {
            s[a] = p[a][i] + p[a + 4][i];
            d[a] = p[a + 4][i] - p[a][i];
        }
        // eta stage: nodes 0, 1 have eta = -1, their partners 3, 2 (same xi) eta = +1.
        const T ss0 = s[0] + s[3], ss1 = s[1] + s[2], se0 = s[3] - s[0], se1 = s[2] - s[1];
        const T ds0 = d[0] + d[3], ds1 = d[1] + d[2], de0 = d[3] - d[0], de1 = d[2] - d[1];
        // xi stage: index 0 has xi = -1, index 1 xi = +1.
        c[0][i] = 0.125 * (ss0 + ss1);
        c[1][i] = 0.125 * (ss1 - ss0);
        c[2][i] = 0.125 * (se0 + se1);
        c[3][i] = 0.125 * (ds0 + ds1);
        c[4][i] = 0.125 * (se1 - se0);
        c[5][i] = 0.125 * (de0 + de1);
        c[6][i] = 0.125 * (ds1 - ds0);
        c[7][i] = 0.125 * (de1 - de0);
    }
}

// The inverse map: f_a += 1/8 sum_k s_ka w_k for the 8 polynomial-basis vectors w (k = 0..7), i.e.
// the corner values of a field given in the basis (1, xi, eta, zeta, xi eta, eta zeta, zeta xi,
// xi eta zeta) up to the factor 1/8. f is (8 x 3), row a = node a. Add = false writes f instead
// of adding to it (the same numbers as adding into zeroed corners: 0 + x = x exactly).
template <bool Add = true, class T>
inline void hex_synthesis(const T w[8][3], T* f) {
    for (int i = 0; i < 3; ++i) {
        // In-plane part A = w0 + xi w1 + eta w2 + xi eta w4 and the zeta part
        // Z = w3 + xi w6 + eta w5 + xi eta w7 at the face nodes 0 (-,-) 1 (+,-) 2 (+,+) 3 (-,+).
        const T pm = w[0][i] - w[2][i], qm = w[1][i] - w[4][i];
        const T pp = w[0][i] + w[2][i], qp = w[1][i] + w[4][i];
        const T zpm = w[3][i] - w[5][i], zqm = w[6][i] - w[7][i];
        const T zpp = w[3][i] + w[5][i], zqp = w[6][i] + w[7][i];
        const T A[4] = {pm - qm, pm + qm, pp + qp, pp - qp};
        const T Z[4] = {zpm - zqm, zpm + zqm, zpp + zqp, zpp - zqp};
        for (int a = 0; a < 4; ++a) {
            if constexpr (Add) {
                f[3 * a + i] = f[3 * a + i] + 0.125 * (A[a] - Z[a]);
                f[3 * (a + 4) + i] = f[3 * (a + 4) + i] + 0.125 * (A[a] + Z[a]);
            } else {
                f[3 * a + i] = 0.125 * (A[a] - Z[a]);
                f[3 * (a + 4) + i] = 0.125 * (A[a] + Z[a]);
            }
        }
    }
}

inline void hex_add_synthesis(const real_t w[8][3], real_t* f) { hex_synthesis<true>(w, f); }

// Exact volume and its derivatives G[k - 1] = dV/dc_k (k = 1..6; V depends on neither c0 nor c7).
template <class T>
inline T hex_volume_derivatives(const T c[8][3], T G[6][3]) {
    T c23[3], c31[3], c12[3], c46[3], c45[3], c56[3], c61[3], c52[3], c24[3], c63[3], c14[3], c35[3];
    hex_cross(c[2], c[3], c23);
    hex_cross(c[3], c[1], c31);
    hex_cross(c[1], c[2], c12);
    hex_cross(c[4], c[6], c46);
    hex_cross(c[4], c[5], c45);
    hex_cross(c[5], c[6], c56);
    hex_cross(c[6], c[1], c61);
    hex_cross(c[5], c[2], c52);
    hex_cross(c[2], c[4], c24);
    hex_cross(c[6], c[3], c63);
    hex_cross(c[1], c[4], c14);
    hex_cross(c[3], c[5], c35);
    constexpr real_t t = 8.0 / 3.0;
    for (int i = 0; i < 3; ++i) {
        G[0][i] = 8.0 * c23[i] + t * c46[i];
        G[1][i] = 8.0 * c31[i] - t * c45[i];
        G[2][i] = 8.0 * c12[i] - t * c56[i];
        G[3][i] = t * (c61[i] - c52[i]);
        G[4][i] = -t * (c24[i] + c63[i]);
        G[5][i] = t * (c14[i] - c35[i]);
    }
    return 8.0 * hex_dot(c[1], c23) + t * (hex_dot(c[1], c46) - hex_dot(c[2], c45) - hex_dot(c[3], c56));
}

// Exact volume and uniform gradient B[a][i] = dV/dx_ai (Flanagan-Belytschko), from the coefficients:
// B_a = 1/8 sum_k s_ka dV/dc_k.
inline real_t hex_uniform_gradient(const real_t c[8][3], real_t B[8][3]) {
    real_t w[8][3];
    const real_t v = hex_volume_derivatives(c, w + 1);
    for (int i = 0; i < 3; ++i) w[0][i] = w[7][i] = 0;
    for (int a = 0; a < 8; ++a) B[a][0] = B[a][1] = B[a][2] = 0;
    hex_add_synthesis(w, &B[0][0]);
    return v;
}

// One-point (centroid) volume 8 det J(0) and B1[a] = cof J(0) (xi_a, eta_a, zeta_a) = V_1 b_a(0).
inline real_t hex_centroid_gradient(const real_t c[8][3], real_t B[8][3]) {
    real_t c23[3], c31[3], c12[3];
    hex_cross(c[2], c[3], c23);
    hex_cross(c[3], c[1], c31);
    hex_cross(c[1], c[2], c12);
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i) B[a][i] = k_hex_xi[a] * c23[i] + k_hex_eta[a] * c31[i] + k_hex_zeta[a] * c12[i];
    return 8 * hex_dot(c[1], c23);
}

// Volume and B (= V b) of the integration rule chosen: exact (FB) or one-point.
inline real_t hex_gradient(const real_t c[8][3], bool exact, real_t B[8][3]) {
    return exact ? hex_uniform_gradient(c, B) : hex_centroid_gradient(c, B);
}

// Flanagan-Belytschko stabilisation vectors gamma[alpha][a] = Gamma_alpha,a - (Gamma_alpha . x_i) b_ai
// with b = B / V; orthogonal to every linear field: sum_a gamma_alpha,a x_aj = 0. Gamma . x_i = 8 c_{4+alpha}.
inline void hex_hourglass_vectors(const real_t c[8][3], const real_t B[8][3], real_t volume, real_t gamma[4][8]) {
    const real_t inv_v = 1.0 / volume;
    for (int al = 0; al < 4; ++al) {
        const real_t* h = c[4 + al];
        for (int a = 0; a < 8; ++a)
            gamma[al][a] = hex_gamma_base(al, a) - 8 * inv_v * (h[0] * B[a][0] + h[1] * B[a][1] + h[2] * B[a][2]);
    }
}

// Largest face area (faces as planar quads: half the cross product of the diagonals) and the
// LS-DYNA characteristic length V / A_max. Collapsed faces of degenerate elements have area 0.
template <class T>
inline T hex_max_face_area(const T p[8][3]) {
    static constexpr int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    T n2max = T{};  // one square root for the largest (sqrt is monotonic: same result)
    for (const auto& f : faces) {
        T d1[3], d2[3], n[3];
        for (int i = 0; i < 3; ++i) {
            d1[i] = p[f[2]][i] - p[f[0]][i];
            d2[i] = p[f[3]][i] - p[f[1]][i];
        }
        hex_cross(d1, d2, n);
        n2max = lanes::max(n2max, hex_dot(n, n));
    }
    return 0.5 * lanes::sqrt(n2max);
}

// Shape-function derivatives dN_a/dxi_j at a parent point and the Jacobian dx/dxi (J[i][j] = dx_i/dxi_j).
inline void hex_parent_derivatives(real_t xi, real_t eta, real_t zeta, real_t dn[8][3]) {
    for (int a = 0; a < 8; ++a) {
        const real_t fx = 1 + k_hex_xi[a] * xi, fy = 1 + k_hex_eta[a] * eta, fz = 1 + k_hex_zeta[a] * zeta;
        dn[a][0] = 0.125 * k_hex_xi[a] * fy * fz;
        dn[a][1] = 0.125 * k_hex_eta[a] * fx * fz;
        dn[a][2] = 0.125 * k_hex_zeta[a] * fx * fy;
    }
}

// Spatial gradients g[a][i] = dN_a/dx_i at a parent point from precomputed parent derivatives;
// returns det J (<= 0: inverted at that point, g set to 0).
inline real_t hex_point_gradients(const real_t p[8][3], const real_t dn[8][3], real_t g[8][3]) {
    real_t J[3][3] = {};
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) J[i][j] += p[a][i] * dn[a][j];
    const real_t cof[3][3] = {{J[1][1] * J[2][2] - J[1][2] * J[2][1], J[1][2] * J[2][0] - J[1][0] * J[2][2],
                               J[1][0] * J[2][1] - J[1][1] * J[2][0]},
                              {J[0][2] * J[2][1] - J[0][1] * J[2][2], J[0][0] * J[2][2] - J[0][2] * J[2][0],
                               J[0][1] * J[2][0] - J[0][0] * J[2][1]},
                              {J[0][1] * J[1][2] - J[0][2] * J[1][1], J[0][2] * J[1][0] - J[0][0] * J[1][2],
                               J[0][0] * J[1][1] - J[0][1] * J[1][0]}};
    const real_t det = J[0][0] * cof[0][0] + J[0][1] * cof[0][1] + J[0][2] * cof[0][2];
    if (!(det > 0)) {
        for (int a = 0; a < 8; ++a) g[a][0] = g[a][1] = g[a][2] = 0;
        return det;
    }
    // dN/dx = J^-T dN/dxi, J^-1 = cof^T / det  =>  (J^-T)_ij = cof_ij / det.
    const real_t inv = 1.0 / det;
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            g[a][i] = inv * (cof[i][0] * dn[a][0] + cof[i][1] * dn[a][1] + cof[i][2] * dn[a][2]);
    return det;
}

// The 2 x 2 x 2 Gauss points +-1/sqrt(3), ordered like the nodes (weight 1 each).
inline real_t hex_gauss_coordinate(int q, int axis) {
    const real_t g = 0.57735026918962576451;  // 1/sqrt(3)
    const real_t* s = axis == 0 ? k_hex_xi : axis == 1 ? k_hex_eta : k_hex_zeta;
    return g * s[q];
}

// ---- helpers shared by the solid kernels of this family ----

// Gathers corner positions x(n+1), velocities v(n+1/2) and mid-step positions x(n+1/2) of element e.
inline void hex_gather(const index_t* conn, const real_t* x, const real_t* v, real_t dt, real_t p[8][3],
                       real_t vel[8][3], real_t pm[8][3]) {
    for (int a = 0; a < 8; ++a) {
        const real_t* xa = x + 3 * static_cast<std::size_t>(conn[a]);
        const real_t* va = v + 3 * static_cast<std::size_t>(conn[a]);
        for (int j = 0; j < 3; ++j) {
            p[a][j] = xa[j];
            vel[a][j] = va[j];
            pm[a][j] = xa[j] - 0.5 * dt * va[j];
        }
    }
}

// Bulk-viscosity pressure and stable step of a solid: q = rho l (Q1 l e^2 - Q2 c e) for e = tr D < 0
// (l = V^(1/3)), dt = L / (Q + sqrt(Q^2 + c^2)), Q = Q2 c + Q1 L |e| (0 in expansion).
struct BulkViscosity {
    real_t q = 0;
    real_t dt = 0;
};
// With a linear viscous damping of coefficient mu (solid_viscous_stress), Q += mu c: the step of the
// linear bulk-viscosity term, which has the same form.
inline BulkViscosity solid_bulk_viscosity(real_t rho, real_t c, real_t volume, real_t length, real_t tr_rate,
                                          real_t q1, real_t q2, real_t mu = 0) {
    BulkViscosity b;
    real_t qdt = mu > 0 ? mu * c : 0.0;
    if (tr_rate < 0) {
        const real_t l = material::cbrt_positive(volume);
        b.q = rho * l * (q1 * l * tr_rate * tr_rate - q2 * c * tr_rate);
        qdt += q2 * c + q1 * length * (-tr_rate);
    }
    b.dt = length / (qdt + std::sqrt(qdt * qdt + c * c));
    return b;
}

// Linear viscous damping stress sv = mu rho c L D (*MAT_181 MU, docs/materials/rubber.md) from the
// mid-step strain increment de = dt D (Voigt, tensor shears); returns its dissipation per unit
// current volume over the step, sv : de = mu rho c L |D|^2 dt >= 0 (0 at set-up, dt = 0).
inline real_t solid_viscous_stress(real_t mu, real_t rho, real_t c, real_t length, real_t dt, const real_t de[6],
                                   real_t sv[6]) {
    const real_t eta = dt > 0 ? mu * rho * c * length / dt : 0.0;
    for (int k = 0; k < 6; ++k) sv[k] = eta * de[k];
    return sv[0] * de[0] + sv[1] * de[1] + sv[2] * de[2] + 2 * (sv[3] * de[3] + sv[4] * de[4] + sv[5] * de[5]);
}

// Hughes-Winget rotation R = (I - dW/2)^-1 (I + dW/2) for the spin increment with axial vector
// w = (dW32, dW13, dW21) (the same operator tet4_geometry.hpp applies to stresses).
inline void hughes_winget_matrix(const real_t w[3], real_t R[3][3]) {
    const real_t a0 = 0.5 * w[0], a1 = 0.5 * w[1], a2 = 0.5 * w[2];
    const real_t k = 2.0 / (1.0 + a0 * a0 + a1 * a1 + a2 * a2);
    const real_t A[3][3] = {{0, -a2, a1}, {a2, 0, -a0}, {-a1, a0, 0}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            real_t aa = 0;
            for (int m = 0; m < 3; ++m) aa += A[i][m] * A[m][j];
            R[i][j] = (i == j ? 1.0 : 0.0) + k * (A[i][j] + aa);
        }
}

// Voigt (xx yy zz xy yz zx) work density 1/2 (s_old + s_new) : de with tensor shear increments.
template <class T>
inline T trapezoid_work(const T s_old[6], const T s[6], const T de[6]) {
    return 0.5 * ((s_old[0] + s[0]) * de[0] + (s_old[1] + s[1]) * de[1] + (s_old[2] + s[2]) * de[2]) +
           (s_old[3] + s[3]) * de[3] + (s_old[4] + s[4]) * de[4] + (s_old[5] + s[5]) * de[5];
}

// Strain increment de = dt sym(L) (Voigt, tensor shears) and spin axial vector w = dt axial(skew L).
template <class T>
inline void rate_increments(const T L[3][3], real_t dt, T de[6], T w[3]) {
    de[0] = dt * L[0][0];
    de[1] = dt * L[1][1];
    de[2] = dt * L[2][2];
    de[3] = 0.5 * dt * (L[0][1] + L[1][0]);
    de[4] = 0.5 * dt * (L[1][2] + L[2][1]);
    de[5] = 0.5 * dt * (L[2][0] + L[0][2]);
    w[0] = 0.5 * dt * (L[2][1] - L[1][2]);
    w[1] = 0.5 * dt * (L[0][2] - L[2][0]);
    w[2] = 0.5 * dt * (L[1][0] - L[0][1]);
}

// f_a = S B_a for a symmetric stress S (Voigt) and vectors B_a (a = 0..7), written to f (8 x 3).
inline void add_stress_forces(const real_t s[6], const real_t B[8][3], real_t* f) {
    for (int a = 0; a < 8; ++a) {
        f[3 * a + 0] += s[0] * B[a][0] + s[3] * B[a][1] + s[5] * B[a][2];
        f[3 * a + 1] += s[3] * B[a][0] + s[1] * B[a][1] + s[4] * B[a][2];
        f[3 * a + 2] += s[5] * B[a][0] + s[4] * B[a][1] + s[2] * B[a][2];
    }
}

}  // namespace myodyn::element
