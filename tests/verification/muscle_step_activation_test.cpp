// Energy of a *MAT_156 muscle under a step activation, where the force-velocity term acts as a
// stiff viscous damper (dF/d(dL/dt) = A PIS a f g'/(SRM l_orig), g' ~ 5 at v = 0 for the default
// Hill shape). The muscle (node 1 fixed) pulls a free mass (node 2) that an elastic tendon truss
// ties to a fixed node 3; a = 0.5 from t = 0 (constant ALM: a step at the start). The system creeps
// to the isometric equilibrium A PIS (a fL(lambda) + h(lambda)) = k_tendon x with the time constant
// c/k ~ 15 ms; the damper's relaxation time m/c is ~70 us, ~14 times shorter than the elastic
// stable step of the three trusses. The step leaves the force-velocity slope out (it made 3-D
// muscle runs thousands of times slower; docs/materials/mat156.md, "Step activation and the
// force-velocity damper"). With implicit dampers (the default) the elastic step is stable; with
// explicit ones (LS-DYNA's scheme) the deck must cap the step with *CONTROL_TIMESTEP LCTM at
// 20 us, inside the damper's explicit limit 2 m/c ~ 140 us. The tests show that the law, its work
// accounting and the creep are right with both schemes where both are stable, and that only the
// implicit one is at the elastic step (measured 30 % energy error with explicit dampers).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "build/hill_curve_tables.hpp"
#include "material/hill_curves.hpp"
#include "muscle_truss_fixture.hpp"
#include "support/decks.hpp"

namespace myodyn {
namespace {

namespace hill = material::hill;
using namespace muscle_fixture;  // k_lopt, k_area, k_pis, ..., muscle_card

// SI units, the muscle of muscle_truss_test.cpp: Lopt 5 cm, A 1 cm^2, PIS 300 kPa, V0 = 10 Lopt/s.
constexpr double k_activation = 0.5;
// Tendon: L 5 cm, A 1 cm^2, E 5 MPa -> k = E A/L = 1e4 N/m; rho 4000 -> 10 g on node 2.
constexpr double k_tendon_length = 0.05, k_tendon_e = 5e6, k_tendon_rho = 4000.0;
constexpr double k_tendon_k = k_tendon_e * k_area / k_tendon_length;

std::string step_activation_deck(double end_time, bool cap_step = true) {
    const build::HillMat156Card c = muscle_fixture::muscle_card(1.0, k_activation);
    std::string d = "*KEYWORD\n";
    d += fmt::format("*NODE\n1,0,0,0,7,7\n2,{:.17g},0,0,5,7\n3,{:.17g},0,0,7,7\n", k_lopt,
                     k_lopt + k_tendon_length);
    d += fmt::format("*PART\nmuscle\n1,1,1\n*SECTION_BEAM\n1,3\n{:.17g},\n", k_area);
    d += "*ELEMENT_BEAM\n1,1,1,2\n2,2,2,3\n";
    d += build::hill_mat156_keywords(c);
    d += test::elastic_truss_part(2, k_tendon_rho, k_tendon_e, 0.3, k_area);
    // LCTM: the largest step, 20 us (see the header).
    if (cap_step) d += "*CONTROL_TIMESTEP\n0.0,0.9,0,0.0,0.0,100\n*DEFINE_CURVE\n100\n0.0,2e-5\n1.0,2e-5\n";
    d += fmt::format("*CONTROL_TERMINATION\n{:.17g},\n*END\n", end_time);
    return d;
}

// Isometric equilibrium: the shortening x of the muscle where its force equals the tendon's.
double equilibrium_shortening() {
    const auto residual = [](double x) {
        const double lambda = (k_lopt - x) / k_lopt;
        const double muscle = k_pis * k_area *
                              (k_activation * hill::force_length(lambda, k_shape.csh) +
                               hill::passive_exponential(lambda, k_ssm, k_cer));
        return muscle - k_tendon_k * x;
    };
    double lo = 0, hi = 0.01;  // residual(0) > 0 > residual(1 cm)
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (residual(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

struct CreepResult {
    solver::RunStatus status;
    std::string message;
    long long cycles = 0;
    double dt = 0, x = 0, f_muscle = 0, f_tendon = 0, f_max = 0, worst_error = 0;
};

CreepResult run_creep(double t_end, bool cap_step, MuscleDampingScheme scheme) {
    Model m = test::compile_text(step_activation_deck(t_end, cap_step));
    m.control.muscle_damping = scheme;
    // Energy error |kinetic + internal - external work - initial| over the run, relative to the
    // work scale of the muscle F_iso x_eq (balance_error() divides by the energies in play, which
    // are ~0 in the first cycles: it reads 100 % there whatever the scheme).
    const double work_scale = k_pis * k_area * k_activation * equilibrium_shortening();
    CreepResult c;
    solver::RunOptions one_thread;
    one_thread.threads = 1;
    const test::Recorded r = test::run_model_observed(m, one_thread, [&](const Model&, const State& s) {
        const double diff = s.energy.total - s.energy.initial_total - s.energy.external_work;
        c.worst_error = std::max(c.worst_error, std::fabs(diff) / work_scale);
        c.f_max = std::max(c.f_max, s.blocks[0].stress[0]);
    });
    c.status = r.result.status;
    c.message = r.result.message;
    c.cycles = static_cast<long long>(r.result.cycles);
    const State& s = r.state;
    c.dt = s.dt;
    c.x = k_lopt - (s.x[3] - s.x[0]);
    c.f_muscle = s.blocks[0].stress[0];
    c.f_tendon = s.blocks[1].stress[0];
    std::printf("%s dampers, step %s: cycles %lld, dt %.3g s, shortening %.6g mm (equilibrium %.6g), muscle %.6g N, "
                "tendon %.6g N, max muscle %.6g N, worst energy error %.3g of F_iso x_eq\n",
                scheme == MuscleDampingScheme::implicit ? "implicit" : "explicit", cap_step ? "capped" : "elastic",
                c.cycles, c.dt, 1e3 * c.x, 1e3 * equilibrium_shortening(), c.f_muscle, c.f_tendon, c.f_max,
                c.worst_error);
    return c;
}

// The checks of a stable creep (see the test below for the reasons of the bounds).
void expect_creep_to_equilibrium(const CreepResult& c) {
    ASSERT_EQ(c.status, solver::RunStatus::normal) << c.message;
    const double x_eq = equilibrium_shortening();
    // Equilibrium after 8 time constants (e^-8 = 3e-4 of the creep left): 0.1 %.
    EXPECT_NEAR(c.x, x_eq, 1e-3 * x_eq);
    EXPECT_NEAR(c.f_muscle, k_tendon_k * x_eq, 1e-3 * k_tendon_k * x_eq);
    EXPECT_NEAR(c.f_tendon, c.f_muscle, 1e-3 * c.f_muscle);
    // No chatter: the muscle force never exceeds its isometric value at the start (the creep
    // shortens the muscle, so f_V <= 1; an unstable damper overshoots up to c_mv = 1.5 times it).
    const double f_iso = k_pis * k_area * k_activation;
    EXPECT_LT(c.f_max, 1.001 * f_iso);
    // Energy: kinetic + internal (muscle and tendon work, which includes the force-velocity
    // dissipation) = external work (0, fixed nodes) at every cycle. What remains is the
    // trapezoidal rule on a smooth force history and the first step, where the force jumps from 0
    // to the isometric value (measured 1e-4); 1 % is the bound.
    EXPECT_LT(c.worst_error, 0.01);
}

// Implicit dampers (the default, solver/muscle_damping.hpp) with the elastic step alone: the
// damper's relaxation time m/c ~ 70 us is 14 times shorter than the step, which is exactly where
// an explicit damper fails. Backward Euler in the velocity is L-stable: the same creep, the same
// equilibrium and the energy balanced, at the elastic step (6 times fewer cycles than the cap).
TEST(MuscleStepActivation, ImplicitDampersCreepStablyAtTheElasticStep) {
    const CreepResult implicit = run_creep(0.12, false, MuscleDampingScheme::implicit);
    expect_creep_to_equilibrium(implicit);
    EXPECT_GT(implicit.dt, 5 * 2e-5);  // the step is the elastic one, not the cap of the deck below
    // The explicit scheme on the same deck is what the cap was for: the damper chatters (force
    // above its isometric value) and creates energy (measured 30 %).
    const CreepResult expl = run_creep(0.12, false, MuscleDampingScheme::explicit_);
    EXPECT_TRUE(expl.f_max > 1.01 * k_pis * k_area * k_activation || expl.worst_error > 0.05)
        << "the explicit damper was expected to be unstable at this step";
}

// Both schemes with the step capped inside the explicit damper's limit give the same creep.
TEST(MuscleStepActivation, CappedStepBothSchemesAgree) {
    const CreepResult implicit = run_creep(0.12, true, MuscleDampingScheme::implicit);
    const CreepResult expl = run_creep(0.12, true, MuscleDampingScheme::explicit_);
    expect_creep_to_equilibrium(implicit);
    expect_creep_to_equilibrium(expl);
    // Same equilibrium (0.1 %, the bound above) reached by both.
    EXPECT_NEAR(implicit.x, expl.x, 1e-3 * expl.x);
}

}  // namespace
}  // namespace myodyn
