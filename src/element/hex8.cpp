// ELFORM 1 (one-point Flanagan-Belytschko hexahedron with hourglass control) and the set-up
// functions of the hex8 family. Equations: hex8.hpp and docs/elements.md.
#include "element/hex8.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "element/hexa_geometry.hpp"
#include "element/tet4_geometry.hpp"
#include "material/hyperelastic_rubber.hpp"
#include "material/mooney_rivlin.hpp"
#include "material/ogden.hpp"
#include "material/ogden_lanes.hpp"
#include "material/simplified_rubber.hpp"

namespace myodyn::element {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

void gather_reference(const real_t* x0, const index_t* conn, real_t X[8][3]) {
    for (int a = 0; a < 8; ++a)
        for (int j = 0; j < 3; ++j) X[a][j] = x0[3 * us(conn[a]) + us(j)];
}

// Reference terms of the total-Lagrangian ELFORM 1 kernel (k_hex_cache reals): the volume
// derivatives G0[k] = dV0/dc0_(k+1) (6 x 3; B0_a = 1/8 sum_k s_ka G0_k) and the hourglass
// coefficients h_alpha = c0_(4+alpha) (4 x 3; gamma0_alpha,a = Gamma_alpha,a - 8 h_alpha . B0_a / V0).
void hex_reference_terms(const real_t X[8][3], real_t* out) {
    real_t c0[8][3], G0[6][3];
    hex_coefficients(X, c0);
    hex_volume_derivatives(c0, G0);
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 3; ++j) out[3 * k + j] = G0[k][j];
    for (int al = 0; al < 4; ++al)
        for (int j = 0; j < 3; ++j) out[18 + 3 * al + j] = c0[4 + al][j];
}

void zero_corners(real_t* f) {
    for (int k = 0; k < 24; ++k) f[k] = 0;
}

// Records the first failure of the range and neutralises the element for this cycle.
template <class R>
void fail_element(R& r, Failure why, index_t e, real_t value, real_t* f, real_t* elem_dt) {
    if (r.diag.failure == Failure::none) r.diag = Diagnostics{why, k_no_index, e, value};
    elem_dt[us(e)] = std::numeric_limits<real_t>::infinity();
    zero_corners(f);
}

// Hourglass generalised rates qdot[alpha][i] = sum_a v_ai g[alpha][a].
void hourglass_rates(const real_t vel[8][3], const real_t g[4][8], real_t qdot[4][3]) {
    for (int al = 0; al < 4; ++al)
        for (int i = 0; i < 3; ++i) {
            real_t s = 0;
            for (int a = 0; a < 8; ++a) s += vel[a][i] * g[al][a];
            qdot[al][i] = s;
        }
}

// f_a += sum_alpha Q[alpha] g[alpha][a].
void add_hourglass_forces(const real_t Q[4][3], const real_t g[4][8], real_t* f) {
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            f[3 * a + i] += Q[0][i] * g[0][a] + Q[1][i] * g[1][a] + Q[2][i] * g[2][a] + Q[3][i] * g[3][a];
}

// The base vectors Gamma (IHQ 1) or the orthogonal FB vectors gamma (IHQ >= 2) of a configuration.
void hourglass_shape(const HourglassControl& hg, const real_t c[8][3], const real_t B[8][3], real_t volume,
                     real_t g[4][8]) {
    if (hg.orthogonal()) {
        hex_hourglass_vectors(c, B, volume, g);
        return;
    }
    for (int al = 0; al < 4; ++al)
        for (int a = 0; a < 8; ++a) g[al][a] = hex_gamma_base(al, a);
}

// Viscous hourglass: Q = a_h qdot, a_h = QM rho c V^(2/3) / 4; returns the work a_h |qdot|^2 dt.
real_t add_viscous_hourglass(const HourglassControl& hg, real_t rho, real_t c, real_t volume, real_t dt,
                             const real_t vel[8][3], const real_t g[4][8], real_t* f) {
    real_t qdot[4][3];
    hourglass_rates(vel, g, qdot);
    const real_t ah = 0.25 * hg.qm * rho * c * std::cbrt(volume * volume);
    real_t Q[4][3], q2 = 0;
    for (int al = 0; al < 4; ++al)
        for (int i = 0; i < 3; ++i) {
            Q[al][i] = ah * qdot[al][i];
            q2 += qdot[al][i] * qdot[al][i];
        }
    add_hourglass_forces(Q, g, f);
    return ah * q2 * dt;
}

// Stiffness coefficient k = (7/216) QM G V sum_a |b_a|^2 from B = V b.
real_t hourglass_stiffness(const HourglassControl& hg, real_t shear, real_t volume, const real_t B[8][3]) {
    real_t bb = 0;
    for (int a = 0; a < 8; ++a) bb += B[a][0] * B[a][0] + B[a][1] * B[a][1] + B[a][2] * B[a][2];
    return (7.0 / 216.0) * hg.qm * shear * bb / volume;
}

// y = A x for a 3 x 3 A.
inline void mat_vec(const real_t A[3][3], const real_t x[3], real_t y[3]) {
    for (int i = 0; i < 3; ++i) y[i] = A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2];
}

}  // namespace

real_t hex8_characteristic_length(const real_t p[8][3]) {
    real_t c[8][3], B[8][3];
    hex_coefficients(p, c);
    const real_t v = hex_uniform_gradient(c, B);
    return v / hex_max_face_area(p);
}

void hex8_shape(const real_t X[8][3], real_t& volume, real_t& det_min) {
    real_t c[8][3], B[8][3], dn[8][3], g[8][3];
    hex_coefficients(X, c);
    volume = hex_uniform_gradient(c, B);
    det_min = std::numeric_limits<real_t>::infinity();
    for (int q = 0; q < 8; ++q) {
        hex_parent_derivatives(hex_gauss_coordinate(q, 0), hex_gauss_coordinate(q, 1), hex_gauss_coordinate(q, 2), dn);
        det_min = std::min(det_min, hex_point_gradients(X, dn, g));
    }
}

std::vector<real_t> hex8_reference_volumes(const Model& model, const ElementBlock& block) {
    std::vector<real_t> vol(us(block.n_elements));
    real_t dn[8][8][3];
    for (int q = 0; q < 8; ++q)
        hex_parent_derivatives(hex_gauss_coordinate(q, 0), hex_gauss_coordinate(q, 1), hex_gauss_coordinate(q, 2), dn[q]);
    for (index_t e = 0; e < block.n_elements; ++e) {
        real_t X[8][3], c[8][3], B[8][3], g[8][3];
        gather_reference(model.x0.data(), &block.nodes[8 * us(e)], X);
        hex_coefficients(X, c);
        const real_t v = hex_uniform_gradient(c, B);
        real_t det_min = std::numeric_limits<real_t>::infinity();
        for (int q = 0; q < 8; ++q) det_min = std::min(det_min, hex_point_gradients(X, dn[q], g));
        if (!(v > 0) || !(det_min > 0)) {
            const Part& part = model.parts[us(block.part)];
            throw InputError(part.loc, "ELEMENT_SOLID", "N1",
                             fmt::format("hexahedron {} of part {} is inverted or too distorted (volume {:.6g}, "
                                         "smallest Gauss-point Jacobian {:.6g}): N1 N2 N3 N4 must run "
                                         "counter-clockwise seen from N5 N6 N7 N8 (wedges: N1 N2 N3 N4 N5 N5 N6 N6)",
                                         block.element_ids[us(e)], part.id, v, det_min));
        }
        vol[us(e)] = v;
    }
    return vol;
}

std::vector<real_t> hex8_reference_cache(const Model& model, const ElementBlock& block) {
    std::vector<real_t> out(k_hex_cache * us(block.n_elements));
    for (index_t e = 0; e < block.n_elements; ++e) {
        real_t X[8][3];
        gather_reference(model.x0.data(), &block.nodes[8 * us(e)], X);
        hex_reference_terms(X, out.data() + k_hex_cache * us(e));
    }
    return out;
}

void hex8_add_lumped_mass(const ElementBlock& block, std::span<const real_t> ref_volume, real_t density,
                          std::span<real_t> node_mass) {
    for (index_t e = 0; e < block.n_elements; ++e) {
        const real_t m8 = 0.125 * density * ref_volume[us(e)];
        for (int a = 0; a < 8; ++a) node_mass[us(block.nodes[8 * us(e) + us(a)])] += m8;
    }
}

HexRangeResult hex8_elastic_forces(const ElementBlock& block, const material::ElasticSolid& mat,
                                   const HourglassControl& hg, BlockState& bs, const HexArrays& arrays,
                                   const StepInput& in, index_t e0, index_t e1, real_t* corner_force,
                                   real_t* elem_dt) {
    HexRangeResult r;
    const real_t dt = in.dt;
    real_t* hg_energy = arrays.hourglass_energy;
    for (index_t e = e0; e < e1; ++e) {
        const std::size_t ue = us(e);
        real_t* f = corner_force + 24 * ue;
        real_t p[8][3], vel[8][3], pm[8][3];
        hex_gather(&block.nodes[8 * ue], in.x, in.v, dt, p, vel, pm);

        // L = sum_a v_a (x) b_a on the mid-step geometry (exact for rigid rotation increments).
        real_t c[8][3], B[8][3];
        hex_coefficients(pm, c);
        const real_t vol_mid = hex_uniform_gradient(c, B);
        real_t L[3][3] = {};
        for (int a = 0; a < 8; ++a)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) L[i][j] += vel[a][i] * B[a][j];
        const real_t inv_mid = vol_mid > 0 ? 1.0 / vol_mid : 0.0;
        for (auto& row : L)
            for (real_t& x : row) x *= inv_mid;
        real_t de[6], w[3];
        rate_increments(L, dt, de, w);

        real_t* s = &bs.stress[6 * ue];
        const real_t s_old[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
        rotate_hughes_winget(w, s);
        mat.add_increment(de, s);

        // End-of-step geometry.
        hex_coefficients(p, c);
        const real_t vol = hex_uniform_gradient(c, B);
        if (!(vol > 0) || !std::isfinite(vol)) {
            fail_element(r, std::isfinite(vol) ? Failure::negative_volume : Failure::not_finite, e, vol, f, elem_dt);
            continue;
        }
        const real_t rho = mat.density * bs.reference[ue] / vol;
        const real_t cs = mat.sound_speed(rho);
        const real_t len = vol / hex_max_face_area(p);
        const real_t tr_rate = dt > 0 ? (de[0] + de[1] + de[2]) / dt : 0.0;
        const BulkViscosity bv = solid_bulk_viscosity(rho, cs, vol, len, tr_rate, in.bulk_q1, in.bulk_q2);
        elem_dt[ue] = bv.dt;

        r.internal_work += vol_mid * trapezoid_work(s_old, s, de);
        r.damping_work += -0.5 * (bs.bulk_q[ue] + bv.q) * (de[0] + de[1] + de[2]) * vol_mid;
        bs.bulk_q[ue] = bv.q;

        zero_corners(f);
        const real_t sq[6] = {s[0] - bv.q, s[1] - bv.q, s[2] - bv.q, s[3], s[4], s[5]};
        add_stress_forces(sq, B, f);

        real_t g[4][8];
        hourglass_shape(hg, c, B, vol, g);
        // The element's hourglass work: the same terms r.hourglass_work adds, in the same order
        // (r.hourglass_work keeps its own running sum, so glstat's bits do not depend on it).
        real_t e_hg = 0;
        if (hg.stiffness()) {
            // Q(n+1) = R Q(n) + k dq, dq = dt qdot; work = 1/2 (Q(n) + Q(n+1)) . dq.
            real_t R[3][3], qdot[4][3], Q[4][3];
            hughes_winget_matrix(w, R);
            hourglass_rates(vel, g, qdot);
            const real_t k = hourglass_stiffness(hg, mat.mu, vol, B);
            real_t* qh = arrays.hourglass_force + 12 * ue;
            for (int al = 0; al < 4; ++al) {
                real_t qr[3];
                for (int i = 0; i < 3; ++i)
                    qr[i] = R[i][0] * qh[3 * al] + R[i][1] * qh[3 * al + 1] + R[i][2] * qh[3 * al + 2];
                for (int i = 0; i < 3; ++i) {
                    const real_t dq = dt * qdot[al][i];
                    Q[al][i] = qr[i] + k * dq;
                    const real_t work = 0.5 * (qr[i] + Q[al][i]) * dq;
                    r.hourglass_work += work;
                    e_hg += work;
                    qh[3 * al + i] = Q[al][i];
                }
            }
            add_hourglass_forces(Q, g, f);
        } else {
            e_hg = add_viscous_hourglass(hg, rho, cs, vol, dt, vel, g, f);
            r.hourglass_work += e_hg;
        }
        if (hg_energy != nullptr) hg_energy[ue] += e_hg;
        if (!std::isfinite(s[0] + s[1] + s[2] + s[3] + s[4] + s[5]) && r.diag.failure == Failure::none)
            r.diag = Diagnostics{Failure::not_finite, k_no_index, e, 0};
        r.dt_min = std::min(r.dt_min, elem_dt[ue]);
    }
    return r;
}

// Total-Lagrangian ELFORM 1, written in the polynomial basis of the trilinear map (hexa_geometry.hpp):
// with the coefficients c_k of x(n+1), cv_k of v(n+1/2) and the reference terms G0_k, h_alpha
// (hex_reference_terms), every sum over the 8 corners becomes a sum over the 6 (or 8) basis vectors:
//   F = sum_a x_a (x) b0_a = sum_k c_k (x) G0_k / V0                      (k = 1..6)
//   V(n+1/2) L(n+1/2) = sum_a v_a (x) Bm_a = sum_k cv_k (x) Gm_k           (Gm at c - dt/2 cv)
//   q_alpha = sum_a x_a gamma0_alpha,a = 8 (c_(4+alpha) - F h_alpha)      (qdot alike with cv, Fdot)
//   f_a = T B0_a - q B_a + sum_alpha Q_alpha gamma0_alpha,a = 1/8 sum_k s_ka W_k with
//   W_k = (T - 8/V0 sum_alpha Q_alpha (x) h_alpha) G0_k - q G_k (k = 1..6), W_(4+alpha) += 8 Q_alpha,
// T = sigma cof(F) (so that T B0_a = V0 P b0_a); the viscous forms (IHQ 1-3) use the current
// configuration the same way. Mathematically the formulation of hex8.hpp; the corner sums are
// only reassociated (round-off).
namespace {

// ---- Total-Lagrangian hex8 ELFORM 1 with a hyperelastic law ----
// The element body is written once for T = real_t and T = lanes::d2 (two elements in the two lanes
// of a register, material/lanes.hpp): Ogden without Prony terms runs two elements at a time, every
// element with the same bits whichever partner it had; other laws (and elements off the Ogden
// regular path: close stretches, inverted, non-finite) run one at a time through the same body.

template <class T>
inline void lane_mat_vec(const T A[3][3], const T x[3], T y[3]) {
    for (int i = 0; i < 3; ++i) y[i] = A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2];
}

// F = sum_k c_k (x) G0_k / V0 from the current coefficients c and the reference G0.
template <class T>
inline void hex_deformation_gradient(const T (*c)[3], const T (*G0)[3], T inv_vol0, T F[9]) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            T a = T{};
            for (int k = 0; k < 6; ++k) a = a + c[k + 1][i] * G0[k][j];
            F[3 * i + j] = a * inv_vol0;
        }
}

inline real_t cbrt_library(real_t x) { return std::cbrt(x); }
inline lanes::d2 cbrt_library(lanes::d2 x) { return lanes::d2{std::cbrt(x[0]), std::cbrt(x[1])}; }
inline bool any_lane(bool m) { return m; }
inline bool any_lane(lanes::m2 m) { return (m[0] | m[1]) != 0; }

template <class T>
struct HexLanes;
template <>
struct HexLanes<real_t> {
    static constexpr int width = 1;
};
template <>
struct HexLanes<lanes::d2> {
    static constexpr int width = 2;
};
inline real_t lane_at(const real_t* const* p, std::size_t k, real_t) { return p[0][k]; }
inline lanes::d2 lane_at(const real_t* const* p, std::size_t k, lanes::d2) { return lanes::d2{p[0][k], p[1][k]}; }

struct HexContext {
    const index_t* nodes;
    const real_t *x, *v, *x0, *cache, *reference, *stress, *bulk_q;
    const HourglassControl* hg;
    real_t dt, density, shear, q1, q2, mu_v;
    bool stiffness, orthogonal, diagonal_qc;
};

template <class T>
struct HexLaneOut {
    T s[6], q, f[24], dt, work, damping, hourglass;
    Failure why = Failure::none;  // one lane (T = real_t): why the mask is false
    real_t value = 0;
    bool law_failed = false;      // the law's stress was not finite (it is in s)
};

// One element (T = real_t) or two (T = d2) from e: material(F, s, wave_modulus) -> mask gives the
// stress. T = d2 needs the reference cache and a law without viscous damping (MU: the caller
// checks). On a failure of one element, out.why and out.value say why (and out.s holds the law's
// stress when the law failed).
template <class T, class Material>
lanes::mask_t<T> hex_hyper_body(const HexContext& cx, index_t e, lanes::mask_t<T> material_ok, Material&& material,
                                HexLaneOut<T>& out) {
    constexpr int w = HexLanes<T>::width;
    const real_t dt = cx.dt, half_dt = 0.5 * dt;
    const T zero{};
    const real_t *xp[8][w], *vp[8][w], *refp[w], *volp[w], *sp[w], *qp[w];
    for (int l = 0; l < w; ++l) {
        const std::size_t ue = us(e + l);
        const index_t* conn = cx.nodes + 8 * ue;
        for (int a = 0; a < 8; ++a) {
            xp[a][l] = cx.x + 3 * us(conn[a]);
            vp[a][l] = cx.v + 3 * us(conn[a]);
        }
        refp[l] = cx.cache != nullptr ? cx.cache + k_hex_cache * ue : nullptr;
        volp[l] = cx.reference + ue;
        sp[l] = cx.stress + 6 * ue;
        qp[l] = cx.bulk_q + ue;
    }
    T p[8][3], vel[8][3];
    for (int a = 0; a < 8; ++a)
        for (int j = 0; j < 3; ++j) {
            p[a][j] = lane_at(xp[a], us(j), zero);
            vel[a][j] = lane_at(vp[a], us(j), zero);
        }
    // Reference terms: from the set-up cache or computed here (the same function either way).
    T G0[6][3], h0[4][3], vol0;
    if constexpr (w == 1) {
        real_t ref_local[k_hex_cache];
        const real_t* ref = refp[0];
        if (ref != nullptr) {
            vol0 = *volp[0];
        } else {
            real_t X[8][3], c0[8][3], B0[8][3];
            gather_reference(cx.x0, cx.nodes + 8 * us(e), X);
            hex_reference_terms(X, ref_local);
            hex_coefficients(X, c0);
            vol0 = hex_uniform_gradient(c0, B0);
            ref = ref_local;
        }
        for (int k = 0; k < 6; ++k)
            for (int j = 0; j < 3; ++j) G0[k][j] = ref[3 * k + j];
        for (int al = 0; al < 4; ++al)
            for (int j = 0; j < 3; ++j) h0[al][j] = ref[18 + 3 * al + j];
    } else {
        for (int k = 0; k < 6; ++k)
            for (int j = 0; j < 3; ++j) G0[k][j] = lane_at(refp, us(3 * k + j), zero);
        for (int al = 0; al < 4; ++al)
            for (int j = 0; j < 3; ++j) h0[al][j] = lane_at(refp, us(18 + 3 * al + j), zero);
        vol0 = lane_at(volp, 0, zero);
    }
    const T inv_vol0 = 1.0 / vol0;

    T c[8][3], cv[8][3];
    hex_coefficients(p, c);
    hex_coefficients(vel, cv);
    // F = sum_k c_k (x) G0_k / V0 and Fdot = sum_k cv_k (x) G0_k / V0 (the volume averages).
    T F[9], Fd[9];
    hex_deformation_gradient(c, G0, inv_vol0, F);
    hex_deformation_gradient(cv, G0, inv_vol0, Fd);

    T G[6][3];
    const T vol = hex_volume_derivatives(c, G);
    auto ok = lanes::both(material_ok, lanes::both(vol > 0.0, vol < std::numeric_limits<real_t>::infinity()));
    if constexpr (w == 1) {
        if (!ok) {
            out.why = std::isfinite(vol) ? Failure::negative_volume : Failure::not_finite;
            out.value = vol;
            return false;
        }
    } else if (!any_lane(ok)) {
        return ok;
    }
    T s_old[6], s[6] = {zero, zero, zero, zero, zero, zero}, wave_modulus = zero;
    for (int k = 0; k < 6; ++k) s_old[k] = lane_at(sp, us(k), zero);
    ok = lanes::both(ok, material(F, s, wave_modulus));
    for (int k = 0; k < 6; ++k) ok = lanes::both(ok, lanes::abs(s[k]) < std::numeric_limits<real_t>::infinity());
    if constexpr (w == 1) {
        if (!ok) {  // the law's stress is kept, as evaluated (it shows at the abort)
            for (int k = 0; k < 6; ++k) out.s[k] = s[k];
            out.law_failed = true;
            out.why = Failure::not_finite;
            out.value = vol;
            return false;
        }
    }

    // Rates on the mid-step geometry: M = V(n+1/2) L = sum_k cv_k (x) Gm_k; the work
    // V(n+1/2) sigma : dt sym(L) = sigma : dt sym(M) needs no division.
    T cm[8][3], Gm[6][3];
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 3; ++j) cm[k][j] = c[k][j] - half_dt * cv[k][j];
    const T vol_mid = hex_volume_derivatives(cm, Gm);
    T M[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            T a = T{};
            for (int k = 0; k < 6; ++k) a = a + cv[k + 1][i] * Gm[k][j];
            M[i][j] = a;
        }
    T dev[6], w_unused[3];  // dev = V(n+1/2) dt sym(L)
    rate_increments(M, dt, dev, w_unused);
    const T tr_m = M[0][0] + M[1][1] + M[2][2];

    // Wave speed, length, bulk viscosity and step (solid_bulk_viscosity, lane by lane).
    const T ref_vol = lane_at(volp, 0, zero);
    const T rho = cx.density * ref_vol / vol;
    const T cs = lanes::sqrt(lanes::max(wave_modulus, zero) / rho);
    const T len = vol / hex_max_face_area(p);
    T q = zero, qdt = cx.mu_v > 0 ? cx.mu_v * cs : zero;
    if (dt > 0) {
        const T tr_rate = tr_m / vol_mid;
        const auto compressing = tr_rate < 0.0;
        if (any_lane(compressing)) {
            const T l = material::cbrt_positive_lanes(lanes::select(compressing, vol, zero + 1.0));
            q = lanes::select(compressing, rho * l * (cx.q1 * l * tr_rate * tr_rate - cx.q2 * cs * tr_rate), zero);
            qdt = lanes::select(compressing, qdt + (cx.q2 * cs + cx.q1 * len * (-tr_rate)), qdt);
        }
    }
    out.dt = len / (qdt + lanes::sqrt(qdt * qdt + cs * cs));
    out.work = trapezoid_work(s_old, s, dev);
    // Viscous damping sv = MU rho c L D with D = dev / (dt V(n+1/2)); dissipation sv : dev.
    T sv[6] = {zero, zero, zero, zero, zero, zero};
    T damping = zero;
    if constexpr (w == 1)
        if (cx.mu_v > 0 && dt > 0) damping = solid_viscous_stress(cx.mu_v, rho, cs, len, dt * vol_mid, dev, sv);
    out.damping = damping + -0.5 * (lane_at(qp, 0, zero) + q) * dt * tr_m;
    out.q = q;
    for (int k = 0; k < 6; ++k) out.s[k] = s[k];

    // T = sigma cof(F): T B0_a = V0 P b0_a, the exact derivative of V0 W(F) (P = J sigma F^-T).
    const T cof[3][3] = {{F[4] * F[8] - F[5] * F[7], F[5] * F[6] - F[3] * F[8], F[3] * F[7] - F[4] * F[6]},
                         {F[2] * F[7] - F[1] * F[8], F[0] * F[8] - F[2] * F[6], F[1] * F[6] - F[0] * F[7]},
                         {F[1] * F[5] - F[2] * F[4], F[2] * F[3] - F[0] * F[5], F[0] * F[4] - F[1] * F[3]}};
    const T S[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
    T Tm[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Tm[i][j] = S[i][0] * cof[0][j] + S[i][1] * cof[1][j] + S[i][2] * cof[2][j];
    // -(Qc) multiplies the current G_k: bulk viscosity q I minus the viscous damping stress.
    T Qc[3][3] = {{q - sv[0], -sv[3], -sv[5]}, {-sv[3], q - sv[1], -sv[4]}, {-sv[5], -sv[4], q - sv[2]}};
    T W[8][3];
    for (auto& row : W) row[0] = row[1] = row[2] = zero;
    T e_hg = zero;  // the element's hourglass work

    const HourglassControl& hg = *cx.hg;
    if (cx.stiffness) {
        // Total form: Q = k q, q_alpha = sum_a x_a gamma0_alpha,a = 8 (c_(4+alpha) - F h_alpha);
        // energy 1/2 k |q|^2, its change over the step k (q - dq/2) . dq exactly.
        // k = (7/216) QM G V0 sum_a |b0_a|^2 with sum_a |B0_a|^2 = 1/8 sum_k |G0_k|^2.
        T gg = zero;
        for (int k = 0; k < 6; ++k) gg = gg + (G0[k][0] * G0[k][0] + G0[k][1] * G0[k][1] + G0[k][2] * G0[k][2]);
        const T kh = (7.0 / 216.0) * hg.qm * cx.shear * (0.125 * gg) / vol0;
        for (int al = 0; al < 4; ++al) {
            T fh[3], fdh[3];
            for (int i = 0; i < 3; ++i) {
                fh[i] = F[3 * i] * h0[al][0] + F[3 * i + 1] * h0[al][1] + F[3 * i + 2] * h0[al][2];
                fdh[i] = Fd[3 * i] * h0[al][0] + Fd[3 * i + 1] * h0[al][1] + Fd[3 * i + 2] * h0[al][2];
            }
            for (int i = 0; i < 3; ++i) {
                const T qa = 8.0 * (c[4 + al][i] - fh[i]);
                const T dq = dt * 8.0 * (cv[4 + al][i] - fdh[i]);
                e_hg = e_hg + kh * (qa - 0.5 * dq) * dq;
                const T Q = kh * qa;
                W[4 + al][i] = W[4 + al][i] + 8.0 * Q;
                for (int j = 0; j < 3; ++j) Tm[i][j] = Tm[i][j] - 8.0 * inv_vol0 * Q * h0[al][j];
            }
        }
    } else {
        // Viscous: Q = a_h qdot with qdot_alpha = sum_a v_a g_alpha,a on the current
        // configuration, g = Gamma (IHQ 1) or gamma = Gamma - 8 (c_(4+alpha) . B_a) / V (IHQ 2, 3):
        // qdot_alpha = 8 (cv_(4+alpha) - N c_(4+alpha) / V), N = sum_k cv_k (x) G_k = sum_a v_a (x) B_a.
        T N[3][3];
        for (auto& row : N) row[0] = row[1] = row[2] = zero;
        if (cx.orthogonal)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    for (int k = 0; k < 6; ++k) N[i][j] = N[i][j] + cv[k + 1][i] * G[k][j];
        const T inv_vol = 1.0 / vol;
        const T ah = 0.25 * hg.qm * rho * cs * cbrt_library(vol * vol);
        T q2 = zero;
        for (int al = 0; al < 4; ++al) {
            T nh[3] = {zero, zero, zero};
            if (cx.orthogonal) lane_mat_vec(N, c[4 + al], nh);
            for (int i = 0; i < 3; ++i) {
                const T qd = 8.0 * (cv[4 + al][i] - nh[i] * inv_vol);
                q2 = q2 + qd * qd;
                const T Q = ah * qd;
                W[4 + al][i] = W[4 + al][i] + 8.0 * Q;
                if (cx.orthogonal)
                    for (int j = 0; j < 3; ++j) Qc[i][j] = Qc[i][j] + 8.0 * inv_vol * Q * c[4 + al][j];
            }
        }
        e_hg = ah * q2 * dt;
    }
    out.hourglass = e_hg;
    if (cx.diagonal_qc) {
        const T qq = Qc[0][0];
        for (int k = 0; k < 6; ++k) {
            T a[3];
            lane_mat_vec(Tm, G0[k], a);
            for (int i = 0; i < 3; ++i) W[k + 1][i] = W[k + 1][i] + (a[i] - qq * G[k][i]);
        }
    } else {
        for (int k = 0; k < 6; ++k) {
            T a[3], b[3];
            lane_mat_vec(Tm, G0[k], a);
            lane_mat_vec(Qc, G[k], b);
            for (int i = 0; i < 3; ++i) W[k + 1][i] = W[k + 1][i] + (a[i] - b[i]);
        }
    }
    hex_synthesis<false>(W, out.f);
    return ok;
}

}  // namespace

template <class Law>
HexRangeResult hex8_hyperelastic_forces(const ElementBlock& block, const Law& law, const HourglassControl& hg,
                                        BlockState& bs, const HexArrays& arrays, const StepInput& in, index_t e0,
                                        index_t e1, real_t* corner_force, real_t* elem_dt) {
    HexRangeResult r;
    const std::size_t hs = static_cast<std::size_t>(law.history_size());
    const real_t* cache =
        bs.grad0.size() == k_hex_cache * us(block.n_elements) && block.n_elements > 0 ? bs.grad0.data() : nullptr;
    const real_t mu_v = material::viscous_damping_coefficient(law);  // *MAT_181 MU, else 0
    HexContext cx{block.nodes.data(), in.x, in.v, arrays.x0, cache, bs.reference.data(), bs.stress.data(),
                  bs.bulk_q.data(), &hg, in.dt, law.density, law.shear, in.bulk_q1, in.bulk_q2, mu_v,
                  hg.stiffness(), hg.orthogonal(),
                  // Without viscous damping and with the stiffness form (or IHQ 1) the stress multiplying
                  // G_k is q I: q G_k instead of a 3 x 3 product (the same numbers).
                  !(mu_v > 0) && (hg.stiffness() || !hg.orthogonal())};
    real_t* stress = bs.stress.data();
    real_t* bulk_q = bs.bulk_q.data();
    real_t* history = bs.history.data();
    real_t* hg_energy = arrays.hourglass_energy;
    // The results of one element that passed, in element order.
    auto store = [&](index_t e, const HexLaneOut<real_t>& o) {
        const std::size_t ue = us(e);
        for (int k = 0; k < 6; ++k) stress[6 * ue + us(k)] = o.s[k];
        bulk_q[ue] = o.q;
        for (int k = 0; k < 24; ++k) corner_force[24 * ue + us(k)] = o.f[k];
        elem_dt[ue] = o.dt;
        r.internal_work += o.work;
        r.damping_work += o.damping;
        r.hourglass_work += o.hourglass;
        if (hg_energy != nullptr) hg_energy[ue] += o.hourglass;
        r.dt_min = std::min(r.dt_min, o.dt);
    };
    // One element through the body with the law's own evaluation (any law; the fallback of the pairs).
    auto single = [&](index_t e) {
        const std::size_t ue = us(e);
        real_t* hist = hs > 0 ? history + hs * ue : nullptr;
        HexLaneOut<real_t> o;
        const bool ok = hex_hyper_body(cx, e, true, [&](const real_t F[9], real_t s[6], real_t& m) {
            const material::PointResult pr = law.evaluate(F, in.dt, hist, hist, s);
            m = pr.wave_modulus;
            return pr.ok;
        }, o);
        if (!ok) {
            if (o.law_failed)  // the law's stress stays, as before the element bodies were shared
                for (int k = 0; k < 6; ++k) stress[6 * ue + us(k)] = o.s[k];
            fail_element(r, o.why, e, o.value, corner_force + 24 * ue, elem_dt);
            return;
        }
        store(e, o);
    };
    // A lane of a pair: its results, or the element alone when the lane left the regular path.
    auto commit = [&](index_t e, bool ok, const HexLaneOut<lanes::d2>& o, int l) {
        if (!ok) {
            single(e);
            return;
        }
        const std::size_t ue = us(e);
        for (int k = 0; k < 6; ++k) stress[6 * ue + us(k)] = o.s[k][l];
        bulk_q[ue] = o.q[l];
        for (int k = 0; k < 24; ++k) corner_force[24 * ue + us(k)] = o.f[k][l];
        elem_dt[ue] = o.dt[l];
        r.internal_work += o.work[l];
        r.damping_work += o.damping[l];
        r.hourglass_work += o.hourglass[l];
        if (hg_energy != nullptr) hg_energy[ue] += o.hourglass[l];
        r.dt_min = std::min(r.dt_min, o.dt[l]);
    };
    bool pairs = false;
    // Pairs need the reference cache and no viscous damping (the two-lane body leaves MU out).
    if constexpr (std::is_same_v<Law, material::Ogden>) pairs = cache != nullptr && law.prony.n_terms == 0 && !(mu_v > 0);
    if (!pairs) {
        for (index_t e = e0; e < e1; ++e) single(e);
        return r;
    }
    if constexpr (std::is_same_v<Law, material::Ogden>) {
        // One element of an odd range through the same stages as a lane (the same bits as in a pair).
        auto odd = [&](index_t e) {
            HexLaneOut<real_t> o;
            bool ok;
            if (law.all_even) {
                ok = hex_hyper_body(cx, e, true, [&](const real_t F[9], real_t s[6], real_t& m) {
                    real_t h[9], bm[6], jm1, j;
                    material::lane_kinematics(F, h, bm, jm1, j);
                    return material::ogden_even_stress(law, bm, jm1, j, s, m);
                }, o);
            } else {
                ok = hex_hyper_body(cx, e, true, [&](const real_t F[9], real_t s[6], real_t& m) {
                    material::OgdenSpectrum<real_t> sp;
                    material::ogden_spectrum(F, sp);
                    real_t x[3 * material::k_max_ogden_terms];
                    if (!sp.regular || !material::ogden_stretch_powers(law, sp.beta, x)) return false;
                    material::ogden_stress(law, sp, x, s, m);
                    return true;
                }, o);
            }
            if (!ok) {
                single(e);
                return;
            }
            store(e, o);
        };
        const index_t pairs_end = e0 + 2 * ((e1 - e0) / 2);
        for (index_t e = e0; e < pairs_end; e += 2) {
            HexLaneOut<lanes::d2> o;
            lanes::m2 ok;
            if (law.all_even) {
                ok = hex_hyper_body(cx, e, lanes::m2{-1, -1}, [&](const lanes::d2 F[9], lanes::d2 s[6], lanes::d2& m) {
                    lanes::d2 h[9], bm[6], jm1, j;
                    material::lane_kinematics(F, h, bm, jm1, j);
                    return material::ogden_even_stress(law, bm, jm1, j, s, m);
                }, o);
            } else {
                ok = hex_hyper_body(cx, e, lanes::m2{-1, -1}, [&](const lanes::d2 F[9], lanes::d2 s[6], lanes::d2& m) {
                    material::OgdenSpectrum<lanes::d2> sp;
                    material::ogden_spectrum(F, sp);
                    lanes::d2 x[3 * material::k_max_ogden_terms] = {};
                    lanes::m2 powers = sp.regular;
                    for (int l = 0; l < 2; ++l) {
                        real_t xl[3 * material::k_max_ogden_terms];
                        const real_t beta[3] = {sp.beta[0][l], sp.beta[1][l], sp.beta[2][l]};
                        const bool fine = sp.regular[l] != 0 && material::ogden_stretch_powers(law, beta, xl);
                        powers[l] = fine ? -1 : 0;
                        for (int k = 0; k < 3 * law.n_terms; ++k) x[k][l] = fine ? xl[k] : 0.0;
                    }
                    material::ogden_stress(law, sp, x, s, m);
                    return powers;
                }, o);
            }
            commit(e, ok[0] != 0, o, 0);
            commit(e + 1, ok[1] != 0, o, 1);
        }
        if (pairs_end < e1) odd(pairs_end);
    }
    return r;
}

#define MYODYN_HEX8_HYPER(LAW)                                                                                  \
    template HexRangeResult hex8_hyperelastic_forces<LAW>(const ElementBlock&, const LAW&, const HourglassControl&, \
                                                          BlockState&, const HexArrays&, const StepInput&, index_t, \
                                                          index_t, real_t*, real_t*);
MYODYN_HEX8_HYPER(material::Ogden)
MYODYN_HEX8_HYPER(material::HyperelasticRubber)
MYODYN_HEX8_HYPER(material::MooneyRivlin)
MYODYN_HEX8_HYPER(material::SimplifiedRubber)
#undef MYODYN_HEX8_HYPER

}  // namespace myodyn::element
