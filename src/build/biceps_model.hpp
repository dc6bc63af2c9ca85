// The paper's simple biceps-brachii test model (section 3.2.4, Fig. 13): a fusiform biceps lying
// on a rigid plate, optionally hit by a 100 g rigid ball at 10 km/h; mm, ms, kg, kN, GPa.
//
// Dimensions (derived from cited data, see docs/studies/biceps.md): belly length = optimal fibre
// length of the long head, 115.7 mm, and peak force 624.3 N (Holzbaur et al. 2005, Ann Biomed
// Eng 33:829, OpenSim arm26 BIClong); fibres parallel (pennation 0), so the PCSA is the largest
// cross-section: PCSA = F0 / 62.4 N/cm^2 (mean specific tension of the paper's Table 1) = 10.0 cm^2,
// radius 17.8 mm; tendon discs of radius 5 mm.
#pragma once

#include <string>

#include "build/muscle_builder.hpp"

namespace myodyn::build {

enum class BicepsEnds { one_fixed, both_fixed };

struct BicepsOptions {
    BicepsEnds ends = BicepsEnds::both_fixed;
    bool ball = true;                  // the rigid-ball impact (isometric study)
    real_t activation = 0.0;           // constant a in [0, 1]
    real_t activation_rise = 0.0;      // ms: ramp from 0 to `activation` (0 = step at t = 0)
    bool lengthening = false;          // negative peak isometric stress (paper Fig. 15/16)
    real_t element_size = 5.0;         // mm
    int surface_fibres = 16;
    real_t end_time = 30.0;            // ms
    real_t ball_mass = 0.1;            // kg
    real_t ball_speed = 10.0 / 3.6;    // mm/ms (10 km/h)
    real_t ball_radius = 15.0;         // mm
    real_t ball_gap = 1.0;             // mm between ball and muscle at t = 0 (impact at gap / speed)
    bool gravity = true;               // 9.806e-3 mm/ms^2 along -z
    bool plate = true;                 // rigid plate (a *RIGIDWALL_PLANAR) under the muscle
    real_t output_interval = 0.1;      // ms
    real_t time_step_scale = 0.9;      // TSSFAC of *CONTROL_TIMESTEP
    // Tendons beyond the belly's end discs (0: none, the paper's model). With tendons the end discs
    // and tendons have the radius tendon_radius_for_force(F0) = 2.82 mm instead of 5 mm, the
    // belly starts at x = tendon_origin, the ball is part 4 (the tendons are part 3) and the free
    // end is the insertion tendon's end.
    real_t tendon_origin = 0, tendon_insertion = 0;  // mm
    // Ogden set of the belly: Bosboom et al. 2001 (transverse compression in vivo, the ball's
    // loading); docs/studies/biceps.md compares it with the VIVA+ set.
    PassiveTissue passive = passive_tissue_preset("bosboom");
};

struct BicepsModel {
    std::string deck;                  // complete keyword deck
    std::string report;                // builder report
    id_t free_end_node = 0;            // a node at the centre of the insertion disc
    id_t impact_node = 0;              // the muscle's top node under the ball
    id_t ball_part = 0;
    id_t ball_node = 0;                // a node of the rigid ball (0 without a ball)
};

BicepsModel build_biceps(const BicepsOptions& options);

}  // namespace myodyn::build
