#include "element/tet4_hyper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "element/hexa_geometry.hpp"
#include "element/tet4_geometry.hpp"
#include "material/fast_cbrt.hpp"
#include "material/hyperelastic_rubber.hpp"
#include "material/mooney_rivlin.hpp"
#include "material/lanes.hpp"
#include "material/ogden.hpp"
#include "material/ogden_lanes.hpp"
#include "material/simplified_rubber.hpp"

namespace myodyn::element {

std::vector<real_t> tet4_reference_gradients(const Model& model, const ElementBlock& block) {
    std::vector<real_t> grad(12 * static_cast<std::size_t>(block.n_elements));
    for (index_t e = 0; e < block.n_elements; ++e) {
        real_t p[4][3], g[4][3];
        for (int a = 0; a < 4; ++a)
            for (int j = 0; j < 3; ++j)
                p[a][j] = model.x0[3 * static_cast<std::size_t>(block.nodes[4 * static_cast<std::size_t>(e) + a]) + j];
        tet_gradients(p, g);
        for (int a = 0; a < 4; ++a)
            for (int j = 0; j < 3; ++j) grad[12 * static_cast<std::size_t>(e) + 3 * a + j] = g[a][j];
    }
    return grad;
}

// Per element, with edges e_k = x_k - x_0 (k = 1..3), their rates ev_k = v_k - v_0 and the
// reference gradients G_a = dN_a/dX (sum_a G_a = 0):
//   F = sum_k e_k (x) G_k                   (the N_0 term folded into the edges: no cancellation
//                                            against the absolute coordinates)
//   end-of-step cofactors c_1 = e_2 x e_3 (cyclic), 6 V = e_1 . c_1, c_0 = -(c_1 + c_2 + c_3);
//   forces V sigma grad N_a = sigma c_a / 6 (no division);
//   mid-step edges em_k = e_k - dt/2 ev_k and cofactors cm_k, M = sum_k ev_k (x) cm_k = 6 V_mid L:
//   the work V_mid sigma : dt sym(L) = dt/6 sigma : sym(M) needs no division either.
namespace {

// F = sum_k e_k (x) G_k of element `conn` (see above); the kernel's pass over a batch and its
// element body use this one function, so both see the same F.
inline void deformation_gradient(const real_t* x, const index_t* conn, const real_t* g0, real_t F[9]) {
    const real_t* x0 = x + 3 * static_cast<std::size_t>(conn[0]);
    real_t ed[3][3];
    for (int k = 0; k < 3; ++k) {
        const real_t* xa = x + 3 * static_cast<std::size_t>(conn[k + 1]);
        for (int j = 0; j < 3; ++j) ed[k][j] = xa[j] - x0[j];
    }
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) F[3 * i + j] = ed[0][i] * g0[j] + ed[1][i] * g0[3 + j] + ed[2][i] * g0[6 + j];
}

// Laws split into prepare/finish (material/ogden.hpp) run prepare over a batch of elements first.
template <class Law>
constexpr bool k_batched = std::is_same_v<Law, material::Ogden>;
constexpr index_t k_batch = 16;

}  // namespace

namespace {

// Every law, one element at a time (Ogden without Prony terms takes pairs: tet4_ogden_pairs below,
// which sends the elements off its regular path here).
template <class Law>
RangeResult tet4_hyper_generic(const ElementBlock& block, const Law& law, BlockState& bs, const StepInput& in,
                               index_t e0, index_t e1, real_t* corner_force, real_t* elem_dt) {
    RangeResult r;
    const real_t dt = in.dt, half_dt = 0.5 * dt;
    const real_t sixth = 1.0 / 6.0;
    const std::size_t hs = static_cast<std::size_t>(law.history_size());
    // Hoisted out of the loop: the stores through real_t* below could alias them otherwise.
    const index_t* nodes = block.nodes.data();
    const real_t* x = in.x;
    const real_t* v = in.v;
    const real_t* grad0 = bs.grad0.data();
    const real_t* reference = bs.reference.data();
    real_t* stress = bs.stress.data();
    real_t* bulk_q = bs.bulk_q.data();
    real_t* history = bs.history.data();
    const real_t density = law.density, q1 = in.bulk_q1, q2 = in.bulk_q2;
    const real_t mu_v = material::viscous_damping_coefficient(law);  // *MAT_181 MU, else 0
    [[maybe_unused]] typename std::conditional_t<k_batched<Law>, material::Ogden::Prepared, char> prepared[k_batch];
    [[maybe_unused]] real_t batch_f[k_batch][9];
    for (index_t b0 = e0; b0 < e1; b0 += k_batched<Law> ? k_batch : e1 - e0) {
    const index_t b1 = k_batched<Law> ? std::min(e1, b0 + k_batch) : e1;
    if constexpr (k_batched<Law>) {
        for (index_t e = b0; e < b1; ++e) {
            const std::size_t ue = static_cast<std::size_t>(e);
            deformation_gradient(x, nodes + 4 * ue, grad0 + 12 * ue + 3, batch_f[e - b0]);
        }
        law.prepare_batch(batch_f, prepared, static_cast<int>(b1 - b0));
    }
    for (index_t e = b0; e < b1; ++e) {
        const std::size_t ue = static_cast<std::size_t>(e);
        const index_t* conn = nodes + 4 * ue;
        const real_t* x0 = x + 3 * static_cast<std::size_t>(conn[0]);
        const real_t* v0 = v + 3 * static_cast<std::size_t>(conn[0]);
        real_t ed[3][3], ev[3][3];  // [edge k][component j]
        for (int k = 0; k < 3; ++k) {
            const real_t* xa = x + 3 * static_cast<std::size_t>(conn[k + 1]);
            const real_t* va = v + 3 * static_cast<std::size_t>(conn[k + 1]);
            for (int j = 0; j < 3; ++j) {
                ed[k][j] = xa[j] - x0[j];
                ev[k][j] = va[j] - v0[j];
            }
        }
        real_t* f = corner_force + 12 * ue;
        real_t cf[4][3];
        cross(ed[1], ed[2], cf[1]);
        cross(ed[2], ed[0], cf[2]);
        cross(ed[0], ed[1], cf[3]);
        const real_t six_v = ed[0][0] * cf[1][0] + ed[0][1] * cf[1][1] + ed[0][2] * cf[1][2];
        if (!(six_v > 0) || !std::isfinite(six_v)) {
            if (r.diag.failure == Failure::none)
                r.diag = Diagnostics{std::isfinite(six_v) ? Failure::negative_volume : Failure::not_finite, k_no_index,
                                     e, sixth * six_v};
            elem_dt[ue] = std::numeric_limits<real_t>::infinity();
            for (int k = 0; k < 12; ++k) f[k] = 0;
            continue;
        }
        for (int j = 0; j < 3; ++j) cf[0][j] = -(cf[1][j] + cf[2][j] + cf[3][j]);
        // F_ij = sum_k e_ki dN_k/dX_j
        real_t* s = stress + 6 * ue;
        const real_t s_old[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
        real_t sn[6];
        real_t* hist = hs > 0 ? history + hs * ue : nullptr;
        material::PointResult pr;
        if constexpr (k_batched<Law>) {
            pr = law.finish(batch_f[e - b0], prepared[e - b0], dt, hist, hist, sn);
        } else {
            real_t F[9];
            deformation_gradient(x, conn, grad0 + 12 * ue + 3, F);
            pr = law.evaluate(F, dt, hist, hist, sn);
        }
        for (int c = 0; c < 6; ++c) s[c] = sn[c];
        if (!pr.ok && r.diag.failure == Failure::none)
            r.diag = Diagnostics{Failure::not_finite, k_no_index, e, sixth * six_v};

        // Rate of deformation on the mid-step geometry, for the work and the bulk viscosity.
        real_t em[3][3], cm[3][3];
        for (int k = 0; k < 3; ++k)
            for (int j = 0; j < 3; ++j) em[k][j] = ed[k][j] - half_dt * ev[k][j];
        cross(em[1], em[2], cm[0]);
        cross(em[2], em[0], cm[1]);
        cross(em[0], em[1], cm[2]);
        const real_t six_vm = em[0][0] * cm[0][0] + em[0][1] * cm[0][1] + em[0][2] * cm[0][2];
        auto mij = [&](int i, int j) { return ev[0][i] * cm[0][j] + ev[1][i] * cm[1][j] + ev[2][i] * cm[2][j]; };
        const real_t m_sym[6] = {mij(0, 0), mij(1, 1), mij(2, 2), 0.5 * (mij(0, 1) + mij(1, 0)),
                                 0.5 * (mij(1, 2) + mij(2, 1)), 0.5 * (mij(2, 0) + mij(0, 2))};
        const real_t tr_m = m_sym[0] + m_sym[1] + m_sym[2];  // 6 V_mid tr D

        // The divider is this kernel's bottleneck (one division or square root costs as much as a
        // dozen multiplications): c^2 = M V / (RO V0) and the step len / c = 6V / sqrt(|c_a|max^2 c^2)
        // take one division each; rho, c, len and tr D only where the bulk viscosity or a viscous
        // damping needs them.
        const real_t vol = sixth * six_v;
        const real_t c2 = std::max(pr.wave_modulus, 0.0) * vol / (density * reference[ue]);
        // Minimum altitude h_a = 3V / A_a = 6V / |c_a| (|c_a| = twice the area of face a).
        real_t cmax2 = 0;
        for (int a = 0; a < 4; ++a)
            cmax2 = std::max(cmax2, cf[a][0] * cf[a][0] + cf[a][1] * cf[a][1] + cf[a][2] * cf[a][2]);
        // Compression (tr D = tr_m / six_vm < 0, the signs compared without the division; none at
        // set-up, dt = 0: no bulk viscosity then). Unlike the division this takes a degenerate
        // mid-step geometry (six_vm = 0) as not compressing: no infinite q (the end-of-step volume
        // is what is checked).
        const bool compressing = dt > 0 && ((tr_m < 0 && six_vm > 0) || (tr_m > 0 && six_vm < 0));
        real_t q = 0, rho = 0, c = 0, len = 0;
        if (compressing || mu_v > 0) {
            rho = density * reference[ue] / vol;
            c = std::sqrt(c2);
            len = six_v / std::sqrt(cmax2);
            // Bulk viscosity (compression only): q = rho l (Q1 l eps_kk^2 - Q2 c eps_kk), l = V^(1/3).
            real_t qdt = mu_v > 0 ? mu_v * c : 0.0;  // viscous damping: Q += MU c (as the linear bulk term)
            if (compressing) {
                const real_t tr_rate = tr_m / six_vm;
                const real_t l = material::cbrt_positive(vol);
                q = rho * l * (q1 * l * tr_rate * tr_rate - q2 * c * tr_rate);
                qdt += q2 * c + q1 * len * (-tr_rate);
            }
            elem_dt[ue] = len / (qdt + std::sqrt(qdt * qdt + c2));
        } else {
            elem_dt[ue] = six_v / std::sqrt(cmax2 * c2);
        }

        // Work of the stress over the step, trapezoidal in stress: V_mid sigma : de = dt/6 sigma : sym(M).
        const real_t dt6 = sixth * dt;
        r.internal_work += dt6 * (0.5 * ((s_old[0] + sn[0]) * m_sym[0] + (s_old[1] + sn[1]) * m_sym[1] +
                                         (s_old[2] + sn[2]) * m_sym[2]) +
                                  (s_old[3] + sn[3]) * m_sym[3] + (s_old[4] + sn[4]) * m_sym[4] +
                                  (s_old[5] + sn[5]) * m_sym[5]);
        // Trapezoidal in q as in stress: the force of q(n) acted over the first half of the step.
        r.damping_work += -0.5 * (bulk_q[ue] + q) * dt6 * tr_m;
        bulk_q[ue] = q;
        // Viscous damping sv = MU rho c L D, D = sym(M) / (6 V_mid); dissipation V_mid sv : D dt.
        real_t sv[6] = {0, 0, 0, 0, 0, 0};
        if (mu_v > 0 && dt > 0) r.damping_work += dt6 * element::solid_viscous_stress(mu_v, rho, c, len, six_vm, m_sym, sv);

        // f_a = V sigma grad N_a = sigma c_a / 6, with sigma = stress - q I + sv.
        const real_t sx = sixth * (sn[0] - q + sv[0]), sy = sixth * (sn[1] - q + sv[1]), sz = sixth * (sn[2] - q + sv[2]);
        const real_t sxy = sixth * (sn[3] + sv[3]), syz = sixth * (sn[4] + sv[4]), szx = sixth * (sn[5] + sv[5]);
        for (int a = 0; a < 4; ++a) {
            f[3 * a + 0] = sx * cf[a][0] + sxy * cf[a][1] + szx * cf[a][2];
            f[3 * a + 1] = sxy * cf[a][0] + sy * cf[a][1] + syz * cf[a][2];
            f[3 * a + 2] = szx * cf[a][0] + syz * cf[a][1] + sz * cf[a][2];
        }
        r.dt_min = std::min(r.dt_min, elem_dt[ue]);
    }
    }
    return r;
}

// ---- Ogden without Prony terms: two elements at a time ----
// The element body below is written once for T = real_t and T = lanes::d2 (two elements in the
// two lanes of a register): the divisions and square roots of the kinematics, the spectrum, the
// stress and the stable step issue once for both, and every element gets the same bits whichever
// partner it had (lanes.hpp). An element off the regular path (ogden_lanes.hpp: close stretches,
// inverted, non-finite) is redone alone by tet4_hyper_generic, which records the failures. Both the
// general path (three stages) and the even-exponent path (one) are done this way.

template <class T>
struct LaneLoad;
template <>
struct LaneLoad<real_t> {
    static constexpr int width = 1;
    static real_t at(const real_t* const* p, int j) { return p[0][j]; }
};
template <>
struct LaneLoad<lanes::d2> {
    static constexpr int width = 2;
    static lanes::d2 at(const real_t* const* p, int j) { return lanes::d2{p[0][j], p[1][j]}; }
};

inline bool any_lane(bool m) { return m; }
inline bool any_lane(lanes::m2 m) { return (m[0] | m[1]) != 0; }

struct OgdenPairContext {
    const index_t* nodes;
    const real_t *x, *v, *grad0, *reference, *stress, *bulk_q;
    real_t dt, density, q1, q2;
};

// Outputs of the element(s) in lanes; valid in the lanes of the returned mask.
template <class T>
struct Tet4LaneOut {
    T s[6], q, f[12], dt, work, damping;
};

template <class T>
struct LanePointers {
    const real_t* at[LaneLoad<T>::width];
};

// F = sum_k e_k (x) G_k of the element(s) starting at e (deformation_gradient).
template <class T>
void lane_deformation_gradient(const OgdenPairContext& c, index_t e, T F[9]) {
    using L = LaneLoad<T>;
    constexpr int w = L::width;
    const real_t *xp[4][w], *gp[w];
    for (int l = 0; l < w; ++l) {
        const std::size_t ue = static_cast<std::size_t>(e + l);
        for (int a = 0; a < 4; ++a) xp[a][l] = c.x + 3 * static_cast<std::size_t>(c.nodes[4 * ue + a]);
        gp[l] = c.grad0 + 12 * ue + 3;
    }
    T ed[3][3];
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) ed[k][j] = L::at(xp[k + 1], j) - L::at(xp[0], j);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            F[3 * i + j] = ed[0][i] * L::at(gp, j) + ed[1][i] * L::at(gp, 3 + j) + ed[2][i] * L::at(gp, 6 + j);
}

// The element body: geometry, stress (stress(sn, modulus): the material's last stage, after the
// earlier ones gave material_ok), rates, bulk viscosity, step, work and corner forces.
template <class T, class Stress>
lanes::mask_t<T> tet4_ogden_lanes(const OgdenPairContext& c, index_t e, lanes::mask_t<T> material_ok, Stress&& stress,
                                  Tet4LaneOut<T>& out) {
    using L = LaneLoad<T>;
    constexpr int w = L::width;
    const real_t sixth = 1.0 / 6.0;
    const real_t *xp[4][w], *vp[4][w], *sp_old[w], *rp[w], *qp[w];
    for (int l = 0; l < w; ++l) {
        const std::size_t ue = static_cast<std::size_t>(e + l);
        for (int a = 0; a < 4; ++a) {
            xp[a][l] = c.x + 3 * static_cast<std::size_t>(c.nodes[4 * ue + a]);
            vp[a][l] = c.v + 3 * static_cast<std::size_t>(c.nodes[4 * ue + a]);
        }
        sp_old[l] = c.stress + 6 * ue;
        rp[l] = c.reference + ue;
        qp[l] = c.bulk_q + ue;
    }
    T ed[3][3], ev[3][3];
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) {
            ed[k][j] = L::at(xp[k + 1], j) - L::at(xp[0], j);
            ev[k][j] = L::at(vp[k + 1], j) - L::at(vp[0], j);
        }
    auto cross = [](const T a[3], const T b[3], T r[3]) {
        r[0] = a[1] * b[2] - a[2] * b[1];
        r[1] = a[2] * b[0] - a[0] * b[2];
        r[2] = a[0] * b[1] - a[1] * b[0];
    };
    T cf[4][3];
    cross(ed[1], ed[2], cf[1]);
    cross(ed[2], ed[0], cf[2]);
    cross(ed[0], ed[1], cf[3]);
    const T six_v = ed[0][0] * cf[1][0] + ed[0][1] * cf[1][1] + ed[0][2] * cf[1][2];
    auto regular = lanes::both(material_ok, lanes::both(six_v > 0.0, six_v < std::numeric_limits<real_t>::infinity()));
    if (!any_lane(regular)) {  // no lane to keep: defined outputs all the same (nothing is committed)
        out = Tet4LaneOut<T>{};
        return regular;
    }
    for (int j = 0; j < 3; ++j) cf[0][j] = -(cf[1][j] + cf[2][j] + cf[3][j]);
    T sn[6], modulus;
    stress(sn, modulus);
    for (int k = 0; k < 6; ++k) regular = lanes::both(regular, lanes::abs(sn[k]) < std::numeric_limits<real_t>::infinity());
    T s_old[6];
    for (int k = 0; k < 6; ++k) s_old[k] = L::at(sp_old, k);

    // Rate of deformation on the mid-step geometry, for the work and the bulk viscosity.
    const real_t dt = c.dt, half_dt = 0.5 * dt;
    T em[3][3], cm[3][3];
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) em[k][j] = ed[k][j] - half_dt * ev[k][j];
    cross(em[1], em[2], cm[0]);
    cross(em[2], em[0], cm[1]);
    cross(em[0], em[1], cm[2]);
    const T six_vm = em[0][0] * cm[0][0] + em[0][1] * cm[0][1] + em[0][2] * cm[0][2];
    auto mij = [&](int i, int j) { return ev[0][i] * cm[0][j] + ev[1][i] * cm[1][j] + ev[2][i] * cm[2][j]; };
    const T m_sym[6] = {mij(0, 0), mij(1, 1), mij(2, 2), 0.5 * (mij(0, 1) + mij(1, 0)),
                        0.5 * (mij(1, 2) + mij(2, 1)), 0.5 * (mij(2, 0) + mij(0, 2))};
    const T tr_m = m_sym[0] + m_sym[1] + m_sym[2];  // 6 V_mid tr D

    // c^2 = M V / (RO V0); step len / c = 6V / sqrt(|c_a|max^2 c^2) (tet4_hyper_generic).
    const T vol = sixth * six_v;
    const T ref = L::at(rp, 0);
    const T c2 = lanes::max(modulus, T{}) * vol / (c.density * ref);
    T cmax2 = T{};
    for (int a = 0; a < 4; ++a)
        cmax2 = lanes::max(cmax2, cf[a][0] * cf[a][0] + cf[a][1] * cf[a][1] + cf[a][2] * cf[a][2]);
    T q = T{};
    T step = six_v / lanes::sqrt(cmax2 * c2);
    if (dt > 0) {
        const auto compressing = lanes::either(lanes::both(tr_m < 0.0, six_vm > 0.0), lanes::both(tr_m > 0.0, six_vm < 0.0));
        if (any_lane(compressing)) {
            // Bulk viscosity (compression only): q = rho l (Q1 l eps_kk^2 - Q2 c eps_kk), l = V^(1/3).
            const T rho = c.density * ref / vol;
            const T cs = lanes::sqrt(c2);
            const T len = six_v / lanes::sqrt(cmax2);
            const T tr_rate = tr_m / six_vm;
            const T l = material::cbrt_positive_lanes(lanes::select(compressing, vol, T{} + 1.0));
            const T qc = rho * l * (c.q1 * l * tr_rate * tr_rate - c.q2 * cs * tr_rate);
            const T qdt = c.q2 * cs + c.q1 * len * (-tr_rate);
            q = lanes::select(compressing, qc, q);
            step = lanes::select(compressing, len / (qdt + lanes::sqrt(qdt * qdt + c2)), step);
        }
    }
    out.dt = step;
    // Work of the stress over the step, trapezoidal in stress: V_mid sigma : de = dt/6 sigma : sym(M).
    const real_t dt6 = sixth * dt;
    out.work = dt6 * (0.5 * ((s_old[0] + sn[0]) * m_sym[0] + (s_old[1] + sn[1]) * m_sym[1] +
                             (s_old[2] + sn[2]) * m_sym[2]) +
                      (s_old[3] + sn[3]) * m_sym[3] + (s_old[4] + sn[4]) * m_sym[4] + (s_old[5] + sn[5]) * m_sym[5]);
    // Trapezoidal in q as in stress: the force of q(n) acted over the first half of the step.
    out.damping = -0.5 * (L::at(qp, 0) + q) * dt6 * tr_m;
    out.q = q;
    for (int k = 0; k < 6; ++k) out.s[k] = sn[k];
    // f_a = V sigma grad N_a = sigma c_a / 6, with sigma = stress - q I.
    const T sx = sixth * (sn[0] - q), sy = sixth * (sn[1] - q), sz = sixth * (sn[2] - q);
    const T sxy = sixth * sn[3], syz = sixth * sn[4], szx = sixth * sn[5];
    for (int a = 0; a < 4; ++a) {
        out.f[3 * a + 0] = sx * cf[a][0] + sxy * cf[a][1] + szx * cf[a][2];
        out.f[3 * a + 1] = sxy * cf[a][0] + sy * cf[a][1] + syz * cf[a][2];
        out.f[3 * a + 2] = szx * cf[a][0] + syz * cf[a][1] + sz * cf[a][2];
    }
    return regular;
}

// Pairs per batch: stage 1 (whose divisions and square roots form one long dependency chain per
// pair) runs over the batch first, so that the chains of consecutive pairs overlap; stage 2 then
// calls the library functions on plain numbers, and the element bodies follow.
constexpr int k_pair_batch = 8;

RangeResult tet4_ogden_pairs(const ElementBlock& block, const material::Ogden& law, BlockState& bs,
                             const StepInput& in, index_t e0, index_t e1, real_t* corner_force, real_t* elem_dt) {
    RangeResult r;
    const OgdenPairContext c{block.nodes.data(), in.x, in.v, bs.grad0.data(), bs.reference.data(), bs.stress.data(),
                             bs.bulk_q.data(), in.dt, law.density, in.bulk_q1, in.bulk_q2};
    real_t* stress = bs.stress.data();
    real_t* bulk_q = bs.bulk_q.data();
    const int nx = 3 * law.n_terms;
    // Writes a regular lane's results, or redoes the element alone; in element order either way.
    auto commit = [&](index_t e, bool ok, const real_t s[6], real_t q, const real_t f[12], real_t dt, real_t work,
                      real_t damping) {
        if (!ok) {
            const RangeResult one = tet4_hyper_generic(block, law, bs, in, e, e + 1, corner_force, elem_dt);
            r.internal_work += one.internal_work;
            r.damping_work += one.damping_work;
            r.dt_min = std::min(r.dt_min, one.dt_min);
            if (r.diag.failure == Failure::none) r.diag = one.diag;
            return;
        }
        const std::size_t ue = static_cast<std::size_t>(e);
        for (int k = 0; k < 6; ++k) stress[6 * ue + k] = s[k];
        bulk_q[ue] = q;
        for (int k = 0; k < 12; ++k) corner_force[12 * ue + k] = f[k];
        elem_dt[ue] = dt;
        r.internal_work += work;
        r.damping_work += damping;
        r.dt_min = std::min(r.dt_min, dt);
    };
    const index_t pairs_end = e0 + 2 * ((e1 - e0) / 2);
    if (law.all_even) {  // even integer exponents: no spectrum, one stage
        auto even = [&](auto tag, index_t e) {
            using T = decltype(tag);
            T F[9], h[9], bm[6], jm1, j;
            lane_deformation_gradient(c, e, F);
            material::lane_kinematics(F, h, bm, jm1, j);
            Tet4LaneOut<T> o;
            const auto ok = tet4_ogden_lanes(c, e, j > 0.0, [&](T sn[6], T& m) { material::ogden_even_stress(law, bm, jm1, j, sn, m); }, o);
            return std::pair{ok, o};
        };
        for (index_t e = e0; e < pairs_end; e += 2) {
            const auto [ok, o] = even(lanes::d2{}, e);
            for (int l = 0; l < 2; ++l) {
                real_t s[6], f[12];
                for (int k = 0; k < 6; ++k) s[k] = o.s[k][l];
                for (int k = 0; k < 12; ++k) f[k] = o.f[k][l];
                commit(e + l, ok[l] != 0, s, o.q[l], f, o.dt[l], o.work[l], o.damping[l]);
            }
        }
        if (pairs_end < e1) {
            const auto [ok, o] = even(real_t{}, pairs_end);
            commit(pairs_end, ok, o.s, o.q, o.f, o.dt, o.work, o.damping);
        }
        return r;
    }
    material::OgdenSpectrum<lanes::d2> sp[k_pair_batch];
    lanes::d2 xpow[k_pair_batch][3 * material::k_max_ogden_terms];
    lanes::m2 powers_ok[k_pair_batch];
    for (index_t b0 = e0; b0 < pairs_end; b0 += 2 * k_pair_batch) {
        const int np = static_cast<int>(std::min<index_t>(k_pair_batch, (pairs_end - b0) / 2));
        for (int p = 0; p < np; ++p) {
            lanes::d2 F[9];
            lane_deformation_gradient(c, b0 + 2 * p, F);
            material::ogden_spectrum(F, sp[p]);
        }
        for (int p = 0; p < np; ++p) {
            for (int l = 0; l < 2; ++l) {
                real_t x[3 * material::k_max_ogden_terms];
                bool ok = sp[p].regular[l] != 0;
                if (ok) {
                    const real_t beta[3] = {sp[p].beta[0][l], sp[p].beta[1][l], sp[p].beta[2][l]};
                    ok = material::ogden_stretch_powers(law, beta, x);
                }
                for (int k = 0; k < nx; ++k) xpow[p][k][l] = ok ? x[k] : 0.0;
                powers_ok[p][l] = ok ? -1 : 0;
            }
        }
        for (int p = 0; p < np; ++p) {
            const index_t e = b0 + 2 * p;
            Tet4LaneOut<lanes::d2> o;
            const lanes::m2 ok = tet4_ogden_lanes(c, e, lanes::both(sp[p].regular, powers_ok[p]),
                                                  [&](lanes::d2 sn[6], lanes::d2& m) { material::ogden_stress(law, sp[p], xpow[p], sn, m); }, o);
            for (int l = 0; l < 2; ++l) {
                real_t s[6], f[12];
                for (int k = 0; k < 6; ++k) s[k] = o.s[k][l];
                for (int k = 0; k < 12; ++k) f[k] = o.f[k][l];
                commit(e + l, ok[l] != 0, s, o.q[l], f, o.dt[l], o.work[l], o.damping[l]);
            }
        }
    }
    if (pairs_end < e1) {  // the last element of an odd range: the same stages on one lane
        const index_t e = pairs_end;
        real_t F[9];
        lane_deformation_gradient(c, e, F);
        material::OgdenSpectrum<real_t> one;
        material::ogden_spectrum(F, one);
        real_t x[3 * material::k_max_ogden_terms];
        const bool powers = one.regular && material::ogden_stretch_powers(law, one.beta, x);
        if (!powers)
            for (int k = 0; k < nx; ++k) x[k] = 0;
        Tet4LaneOut<real_t> o;
        const bool ok = tet4_ogden_lanes(c, e, powers, [&](real_t sn[6], real_t& m) { material::ogden_stress(law, one, x, sn, m); }, o);
        commit(e, ok, o.s, o.q, o.f, o.dt, o.work, o.damping);
    }
    return r;
}

}  // namespace

template <class Law>
RangeResult tet4_hyperelastic_forces(const ElementBlock& block, const Law& law, BlockState& bs,
                                     const StepInput& in, index_t e0, index_t e1, real_t* corner_force,
                                     real_t* elem_dt) {
    if constexpr (std::is_same_v<Law, material::Ogden>)
        if (law.prony.n_terms == 0)
            return tet4_ogden_pairs(block, law, bs, in, e0, e1, corner_force, elem_dt);
    return tet4_hyper_generic(block, law, bs, in, e0, e1, corner_force, elem_dt);
}

template RangeResult tet4_hyperelastic_forces<material::Ogden>(const ElementBlock&, const material::Ogden&, BlockState&,
                                                               const StepInput&, index_t, index_t, real_t*, real_t*);
template RangeResult tet4_hyperelastic_forces<material::HyperelasticRubber>(const ElementBlock&,
                                                                            const material::HyperelasticRubber&, BlockState&,
                                                                            const StepInput&, index_t, index_t, real_t*,
                                                                            real_t*);
template RangeResult tet4_hyperelastic_forces<material::MooneyRivlin>(const ElementBlock&, const material::MooneyRivlin&,
                                                                      BlockState&, const StepInput&, index_t, index_t,
                                                                      real_t*, real_t*);
template RangeResult tet4_hyperelastic_forces<material::SimplifiedRubber>(const ElementBlock&,
                                                                          const material::SimplifiedRubber&, BlockState&,
                                                                          const StepInput&, index_t, index_t, real_t*,
                                                                          real_t*);

}  // namespace myodyn::element
