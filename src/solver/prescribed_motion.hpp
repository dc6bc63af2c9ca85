// *BOUNDARY_PRESCRIBED_MOTION_NODE / _SET in the explicit step (Model::prescribed_motions).
//
// Over the step t(n) -> t(n+1) (dt = dt(n+1/2)), a motion is active while BIRTH <= t <= DEATH
// (t(n+1/2) for the velocity, t(n+1) for the reaction); c = SF * curve:
//   VAD 0 velocity      v(n+1/2) = c(t(n+1/2))
//   VAD 1 acceleration  a(n) = c(t(n)) (set at the end of the previous cycle), so the ordinary
//                       update v(n+1/2) = v(n-1/2) + dt a(n) applies it
//   VAD 2 displacement  v(n+1/2) = (c(t(n+1)) - c(t(n))) / dt: the node follows the CHANGE of the
//                       curve, so a curve that does not start at 0 does not make it jump (LS-DYNA
//                       applies displacement curves from t = 0 this way; the MAT_156 benchmark
//                       decks prescribe absolute coordinates and rely on it)
// Reaction at t(n+1), reported with the SPC reactions (spcforc): the force the motion exerts,
//   R = m a_p - (f_ext - f_int + f_contact),  a_p = the prescribed acceleration: c (VAD 1), the
//   backward difference of the prescribed velocities of the last two steps (VAD 0, VAD 2; zero on
//   straight pieces of a piecewise-linear curve, a kink shows one step late).
// Work of the motion (added to the external work) by the trapezoidal rule,
//   W += (R(n) + R(n+1))/2 * dt * v(n+1/2), accumulated half before and half after the step.
// A prescribed dof that also has an SPC is driven by the motion (the resolver clears the SPC).
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace myodyn::solver {

// After the SPCs are applied to v(n+1/2), before update_positions (s.time = t(n)).
void apply_prescribed_velocities(const Model& m, State& s, real_t dt);

// After compute_accelerations at t(n+1) = s.time (dt = the step just taken; 0 at set-up):
// prescribed accelerations, reactions, and the second half of the motion's work.
void apply_prescribed_reactions(const Model& m, State& s, real_t dt);

// The velocity apply_prescribed_velocities will give dof p at the next step of length dt from
// t = s.time, if p drives it then (VAD 0, 2); false for VAD 1 (its acceleration is s.a) and for
// an inactive motion. Used by the implicit muscle dampers (solver/muscle_damping.hpp).
bool next_prescribed_velocity(const Model& m, const PrescribedMotion& p, real_t t, real_t dt, real_t& v);
bool prescribed_active(const PrescribedMotion& p, real_t t);

}  // namespace myodyn::solver
