// The paper's biceps studies (section 4.1, Figs. 15-19): at each activation level,
//   shortening  - one end fixed, positive peak isometric stress: free-end displacement vs time;
//   lengthening - one end fixed, negative peak isometric stress (as the paper did);
//   impact      - both ends fixed (isometric), a 100 g rigid ball at 10 km/h: displacement of the
//                 impact point, impact force, stiffness = force / displacement at the maximum
//                 displacement.
// Writes DIR/results.csv, DIR/<case>/ (deck.k, histories), PNG plots and DIR/report.md.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace myodyn::study {

struct BicepsStudyOptions {
    std::string out_dir = "results/biceps";
    std::vector<real_t> activations{0.0, 0.05, 0.1, 0.2, 0.5, 1.0};
    real_t element_size = 10.0;     // mm; "paper" resolution is 5 mm
    int surface_fibres = 12;
    real_t contraction_time = 25.0; // ms, shortening / lengthening runs
    real_t impact_time = 40.0;      // ms, ball impact runs
    // Activation rises smoothly, a(t) = a (3 s^2 - 2 s^3) with s = t / rise (no kink to set the
    // tissue ringing): over contraction_rise in the shortening / lengthening runs; over
    // activation_rise in the impact runs, and the ball arrives at impact_delay, after the
    // isometric force has developed and settled (a step of activation under a ball that is
    // already touching mixes the two responses).
    real_t contraction_rise = 4.0;  // ms
    real_t activation_rise = 10.0;  // ms
    real_t impact_delay = 15.0;     // ms: time the ball reaches the muscle
    // Secant stiffness at a common indentation (docs/studies/biceps.md): the ball's kinetic
    // energy lost when it has indented the muscle by reference_indentation d_ref, as the
    // stiffness k = m (v0^2 - v^2) / d_ref^2 of the linear spring that absorbs the same energy
    // over the same indentation. Compares the runs at equal deformation.
    real_t reference_indentation = 5.0;  // mm
    // TSSFAC of the impact runs: LS-DYNA's default. With the fibres' dampers integrated
    // implicitly (solver/muscle_damping.hpp) the active runs balance within ~1e-6; with explicit
    // dampers the energy error grew as dt^2 (0.0159, 0.0039, 0.0010 J at TSSFAC 0.9, 0.45, 0.225 on
    // the a = 0.2 deck), which is why this was 0.45 before.
    real_t impact_time_step_scale = 0.9;
    int jobs = 2;                   // cases run in parallel, one thread each
    bool shortening = true, lengthening = true, impact = true;
    // Rigid plate under the muscle (*RIGIDWALL_PLANAR, friction 0.3), 0.5 mm below it: the ball
    // presses the muscle onto it; the contraction runs do not reach it without gravity sag.
    bool plate = true;
    bool gravity = false;           // the paper gives no gravity for the biceps tests
    // Passive Ogden set (build::passive_tissue_preset): Bosboom et al. 2001, measured on muscle
    // under transverse compression in vivo, the loading of the ball impact.
    std::string passive = "bosboom";
};

struct CaseResult {
    std::string name;           // folder name
    std::string kind;           // shortening | lengthening | impact
    real_t activation = 0;
    std::string status;         // normal | unstable: ... | error: ...
    real_t peak_displacement = 0;  // mm: free end (contraction) or impact point (impact)
    real_t peak_time = 0;          // ms
    real_t peak_force = 0;         // kN: impact force on the ball at the maximum displacement
    real_t stiffness = 0;          // kN/mm: peak_force / peak_displacement (impact only; the paper's)
    real_t secant_stiffness = 0;   // kN/mm: m (v0^2 - v^2) / d_ref^2 at the reference indentation
    real_t rebound_speed = 0;      // mm/ms: the ball's upward speed at the end (impact only; > 0:
                                   // the muscle gave the ball's momentum back)
    real_t energy_error = 0;       // energy balance error at the end (Energies::balance_error: the
                                   // ratio is meaningless once active muscles do work)
    real_t wall_seconds = 0;
    std::vector<real_t> time, displacement;  // the curve of Figs. 16/18 (mm vs ms)
};

// Runs the study; progress and problems go to `log`. Returns the per-case results.
std::vector<CaseResult> run_biceps_study(const BicepsStudyOptions& options, std::ostream& log);

}  // namespace myodyn::study
