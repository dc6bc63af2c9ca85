// Cost of the output layer (issue 7 goals: a VTU state of a 1M-element model under 1.5 s on one
// core; output adds under 5 % to a run that writes 100 states). One thread throughout.
//   VtuFirstState  encode_vtu of a 1.02M-tet block (108 x ... cubes): the first state of a run,
//                  ids and topology compressed too
//   VtuState       a later state (VtuEncoder reused: point and cell data only)
//   VtuWrite       a later state encoded and written through a temporary file and a rename
// The run-overhead goal is estimated from these and the cycle cost (docs/performance.md); a
// whole-run benchmark (with and without writers) is still to be added.
// Run: build/release/bench/bench_output --benchmark_counters_tabular=true
#include <cmath>
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>
#include <omp.h>

#include "bench_models.hpp"
#include "output/file_io.hpp"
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
    const output::VtuEncoder encoder(f.model);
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
    const output::VtuEncoder encoder(f.model);
    const auto dir = std::filesystem::temp_directory_path() / "myodyn_bench_output";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "state.vtu").string();
    for (auto _ : st) output::write_file_atomically(path, encoder.encode(f.state));
    set_element_counter(st, f.model);
    std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK(BM_VtuFirstState)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VtuState)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_VtuWrite)->Unit(benchmark::kMillisecond)->Iterations(5);

BENCHMARK_MAIN();
