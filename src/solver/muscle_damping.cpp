#include "solver/muscle_damping.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "solver/prescribed_motion.hpp"

namespace myodyn::solver {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }


}  // namespace

std::shared_ptr<MuscleDamping> MuscleDamping::create(const Model& m, const Workspace& ws) {
    if (m.control.muscle_damping != MuscleDampingScheme::implicit) return nullptr;
    bool any = false;
    for (const auto& law : ws.muscle_laws) any = any || law.has_value();
    if (!any) return nullptr;
    auto d = std::make_shared<MuscleDamping>();
    d->build(m, ws);
    if (d->trusses_.empty()) return nullptr;
    return d;
}

void MuscleDamping::build(const Model& m, const Workspace& ws) {
    const std::size_t n_nodes = us(m.n_nodes());
    const auto& body_of = m.rigid.body_of_node;
    auto on_body = [&](index_t n) { return !body_of.empty() && body_of[us(n)] != k_no_index; };

    blocks_.assign(m.blocks.size(), BlockArrays{});
    evaluators_.clear();
    evaluators_.resize(m.blocks.size());
    std::vector<index_t> local(n_nodes, k_no_index);
    // Task of (block, element): the tasks partition each block in order (prepare_workspace).
    std::vector<index_t> first_task(m.blocks.size(), k_no_index);
    for (std::size_t i = 0; i < ws.tasks.size(); ++i)
        if (first_task[us(ws.tasks[i].block)] == k_no_index) first_task[us(ws.tasks[i].block)] = static_cast<index_t>(i);

    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
        if (b >= ws.muscle_laws.size() || !ws.muscle_laws[b]) continue;
        const ElementBlock& blk = m.blocks[b];
        BlockArrays& arr = blocks_[b];
        evaluators_[b].emplace(*ws.muscle_laws[b]);
        arr.implicit.assign(us(blk.n_elements), 0);
        const material::Mat156& law = *ws.muscle_laws[b];
        arr.area = m.sections[us(m.parts[us(blk.part)].section)].area;
        arr.dmp = law.params.dmp;
        arr.sno = law.params.initial_stretch();
        // The force-velocity term is a damper only where it grows with the rate: PIS > 0 and a
        // non-decreasing SVR curve. With PIS < 0 (the paper's lengthening runs) it pushes harder
        // the faster the muscle lengthens, a source, not a damper: it stays explicit (saturating
        // as before), and only DMP is implicit.
        bool monotone = true;
        if (law.curves.svr != nullptr)
            for (std::size_t i = 1; i < law.curves.svr->y.size(); ++i)
                monotone = monotone && law.curves.svr->y[i] >= law.curves.svr->y[i - 1];
        arr.velocity_curve = law.params.pis > 0 && monotone;
        for (index_t e = 0; e < blk.n_elements; ++e) {
            const index_t n1 = blk.nodes[2 * us(e)], n2 = blk.nodes[2 * us(e) + 1];
            if (n1 == n2 || on_body(n1) || on_body(n2)) continue;  // explicit (see header)
            for (index_t n : {n1, n2})
                if (local[us(n)] == k_no_index) {
                    local[us(n)] = static_cast<index_t>(node_of_local_.size());
                    node_of_local_.push_back(n);
                }
            arr.implicit[us(e)] = 1;
            // Tasks are k_task_size elements long inside a block: find this one by walking.
            index_t task = first_task[b];
            while (ws.tasks[us(task)].last <= e) ++task;
            trusses_.push_back(Truss{static_cast<index_t>(b), e, task, local[us(n1)], local[us(n2)], n1, n2});
        }
    }
    if (trusses_.empty()) return;

    const index_t n_dof = 3 * static_cast<index_t>(node_of_local_.size());
    fixed_.assign(us(n_dof), 0);
    for (const auto& c : m.constraints)
        if (local[us(c.node)] != k_no_index)
            for (int j = 0; j < 3; ++j)
                if (c.fixed[us(j)]) fixed_[3 * us(local[us(c.node)]) + us(j)] = 1;
    for (std::size_t i = 0; i < m.prescribed_motions.size(); ++i) {
        const PrescribedMotion& p = m.prescribed_motions[i];
        if (local[us(p.node)] != k_no_index)
            prescribed_.push_back(PrescribedDof{static_cast<index_t>(i), 3 * local[us(p.node)] + p.dof});
    }

    // Pattern of S: the diagonal and every pair of trusses sharing a node (lower triangle).
    const std::size_t n_t = trusses_.size();
    std::vector<std::vector<index_t>> at_node(node_of_local_.size());
    for (std::size_t t = 0; t < n_t; ++t) {
        at_node[us(trusses_[t].a)].push_back(static_cast<index_t>(t));
        at_node[us(trusses_[t].b)].push_back(static_cast<index_t>(t));
    }
    auto sign_at = [&](index_t t, index_t node) { return trusses_[us(t)].b == node ? 1.0 : -1.0; };
    std::vector<Eigen::Triplet<real_t, int>> entries;
    for (std::size_t t = 0; t < n_t; ++t) entries.emplace_back(static_cast<int>(t), static_cast<int>(t), 0.0);
    for (std::size_t node = 0; node < at_node.size(); ++node)
        for (std::size_t i1 = 0; i1 < at_node[node].size(); ++i1)
            for (std::size_t i2 = i1 + 1; i2 < at_node[node].size(); ++i2) {
                const index_t t1 = at_node[node][i1], t2 = at_node[node][i2];
                entries.emplace_back(std::max(t1, t2), std::min(t1, t2), 0.0);
            }
    const int n_ti = static_cast<int>(n_t);
    matrix_.resize(n_ti, n_ti);
    matrix_.setFromTriplets(entries.begin(), entries.end());
    matrix_.makeCompressed();
    const real_t* base = matrix_.valuePtr();
    auto slot = [&](index_t r, index_t c) { return static_cast<index_t>(&matrix_.coeffRef(r, c) - base); };
    diagonal_slot_.resize(n_t);
    for (std::size_t t = 0; t < n_t; ++t) diagonal_slot_[t] = slot(static_cast<index_t>(t), static_cast<index_t>(t));
    pairs_.clear();
    for (std::size_t node = 0; node < at_node.size(); ++node)
        for (std::size_t i1 = 0; i1 < at_node[node].size(); ++i1)
            for (std::size_t i2 = i1 + 1; i2 < at_node[node].size(); ++i2) {
                const index_t t1 = at_node[node][i1], t2 = at_node[node][i2];
                const index_t nd = static_cast<index_t>(node);
                pairs_.push_back(Pair{slot(std::max(t1, t2), std::min(t1, t2)), t1, t2, nd,
                                      sign_at(t1, nd) * sign_at(t2, nd)});
            }

    for (auto* v : {&dv_, &trial_, &step_, &residual_, &mass_, &rhs0_}) v->setZero(n_dof);
    truss_rhs_.setZero(n_ti);
    truss_w_.setZero(n_ti);
    for (auto* v : {&stretch_, &strain_rate0_, &strain_rate_, &inv_l_, &area_, &active_scale_, &inv_max_rate_, &g0_,
                    &tangent_, &root_tangent_})
        v->assign(n_t, 0);
    segment_.assign(n_t, 0);
    known_.assign(us(n_dof), 0);
    inv_mass_.assign(us(n_dof), 0);
    delta_.assign(us(n_dof), 0);
    correction_.assign(n_t, 0);
    axis_.assign(3 * n_t, 0);
}

void MuscleDamping::bind(index_t block, element::MuscleStepInput& mi) {
    BlockArrays& arr = blocks_[us(block)];
    if (arr.implicit.empty()) return;
    mi.implicit = arr.implicit.data();
}

void MuscleDamping::evaluate(const Eigen::Matrix<real_t, Eigen::Dynamic, 1>& dv, real_t dt_mid) {
    const index_t n_dof = static_cast<index_t>(3 * node_of_local_.size());
    for (index_t k = 0; k < n_dof; ++k) residual_[k] = mass_[k] * (dv[k] - rhs0_[k]);
    for (std::size_t t = 0; t < trusses_.size(); ++t) {
        const real_t* e = &axis_[3 * t];
        correction_[t] = 0;
        tangent_[t] = 0;
        strain_rate_[t] = strain_rate0_[t];
        if (e[0] == 0 && e[1] == 0 && e[2] == 0) continue;
        const Truss& tr = trusses_[t];
        real_t rate = 0;  // change of dL/dt
        for (int j = 0; j < 3; ++j) rate += e[j] * (dv[3 * tr.b + j] - dv[3 * tr.a + j]);
        strain_rate_[t] = strain_rate0_[t] + rate * inv_l_[t];
        const BlockArrays& arr = blocks_[us(tr.block)];
        // dF = A PIS a f (g(eps_bar) - g(eps_bar_0)) + A DMP (eps_dot - eps_dot_0)
        real_t df = area_[t] * arr.dmp * rate * inv_l_[t];
        real_t c = area_[t] * arr.dmp * inv_l_[t];
        if (active_scale_[t] != 0) {
            const material::CurveSample g =
                evaluators_[us(tr.block)]->velocity_factor(strain_rate_[t] * inv_max_rate_[t], segment_[t]);
            df += active_scale_[t] * (g.value - g0_[t]);
            c += active_scale_[t] * g.slope * inv_max_rate_[t] * inv_l_[t];
        }
        correction_[t] = df;
        tangent_[t] = c;
        for (int j = 0; j < 3; ++j) {
            residual_[3 * tr.b + j] += dt_mid * df * e[j];
            residual_[3 * tr.a + j] -= dt_mid * df * e[j];
        }
    }
    for (index_t k = 0; k < n_dof; ++k)
        if (known_[us(k)]) residual_[k] = 0;
}

void MuscleDamping::assemble(real_t dt_mid) {
    real_t* value = matrix_.valuePtr();
    const std::size_t n_t = trusses_.size();
    for (std::size_t t = 0; t < n_t; ++t) {
        const real_t c = tangent_[t];
        root_tangent_[t] = c > 0 && std::isfinite(c) ? std::sqrt(c) : 0.0;
    }
    std::fill(value, value + matrix_.nonZeros(), 0.0);
    // S_tt = 1 + dt c_t sum over both nodes and free dofs of e_j^2 / m
    for (std::size_t t = 0; t < n_t; ++t) {
        const Truss& tr = trusses_[t];
        const real_t* e = &axis_[3 * t];
        real_t w = 0;
        for (index_t node : {tr.a, tr.b})
            for (int j = 0; j < 3; ++j) w += e[j] * e[j] * inv_mass_[3 * us(node) + us(j)];
        value[diagonal_slot_[t]] = 1 + dt_mid * root_tangent_[t] * root_tangent_[t] * w;
    }
    // S_ts = dt sqrt(c_t c_s) sign e_t . M^-1 e_s at the shared node
    for (const Pair& p : pairs_) {
        const real_t k = dt_mid * root_tangent_[us(p.t)] * root_tangent_[us(p.s)];
        if (k == 0) continue;
        const real_t* e1 = &axis_[3 * us(p.t)];
        const real_t* e2 = &axis_[3 * us(p.s)];
        const real_t* im = &inv_mass_[3 * us(p.node)];
        value[p.slot] += k * p.sign * (e1[0] * e2[0] * im[0] + e1[1] * e2[1] * im[1] + e1[2] * e2[2] * im[2]);
    }
}

bool MuscleDamping::newton_direction(real_t dt_mid) {
    assemble(dt_mid);
    if (!analysed_) {
        solver_.analyzePattern(matrix_);
        analysed_ = true;
    }
    solver_.factorize(matrix_);
    if (solver_.info() != Eigen::Success) return false;
    // rhs = -C^(1/2) B M^-1 R
    for (std::size_t t = 0; t < trusses_.size(); ++t) {
        const Truss& tr = trusses_[t];
        const real_t* e = &axis_[3 * t];
        real_t q = 0;
        for (int j = 0; j < 3; ++j)
            q += e[j] * (inv_mass_[3 * us(tr.b) + us(j)] * residual_[3 * tr.b + j] -
                         inv_mass_[3 * us(tr.a) + us(j)] * residual_[3 * tr.a + j]);
        truss_rhs_[static_cast<index_t>(t)] = -root_tangent_[t] * q;
    }
    truss_w_ = solver_.solve(truss_rhs_);
    // d = -M^-1 (R + dt B^T C^(1/2) w)
    step_ = residual_;
    for (std::size_t t = 0; t < trusses_.size(); ++t) {
        const real_t f = dt_mid * root_tangent_[t] * truss_w_[static_cast<index_t>(t)];
        if (f == 0) continue;
        const Truss& tr = trusses_[t];
        const real_t* e = &axis_[3 * t];
        for (int j = 0; j < 3; ++j) {
            step_[3 * tr.b + j] += f * e[j];
            step_[3 * tr.a + j] -= f * e[j];
        }
    }
    for (index_t k = 0; k < step_.size(); ++k) step_[k] *= -inv_mass_[us(k)];
    return true;
}

void MuscleDamping::apply(const Model& m, State& s, Workspace& ws) {
    last_iterations_ = 0;
    const real_t dt_mid = 0.5 * (s.dt_prev + s.dt);  // the next velocity update's step
    if (!(dt_mid > 0) || !std::isfinite(dt_mid)) return;
    const std::size_t n_trusses = trusses_.size();
    const std::size_t n_local = node_of_local_.size();
    const index_t n_dof = static_cast<index_t>(3 * n_local);

    // The trusses' state at x(n+1), a(n+1) as the kernel left it (element/truss_muscle.cpp).
    bool any = false;
    for (std::size_t t = 0; t < n_trusses; ++t) {
        const Truss& tr = trusses_[t];
        const BlockState& bs = s.blocks[us(tr.block)];
        const real_t* out = &bs.muscle[static_cast<std::size_t>(element::k_muscle_fields) * us(tr.element)];
        const BlockArrays& arr = blocks_[us(tr.block)];
        const real_t ref = bs.reference[us(tr.element)];
        real_t* e = &axis_[3 * t];
        real_t len2 = 0;
        for (int j = 0; j < 3; ++j) {
            e[j] = s.x[3 * us(tr.nb) + us(j)] - s.x[3 * us(tr.na) + us(j)];
            len2 += e[j] * e[j];
        }
        active_scale_[t] = 0;
        if (len2 > 0 && ref > 0) {
            inv_l_[t] = arr.sno / ref;
            stretch_[t] = out[0] * inv_l_[t];
            strain_rate0_[t] = out[3];
            area_[t] = arr.area;
            if (arr.velocity_curve) {
                // The force-velocity term at the kernel's rate (the same curve look-ups as its force).
                material::Mat156::State st = bs.muscle_state[us(tr.element)];
                const material::Mat156Evaluator& ev = *evaluators_[us(tr.block)];
                const material::Mat156Evaluator::RatePart rp = ev.rate_part(stretch_[t], out[1], area_[t], st);
                active_scale_[t] = std::isfinite(rp.active_scale) ? rp.active_scale : 0.0;
                inv_max_rate_[t] = rp.inv_max_rate;
                segment_[t] = st.svr_segment;
                g0_[t] = ev.velocity_factor(strain_rate0_[t] * rp.inv_max_rate, segment_[t]).value;
            }
        }
        if (!(len2 > 0) || !(ref > 0) || (active_scale_[t] == 0 && !(arr.dmp > 0))) {
            e[0] = e[1] = e[2] = 0;  // no damper this cycle (no activation, no DMP): no correction
            continue;
        }
        any = true;
        const real_t inv_len = 1 / std::sqrt(len2);
        for (int j = 0; j < 3; ++j) e[j] *= inv_len;
    }
    if (!any) return;  // every damper slack (no activation, no DMP): the explicit step is exact

    // The explicit velocity change dt a (the start) and the known ones: SPC (0), prescribed
    // motions (their next velocity; VAD 1: dt a with a the prescribed acceleration).
    for (index_t k = 0; k < n_dof; ++k) {
        const std::size_t g = 3 * us(node_of_local_[us(k) / 3]) + us(k) % 3;
        mass_[k] = s.mass[g / 3];
        known_[us(k)] = fixed_[us(k)];
        rhs0_[k] = fixed_[us(k)] ? 0.0 : dt_mid * s.a[g];
    }
    for (const PrescribedDof& pd : prescribed_) {
        const PrescribedMotion& p = m.prescribed_motions[us(pd.motion)];
        const std::size_t g = 3 * us(p.node) + us(p.dof);
        real_t v_next = 0;
        if (next_prescribed_velocity(m, p, s.time, s.dt, v_next)) {
            known_[us(pd.dof)] = 1;
            rhs0_[pd.dof] = v_next - s.v[g];
        } else if (p.kind == MotionKind::acceleration && prescribed_active(p, s.time)) {
            known_[us(pd.dof)] = 1;
            rhs0_[pd.dof] = dt_mid * s.a[g];
        }
    }
    for (index_t k = 0; k < n_dof; ++k) inv_mass_[us(k)] = known_[us(k)] ? 0.0 : 1 / mass_[k];

    // Newton with a line search (strong Wolfe) on the convex potential whose gradient is the residual.
    dv_ = rhs0_;  // the explicit step (known dofs at their values, which stay)
    evaluate(dv_, dt_mid);
    real_t v_scale = 0;
    for (index_t k = 0; k < n_dof; ++k) v_scale = std::max(v_scale, std::fabs(s.v[3 * us(node_of_local_[us(k) / 3]) + us(k) % 3]) + std::fabs(rhs0_[k]));
    // On |R_k| / m_k, a velocity: 1e-9 of the nodes' velocities (the damper force is then exact
    // to ~1e-9 m v/dt; round-off of the stiff terms, dt dF/m ~ 1e3 dv, sits near 1e-13).
    const real_t tolerance = 1e-9 * std::max<real_t>(v_scale, 1e-300);
    auto converged = [&] {
        for (index_t k = 0; k < n_dof; ++k)
            if (std::fabs(residual_[k]) > tolerance * mass_[k]) return false;
        return true;
    };
    auto slope = [&](real_t alpha) {  // d . R(dv + alpha d): increasing in alpha
        trial_ = dv_ + alpha * step_;
        evaluate(trial_, dt_mid);
        return step_.dot(residual_);
    };
    constexpr int k_max_newton = 30, k_max_search = 40;
    bool failed = false;
    while (!converged()) {
        if (last_iterations_ == k_max_newton) break;  // the last iterate stands (it is stable, only less exact)
        ++last_iterations_;
        if (!newton_direction(dt_mid)) {
            failed = true;
            break;
        }
        const real_t s0 = step_.dot(residual_);  // < 0: a descent direction
        if (!(s0 < 0)) break;                     // R is at round-off: nothing left to gain
        // The line search stops where the slope along the step has fallen to a tenth of its start
        // (the strong Wolfe curvature condition, which keeps Newton's global convergence on a
        // convex function); the full step whenever it satisfies that.
        const real_t enough = 0.1 * std::fabs(s0);
        real_t lo = 0, hi = 1, s_lo = s0, s_hi = slope(1);
        if (s_hi > enough) {
            // The minimum along the step lies in (0, 1): regula falsi (Illinois) on the slope.
            int side = 0;
            for (int it = 0; it < k_max_search; ++it) {
                real_t alpha = (lo * s_hi - hi * s_lo) / (s_hi - s_lo);
                if (!(alpha > lo && alpha < hi)) alpha = 0.5 * (lo + hi);
                const real_t sa = slope(alpha);
                if (std::fabs(sa) <= enough) break;
                if (sa > 0) {
                    hi = alpha, s_hi = sa;
                    if (side == 1) s_lo *= 0.5;
                    side = 1;
                } else {
                    lo = alpha, s_lo = sa;
                    if (side == -1) s_hi *= 0.5;
                    side = -1;
                }
            }
        }
        dv_ = trial_;  // residual_, correction_ and tangent_ are those of dv_ (the last slope call)
    }
    max_iterations_ = std::max(max_iterations_, last_iterations_);
    if (failed) {
        if (s.diag.failure == Failure::none) {
            s.diag.failure = Failure::not_finite;
            s.diag.block = trusses_[0].block;
            s.diag.element = trusses_[0].element;
        }
        return;
    }

    // The nodal forces of the corrections dF_e (f_int's sign).
    std::fill(delta_.begin(), delta_.end(), 0.0);
    for (std::size_t t = 0; t < n_trusses; ++t) {
        const Truss& tr = trusses_[t];
        const real_t* e = &axis_[3 * t];
        const real_t df = correction_[t];
        for (int j = 0; j < 3; ++j) {
            delta_[3 * us(tr.b) + us(j)] += df * e[j];
            delta_[3 * us(tr.a) + us(j)] -= df * e[j];
        }
    }
    // f_int' = f_int + delta: a free dof's acceleration follows, a known dof's reaction takes it
    // (R = [m a_p] - (f_ext - f_int + f_contact)), with the second half of a motion's work.
    real_t motion_work = 0;
    for (index_t k = 0; k < n_dof; ++k) {
        const real_t d = delta_[us(k)];
        const std::size_t node = us(node_of_local_[us(k) / 3]);
        const std::size_t g = 3 * node + us(k) % 3;
        s.f_int[g] += d;
        if (known_[us(k)]) {
            s.f_reaction[g] += d;
            if (!fixed_[us(k)]) motion_work += 0.5 * d * s.dt_prev * s.v[g];
        } else {
            s.a[g] -= d / s.mass[node];
        }
    }
    s.energy.external_work += motion_work;

    // The truss force is the applied force; its work over the last step by the same trapezoid
    // as the kernel's (element/truss_muscle.cpp), whose next call starts from this force.
    real_t work = 0;
    for (std::size_t t = 0; t < n_trusses; ++t) {
        const real_t df = correction_[t];
        if (df == 0) continue;
        const Truss& tr = trusses_[t];
        BlockState& bs = s.blocks[us(tr.block)];
        const std::size_t e = us(tr.element);
        bs.stress[e] += df;
        real_t* out = &bs.muscle[static_cast<std::size_t>(element::k_muscle_fields) * e];
        // Split as the kernel splits the force: the DMP term is damping_force, the rest (the
        // force-velocity curve) active_force.
        const real_t df_dmp = area_[t] * blocks_[us(tr.block)].dmp * (strain_rate_[t] - strain_rate0_[t]);
        out[3] = strain_rate_[t];  // the rate the force belongs to
        out[5] += df_dmp;          // damping_force
        out[6] += df - df_dmp;     // active_force
        out[7] += df;              // total_force
        real_t d_old2 = 0, d2 = 0;
        for (int j = 0; j < 3; ++j) {
            const real_t d = s.x[3 * us(tr.nb) + us(j)] - s.x[3 * us(tr.na) + us(j)];
            const real_t dv = s.v[3 * us(tr.nb) + us(j)] - s.v[3 * us(tr.na) + us(j)];
            d2 += d * d;
            d_old2 += (d - s.dt_prev * dv) * (d - s.dt_prev * dv);
        }
        const real_t w = 0.5 * df * (std::sqrt(d2) - std::sqrt(d_old2));
        ws.task_internal[us(tr.task)] += w;
        work += w;
    }
    s.energy.internal += work;
}

}  // namespace myodyn::solver
