// ns per truss-cycle of *MAT_156 with tabulated curves (the benchmark decks' form: SVS, SVR and
// SSP all *DEFINE_CURVE tables, constant ALM), on one thread:
//   Mat156Law      Mat156::evaluate alone (the material point: activation, cached curve look-ups)
//   Mat156Kernel   element::truss_muscle_forces over the block (geometry, law, corner forces, dt)
//   Mat156Cycle    a whole cycle of the block (updates, gather, accelerations, dt) with the
//                  implicit dampers (solver/muscle_damping.hpp, the default: Newton solve per cycle)
//   Mat156CycleExplicitDampers   the same with --muscle-damping explicit (LS-DYNA's scheme)
// The trusses (100 fibres x 1,000 segments) stretch and shorten between cycles, so every cached
// segment moves a little as in a run.
// Run:   build/release/bench/bench_muscle --benchmark_counters_tabular=true
// Count: build/release/bench/bench_muscle count [N]   (N kernel passes, for callgrind, one line:
//   valgrind --tool=callgrind --toggle-collect='myodyn::element::truss_muscle_forces*'
//       build/release/bench/bench_muscle count N; Ir(N = 13) - Ir(N = 3) over 10 x 100,000 is
//   the steady-state count per truss-cycle: the first pass walks every cached segment from 0)
#include <cstdio>
#include <cstring>
#include <string>

#include <benchmark/benchmark.h>
#include <omp.h>

#include "bench_models.hpp"
#include "element/truss_muscle.hpp"
#include "solver/muscle_damping.hpp"

namespace {

using namespace myodyn;

// The fibre model of bench_models.hpp with the passive law as a table too (SSP < 0), as the
// benchmark decks have it.
struct MuscleFixture {
    Model model;
    State state;
    Workspace ws;
    explicit MuscleFixture(MuscleDampingScheme scheme = MuscleDampingScheme::implicit)
        : model(bench::make_fibres(100, 1000)) {
        model.control.muscle_damping = scheme;
        auto& mm = std::get<MuscleMaterial>(model.materials[0].law);
        const material::Mat156Params& p = mm.params;
        build::CurvePoints passive = build::sample_function(
            [&](real_t x) { return material::hill::passive_exponential(x, p.ssm, p.cer); }, 0.0, 1.5,
            std::vector<real_t>{1.0}, build::SamplingOptions{1e-4, 16, 20000});
        model.curves.push_back(build::to_curve(3, passive));
        mm.params.ssp = -3;
        mm.ssp_curve = 2;
        ws.end_time = 1e30;
        solver::initialise(model, state, ws);
    }
};

MuscleFixture& fixture() {
    static MuscleFixture f;
    return f;
}

// One kernel pass over the block at t(n+1) with a small velocity field (lengths change).
element::RangeResult kernel_pass(MuscleFixture& f) {
    const ElementBlock& b = f.model.blocks[0];
    const element::StepInput in{f.state.x.data(), f.state.v.data(), 1e-3, f.model.control.bulk_q1,
                                f.model.control.bulk_q2};
    const element::MuscleStepInput mi{f.state.mass.data(), f.state.time};
    return element::truss_muscle_forces(b, *f.ws.muscle_laws[0], f.model.sections[0].area, f.state.blocks[0],
                                        f.state.blocks[0].muscle_state, in, mi, 0, b.n_elements,
                                        f.ws.corner_force.data(), f.ws.elem_dt[0].data());
}

void set_counter(benchmark::State& st, const MuscleFixture& f) {
    st.counters["s_per_truss_cycle"] = benchmark::Counter(
        static_cast<double>(f.model.n_elements()),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Law(benchmark::State& st) {
    MuscleFixture& f = fixture();
    const material::Mat156& law = *f.ws.muscle_laws[0];
    auto& states = f.state.blocks[0].muscle_state;
    const std::size_t n = states.size();
    // Lengths spread over 0.85..1.25 and moved back and forth by 1e-3 between passes.
    std::vector<real_t> base(n);
    for (std::size_t e = 0; e < n; ++e) base[e] = 0.85 + 0.4 * static_cast<real_t>(e % 997) / 997;
    real_t sum = 0, phase = 0;
    for (auto _ : st) {
        phase = phase > 0 ? -1e-3 : 1e-3;
        for (std::size_t e = 0; e < n; ++e) {
            material::Mat156::Kinematics k;
            k.length = base[e] + phase;
            k.length_rate = phase;
            k.initial_length = 1.05;
            k.area = 1.0;
            k.time = phase;
            sum += law.evaluate(k, states[e], states[e]).force;
        }
    }
    benchmark::DoNotOptimize(sum);
    set_counter(st, f);
}

void BM_Kernel(benchmark::State& st) {
    omp_set_num_threads(1);
    MuscleFixture& f = fixture();
    for (auto _ : st) {
        benchmark::DoNotOptimize(kernel_pass(f).dt_min);
        benchmark::DoNotOptimize(f.ws.corner_force.data());
    }
    set_counter(st, f);
}

void run_cycles(benchmark::State& st, MuscleFixture& f) {
    omp_set_num_threads(1);
    for (auto _ : st) {
        solver::advance_one_cycle(f.model, f.state, f.ws);
        benchmark::DoNotOptimize(f.state.x.data());
    }
    set_counter(st, f);
    if (f.ws.muscle_damping) st.counters["newton_max"] = f.ws.muscle_damping->max_iterations();
}

void BM_Cycle(benchmark::State& st) { run_cycles(st, fixture()); }

void BM_CycleExplicitDampers(benchmark::State& st) {
    static MuscleFixture f(MuscleDampingScheme::explicit_);
    run_cycles(st, f);
}

BENCHMARK(BM_Law)->Name("Mat156Law")->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Kernel)->Name("Mat156Kernel")->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cycle)->Name("Mat156Cycle")->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CycleExplicitDampers)->Name("Mat156CycleExplicitDampers")->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 2 && std::strcmp(argv[1], "count") == 0) {
        const int n = argc >= 3 ? std::stoi(argv[2]) : 3;
        MuscleFixture& f = fixture();
        real_t dt = 0;
        for (int i = 0; i < n; ++i) dt += kernel_pass(f).dt_min;
        std::printf("%d kernel passes x %lld trusses (dt sum %g)\n", n, static_cast<long long>(f.model.n_elements()), dt);
        return 0;
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
