// Regression of the whole coarse biceps study (`myodyn study biceps`, the default of `make demo`):
// 6 activation levels x (shortening, lengthening, isometric ball impact). The run's results.csv
// is compared with tests/regression/biceps_study/results.csv, row by row; the physical trends of
// the paper are asserted on the same runs. MYODYN_UPDATE_REFERENCE=1 rewrites the reference.
//
// Tolerances, and why:
// - case, kind, status: exact (a run that turns unstable, or stops being so, is a change).
// - activation: exact (it is an input).
// - peak displacement and force, both stiffnesses, rebound speed: 1e-4 relative. The reference is written
//   by the same compiler and Debian packages (GCC 12, Gmsh 4.11) as CI and every case runs on one
//   thread, so the same code reproduces it bit for bit; the margin only absorbs printing. These
//   runs amplify round-off strongly (a soft belly buckled by its fibres, contact switching on and
//   off): when the session-3 kernel rewrites changed results at round-off level (eigen-solve,
//   truss kernel), the values moved by up to 6e-4 relative in shortening and impact and 1.3 % in
//   lengthening, and lengthening at a = 0.2 turned unstable; in session 4 the Ogden kernel
//   rewrite (projector assembly, 2e-16 relative on a material point) moved the impact's force at
//   the maximum by up to 3 %, its peak indentation by 0.3 % and lengthening by 4 %, every run
//   staying normal and every trend holding; in session 7 the implicit dampers' Newton tolerance
//   (1e-12 -> 1e-9 of the nodal velocities) moved impact and shortening values by up to 0.3 %,
//   and the division-free spectrum (round-off) impact values by 0.13 % and lengthening by 4.6 %.
//   So a legitimate round-off change
//   fails this test on purpose: check that the differences are of that kind and size, then
//   rewrite the reference (MYODYN_UPDATE_REFERENCE=1) in the same commit, saying so.
// - peak time: 0.15 ms absolute: it is sampled every 0.1 ms, and a flat maximum may move by one
//   sample under round-off.
// - energy error: 1e-4 absolute plus 1e-2 relative (a small difference of large energies).
// - wall seconds: not compared (machine load).
// Unstable runs (status other than "normal") are compared by status only: where a run stops
// after an element inverts is not a result.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "study/biceps_study.hpp"
#include "support/decks.hpp"

namespace myodyn::verification {
namespace {

namespace fs = std::filesystem;

using Row = std::map<std::string, std::string>;

std::vector<Row> read_rows(const fs::path& path) {
    std::ifstream in(path);
    std::vector<Row> rows;
    std::vector<std::string> header;
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
        if (header.empty()) {
            header = cells;
            continue;
        }
        Row r;
        for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) r[header[i]] = cells[i];
        rows.push_back(r);
    }
    return rows;
}

double num(const Row& r, const std::string& key) { return std::stod(r.at(key)); }

TEST(BicepsStudyRegression, CoarseStudyMatchesTheReferenceAndThePapersTrends) {
    study::BicepsStudyOptions o;  // the coarse default of `make demo`
    o.out_dir = test::temp_dir("biceps_study_regression");
    o.jobs = 1;                   // ctest runs tests side by side already
    std::ostringstream log;
    const auto results = study::run_biceps_study(o, log);
    ASSERT_EQ(results.size(), 18u) << log.str();

    const fs::path ref_path = fs::path(MYODYN_SOURCE_DIR) / "tests" / "regression" / "biceps_study" / "results.csv";
    const fs::path run_path = fs::path(o.out_dir) / "results.csv";
    if (const char* u = std::getenv("MYODYN_UPDATE_REFERENCE"); u != nullptr && std::string(u) == "1") {
        fs::create_directories(ref_path.parent_path());
        fs::copy_file(run_path, ref_path, fs::copy_options::overwrite_existing);
        GTEST_SKIP() << "reference rewritten: " << ref_path;
    }
    ASSERT_TRUE(fs::exists(ref_path)) << ref_path;
    const std::vector<Row> ref = read_rows(ref_path), run = read_rows(run_path);
    ASSERT_EQ(run.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
        const Row &a = run[i], &b = ref[i];
        const std::string what = b.at("case");
        ASSERT_EQ(a.at("case"), b.at("case"));
        EXPECT_EQ(a.at("kind"), b.at("kind")) << what;
        EXPECT_EQ(num(a, "activation"), num(b, "activation")) << what;
        EXPECT_EQ(a.at("status"), b.at("status")) << what;
        if (b.at("status") != "normal") continue;
        // Tolerances. The runs are deterministic, so they only have to absorb round-off changes of
        // the kernels (an optimisation that reorders a sum), and that is what they were measured
        // against (the pair-wise Ogden tet kernel of session 9 against the one before):
        // - shortening and the impacts: within 1e-4, except
        // - the paper's F/d at the maximum and the peak force: F is the ball's deceleration at the
        //   output sample of maximum indentation (central differences over +-0.3 ms), so a round-off
        //   change that moves the maximum by one sample changes it by ~7e-4 (a = 0.2): 2e-3;
        // - lengthening (negative peak stress: the force-velocity term is a source, not a damper,
        //   docs/materials/mat156.md) is chaotic: a 5e-13 mm difference at 1 ms grows ~100-fold per
        //   ms and reaches the millimetre by 7 ms, so round-off moved the peaks by up to 3.4 % and
        //   0.5 ms: 5 % and 0.6 ms. Its trend with activation is asserted below as for the others.
        const bool chaotic = b.at("kind") == "lengthening";
        for (const char* key : {"peak_displacement_mm", "stiffness_kn_per_mm", "secant_stiffness_kn_per_mm",
                                "peak_force_kn", "rebound_speed_mm_per_ms"}) {
            const std::string k = key;
            const double rel = chaotic ? 5e-2 : (k == "stiffness_kn_per_mm" || k == "peak_force_kn") ? 2e-3 : 1e-4;
            EXPECT_NEAR(num(a, key), num(b, key), rel * std::fabs(num(b, key)) + 1e-12) << what << " " << key;
        }
        EXPECT_NEAR(num(a, "peak_time_ms"), num(b, "peak_time_ms"), chaotic ? 0.6 : 0.15) << what;
        EXPECT_NEAR(num(a, "energy_error"), num(b, "energy_error"), 1e-4 + 1e-2 * std::fabs(num(b, "energy_error")))
            << what;
    }

    // The paper's trends over the runs that ended normally (Figs. 16 and 18): the free end moves
    // further the more the muscle is activated (shortening, and lengthening with a negative peak
    // stress); the ball indents the held muscle less the more it is activated.
    for (const std::string kind : {"shortening", "lengthening", "impact"}) {
        std::vector<const study::CaseResult*> normal;
        for (const auto& r : results)
            if (r.kind == kind && r.status == "normal") normal.push_back(&r);
        // With the transverse-compression tissue set (Bosboom et al. 2001) and smooth activation
        // rises every run ends normally, up to a = 1 in all three kinds.
        const std::size_t need = 6u;
        ASSERT_GE(normal.size(), need) << kind << ": fewer runs ended normally than the reference\n" << log.str();
        for (std::size_t i = 1; i < normal.size(); ++i) {
            if (kind == "impact") {
                EXPECT_LT(normal[i]->peak_displacement, normal[i - 1]->peak_displacement) << normal[i]->name;
                // Fig. 19: the active muscle is stiffer. Compared at equal indentation (the secant
                // at the reference depth); the paper's F/d at each run's own maximum is reported
                // but does not rise at low activation here (docs/studies/biceps.md, "Stiffness").
                EXPECT_GT(normal[i]->secant_stiffness, normal[i - 1]->secant_stiffness) << normal[i]->name;
                EXPECT_GT(normal[i]->rebound_speed, 0.0) << normal[i]->name;  // the momentum comes back
            } else
                EXPECT_GT(normal[i]->peak_displacement, normal[i - 1]->peak_displacement) << normal[i]->name;
        }
    }
    // Energy balance. Shortening and impact (PIS > 0): the fibres' dampers are implicit
    // (solver/muscle_damping.hpp) and the runs balance within 6e-6 (measured, TSSFAC 0.9); 1e-4
    // leaves room for round-off changes of the trajectories, and is 30 to 300 times below the
    // 0.3-5.8 % the explicit dampers gave on the same runs. The unactivated shortening run does
    // not move: its ratio is round-off over an energy of ~0 and is not bounded. Lengthening
    // (PIS < 0, the force-velocity term a source, kept explicit): the 3 %.
    for (const auto& r : results) {
        if (r.kind == "lengthening") {
            EXPECT_LT(r.energy_error, 0.03) << r.name;
        } else if (r.activation > 0) {
            EXPECT_LT(r.energy_error, 1e-4) << r.name;
        }
    }
    // Without activation the free end does not move (no gravity in the study).
    EXPECT_LT(results[0].peak_displacement, 1e-6) << results[0].name;
}

}  // namespace
}  // namespace myodyn::verification
