// Rigid bodies (*MAT_RIGID parts, *CONSTRAINED_NODAL_RIGID_BODY, merged by
// *CONSTRAINED_RIGID_BODIES, with *CONSTRAINED_EXTRA_NODES slaved to them) and their 6-DOF
// integration, consistent with the central-difference step of the solver.
//
// Translation (central difference):  v(n+1/2) = v(n-1/2) + dt(n) F(n) / M,  x(n+1) = x(n) + dt v(n+1/2)
// Rotation: the spatial angular momentum L about the centre of mass is kicked like a velocity,
//   L(n+1/2) = L(n-1/2) + dt(n) M(n), and the orientation is drifted over dt(n+1/2) by the exact
//   flow of the free rigid body with that L, split into rotations about the three principal axes
//   (Strang splitting 1/2 1/2 1 1/2 1/2): each sub-flow R <- R exp(h Pi_i / J_i [e_i]x) is the
//   exact solution for the Hamiltonian Pi_i^2 / (2 J_i), with Pi = R^T L. The scheme is symplectic
//   and Lie-Poisson, keeps L exactly (round-off) without torque and the energy error bounded at
//   O((omega dt)^2) without drift (Dullweber, Leimkuhler & McLachlan, J. Chem. Phys. 107 (1997)
//   5840, "Symplectic splitting methods for rigid body molecular dynamics"; Touma & Wisdom,
//   Astron. J. 107 (1994) 1189). It is the explicit counterpart of the energy-momentum schemes of
//   Simo & Wong, IJNME 31 (1991) 19-52, with which it shares the body-frame momentum update.
//   Orientation is a unit quaternion (body principal frame -> global), normalised every step.
// With a rotation fixed (CON2) or prescribed, omega = R J^-1 R^T L is constrained component-wise
// in global axes, L is recomputed from it and R <- exp(dt [omega]x) R (exact for one free axis).
// Member nodes follow exactly: x_i = x_c + R b_i, v_i = (x_i(n+1) - x_i(n)) / dt (secant velocity,
// so that x(n+1) = x(n) + dt v(n+1/2) holds for every node as in the rest of the mesh).
// LS-DYNA Theory Manual, "Rigid Body Dynamics" chapter, describes the same data (mass, inertia from
// the elements, constraints in global axes, nodal forces summed into resultant force and moment).
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "core/curve.hpp"
#include "core/error.hpp"
#include "core/types.hpp"
#include "rigid/mass_properties.hpp"

namespace myodyn::rigid {

using Quat = std::array<real_t, 4>;  // w x y z

// *BOUNDARY_PRESCRIBED_MOTION_RIGID on one global dof of a body.
struct RigidMotion {
    index_t body = k_no_index;
    int dof = 0;                  // 0 1 2: translation x y z; 3 4 5: rotation about global x y z
    int vad = 0;                  // 0 velocity, 1 acceleration, 2 displacement (LS-DYNA VAD)
    index_t curve = k_no_index;   // index into the model's curves
    real_t scale = 1;             // SF
    real_t birth = 0, death = 1e28;
};

struct RigidBody {
    id_t id = 0;                       // master part id (or the nodal rigid body's PID)
    std::vector<id_t> merged_ids;      // parts merged into it (*CONSTRAINED_RIGID_BODIES)
    real_t mass = 0;
    Vec3 com0{};                       // centre of mass at t = 0
    Vec3 moments{};                    // principal moments of inertia J1 J2 J3 about the centre of mass
    Quat q0{1, 0, 0, 0};               // principal frame -> global at t = 0
    index_t first_member = 0;          // this body's members: RigidSystem::members[first .. first + n)
    index_t n_members = 0;
    std::array<bool, 3> fix_translation{};  // CON1, global axes
    std::array<bool, 3> fix_rotation{};     // CON2, global axes
    Vec3 v0{};                         // initial velocity of the centre of mass
    Vec3 w0{};                         // initial angular velocity (global)
    SourceLoc loc;
};

// A node slaved to a body by *CONSTRAINED_EXTRA_NODES, as the deck gave it (io::write_deck).
struct ExtraNodeRecord {
    id_t pid = 0;           // the part the card named (a merged part keeps its own id)
    index_t node = k_no_index;
    bool add_mass = true;   // its nodal mass joined the body (false: IFLAG 0 on a *PART_INERTIA body)
};

// A *CONSTRAINED_NODAL_RIGID_BODY as the deck gave it (io::write_deck).
struct NodalRigidBodyRecord {
    id_t pid = 0;
    std::vector<index_t> nodes;  // the node set, ascending
};

struct RigidSystem {
    std::vector<RigidBody> bodies;
    std::vector<index_t> members;        // (n_members) node indices, body by body, ascending in a body
    std::vector<real_t> body_coords;     // (n_members x 3) member position in the principal frame, from the com
    std::vector<index_t> body_of_node;   // (n_nodes) owning body, or k_no_index
    std::vector<RigidMotion> motions;    // prescribed motions
    // The cards the bodies were built from that the parts and materials do not hold, in the order
    // they were applied (the mass sums depend on it): written back by io::write_deck.
    std::vector<ExtraNodeRecord> extra_nodes;
    std::vector<NodalRigidBodyRecord> nodal_bodies;
    bool empty() const { return bodies.empty(); }
};

struct RigidBodyState {
    Vec3 x{};       // centre of mass at n
    Quat q{1, 0, 0, 0};  // orientation at n (principal frame -> global)
    Vec3 v{};       // velocity of the centre of mass at n-1/2 (n+1/2 after advance_rigid_bodies)
    Vec3 L{};       // spatial angular momentum about the com, same time level as v
    Vec3 force{};   // resultant force at n (nodal forces + body loads)
    Vec3 moment{};  // resultant moment about the com at n
    Vec3 body_force{};  // body-load part of `force` (for the external work)
};

struct RigidState {
    std::vector<RigidBodyState> bodies;
    real_t external_work = 0;  // work of the body loads on rigid bodies so far
};

// Scratch for the ordered partial sums of the member-force gather.
struct RigidWorkspace {
    std::vector<std::array<real_t, 6>> partial;  // (n_chunks) F and M per fixed member chunk
};

// Fixed translations or rotations of a MAT_RIGID CON1 / CON2 code: 0 none, 1 x, 2 y, 3 z,
// 4 x and y, 5 y and z, 6 z and x, 7 all. Throws std::out_of_range for other codes.
std::array<bool, 3> constraint_axes(int code);

// *PART_INERTIA: mass properties given instead of computed from the elements.
struct InertiaOverride {
    real_t mass = 0;      // TM
    Vec3 com{};           // XC YC ZC (or NODEID's position)
    Sym3 inertia{};       // IXX IYY IZZ IXY IYZ IXZ as a tensor: xx yy zz xy yz zx (global axes)
    bool has_velocity = false;
    Vec3 v{}, w{};        // VTX VTY VTZ, VRX VRY VRZ
};

// Collects bodies while a deck is compiled; build() resolves merges and computes the frames.
class RigidSystemBuilder {
public:
    explicit RigidSystemBuilder(std::span<const real_t> x0);  // (n_nodes x 3) reference coordinates

    // A new body: a *MAT_RIGID part or a *CONSTRAINED_NODAL_RIGID_BODY. Returns its index.
    index_t add_body(id_t id, const SourceLoc& loc = {});
    index_t find_body(id_t id) const;  // k_no_index if none
    index_t n_bodies() const { return static_cast<index_t>(bodies_.size()); }

    // Elements of a rigid part: their mass and inertia join the body, their nodes become members.
    void add_tet4(index_t body, const index_t nodes[4], real_t density);
    void add_hex8(index_t body, const index_t nodes[8], real_t density);
    void add_truss(index_t body, const index_t nodes[2], real_t density, real_t area);
    void add_shell(index_t body, const index_t* nodes, int n_nodes, real_t density, real_t thickness);
    // A node slaved to the body (*CONSTRAINED_EXTRA_NODES, nodal rigid body): its lumped mass joins
    // the body, except for a *PART_INERTIA body with IFLAG 0 (add_mass = false).
    void add_extra_node(index_t body, index_t node, real_t nodal_mass, bool add_mass = true);
    void set_inertia(index_t body, const InertiaOverride& inertia);
    void set_constraints(index_t body, std::array<bool, 3> translation, std::array<bool, 3> rotation);
    void set_initial_velocity(index_t body, const Vec3& v, const Vec3& w);
    // *CONSTRAINED_RIGID_BODIES: `constrained` becomes part of `lead` (chains allowed).
    void merge(index_t lead, index_t constrained, const SourceLoc& loc = {});
    void add_motion(const RigidMotion& motion);

    // Bodies without an explicit initial velocity take the least-squares rigid motion of the
    // nodal initial velocities v0 (n_nodes x 3) weighted by nodal_mass (n_nodes; empty = equal
    // weights). Throws InputError for a node in two bodies, a body without mass, or a
    // non-positive-definite *PART_INERTIA tensor.
    RigidSystem build(std::span<const real_t> v0, std::span<const real_t> nodal_mass) const;

private:
    struct Pending {
        id_t id = 0;
        SourceLoc loc;
        MassAccumulator elements;
        MassAccumulator extra;       // extra-node masses
        bool has_override = false;
        InertiaOverride override_props;
        std::vector<index_t> nodes;
        std::array<bool, 3> fix_t{}, fix_r{};
        bool has_velocity = false;
        Vec3 v{}, w{};
        index_t merged_into = k_no_index;
    };
    void add_nodes(index_t body, const index_t* nodes, int n);
    index_t root(index_t body) const;
    std::vector<MassAccumulator> root_masses(const std::vector<index_t>& new_index, RigidSystem& sys,
                                             std::vector<std::vector<index_t>>& nodes) const;
    void finish_body(RigidSystem& sys, std::size_t r, std::vector<index_t>& list, const MassAccumulator& acc) const;

    std::span<const real_t> x0_;
    std::vector<Pending> bodies_;
    std::vector<RigidMotion> motions_;
};

// Sets the state at t = 0 and moves member nodes onto the body: x_i = x_c + R b_i,
// v_i = v + omega x r_i. x, v: (n_nodes x 3).
void initialise_rigid_state(const RigidSystem& sys, RigidState& st, real_t* x, real_t* v);
void prepare_rigid_workspace(const RigidSystem& sys, RigidWorkspace& ws);

// Phase update_positions: kicks momenta with the loads at n, applies constraints and prescribed
// motion, drifts the bodies over dt and overwrites the member nodes' x (n+1) and v (n+1/2). On
// entry x holds the members at x(n) (the solver takes back its nodal drift for them first). time = t(n), dt_mid = (dt(n-1/2) + dt(n+1/2)) / 2, dt = dt(n+1/2).
void advance_rigid_bodies(const RigidSystem& sys, RigidState& st, std::span<const Curve> curves,
                          real_t time, real_t dt_mid, real_t dt, real_t* x, real_t* v);

// Phase update_rigid_bodies, after all nodal forces at n+1 are known: F = sum_i (f_ext - f_int +
// f_con)_i + M g, moment about the com; summed in a fixed member order (thread-count independent).
// f_con may be null. body_acc: body-load acceleration (*LOAD_BODY) at t(n+1), applied to the
// body mass; the solver must not apply it to member nodes. Returns the body-load work over the
// step (trapezoidal), also added to st.external_work.
real_t gather_rigid_loads(const RigidSystem& sys, RigidState& st, RigidWorkspace& ws, const real_t* x,
                          const real_t* f_ext, const real_t* f_int, const real_t* f_con,
                          const Vec3& body_acc, real_t dt);

// After compute_accelerations: member accelerations a_i = A + alpha x r + omega x (omega x r)
// for output (their value is not used by the integration).
void set_member_accelerations(const RigidSystem& sys, const RigidState& st, real_t* a);

// Kinetic energy at n+1 from the half-step momenta and the loads at n+1 (half_dt = dt(n+1/2)/2):
// 1/2 M |v|^2 + 1/2 sum_i Pi_i^2 / J_i, Pi = R^T L.
real_t rigid_kinetic_energy(const RigidSystem& sys, const RigidState& st, real_t half_dt);
real_t body_kinetic_energy(const RigidBody& b, const RigidBodyState& s, real_t half_dt);

// Angular velocity (global) of a body: omega = R J^-1 R^T L.
Vec3 angular_velocity(const RigidBody& b, const RigidBodyState& s);
// Rotation matrix (row-major 3x3) of a quaternion.
std::array<real_t, 9> rotation_matrix(const Quat& q);

}  // namespace myodyn::rigid
