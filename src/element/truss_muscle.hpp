// Truss (ELFORM 3) carrying the *MAT_156 Hill muscle: axial force along the current axis from the
// law, with the stable step of the two-node spring-damper built from the NODAL masses (a muscle
// truss has almost no mass of its own - RO 1e-9 in human body models - but moves the tissue
// nodes it shares): reduced mass m1 m2/(m1 + m2), omega = sqrt(k/mu), dt = (2/omega)(sqrt(1 + xi^2) - xi).
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"
#include "element/kernel.hpp"
#include "material/muscle_mat156.hpp"

namespace myodyn::element {

struct MuscleStepInput {
    const real_t* node_mass;  // (n_nodes) lumped nodal mass
    real_t time;              // t(n+1)
    // Implicit dampers (solver/muscle_damping.hpp), per element of the block; null: all explicit.
    const unsigned char* implicit = nullptr;   // 1 = the damper is implicit: DMP leaves the stable step
};

// Per-element muscle output kept in BlockState (n_elements x k_muscle_fields):
// length, activation, f_length, strain_rate, passive_force, damping_force, active_force, total_force.
inline constexpr int k_muscle_fields = 8;

RangeResult truss_muscle_forces(const ElementBlock& block, const material::Mat156& law, real_t area,
                                BlockState& bs, std::vector<material::Mat156::State>& states,
                                const StepInput& in, const MuscleStepInput& mi, index_t e0, index_t e1,
                                real_t* corner_force, real_t* elem_dt);

}  // namespace myodyn::element
