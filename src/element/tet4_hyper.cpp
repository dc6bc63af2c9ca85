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
#include "material/ogden.hpp"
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

template <class Law>
RangeResult tet4_hyperelastic_forces(const ElementBlock& block, const Law& law, BlockState& bs,
                                     const StepInput& in, index_t e0, index_t e1, real_t* corner_force,
                                     real_t* elem_dt) {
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

        const real_t vol = sixth * six_v;
        const real_t rho = density * reference[ue] / vol;
        const real_t c = std::sqrt(std::max(pr.wave_modulus, 0.0) / rho);
        // Minimum altitude h_a = 3V / A_a = 6V / |c_a| (|c_a| = twice the area of face a).
        real_t cmax2 = 0;
        for (int a = 0; a < 4; ++a)
            cmax2 = std::max(cmax2, cf[a][0] * cf[a][0] + cf[a][1] * cf[a][1] + cf[a][2] * cf[a][2]);
        const real_t len = six_v / std::sqrt(cmax2);
        // tr D (none at set-up, dt = 0: no bulk viscosity then).
        const real_t tr_rate = dt > 0 ? tr_m / six_vm : 0.0;
        // Bulk viscosity (compression only): q = rho l (Q1 l eps_kk^2 - Q2 c eps_kk), l = V^(1/3).
        real_t q = 0, qdt = mu_v > 0 ? mu_v * c : 0.0;  // viscous damping: Q += MU c (as the linear bulk term)
        if (tr_rate < 0) {
            const real_t l = material::cbrt_positive(vol);
            q = rho * l * (q1 * l * tr_rate * tr_rate - q2 * c * tr_rate);
            qdt += q2 * c + q1 * len * (-tr_rate);
        }
        elem_dt[ue] = len / (qdt + std::sqrt(qdt * qdt + c * c));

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
