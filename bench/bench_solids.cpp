// ns per element-cycle of the force phase (compute_internal_forces: kernels + node gather) for the
// solid formulations wired in issue 5, measured back to back in one run so that their ratios are
// meaningful on a loaded machine:
//   tet10_ogden1   tet4 ELFORM 10, VIVA+ Ogden (mu 8e-7 GPa, alpha 8, PR 0.49)   (reference)
//   tet13_ogden1   tet4 ELFORM 13 (nodal pressure), same law
//   hex1_ogden1    hex8 ELFORM 1, IHQ 5 (total-Lagrangian FB stiffness), same law
//   hex1v_ogden1   hex8 ELFORM 1, IHQ 1 (viscous), same law
//   hex2_ogden1    hex8 ELFORM 2 (8 points, F-bar), same law
//   hex1_ogden2    hex8 ELFORM 1, IHQ 5, the 2-term set with a negative pair (non-integer alpha)
// Each figure is the best of `repeats` timings of `reps` force phases on one thread, and on two
// (the last column; the same model, OpenMP over the element tasks) (the best is
// the least disturbed by other processes); the OpenRadioss bar (670 ns, Ogden hex8, one core) is
// the brief's figure. With a case name as argument, runs only that case `reps` times (for
// callgrind: valgrind --tool=callgrind --toggle-collect='myodyn::solver::compute_internal_forces*'
// build/elem/bench/bench_solids hex1_ogden1 3).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_models.hpp"

namespace {

using namespace myodyn;

// nx x ny x nz unit cubes as hexahedra (LS-DYNA node order).
Model make_hex_block(int nx, int ny, int nz, const Material& material, int elform, int ihq) {
    Model m;
    auto nid = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                m.node_ids.push_back(nid(i, j, k) + 1);
                m.x0.insert(m.x0.end(), {1.0 * i, 1.0 * j, 1.0 * k});
            }
    m.v0.assign(m.x0.size(), 0.0);
    m.materials.push_back(material);
    m.sections.push_back(Section{1, SectionKind::solid, elform, 0, {}});
    Part p{1, "block", 0, 0, {}};
    p.hourglass_ihq = ihq;
    p.hourglass_qm = 0.1;
    m.parts.push_back(p);
    ElementBlock b;
    b.type = ElementType::hex8;
    b.part = 0;
    b.nodes_per_element = 8;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const int c[8] = {nid(i, j, k),     nid(i + 1, j, k),     nid(i + 1, j + 1, k),     nid(i, j + 1, k),
                                  nid(i, j, k + 1), nid(i + 1, j, k + 1), nid(i + 1, j + 1, k + 1), nid(i, j + 1, k + 1)};
                b.nodes.insert(b.nodes.end(), c, c + 8);
                b.element_ids.push_back(++b.n_elements);
            }
    m.blocks.push_back(std::move(b));
    m.control.end_time = 1e30;
    build_node_gather(m);
    return m;
}

Model make_tet_block(int elform, bool two_terms) {
    Model m = bench::make_block(20, 20, 17, bench::ogden_material(two_terms));  // 40,800 tets
    m.sections[0].elform = elform;
    return m;
}

struct Case {
    const char* name;
    Model (*make)();
};

const Case k_cases[] = {
    {"tet10_ogden1", [] { return make_tet_block(10, false); }},
    {"tet13_ogden1", [] { return make_tet_block(13, false); }},
    {"hex1_ogden1", [] { return make_hex_block(40, 40, 25, bench::ogden_material(false), 1, 5); }},
    {"hex1v_ogden1", [] { return make_hex_block(40, 40, 25, bench::ogden_material(false), 1, 1); }},
    {"hex2_ogden1", [] { return make_hex_block(40, 40, 25, bench::ogden_material(false), 2, 0); }},
    {"hex1_ogden2", [] { return make_hex_block(40, 40, 25, bench::ogden_material(true), 1, 5); }},
};

struct Fixture {
    Model model;
    State state;
    Workspace ws;
    explicit Fixture(Model m) : model(std::move(m)) {
        ws.end_time = 1e30;
        solver::initialise(model, state, ws);
        bench::perturb(model, state, 0.03);  // F != I everywhere (strains of a few %)
    }
};

double ns_per_element_cycle(Fixture& f, int reps, int repeats) {
    const real_t dt = 0.1 * f.state.dt;
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < reps; ++i) solver::compute_internal_forces(f.model, f.state, f.ws, dt);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        best = std::min(best, s);
    }
    return 1e9 * best / (static_cast<double>(reps) * static_cast<double>(f.model.n_elements()));
}

}  // namespace

int main(int argc, char** argv) {
    omp_set_num_threads(1);
    if (argc > 1) {
        for (const Case& c : k_cases)
            if (std::strcmp(argv[1], c.name) == 0) {
                Fixture f(c.make());
                const int n = argc > 2 ? std::atoi(argv[2]) : 3;
                const real_t dt = 0.1 * f.state.dt;
                for (int i = 0; i < n; ++i) solver::compute_internal_forces(f.model, f.state, f.ws, dt);
                double check = 0;
                for (real_t x : f.state.f_int) check += std::fabs(x);
                std::printf("%s: %d x %d elements, sum |f_int| = %.17g\n", c.name, n,
                            static_cast<int>(f.model.n_elements()), check);
                return 0;
            }
        std::fprintf(stderr, "bench_solids: unknown case %s\n", argv[1]);
        return 2;
    }
    std::printf("%-14s %10s %10s %12s %22s %12s\n", "case", "elements", "ns/el-cyc", "670 ns / x", "", "2 threads");
    double reference = 0;
    for (const Case& c : k_cases) {
        Fixture f(c.make());
        omp_set_num_threads(1);
        const double ns = ns_per_element_cycle(f, 10, 5);
        omp_set_num_threads(2);
        const double ns2 = ns_per_element_cycle(f, 10, 5);
        if (reference == 0) reference = ns;
        std::printf("%-14s %10d %10.1f %12.2f   (x %.2f of tet10) %12.1f\n", c.name, static_cast<int>(f.model.n_elements()),
                    ns, 670.0 / ns, ns / reference, ns2);
    }
    return 0;
}
