#include "contact/rigid_wall.hpp"

#include <algorithm>
#include <cmath>

#include "contact/friction.hpp"

namespace myodyn::contact {

namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

real_t dot3(const real_t* a, const std::array<real_t, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

std::array<real_t, 3> unit(std::array<real_t, 3> a) {
    const real_t n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (n > 0)
        for (auto& c : a) c /= n;
    return a;
}

// Distance in front of the wall and whether the node is within its extent.
bool in_front(const RigidWall& w, const real_t* p, real_t& d) {
    const real_t r[3] = {p[0] - w.tail[0], p[1] - w.tail[1], p[2] - w.tail[2]};
    d = dot3(r, w.normal);
    if (!w.finite) return true;
    const real_t a = dot3(r, w.l_axis), b = dot3(r, w.m_axis);
    return a >= 0 && a <= w.len_l && b >= 0 && b <= w.len_m;
}

// Constraint on one node: writes its impulse m dv (3) and energy removed (1) to out.
// a: the node's acceleration a(n) (null: not known). The energy the wall takes is minus the work
// of its impulse J = m (v' - v) over the node's motion at t(n), (v(n-1/2) + v'(n+1/2)) / 2 with
// v(n-1/2) = v - dt_mid a: a node that lands loses 1/2 m v^2, a node held on the wall by the
// forces pressing it there (v(n-1/2) = v' = 0) loses nothing. Without a, the half-step kinetic
// energy removed, 1/2 m (|v|^2 - |v'|^2), which counts the held node's kick every step.
void constrain_node(const RigidWall& w, const real_t* p, real_t* vn, real_t m, real_t dt, const real_t* a,
                    real_t dt_mid, real_t* out) {
    out[0] = out[1] = out[2] = out[3] = 0;
    real_t d = 0;
    if (!in_front(w, p, d) || d < -w.behind_tolerance) return;
    const real_t v_norm = dot3(vn, w.normal);
    if (!(d + dt * v_norm < 0)) return;
    const real_t v_new = -d / dt;
    const real_t dvn = v_new - v_norm;
    real_t vt[3], v_old2 = 0;
    for (std::size_t j = 0; j < 3; ++j) {
        vt[j] = vn[j] - v_norm * w.normal[j];
        v_old2 += vn[j] * vn[j];
    }
    const real_t vt_mag = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
    real_t keep = 1;  // fraction of the tangential velocity kept
    if (w.friction >= 1) keep = 0;
    else if (w.friction > 0 && vt_mag > 0) keep = std::max(0.0, 1 - w.friction * dvn / vt_mag);
    real_t v_new2 = 0, work = 0;
    for (std::size_t j = 0; j < 3; ++j) {
        const real_t vj = keep * vt[j] + v_new * w.normal[j];
        out[j] = m * (vj - vn[j]);
        if (a != nullptr) work += out[j] * 0.5 * ((vn[j] - dt_mid * a[j]) + vj);
        vn[j] = vj;
        v_new2 += vj * vj;
    }
    out[3] = a != nullptr ? -work : 0.5 * m * (v_old2 - v_new2);
}

}  // namespace

RigidWall make_planar_wall(id_t id, const std::array<real_t, 3>& tail, const std::array<real_t, 3>& head,
                           real_t friction, real_t length_scale) {
    RigidWall w;
    w.id = id;
    w.tail = tail;
    w.normal = unit({head[0] - tail[0], head[1] - tail[1], head[2] - tail[2]});
    w.friction = friction;
    w.behind_tolerance = 1e-6 * length_scale;
    return w;
}

void make_finite(RigidWall& w, const std::array<real_t, 3>& l_head, real_t len_l, real_t len_m) {
    w.finite = true;
    std::array<real_t, 3> l{l_head[0] - w.tail[0], l_head[1] - w.tail[1], l_head[2] - w.tail[2]};
    const real_t ln = dot3(l.data(), w.normal);  // keep l in the wall plane
    for (std::size_t j = 0; j < 3; ++j) l[j] -= ln * w.normal[j];
    w.l_axis = unit(l);
    const auto& n = w.normal;
    w.m_axis = {n[1] * w.l_axis[2] - n[2] * w.l_axis[1], n[2] * w.l_axis[0] - n[0] * w.l_axis[2],
                n[0] * w.l_axis[1] - n[1] * w.l_axis[0]};
    w.len_l = len_l;
    w.len_m = len_m;
}

void assign_wall_nodes(RigidWall& w, std::span<const index_t> candidates, std::span<const index_t> exempt,
                       std::span<const index_t> body_of_node, real_t rwpnal) {
    std::vector<index_t> ex(exempt.begin(), exempt.end());
    std::sort(ex.begin(), ex.end());
    w.nodes.clear();
    w.penalty_nodes.clear();
    for (index_t n : candidates) {
        if (std::binary_search(ex.begin(), ex.end(), n)) continue;
        const bool rigid = !body_of_node.empty() && body_of_node[us(n)] != k_no_index;
        if (!rigid) w.nodes.push_back(n);
        else if (rwpnal > 0) w.penalty_nodes.push_back(n);
    }
    for (auto* list : {&w.nodes, &w.penalty_nodes}) {
        std::sort(list->begin(), list->end());
        list->erase(std::unique(list->begin(), list->end()), list->end());
    }
    if (rwpnal > 0) w.penalty_scale *= rwpnal;
}

void initialise_rigid_wall_state(std::span<const RigidWall> walls, RigidWallState& st) {
    st = RigidWallState{};
    st.constraint_force.assign(walls.size(), {});
    st.penalty_force.assign(walls.size(), {});
    st.wall_energy.assign(walls.size(), 0.0);
    for (const RigidWall& w : walls) {
        st.tangential.emplace_back(3 * w.penalty_nodes.size(), 0.0);
        st.penalty_prev.emplace_back(3 * w.penalty_nodes.size(), 0.0);
    }
}

void prepare_rigid_wall_workspace(std::span<const RigidWall> walls, RigidWallWorkspace& ws) {
    ws = RigidWallWorkspace{};
    for (const RigidWall& w : walls) {
        ws.scratch.emplace_back(4 * w.nodes.size(), 0.0);
        ws.pscratch.emplace_back(3 * w.penalty_nodes.size(), 0.0);
    }
}

void apply_rigid_walls(std::span<const RigidWall> walls, RigidWallState& st, RigidWallWorkspace& ws,
                       const real_t* x, real_t* v, const real_t* mass, real_t time, real_t dt, real_t dt_mid,
                       const real_t* a) {
    if (!(dt > 0)) return;
    for (std::size_t iw = 0; iw < walls.size(); ++iw) {
        const RigidWall& w = walls[iw];
        st.constraint_force[iw] = {};
        if (time < w.birth || time > w.death) continue;
        real_t* out = ws.scratch[iw].data();
        const index_t n = static_cast<index_t>(w.nodes.size());
#pragma omp parallel for schedule(static) if (n > 4096)
        for (index_t k = 0; k < n; ++k) {
            const std::size_t node = us(w.nodes[us(k)]);
            constrain_node(w, &x[3 * node], &v[3 * node], mass[node], dt, a != nullptr ? &a[3 * node] : nullptr, dt_mid,
                           &out[4 * us(k)]);
        }
        // Ordered sums: thread-count independent.
        std::array<real_t, 3> impulse{};
        real_t removed = 0;
        for (index_t k = 0; k < n; ++k) {
            for (std::size_t j = 0; j < 3; ++j) impulse[j] += out[4 * us(k) + j];
            removed += out[4 * us(k) + 3];
        }
        st.energy += removed;
        st.wall_energy[iw] += removed;
        for (std::size_t j = 0; j < 3; ++j) st.constraint_force[iw][j] = dt_mid > 0 ? impulse[j] / dt_mid : 0;
    }
}

void compute_rigid_wall_penalty(std::span<const RigidWall> walls, RigidWallState& st, RigidWallWorkspace& ws,
                                const real_t* x, const real_t* v, const real_t* mass, real_t time,
                                real_t dt, real_t* f_con) {
    FrictionLaw law;
    for (std::size_t iw = 0; iw < walls.size(); ++iw) {
        const RigidWall& w = walls[iw];
        st.penalty_force[iw] = {};
        const index_t n = static_cast<index_t>(w.penalty_nodes.size());
        if (n == 0 || !(dt > 0)) continue;
        const bool alive = time >= w.birth && time <= w.death;
        law.fs = law.fd = w.friction >= 1 ? 1e20 : w.friction;
        real_t* out = ws.pscratch[iw].data();
        real_t* hist = st.tangential[iw].data();
#pragma omp parallel for schedule(static) if (n > 4096)
        for (index_t k = 0; k < n; ++k) {
            const std::size_t node = us(w.penalty_nodes[us(k)]);
            real_t* f = &out[3 * us(k)];
            real_t* t = &hist[3 * us(k)];
            f[0] = f[1] = f[2] = 0;
            real_t d = 0;
            if (!alive || !in_front(w, &x[3 * node], d) || !(d < 0)) {
                t[0] = t[1] = t[2] = 0;
                continue;
            }
            const real_t k_pen = 0.5 * w.penalty_scale * mass[node] / (dt * dt);
            const real_t fn = -k_pen * d;
            if (law.fs > 0) update_friction(law, w.normal.data(), k_pen, &v[3 * node], dt, fn, 0, t);
            for (std::size_t j = 0; j < 3; ++j) f[j] = fn * w.normal[j] + (law.fs > 0 ? t[j] : 0.0);
        }
        real_t work = 0;
        real_t* prev = st.penalty_prev[iw].data();
        for (index_t k = 0; k < n; ++k) {
            const std::size_t node = us(w.penalty_nodes[us(k)]);
            for (std::size_t j = 0; j < 3; ++j) {
                const real_t fj = out[3 * us(k) + j];
                work += 0.5 * (prev[3 * us(k) + j] + fj) * dt * v[3 * node + j];
                prev[3 * us(k) + j] = fj;
                f_con[3 * node + j] += fj;
                st.penalty_force[iw][j] += fj;
            }
        }
        st.energy -= work;
        st.wall_energy[iw] -= work;
    }
}

std::array<real_t, 3> rigid_wall_force(const RigidWallState& st, std::size_t w) {
    return {st.constraint_force[w][0] + st.penalty_force[w][0], st.constraint_force[w][1] + st.penalty_force[w][1],
            st.constraint_force[w][2] + st.penalty_force[w][2]};
}

}  // namespace myodyn::contact
