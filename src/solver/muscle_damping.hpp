// Implicit dampers of the *MAT_156 trusses in the explicit step (IMEX: the dampers implicit,
// everything else explicit). docs/materials/mat156.md, "Implicit dampers", has the derivation.
//
// The damper part of a muscle force, F_d = A (PIS a f(lambda) g(eps_bar) + DMP eps_dot), has the
// tangent c = dF/d(dL/dt) = (A/l) (DMP + PIS a f g'/(SRM s)); near eps_dot = 0 the force-
// velocity curve is steep, and with the explicit step of the tissue (c dt / mu up to ~10^3) an
// explicit damper is unstable: it rings until g saturates, creating energy. Here the velocity
// update of the nodes of the damped trusses takes the damper force at the END velocity (backward
// Euler in the velocity, first order, L-stable):
//   M dv + dt_mid B^T (F(r0 + B dv) - F(r0)) = dt_mid M a,
// a the explicit acceleration (f_ext - f_int + f_contact)/m whose f_int holds the trusses' forces
// at the kernel's rate r0 (over the last step), B dv the change of each truss's length rate
// (e.(dv_b - dv_a), axis e at x(n+1)), F the muscle force at x(n+1) and activation a(n+1) as a
// function of the rate. F is monotone in the rate, so the system is the gradient of a convex
// function of dv: Newton's method (Jacobian J = M + dt_mid B^T diag(dF/dr) B, solved in truss
// space through an SPD system with one unknown per truss, tridiagonal for a fibre chain: one
// sparse LDL^T per iteration, pattern and ordering analysed once) with a line search (strong
// Wolfe) along each Newton direction converges from any start, also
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

    // Points the kernel at this block's implicit flags (their dampers leave the stable step).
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
    // The Newton system in truss space: with q = B d the trusses' rate changes and C = diag(c),
    // J d = -R (J = M + dt B^T C B) is solved through S w = -C^(1/2) B M^-1 R,
    // S = I + dt C^(1/2) B M^-1 B^T C^(1/2) (n_trusses, SPD; tridiagonal for a fibre chain),
    // d = -M^-1 (R + dt B^T C^(1/2) w), with M^-1 = 0 at known dofs (their d is 0).
    // S's lower triangle has a fixed pattern: the diagonal and one entry per pair of trusses that
    // share a node.
    Eigen::SparseMatrix<real_t> matrix_;
    std::vector<index_t> diagonal_slot_;   // (n_trusses)
    struct Pair { index_t slot, t, s, node; real_t sign; };  // trusses t, s sharing local node `node`
    std::vector<Pair> pairs_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<real_t>, Eigen::Lower, Eigen::AMDOrdering<int>> solver_;
    bool analysed_ = false;
    std::vector<unsigned char> known_;     // (3 n_local) dof with known dv this cycle
    std::vector<real_t> inv_mass_;         // (3 n_local) 1/m, 0 at known dofs
    std::vector<real_t> axis_;             // (n_trusses x 3) unit axis at x(n+1)
    std::vector<real_t> delta_;            // (3 n_local) nodal correction forces
    std::vector<real_t> correction_;       // (n_trusses) dF_e
    // Per truss, fixed within one apply: stretch, the kernel's strain rate, 1/l_orig, area, the
    // force-velocity scale A PIS a f (0: the SVR term is explicit), 1/(SRM s), g at the kernel's
    // rate and its cached SVR segment.
    std::vector<real_t> stretch_, strain_rate0_, strain_rate_, inv_l_, area_, active_scale_, inv_max_rate_, g0_;
    std::vector<index_t> segment_;
    std::vector<real_t> tangent_, root_tangent_;  // (n_trusses) c = dF/d(dL/dt) at the iterate, sqrt(c)
    std::vector<std::optional<material::Mat156Evaluator>> evaluators_;  // (n_blocks; unused for other blocks)
    Eigen::Matrix<real_t, Eigen::Dynamic, 1> dv_, trial_, step_, residual_, mass_, rhs0_;  // (3 n_local)
    Eigen::Matrix<real_t, Eigen::Dynamic, 1> truss_rhs_, truss_w_;                         // (n_trusses)
    int last_iterations_ = 0, max_iterations_ = 0;

    // The force changes dF_e (correction_) and tangents at dv, and the residual
    // M (dv - dt a) + dt B^T dF in residual_ (known dofs: 0).
    void evaluate(const Eigen::Matrix<real_t, Eigen::Dynamic, 1>& dv, real_t dt_mid);
    void assemble(real_t dt_mid);
    // The Newton direction step_ = -J^-1 residual_; false if S could not be factorised.
    bool newton_direction(real_t dt_mid);

    void build(const Model& m, const Workspace& ws);
};

}  // namespace myodyn::solver
