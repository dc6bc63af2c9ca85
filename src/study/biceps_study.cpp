#include "study/biceps_study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <omp.h>

#include "build/biceps_model.hpp"
#include "io/compile.hpp"
#include "output/history_writers.hpp"
#include "output/vtu_writer.hpp"
#include "solver/explicit_solver.hpp"
#include "study/study_report.hpp"
#include "study/trace.hpp"

namespace myodyn::study {

namespace {

namespace fs = std::filesystem;

struct PreparedCase {
    CaseResult result;
    std::string deck_path;
    id_t watch_node = 0;  // free end or impact point
    id_t ball_node = 0;   // a node of the rigid ball (impact)
    real_t ball_mass = 0;
    real_t impact_time = 0;  // ms: when the ball reaches the muscle
    real_t reference_indentation = 0;  // mm
};

PreparedCase prepare_case(const BicepsStudyOptions& o, const std::string& kind, real_t activation) {
    build::BicepsOptions b;
    b.activation = activation;
    b.element_size = o.element_size;
    b.surface_fibres = o.surface_fibres;
    b.ball = kind == "impact";
    b.ends = kind == "impact" ? build::BicepsEnds::both_fixed : build::BicepsEnds::one_fixed;
    b.lengthening = kind == "lengthening";
    b.end_time = kind == "impact" ? o.impact_time : o.contraction_time;
    b.output_interval = 0.1;
    b.plate = o.plate;
    b.gravity = o.gravity;
    b.passive = build::passive_tissue_preset(o.passive);
    b.activation_rise = kind == "impact" ? o.activation_rise : o.contraction_rise;
    if (kind == "impact") {
        b.time_step_scale = o.impact_time_step_scale;
        b.ball_gap = std::max(real_t{0.5}, o.impact_delay * b.ball_speed);
    }
    const build::BicepsModel model = build::build_biceps(b);
    PreparedCase c;
    c.result.kind = kind;
    c.result.activation = activation;
    c.result.name = fmt::format("{}_a{:.3f}", kind, activation);
    const fs::path dir = fs::path(o.out_dir) / c.result.name;
    fs::create_directories(dir);
    c.deck_path = (dir / "deck.k").string();
    std::ofstream(c.deck_path) << model.deck;
    std::ofstream((dir / "builder_report.txt").string()) << model.report;
    c.watch_node = kind == "impact" ? model.impact_node : model.free_end_node;
    c.ball_node = model.ball_node;
    c.ball_mass = b.ball_mass;
    c.impact_time = kind == "impact" ? b.ball_gap / b.ball_speed : 0;
    c.reference_indentation = o.reference_indentation;
    return c;
}

// Peak of the watched displacement: |ux| of the free end (contraction), -uz of the impact point.
// For the impact, the indentation is measured from where the impact point is when the ball
// arrives (the isometric contraction has moved it a little by then), after that time.
void measure(PreparedCase& c, const NodeTrace& watch, const NodeTrace* ball) {
    CaseResult& r = c.result;
    const bool impact = r.kind == "impact";
    real_t z_arrival = 0;
    for (std::size_t i = 0; i < watch.time.size(); ++i)
        if (impact && watch.time[i] <= c.impact_time) z_arrival = watch.displacement[i][2];
    for (std::size_t i = 0; i < watch.time.size(); ++i) {
        const real_t d = impact ? z_arrival - watch.displacement[i][2] : std::fabs(watch.displacement[i][0]);
        r.time.push_back(watch.time[i]);
        r.displacement.push_back(d);
        if (impact && watch.time[i] < c.impact_time) continue;
        if (d > r.peak_displacement) {
            r.peak_displacement = d;
            r.peak_time = watch.time[i];
        }
    }
    if (!impact || ball == nullptr || ball->time.size() < 3) return;
    // Impact force on the ball at the time of maximum displacement: m dv/dt by central differences
    // of the ball's vertical velocity (sampled every 0.1 ms), averaged over +-0.3 ms.
    const auto& t = ball->time;
    std::size_t k = 0;
    while (k + 1 < t.size() && t[k] < r.peak_time) ++k;
    const std::size_t lo = k >= 3 ? k - 3 : 0, hi = std::min(t.size() - 1, k + 3);
    if (hi > lo) r.peak_force = c.ball_mass * (ball->velocity[hi][2] - ball->velocity[lo][2]) / (t[hi] - t[lo]);
    if (r.peak_displacement > 0) r.stiffness = r.peak_force / r.peak_displacement;
    r.rebound_speed = ball->velocity.back()[2];
    // Secant stiffness at the reference indentation: the ball's own travel since it arrived, and
    // its speed where that travel first reaches d_ref (linear between samples).
    std::size_t a = 0;
    while (a + 1 < t.size() && t[a + 1] <= c.impact_time) ++a;
    const real_t z0 = ball->displacement[a][2], v0 = ball->velocity[a][2];
    const real_t d_ref = c.reference_indentation;
    for (std::size_t i = a + 1; i < t.size(); ++i) {
        const real_t d1 = z0 - ball->displacement[i][2];
        if (d1 < d_ref) continue;
        const real_t d0 = z0 - ball->displacement[i - 1][2];
        const real_t w = d1 > d0 ? (d_ref - d0) / (d1 - d0) : 1.0;
        const real_t v = ball->velocity[i - 1][2] + w * (ball->velocity[i][2] - ball->velocity[i - 1][2]);
        r.secant_stiffness = c.ball_mass * (v0 * v0 - v * v) / (d_ref * d_ref);
        break;
    }
}

void run_case(PreparedCase& c) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const io::CompileResult cr = io::load_deck(c.deck_path);
        if (!cr.unsupported.empty()) {
            c.result.status = "error: unsupported " + cr.unsupported.front().what;
            return;
        }
        const Model& m = cr.model;
        std::vector<index_t> nodes{m.find_node(c.watch_node)};
        if (c.ball_node != 0) nodes.push_back(m.find_node(c.ball_node));
        TraceRecorder trace(nodes, 0.1);
        // Each case keeps what `myodyn run` would write: the CSV histories its *DATABASE_* cards
        // ask for and the ParaView series (states.pvd) at its *DATABASE_BINARY_D3PLOT interval.
        const std::string dir = fs::path(c.deck_path).parent_path().string();
        const real_t t_end = m.control.end_time;
        std::vector<std::unique_ptr<output::OutputWriter>> writers = output::make_csv_histories(m, dir, t_end);
        if (m.output.d3plot_dt > 0) writers.push_back(std::make_unique<output::VtuSeries>(dir, m.output.d3plot_dt));
        std::vector<solver::Observer*> observers{&trace};
        for (auto& w : writers) observers.push_back(w.get());
        State state;
        Workspace ws;
        solver::RunOptions opt;
        opt.threads = 1;
        const solver::RunResult res = solver::run(m, state, ws, observers, opt);
        c.result.status = res.status == solver::RunStatus::normal ? "normal" : "unstable: " + res.message;
        c.result.energy_error = state.energy.balance_error();
        measure(c, trace.traces()[0], c.ball_node != 0 ? &trace.traces()[1] : nullptr);
    } catch (const std::exception& e) {
        c.result.status = std::string("error: ") + e.what();
    }
    c.result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<CaseResult> run_biceps_study(const BicepsStudyOptions& o, std::ostream& log) {
    fs::create_directories(o.out_dir);
    // Gmsh keeps global state: build every deck first, one after the other.
    std::vector<PreparedCase> cases;
    for (const char* kind : {"shortening", "lengthening", "impact"}) {
        const std::string k(kind);
        if ((k == "shortening" && !o.shortening) || (k == "lengthening" && !o.lengthening) ||
            (k == "impact" && !o.impact))
            continue;
        for (real_t a : o.activations) {
            cases.push_back(prepare_case(o, k, a));
            log << fmt::format("built {}\n", cases.back().result.name);
        }
    }
    std::atomic<std::size_t> next{0};
    std::mutex log_mutex;
    auto worker = [&] {
        for (std::size_t i = next++; i < cases.size(); i = next++) {
            run_case(cases[i]);
            std::lock_guard<std::mutex> lock(log_mutex);
            const CaseResult& r = cases[i].result;
            log << fmt::format("{:<24} {:<10} peak {:.4g} mm at {:.4g} ms  ({:.1f} s)\n", r.name, r.status.substr(0, 60),
                               r.peak_displacement, r.peak_time, r.wall_seconds)
                << std::flush;
        }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < std::max(1, o.jobs); ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    std::vector<CaseResult> results;
    for (auto& c : cases) results.push_back(std::move(c.result));
    write_biceps_results(o, results);
    return results;
}

}  // namespace myodyn::study
