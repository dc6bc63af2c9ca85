// Tendons of the parametric fusiform muscle (FusiformShape::tendon_origin/_insertion, issue 8):
// the conforming belly + tendon mesh, the tendon part's length and volume against the closed
// form, the fibres ending on the junction discs, force transmission through the tendons in the
// solver (both ends held: reaction = fibres' force; one end free: the belly shortens, the stiff
// tendon hardly strains), bad input, and zero tendon length = the shape without tendons, card
// for card. Verification tests: Gmsh trips AddressSanitizer (see muscle_mesh_test.cpp).
#include <algorithm>
#include <functional>
#include <cmath>
#include <numbers>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "build/muscle_builder.hpp"
#include "support/decks.hpp"

namespace myodyn::build {
namespace {

constexpr real_t k_force = 0.3;  // kN
constexpr real_t k_length = 80, k_tendon_o = 10, k_tendon_i = 15;  // mm: belly 55 mm
constexpr real_t k_end_radius = 4;                                 // mm: tendon area 50.3 mm^2

MuscleSpec tendon_muscle(real_t size = 4.0, real_t max_radius = 10.0) {
    MuscleSpec spec;
    spec.name = "tendon_muscle";
    spec.fusiform = fusiform_with_tendons(k_length, max_radius, k_end_radius, k_tendon_o, k_tendon_i);
    spec.element_size = size;
    spec.peak_force = k_force;
    spec.fibres.surface_fibres = 12;
    return spec;
}

// Axial extent and volume of the tets of one region.
struct RegionExtent {
    real_t z_min = 1e30, z_max = -1e30, volume = 0;
    std::size_t tets = 0;
    std::set<index_t> nodes;
};
RegionExtent extent(const TetMesh& mesh, TetRegion region) {
    RegionExtent r;
    for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
        if (mesh.region[e] != region) continue;
        const auto& t = mesh.tets[e];
        ++r.tets;
        r.volume += tet_volume(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]], mesh.nodes[t[3]]);
        for (index_t n : t) {
            r.z_min = std::min(r.z_min, mesh.nodes[n][2]);
            r.z_max = std::max(r.z_max, mesh.nodes[n][2]);
            r.nodes.insert(n);
        }
    }
    return r;
}

TEST(MuscleTendon, MeshIsValidAndTendonsHaveTheirLengthAndVolume) {
    MuscleSpec spec = tendon_muscle();
    const BuiltMuscle b = build_muscle(spec);
    ASSERT_EQ(b.mesh.region.size(), b.mesh.tets.size());
    EXPECT_GT(b.quality.min_volume, 0.0);
    EXPECT_GT(b.quality.min_quality, 0.1);
    EXPECT_NEAR(spec.fusiform.length, k_length - k_tendon_o - k_tendon_i, 1e-12);
    EXPECT_EQ(spec.insertion[2], k_length);
    const RegionExtent origin = extent(b.mesh, TetRegion::origin_tendon);
    const RegionExtent insertion = extent(b.mesh, TetRegion::insertion_tendon);
    const RegionExtent belly = extent(b.mesh, TetRegion::belly);
    EXPECT_EQ(origin.tets, b.n_tendon_tets[0]);
    EXPECT_EQ(insertion.tets, b.n_tendon_tets[1]);
    EXPECT_GT(origin.tets, 0u);
    EXPECT_GT(insertion.tets, 0u);
    // Lengths: the tendons span exactly their stretch of the axis.
    EXPECT_NEAR(origin.z_min, 0.0, 1e-9);
    EXPECT_NEAR(origin.z_max, k_tendon_o, 1e-9);
    EXPECT_NEAR(insertion.z_min, k_length - k_tendon_i, 1e-9);
    EXPECT_NEAR(insertion.z_max, k_length, 1e-9);
    EXPECT_NEAR(belly.z_min, k_tendon_o, 1e-9);
    EXPECT_NEAR(belly.z_max, k_length - k_tendon_i, 1e-9);
    // Volume against pi r^2 L: the faceted cylinder lies inside the round one (never larger), and
    // with at least 12 facets around (Mesh.MeshSizeFromCurvature) it holds at least the 12-gon's
    // share of the disc, 12 sin(2 pi / 12) / (2 pi) = 95.5 %.
    const real_t polygon_share = 12 * std::sin(2 * std::numbers::pi / 12) / (2 * std::numbers::pi);
    for (const auto& [r, length] : {std::pair{origin, k_tendon_o}, std::pair{insertion, k_tendon_i}}) {
        const real_t exact = std::numbers::pi * k_end_radius * k_end_radius * length;
        std::printf("tendon %.0f mm: %zu tets, volume %.4f mm^3 = %.4f of pi r^2 L\n", length, r.tets, r.volume,
                    r.volume / exact);
        EXPECT_LE(r.volume, exact * (1 + 1e-9));
        EXPECT_GE(r.volume, polygon_share * exact);
    }
    EXPECT_NEAR(b.tendon_volume[0], origin.volume, 1e-9 * origin.volume);
    EXPECT_NEAR(b.tendon_volume[1], insertion.volume, 1e-9 * insertion.volume);
    // The belly: the solid of revolution, as for the muscle without tendons (3 %, inside).
    real_t exact = 0;
    const int n = 2000;
    for (int i = 0; i <= n; ++i) {
        const real_t r = fusiform_radius(spec.fusiform, spec.fusiform.length * i / n);
        exact += ((i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2)) * std::numbers::pi * r * r;
    }
    exact *= spec.fusiform.length / n / 3;
    EXPECT_NEAR(belly.volume, exact, 0.03 * exact);
    EXPECT_LT(belly.volume, exact);
    // One conforming mesh: the junction discs' nodes belong to belly and tendon tets.
    for (int k = 0; k < 2; ++k) {
        ASSERT_FALSE(b.junctions[k].empty());
        const auto& tendon_nodes = k == 0 ? origin.nodes : insertion.nodes;
        for (index_t j : b.junctions[k]) {
            EXPECT_TRUE(tendon_nodes.count(j)) << "junction node " << j;
            EXPECT_TRUE(belly.nodes.count(j)) << "junction node " << j;
        }
    }
    // The origin and insertion sets are at the tendons' free ends.
    for (index_t e : b.ends.origin) EXPECT_TRUE(origin.nodes.count(e));
    for (index_t e : b.ends.insertion) EXPECT_TRUE(insertion.nodes.count(e));
}

TEST(MuscleTendon, FibresRunAlongTheBellyFromJunctionToJunction) {
    MuscleSpec spec = tendon_muscle();
    const BuiltMuscle b = build_muscle(spec);
    ASSERT_EQ(b.fibres.size(), 12u);
    const std::set<index_t> start(b.junctions[0].begin(), b.junctions[0].end());
    const std::set<index_t> end(b.junctions[1].begin(), b.junctions[1].end());
    const real_t z0 = k_tendon_o, z1 = k_length - k_tendon_i;
    for (const auto& f : b.fibres) {
        EXPECT_TRUE(start.count(f.nodes.front()));
        EXPECT_TRUE(end.count(f.nodes.back()));
        EXPECT_NEAR(b.mesh.nodes[f.nodes.front()][2], z0, 1e-9);
        EXPECT_NEAR(b.mesh.nodes[f.nodes.back()][2], z1, 1e-9);
        for (std::size_t k = 0; k + 1 < f.nodes.size(); ++k)
            EXPECT_LT(b.mesh.nodes[f.nodes[k]][2], b.mesh.nodes[f.nodes[k + 1]][2]);
    }
    // Peak force along the line of action across belly cross-sections: F0 (0.5 %).
    for (real_t frac : {0.1, 0.5, 0.9}) {
        const real_t zc = z0 + frac * (z1 - z0);
        real_t f = 0;
        for (const auto& fibre : b.fibres)
            for (std::size_t k = 0; k + 1 < fibre.nodes.size(); ++k)
                if (b.mesh.nodes[fibre.nodes[k]][2] < zc && zc <= b.mesh.nodes[fibre.nodes[k + 1]][2])
                    f += b.fibre_area * spec.active.sigma0;
        EXPECT_NEAR(f, k_force, 0.005 * k_force) << frac;
    }
}

TEST(MuscleTendon, DeckHasTheTendonPartWithItsElasticLaw) {
    MuscleSpec spec = tendon_muscle(5.0);
    const BuiltMuscle b = build_muscle(spec);
    const Model m = test::compile_text("*KEYWORD\n" + muscle_keywords(spec, b, IdBase{}) + "*END\n", "tendon.k");
    ASSERT_EQ(m.blocks.size(), 3u);  // belly tets, fibre trusses, tendon tets
    std::size_t tendon_tets = 0, belly_tets = 0;
    for (const ElementBlock& block : m.blocks) {
        const Part& part = m.parts[block.part];
        if (part.id == 3) {
            tendon_tets += static_cast<std::size_t>(block.n_elements);
            const auto* elastic = std::get_if<ElasticMaterial>(&m.materials[part.material].law);
            ASSERT_NE(elastic, nullptr) << m.materials[part.material].keyword;
            EXPECT_DOUBLE_EQ(elastic->young, 1.2);
            EXPECT_DOUBLE_EQ(elastic->poisson, 0.4);
        } else if (part.id == 1) {
            belly_tets += static_cast<std::size_t>(block.n_elements);
        }
    }
    EXPECT_EQ(tendon_tets, b.n_tendon_tets[0] + b.n_tendon_tets[1]);
    EXPECT_EQ(belly_tets + tendon_tets, b.mesh.tets.size());
    EXPECT_NE(muscle_report(spec, b).find("tendons: origin 10 mm"), std::string::npos) << muscle_report(spec, b);
}

TEST(MuscleTendon, ZeroTendonLengthIsTheShapeWithoutTendonsCardForCard) {
    MuscleSpec plain;
    plain.name = "m";
    plain.fusiform = {60.0, 10.0, 3.0, 0.75};
    plain.element_size = 6.0;
    plain.peak_force = k_force;
    MuscleSpec zero = plain;
    zero.fusiform = fusiform_with_tendons(60.0, 10.0, 3.0, 0.0, 0.0);
    const BuiltMuscle a = build_muscle(plain), b = build_muscle(zero);
    EXPECT_TRUE(b.mesh.region.empty());
    EXPECT_EQ(muscle_keywords(plain, a, IdBase{}), muscle_keywords(zero, b, IdBase{}));
    EXPECT_EQ(muscle_report(plain, a), muscle_report(zero, b));
}

TEST(MuscleTendon, NegativeTendonsAndTendonsLongerThanTheMuscleAreClearErrors) {
    auto message = [](auto&& f) {
        try {
            f();
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message([] { fusiform_with_tendons(80, 10, 4, -1, 10); }),
              "tendon lengths must be zero or positive, got -1 mm (origin) and 10 mm (insertion)");
    EXPECT_EQ(message([] { fusiform_with_tendons(80, 10, 4, 50, 30); }),
              "the tendons (50 + 30 = 80 mm) are as long as the muscle (80 mm) or longer: no belly is left");
    EXPECT_NE(message([] { fusiform_with_tendons(80, 10, 4, 60, 30); }).find("or longer"), std::string::npos);
    // Set directly on the shape, the mesher refuses it too.
    FusiformShape s{60, 10, 4, 0.75};
    s.tendon_insertion = -2;
    EXPECT_NE(message([&] { mesh_fusiform(s, 5); }).find("tendon lengths must be zero or positive"), std::string::npos);
}

// `myodyn build muscle --tendon-lengths` and `build biceps --tendon-lengths` from the command line.
test::CliResult build_cli(const std::string& dir, std::vector<std::string> extra) {
    test::write_file(dir + "/m.csv",
                     "name,mass_g,density_g_cm3,optimal_muscle_length_cm,optimal_fibre_length_cm,pcsa_cm2,pennation_deg,"
                     "peak_isometric_force_n,fibre_muscle_ratio,source\n"
                     "small,,1.056,8.0,5.0,3.0,0,150,,made up for a test\n");
    std::vector<std::string> args{"build", "muscle", "--table", dir + "/m.csv", "--muscle", "small", "--size", "5",
                                  "--fibres", "8", "-o", dir + "/m.k"};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_cli(args);
}

TEST(MuscleTendonCli, TendonLengthsGiveATendonPartAndBadOnesAClearError) {
    const std::string dir = test::temp_dir("muscle_tendon_cli");
    // 80 mm muscle (the row's length), tendons 10 and 20 mm: a 50 mm belly; tendon radius from
    // F0 = 150 N at 25 MPa: sqrt(6 / pi) = 1.38 mm.
    auto r = build_cli(dir, {"--tendon-lengths", "10,20"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("tendons: origin 10 mm"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("radius 1.382 mm"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("belly 50 mm; at the peak force the tendons carry 25 MPa, strain 2.08 %"),
              std::string::npos)
        << r.output;
    const Model m = test::compile_text(test::read_file(dir + "/m.k"), "m.k");
    ASSERT_EQ(m.blocks.size(), 3u);
    real_t z_max = 0;
    for (std::size_t k = 2; k < m.x0.size(); k += 3) z_max = std::max(z_max, m.x0[k]);
    EXPECT_NEAR(z_max, 80.0, 1e-6);
    r = build_cli(dir, {"--tendon-lengths=-5,20"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("tendon lengths must be zero or positive, got -5 mm (origin) and 20 mm (insertion)"),
              std::string::npos)
        << r.output;
    r = build_cli(dir, {"--tendon-lengths", "50,40"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("the tendons (50 + 40 = 90 mm) are as long as the muscle (80 mm) or longer"),
              std::string::npos)
        << r.output;
    r = build_cli(dir, {"--tendon-lengths", "10"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("--tendon-lengths needs two lengths"), std::string::npos) << r.output;
    r = test::run_cli({"build", "biceps", "--size", "10", "--no-ball", "--tendon-lengths=-1,0", "-o", dir + "/b.k"});
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("tendon lengths must be zero or positive"), std::string::npos) << r.output;
}

// --- force transmission in the solver ---

// Smooth activation rise a(t) = a (3 s^2 - 2 s^3), s = t / rise, then held (as build_biceps).
std::vector<std::pair<real_t, real_t>> smooth_rise(real_t a, real_t rise) {
    std::vector<std::pair<real_t, real_t>> p;
    for (int i = 0; i <= 16; ++i) {
        const real_t s = i / 16.0;
        p.emplace_back(s * rise, a * s * s * (3 - 2 * s));
    }
    p.emplace_back(1e6, a);
    return p;
}

struct TendonRun {
    MuscleSpec spec;
    BuiltMuscle built;
    Model model;
    State state;
    index_t fibre_block = -1;
};

// Activation 0.5 rising over 4 ms; the origin set held, the insertion set too when `both_held`;
// the belly's Ogden shear modulus `shear` (GPa; one term, alpha 8).
TendonRun run_activated(bool both_held, real_t end_time, real_t shear, real_t max_radius,
                        const std::function<void(const TendonRun&, const State&)>& on_cycle = {}) {
    TendonRun r;
    r.spec = tendon_muscle(5.0, max_radius);
    r.spec.passive.mu = {2 * shear / 8.0};
    r.spec.passive.alpha = {8.0};
    r.spec.active.activation_curve = smooth_rise(0.5, 4.0);
    r.built = build_muscle(r.spec);
    std::string deck = fmt::format("*KEYWORD\n*CONTROL_TERMINATION\n{}\n", end_time) +
                       muscle_keywords(r.spec, r.built, IdBase{}) +
                       "*BOUNDARY_SPC_SET\n         1         0         1         1         1\n";
    if (both_held) deck += "*BOUNDARY_SPC_SET\n         2         0         1         1         1\n";
    r.model = test::compile_text(deck + "*END\n", "tendon_run.k");
    for (std::size_t k = 0; k < r.model.blocks.size(); ++k)
        if (r.model.parts[r.model.blocks[k].part].id == 2) r.fibre_block = static_cast<index_t>(k);
    solver::RunOptions one_thread;
    one_thread.threads = 1;
    const test::Recorded rec = test::run_model_observed(r.model, one_thread, [&](const Model&, const State& st) {
        if (on_cycle) on_cycle(r, st);
    });
    EXPECT_EQ(rec.result.status, solver::RunStatus::normal) << rec.result.message;
    r.state = rec.state;
    return r;
}

// Sum of the fibres' axial forces along z over the trusses that cross the plane z = zc.
real_t fibre_force_across(const TendonRun& r, const State& s, real_t zc) {
    const ElementBlock& block = r.model.blocks[static_cast<std::size_t>(r.fibre_block)];
    const auto& x = s.x;
    real_t f = 0;
    for (index_t e = 0; e < block.n_elements; ++e) {
        const index_t a = block.nodes[2 * e], b = block.nodes[2 * e + 1];
        const real_t za = x[3 * a + 2], zb = x[3 * b + 2];
        if ((za < zc) == (zb < zc)) continue;
        const real_t dx = x[3 * b] - x[3 * a], dy = x[3 * b + 1] - x[3 * a + 1], dz = zb - za;
        f += s.blocks[static_cast<std::size_t>(r.fibre_block)].stress[e] * std::fabs(dz) /
             std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    return f;
}

// The axial force (tension positive) that the tets of `part` cut by the plane z = zc carry across
// it: the sum over their nodes beyond it (z > zc) of the internal nodal forces v sigma grad N_a
// (constant-stress tets, current configuration). Unlike sigma_zz integrated over the cut (off by a
// few percent on these coarse tets: FE stresses are in equilibrium only in the weak sense), this
// is the force the solver's nodes feel, so the free body beyond the plane is in equilibrium with
// it exactly, up to its inertia.
real_t solid_force_across(const TendonRun& r, const State& s, real_t zc, id_t part = 1) {
    const auto& x = s.x;
    real_t f = 0;
    for (std::size_t k = 0; k < r.model.blocks.size(); ++k) {
        const ElementBlock& block = r.model.blocks[k];
        if (r.model.parts[block.part].id != part) continue;
        for (index_t e = 0; e < block.n_elements; ++e) {
            const index_t* n = &block.nodes[static_cast<std::size_t>(block.nodes_per_element * e)];
            int beyond = 0;
            for (int a = 0; a < 4; ++a) beyond += x[3 * n[a] + 2] > zc;
            if (beyond == 0 || beyond == 4) continue;
            // J = [x1 - x0, x2 - x0, x3 - x0]; grad N_1..3 are the rows of J^-1, grad N_0 = -their sum.
            real_t j[3][3];
            for (int c = 0; c < 3; ++c)
                for (int d = 0; d < 3; ++d) j[d][c] = x[3 * n[c + 1] + d] - x[3 * n[0] + d];
            const real_t det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) -
                               j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
                               j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
            real_t inv[3][3];
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b) {
                    const int a1 = (b + 1) % 3, a2 = (b + 2) % 3, b1 = (a + 1) % 3, b2 = (a + 2) % 3;
                    inv[a][b] = (j[a1][b1] * j[a2][b2] - j[a1][b2] * j[a2][b1]) / det;
                }
            real_t grad[4][3];
            for (int d = 0; d < 3; ++d) {
                grad[0][d] = 0;
                for (int a = 0; a < 3; ++a) {
                    grad[a + 1][d] = inv[a][d];
                    grad[0][d] -= inv[a][d];
                }
            }
            const real_t* t = &s.blocks[k].stress[6 * static_cast<std::size_t>(e)];  // xx yy zz xy yz zx
            const real_t volume = det / 6;
            for (int a = 0; a < 4; ++a)
                if (x[3 * n[a] + 2] > zc) f += volume * (t[5] * grad[a][0] + t[4] * grad[a][1] + t[2] * grad[a][2]);
        }
    }
    return f;
}

real_t reaction_z(const State& s, const std::vector<index_t>& nodes) {
    real_t f = 0;
    for (index_t n : nodes) f += s.f_reaction[3 * n + 2];
    return f;
}

TEST(MuscleTendon, BothEndsHeldTheReactionAtTheEndsIsTheFibresForce) {
    // A belly of G = 0.2 MPa, stiff enough to come near rest within the run (the soft sets let the
    // fibres straighten their mesh-edge zig-zags for much longer). The forces are averaged over
    // the cycles of t in [6, 10] ms, after the 4 ms activation rise: the ringing of the stiff
    // tendons and the belly's slow settling average out.
    constexpr real_t fractions[3] = {0.23, 0.52, 0.77};
    real_t origin = 0, insertion = 0, tendon_o = 0, tendon_i = 0, fibres[3] = {}, tissue[3] = {};
    int n = 0;
    run_activated(true, 10.0, 2e-4, 10.0, [&](const TendonRun& r, const State& s) {
        if (s.time < 6.0) return;
        ++n;
        origin += reaction_z(s, r.built.ends.origin);
        insertion += reaction_z(s, r.built.ends.insertion);
        // Through each tendon: sigma_zz over its cross-section at mid-length.
        tendon_o += solid_force_across(r, s, 0.5 * k_tendon_o, 3);
        tendon_i += solid_force_across(r, s, k_length - 0.5 * k_tendon_i, 3);
        for (int k = 0; k < 3; ++k) {
            const real_t z = k_tendon_o + fractions[k] * r.spec.fusiform.length;
            fibres[k] += fibre_force_across(r, s, z);
            tissue[k] += solid_force_across(r, s, z);
        }
    });
    ASSERT_GT(n, 100);
    for (real_t* v : {&origin, &insertion, &tendon_o, &tendon_i}) *v /= n;
    for (int k = 0; k < 3; ++k) {
        fibres[k] /= n;
        tissue[k] /= n;
    }
    std::printf("mean over %d cycles: reactions origin %+.6f kN, insertion %+.6f kN (a F0 = %.3f kN); across the "
                "tendons %.6f, %.6f kN\n",
                n, origin, insertion, 0.5 * k_force, tendon_o, tendon_i);
    // The fibres pull the ends together: the supports push the origin end towards -z and the
    // insertion end towards +z, with the same force, which goes through each tendon.
    EXPECT_LT(origin, 0.0);
    // (Measured: equal to 2e-5 of the reaction; the 1e-3 allowed is the mean momentum change.)
    EXPECT_NEAR(insertion, -origin, 1e-3 * insertion);
    EXPECT_NEAR(tendon_o, -origin, 1e-3 * insertion);
    EXPECT_NEAR(tendon_i, insertion, 1e-3 * insertion);
    // Across the belly the same force is the fibres' plus the tissue's (measured: to 1e-4). The
    // tissue's part is a compression: the curved fibres squeeze the belly, which pushes on the
    // junction discs. The fibres carry ~0.06 kN, not a F0 = 0.15 kN: they have shortened by
    // ~5 % (straightening) and still shorten slowly (f_L, f_V < 1).
    for (int k = 0; k < 3; ++k) {
        std::printf("across the belly at %.2f: fibres %.6f kN, tissue %+.6f kN, sum / reaction %.4f\n", fractions[k],
                    fibres[k], tissue[k], (fibres[k] + tissue[k]) / insertion);
        EXPECT_NEAR(fibres[k] + tissue[k], insertion, 1e-3 * insertion) << fractions[k];
        // The fibres carry it: the tissue's share is a compression of at most 25 % of the fibres' force.
        EXPECT_LT(tissue[k], 0.0);
        EXPECT_GT(tissue[k], -0.25 * fibres[k]);
    }
}

TEST(MuscleTendon, OneEndFreeTheBellyShortensAndTheStiffTendonHardlyStrains) {
    const TendonRun r = run_activated(false, 8.0, 3.2e-6, 10.0);
    const auto& x0 = r.model.x0;
    // Lengths between the centroids of node sets (a tendon may tilt as a whole).
    auto centroid = [](const std::vector<real_t>& x, const std::vector<index_t>& nodes) {
        Point c{0, 0, 0};
        for (index_t n : nodes)
            for (int d = 0; d < 3; ++d) c[d] += x[3 * n + d] / static_cast<real_t>(nodes.size());
        return c;
    };
    auto strain = [&](const std::vector<index_t>& a, const std::vector<index_t>& b) {
        const Point a0 = centroid(x0, a), b0 = centroid(x0, b), a1 = centroid(r.state.x, a), b1 = centroid(r.state.x, b);
        const real_t l0 = std::hypot(b0[0] - a0[0], b0[1] - a0[1], b0[2] - a0[2]);
        const real_t l1 = std::hypot(b1[0] - a1[0], b1[1] - a1[1], b1[2] - a1[2]);
        return l1 / l0 - 1;
    };
    const auto& j = r.built.junctions;
    const real_t belly_strain = strain(j[0], j[1]);
    const real_t free_strain = strain(j[1], r.built.ends.insertion);
    const real_t held_strain = strain(r.built.ends.origin, j[0]);
    // Largest tendon stress (von Mises) over E: the strain the tendon carries anywhere.
    real_t max_vm = 0;
    for (std::size_t k = 0; k < r.model.blocks.size(); ++k) {
        if (r.model.parts[r.model.blocks[k].part].id != 3) continue;
        const auto& st = r.state.blocks[k].stress;
        for (std::size_t e = 0; 6 * e < st.size(); ++e) {
            const real_t* t = &st[6 * e];
            const real_t vm = std::sqrt(0.5 * ((t[0] - t[1]) * (t[0] - t[1]) + (t[1] - t[2]) * (t[1] - t[2]) +
                                               (t[2] - t[0]) * (t[2] - t[0])) +
                                        3 * (t[3] * t[3] + t[4] * t[4] + t[5] * t[5]));
            max_vm = std::max(max_vm, vm);
        }
    }
    std::printf("largest tendon von Mises stress %.4g MPa (/E = %.3g)\n", max_vm * 1e3, max_vm / 1.2);
    std::printf("belly strain %.4g, free tendon strain %.3g, held tendon strain %.3g\n", belly_strain, free_strain,
                held_strain);
    EXPECT_LT(belly_strain, -0.02);
    // The tendons carry only what accelerates the free tendon and what the soft belly resists:
    // their strain stays far below the belly's (1e-3 of it here).
    EXPECT_LT(std::fabs(free_strain), 1e-3 * std::fabs(belly_strain));
    EXPECT_LT(std::fabs(held_strain), 1e-3 * std::fabs(belly_strain));
}

}  // namespace
}  // namespace myodyn::build
