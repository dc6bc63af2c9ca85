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

// Stiffness coefficient k = (7/216) QM G V sum_a |b_a|^2 from the dV/dc_k: sum_a |B_a|^2 =
// 1/8 sum_k |G_k|^2 (the s_k are orthogonal with sum_a s_ka s_la = 8 delta_kl).
real_t hourglass_stiffness_g(const HourglassControl& hg, real_t shear, real_t volume, const real_t G[6][3]) {
    real_t gg = 0;
    for (int k = 0; k < 6; ++k) gg += G[k][0] * G[k][0] + G[k][1] * G[k][1] + G[k][2] * G[k][2];
    return (7.0 / 216.0) * hg.qm * shear * (0.125 * gg) / volume;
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

// F = sum_k c_k (x) G0_k / V0 of one element from its current coefficients c and cached G0: the
// kernel's batch pass and its element body use this one function, so both see the same F.
inline void hex_deformation_gradient(const real_t (*c)[3], const real_t (*G0)[3], real_t inv_vol0, real_t F[9]) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            real_t a = 0;
            for (int k = 0; k < 6; ++k) a += c[k + 1][i] * G0[k][j];
            F[3 * i + j] = a * inv_vol0;
        }
}

// Laws split into prepare/finish (material/ogden.hpp) run prepare over a batch of elements first
// (with the set-up cache of reference terms and non-even exponents; otherwise per element).
template <class Law>
constexpr bool k_hex_batched = std::is_same_v<Law, material::Ogden>;
constexpr index_t k_hex_batch = 16;

}  // namespace

template <class Law>
HexRangeResult hex8_hyperelastic_forces(const ElementBlock& block, const Law& law, const HourglassControl& hg,
                                        BlockState& bs, const HexArrays& arrays, const StepInput& in, index_t e0,
                                        index_t e1, real_t* corner_force, real_t* elem_dt) {
    HexRangeResult r;
    const real_t dt = in.dt, half_dt = 0.5 * dt;
    const std::size_t hs = static_cast<std::size_t>(law.history_size());
    const real_t* cache =
        bs.grad0.size() == k_hex_cache * us(block.n_elements) && block.n_elements > 0 ? bs.grad0.data() : nullptr;
    const bool stiffness = hg.stiffness(), orthogonal = hg.orthogonal();
    const real_t mu_v = material::viscous_damping_coefficient(law);  // *MAT_181 MU, else 0
    const real_t* x = in.x;
    const real_t* v = in.v;
    // Hoisted out of the loop: the stores through real_t* below could alias them otherwise.
    const index_t* nodes = block.nodes.data();
    const real_t* reference = bs.reference.data();
    real_t* stress = bs.stress.data();
    real_t* bulk_q = bs.bulk_q.data();
    real_t* history = bs.history.data();
    real_t* hg_energy = arrays.hourglass_energy;
    const real_t density = law.density, shear = law.shear, bulk_q1 = in.bulk_q1, bulk_q2 = in.bulk_q2;
    // Without viscous damping and with the stiffness form (or IHQ 1) the current-configuration
    // stress multiplying G_k is q I: q G_k instead of a 3 x 3 product (the same numbers).
    const bool diagonal_qc = !(mu_v > 0) && (stiffness || !orthogonal);
    // Only the general Ogden path gains (its spectra overlap); the even-power path has no spectrum,
    // and the second gather of a batch pass costs it more than it saves (measured).
    bool batched = false;
    if constexpr (k_hex_batched<Law>) batched = cache != nullptr && !law.all_even;
    [[maybe_unused]] typename std::conditional_t<k_hex_batched<Law>, material::Ogden::Prepared, char> prepared[k_hex_batch];
    [[maybe_unused]] real_t batch_f[k_hex_batch][9];
    for (index_t b0 = e0; b0 < e1; b0 += batched ? k_hex_batch : e1 - e0) {
    const index_t b1 = batched ? std::min(e1, b0 + k_hex_batch) : e1;
    if constexpr (k_hex_batched<Law>) {
        if (batched) {
            for (index_t e = b0; e < b1; ++e) {
                const std::size_t ue = us(e);
                const index_t* conn = nodes + 8 * ue;
                real_t p[8][3], c[8][3];
                for (int a = 0; a < 8; ++a)
                    for (int j = 0; j < 3; ++j) p[a][j] = x[3 * us(conn[a]) + us(j)];
                hex_coefficients(p, c);
                const real_t* ref = cache + k_hex_cache * ue;
                hex_deformation_gradient(c, reinterpret_cast<const real_t(*)[3]>(ref), 1.0 / reference[ue],
                                         batch_f[e - b0]);
            }
            law.prepare_batch(batch_f, prepared, static_cast<int>(b1 - b0));
        }
    }
    for (index_t e = b0; e < b1; ++e) {
        const std::size_t ue = us(e);
        const index_t* conn = nodes + 8 * ue;
        real_t* f = corner_force + 24 * ue;
        real_t p[8][3], vel[8][3];
        for (int a = 0; a < 8; ++a) {
            const real_t* xa = x + 3 * us(conn[a]);
            const real_t* va = v + 3 * us(conn[a]);
            for (int j = 0; j < 3; ++j) {
                p[a][j] = xa[j];
                vel[a][j] = va[j];
            }
        }
        // Reference terms: from the set-up cache or computed here (the same function either way).
        real_t ref_local[k_hex_cache];
        const real_t* ref = ref_local;
        real_t vol0;
        if (cache != nullptr) {
            ref = cache + k_hex_cache * ue;
            vol0 = reference[ue];
        } else {
            real_t X[8][3], c0[8][3], B0[8][3];
            gather_reference(arrays.x0, conn, X);
            hex_reference_terms(X, ref_local);
            hex_coefficients(X, c0);
            vol0 = hex_uniform_gradient(c0, B0);
        }
        const real_t(*G0)[3] = reinterpret_cast<const real_t(*)[3]>(ref);       // (6 x 3)
        const real_t(*h0)[3] = reinterpret_cast<const real_t(*)[3]>(ref + 18);  // (4 x 3)
        const real_t inv_vol0 = 1.0 / vol0;

        real_t c[8][3], cv[8][3];
        hex_coefficients(p, c);
        hex_coefficients(vel, cv);
        // F = sum_k c_k (x) G0_k / V0 and Fdot = sum_k cv_k (x) G0_k / V0 (the volume averages).
        real_t F_local[9], Fd[9];
        const real_t* F = F_local;
        if (batched) F = batch_f[e - b0];
        else hex_deformation_gradient(c, G0, inv_vol0, F_local);
        hex_deformation_gradient(cv, G0, inv_vol0, Fd);

        real_t G[6][3];
        const real_t vol = hex_volume_derivatives(c, G);
        if (!(vol > 0) || !std::isfinite(vol)) {
            fail_element(r, std::isfinite(vol) ? Failure::negative_volume : Failure::not_finite, e, vol, f, elem_dt);
            continue;
        }
        real_t* s = stress + 6 * ue;
        const real_t s_old[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
        real_t* hist = hs > 0 ? history + hs * ue : nullptr;
        material::PointResult pr;
        if constexpr (k_hex_batched<Law>) {
            pr = batched ? law.finish(F, prepared[e - b0], dt, hist, hist, s) : law.evaluate(F, dt, hist, hist, s);
        } else {
            pr = law.evaluate(F, dt, hist, hist, s);
        }
        if (!pr.ok) {
            fail_element(r, Failure::not_finite, e, vol, f, elem_dt);
            continue;
        }

        // Rates on the mid-step geometry: M = V(n+1/2) L = sum_k cv_k (x) Gm_k; the work
        // V(n+1/2) sigma : dt sym(L) = sigma : dt sym(M) needs no division.
        real_t cm[8][3], Gm[6][3];
        for (int k = 0; k < 8; ++k)
            for (int j = 0; j < 3; ++j) cm[k][j] = c[k][j] - half_dt * cv[k][j];
        const real_t vol_mid = hex_volume_derivatives(cm, Gm);
        real_t M[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                real_t a = 0;
                for (int k = 0; k < 6; ++k) a += cv[k + 1][i] * Gm[k][j];
                M[i][j] = a;
            }
        real_t dev[6], w_unused[3];  // dev = V(n+1/2) dt sym(L)
        rate_increments(M, dt, dev, w_unused);
        const real_t tr_m = M[0][0] + M[1][1] + M[2][2];

        const real_t rho = density * reference[ue] / vol;
        const real_t cs = std::sqrt(std::max(pr.wave_modulus, 0.0) / rho);
        const real_t len = vol / hex_max_face_area(p);
        const real_t tr_rate = dt > 0 ? tr_m / vol_mid : 0.0;
        const BulkViscosity bv = solid_bulk_viscosity(rho, cs, vol, len, tr_rate, bulk_q1, bulk_q2, mu_v);
        elem_dt[ue] = bv.dt;
        r.internal_work += trapezoid_work(s_old, s, dev);
        // Viscous damping sv = MU rho c L D with D = dev / (dt V(n+1/2)); dissipation sv : dev.
        real_t sv[6] = {0, 0, 0, 0, 0, 0};
        if (mu_v > 0 && dt > 0) r.damping_work += solid_viscous_stress(mu_v, rho, cs, len, dt * vol_mid, dev, sv);
        r.damping_work += -0.5 * (bulk_q[ue] + bv.q) * dt * tr_m;
        bulk_q[ue] = bv.q;

        // T = sigma cof(F): T B0_a = V0 P b0_a, the exact derivative of V0 W(F) (P = J sigma F^-T).
        const real_t cof[3][3] = {{F[4] * F[8] - F[5] * F[7], F[5] * F[6] - F[3] * F[8], F[3] * F[7] - F[4] * F[6]},
                                  {F[2] * F[7] - F[1] * F[8], F[0] * F[8] - F[2] * F[6], F[1] * F[6] - F[0] * F[7]},
                                  {F[1] * F[5] - F[2] * F[4], F[2] * F[3] - F[0] * F[5], F[0] * F[4] - F[1] * F[3]}};
        const real_t S[3][3] = {{s[0], s[3], s[5]}, {s[3], s[1], s[4]}, {s[5], s[4], s[2]}};
        real_t T[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) T[i][j] = S[i][0] * cof[0][j] + S[i][1] * cof[1][j] + S[i][2] * cof[2][j];
        // -(Qc) multiplies the current G_k: bulk viscosity q I minus the viscous damping stress.
        real_t Qc[3][3] = {{bv.q - sv[0], -sv[3], -sv[5]}, {-sv[3], bv.q - sv[1], -sv[4]}, {-sv[5], -sv[4], bv.q - sv[2]}};
        real_t W[8][3] = {};
        real_t e_hg = 0;  // the element's hourglass work: the terms of r.hourglass_work, in its order

        if (stiffness) {
            // Total form: Q = k q, q_alpha = sum_a x_a gamma0_alpha,a = 8 (c_(4+alpha) - F h_alpha);
            // energy 1/2 k |q|^2, its change over the step k (q - dq/2) . dq exactly.
            const real_t kh = hourglass_stiffness_g(hg, shear, vol0, G0);
            for (int al = 0; al < 4; ++al) {
                real_t fh[3], fdh[3];
                for (int i = 0; i < 3; ++i) {
                    fh[i] = F[3 * i] * h0[al][0] + F[3 * i + 1] * h0[al][1] + F[3 * i + 2] * h0[al][2];
                    fdh[i] = Fd[3 * i] * h0[al][0] + Fd[3 * i + 1] * h0[al][1] + Fd[3 * i + 2] * h0[al][2];
                }
                for (int i = 0; i < 3; ++i) {
                    const real_t q = 8 * (c[4 + al][i] - fh[i]);
                    const real_t dq = dt * 8 * (cv[4 + al][i] - fdh[i]);
                    const real_t work = kh * (q - 0.5 * dq) * dq;
                    r.hourglass_work += work;
                    e_hg += work;
                    const real_t Q = kh * q;
                    W[4 + al][i] += 8 * Q;
                    for (int j = 0; j < 3; ++j) T[i][j] -= 8 * inv_vol0 * Q * h0[al][j];
                }
            }
        } else {
            // Viscous: Q = a_h qdot with qdot_alpha = sum_a v_a g_alpha,a on the current
            // configuration, g = Gamma (IHQ 1) or gamma = Gamma - 8 (c_(4+alpha) . B_a) / V (IHQ 2, 3):
            // qdot_alpha = 8 (cv_(4+alpha) - N c_(4+alpha) / V), N = sum_k cv_k (x) G_k = sum_a v_a (x) B_a.
            real_t N[3][3] = {};
            if (orthogonal)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j)
                        for (int k = 0; k < 6; ++k) N[i][j] += cv[k + 1][i] * G[k][j];
            const real_t inv_vol = 1.0 / vol;
            const real_t ah = 0.25 * hg.qm * rho * cs * std::cbrt(vol * vol);
            real_t q2 = 0;
            for (int al = 0; al < 4; ++al) {
                real_t nh[3] = {0, 0, 0};
                if (orthogonal) mat_vec(N, c[4 + al], nh);
                for (int i = 0; i < 3; ++i) {
                    const real_t qd = 8 * (cv[4 + al][i] - nh[i] * inv_vol);
                    q2 += qd * qd;
                    const real_t Q = ah * qd;
                    W[4 + al][i] += 8 * Q;
                    if (orthogonal)
                        for (int j = 0; j < 3; ++j) Qc[i][j] += 8 * inv_vol * Q * c[4 + al][j];
                }
            }
            e_hg = ah * q2 * dt;
            r.hourglass_work += e_hg;
        }
        if (hg_energy != nullptr) hg_energy[ue] += e_hg;
        if (diagonal_qc) {
            const real_t q = Qc[0][0];
            for (int k = 0; k < 6; ++k) {
                real_t a[3];
                mat_vec(T, G0[k], a);
                for (int i = 0; i < 3; ++i) W[k + 1][i] += a[i] - q * G[k][i];
            }
        } else {
            for (int k = 0; k < 6; ++k) {
                real_t a[3], b[3];
                mat_vec(T, G0[k], a);
                mat_vec(Qc, G[k], b);
                for (int i = 0; i < 3; ++i) W[k + 1][i] += a[i] - b[i];
            }
        }
        hex_synthesis<false>(W, f);
        r.dt_min = std::min(r.dt_min, elem_dt[ue]);
    }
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
