// *MAT_181 MU: the linear viscous damping stress sigma_v = MU rho c L D that the total-Lagrangian
// solid kernels add (docs/materials/rubber.md), checked on one element against that formula:
// at F = I (no elastic stress) with a linear velocity field v = L X the corner forces are exactly
// those of sigma_v, the dissipation is V(n+1/2) sigma_v : D dt >= 0, the stress is proportional to
// the rate, and the stable step is L / (MU c + sqrt((MU c)^2 + c^2)).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "element/hex8.hpp"
#include "element/hexa_geometry.hpp"
#include "element/tet4_geometry.hpp"
#include "element/tet4_hyper.hpp"
#include "material/simplified_rubber.hpp"
#include "unit/element/solid_mesh.hpp"

namespace myodyn::element {
namespace {

using test::solid::Mat3;
using test::solid::us;

constexpr double k_rho = 1e-6, k_young = 1e-3, k_km = 0.05;

material::SimplifiedRubber rubber(double mu) {
    material::SimplifiedRubberParameters p;
    p.ro = k_rho;
    p.km = k_km;
    p.mu = mu;
    p.sgl = p.sw = p.st = 1;
    p.lc_tbid = 1;
    const std::vector<real_t> d = {-0.5, 0.0, 1.0}, f = {-0.5 * k_young, 0.0, k_young};  // P = E (lambda - 1)
    return material::SimplifiedRubber::from(p, d, f);
}

// Wave speed the kernels use at F = I: sqrt(M / RO) with the law's own wave modulus there.
double wave_speed_at_rest(const material::SimplifiedRubber& law) {
    const real_t F[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    real_t s[6];
    return std::sqrt(law.evaluate(F, 0, nullptr, nullptr, s).wave_modulus / k_rho);
}

// Mid-step rate of deformation for v = L X on x(n+1) = X: x(n+1/2) = (I - dt/2 L) X.
Mat3 mid_step_rate(const Mat3& L, double dt) {
    const Mat3 Lm = L * (Mat3::Identity() - 0.5 * dt * L).inverse();
    return 0.5 * (Lm + Lm.transpose());
}

const Mat3 k_L = (Mat3() << 0.3, 0.1, -0.2, 0.05, -0.4, 0.15, 0.1, -0.1, 0.2).finished();  // 1/time

struct TetCase {
    Model model;
    BlockState bs;
    std::vector<real_t> corner = std::vector<real_t>(12), dt_e = std::vector<real_t>(1);
    TetCase() {
        const double pts[4][3] = {{0, 0, 0}, {1.0, 0.1, 0}, {0.2, 0.9, 0.1}, {0.1, 0.2, 1.1}};
        for (int n = 0; n < 4; ++n) {
            model.node_ids.push_back(n + 1);
            for (double x : pts[n]) model.x0.push_back(x);
        }
        ElementBlock b;
        b.type = ElementType::tet4;
        b.part = 0;
        b.nodes_per_element = 4;
        b.n_elements = 1;
        b.element_ids = {1};
        b.nodes = {0, 1, 2, 3};
        model.blocks.push_back(b);
        bs.grad0 = tet4_reference_gradients(model, model.blocks[0]);
        real_t p[4][3], g[4][3];
        for (int a = 0; a < 4; ++a)
            for (int j = 0; j < 3; ++j) p[a][j] = pts[a][j];
        bs.reference = {tet_gradients(p, g)};
        bs.stress.assign(6, 0);
        bs.bulk_q.assign(1, 0);
    }
    RangeResult run(const material::SimplifiedRubber& law, const Mat3& L, double dt) {
        std::vector<real_t> v(12);
        for (int a = 0; a < 4; ++a)
            for (int i = 0; i < 3; ++i)
                v[3 * us(a) + us(i)] = L(i, 0) * model.x0[3 * us(a)] + L(i, 1) * model.x0[3 * us(a) + 1] +
                                       L(i, 2) * model.x0[3 * us(a) + 2];
        const StepInput in{model.x0.data(), v.data(), dt, 0, 0};
        return tet4_hyperelastic_forces(model.blocks[0], law, bs, in, 0, 1, corner.data(), dt_e.data());
    }
};

TEST(SolidViscousDamping, Tet4ForcesAreThoseOfMuRhoCLD) {
    const double mu = 0.2, dt = 1e-3;
    const auto law = rubber(mu);
    TetCase t;
    const RangeResult r = t.run(law, k_L, dt);
    ASSERT_EQ(r.diag.failure, Failure::none);
    // At F = I: rho = RO, c^2 = M / rho with the law's small-strain wave modulus, L = min altitude.
    real_t p[4][3], g[4][3];
    for (int a = 0; a < 4; ++a)
        for (int j = 0; j < 3; ++j) p[a][j] = t.model.x0[3 * us(a) + us(j)];
    const double vol = tet_gradients(p, g);
    double gmax2 = 0;
    for (auto& ga : g) gmax2 = std::max(gmax2, ga[0] * ga[0] + ga[1] * ga[1] + ga[2] * ga[2]);
    const double len = 1 / std::sqrt(gmax2);
    const double c = wave_speed_at_rest(law);
    const Mat3 D = mid_step_rate(k_L, dt);
    const Mat3 sv = mu * k_rho * c * len * D;
    double fmax = 0;
    for (int a = 0; a < 4; ++a)
        for (int i = 0; i < 3; ++i) fmax = std::max(fmax, std::fabs(vol * (sv.row(i).dot(Eigen::Vector3d(g[a])))));
    for (int a = 0; a < 4; ++a)
        for (int i = 0; i < 3; ++i) {
            const double expected = vol * sv.row(i).dot(Eigen::Vector3d(g[a]));
            EXPECT_NEAR(t.corner[3 * us(a) + us(i)], expected, 1e-9 * fmax) << "corner " << a << " dof " << i;
        }
    // Dissipation over the step: V(n+1/2) sigma_v : D dt (V(n+1/2) = det(I - dt/2 L) V).
    const double vol_mid = vol * (Mat3::Identity() - 0.5 * dt * k_L).determinant();
    const double diss = vol_mid * (sv.array() * D.array()).sum() * dt;
    EXPECT_GT(r.damping_work, 0);
    EXPECT_NEAR(r.damping_work, diss, 1e-9 * diss);
    // Stable step with Q = MU c.
    EXPECT_NEAR(t.dt_e[0], len / (mu * c + std::sqrt(mu * mu * c * c + c * c)), 1e-12 * t.dt_e[0]);
}

TEST(SolidViscousDamping, StressIsProportionalToRateAndDissipationNonNegative) {
    const auto law = rubber(0.1), undamped = rubber(0.0);
    TetCase t;
    t.run(law, k_L, 1e-3);
    const std::vector<real_t> f1 = t.corner;
    double fmax = 0;
    for (real_t f : f1) fmax = std::max(fmax, std::fabs(f));
    ASSERT_GT(fmax, 0);
    // Without MU the same motion at F = I gives no force (no elastic stress beyond the round-off
    // of F, no bulk q: Q1 = Q2 = 0 here).
    t.run(undamped, k_L, 1e-3);
    for (real_t f : t.corner) EXPECT_NEAR(f, 0.0, 1e-9 * fmax);
    // Doubling the rate (and halving dt, so that the mid-step geometry is the same) doubles the
    // viscous forces; any rate dissipates, a pure spin does not.
    t.run(law, 2.0 * k_L, 0.5e-3);
    for (std::size_t k = 0; k < f1.size(); ++k) EXPECT_NEAR(t.corner[k], 2.0 * f1[k], 1e-9 * fmax);
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 20; ++trial) {
        Mat3 L;
        for (int i = 0; i < 9; ++i) L(i / 3, i % 3) = u(gen);
        EXPECT_GE(t.run(law, L, 1e-3).damping_work, 0.0);
    }
    const Mat3 spin = (Mat3() << 0, -0.3, 0.2, 0.3, 0, -0.1, -0.2, 0.1, 0).finished();
    const RangeResult r = t.run(law, spin, 1e-6);
    EXPECT_NEAR(r.damping_work, 0.0, 1e-12 * std::fabs(t.run(law, k_L, 1e-6).damping_work));
}

TEST(SolidViscousDamping, Hex8Elform1ForcesAreThoseOfMuRhoCLD) {
    const double mu = 0.3, dt = 1e-3;
    const auto law = rubber(mu);
    test::solid::Grid grid;
    grid.lx = 1.0;
    grid.ly = 0.8;
    grid.lz = 1.2;
    Model m = test::solid::hex_box(grid);
    BlockState bs;
    bs.reference = hex8_reference_volumes(m, m.blocks[0]);
    bs.grad0 = hex8_reference_cache(m, m.blocks[0]);
    bs.stress.assign(6, 0);
    bs.bulk_q.assign(1, 0);
    std::vector<real_t> corner(24), dt_e(1), hgf(12, 0);
    std::vector<real_t> v(24);
    for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
            v[3 * us(a) + us(i)] = k_L(i, 0) * m.x0[3 * us(a)] + k_L(i, 1) * m.x0[3 * us(a) + 1] + k_L(i, 2) * m.x0[3 * us(a) + 2];
    const StepInput in{m.x0.data(), v.data(), dt, 0, 0};
    const HexArrays arr{m.x0.data(), hgf.data(), nullptr};
    const HexRangeResult r =
        hex8_hyperelastic_forces(m.blocks[0], law, HourglassControl{5, 0.1}, bs, arr, in, 0, 1, corner.data(), dt_e.data());
    ASSERT_EQ(r.diag.failure, Failure::none);
    // Box lx x ly x lz: L = V / A_max, B_a = V grad N_a (the uniform gradient), hourglass-free motion.
    real_t p[8][3], c[8][3], B[8][3];
    for (int a = 0; a < 8; ++a)
        for (int j = 0; j < 3; ++j) p[a][j] = m.x0[3 * us(m.blocks[0].nodes[us(a)]) + us(j)];  // corner a
    hex_coefficients(p, c);
    const double vol = hex_uniform_gradient(c, B);
    const double len = vol / hex_max_face_area(p);
    const double cs = wave_speed_at_rest(law);
    const Mat3 D = mid_step_rate(k_L, dt);
    const Mat3 sv = mu * k_rho * cs * len * D;
    const double fscale = (sv * Eigen::Vector3d(B[0])).norm();
    for (int a = 0; a < 8; ++a) {
        const Eigen::Vector3d expected = sv * Eigen::Vector3d(B[a]);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(corner[3 * us(a) + us(i)], expected(i), 1e-9 * fscale);
    }
    const double vol_mid = vol * (Mat3::Identity() - 0.5 * dt * k_L).determinant();
    const double diss = vol_mid * (sv.array() * D.array()).sum() * dt;
    EXPECT_NEAR(r.damping_work, diss, 1e-9 * diss);
    EXPECT_NEAR(r.hourglass_work, 0.0, 1e-12 * diss);
}

}  // namespace
}  // namespace myodyn::element
