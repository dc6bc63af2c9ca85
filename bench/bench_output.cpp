// Cost of the output layer (issue 7 goals: a VTU state of a 1M-element model under 1.5 s on one
// core; output adds under 5 % to a run that writes 100 states). One thread throughout.
//   VtuFirstState  encode_vtu of a 1.02M-tet block (100 x 100 x 17 cubes): the first state of a
//                  run, ids and topology compressed too
//   VtuState       a later state (VtuEncoder reused: point and cell data only)
//   VtuWrite       a later state encoded and written through a temporary file and a rename
//   RunOutput/N/A  a whole run of a 12,000-tet block (a deck read like `myodyn run` reads it:
//                  bottom fixed, top moving) for about N cycles, once without writers and once
//                  with every writer `myodyn run` makes (CSV and LS-DYNA ASCII histories of 10
//                  nodes and 10 tets at ENDTIM/100, 101 VTU states); the two runs alternate, and
//                  the counters give each run's process CPU time, the overhead in percent from
//                  their difference, and from the time spent inside the writers (writers_pct);
//                  A = 1: VTU states written by the writer thread (the default), 0: synchronously;
//                  wall_overhead_pct: the same from the two runs' wall times
// Run: build/release/bench/bench_output --benchmark_counters_tabular=true
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <omp.h>

#include "bench_models.hpp"
#include "io/compile.hpp"
#include "output/file_io.hpp"
#include "output/history_writers.hpp"
#include "output/lsdyna_ascii.hpp"
#include "output/vtu_writer.hpp"

namespace {

using namespace myodyn;

// 100 x 100 x 17 cubes x 6 tets = 1,020,000 tets, deformed and moving (bench_models.hpp).
bench::Fixture& big() {
    static std::unique_ptr<bench::Fixture> f;
    if (!f) {
        f = std::make_unique<bench::Fixture>(bench::make_block(100, 100, 17, bench::elastic_material()), 0.05);
        // Stresses in every element, as a state of a running model has.
        solver::compute_internal_forces(f->model, f->state, f->ws, 1e-3);
    }
    return *f;
}

void set_element_counter(benchmark::State& st, const Model& m) {
    st.counters["elements"] = static_cast<double>(m.n_elements());
    st.counters["s_per_elem"] = benchmark::Counter(static_cast<double>(m.n_elements()),
                                                   benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
}

void BM_VtuFirstState(benchmark::State& st) {
    omp_set_num_threads(1);
    bench::Fixture& f = big();
    std::size_t bytes = 0;
    for (auto _ : st) {
        const std::string vtu = output::encode_vtu(f.model, f.state);
        bytes = vtu.size();
        benchmark::DoNotOptimize(vtu.data());
    }
    set_element_counter(st, f.model);
    st.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

void BM_VtuState(benchmark::State& st) {
    omp_set_num_threads(1);
    bench::Fixture& f = big();
    output::VtuEncoder encoder(f.model);
    std::size_t bytes = 0;
    for (auto _ : st) {
        const std::string vtu = encoder.encode(f.state);
        bytes = vtu.size();
        benchmark::DoNotOptimize(vtu.data());
    }
    set_element_counter(st, f.model);
    st.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

void BM_VtuWrite(benchmark::State& st) {
    omp_set_num_threads(1);
    bench::Fixture& f = big();
    output::VtuEncoder encoder(f.model);
    const auto dir = std::filesystem::temp_directory_path() / "myodyn_bench_output";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "state.vtu").string();
    for (auto _ : st) output::write_file_atomically(path, encoder.encode_pieces(f.state));
    set_element_counter(st, f.model);
    std::filesystem::remove_all(dir);
}

double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The deck of the run benchmark: a 20 x 20 x 5 block of 1 mm cubes (12,000 tets, *MAT_ELASTIC
// E = 1 GPa), the bottom face fixed, the top face given 1 m/s along x (it shears and rings).
std::string run_deck() {
    const Model b = bench::make_block(20, 20, 5, bench::elastic_material());
    std::string d = "*KEYWORD\n*TITLE\noutput overhead block\n*CONTROL_TERMINATION\n1.0\n*NODE\n";
    for (std::size_t n = 0; n < b.node_ids.size(); ++n)
        d += fmt::format("{},{},{},{}\n", b.node_ids[n], b.x0[3 * n], b.x0[3 * n + 1], b.x0[3 * n + 2]);
    d += "*ELEMENT_SOLID\n";
    const ElementBlock& blk = b.blocks[0];
    for (std::size_t e = 0; e < blk.element_ids.size(); ++e) {
        const index_t* c = &blk.nodes[4 * e];
        const auto id = [&](int k) { return b.node_ids[static_cast<std::size_t>(c[k])]; };
        d += fmt::format("{},1,{},{},{},{},{},{},{},{}\n", blk.element_ids[e], id(0), id(1), id(2), id(3), id(3), id(3),
                         id(3), id(3));
    }
    d += "*PART\nblock\n1,1,1\n*SECTION_SOLID\n1,10\n*MAT_ELASTIC\n1,1e-6,1.0,0.3\n*BOUNDARY_SPC_NODE\n";
    for (std::size_t n = 0; n < b.node_ids.size(); ++n)
        if (b.x0[3 * n + 2] == 0.0) d += fmt::format("{},0,1,1,1,0,0,0\n", b.node_ids[n]);
    d += "*INITIAL_VELOCITY_NODE\n";
    for (std::size_t n = 0; n < b.node_ids.size(); ++n)
        if (b.x0[3 * n + 2] == 5.0) d += fmt::format("{},1.0,0,0\n", b.node_ids[n]);
    d += "*DATABASE_HISTORY_NODE\n";
    for (int k = 0; k < 10; ++k) d += fmt::format("{}\n", b.node_ids[static_cast<std::size_t>(97 * k + 40)]);
    d += "*DATABASE_HISTORY_SOLID\n";
    for (int k = 0; k < 10; ++k) d += fmt::format("{}\n", 1 + 1111 * k);
    return d + "*END\n";
}

double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Calls the writers and adds up the time spent in them: wall time, read through the vDSO in
// ~20 ns (the process CPU clock is a system call, ~1 us, and would itself weigh at 2 calls per
// cycle); one thread, so wall time is CPU time unless the thread is preempted.
class TimedObservers final : public solver::Observer {
public:
    explicit TimedObservers(std::vector<std::unique_ptr<output::OutputWriter>>& w) : writers_(w) {}
    void on_start(const Model& m, const State& s) override {
        timed([&](solver::Observer& o) { o.on_start(m, s); });
    }
    void on_cycle(const Model& m, const State& s) override {
        timed([&](solver::Observer& o) { o.on_cycle(m, s); });
    }
    void on_finish(const Model& m, const State& s, solver::RunStatus r) override {
        timed([&](solver::Observer& o) { o.on_finish(m, s, r); });
    }
    double seconds = 0;

private:
    void timed(auto&& call) {
        const double t0 = wall_seconds();
        for (auto& w : writers_) call(*w);
        seconds += wall_seconds() - t0;
    }
    std::vector<std::unique_ptr<output::OutputWriter>>& writers_;
};

void BM_RunOutput(benchmark::State& st) {
    omp_set_num_threads(1);
    const auto dir = std::filesystem::temp_directory_path() / "myodyn_bench_run_output";
    std::filesystem::create_directories(dir);
    {
        std::ofstream(dir / "deck.k") << run_deck();
    }
    Model m = io::load_deck((dir / "deck.k").string()).model;
    // The end time of about N cycles from the initial step; every file at ENDTIM / 100.
    State s0;
    Workspace w0;
    w0.end_time = 1e30;
    solver::initialise(m, s0, w0);
    const real_t t_end = static_cast<real_t>(st.range(0)) * s0.dt;
    const real_t every = t_end / 100;
    for (real_t* dt : {&m.output.glstat_dt, &m.output.nodout_dt, &m.output.elout_dt, &m.output.spcforc_dt,
                       &m.output.matsum_dt})
        *dt = every;
    solver::RunOptions opt;
    opt.threads = 1;
    opt.end_time = t_end;
    double plain = 0, with_output = 0, in_writers = 0, run_wall = 0, plain_wall = 0;
    std::int64_t cycles = 0, states = 0;
    for (auto _ : st) {
        for (const bool output : {false, true}) {
            State s;
            Workspace ws;
            std::vector<std::unique_ptr<output::OutputWriter>> writers;
            const std::string out = (dir / "out").string();
            std::filesystem::remove_all(out);
            std::filesystem::create_directories(out);
            const double t0 = process_cpu_seconds(), wall0 = wall_seconds();
            if (output) {
                writers = output::make_csv_histories(m, out, t_end);
                for (auto& w : output::make_ascii_histories(m, out, t_end, &ws)) writers.push_back(std::move(w));
                writers.push_back(std::make_unique<output::VtuSeries>(out, every, st.range(1) != 0));
            }
            TimedObservers timed(writers);
            solver::Observer* obs[1] = {&timed};
            const solver::RunResult r = solver::run(m, s, ws, std::span<solver::Observer* const>(obs, output ? 1 : 0), opt);
            if (output) states = static_cast<std::int64_t>(dynamic_cast<output::VtuSeries&>(*writers.back()).states().size());
            writers.clear();  // files closed
            (output ? with_output : plain) += process_cpu_seconds() - t0;
            (output ? run_wall : plain_wall) += wall_seconds() - wall0;
            in_writers += timed.seconds;
            cycles = r.cycles;
        }
    }
    const auto n = static_cast<double>(st.iterations());
    st.counters["cycles"] = static_cast<double>(cycles);
    st.counters["vtu_states"] = static_cast<double>(states);
    st.counters["cpu_s_plain"] = plain / n;
    st.counters["cpu_s_output"] = with_output / n;
    // Two estimates of the overhead: the difference of the two runs' CPU times (noisy on a shared
    // machine) and, within the run with output, the time inside the writers over the rest.
    st.counters["overhead_pct"] = 100.0 * (with_output / plain - 1.0);
    st.counters["writers_pct"] = 100.0 * in_writers / (run_wall - in_writers);
    // What a user waits for: the wall time of the run with output over the run without (the
    // writer thread's work is hidden when a core is free for it).
    st.counters["wall_overhead_pct"] = 100.0 * (run_wall / plain_wall - 1.0);
    st.counters["ms_per_state"] = 1e3 * in_writers / n / static_cast<double>(std::max<std::int64_t>(states, 1));
    std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK(BM_VtuFirstState)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VtuState)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_VtuWrite)->Unit(benchmark::kMillisecond)->Iterations(5);
// Args: cycles, VTU states asynchronous (1) or written on the solver's thread (0).
BENCHMARK(BM_RunOutput)->Unit(benchmark::kSecond)->Iterations(3)->Args({2000, 0})->Args({2000, 1})->Args({10000, 0})->Args({10000, 1});

BENCHMARK_MAIN();
