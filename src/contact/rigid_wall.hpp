// *RIGIDWALL_PLANAR (infinite, _FINITE), stationary, with Coulomb friction FRIC.
//
// Deformable nodes: the constraint method of LS-DYNA (Theory Manual, "Rigid Walls"; Hallquist's
// DYNA3D manual): in apply_kinematic_conditions, after the velocity kick, a node whose predicted
// position x(n) + dt v(n+1/2) would lie behind the wall has its normal velocity replaced so that it
// lands on the wall, v_n = -d(n) / dt; friction (0 < FRIC < 1) reduces the tangential velocity by
// at most FRIC times the normal velocity change (|dv_t| <= FRIC dv_n: Coulomb on the impulses),
// FRIC = 1 stops the tangential motion. Wall force on the structure = m dv / dt(n) (the momentum
// change over the kick interval dt(n) = (dt(n-1/2) + dt(n+1/2)) / 2). The wall energy is minus the
// work of the impulses m (v' - v) over the node's mean velocity at t(n), (v(n-1/2) + v') / 2: the
// kinetic energy of a landing node, the friction work of a sliding one, nothing for a node held
// still on the wall (the half-step kinetic energy of its kick, 1/2 m |dt a|^2 a step, is not a loss).
//
// Rigid-body member nodes: penalty (LS-DYNA RWPNAL > 0; with RWPNAL = 0 LS-DYNA ignores them):
// a node behind the wall by p gets f = k p n, k = 0.5 RWPNAL m_i / dt^2 (soft-constraint stiffness
// from the nodal mass; the rigid body, of mass M >= sum m_i, then has omega dt <= sqrt(RWPNAL/2)),
// friction by the elastic-slip return mapping of friction.hpp with mu = FRIC (FRIC = 1: no slip).
// These forces enter f_con in compute_contact_forces and reach the body through its gather.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace myodyn::contact {

struct RigidWall {
    id_t id = 0;
    std::vector<index_t> nodes;          // (n_wall_nodes) constrained nodes (deformable), ascending
    std::vector<index_t> penalty_nodes;  // (n_penalty_nodes) rigid-body nodes, ascending
    std::array<real_t, 3> tail{};        // a point on the wall (XT YT ZT)
    std::array<real_t, 3> normal{};      // unit normal, tail -> head (the side nodes stay on)
    bool finite = false;                 // _FINITE: 0 <= (x - tail).l <= len_l, 0 <= (x - tail).m <= len_m
    std::array<real_t, 3> l_axis{}, m_axis{};  // unit edge directions, m = n x l
    real_t len_l = 0, len_m = 0;
    real_t friction = 0;                 // FRIC: 0 frictionless, 1 no sliding, else Coulomb mu
    real_t birth = 0, death = 1e20;
    real_t penalty_scale = 1;            // RWPNAL * RWKSF for penalty nodes
    real_t behind_tolerance = 0;         // a node more than this behind the wall is on the other side
    // As the deck gave them (io::write_deck): the head points of the normal and of the edge l,
    // and RWKSF (penalty_scale = RWKSF * RWPNAL once rigid-body nodes are assigned).
    std::array<real_t, 3> head{}, l_head{};
    real_t rwksf = 1;
};

// A wall from the card values: tail, head (normal direction) and, for _FINITE, the head of the
// edge vector l and the lengths. `length_scale` (e.g. the model's bounding-box diagonal) sets the
// behind-the-wall tolerance (1e-6 of it).
RigidWall make_planar_wall(id_t id, const std::array<real_t, 3>& tail, const std::array<real_t, 3>& head,
                           real_t friction, real_t length_scale);
void make_finite(RigidWall& w, const std::array<real_t, 3>& l_head, real_t len_l, real_t len_m);

// Splits `candidates` (NSID nodes, or all nodes) minus `exempt` (NSIDEX) into constrained nodes and,
// when rwpnal > 0, penalty nodes of rigid bodies (body_of_node (n_nodes) from rigid::RigidSystem;
// empty = no rigid bodies). With rwpnal = 0 rigid-body nodes are left out, as in LS-DYNA.
void assign_wall_nodes(RigidWall& w, std::span<const index_t> candidates, std::span<const index_t> exempt,
                       std::span<const index_t> body_of_node, real_t rwpnal);

struct RigidWallState {
    std::vector<std::array<real_t, 3>> constraint_force;  // (n_walls) force on the structure, last kick
    std::vector<std::array<real_t, 3>> penalty_force;     // (n_walls) penalty force on the structure
    std::vector<std::vector<real_t>> tangential;          // per wall: (n_penalty_nodes x 3) friction history
    std::vector<std::vector<real_t>> penalty_prev;        // per wall: (n_penalty_nodes x 3) force at n
    real_t energy = 0;  // kinetic energy removed by the constraint + work absorbed by penalty walls
    std::vector<real_t> wall_energy;  // (n_walls) the same per wall; energy is their sum
};

struct RigidWallWorkspace {
    std::vector<std::vector<real_t>> scratch;  // per wall: (n_wall_nodes x 4) impulse m dv, energy
    std::vector<std::vector<real_t>> pscratch; // per wall: (n_penalty_nodes x 3) penalty force
};

void initialise_rigid_wall_state(std::span<const RigidWall> walls, RigidWallState& st);
void prepare_rigid_wall_workspace(std::span<const RigidWall> walls, RigidWallWorkspace& ws);

// Phase apply_kinematic_conditions, after update_velocities and before update_positions:
// x = x(n), v = v(n+1/2) (modified), time = t(n), dt = dt(n+1/2), dt_mid = (dt(n-1/2) + dt(n+1/2))/2,
// a = a(n) (n_nodes x 3; the energy is then the work of the wall's impulses, see rigid_wall.cpp;
// null: the half-step kinetic energy removed).
void apply_rigid_walls(std::span<const RigidWall> walls, RigidWallState& st, RigidWallWorkspace& ws,
                       const real_t* x, real_t* v, const real_t* mass, real_t time, real_t dt, real_t dt_mid,
                       const real_t* a = nullptr);

// Phase compute_contact_forces, for the penalty nodes: x = x(n+1), v = v(n+1/2), dt = dt(n+1/2).
// Adds to f_con (n_nodes x 3).
void compute_rigid_wall_penalty(std::span<const RigidWall> walls, RigidWallState& st, RigidWallWorkspace& ws,
                                const real_t* x, const real_t* v, const real_t* mass, real_t time,
                                real_t dt, real_t* f_con);

// Total force of wall w on the structure (rwforc): constraint + penalty.
std::array<real_t, 3> rigid_wall_force(const RigidWallState& st, std::size_t w);

}  // namespace myodyn::contact
