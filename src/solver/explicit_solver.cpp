#include "solver/explicit_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <omp.h>

#include "contact/penalty_contact.hpp"
#include "contact/rigid_wall.hpp"
#include "rigid/rigid_body.hpp"
#include "solver/element_dispatch.hpp"
#include "solver/function_drives.hpp"
#include "solver/muscle_damping.hpp"
#include "solver/prescribed_motion.hpp"

namespace myodyn::solver {

namespace {

constexpr index_t k_task_size = 2048;  // elements per task: fixes the reduction order
constexpr index_t k_node_chunk = 4096; // nodes per partial sum
// Below these sizes a loop runs on one thread: a parallel region costs microseconds (and much
// more on a loaded machine, where a spinning team waits for descheduled threads).
constexpr index_t k_parallel_min_nodes = 16384;
constexpr index_t k_parallel_min_tasks = 2;

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

// compute_element_forces: f_int(n+1) = gather of the element corner forces.
void compute_element_forces(const Model& m, State& s, Workspace& ws, real_t dt) {
    const element::StepInput in{s.x.data(), s.v.data(), dt, m.control.bulk_q1, m.control.bulk_q2};
    const index_t n_tasks = static_cast<index_t>(ws.tasks.size());
    nodal_pressure_volumes(m, s, ws, in);  // tet4 ELFORM 13: nodal volume ratios (no-op without)
#pragma omp parallel for schedule(static) if (n_tasks >= k_parallel_min_tasks)
    for (index_t i = 0; i < n_tasks; ++i) {
        const element::RangeResult r = compute_task_forces(m, s, ws, ws.tasks[us(i)], in);
        ws.task_internal[us(i)] = r.internal_work;
        ws.task_damping[us(i)] = r.damping_work;
        ws.task_hourglass[us(i)] = r.hourglass_work;
        ws.task_dt[us(i)] = r.dt_min;
        ws.task_diag[us(i)] = r.diag;
        ws.task_diag[us(i)].block = ws.tasks[us(i)].block;
    }
    nodal_pressure_forces(m, s, ws, in);  // tet4 ELFORM 13: nodal-pressure corner forces (no-op without)
    // Node gather in the fixed corner order of the CSR: no atomics, thread-count independent.
    const index_t n_nodes = m.n_nodes();
    const auto& g = m.gather;
#pragma omp parallel for schedule(static) if (n_nodes >= k_parallel_min_nodes)
    for (index_t n = 0; n < n_nodes; ++n) {
        real_t f[3] = {0, 0, 0};
        for (index_t k = g.corner_start[us(n)]; k < g.corner_start[us(n) + 1]; ++k) {
            const real_t* c = &ws.corner_force[3 * us(g.corner_list[us(k)])];
            f[0] += c[0];
            f[1] += c[1];
            f[2] += c[2];
        }
        for (int j = 0; j < 3; ++j) s.f_int[3 * us(n) + j] = f[j];
    }
    real_t internal = 0, damping = 0, hourglass = 0;
    for (index_t i = 0; i < n_tasks; ++i) {
        internal += ws.task_internal[us(i)];
        damping += ws.task_damping[us(i)];
        hourglass += ws.task_hourglass[us(i)];
        if (s.diag.failure == Failure::none && ws.task_diag[us(i)].failure != Failure::none)
            s.diag = ws.task_diag[us(i)];
    }
    s.energy.internal += internal;
    s.energy.damping += damping;
    s.energy.hourglass += hourglass;
}

// Body-load acceleration at time t (all *LOAD_BODY_* cards). LS-DYNA convention: a positive value
// accelerates the body in the negative axis direction.
rigid::Vec3 body_acceleration(const Model& m, real_t t) {
    rigid::Vec3 acc{0, 0, 0};
    for (const auto& bl : m.body_loads)
        acc[us(bl.axis)] -= bl.scale * (bl.curve == k_no_index ? 1.0 : m.curves[us(bl.curve)].evaluate(t));
    return acc;
}

// compute_external_forces: f_ext(t) = m * body acceleration + nodal loads. Rigid-body members get
// no body load: it acts on the body's mass at its centre of mass (rigid::gather_rigid_loads).
void compute_external_forces(const Model& m, const State& s, real_t t, std::vector<real_t>& f) {
    std::fill(f.begin(), f.end(), 0.0);
    const index_t n_nodes = m.n_nodes();
    if (!m.body_loads.empty()) {
        const rigid::Vec3 acc = body_acceleration(m, t);
        const auto& body_of = m.rigid.body_of_node;
        // On the nodal mass including added mass, so that a mass-scaled body still falls at g.
        for (index_t n = 0; n < n_nodes; ++n) {
            if (!body_of.empty() && body_of[us(n)] != k_no_index) continue;
            for (int j = 0; j < 3; ++j) f[3 * us(n) + us(j)] += s.mass[us(n)] * acc[us(j)];
        }
    }
    for (const auto& l : m.nodal_loads) {
        const real_t v = l.scale * (l.curve == k_no_index ? 1.0 : m.curves[us(l.curve)].evaluate(t));
        f[3 * us(l.node) + us(l.dof)] += v;
    }
}

// compute_accelerations: a = (f_ext - f_int + f_contact) / m; on a fixed dof a = 0 and the
// reaction is the force the constraint exerts, -(f_ext - f_int + f_contact). Rigid-body members
// then get the body's acceleration field (output only: the body integrates its own momenta).
void compute_accelerations(const Model& m, State& s) {
    const index_t n_nodes = m.n_nodes();
    const real_t* fc = s.f_contact.data();
#pragma omp parallel for schedule(static) if (n_nodes >= k_parallel_min_nodes)
    for (index_t n = 0; n < n_nodes; ++n) {
        const real_t inv_m = 1.0 / s.mass[us(n)];
        for (int j = 0; j < 3; ++j) {
            const std::size_t k = 3 * us(n) + us(j);
            s.a[k] = (s.f_ext[k] - s.f_int[k] + fc[k]) * inv_m;
            s.f_reaction[k] = 0;
        }
    }
    for (const auto& c : m.constraints)
        for (int j = 0; j < 3; ++j)
            if (c.fixed[us(j)]) {
                const std::size_t k = 3 * us(c.node) + us(j);
                s.f_reaction[k] = -(s.f_ext[k] - s.f_int[k] + fc[k]);
                s.a[k] = 0;
            }
    if (!m.rigid.empty()) rigid::set_member_accelerations(m.rigid, s.rigid, s.a.data());
}

// compute_contact_forces: f_contact(n+1) from penalty contact and the rigid walls' penalty nodes,
// at x(n+1), v(n+1/2) and time t(n+1); dt = dt(n+1/2) (0 at set-up).
void compute_contact_phase(const Model& m, State& s, Workspace& ws, real_t dt) {
    if (m.contact.empty() && m.rigid_walls.empty()) return;
    std::fill(s.f_contact.begin(), s.f_contact.end(), 0.0);
    if (!m.contact.empty())
        contact::compute_contact_forces(m.contact, s.contact, ws.contact, s.x.data(), s.v.data(), s.mass.data(),
                                        s.time, dt, s.f_contact.data());
    if (!m.rigid_walls.empty())
        contact::compute_rigid_wall_penalty(m.rigid_walls, s.walls, ws.walls, s.x.data(), s.v.data(), s.mass.data(),
                                            s.time, dt, s.f_contact.data());
}

// update_rigid_bodies: resultant force and moment of every body at t(n+1) (its members' nodal
// forces, contact forces and the body loads on its mass); returns the body loads' work.
real_t gather_rigid_phase(const Model& m, State& s, Workspace& ws, real_t dt) {
    if (m.rigid.empty()) return 0;
    return rigid::gather_rigid_loads(m.rigid, s.rigid, ws.rigid, s.x.data(), s.f_ext.data(), s.f_int.data(),
                                     s.f_contact.data(), body_acceleration(m, s.time), dt);
}

// Mass scaling (DT2MS): element e with stable step dt_e and mass m_e gets added mass
// m_e ((target/dt_e)^2 - 1) so that its step becomes the target |DT2MS|. DT2MS < 0: only
// elements below the target, added mass never removed; DT2MS > 0: every element, mass may be
// removed as well (the LS-DYNA definitions). Returns the scaled minimum element dt.
real_t apply_mass_scaling(const Model& m, State& s, Workspace& ws) {
    const real_t target = std::fabs(m.control.dt2ms);
    const bool all = m.control.dt2ms > 0;
    real_t dt_min = std::numeric_limits<real_t>::infinity();
    real_t added_total = 0;
    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
        const ElementBlock& blk = m.blocks[b];
        BlockState& bs = s.blocks[b];
        const auto& dt = ws.elem_dt[b];
        for (index_t e = 0; e < blk.n_elements; ++e) {
            const std::size_t ue = us(e);
            if (!std::isfinite(dt[ue])) continue;  // rigid elements: no step limit, no added mass
            const real_t me = bs.mass[ue];
            const real_t need = me * ((target / dt[ue]) * (target / dt[ue]) - 1.0);
            real_t added = bs.added_mass[ue];
            if (all) added = need;
            else if (need > added) added = need;
            bs.added_mass[ue] = added;
            added_total += added;
            dt_min = std::min(dt_min, dt[ue] * std::sqrt((me + added) / me));
            const real_t per_corner = added / blk.nodes_per_element;
            for (int k = 0; k < blk.nodes_per_element; ++k)
                ws.corner_mass[us(blk.first_corner) + ue * us(blk.nodes_per_element) + us(k)] = per_corner;
        }
    }
    const auto& g = m.gather;
    const index_t n_nodes = m.n_nodes();
#pragma omp parallel for schedule(static) if (n_nodes >= k_parallel_min_nodes)
    for (index_t n = 0; n < n_nodes; ++n) {
        real_t add = 0;
        for (index_t k = g.corner_start[us(n)]; k < g.corner_start[us(n) + 1]; ++k)
            add += ws.corner_mass[us(g.corner_list[us(k)])];
        s.mass[us(n)] = s.base_mass[us(n)] + add;
    }
    s.energy.added_mass = added_total;
    return dt_min;
}

// compute_stable_dt: dt(n+3/2) = TSSFAC * min_e dt_e, with mass scaling, the LCTM limit and the
// last step snapped to the end time.
real_t compute_stable_dt(const Model& m, State& s, Workspace& ws) {
    real_t dt_min = std::numeric_limits<real_t>::infinity();
    for (real_t d : ws.task_dt) dt_min = std::min(dt_min, d);
    if (m.control.dt2ms != 0) dt_min = apply_mass_scaling(m, s, ws);
    real_t dt = m.control.tssfac * dt_min;
    // Nothing deformable limits the step (only rigid bodies): the deck's DTINIT sets it; without
    // one the step stays infinite and initialise refuses the deck.
    if (!std::isfinite(dt)) {
        if (!(m.control.dt_init > 0)) return dt;
        dt = m.control.dt_init;
    }
    if (m.control.dt_max_curve != k_no_index)
        dt = std::min(dt, m.curves[us(m.control.dt_max_curve)].evaluate(s.time));
    const real_t remaining = ws.end_time - s.time;
    if (remaining > 0 && dt > remaining) dt = remaining;
    // Avoid a sliver of a last step: if less than 1% of dt would remain, take it now.
    else if (remaining > 0 && remaining - dt < 0.01 * dt) dt = remaining;
    return dt;
}

// Kinetic energy at t(n+1) from v(n+1) = v(n+1/2) + dt(n+1/2)/2 a(n+1), summed in node chunks.
real_t kinetic_energy(const Model& m, const State& s, Workspace& ws) {
    const index_t n_nodes = m.n_nodes();
    const index_t n_chunks = (n_nodes + k_node_chunk - 1) / k_node_chunk;
    const real_t half = 0.5 * s.dt_prev;
    const index_t* body_of = m.rigid.body_of_node.empty() ? nullptr : m.rigid.body_of_node.data();
#pragma omp parallel for schedule(static) if (n_nodes >= k_parallel_min_nodes)
    for (index_t c = 0; c < n_chunks; ++c) {
        real_t sum = 0;
        const index_t end = std::min(n_nodes, (c + 1) * k_node_chunk);
        for (index_t n = c * k_node_chunk; n < end; ++n) {
            if (body_of != nullptr && body_of[n] != k_no_index) continue;  // counted with its body
            real_t v2 = 0;
            for (int j = 0; j < 3; ++j) {
                const real_t v = s.v[3 * us(n) + us(j)] + half * s.a[3 * us(n) + us(j)];
                v2 += v * v;
            }
            sum += 0.5 * s.mass[us(n)] * v2;
        }
        ws.node_partial[us(c)] = sum;
    }
    real_t ke = 0;
    for (index_t c = 0; c < n_chunks; ++c) ke += ws.node_partial[us(c)];
    if (!m.rigid.empty()) ke += rigid::rigid_kinetic_energy(m.rigid, s.rigid, half);
    return ke;
}

void update_energy_totals(const Model& m, State& s, Workspace& ws) {
    Energies& e = s.energy;
    e.kinetic = kinetic_energy(m, s, ws);
    // Work absorbed by contact (stored penalty energy, friction and damping) and the kinetic
    // energy the rigid walls took out.
    e.contact = s.contact.energy + s.walls.energy;
    e.total = e.kinetic + e.internal + e.hourglass + e.contact + e.damping;
    const real_t reference = e.initial_total + e.external_work;
    e.energy_ratio = reference != 0 ? e.total / reference : 1.0;
}

void check_finite_motion(const Model& m, State& s) {
    if (s.diag.failure != Failure::none) return;
    const index_t n_nodes = m.n_nodes();
    for (index_t n = 0; n < n_nodes; ++n)
        for (int j = 0; j < 3; ++j)
            if (!std::isfinite(s.a[3 * us(n) + us(j)])) {
                // Name an element attached to the node: the first corner in the gather.
                const index_t k0 = m.gather.corner_start[us(n)];
                s.diag.failure = Failure::not_finite;
                s.diag.value = static_cast<real_t>(n);
                if (k0 < m.gather.corner_start[us(n) + 1]) {
                    const index_t corner = m.gather.corner_list[us(k0)];
                    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
                        const ElementBlock& blk = m.blocks[b];
                        const index_t end = blk.first_corner + blk.n_elements * blk.nodes_per_element;
                        if (corner >= blk.first_corner && corner < end) {
                            s.diag.block = static_cast<index_t>(b);
                            s.diag.element = (corner - blk.first_corner) / blk.nodes_per_element;
                        }
                    }
                }
                return;
            }
}

std::string describe_failure(const Model& m, const State& s) {
    const Diagnostics& d = s.diag;
    std::string where = "an unknown element";
    if (d.block != k_no_index && d.element != k_no_index) {
        const ElementBlock& b = m.blocks[us(d.block)];
        where = fmt::format("{} element {} of part {}", to_string(b.type), b.element_ids[us(d.element)],
                            m.parts[us(b.part)].id);
    }
    switch (d.failure) {
        case Failure::negative_volume:
            return fmt::format("negative volume ({:.6g}) in {} at time {:.9g}, cycle {}", d.value, where,
                               s.time, s.cycle);
        case Failure::not_finite:
            return fmt::format("non-finite value (NaN or infinity) in {} at time {:.9g}, cycle {}", where,
                               s.time, s.cycle);
        case Failure::dt_too_small:
            return fmt::format("time step {:.6g} fell below DTMIN x initial step ({:.6g}); smallest step in "
                               "{} at time {:.9g}, cycle {}",
                               s.dt, d.value, where, s.time, s.cycle);
        case Failure::none: break;
    }
    return {};
}

// The element with the smallest step, for the DTMIN message.
void locate_smallest_dt(const Model& m, State& s, const Workspace& ws) {
    real_t best = std::numeric_limits<real_t>::infinity();
    for (std::size_t b = 0; b < m.blocks.size(); ++b)
        for (index_t e = 0; e < m.blocks[b].n_elements; ++e)
            if (ws.elem_dt[b][us(e)] < best) {
                best = ws.elem_dt[b][us(e)];
                s.diag.block = static_cast<index_t>(b);
                s.diag.element = e;
            }
}

}  // namespace

void compute_internal_forces(const Model& model, State& state, Workspace& ws, real_t dt) {
    compute_element_forces(model, state, ws, dt);
}

real_t effective_end_time(const Model& model, const RunOptions& options) {
    return options.end_time > 0 ? options.end_time : model.control.end_time;
}

void prepare_workspace(const Model& m, Workspace& ws) {
    const real_t end_time = ws.end_time;
    const int threads = ws.threads;
    ws = Workspace{};
    ws.end_time = end_time;
    ws.threads = threads;
    const std::size_t n = us(m.n_nodes());
    ws.elem_dt.resize(m.blocks.size());
    for (std::size_t b = 0; b < m.blocks.size(); ++b) {
        const ElementBlock& blk = m.blocks[b];
        ws.elem_dt[b].assign(us(blk.n_elements), 0);
        for (index_t first = 0; first < blk.n_elements; first += k_task_size)
            ws.tasks.push_back(ElementTask{static_cast<index_t>(b), first,
                                           std::min(blk.n_elements, first + k_task_size)});
    }
    ws.corner_force.assign(3 * us(m.n_corners), 0);
    ws.corner_mass.assign(us(m.n_corners), 0);
    ws.task_internal.assign(ws.tasks.size(), 0);
    ws.task_damping.assign(ws.tasks.size(), 0);
    ws.task_hourglass.assign(ws.tasks.size(), 0);
    ws.task_dt.assign(ws.tasks.size(), 0);
    ws.task_diag.assign(ws.tasks.size(), Diagnostics{});
    ws.f_ext_new.assign(3 * n, 0);
    ws.node_partial.assign(n / us(k_node_chunk) + 1, 0);
    prepare_runtime_laws(m, ws);
    ws.muscle_damping = MuscleDamping::create(m, ws);
    if (!m.rigid.empty()) rigid::prepare_rigid_workspace(m.rigid, ws.rigid);
    if (!m.contact.empty()) contact::prepare_contact_workspace(m.contact, m.x0, ws.contact);
    if (!m.rigid_walls.empty()) contact::prepare_rigid_wall_workspace(m.rigid_walls, ws.walls);
}

void initialise(const Model& m, State& s, Workspace& ws) {
    const std::size_t n = us(m.n_nodes());
    s = State{};
    s.x = m.x0;
    s.v = m.v0;
    s.a.assign(3 * n, 0);
    s.f_int.assign(3 * n, 0);
    s.f_ext.assign(3 * n, 0);
    s.f_reaction.assign(3 * n, 0);
    s.f_contact.assign(3 * n, 0);
    s.base_mass.assign(n, 0);
    prepare_workspace(m, ws);
    s.blocks.resize(m.blocks.size());
    for (std::size_t b = 0; b < m.blocks.size(); ++b) initialise_block(m, static_cast<index_t>(b), s, s.base_mass);
    for (std::size_t i = 0; i < n; ++i)
        if (!(s.base_mass[i] > 0))
            throw InputError({m.deck_path, 0}, "NODE", "NID",
                             fmt::format("node {} has no mass: it belongs to no element", m.node_ids[i]));
    s.mass = s.base_mass;
    for (std::size_t b = 0; b < m.blocks.size(); ++b)
        if (const auto& law = ws.muscle_laws[b]) s.blocks[b].muscle_state.assign(us(m.blocks[b].n_elements), law->initial_state(0.0));

    // Rigid bodies at t = 0 (members placed on their body, given its velocity), contact and walls.
    if (!m.rigid.empty()) rigid::initialise_rigid_state(m.rigid, s.rigid, s.x.data(), s.v.data());
    if (!m.contact.empty()) contact::initialise_contact_state(m.contact, s.contact);
    if (!m.rigid_walls.empty()) contact::initialise_rigid_wall_state(m.rigid_walls, s.walls);

    // Forces, accelerations and the first step at t = 0.
    for (const auto& c : m.constraints)
        for (int j = 0; j < 3; ++j)
            if (c.fixed[us(j)]) s.v[3 * us(c.node) + us(j)] = 0;
    update_function_drives(m, s, ws, 0.0);
    compute_element_forces(m, s, ws, 0.0);
    compute_contact_phase(m, s, ws, 0.0);
    compute_external_forces(m, s, 0.0, s.f_ext);
    gather_rigid_phase(m, s, ws, 0.0);
    compute_accelerations(m, s);
    apply_prescribed_reactions(m, s, 0.0);
    s.dt = compute_stable_dt(m, s, ws);
    if (m.control.dt_init > 0) s.dt = std::min(s.dt, m.control.dt_init);
    if (!std::isfinite(s.dt))
        throw InputError({m.deck_path, 0}, "CONTROL_TIMESTEP", "DTINIT",
                         "no deformable element limits the time step (every part is rigid): give the step as DTINIT");
    s.dt_first = s.dt;
    s.dt_prev = 0;
    if (ws.muscle_damping) ws.muscle_damping->apply(m, s, ws);  // dampers at the end velocity of the first update
    s.energy.kinetic = kinetic_energy(m, s, ws);
    s.energy.initial_total = s.energy.kinetic;  // internal energy is zero in the reference state
    update_energy_totals(m, s, ws);
}

void advance_one_cycle(const Model& m, State& s, Workspace& ws) {
    const index_t n_nodes = m.n_nodes();
    const real_t dt = s.dt;
    // update_velocities: v(n+1/2) = v(n-1/2) + (dt(n-1/2) + dt(n+1/2))/2 * a(n)
    const real_t dt_mid = 0.5 * (s.dt_prev + dt);
#pragma omp parallel for schedule(static) if (n_nodes >= k_parallel_min_nodes)
    for (index_t i = 0; i < 3 * n_nodes; ++i) s.v[us(i)] += dt_mid * s.a[us(i)];

    // apply_kinematic_conditions: fixed dofs do not move.
    for (const auto& c : m.constraints)
        for (int j = 0; j < 3; ++j)
            if (c.fixed[us(j)]) s.v[3 * us(c.node) + us(j)] = 0;
    apply_prescribed_velocities(m, s, dt);  // *BOUNDARY_PRESCRIBED_MOTION (solver/prescribed_motion.hpp)
    // Rigid walls stop the deformable nodes that would cross them during this step.
    if (!m.rigid_walls.empty())
        contact::apply_rigid_walls(m.rigid_walls, s.walls, ws.walls, s.x.data(), s.v.data(), s.mass.data(), s.time,
                                   dt, dt_mid, s.a.data());

    // update_positions: x(n+1) = x(n) + dt(n+1/2) * v(n+1/2); rigid bodies move their members.
#pragma omp parallel for schedule(static) if (n_nodes >= k_parallel_min_nodes)
    for (index_t i = 0; i < 3 * n_nodes; ++i) s.x[us(i)] += dt * s.v[us(i)];
    if (!m.rigid.empty()) {
        // The body places its members from x(n): take back the nodal drift they just got.
        for (index_t n : m.rigid.members)
            for (int j = 0; j < 3; ++j) s.x[3 * us(n) + us(j)] -= dt * s.v[3 * us(n) + us(j)];
        rigid::advance_rigid_bodies(m.rigid, s.rigid, m.curves, s.time, dt_mid, dt, s.x.data(), s.v.data());
    }
    s.time += dt;
    s.cycle += 1;
    s.dt_prev = dt;

    // compute_element_forces: f_int(n+1); compute_contact_forces: f_contact(n+1)
    update_function_drives(m, s, ws, s.time);  // curve-function activations at t(n+1), once (solver/function_drives.hpp)
    compute_element_forces(m, s, ws, dt);
    compute_contact_phase(m, s, ws, dt);

    // compute_external_forces: f_ext(n+1); external work by the trapezoidal rule over dx = dt v.
    compute_external_forces(m, s, s.time, ws.f_ext_new);
    real_t work = 0;
    for (index_t i = 0; i < 3 * n_nodes; ++i)
        work += 0.5 * (s.f_ext[us(i)] + ws.f_ext_new[us(i)]) * dt * s.v[us(i)];
    s.f_ext.swap(ws.f_ext_new);
    // update_rigid_bodies: resultants at n+1 and the work of the body loads on rigid bodies.
    work += gather_rigid_phase(m, s, ws, dt);
    s.energy.external_work += work;

    // compute_accelerations: a(n+1) = (f_ext - f_int) / m
    compute_accelerations(m, s);
    apply_prescribed_reactions(m, s, dt);  // prescribed accelerations, reactions, work
    check_finite_motion(m, s);

    // compute_stable_dt: dt(n+3/2)
    s.dt = compute_stable_dt(m, s, ws);
    if (s.diag.failure == Failure::none && (!std::isfinite(s.dt) || !(s.dt > 0) ||
                                            s.dt < m.control.dt_min_factor * s.dt_first)) {
        // The last step is shortened to land on the end time: that is not a collapse.
        const bool at_end = ws.end_time > 0 && s.time + s.dt >= ws.end_time * (1 - 1e-12);
        if (!at_end) {
            s.diag.failure = Failure::dt_too_small;
            s.diag.value = m.control.dt_min_factor * s.dt_first;
            locate_smallest_dt(m, s, ws);
        }
    }

    // implicit muscle dampers: a(n+1), f_int and the reactions with the dampers at v(n+3/2)
    if (ws.muscle_damping && s.diag.failure == Failure::none) ws.muscle_damping->apply(m, s, ws);

    // record: energies at t(n+1)
    update_energy_totals(m, s, ws);
}

RunResult run(const Model& m, State& s, Workspace& ws, std::span<Observer* const> observers,
              const RunOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    if (options.threads > 0) omp_set_num_threads(options.threads);
    ws.end_time = effective_end_time(m, options);
    ws.threads = options.threads;
    if (options.resume) prepare_workspace(m, ws);
    else initialise(m, s, ws);
    for (Observer* o : observers) o->on_start(m, s);
    RunResult result;
    if (!options.resume && !m.contact.empty())
        result.warnings = contact::penalty_stability_warnings(m.contact, s.mass, m.rigid.body_of_node, m.node_ids,
                                                              s.dt, m.control.tssfac);
    const real_t end = ws.end_time;
    const std::int64_t end_cycle = m.control.end_cycle;
    // The run ends when t reaches ENDTIM (to round-off: the last step is snapped to it).
    while (s.time < end * (1 - 1e-12) && (end_cycle <= 0 || s.cycle < end_cycle)) {
        advance_one_cycle(m, s, ws);
        if (s.diag.failure != Failure::none) {
            result.status = RunStatus::unstable;
            result.message = describe_failure(m, s);
            break;
        }
        for (Observer* o : observers) o->on_cycle(m, s);
    }
    for (Observer* o : observers) o->on_finish(m, s, result.status);
    result.cycles = s.cycle;
    result.end_time = s.time;
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace myodyn::solver
