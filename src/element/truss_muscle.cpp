#include "element/truss_muscle.hpp"

#include <cmath>
#include <limits>

#include "material/mat156_evaluator.hpp"

namespace myodyn::element {

namespace {

bool same_filter_state(const material::ActivationState& p, const material::ActivationState& q) {
    return p.time == q.time && p.excitation == q.excitation && p.activation == q.activation;
}

}  // namespace

RangeResult truss_muscle_forces(const ElementBlock& block, const material::Mat156& law, real_t area,
                                BlockState& bs, std::vector<material::Mat156::State>& states,
                                const StepInput& in, const MuscleStepInput& mi, index_t e0, index_t e1,
                                real_t* corner_force, real_t* elem_dt) {
    RangeResult r;
    if (e0 >= e1) return r;
    const material::Mat156Evaluator point(law);
    const real_t inv_dt = in.dt > 0 ? 1 / in.dt : 0.0;
    const real_t sno = law.params.initial_stretch();
    // a(t(n+1)) once per call: every truss whose filter state at n equals the first one's (all of
    // them in a run: they start equal and see the same times) gets the same state at n+1; any
    // other is advanced on its own, so the result is that of a per-truss update.
    const material::ActivationState act_n = states[static_cast<std::size_t>(e0)].activation;
    const material::ActivationState act_next = law.activation.advance(act_n, mi.time);
    const index_t* nodes = block.nodes.data();
    const real_t* ref = bs.reference.data();
    real_t* stress = bs.stress.data();
    real_t* muscle = bs.muscle.data();
    for (index_t e = e0; e < e1; ++e) {
        const std::size_t ue = static_cast<std::size_t>(e);
        const std::size_t n1 = static_cast<std::size_t>(nodes[2 * ue]);
        const std::size_t n2 = static_cast<std::size_t>(nodes[2 * ue + 1]);
        real_t d[3], dv[3];
        for (int j = 0; j < 3; ++j) {
            d[j] = in.x[3 * n2 + j] - in.x[3 * n1 + j];
            dv[j] = in.v[3 * n2 + j] - in.v[3 * n1 + j];
        }
        const real_t len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        real_t* f = corner_force + 6 * ue;
        if (!(len > 0) || !std::isfinite(len)) {
            if (r.diag.failure == Failure::none)
                r.diag = Diagnostics{std::isfinite(len) ? Failure::negative_volume : Failure::not_finite, k_no_index, e, len};
            for (int k = 0; k < 6; ++k) f[k] = 0;
            elem_dt[ue] = std::numeric_limits<real_t>::infinity();
            continue;
        }
        // Length at n from x(n) = x(n+1) - dt v(n+1/2); rate on the mid-step axis.
        real_t d_old[3];
        for (int j = 0; j < 3; ++j) d_old[j] = d[j] - in.dt * dv[j];
        const real_t len_old = std::sqrt(d_old[0] * d_old[0] + d_old[1] * d_old[1] + d_old[2] * d_old[2]);
        const real_t rate = (len - len_old) * inv_dt;

        material::Mat156::State& st = states[ue];
        st.activation = same_filter_state(st.activation, act_n) ? act_next
                                                                : law.activation.advance(st.activation, mi.time);
        const real_t inv_l = sno / ref[ue];  // 1/l_orig
        const material::Mat156::Response res =
            point.respond(len * inv_l, rate * inv_l, st.activation.activation, area, inv_l, st);
        if (!std::isfinite(res.force) && r.diag.failure == Failure::none)
            r.diag = Diagnostics{Failure::not_finite, k_no_index, e, res.force};

        const real_t force_old = stress[ue];
        stress[ue] = res.force;
        r.internal_work += 0.5 * (force_old + res.force) * (len - len_old);
        real_t* out = muscle + static_cast<std::size_t>(k_muscle_fields) * ue;
        out[0] = len;
        out[1] = res.activation;
        out[2] = res.f_length;
        out[3] = res.strain_rate;
        out[4] = res.passive_force;
        out[5] = res.damping_force;
        out[6] = res.active_force;
        out[7] = res.force;

        const real_t kf = res.force / len;
        for (int j = 0; j < 3; ++j) {
            f[j] = -kf * d[j];
            f[3 + j] = kf * d[j];
        }
        // Two nodal masses joined by the spring-damper: pass 4 mu as the "element mass" of
        // truss_critical_time_step, whose relative mode uses m/4. Only the linear damper DMP
        // enters the step, not the slope of the force-velocity curve: that "damping" saturates
        // (0 <= fV <= c_mv, the force stays bounded), and its slope at v = 0 made the biceps
        // impact's step 3300 times smaller (docs/materials/mat156.md, "Step activation").
        // truss_critical_time_step(k, c, 4 mu), mu = m1 m2/S, S = m1 + m2, multiplied by S/S so
        // that one division remains: dt = 4 m1 m2/(sqrt(4 k m1 m2 S + (c S)^2) + c S).
        // An implicit damper (solver/muscle_damping.hpp) does not limit the step.
        const real_t m1 = mi.node_mass[n1], m2 = mi.node_mass[n2];
        const bool implicit = mi.implicit != nullptr && mi.implicit[ue] != 0;
        const real_t linear_damping = implicit ? 0.0 : area * law.params.dmp * inv_l;
        const real_t sum_m = m1 + m2, four_m1m2 = 4 * m1 * m2, c_sum = linear_damping * sum_m;
        elem_dt[ue] = four_m1m2 / (std::sqrt(four_m1m2 * res.stiffness * sum_m + c_sum * c_sum) + c_sum);
        r.dt_min = std::min(r.dt_min, elem_dt[ue]);
    }
    return r;
}

}  // namespace myodyn::element
