#include "build_study_commands.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "build/biceps_model.hpp"
#include "build/muscle_builder.hpp"
#include "build/muscle_table.hpp"
#include "build/surface_io.hpp"
#include "io/text.hpp"
#include "study/biceps_study.hpp"
#include "study/study_report.hpp"

namespace myodyn::app {

namespace {

// A time,value CSV (a header line and '#' comments allowed) with values in [0, 1] and strictly
// increasing times; errors name the file and line.
std::vector<std::pair<real_t, real_t>> read_unit_signal_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(fmt::format("cannot read '{}'", path));
    std::vector<std::pair<real_t, real_t>> points;
    std::string line;
    for (int line_no = 1; std::getline(in, line); ++line_no) {
        const std::string t = io::trim(line);
        if (t.empty() || t[0] == '#') continue;
        const std::size_t comma = t.find(',');
        const auto x = comma == std::string::npos ? std::nullopt : io::parse_real(io::trim(t.substr(0, comma)));
        const auto y = comma == std::string::npos ? std::nullopt : io::parse_real(io::trim(t.substr(comma + 1)));
        if (!x || !y) {
            if (points.empty() && line_no == 1) continue;  // header
            throw std::runtime_error(fmt::format("{}:{}: expected 'time,value', got '{}'", path, line_no, t));
        }
        if (*y < 0 || *y > 1) throw std::runtime_error(fmt::format("{}:{}: value {} is not in [0, 1]", path, line_no, *y));
        if (!points.empty() && !(*x > points.back().first))
            throw std::runtime_error(fmt::format("{}:{}: times must increase ({} after {})", path, line_no, *x,
                                                 points.back().first));
        points.emplace_back(*x, *y);
    }
    if (points.size() < 2) throw std::runtime_error(fmt::format("{}: needs at least two time,value points", path));
    return points;
}

struct BuildMuscleArgs {
    std::string muscle = "biceps_brachii_long_head", output = "muscle.k", table;
    double length = 0, radius = 0, end_radius = 0, size = 5, activation = 0;  // end_radius 0: default
    double pennation = -1;                 // degrees; < 0: the table row's pennation
    std::vector<double> tendon_lengths;    // origin,insertion (mm); empty: no tendons
    double tendon_modulus = 0;             // GPa; 0: build::TendonTissue's
    int fibres = 16, volume_rings = 0;
    bool check_table = false;              // print the table's derived-quantity check instead
    std::string activation_curve, excitation_curve;  // time,value CSV files
    double tau_act = 10, tau_deact = 40;   // ms, first-order activation dynamics
    std::string surface;                   // closed surface file (.stl, .obj, .vtp, .vtk)
    std::string passive = "viva";          // passive Ogden set (build::passive_tissue_preset)
    std::string passive_law = "ogden";     // how it is written: ogden or mat181 (build::PassiveLaw)
    std::vector<double> origin, insertion; // line of action for a surface (mm)
};

// The derived-quantity check of the table, one line per comparison, flagged ones marked. Flags
// are findings about the data, not errors: the exit code is 0 (a malformed table throws).
int check_muscle_table(const std::vector<build::MuscleArchitecture>& table, const std::string& path) {
    const auto findings = build::check_muscle_table(table);
    int flagged = 0;
    std::cout << fmt::format("{}: {} muscles, derived quantities (tolerance 5%):\n", path, table.size());
    for (const auto& f : findings) {
        flagged += f.flagged;
        std::cout << fmt::format("  {:<5} {:<28} {:<58} stated {:<10.6g} derived {:<10.6g} ({:+.1f}%)\n",
                                 f.flagged ? "FLAG" : "ok", f.muscle, f.quantity, f.stated, f.derived,
                                 100 * f.relative_difference);
    }
    std::cout << fmt::format("{} of {} comparisons flagged\n", flagged, findings.size());
    return 0;
}

int build_muscle(const BuildMuscleArgs& a) {
    const std::string table_path = a.table.empty() ? build::default_muscle_table_path() : a.table;
    const auto table = build::read_muscle_table(table_path);
    if (a.check_table) return check_muscle_table(table, table_path);
    const auto& arch = build::find_muscle(table, a.muscle);
    build::MuscleSpec spec;
    spec.name = a.muscle;
    if (!arch.peak_force_n) throw std::runtime_error(fmt::format("muscle '{}' has no peak isometric force", a.muscle));
    spec.peak_force = *arch.peak_force_n * 1e-3;  // N -> kN
    // Specific tension from the table row (F/PCSA), GPa.
    if (!arch.pcsa_cm2 || !(*arch.pcsa_cm2 > 0))
        throw std::runtime_error(fmt::format("muscle '{}': PCSA must be positive, got {}: cannot size the fibres", a.muscle,
                                             arch.pcsa_cm2 ? fmt::format("{}", *arch.pcsa_cm2) : "none"));
    spec.active.sigma0 = *arch.peak_force_n / (*arch.pcsa_cm2 * 100.0) * 1e-3;  // N/mm^2 = MPa -> GPa
    // Default belly length: the optimal muscle length, else (rows without one, such as the biceps
    // heads) the optimal fibre length.
    const double length = a.length > 0 ? a.length
                          : arch.muscle_length_cm ? *arch.muscle_length_cm * 10
                          : arch.fibre_length_cm  ? *arch.fibre_length_cm * 10
                                                  : 0;
    const double radius = a.radius > 0 ? a.radius : std::sqrt(*arch.pcsa_cm2 * 100.0 / 3.141592653589793);
    if (!a.tendon_lengths.empty()) {
        if (a.tendon_lengths.size() != 2)
            throw std::runtime_error("--tendon-lengths needs two lengths, origin,insertion (mm)");
        if (!a.surface.empty()) throw std::runtime_error("--tendon-lengths is for the fusiform shape, not with --surface");
        // The end discs are the tendons' cross-section: by default sized to carry F0 at the
        // in-vivo tendon stress at maximal force (build::tendon_radius_for_force).
        const double end_radius = a.end_radius > 0 ? a.end_radius : build::tendon_radius_for_force(spec.peak_force);
        spec.fusiform = build::fusiform_with_tendons(length, radius, end_radius, a.tendon_lengths[0], a.tendon_lengths[1]);
        if (a.tendon_modulus > 0) spec.tendon.young = a.tendon_modulus;
    } else {
        spec.fusiform = {length, radius, a.end_radius > 0 ? a.end_radius : 5.0, 0.75};
    }
    if (!a.surface.empty()) {
        if (a.origin.size() != 3 || a.insertion.size() != 3)
            throw std::runtime_error("--surface needs --origin X,Y,Z and --insertion X,Y,Z (the line of action, mm)");
        const build::TriangleSurface surf = build::read_surface(a.surface);
        if (const std::string bad = build::check_closed(surf); !bad.empty())
            throw std::runtime_error(fmt::format("{}: {}", a.surface, bad));
        spec.surface_vertices = surf.vertices;
        spec.surface_triangles = surf.triangles;
        spec.origin = {a.origin[0], a.origin[1], a.origin[2]};
        spec.insertion = {a.insertion[0], a.insertion[1], a.insertion[2]};
    }
    spec.element_size = a.size;
    spec.passive = build::passive_tissue_preset(a.passive);
    spec.passive.law = a.passive_law == "mat181" ? build::PassiveLaw::mat181 : build::PassiveLaw::ogden;
    spec.fibres.surface_fibres = a.fibres;
    spec.fibres.volume_rings = a.volume_rings;
    spec.fibres.pennation_deg = a.pennation >= 0 ? a.pennation : arch.pennation_deg.value_or(0.0);
    spec.active.activation = a.activation;
    if (!a.activation_curve.empty()) spec.active.activation_curve = read_unit_signal_csv(a.activation_curve);
    if (!a.excitation_curve.empty()) spec.active.excitation_curve = read_unit_signal_csv(a.excitation_curve);
    spec.active.tau_act = a.tau_act;
    spec.active.tau_deact = a.tau_deact;
    const build::BuiltMuscle built = build::build_muscle(spec);
    std::ofstream out(a.output);
    out << "*KEYWORD\n*TITLE\n" << a.muscle << " (myodyn build muscle)\n"
        << build::muscle_keywords(spec, built, build::IdBase{}) << "*END\n";
    std::cout << build::muscle_report(spec, built) << "deck written to " << a.output << "\n";
    return 0;
}

struct BuildBicepsArgs {
    std::string output = "biceps.k", ends = "both", passive = "bosboom";
    double activation = 0, size = 5, end_time = 30;
    bool no_ball = false, lengthening = false;
    std::vector<double> tendon_lengths;  // origin,insertion (mm); empty: no tendons
};

int build_biceps(const BuildBicepsArgs& a) {
    build::BicepsOptions o;
    o.activation = a.activation;
    o.element_size = a.size;
    o.end_time = a.end_time;
    o.ball = !a.no_ball;
    o.lengthening = a.lengthening;
    o.passive = build::passive_tissue_preset(a.passive);
    o.ends = a.ends == "one" ? build::BicepsEnds::one_fixed : build::BicepsEnds::both_fixed;
    if (!a.tendon_lengths.empty()) {
        if (a.tendon_lengths.size() != 2)
            throw std::runtime_error("--tendon-lengths needs two lengths, origin,insertion (mm)");
        o.tendon_origin = a.tendon_lengths[0];
        o.tendon_insertion = a.tendon_lengths[1];
    }
    const build::BicepsModel m = build::build_biceps(o);
    std::ofstream(a.output) << m.deck;
    std::cout << m.report << "deck written to " << a.output << "\n";
    return 0;
}

struct StudyArgs {
    std::string output = "results/biceps", resolution = "coarse", passive = "bosboom";
    std::vector<double> activations{0.0, 0.05, 0.1, 0.2, 0.5, 1.0};
    int jobs = 2;
    bool no_plate = false;
    double rise = -1, delay = -1, contraction_time = -1, contraction_rise = -1, reference = -1;  // < 0: default
    std::vector<std::string> cases{"shortening", "lengthening", "impact"};
};

int study_biceps(const StudyArgs& a) {
    study::BicepsStudyOptions o;
    o.out_dir = a.output;
    o.activations.assign(a.activations.begin(), a.activations.end());
    o.jobs = a.jobs;
    o.passive = a.passive;
    o.plate = !a.no_plate;
    if (a.rise >= 0) o.activation_rise = a.rise;
    if (a.contraction_time > 0) o.contraction_time = a.contraction_time;
    if (a.contraction_rise >= 0) o.contraction_rise = a.contraction_rise;
    if (a.reference > 0) o.reference_indentation = a.reference;
    if (a.delay >= 0) {
        o.impact_time += a.delay - o.impact_delay;  // same time after the impact
        o.impact_delay = a.delay;
    }
    if (a.resolution == "paper") o.element_size = 5.0;
    else if (a.resolution != "coarse") throw std::runtime_error("--resolution must be coarse or paper");
    auto has = [&](const char* c) { return std::find(a.cases.begin(), a.cases.end(), c) != a.cases.end(); };
    o.shortening = has("shortening");
    o.lengthening = has("lengthening");
    o.impact = has("impact");
    const auto results = study::run_biceps_study(o, std::cout);
    const std::size_t normal = static_cast<std::size_t>(
        std::count_if(results.begin(), results.end(), [](const auto& r) { return r.status == "normal"; }));
    std::cout << fmt::format("\nreport: {}/report.md  table: {}/results.csv  ({} of {} runs normal)\n", a.output, a.output,
                             normal, results.size());
    if (normal == results.size()) return 0;
    fmt::print(stderr, "myodyn: error: {} run(s) ended abnormally:\n{}", results.size() - normal, study::abnormal_runs(results));
    return 1;
}

}  // namespace

void add_build_and_study_commands(CLI::App& app, std::function<int()>& dispatch) {
    CLI::App* build = app.add_subcommand("build", "write built-in models as keyword decks");
    build->require_subcommand(1);

    auto bm = std::make_shared<BuildMuscleArgs>();
    CLI::App* muscle = build->add_subcommand("muscle", "a fusiform muscle from data/muscles.csv: Ogden tets + MAT_156 fibres");
    muscle->add_option("--muscle", bm->muscle, "row of the muscle table (default biceps_brachii_long_head)");
    muscle->add_option("--table", bm->table, "muscle table CSV (default data/muscles.csv)");
    muscle->add_option("-o,--output", bm->output, "deck to write");
    muscle->add_option("--length", bm->length,
                       "origin-to-insertion length, mm: the belly plus any tendons (default: optimal muscle length, else "
                       "optimal fibre length)");
    muscle->add_option("--radius", bm->radius, "maximum radius, mm (default: from the PCSA)");
    muscle->add_option("--end-radius", bm->end_radius,
                       "tendon disc radius, mm (default 5; with --tendon-lengths sized for 25 MPa at the peak force)")
        ->check(CLI::PositiveNumber);
    muscle->add_option("--tendon-lengths", bm->tendon_lengths,
                       "origin and insertion tendon lengths O,I, mm (part 3, *MAT_ELASTIC; default none)")
        ->delimiter(',');
    muscle->add_option("--tendon-modulus", bm->tendon_modulus, "tendon Young's modulus, GPa (default 1.2)")
        ->check(CLI::PositiveNumber);
    muscle->add_option("--size", bm->size, "element size, mm (default 5, as the paper)");
    muscle->add_option("--fibres", bm->fibres, "surface fibres");
    muscle->add_option("--volume-rings", bm->volume_rings, "rings of fibres inside the volume");
    muscle->add_option("--pennation", bm->pennation, "fibre angle to the line of action, degrees (default: the table row's)")
        ->check(CLI::Range(0.0, 59.999));
    muscle->add_flag("--check-table", bm->check_table, "print the table's derived-quantity check (flagged rows with the numbers) and stop");
    muscle->add_option("--passive", bm->passive, "passive Ogden set: viva (Zhai 2019, default) or bosboom (Bosboom 2001)")
        ->check(CLI::IsMember({"viva", "bosboom"}));
    muscle->add_option("--passive-law", bm->passive_law,
                       "ogden (*MAT_OGDEN_RUBBER, default) or mat181 (*MAT_181 with the Ogden set's uniaxial curve)")
        ->check(CLI::IsMember({"ogden", "mat181"}));
    muscle->add_option("--activation", bm->activation, "constant activation in [0, 1]")->check(CLI::Range(0.0, 1.0));
    auto* act_curve = muscle->add_option("--activation-curve", bm->activation_curve, "activation a(t): CSV of time (ms),a");
    muscle->add_option("--excitation-curve", bm->excitation_curve,
                       "excitation u(t), CSV of time (ms),u, through first-order activation dynamics from a(0) = 0")
        ->excludes(act_curve);
    muscle->add_option("--tau-act", bm->tau_act, "activation time constant, ms (with --excitation-curve)")
        ->check(CLI::PositiveNumber);
    muscle->add_option("--tau-deact", bm->tau_deact, "deactivation time constant, ms (with --excitation-curve)")
        ->check(CLI::PositiveNumber);
    muscle->add_option("--surface", bm->surface, "closed surface to mesh instead of the fusiform shape (.stl, .obj, .vtp, .vtk)");
    muscle->add_option("--origin", bm->origin, "origin of the line of action X,Y,Z (mm; with --surface)")->delimiter(',');
    muscle->add_option("--insertion", bm->insertion, "insertion X,Y,Z (mm; with --surface)")->delimiter(',');
    muscle->callback([bm, &dispatch] { dispatch = [bm] { return build_muscle(*bm); }; });

    auto bb = std::make_shared<BuildBicepsArgs>();
    CLI::App* biceps = build->add_subcommand("biceps", "the paper's simple biceps test model (plate, optional 100 g ball)");
    biceps->add_option("-o,--output", bb->output, "deck to write");
    biceps->add_option("--ends", bb->ends, "fixed ends: one or both")->check(CLI::IsMember({"one", "both"}));
    biceps->add_option("--activation", bb->activation, "constant activation in [0, 1]");
    biceps->add_option("--size", bb->size, "element size, mm");
    biceps->add_option("--end-time", bb->end_time, "end time, ms");
    biceps->add_option("--passive", bb->passive, "passive Ogden set: bosboom (Bosboom 2001, default) or viva (Zhai 2019)")
        ->check(CLI::IsMember({"viva", "bosboom"}));
    biceps->add_flag("--no-ball", bb->no_ball, "leave out the rigid ball");
    biceps->add_flag("--lengthening", bb->lengthening, "negative peak isometric stress (paper Fig. 15)");
    biceps->add_option("--tendon-lengths", bb->tendon_lengths,
                       "origin and insertion tendon lengths O,I beyond the 115.7 mm belly, mm (default none)")
        ->delimiter(',');
    biceps->callback([bb, &dispatch] { dispatch = [bb] { return build_biceps(*bb); }; });

    CLI::App* study = app.add_subcommand("study", "run the paper's studies and report");
    study->require_subcommand(1);
    auto sa = std::make_shared<StudyArgs>();
    CLI::App* sb = study->add_subcommand("biceps", "shortening, lengthening and isometric ball impact vs activation");
    sb->add_option("-o,--output", sa->output, "output folder");
    sb->add_option("--activation", sa->activations, "activation levels")->delimiter(',');
    sb->add_option("--jobs", sa->jobs, "cases run in parallel");
    sb->add_option("--resolution", sa->resolution, "coarse (10 mm) or paper (5 mm)");
    sb->add_option("--passive", sa->passive, "passive Ogden set: bosboom (Bosboom 2001, default) or viva (Zhai 2019)")
        ->check(CLI::IsMember({"viva", "bosboom"}));
    sb->add_flag("--no-plate", sa->no_plate, "leave out the rigid plate under the muscle");
    sb->add_option("--rise", sa->rise, "activation rise time of the impact runs, ms (0 = step)")
        ->check(CLI::NonNegativeNumber);
    sb->add_option("--contraction-rise", sa->contraction_rise, "activation rise time of the shortening/lengthening runs, ms")
        ->check(CLI::NonNegativeNumber);
    sb->add_option("--reference-indentation", sa->reference, "depth of the secant stiffness, mm (default 5)")
        ->check(CLI::PositiveNumber);
    sb->add_option("--impact-delay", sa->delay, "time the ball reaches the muscle, ms")->check(CLI::PositiveNumber);
    sb->add_option("--contraction-time", sa->contraction_time, "end time of the shortening/lengthening runs, ms")
        ->check(CLI::PositiveNumber);
    sb->add_option("--cases", sa->cases, "shortening,lengthening,impact")->delimiter(',');
    sb->callback([sa, &dispatch] { dispatch = [sa] { return study_biceps(*sa); }; });
}

}  // namespace myodyn::app
