// The State: everything that changes during a run. A restart serialises exactly this.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "material/muscle_mat156.hpp"
#include "core/types.hpp"

namespace myodyn {

namespace solver { class FunctionDrives; class MuscleDamping; }  // solver/function_drives.hpp, muscle_damping.hpp

struct Energies {
    real_t kinetic = 0;
    real_t internal = 0;
    real_t hourglass = 0;
    real_t contact = 0;
    real_t external_work = 0;
    real_t damping = 0;        // bulk viscosity (and later mass/stiffness damping) dissipation
    real_t total = 0;          // kinetic + internal + hourglass + contact + damping
    real_t initial_total = 0;  // total at t = 0
    real_t energy_ratio = 1;   // total / (initial_total + external_work)
    real_t added_mass = 0;     // mass added by mass scaling

    // |total - (initial + external work)| relative to the energies in play. Unlike the energy
    // ratio it stays meaningful when active muscles do work (internal energy can then be
    // negative and the ratio's reference near zero).
    real_t balance_error() const {
        const real_t scale = kinetic + (internal < 0 ? -internal : internal) + hourglass +
                             (contact < 0 ? -contact : contact) + damping +
                             (external_work < 0 ? -external_work : external_work) + initial_total;
        const real_t diff = total - initial_total - external_work;
        return scale > 0 ? (diff < 0 ? -diff : diff) / scale : 0.0;
    }
};

enum class Failure { none, negative_volume, not_finite, dt_too_small };

const char* to_string(Failure f);

// First element that went wrong in a cycle; the driver turns it into a message.
struct Diagnostics {
    Failure failure = Failure::none;
    index_t block = k_no_index;
    index_t element = k_no_index;  // index inside the block
    real_t value = 0;              // volume, dt ... at the failure
};

// Per-block element history.
struct BlockState {
    std::vector<real_t> stress;       // solids: (n_elements x 6) Cauchy xx yy zz xy yz zx; trusses: (n_elements) axial force
    std::vector<real_t> bulk_q;       // solids: (n_elements) bulk-viscosity pressure at n
    std::vector<real_t> grad0;        // total-Lagrangian tets: (n_elements x 4 x 3) reference dN/dX
    std::vector<real_t> history;      // (n_elements x law history size) material history (Prony)
    std::vector<real_t> muscle;       // *MAT_156 trusses: (n_elements x 8) length, activation,
                                      // f_length, strain_rate, passive, damping, active, total force
    std::vector<material::Mat156::State> muscle_state;  // *MAT_156 trusses: (n_elements)
    std::vector<real_t> reference;    // (n_elements) reference volume (solids) or length (trusses)
    std::vector<real_t> mass;         // (n_elements) physical element mass
    std::vector<real_t> added_mass;   // (n_elements) mass added by mass scaling
    std::vector<real_t> hourglass;    // hypoelastic hex8 ELFORM 1, IHQ 4/5: (n_elements x 4 x 3) hourglass force Q
    std::vector<real_t> hourglass_energy;  // hex8 ELFORM 1 (hourglass control): (n_elements) hourglass work since
                                           // t = 0; its sum is Energies::hourglass (round-off). Empty elsewhere.
    std::vector<real_t> point_stress; // hex8 ELFORM 2: (n_elements x 8 x 6) Cauchy stress per Gauss point
};

struct State {
    real_t time = 0;
    real_t dt = 0;            // dt(n+1/2): the step from the current time to the next
    real_t dt_prev = 0;       // dt(n-1/2): the step that led to the current time
    real_t dt_first = 0;      // first step, the reference for DTMIN
    std::int64_t cycle = 0;

    std::vector<real_t> x;    // (n_nodes x 3) current position
    std::vector<real_t> v;    // (n_nodes x 3) velocity at n+1/2 (after update_velocities)
    std::vector<real_t> a;    // (n_nodes x 3) acceleration at n
    std::vector<real_t> f_int;  // (n_nodes x 3) internal force at n
    std::vector<real_t> f_ext;  // (n_nodes x 3) external force at n
    std::vector<real_t> f_reaction;  // (n_nodes x 3) force exerted by SPCs at n
    std::vector<real_t> mass;   // (n_nodes) lumped mass including added mass
    std::vector<real_t> base_mass;  // (n_nodes) lumped physical mass

    std::vector<BlockState> blocks;
    rigid::RigidState rigid;          // rigid bodies: com, orientation, momenta, resultants
    contact::ContactState contact;    // penalty contact: friction history, energy, resultants
    contact::RigidWallState walls;    // rigid walls: forces, friction history, energy
    std::vector<real_t> f_contact;    // (n_nodes x 3) contact and rigid-wall penalty force at n
    std::vector<real_t> function_locals;  // (io::FunctionRuntime::slot_count) persistent *DEFINE_FUNCTION locals
    Energies energy;
    Diagnostics diag;
};

// A slice of one element block: the unit of parallel work and of deterministic reduction.
struct ElementTask {
    index_t block = 0;
    index_t first = 0;  // first element in the block
    index_t last = 0;   // one past the last element
};

// Preallocated scratch: nothing is allocated inside the step.
struct Workspace {
    std::vector<ElementTask> tasks;      // (n_tasks) fixed partition of all elements
    std::vector<real_t> corner_force;    // (n_corners x 3) element corner forces before the gather
    std::vector<std::vector<real_t>> elem_dt;  // per block: (n_elements) stable dt per element
    std::vector<real_t> task_internal;   // (n_tasks) stress work of the task this cycle
    std::vector<real_t> task_damping;    // (n_tasks) bulk-viscosity work of the task this cycle
    std::vector<real_t> task_hourglass;  // (n_tasks) hourglass work of the task this cycle
    // tet4 ELFORM 13 (element/tet4_nodal_pressure.hpp); empty without such blocks.
    std::vector<real_t> corner_value;    // (n_corners) v_e/4, then V0_e p_e/4
    std::vector<real_t> node_ref_volume; // (n_nodes) V0_b of the ELFORM 13 elements at the node
    std::vector<real_t> node_j;          // (n_nodes) nodal volume ratio J_b
    std::vector<real_t> node_p;          // (n_nodes) nodal pressure P_b
    std::vector<real_t> task_dt;         // (n_tasks) minimum element dt of the task
    std::vector<Diagnostics> task_diag;  // (n_tasks) first failure of the task
    std::vector<real_t> f_ext_new;       // (n_nodes x 3) external force being assembled
    std::vector<real_t> node_partial;    // (n_node_chunks) partial sums over nodes
    std::vector<real_t> corner_mass;     // (n_corners) added mass per corner (mass scaling)
    std::vector<std::optional<material::Mat156>> muscle_laws;  // (n_blocks) runtime *MAT_156 laws
    std::shared_ptr<solver::FunctionDrives> function_drives;  // curve functions evaluated once per cycle (ALM)
    std::shared_ptr<solver::MuscleDamping> muscle_damping;    // implicit *MAT_156 dampers; null without
    rigid::RigidWorkspace rigid;         // rigid-body load gather
    contact::ContactWorkspace contact;   // contact search grids and narrow-phase results
    contact::RigidWallWorkspace walls;   // rigid-wall scratch
    real_t end_time = 0;                 // the run's end time (dt is snapped to it)
    int threads = 0;
};

}  // namespace myodyn
