// The Ogden tet4 kernel evaluates the general path (non-integer exponents) two elements at a time
// (element/tet4_hyper.cpp, material/ogden_lanes.hpp). These tests prove that this is invisible:
// every element's outputs (corner forces, stress, bulk q, stable step) are bit for bit the same
// whichever partner it had (ranges shifted by one, element by element), elements off the regular
// path (F = I, two equal stretches, an inverted element) are handled and reported as before, and
// the stress is the law's (Ogden::evaluate, the eigenvector path) to round-off.
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "element/tet4_geometry.hpp"
#include "element/tet4_hyper.hpp"
#include "material/ogden.hpp"

namespace myodyn::element {
namespace {

std::size_t us(index_t i) { return static_cast<std::size_t>(i); }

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
        const double ref[4][3] = {{0, 0, 0}, {1.0, 0.1, 0}, {0.2, 0.9, 0.1}, {0.1, 0.2, 1.1}};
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
                case 7:  // uniaxial: two equal stretches (eigenvector path)
                    for (int k = 0; k < 9; ++k) f[k] = 0;
                    f[0] = 1.2;
                    f[4] = f[8] = 1.0 / std::sqrt(1.2);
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
Outputs run(Mesh& m, const material::Ogden& law, const std::vector<index_t>& cuts) {
    m.reset();
    Outputs o;
    o.corner.assign(12 * us(m.n), -7);
    o.dt.assign(us(m.n), -7);
    const StepInput in{m.x.data(), m.v.data(), 1e-3, 1.5, 0.06};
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

TEST(Tet4OgdenPairs, EveryElementGetsTheSameBitsWhateverItsPartner) {
    const auto law = scalp_law();
    ASSERT_FALSE(law.all_even);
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
    // Both branches of the step were exercised: some elements compress (bulk q > 0), some do not.
    int compressed = 0;
    for (real_t q : whole.q) compressed += q > 0;
    EXPECT_GT(compressed, 5);
    EXPECT_LT(compressed, 96);
}

TEST(Tet4OgdenPairs, StressIsTheLawsToRoundOff) {
    const auto law = scalp_law();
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

TEST(Tet4OgdenPairs, InvertedElementIsReportedWithItsIndex) {
    const auto law = scalp_law();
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

}  // namespace
}  // namespace myodyn::element
