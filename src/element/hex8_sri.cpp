// ELFORM 2: selectively reduced 8-point hexahedron (deviatoric part at the 2x2x2 Gauss points,
// volumetric part by mean dilatation). Equations: hex8.hpp and docs/elements.md.
//
// Hypoelastic (B-bar): at Gauss point q the mid-step velocity gradient keeps its deviator and
// takes the element's mean dilatation, L~_q = L_q + (tr Lbar - tr L_q)/3 I, tr Lbar = sum_a v_a . b_a;
// the stress is updated per point; forces f_a = sum_q detJ_q dev(sigma_q) g_a,q + pbar B_a, with
// pbar = sum_q detJ_q p_q / V (exact: the virtual work of sigma_q on L~_q).
// Total Lagrangian (F-bar): F~_q = (Jbar / J_q)^(1/3) F_q, Jbar = V / V0; Pi = sum_q w detJ0_q W(F~_q);
// dPi/dx_a = sum_q detJ0_q Jbar dev(sigma~_q) F_q^-T g0_a,q + (sum_q detJ0_q p~_q / V0) B_a.
#include <algorithm>
#include <cmath>
#include <limits>

#include "element/hex8.hpp"
#include "element/hexa_geometry.hpp"
#include "element/tet4_geometry.hpp"
#include "material/fast_cbrt.hpp"
#include "material/hyperelastic_rubber.hpp"
#include "material/mooney_rivlin.hpp"
#include "material/ogden.hpp"
#include "material/simplified_rubber.hpp"

namespace myodyn::element {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

// Parent derivatives at the 8 Gauss points (weight 1 each).
struct GaussTable {
    real_t dn[8][8][3];
    GaussTable() {
        for (int q = 0; q < 8; ++q)
            hex_parent_derivatives(hex_gauss_coordinate(q, 0), hex_gauss_coordinate(q, 1), hex_gauss_coordinate(q, 2),
                                   dn[q]);
    }
};
const GaussTable& gauss() {
    static const GaussTable t;
    return t;
}

void fail(RangeResult& r, Failure why, index_t e, real_t value, real_t* f, real_t* elem_dt) {
    if (r.diag.failure == Failure::none) r.diag = Diagnostics{why, k_no_index, e, value};
    elem_dt[us(e)] = std::numeric_limits<real_t>::infinity();
    for (int k = 0; k < 24; ++k) f[k] = 0;
}

// f_a += detJ * dev(s) g_a (s Voigt, g (8 x 3)); returns p = tr(s)/3.
real_t add_deviatoric_forces(const real_t s[6], real_t detj, const real_t g[8][3], real_t* f) {
    const real_t p = (s[0] + s[1] + s[2]) / 3.0;
    const real_t d[6] = {detj * (s[0] - p), detj * (s[1] - p), detj * (s[2] - p), detj * s[3], detj * s[4], detj * s[5]};
    add_stress_forces(d, g, f);
    return p;
}

void average_stress(const real_t* ps, const real_t w[8], real_t total, real_t s[6]) {
    for (int k = 0; k < 6; ++k) {
        real_t acc = 0;
        for (int q = 0; q < 8; ++q) acc += w[q] * ps[6 * q + k];
        s[k] = acc / total;
    }
}

}  // namespace

RangeResult hex8sri_elastic_forces(const ElementBlock& block, const material::ElasticSolid& mat, BlockState& bs,
                                   const HexArrays& arrays, const StepInput& in, index_t e0, index_t e1,
                                   real_t* corner_force, real_t* elem_dt) {
    RangeResult r;
    const real_t dt = in.dt;
    const GaussTable& gt = gauss();
    for (index_t e = e0; e < e1; ++e) {
        const std::size_t ue = us(e);
        real_t* f = corner_force + 24 * ue;
        real_t p[8][3], vel[8][3], pm[8][3];
        hex_gather(&block.nodes[8 * ue], in.x, in.v, dt, p, vel, pm);
        real_t c[8][3], B[8][3];
        hex_coefficients(pm, c);
        const real_t vol_mid = hex_uniform_gradient(c, B);
        real_t tr_bar = 0;
        for (int a = 0; a < 8; ++a) tr_bar += vel[a][0] * B[a][0] + vel[a][1] * B[a][1] + vel[a][2] * B[a][2];
        tr_bar /= vol_mid;

        hex_coefficients(p, c);
        const real_t vol = hex_uniform_gradient(c, B);
        if (!(vol > 0) || !std::isfinite(vol)) {
            fail(r, std::isfinite(vol) ? Failure::negative_volume : Failure::not_finite, e, vol, f, elem_dt);
            continue;
        }
        for (int k = 0; k < 24; ++k) f[k] = 0;
        real_t* ps = arrays.point_stress + 48 * ue;
        real_t pbar = 0, wq[8];
        bool bad = false;
        for (int q = 0; q < 8 && !bad; ++q) {
            real_t gm[8][3], g[8][3];
            const real_t det_mid = hex_point_gradients(pm, gt.dn[q], gm);
            const real_t det = hex_point_gradients(p, gt.dn[q], g);
            if (!(det_mid > 0) || !(det > 0)) {
                fail(r, Failure::negative_volume, e, std::min(det, det_mid), f, elem_dt);
                bad = true;
                break;
            }
            real_t L[3][3] = {};
            for (int a = 0; a < 8; ++a)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) L[i][j] += vel[a][i] * gm[a][j];
            const real_t shift = (tr_bar - (L[0][0] + L[1][1] + L[2][2])) / 3.0;
            for (int i = 0; i < 3; ++i) L[i][i] += shift;
            real_t de[6], w[3];
            rate_increments(L, dt, de, w);
            real_t* s = ps + 6 * q;
            const real_t s_old[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
            rotate_hughes_winget(w, s);
            mat.add_increment(de, s);
            r.internal_work += det_mid * trapezoid_work(s_old, s, de);
            pbar += det * add_deviatoric_forces(s, det, g, f);
            wq[q] = det;
        }
        if (bad) continue;
        pbar /= vol;
        const real_t rho = mat.density * bs.reference[ue] / vol;
        const real_t cs = mat.sound_speed(rho);
        const real_t len = vol / hex_max_face_area(p);
        const BulkViscosity bv = solid_bulk_viscosity(rho, cs, vol, len, tr_bar, in.bulk_q1, in.bulk_q2);
        elem_dt[ue] = bv.dt;
        r.damping_work += -0.5 * (bs.bulk_q[ue] + bv.q) * tr_bar * dt * vol_mid;
        bs.bulk_q[ue] = bv.q;
        const real_t sv[6] = {pbar - bv.q, pbar - bv.q, pbar - bv.q, 0, 0, 0};
        add_stress_forces(sv, B, f);
        average_stress(ps, wq, vol, &bs.stress[6 * ue]);
        r.dt_min = std::min(r.dt_min, elem_dt[ue]);
    }
    return r;
}

template <class Law>
RangeResult hex8sri_hyperelastic_forces(const ElementBlock& block, const Law& law, BlockState& bs,
                                        const HexArrays& arrays, const StepInput& in, index_t e0, index_t e1,
                                        real_t* corner_force, real_t* elem_dt) {
    RangeResult r;
    const real_t dt = in.dt;
    const GaussTable& gt = gauss();
    const std::size_t hs = static_cast<std::size_t>(law.history_size());
    const real_t mu_v = material::viscous_damping_coefficient(law);  // *MAT_181 MU, else 0
    for (index_t e = e0; e < e1; ++e) {
        const std::size_t ue = us(e);
        const index_t* conn = &block.nodes[8 * ue];
        real_t* f = corner_force + 24 * ue;
        real_t p[8][3], vel[8][3], pm[8][3], X[8][3];
        hex_gather(conn, in.x, in.v, dt, p, vel, pm);
        for (int a = 0; a < 8; ++a)
            for (int j = 0; j < 3; ++j) X[a][j] = arrays.x0[3 * us(conn[a]) + us(j)];
        real_t c[8][3], B[8][3];
        hex_coefficients(pm, c);
        const real_t vol_mid = hex_uniform_gradient(c, B);
        real_t tr_bar = 0;
        for (int a = 0; a < 8; ++a) tr_bar += vel[a][0] * B[a][0] + vel[a][1] * B[a][1] + vel[a][2] * B[a][2];
        tr_bar /= vol_mid;
        // Element-mean strain increment dt sym(Lbar), for the viscous damping (*MAT_181 MU) only.
        real_t de_bar[6] = {0, 0, 0, 0, 0, 0};
        if (mu_v > 0 && dt > 0) {
            real_t Lb[3][3] = {}, w_unused[3];
            for (int a = 0; a < 8; ++a)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) Lb[i][j] += vel[a][i] * B[a][j] / vol_mid;
            rate_increments(Lb, dt, de_bar, w_unused);
        }
        hex_coefficients(p, c);
        const real_t vol = hex_uniform_gradient(c, B);
        if (!(vol > 0) || !std::isfinite(vol)) {
            fail(r, std::isfinite(vol) ? Failure::negative_volume : Failure::not_finite, e, vol, f, elem_dt);
            continue;
        }
        const real_t vol0 = bs.reference[ue];
        const real_t jbar = vol / vol0;
        for (int k = 0; k < 24; ++k) f[k] = 0;
        real_t* ps = arrays.point_stress + 48 * ue;
        real_t psum = 0, wave = 0, wq[8];
        bool bad = false;
        for (int q = 0; q < 8; ++q) {
            real_t g0[8][3], gm[8][3];
            const real_t det0 = hex_point_gradients(X, gt.dn[q], g0);
            const real_t det_mid = hex_point_gradients(pm, gt.dn[q], gm);
            real_t F[9] = {};
            for (int a = 0; a < 8; ++a)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) F[3 * i + j] += p[a][i] * g0[a][j];
            const real_t cof[3][3] = {{F[4] * F[8] - F[5] * F[7], F[5] * F[6] - F[3] * F[8], F[3] * F[7] - F[4] * F[6]},
                                      {F[2] * F[7] - F[1] * F[8], F[0] * F[8] - F[2] * F[6], F[1] * F[6] - F[0] * F[7]},
                                      {F[1] * F[5] - F[2] * F[4], F[2] * F[3] - F[0] * F[5], F[0] * F[4] - F[1] * F[3]}};
            const real_t jq = F[0] * cof[0][0] + F[1] * cof[0][1] + F[2] * cof[0][2];
            if (!(jq > 0) || !(det_mid > 0) || !(det0 > 0)) {
                fail(r, Failure::negative_volume, e, jq, f, elem_dt);
                bad = true;
                break;
            }
            // F~ = (Jbar / J_q)^(1/3) F_q: the point keeps its distortion and takes the element's volume.
            const real_t scale = material::cbrt_positive(jbar / jq);
            real_t Ft[9];
            for (int k = 0; k < 9; ++k) Ft[k] = scale * F[k];
            real_t st[6];
            real_t* hist = hs > 0 ? &bs.history[hs * (8 * ue + us(q))] : nullptr;
            const material::PointResult pr = law.evaluate(Ft, dt, hist, hist, st);
            if (!pr.ok) {
                fail(r, Failure::not_finite, e, vol, f, elem_dt);
                bad = true;
                break;
            }
            wave = std::max(wave, pr.wave_modulus);
            // Deviatoric forces detJ0 Jbar dev(sigma~) (cof F / J_q) g0_a, i.e. detJ_q^eff g_a,q.
            real_t g[8][3];
            const real_t inv_jq = 1.0 / jq;
            for (int a = 0; a < 8; ++a)
                for (int i = 0; i < 3; ++i)
                    g[a][i] = (cof[i][0] * g0[a][0] + cof[i][1] * g0[a][1] + cof[i][2] * g0[a][2]) * inv_jq;
            const real_t weight = det0 * jbar;  // the current volume the point stands for under F-bar
            const real_t pq = add_deviatoric_forces(st, weight, g, f);
            psum += det0 * pq;
            // Stored stress: (Jbar / J_q) dev(sigma~) + mean pressure (set below), for work and output.
            real_t* s = ps + 6 * q;
            const real_t s_old_dev[6] = {s[0], s[1], s[2], s[3], s[4], s[5]};
            const real_t ratio = jbar / jq;
            const real_t sn[6] = {ratio * (st[0] - pq), ratio * (st[1] - pq), ratio * (st[2] - pq),
                                  ratio * st[3],        ratio * st[4],        ratio * st[5]};
            // Deviatoric work on the point's own mid-step rate; the pressure part is added below.
            real_t L[3][3] = {};
            for (int a = 0; a < 8; ++a)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) L[i][j] += vel[a][i] * gm[a][j];
            real_t de[6], w[3];
            rate_increments(L, dt, de, w);
            const real_t p_old = (s_old_dev[0] + s_old_dev[1] + s_old_dev[2]) / 3.0;
            const real_t d_old[6] = {s_old_dev[0] - p_old, s_old_dev[1] - p_old, s_old_dev[2] - p_old,
                                     s_old_dev[3],         s_old_dev[4],         s_old_dev[5]};
            r.internal_work += det_mid * trapezoid_work(d_old, sn, de);
            for (int k = 0; k < 6; ++k) s[k] = sn[k] + (k < 3 ? p_old : 0.0);  // pressure replaced below
            wq[q] = det0 * jq;
        }
        if (bad) continue;
        const real_t pbar = psum / vol0;
        // Pressure work on the mean dilatation: 1/2 (p(n) + p(n+1)) tr(Dbar) dt V(n+1/2).
        const real_t p_old = (ps[0] + ps[1] + ps[2]) / 3.0;
        r.internal_work += 0.5 * (p_old + pbar) * tr_bar * dt * vol_mid;
        for (int q = 0; q < 8; ++q)
            for (int k = 0; k < 3; ++k) ps[6 * q + k] += pbar - p_old;

        const real_t rho = law.density * vol0 / vol;
        const real_t cs = std::sqrt(std::max(wave, 0.0) / rho);
        const real_t len = vol / hex_max_face_area(p);
        const BulkViscosity bv = solid_bulk_viscosity(rho, cs, vol, len, tr_bar, in.bulk_q1, in.bulk_q2, mu_v);
        elem_dt[ue] = bv.dt;
        r.damping_work += -0.5 * (bs.bulk_q[ue] + bv.q) * tr_bar * dt * vol_mid;
        bs.bulk_q[ue] = bv.q;
        real_t sd[6] = {0, 0, 0, 0, 0, 0};  // viscous damping MU rho c L Dbar, on the element mean rate
        if (mu_v > 0 && dt > 0) r.damping_work += vol_mid * solid_viscous_stress(mu_v, rho, cs, len, dt, de_bar, sd);
        const real_t sv[6] = {pbar - bv.q + sd[0], pbar - bv.q + sd[1], pbar - bv.q + sd[2], sd[3], sd[4], sd[5]};
        add_stress_forces(sv, B, f);
        real_t total = 0;
        for (real_t x : wq) total += x;
        average_stress(ps, wq, total, &bs.stress[6 * ue]);
        r.dt_min = std::min(r.dt_min, elem_dt[ue]);
    }
    return r;
}

#define MYODYN_HEX8SRI_HYPER(LAW)                                                                            \
    template RangeResult hex8sri_hyperelastic_forces<LAW>(const ElementBlock&, const LAW&, BlockState&,      \
                                                          const HexArrays&, const StepInput&, index_t, index_t, \
                                                          real_t*, real_t*);
MYODYN_HEX8SRI_HYPER(material::Ogden)
MYODYN_HEX8SRI_HYPER(material::HyperelasticRubber)
MYODYN_HEX8SRI_HYPER(material::MooneyRivlin)
MYODYN_HEX8SRI_HYPER(material::SimplifiedRubber)
#undef MYODYN_HEX8SRI_HYPER

}  // namespace myodyn::element
