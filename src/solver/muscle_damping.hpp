// Implicit dampers of the *MAT_156 trusses in the explicit step (IMEX: the dampers implicit,
// everything else explicit). docs/materials/mat156.md, "Implicit dampers", has the derivation.
//
// The damper part of a muscle force, F_d = A (PIS a f(lambda) g(eps_bar) + DMP eps_dot), has the
// tangent c = dF/d(dL/dt) = (A/l) (DMP + |PIS| a |f| |g'|/(SRM s)); near eps_dot = 0 the force-
// velocity curve is steep, and with the explicit step of the tissue (c dt / mu up to ~10^3) an
// explicit damper is unstable: it rings until g saturates, creating energy. Here the velocity
// update of the nodes of the damped trusses takes the damper force at the END velocity (backward
// Euler in the velocity, first order, L-stable):
//   M dv + dt_mid B^T (F(r0 + B dv) - F(r0)) = dt_mid M a,
// a the explicit acceleration (f_ext - f_int + f_contact)/m whose f_int holds the trusses' forces
// at the kernel's rate r0 (over the last step), B dv the change of each truss's length rate
// (e.(dv_b - dv_a), axis e at x(n+1)), F the muscle force at x(n+1) and activation a(n+1) as a
// function of the rate. F is monotone in the rate, so the system is the gradient of a convex
// function of dv: Newton's method (Jacobian M + dt_mid B^T diag(dF/dr) B, one sparse LDL^T per
// iteration, pattern and ordering analysed once; the fibres are chains, so the factor has almost
// no fill) with an exact line search along each Newton direction converges from any start, also
// where the force-velocity curve saturates (one linearised step overshoots there: a sigmoid
// defeats plain Newton, and the study's shortening runs chattered). A linear damper (DMP, or a
// straight SVR segment) converges in one step. The correction dF_e = F(r) - F(r0) is added to
// the truss force (so elout, spcforc and the energy see the force that was applied), to f_int
// and, at constrained or prescribed dofs (dv known), to the reaction.
//
// The force-velocity term is implicit only where it is a damper (PIS > 0, non-decreasing SVR);
// with PIS < 0 it is a source (the force grows with the rate it drives) and stays explicit, DMP
// implicit. Rigid walls act after this solve on its result, as on any velocity.
//
// Trusses with a node on a rigid body stay explicit (the body integrates its own momenta from
// resultants gathered before this solve); their DMP keeps limiting the stable step.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/model.hpp"
#include "core/state.hpp"
#include "element/truss_muscle.hpp"
#include "material/mat156_evaluator.hpp"

namespace myodyn::solver {

class MuscleDamping {
public:
    // nullptr when the model has no *MAT_156 truss that can be treated implicitly or the deck
    // asks for explicit dampers (ControlSettings::muscle_damping).
    static std::shared_ptr<MuscleDamping> create(const Model& m, const Workspace& ws);

    // Points the kernel's output at this block's arrays (tangents written, implicit flags read).
    void bind(index_t block, element::MuscleStepInput& mi);

    // After the accelerations a(n+1), the reactions and the next step are known (s.dt = dt(n+3/2),
    // s.dt_prev = dt(n+1/2)): corrects a, f_int, f_reaction, the truss forces and the energies.
    void apply(const Model& m, State& s, Workspace& ws);

    index_t implicit_trusses() const { return static_cast<index_t>(trusses_.size()); }
    // Newton iterations of the last apply (0: nothing to solve) and the most of any apply so far.
    int last_iterations() const { return last_iterations_; }
    int max_iterations() const { return max_iterations_; }

private:
    struct Truss {
        index_t block, element, task;
        index_t a, b;  // local node numbers
        index_t na, nb;  // global node numbers
    };
    struct BlockArrays {
        std::vector<real_t> tangent;          // (n_elements) c_e, written by the kernel
        std::vector<unsigned char> implicit;  // (n_elements) 1: in this solve
        real_t area = 0, dmp = 0, sno = 1;    // *SECTION_BEAM A, *MAT_156 DMP and SNO
        bool velocity_curve = false;          // the SVR term is implicit too (PIS > 0, SVR non-decreasing)
    };

    std::vector<BlockArrays> blocks_;      // (n_blocks), empty for blocks without muscles
    std::vector<Truss> trusses_;
    std::vector<index_t> node_of_local_;   // (n_local) global node
    std::vector<unsigned char> fixed_;     // (3 n_local) SPC-fixed dof
    struct PrescribedDof { index_t motion; index_t dof; };  // local dof of an active motion
    std::vector<PrescribedDof> prescribed_;
    // A = M + dt C, lower triangle, fixed pattern; the value positions of each truss's 21 entries
    // (blocks aa, bb: 6 each, lower; ba or ab: 9) and of the 3 n_local diagonal entries.
    Eigen::SparseMatrix<real_t> matrix_;
    std::vector<index_t> truss_slots_;     // (n_trusses x 21)
    std::vector<index_t> diagonal_slot_;   // (3 n_local)
    // Every off-diagonal slot per dof (row or column), for the Dirichlet elimination.
    std::vector<index_t> dof_slot_start_, dof_slots_, dof_other_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<real_t>, Eigen::Lower, Eigen::AMDOrdering<int>> solver_;
    Eigen::Matrix<real_t, Eigen::Dynamic, 1> dv_;
    std::vector<unsigned char> known_;     // (3 n_local) dof with known dv this cycle
    std::vector<real_t> axis_;             // (n_trusses x 3) unit axis at x(n+1)
    std::vector<real_t> delta_;            // (3 n_local) nodal correction forces
    std::vector<real_t> correction_;       // (n_trusses) dF_e
    // Per truss, fixed within one apply: the kernel's stretch, strain rate, activation, 1/l_orig
    // and area; the force at the kernel's rate (evaluated here, so that dF = 0 at dv = 0 exactly).
    std::vector<real_t> stretch_, strain_rate0_, strain_rate_, activation_, inv_l_, area_, force0_;
    std::vector<real_t> tangent_;          // (n_trusses) dF/d(dL/dt) at the current iterate
    std::vector<std::optional<material::Mat156Evaluator>> evaluators_;  // (n_blocks; unused for other blocks)
    Eigen::Matrix<real_t, Eigen::Dynamic, 1> trial_, step_, residual_, mass_, rhs0_;
    int last_iterations_ = 0, max_iterations_ = 0;

    // The force changes dF_e (correction_) and tangents at dv; returns the residual
    // M dv + dt_mid B^T dF - dt_mid M a in residual_ (known dofs: 0).
    void evaluate(const Model& m, const State& s, const Eigen::Matrix<real_t, Eigen::Dynamic, 1>& dv, real_t dt_mid);
    void assemble(real_t dt_mid);
    bool analysed_ = false;

    void build(const Model& m, const Workspace& ws);
};

}  // namespace myodyn::solver
