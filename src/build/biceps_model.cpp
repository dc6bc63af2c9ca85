#include "build/biceps_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace myodyn::build {

namespace {

constexpr real_t k_belly_length = 115.7;   // mm, BIClong optimal fibre length (Holzbaur 2005)
constexpr real_t k_peak_force = 0.6243;    // kN, BIClong F0 (Holzbaur 2005)
constexpr real_t k_specific_tension = 6.24e-4;  // GPa = 62.4 N/cm^2 (Table 1 mean)
constexpr real_t k_end_radius = 5.0;       // mm

// Rotates a model built along +z so that the muscle lies along +x: (x, y, z) -> (z, y, -x), a
// proper rotation (det +1), so tet orientation is kept.
Point lay_along_x(const Point& p) { return {p[2], p[1], -p[0]}; }

std::string rigid_material(id_t mid, real_t density, real_t young, real_t poisson, const char* title) {
    return fmt::format("*MAT_RIGID_TITLE\n{}\n{:>10}{}{}{}\n{:>10}{:>10}{:>10}\n", title, mid,
                       format_fixed_field(density, 10), format_fixed_field(young, 10), format_fixed_field(poisson, 10),
                       0, 0, 0);
}

}  // namespace

BicepsModel build_biceps(const BicepsOptions& o) {
    if (o.activation < 0 || o.activation > 1)
        throw std::runtime_error(fmt::format("activation must be in [0, 1], got {}", o.activation));
    MuscleSpec spec;
    spec.name = "biceps_brachii";
    const real_t pcsa = k_peak_force / k_specific_tension;  // mm^2
    const bool tendons = o.tendon_origin != 0 || o.tendon_insertion != 0;
    spec.fusiform = {k_belly_length, std::sqrt(pcsa / std::numbers::pi),
                     tendons ? tendon_radius_for_force(k_peak_force) : k_end_radius, 0.75};
    spec.fusiform.tendon_origin = o.tendon_origin;
    spec.fusiform.tendon_insertion = o.tendon_insertion;
    const real_t x0 = o.tendon_origin;  // the belly's origin-end disc
    const real_t x_end = tendons ? spec.fusiform.total_length() : k_belly_length;
    const id_t ball_id = tendons ? 4 : 3;
    spec.element_size = o.element_size;
    spec.fibres.surface_fibres = o.surface_fibres;
    spec.peak_force = k_peak_force;
    spec.passive = o.passive;
    spec.active.sigma0 = o.lengthening ? -k_specific_tension : k_specific_tension;
    spec.active.activation = o.activation;
    if (o.activation_rise > 0) {
        // Smooth rise a(t) = a (3 s^2 - 2 s^3), s = t / rise, sampled at 16 intervals: no kink at
        // either end, so the isometric muscle is not set ringing (a linear ramp's kinks are).
        spec.active.activation_curve.clear();
        constexpr int n = 16;
        for (int i = 0; i <= n; ++i) {
            const real_t s = static_cast<real_t>(i) / n;
            spec.active.activation_curve.emplace_back(s * o.activation_rise, o.activation * s * s * (3 - 2 * s));
        }
        spec.active.activation_curve.emplace_back(1e6, o.activation);
    }
    MuscleSpec build_spec = spec;
    build_spec.active.sigma0 = k_specific_tension;  // areas from |sigma0|
    BuiltMuscle built = build_muscle(build_spec);
    for (auto& x : built.mesh.nodes) x = lay_along_x(x);

    BicepsModel out;
    const real_t r_max = spec.fusiform.max_radius;
    std::string d = "*KEYWORD\n*TITLE\n";
    d += fmt::format("biceps brachii, {} end(s) fixed, activation {}, {}{}\n",
                     o.ends == BicepsEnds::both_fixed ? "both" : "one", o.activation,
                     o.lengthening ? "lengthening (negative PIS), " : "", o.ball ? "rigid-ball impact" : "no ball");
    d += "$ units: mm, ms, kg, kN, GPa. Built by `myodyn build biceps`; see docs/studies/biceps.md.\n";
    d += fmt::format("*CONTROL_TERMINATION\n{}\n", format_fixed_field(o.end_time, 10));
    d += fmt::format("*CONTROL_TIMESTEP\n       0.0{}\n", format_fixed_field(o.time_step_scale, 10));
    for (const char* db : {"GLSTAT", "NODOUT", "ELOUT", "SPCFORC", "RCFORC", "RWFORC"})
        d += fmt::format("*DATABASE_{}\n{}\n", db, format_fixed_field(o.output_interval, 10));
    d += fmt::format("*DATABASE_BINARY_D3PLOT\n{}\n", format_fixed_field(std::max(o.output_interval, o.end_time / 50), 10));

    // Muscle: ids from 1.
    const std::string muscle = muscle_keywords(spec, built, IdBase{});
    // Use the muscle's parts 1 (tissue) and 2 (fibres), sets 1 (origin) and 2 (insertion).
    d += muscle;

    // Nodes to watch: centre of the insertion disc and the top of the belly at mid-length.
    real_t best_end = 1e30, best_top = -1e30;
    for (std::size_t i = 0; i < built.mesh.nodes.size(); ++i) {
        const Point& x = built.mesh.nodes[i];
        const real_t end = std::hypot(x[1], x[2]) + std::fabs(x[0] - x_end);
        if (end < best_end) {
            best_end = end;
            out.free_end_node = static_cast<id_t>(i) + 1;
        }
        const real_t top = x[2] - 4 * std::fabs(x[0] - (x0 + 0.5 * k_belly_length)) - 4 * std::fabs(x[1]);
        if (top > best_top) {
            best_top = top;
            out.impact_node = static_cast<id_t>(i) + 1;
        }
    }
    d += fmt::format("*DATABASE_HISTORY_NODE\n{:>10}{:>10}\n", out.free_end_node, out.impact_node);

    // End conditions: the origin (x = 0) is always held; the insertion too when isometric.
    d += "*BOUNDARY_SPC_SET\n         1         0         1         1         1\n";
    if (o.ends == BicepsEnds::both_fixed) d += "*BOUNDARY_SPC_SET\n         2         0         1         1         1\n";

    // The plate: a rigid wall under the muscle, touching its lowest point.
    if (o.plate) d += "$ rigid plate under the muscle (friction 0.3)\n*RIGIDWALL_PLANAR\n         0\n";
    if (o.plate)
        d += fmt::format("{}{}{}{}{}{}{}\n", format_fixed_field(0, 10), format_fixed_field(0, 10),
                     format_fixed_field(-r_max - 0.5, 10), format_fixed_field(0, 10), format_fixed_field(0, 10),
                     format_fixed_field(1, 10), format_fixed_field(0.3, 10));

    if (o.ball) {
        out.ball_part = ball_id;
        const real_t gap = o.ball_gap;  // mm between ball and muscle at t = 0
        const Point centre{x0 + 0.5 * k_belly_length, 0, r_max + o.ball_radius + gap};
        TetMesh ball = mesh_sphere(centre, o.ball_radius, std::max(o.ball_radius / 3, 0.6 * o.element_size));
        const real_t volume = measure_quality(ball).total_volume;
        const id_t node0 = static_cast<id_t>(built.mesh.nodes.size());
        out.ball_node = node0 + 1;
        id_t elem0 = static_cast<id_t>(built.mesh.tets.size() + built.n_trusses);
        d += "*NODE\n";
        for (std::size_t i = 0; i < ball.nodes.size(); ++i)
            d += fmt::format("{:>8}{:>16}{:>16}{:>16}\n", node0 + static_cast<id_t>(i) + 1,
                             format_fixed_field(ball.nodes[i][0], 16), format_fixed_field(ball.nodes[i][1], 16),
                             format_fixed_field(ball.nodes[i][2], 16));
        d += fmt::format("*PART\nrigid ball (100 g)\n{0:>10}{0:>10}{0:>10}\n*SECTION_SOLID\n{0:>10}        10\n", ball_id);
        // Density so that the meshed ball weighs exactly ball_mass; steel-like E for the contact.
        d += rigid_material(ball_id, o.ball_mass / volume, 210.0, 0.3, "rigid ball");
        d += "*ELEMENT_SOLID\n";
        for (const auto& t : ball.tets) {
            const id_t n4 = node0 + t[3] + 1;
            d += fmt::format("{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}{:>8}\n", ++elem0, ball_id, node0 + t[0] + 1,
                             node0 + t[1] + 1, node0 + t[2] + 1, n4, n4, n4, n4, n4);
        }
        // The ball in nodout too: its displacement is the indentation, its acceleration the force.
        d += fmt::format("*DATABASE_HISTORY_NODE\n{:>10}\n", out.ball_node);
        d += fmt::format("*INITIAL_VELOCITY_GENERATION\n{:>10}{:>10}{}{}{}{}\n", ball_id, 2, format_fixed_field(0, 10),
                         format_fixed_field(0, 10), format_fixed_field(0, 10), format_fixed_field(-o.ball_speed, 10));
        d += "       0.0       0.0       0.0       0.0       0.0       0.0\n";
        // Ball against muscle tissue; soft constraint (SOFT = 1) for soft tissue against a rigid body.
        d += "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n         1ball-muscle\n";
        d += fmt::format("{:>10}         1         3         3\n", ball_id);
        d += "       0.3       0.3\n";
        d += "       1.0       1.0\n";
        d += "         1       0.1\n";
    }
    if (o.gravity) {
        d += "*DEFINE_CURVE_TITLE\ngravity\n      9001\n                 0.0                 1.0\n";
        d += "               1.0e6                 1.0\n*LOAD_BODY_Z\n      9001  9.806e-3\n";
    }
    d += "*END\n";
    out.deck = std::move(d);
    out.report = muscle_report(spec, built);
    return out;
}

}  // namespace myodyn::build
