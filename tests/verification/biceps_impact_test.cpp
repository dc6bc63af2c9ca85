// The paper's isometric ball impact (section 4.1, Figs. 17-19) through the study driver: a 100 g
// rigid ball at 10 km/h on a biceps held at both ends and lying on a rigid plate, at two
// activation levels, on the coarse default mesh.
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "study/biceps_study.hpp"
#include "support/decks.hpp"

namespace myodyn::verification {
namespace {

TEST(BicepsImpact, ActivationReducesTheIndentationAndEnergyIsAccountedFor) {
    study::BicepsStudyOptions o;
    o.out_dir = test::temp_dir("biceps_impact");
    o.activations = {0.0, 0.2};
    o.shortening = o.lengthening = false;
    o.impact = true;
    std::ostringstream log;
    const auto results = study::run_biceps_study(o, log);
    ASSERT_EQ(results.size(), 2u) << log.str();
    for (const auto& r : results) {
        ASSERT_EQ(r.status, "normal") << r.name << "\n" << log.str();
        std::printf("%s: indentation %.3f mm at %.2f ms, force %.4f kN, F/d %.5f kN/mm, energy error %.2e\n",
                    r.name.c_str(), r.peak_displacement, r.peak_time, r.peak_force, r.stiffness, r.energy_error);
        // The ball is stopped by the muscle and the plate beneath it: a positive indentation,
        // reached after the ball arrives (impact_delay), a positive force on the ball there.
        EXPECT_GT(r.peak_displacement, 1.0) << r.name;
        EXPECT_GT(r.peak_time, o.impact_delay) << r.name;
        EXPECT_GT(r.peak_force, 0.0) << r.name;
        // The held muscle gives the momentum back: the ball leaves upwards, slower than it came
        // (10 km/h = 2.778 mm/ms; the soft tissue and the fibres' damping keep part of the energy).
        EXPECT_GT(r.rebound_speed, 0.1) << r.name;
        EXPECT_LT(r.rebound_speed, 2.778) << r.name;
    }
    // The passive run balances energy to round-off level; the active one to 3% (the bound:
    // the active fibres' work enters the internal energy, ringing tissue dissipates through bulk
    // viscosity).
    EXPECT_LT(results[0].energy_error, 1e-3);
    EXPECT_LT(results[1].energy_error, 0.03);
    // The paper's trend: an activated muscle is stiffer, so the same ball indents it less.
    EXPECT_LT(results[1].peak_displacement, results[0].peak_displacement);
}

}  // namespace
}  // namespace myodyn::verification
