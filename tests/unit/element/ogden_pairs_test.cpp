// The Ogden tet4 and hex8 kernels evaluate two elements at a time (element/tet4_hyper.cpp,
// element/hex8.cpp, material/ogden_lanes.hpp). These tests prove that this is invisible:
// every element's outputs (corner forces, stress, bulk q, stable step) are bit for bit the same
// whichever partner it had (ranges shifted by one, element by element), elements off the regular
// path (F = I, two equal stretches, an inverted element) are handled and reported as before, and
// the stress is the law's (Ogden::evaluate, the eigenvector path) to round-off.
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "element/hex8.hpp"
#include "element/tet4_geometry.hpp"
#include "element/tet4_hyper.hpp"
#include "element/hexa_geometry.hpp"
#include "material/ogden.hpp"
#include "material/ogden_lanes.hpp"
#include "unit/element/solid_mesh.hpp"

namespace myodyn::element {
namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

// VIVA+ muscle set (alpha = 8: the even-exponent path), PR 0.49.
material::Ogden viva_law() {
    material::OgdenParameters p;
    p.ro = 1e-6;
    p.pr = 0.49;
    p.mu[0] = 8e-7;
    p.alpha[0] = 8;
    return material::Ogden::from(p);
}

// Hybrid III scalp set (a negative pair, non-integer exponents: the general path), PR 0.49.
material::Ogden scalp_law() {
    material::OgdenParameters p;
    p.ro = 1e-6;
    p.pr = 0.49;
    p.mu[0] = 3.18e-4;
    p.alpha[0] = 1.492;
    p.mu[1] = -4.01e-4;
    p.alpha[1] = -3.316;
    return material::Ogden::from(p);
}

// n separate tets (own nodes), each deformed by its own F and moving with its own velocity
// gradient: general F (random, up to ~30 % strain), with special ones at chosen places.
struct Mesh {
    Model model;
    BlockState bs;
    std::vector<real_t> x, v;
    std::vector<real_t> F;  // 9 per element, row-major
    index_t n = 0;

    explicit Mesh(index_t count, unsigned seed) : n(count) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        // The unit right tet: its edges are the axes, so G = I exactly and F = I or a dyadic F
        // (the special cases below) comes out of the positions without round-off.
        const double ref[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        ElementBlock b;
        b.type = ElementType::tet4;
        b.part = 0;
        b.nodes_per_element = 4;
        b.n_elements = n;
        for (index_t e = 0; e < n; ++e) {
            real_t f[9];
            for (int k = 0; k < 9; ++k) f[k] = (k % 4 == 0 ? 1.0 : 0.0) + 0.3 * u(rng);
            switch (e % 13) {
                case 3:  // F = I: no deviator (eigenvector path)
                    for (int k = 0; k < 9; ++k) f[k] = k % 4 == 0 ? 1.0 : 0.0;
                    break;
                case 7:  // uniaxial: two exactly equal stretches (eigenvector path)
                    for (int k = 0; k < 9; ++k) f[k] = 0;
                    f[0] = 1.25;
                    f[4] = f[8] = 0.875;
                    break;
                case 11:  // tiny strain, general: the small-strain accuracy of log1p/expm1
                    for (int k = 0; k < 9; ++k) f[k] = (k % 4 == 0 ? 1.0 : 0.0) + 1e-7 * u(rng);
                    break;
                default: break;
            }
            F.insert(F.end(), f, f + 9);
            for (int a = 0; a < 4; ++a) {
                model.node_ids.push_back(static_cast<id_t>(model.node_ids.size() + 1));
                b.nodes.push_back(static_cast<index_t>(4 * e + a));
                for (int i = 0; i < 3; ++i) model.x0.push_back(ref[a][i]);  // nodes of their own
            }
            b.element_ids.push_back(static_cast<id_t>(e + 1));
        }
        model.blocks.push_back(b);
        bs.grad0 = tet4_reference_gradients(model, model.blocks[0]);
        for (index_t e = 0; e < n; ++e) {
            real_t p[4][3], g[4][3];
            for (int a = 0; a < 4; ++a)
                for (int j = 0; j < 3; ++j) p[a][j] = model.x0[12 * us(e) + 3 * us(a) + us(j)];
            bs.reference.push_back(tet_gradients(p, g));
        }
        // x = F X (about each tet's first node), v = L (x - x_0) with a random L.
        x.resize(model.x0.size());
        v.resize(model.x0.size());
        for (index_t e = 0; e < n; ++e) {
            double L[9];
            for (double& l : L) l = 0.5 * u(rng);
            const real_t* f = &F[9 * us(e)];
            const real_t* X0 = &model.x0[12 * us(e)];
            for (int a = 0; a < 4; ++a) {
                const real_t* X = X0 + 3 * a;
                real_t* xa = &x[12 * us(e) + 3 * us(a)];
                real_t* va = &v[12 * us(e) + 3 * us(a)];
                for (int i = 0; i < 3; ++i) {
                    xa[i] = X0[i];
                    for (int j = 0; j < 3; ++j) xa[i] += f[3 * i + j] * (X[j] - X0[j]);
                }
                for (int i = 0; i < 3; ++i) {
                    va[i] = 0;
                    for (int j = 0; j < 3; ++j) va[i] += L[3 * i + j] * (xa[j] - X0[j]);
                }
            }
        }
        reset();
    }
    void reset() {
        bs.stress.assign(6 * us(n), 0.25e-4);  // an old stress, for the work
        bs.bulk_q.assign(us(n), 1e-6);
    }
};

struct Outputs {
    std::vector<real_t> corner, dt, stress, q;
    RangeResult sum;
};

// Runs the kernel over the given consecutive ranges (covering 0..n) and collects the outputs; the
// range sums are combined in element order as the solver combines its tasks.
Outputs run(Mesh& m, const material::Ogden& law, const std::vector<index_t>& cuts, double dt = 1e-3) {
    m.reset();
    Outputs o;
    o.corner.assign(12 * us(m.n), -7);
    o.dt.assign(us(m.n), -7);
    const StepInput in{m.x.data(), m.v.data(), dt, 1.5, 0.06};
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const RangeResult r =
            tet4_hyperelastic_forces(m.model.blocks[0], law, m.bs, in, cuts[k], cuts[k + 1], o.corner.data(), o.dt.data());
        o.sum.internal_work += r.internal_work;
        o.sum.damping_work += r.damping_work;
        o.sum.dt_min = std::min(o.sum.dt_min, r.dt_min);
        if (o.sum.diag.failure == Failure::none) o.sum.diag = r.diag;
    }
    o.stress = m.bs.stress;
    o.q = m.bs.bulk_q;
    return o;
}

void expect_same_bits(const std::vector<real_t>& a, const std::vector<real_t>& b, const char* what) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(real_t)), 0) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
}

class Tet4OgdenPairs : public ::testing::TestWithParam<bool> {};  // true: the even-exponent path

TEST_P(Tet4OgdenPairs, EveryElementGetsTheSameBitsWhateverItsPartner) {
    const auto law = GetParam() ? viva_law() : scalp_law();
    ASSERT_EQ(law.all_even, GetParam());
    Mesh m(101, 5);  // odd: a single element at the end of the range
    const Outputs whole = run(m, law, {0, 101});
    ASSERT_EQ(whole.sum.diag.failure, Failure::none);
    std::vector<index_t> shifted = {0, 1, 101}, single;
    for (index_t e = 0; e <= 101; ++e) single.push_back(e);
    for (const auto& cuts : {shifted, single, std::vector<index_t>{0, 50, 51, 100, 101}}) {
        const Outputs o = run(m, law, cuts);
        expect_same_bits(whole.corner, o.corner, "corner force");
        expect_same_bits(whole.dt, o.dt, "element step");
        expect_same_bits(whole.stress, o.stress, "stress");
        expect_same_bits(whole.q, o.q, "bulk q");
        EXPECT_EQ(whole.sum.dt_min, o.sum.dt_min);
        if (cuts == single) {  // the same additions in the same order: the same sums
            EXPECT_EQ(whole.sum.internal_work, o.sum.internal_work);
            EXPECT_EQ(whole.sum.damping_work, o.sum.damping_work);
        } else {  // other range sums are other associations of the same terms
            EXPECT_NEAR(whole.sum.internal_work, o.sum.internal_work, 1e-13 * std::fabs(whole.sum.internal_work));
            EXPECT_NEAR(whole.sum.damping_work, o.sum.damping_work, 1e-13 * std::fabs(whole.sum.damping_work));
        }
    }
    // Both branches of the step were exercised: some elements compress (bulk q > 0), some do not,
    // also within one pair.
    int compressed = 0, mixed_pairs = 0;
    for (real_t q : whole.q) compressed += q > 0;
    for (index_t e = 0; e + 1 < m.n; e += 2) mixed_pairs += (whole.q[us(e)] > 0) != (whole.q[us(e) + 1] > 0);
    EXPECT_GT(compressed, 5);
    EXPECT_LT(compressed, 96);
    EXPECT_GT(mixed_pairs, 3);
    // The special elements are off the general path (the fallback is exercised, paired with
    // regular partners: elements 3 and 7 sit in the pairs (2, 3) and (6, 7)).
    if (!law.all_even)
        for (index_t e : {index_t{3}, index_t{7}, index_t{16}, index_t{20}}) {
            material::OgdenSpectrum<real_t> sp;
            material::ogden_spectrum(&m.F[9 * us(e)], sp);
            EXPECT_FALSE(sp.regular) << "element " << e;
        }
    // At set-up (dt = 0: no rates, no bulk viscosity) the same holds.
    const Outputs set_up = run(m, law, {0, 101}, 0.0), set_up_single = run(m, law, single, 0.0);
    expect_same_bits(set_up.corner, set_up_single.corner, "corner force at dt = 0");
    expect_same_bits(set_up.dt, set_up_single.dt, "element step at dt = 0");
}

TEST_P(Tet4OgdenPairs, StressIsTheLawsToRoundOff) {
    const auto law = GetParam() ? viva_law() : scalp_law();
    Mesh m(64, 9);
    const Outputs o = run(m, law, {0, 64});
    for (index_t e = 0; e < m.n; ++e) {
        // F as the kernel forms it from the positions: sum_k (x_k - x_0) (x) G_k.
        real_t F[9];
        const real_t* g = &m.bs.grad0[12 * us(e)];
        const real_t* x = &m.x[12 * us(e)];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                F[3 * i + j] = 0;
                for (int k = 1; k < 4; ++k) F[3 * i + j] += (x[3 * k + i] - x[i]) * g[3 * k + j];
            }
        real_t s[6];
        const auto pr = law.evaluate(F, 1e-3, nullptr, nullptr, s);
        ASSERT_TRUE(pr.ok);
        double smax = 0;
        for (real_t c : s) smax = std::max(smax, std::fabs(c));
        // The two paths (closed-form spectrum and projectors here; the same or the eigenvector path
        // in evaluate) agree to round-off of the largest component, small strains included (both
        // work from b - I formed from F - I).
        const double tol = 1e-12 * smax;
        for (int c = 0; c < 6; ++c) EXPECT_NEAR(o.stress[6 * us(e) + us(c)], s[c], tol) << "element " << e << " comp " << c;
    }
}

TEST_P(Tet4OgdenPairs, InvertedElementIsReportedWithItsIndex) {
    const auto law = GetParam() ? viva_law() : scalp_law();
    Mesh m(20, 3);
    // Invert element 9 (swap two corners' positions): its partner (8) must still be computed.
    for (int i = 0; i < 3; ++i) std::swap(m.x[12 * 9 + 3 + us(i)], m.x[12 * 9 + 6 + us(i)]);
    const Outputs o = run(m, law, {0, 20});
    EXPECT_EQ(o.sum.diag.failure, Failure::negative_volume);
    EXPECT_EQ(o.sum.diag.element, 9);
    for (int k = 0; k < 12; ++k) EXPECT_EQ(o.corner[12 * 9 + us(k)], 0.0);
    const Outputs alone = run(m, law, {0, 8, 9, 10, 20});
    expect_same_bits(o.corner, alone.corner, "corner force");
    expect_same_bits(o.stress, alone.stress, "stress");
    EXPECT_EQ(alone.sum.diag.element, 9);
}

INSTANTIATE_TEST_SUITE_P(Paths, Tet4OgdenPairs, ::testing::Bool(),
                         [](const auto& tp) { return tp.param ? "EvenExponents" : "General"; });

// ---- hex8 ELFORM 1 ----

// A 5 x 4 x 3 box of hexes (60: every range below has an odd part) with random nodal
// displacements and velocities, the reference cache set up as the solver does; the middle layer of
// nodes left undisplaced in one corner so that some elements sit at F = I (eigenvector path).
struct HexMesh {
    Model model;
    BlockState bs;
    std::vector<real_t> x, v;
    index_t n = 0;
    HexMesh(unsigned seed, double amplitude) {
        test::solid::Grid g;
        g.nx = 5;
        g.ny = 4;
        g.nz = 3;
        g.lx = 5;  // unit cubes: integer coordinates, so the undisplaced elements have F = I exactly
        g.ly = 4;
        g.lz = 3;
        model = test::solid::hex_box(g);
        n = model.blocks[0].n_elements;
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        x = model.x0;
        v.assign(x.size(), 0);
        for (std::size_t i = 0; i < x.size(); ++i) {
            const std::size_t node = i / 3;
            const bool still = model.x0[3 * node] < 2.5 && model.x0[3 * node + 1] < 2.5;  // the corner x, y <= 2
            if (!still) x[i] += amplitude * u(rng);
            v[i] = u(rng);
        }
        bs.grad0 = hex8_reference_cache(model, model.blocks[0]);
        bs.reference = hex8_reference_volumes(model, model.blocks[0]);
        reset();
    }
    void reset() {
        bs.stress.assign(6 * us(n), 0.25e-6);
        bs.bulk_q.assign(us(n), 1e-9);
    }
};

struct HexOutputs {
    std::vector<real_t> corner, dt, stress, q, hg_energy;
    RangeResult sum;
};

HexOutputs run_hex(HexMesh& m, const material::Ogden& law, int ihq, const std::vector<index_t>& cuts) {
    m.reset();
    HexOutputs o;
    o.corner.assign(24 * us(m.n), -7);
    o.dt.assign(us(m.n), -7);
    o.hg_energy.assign(us(m.n), 0);
    HexArrays arrays;
    arrays.x0 = m.model.x0.data();
    arrays.hourglass_energy = o.hg_energy.data();
    const StepInput in{m.x.data(), m.v.data(), 1e-3, 1.5, 0.06};
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const RangeResult r = hex8_hyperelastic_forces(m.model.blocks[0], law, HourglassControl{ihq, 0.1}, m.bs, arrays, in,
                                                       cuts[k], cuts[k + 1], o.corner.data(), o.dt.data());
        o.sum.internal_work += r.internal_work;
        o.sum.damping_work += r.damping_work;
        o.sum.hourglass_work += r.hourglass_work;
        o.sum.dt_min = std::min(o.sum.dt_min, r.dt_min);
        if (o.sum.diag.failure == Failure::none) o.sum.diag = r.diag;
    }
    o.stress = m.bs.stress;
    o.q = m.bs.bulk_q;
    return o;
}

class Hex8OgdenPairs : public ::testing::TestWithParam<std::tuple<bool, int>> {};  // even path?, IHQ

TEST_P(Hex8OgdenPairs, EveryElementGetsTheSameBitsWhateverItsPartner) {
    const auto [even, ihq] = GetParam();
    const auto law = even ? viva_law() : scalp_law();
    HexMesh m(11, 0.3);
    const HexOutputs whole = run_hex(m, law, ihq, {0, m.n});
    ASSERT_EQ(whole.sum.diag.failure, Failure::none);
    // Elements 0, 1 (x, y < 2) are undisplaced: F = I exactly, off the general path, paired
    // with each other; 5, 6 (second row) pair with displaced neighbours 4 and 7.
    for (index_t e : {index_t{0}, index_t{5}, index_t{6}}) {
        real_t F[9];
        const real_t* gref = &m.bs.grad0[k_hex_cache * us(e)];
        real_t p[8][3], cc[8][3];
        for (int a = 0; a < 8; ++a)
            for (int j = 0; j < 3; ++j) p[a][j] = m.x[3 * us(m.model.blocks[0].nodes[8 * us(e) + us(a)]) + us(j)];
        hex_coefficients(p, cc);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                F[3 * i + j] = 0;
                for (int k = 0; k < 6; ++k) F[3 * i + j] += cc[k + 1][i] * gref[3 * k + j];
                F[3 * i + j] /= m.bs.reference[us(e)];
            }
        for (int k = 0; k < 9; ++k) ASSERT_EQ(F[k], k % 4 == 0 ? 1.0 : 0.0) << "element " << e;
    }
    int compressed = 0;
    for (real_t q : whole.q) compressed += q > 0;
    EXPECT_GT(compressed, 5);
    EXPECT_LT(compressed, 55);
    std::vector<index_t> single;
    for (index_t e = 0; e <= m.n; ++e) single.push_back(e);
    for (const auto& cuts : {std::vector<index_t>{0, 1, m.n}, single, std::vector<index_t>{0, 29, 30, 59, m.n}}) {
        const HexOutputs o = run_hex(m, law, ihq, cuts);
        expect_same_bits(whole.corner, o.corner, "corner force");
        expect_same_bits(whole.dt, o.dt, "element step");
        expect_same_bits(whole.stress, o.stress, "stress");
        expect_same_bits(whole.q, o.q, "bulk q");
        expect_same_bits(whole.hg_energy, o.hg_energy, "hourglass energy");
        if (cuts == single) {
            EXPECT_EQ(whole.sum.internal_work, o.sum.internal_work);
            EXPECT_EQ(whole.sum.hourglass_work, o.sum.hourglass_work);
            EXPECT_EQ(whole.sum.damping_work, o.sum.damping_work);
        }
    }
    // The element-by-element run, with Prony terms switched on, takes the law's own evaluation
    // (no pairs): without Prony moduli the stress it gives is the pairs' to round-off.
    material::Ogden generic = law;
    generic.prony.n_terms = 1;  // a zero modulus term: the same law, through Ogden::evaluate
    generic.prony.g[0] = 0;
    generic.prony.beta[0] = 1;
    m.bs.history.assign(us(m.n) * us(generic.history_size()), 0);
    const HexOutputs ref = run_hex(m, generic, ihq, {0, m.n});
    double smax = 0;
    for (real_t c : ref.stress) smax = std::max(smax, std::fabs(c));
    for (std::size_t i = 0; i < ref.stress.size(); ++i) EXPECT_NEAR(whole.stress[i], ref.stress[i], 1e-12 * smax) << i;
}

INSTANTIATE_TEST_SUITE_P(PathsAndHourglass, Hex8OgdenPairs,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(1, 2, 5)), [](const auto& tp) {
                             return std::string(std::get<0>(tp.param) ? "EvenExponents" : "General") + "Ihq" +
                                    std::to_string(std::get<1>(tp.param));
                         });

class Hex8OgdenPairsInverted : public ::testing::TestWithParam<bool> {};

TEST_P(Hex8OgdenPairsInverted, InvertedElementIsReportedWithItsIndex) {
    const auto law = GetParam() ? viva_law() : scalp_law();
    HexMesh m(4, 0.05);
    // Fold element 33 through itself: move its top nodes below its bottom ones.
    const index_t* conn = &m.model.blocks[0].nodes[8 * 33];
    for (int a = 4; a < 8; ++a) m.x[3 * us(conn[a]) + 2] -= 1.2;
    const HexOutputs o = run_hex(m, law, 5, {0, m.n});
    EXPECT_EQ(o.sum.diag.failure, Failure::negative_volume);
    // The element reported is the first of the range that fails on its own.
    index_t first = k_no_index;
    for (index_t e = 0; e < m.n && first == k_no_index; ++e)
        if (run_hex(m, law, 5, {e, e + 1}).sum.diag.failure != Failure::none) first = e;
    ASSERT_NE(first, k_no_index);
    EXPECT_EQ(o.sum.diag.element, first);
    for (int k = 0; k < 24; ++k) EXPECT_EQ(o.corner[24 * us(first) + us(k)], 0.0);
    const HexOutputs alone = run_hex(m, law, 5, {0, 1, m.n});
    expect_same_bits(o.corner, alone.corner, "corner force");
    expect_same_bits(o.dt, alone.dt, "element step");
    EXPECT_EQ(alone.sum.diag.element, o.sum.diag.element);
}

INSTANTIATE_TEST_SUITE_P(Paths, Hex8OgdenPairsInverted, ::testing::Bool(),
                         [](const auto& tp) { return tp.param ? "EvenExponents" : "General"; });

}  // namespace
}  // namespace myodyn::element
