#include "solver/prescribed_motion.hpp"

namespace myodyn::solver {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

real_t curve_value(const Model& m, const PrescribedMotion& p, real_t t) {
    return p.scale * m.curves[us(p.curve)].evaluate(t);
}

// The acceleration the motion imposes at t, from the prescribed velocities of the last two steps
// of length dt (backward: a kink of the curve shows one step late, and a curve that ends at the
// end time gives no spurious impulse there). 0 at set-up, where only VAD 1 has one.
real_t prescribed_acceleration(const Model& m, const PrescribedMotion& p, real_t t, real_t dt) {
    switch (p.kind) {
        case MotionKind::acceleration: return curve_value(m, p, t);
        case MotionKind::velocity:
            return dt > 0 ? (curve_value(m, p, t - 0.5 * dt) - curve_value(m, p, t - 1.5 * dt)) / dt : 0.0;
        case MotionKind::displacement:
            return dt > 0 ? (curve_value(m, p, t) - 2 * curve_value(m, p, t - dt) + curve_value(m, p, t - 2 * dt)) /
                                (dt * dt)
                          : 0.0;
    }
    return 0;
}

}  // namespace

bool prescribed_active(const PrescribedMotion& p, real_t t) { return t >= p.birth && t <= p.death; }

bool next_prescribed_velocity(const Model& m, const PrescribedMotion& p, real_t t, real_t dt, real_t& v) {
    if (!prescribed_active(p, t + 0.5 * dt)) return false;
    if (p.kind == MotionKind::velocity) {
        v = curve_value(m, p, t + 0.5 * dt);
        return true;
    }
    if (p.kind == MotionKind::displacement && dt > 0) {
        v = (curve_value(m, p, t + dt) - curve_value(m, p, t)) / dt;
        return true;
    }
    return false;
}

void apply_prescribed_velocities(const Model& m, State& s, real_t dt) {
    const real_t t0 = s.time, t1 = s.time + dt, t_mid = s.time + 0.5 * dt;
    real_t work = 0;
    for (const PrescribedMotion& p : m.prescribed_motions) {
        if (!prescribed_active(p, t_mid)) continue;
        const std::size_t k = 3 * us(p.node) + us(p.dof);
        if (p.kind == MotionKind::velocity) s.v[k] = curve_value(m, p, t_mid);
        else if (p.kind == MotionKind::displacement && dt > 0)
            s.v[k] = (curve_value(m, p, t1) - curve_value(m, p, t0)) / dt;
        work += 0.5 * s.f_reaction[k] * dt * s.v[k];  // first half of the trapezoid: R(n)
    }
    s.energy.external_work += work;
}

void apply_prescribed_reactions(const Model& m, State& s, real_t dt) {
    const real_t t = s.time;
    const bool contact = !s.f_contact.empty();
    real_t work = 0;
    for (const PrescribedMotion& p : m.prescribed_motions) {
        if (!prescribed_active(p, t)) continue;
        const std::size_t k = 3 * us(p.node) + us(p.dof);
        const real_t a = prescribed_acceleration(m, p, t, dt);
        const real_t f = s.f_ext[k] - s.f_int[k] + (contact ? s.f_contact[k] : 0.0);
        s.a[k] = a;
        s.f_reaction[k] = s.mass[us(p.node)] * a - f;
        work += 0.5 * s.f_reaction[k] * dt * s.v[k];  // second half of the trapezoid: R(n+1)
    }
    s.energy.external_work += work;
}

}  // namespace myodyn::solver
