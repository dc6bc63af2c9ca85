// Where element type and material law meet: per-block set-up (reference geometry, mass, history)
// and the force kernel of each (element type, law) pair. Dispatch happens once per task of up to
// 2048 elements, never per element.
#pragma once

#include <span>

#include "core/model.hpp"
#include "core/state.hpp"
#include "element/kernel.hpp"

namespace myodyn::solver {

// Whether a block's kernel does hourglass work: hex8 (and degenerate) ELFORM 1 of a deformable part,
// whatever its IHQ and QM. Exactly these blocks keep BlockState::hourglass_energy and get the VTU
// cell array hourglass_energy_density.
bool has_hourglass_control(const Model& m, const ElementBlock& b);

// Density used for the lumped mass of a law (for *MAT_156: RO/SNO).
real_t material_density(const MaterialLaw& law);

// Reference geometry, element masses, history; adds the block's lumped mass to node_mass.
// Throws InputError for an element/material combination that cannot run.
void initialise_block(const Model& m, index_t block, State& s, std::span<real_t> node_mass);

// Builds the runtime laws that hold pointers into the Model (muscle curves) for ws.
void prepare_runtime_laws(const Model& m, Workspace& ws);

// tet4 ELFORM 13 (element/tet4_nodal_pressure.hpp), around the task loop of compute_task_forces:
// nodal_pressure_volumes before it (element volumes at x(n+1) -> nodal volume ratios ws.node_j;
// records an inverted element in s.diag), nodal_pressure_forces after it and before the corner
// gather (nodal pressures -> pressure corner forces; adds the pressure work to ws.task_internal
// and failures to ws.task_diag). Both do nothing without ELFORM 13 blocks.
void nodal_pressure_volumes(const Model& m, State& s, Workspace& ws, const element::StepInput& in);
void nodal_pressure_forces(const Model& m, State& s, Workspace& ws, const element::StepInput& in);

// Element forces of one task at t(n+1).
element::RangeResult compute_task_forces(const Model& m, State& s, Workspace& ws, const ElementTask& t,
                                         const element::StepInput& in);

}  // namespace myodyn::solver
