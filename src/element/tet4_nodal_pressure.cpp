#include "element/tet4_nodal_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "element/hexa_geometry.hpp"
#include "element/tet4_geometry.hpp"
#include "material/hyperelastic_rubber.hpp"
#include "material/mooney_rivlin.hpp"
#include "material/ogden.hpp"
#include "material/simplified_rubber.hpp"

namespace myodyn::element {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

void gather_tet(const index_t* conn, const StepInput& in, real_t p[4][3], real_t pm[4][3], real_t vel[4][3]) {
    for (int a = 0; a < 4; ++a) {
        const real_t* xa = in.x + 3 * us(conn[a]);
        const real_t* va = in.v + 3 * us(conn[a]);
        for (int j = 0; j < 3; ++j) {
            p[a][j] = xa[j];
            vel[a][j] = va[j];
            pm[a][j] = xa[j] - 0.5 * in.dt * va[j];
        }
    }
}

// Strain increment of the step on the mid-step geometry; returns the mid-step volume.
real_t mid_step_increment(const real_t pm[4][3], const real_t vel[4][3], real_t dt, real_t de[6]) {
    real_t gm[4][3];
    const real_t vol_mid = tet_gradients(pm, gm);
    real_t L[3][3] = {};
    for (int a = 0; a < 4; ++a)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) L[i][j] += vel[a][i] * gm[a][j];
    real_t w[3];
    rate_increments(L, dt, de, w);
    return vol_mid;
}

void add_tet_forces(real_t vol, const real_t s[6], const real_t g[4][3], real_t* f) {
    for (int a = 0; a < 4; ++a) {
        f[3 * a + 0] += vol * (s[0] * g[a][0] + s[3] * g[a][1] + s[5] * g[a][2]);
        f[3 * a + 1] += vol * (s[3] * g[a][0] + s[1] * g[a][1] + s[4] * g[a][2]);
        f[3 * a + 2] += vol * (s[5] * g[a][0] + s[4] * g[a][1] + s[2] * g[a][2]);
    }
}

}  // namespace

void gather_nodal_ratio(const NodeGather& gather, const real_t* corner_value, const real_t* node_weight,
                        real_t fallback, real_t* out, index_t n0, index_t n1) {
    for (index_t n = n0; n < n1; ++n) {
        real_t sum = 0;
        for (index_t k = gather.corner_start[us(n)]; k < gather.corner_start[us(n) + 1]; ++k)
            sum += corner_value[us(gather.corner_list[us(k)])];
        if (node_weight == nullptr) out[us(n)] = sum;
        else out[us(n)] = node_weight[us(n)] > 0 ? sum / node_weight[us(n)] : fallback;
    }
}

void tet4np_corner_reference_volumes(const ElementBlock& block, std::span<const real_t> ref_volume,
                                     real_t* corner_value) {
    for (index_t e = 0; e < block.n_elements; ++e)
        for (int a = 0; a < 4; ++a) corner_value[4 * us(e) + us(a)] = 0.25 * ref_volume[us(e)];
}

RangeResult tet4np_corner_volumes(const ElementBlock& block, const StepInput& in, index_t e0, index_t e1,
                                  real_t* corner_value) {
    RangeResult r;
    for (index_t e = e0; e < e1; ++e) {
        real_t p[4][3], g[4][3];
        for (int a = 0; a < 4; ++a)
            for (int j = 0; j < 3; ++j) p[a][j] = in.x[3 * us(block.nodes[4 * us(e) + us(a)]) + us(j)];
        const real_t vol = tet_gradients(p, g);
        if (!(vol > 0) && r.diag.failure == Failure::none)
            r.diag = Diagnostics{std::isfinite(vol) ? Failure::negative_volume : Failure::not_finite, k_no_index, e, vol};
        for (int a = 0; a < 4; ++a) corner_value[4 * us(e) + us(a)] = 0.25 * vol;
    }
    return r;
}

template <class Law>
RangeResult tet4np_stress_forces(const ElementBlock& block, const Law& law, BlockState& bs, const StepInput& in,
                                 const real_t* node_j, index_t e0, index_t e1, real_t* corner_force,
                                 real_t* corner_value, real_t* elem_dt) {
    RangeResult r;
    const real_t dt = in.dt;
    const std::size_t hs = static_cast<std::size_t>(law.history_size());
    for (index_t e = e0; e < e1; ++e) {
        const std::size_t ue = us(e);
        const index_t* conn = &block.nodes[4 * ue];
        real_t* f = corner_force + 12 * ue;
        for (int k = 0; k < 12; ++k) f[k] = 0;
        for (int a = 0; a < 4; ++a) corner_value[4 * ue + us(a)] = 0;
        real_t p[4][3], pm[4][3], vel[4][3], g[4][3];
        gather_tet(conn, in, p, pm, vel);
        const real_t vol = tet_gradients(p, g);
        if (!(vol > 0) || !std::isfinite(vol)) {
            if (r.diag.failure == Failure::none)
                r.diag = Diagnostics{std::isfinite(vol) ? Failure::negative_volume : Failure::not_finite, k_no_index, e, vol};
            elem_dt[ue] = std::numeric_limits<real_t>::infinity();
            continue;
        }
        // F = sum_a x_a (x) grad0 N_a; J = det F; Jbar = mean of the nodal volume ratios.
        const real_t* g0 = &bs.grad0[12 * ue];
        real_t F[9] = {};
        for (int a = 0; a < 4; ++a)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) F[3 * i + j] += p[a][i] * g0[3 * a + j];
        const real_t vol0 = bs.reference[ue];
        const real_t j = vol / vol0;
        const real_t jbar = 0.25 * (node_j[us(conn[0])] + node_j[us(conn[1])] + node_j[us(conn[2])] + node_j[us(conn[3])]);
        if (!(jbar > 0) || !std::isfinite(jbar)) {
            if (r.diag.failure == Failure::none) r.diag = Diagnostics{Failure::negative_volume, k_no_index, e, jbar};
            elem_dt[ue] = std::numeric_limits<real_t>::infinity();
            continue;
        }
        const real_t ratio = jbar / j;
        const real_t scale = std::cbrt(ratio);
        for (real_t& x : F) x *= scale;
        real_t st[6];
        real_t* hist = hs > 0 ? &bs.history[hs * ue] : nullptr;
        const material::PointResult pr = law.evaluate(F, dt, hist, hist, st);
        if (!pr.ok && r.diag.failure == Failure::none) r.diag = Diagnostics{Failure::not_finite, k_no_index, e, vol};
        const real_t pt = (st[0] + st[1] + st[2]) / 3.0;
        const real_t sd[6] = {ratio * (st[0] - pt), ratio * (st[1] - pt), ratio * (st[2] - pt),
                              ratio * st[3],        ratio * st[4],        ratio * st[5]};
        for (int a = 0; a < 4; ++a) corner_value[4 * ue + us(a)] = 0.25 * vol0 * pt;

        // Deviatoric work (trapezoidal in stress) on the mid-step geometry.
        real_t* s = &bs.stress[6 * ue];
        const real_t p_old = (s[0] + s[1] + s[2]) / 3.0;
        const real_t d_old[6] = {s[0] - p_old, s[1] - p_old, s[2] - p_old, s[3], s[4], s[5]};
        real_t de[6];
        const real_t vol_mid = mid_step_increment(pm, vel, dt, de);
        r.internal_work += vol_mid * trapezoid_work(d_old, sd, de);

        const real_t rho = law.density * vol0 / vol;
        const real_t c = std::sqrt(std::max(pr.wave_modulus, 0.0) / rho);
        real_t gmax2 = 0;
        for (int a = 0; a < 4; ++a) gmax2 = std::max(gmax2, g[a][0] * g[a][0] + g[a][1] * g[a][1] + g[a][2] * g[a][2]);
        const real_t len = 1.0 / std::sqrt(gmax2);  // minimum altitude: |grad N_a| = 1 / h_a
        const real_t tr_rate = dt > 0 ? (de[0] + de[1] + de[2]) / dt : 0.0;
        const real_t mu_v = material::viscous_damping_coefficient(law);  // *MAT_181 MU, else 0
        const BulkViscosity bv = solid_bulk_viscosity(rho, c, vol, len, tr_rate, in.bulk_q1, in.bulk_q2, mu_v);
        elem_dt[ue] = bv.dt;
        r.damping_work += -0.5 * (bs.bulk_q[ue] + bv.q) * (de[0] + de[1] + de[2]) * vol_mid;
        bs.bulk_q[ue] = bv.q;
        real_t sv[6] = {0, 0, 0, 0, 0, 0};  // viscous damping MU rho c L D
        if (mu_v > 0 && dt > 0) r.damping_work += vol_mid * solid_viscous_stress(mu_v, rho, c, len, dt, de, sv);

        // Stress: deviator now, pressure of step n until pass 3 replaces it.
        for (int k = 0; k < 6; ++k) s[k] = sd[k] + (k < 3 ? p_old : 0.0);
        const real_t sf[6] = {sd[0] - bv.q + sv[0], sd[1] - bv.q + sv[1], sd[2] - bv.q + sv[2],
                              sd[3] + sv[3],        sd[4] + sv[4],        sd[5] + sv[5]};
        add_tet_forces(vol, sf, g, f);
        r.dt_min = std::min(r.dt_min, elem_dt[ue]);
    }
    return r;
}

RangeResult tet4np_pressure_forces(const ElementBlock& block, BlockState& bs, const StepInput& in,
                                   const real_t* node_p, index_t e0, index_t e1, real_t* corner_force) {
    RangeResult r;
    for (index_t e = e0; e < e1; ++e) {
        const std::size_t ue = us(e);
        const index_t* conn = &block.nodes[4 * ue];
        real_t p[4][3], pm[4][3], vel[4][3], g[4][3];
        gather_tet(conn, in, p, pm, vel);
        const real_t vol = tet_gradients(p, g);
        if (!(vol > 0) || !std::isfinite(vol)) continue;  // recorded by the previous passes
        const real_t phat = 0.25 * (node_p[us(conn[0])] + node_p[us(conn[1])] + node_p[us(conn[2])] + node_p[us(conn[3])]);
        real_t* s = &bs.stress[6 * ue];
        const real_t p_old = (s[0] + s[1] + s[2]) / 3.0;
        real_t de[6];
        const real_t vol_mid = mid_step_increment(pm, vel, in.dt, de);
        r.internal_work += 0.5 * (p_old + phat) * (de[0] + de[1] + de[2]) * vol_mid;
        for (int k = 0; k < 3; ++k) s[k] += phat - p_old;
        const real_t sp[6] = {phat, phat, phat, 0, 0, 0};
        add_tet_forces(vol, sp, g, corner_force + 12 * ue);
        if (!std::isfinite(phat) && r.diag.failure == Failure::none)
            r.diag = Diagnostics{Failure::not_finite, k_no_index, e, phat};
    }
    return r;
}

#define MYODYN_TET4NP(LAW)                                                                                     \
    template RangeResult tet4np_stress_forces<LAW>(const ElementBlock&, const LAW&, BlockState&, const StepInput&, \
                                                   const real_t*, index_t, index_t, real_t*, real_t*, real_t*);
MYODYN_TET4NP(material::Ogden)
MYODYN_TET4NP(material::HyperelasticRubber)
MYODYN_TET4NP(material::MooneyRivlin)
MYODYN_TET4NP(material::SimplifiedRubber)
#undef MYODYN_TET4NP

}  // namespace myodyn::element
