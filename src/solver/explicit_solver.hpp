// Explicit central-difference time integration (DESIGN.md section 3). One cycle, in order:
//   update_velocities          v(n+1/2) = v(n-1/2) + (dt(n-1/2) + dt(n+1/2))/2 * a(n)
//   apply_kinematic_conditions v_i(n+1/2) = 0 on constrained dofs; rigid walls stop the
//                              deformable nodes that would cross them
//   update_positions           x(n+1) = x(n) + dt(n+1/2) * v(n+1/2); rigid bodies kick their
//                              momenta with the loads at n, drift, and place their members
//   compute_element_forces     f_int(n+1) = sum over blocks of element corner forces (gathered)
//   compute_contact_forces     f_contact(n+1): penalty contact, rigid-wall penalty nodes
//   compute_external_forces    f_ext(n+1) = body loads + nodal loads at t(n+1)
//   update_rigid_bodies        resultant force and moment of each rigid body at n+1
//   compute_accelerations      a(n+1) = (f_ext - f_int + f_contact) / m, reactions on constrained dofs
//   compute_stable_dt          dt(n+3/2) = TSSFAC * min element dt (mass scaling, LCTM, end time)
//   record                     energies, diagnostics
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"
#include "solver/observer.hpp"

namespace myodyn::solver {

struct RunOptions {
    int threads = 0;          // 0: OpenMP default
    real_t end_time = -1;     // overrides *CONTROL_TERMINATION ENDTIM when > 0
    bool resume = false;      // state already holds a run in progress (restart): do not initialise
};

struct RunResult {
    RunStatus status = RunStatus::normal;
    std::string message;      // for an unstable run: what, which element and part, when
    std::vector<std::string> warnings;  // set-up warnings (penalty contact stiffer than the step allows)
    std::int64_t cycles = 0;
    real_t end_time = 0;
    double wall_seconds = 0;
};

// Allocates and initialises the State (masses, initial velocities, forces and dt at t = 0) and
// the Workspace. Throws InputError for inverted or zero-size elements.
void initialise(const Model& model, State& state, Workspace& ws);

// Sizes the Workspace for the model (scratch only: a State restored from a checkpoint plus a
// fresh Workspace continue a run exactly). Called by initialise.
void prepare_workspace(const Model& model, Workspace& ws);

// Advances one cycle. On failure, state.diag names the element; state is otherwise consistent.
void advance_one_cycle(const Model& model, State& state, Workspace& ws);

// The compute_element_forces phase alone (internal forces, stress update, element dt) for a
// step dt that led to the current positions; exposed for benchmarks.
void compute_internal_forces(const Model& model, State& state, Workspace& ws, real_t dt);

// Runs to the end time or cycle, calling the observers; stops early for an unstable run.
RunResult run(const Model& model, State& state, Workspace& ws, std::span<Observer* const> observers,
              const RunOptions& options);

// The end time in force: options.end_time if set, else ENDTIM.
real_t effective_end_time(const Model& model, const RunOptions& options);

}  // namespace myodyn::solver
