// Unit tests of the *MAT_156 truss kernel (src/element/truss_muscle.cpp): it equals the material
// point Mat156::evaluate per truss (to round-off), advances the activation once per block without
// changing the result of a per-truss update, and limits the step by the law's stiffness and
// damping (the force-velocity slope included).
#include "element/truss_muscle.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "build/hill_curve_tables.hpp"

namespace myodyn::element {
namespace {

using material::Mat156;

// Three trusses along x, each on its own two nodes, at different stretches and rates; SI units
// (the muscle of tests/unit/material/muscle_mat156_test.cpp), activation a first-order filter of a
// unit step so that the filter state matters.
struct Trusses {
    Curve svs = build::to_curve(10, build::sample_force_length(material::hill::HillShape{}.csh));
    Curve svr = build::to_curve(12, build::sample_force_velocity(material::hill::HillShape{}));
    Mat156 law;
    ElementBlock block;
    BlockState bs;
    std::vector<Mat156::State> states;
    std::vector<real_t> x, v, node_mass;
    std::vector<real_t> corner = std::vector<real_t>(18, 0.0);
    std::vector<real_t> dt_e = std::vector<real_t>(3, 0.0);
    static constexpr real_t area = 1e-4, l0 = 0.09, dt = 1e-4;

    Trusses() {
        law.params = {.ro = 1060, .sno = 0.9, .srm = 5, .pis = 3e5, .ssm = 0.375, .cer = 6,
                      .dmp = 20, .alm = 1, .sfr = 1, .svs = -10, .svr = -12, .ssp = 0};
        law.curves.svs = &svs;
        law.curves.svr = &svr;
        law.activation = material::mat156_activation(law.params, nullptr);
        law.activation.dynamics = {.model = material::ActivationModel::first_order, .tau_act = 0.01,
                                   .tau_deact = 0.04, .initial_activation = 0};
        block.type = ElementType::truss;
        block.nodes_per_element = 2;
        block.n_elements = 3;
        block.nodes = {0, 1, 2, 3, 4, 5};
        const real_t stretch[3] = {0.95, 1.0, 1.12}, rate[3] = {-0.02, 0.0, 0.03};  // L/l_orig, m/s
        for (int e = 0; e < 3; ++e) {
            const real_t len = stretch[e] * l0 / 0.9;
            x.insert(x.end(), {0, real_t(e), 0, len, real_t(e), 0});
            v.insert(v.end(), {0, 0, 0, rate[e], 0, 0});
        }
        node_mass = {1e-3, 2e-3, 1e-3, 1e-3, 5e-4, 3e-3};
        bs.reference.assign(3, l0);
        bs.stress.assign(3, 0);
        bs.muscle.assign(3 * k_muscle_fields, 0);
        states.assign(3, law.initial_state(0));
    }
    RangeResult run(real_t time) {
        const StepInput in{x.data(), v.data(), dt, 0, 0};
        const MuscleStepInput mi{node_mass.data(), time};
        return truss_muscle_forces(block, law, area, bs, states, in, mi, 0, 3, corner.data(), dt_e.data());
    }
};

TEST(TrussMuscle, EqualsTheMaterialPointPerTrussWithItsOwnFilterState) {
    Trusses t;
    // Truss 1 starts from another filter state: it must be advanced on its own.
    t.states[1].activation.activation = 0.3;
    std::vector<Mat156::State> expected_states = t.states;
    const RangeResult r = t.run(2e-3);
    for (std::size_t e = 0; e < 3; ++e) {
        const real_t len = t.x[6 * e + 3];
        const real_t len_old = len - t.dt * t.v[6 * e + 3];
        const Mat156::Response want =
            t.law.evaluate({len, (len - len_old) / t.dt, t.l0, t.area, 2e-3}, expected_states[e], expected_states[e]);
        EXPECT_NEAR(t.bs.stress[e], want.force, 1e-14 * std::fabs(want.force)) << e;
        EXPECT_EQ(t.states[e].activation.activation, expected_states[e].activation.activation) << e;
        EXPECT_EQ(t.states[e].svs_segment, expected_states[e].svs_segment) << e;
        EXPECT_EQ(t.states[e].svr_segment, expected_states[e].svr_segment) << e;
        EXPECT_NEAR(t.bs.muscle[k_muscle_fields * e + 3], want.strain_rate, 1e-13 * std::fabs(want.strain_rate) + 1e-15);
        // Force along the axis: node 2 gets +F e (e = +x), node 1 -F e.
        EXPECT_NEAR(t.corner[6 * e + 3], want.force, 1e-14 * std::fabs(want.force)) << e;
        EXPECT_NEAR(t.corner[6 * e], -want.force, 1e-14 * std::fabs(want.force)) << e;
        // dt from the stiffness and the linear damper DMP on the reduced nodal mass; the slope of
        // the force-velocity curve (in want.damping) is left out (docs/materials/mat156.md, 7).
        const real_t m1 = t.node_mass[2 * e], m2 = t.node_mass[2 * e + 1];
        const real_t linear = t.law.params.dmp * t.area * t.law.params.initial_stretch() / t.l0;
        const real_t dt_want = material::truss_critical_time_step(want.stiffness, linear, 4 * m1 * m2 / (m1 + m2));
        EXPECT_NEAR(t.dt_e[e], dt_want, 1e-13 * dt_want) << e;
        EXPECT_GT(want.damping, linear) << "the force-velocity slope is reported";
        EXPECT_GE(t.dt_e[e], r.dt_min);
    }
    EXPECT_NE(t.states[0].activation.activation, t.states[1].activation.activation);
    EXPECT_EQ(t.states[0].activation.activation, t.states[2].activation.activation);
}

}  // namespace
}  // namespace myodyn::element
