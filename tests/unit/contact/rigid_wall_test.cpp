// Unit tests of contact/rigid_wall: the kinematic (constraint) wall stops deformable nodes and
// accounts for the kinetic energy it removes, carries the weight of a resting mass, applies
// Coulomb friction (stop distance v^2 / (2 mu g)); finite walls; the penalty wall bounces a rigid
// body back to its drop height.
#include "contact/rigid_wall.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rigid/rigid_body.hpp"

namespace myodyn::contact {
namespace {

// Free point masses under gravity (-z) above the wall z = 0, integrated as the solver does.
struct Points {
    std::vector<real_t> x, v, m;
    std::vector<RigidWall> walls;
    RigidWallState st;
    RigidWallWorkspace ws;
    double t = 0, dt_prev = 0, g = 9.81, work = 0;
    Points(std::vector<real_t> x0, std::vector<real_t> v0, real_t fric) : x(std::move(x0)), v(std::move(v0)) {
        m.assign(x.size() / 3, 2.0);
        RigidWall w = make_planar_wall(1, {0, 0, 0}, {0, 0, 1}, fric, 1.0);
        std::vector<index_t> all;
        for (index_t n = 0; n < static_cast<index_t>(m.size()); ++n) all.push_back(n);
        assign_wall_nodes(w, all, {}, {}, 0);
        walls.push_back(w);
        initialise_rigid_wall_state(walls, st);
        prepare_rigid_wall_workspace(walls, ws);
    }
    void step(double dt) {
        const double dt_mid = 0.5 * (dt_prev + dt);
        for (std::size_t n = 0; n < m.size(); ++n) v[3 * n + 2] -= dt_mid * g;  // update_velocities
        apply_rigid_walls(walls, st, ws, x.data(), v.data(), m.data(), t, dt, dt_mid);
        for (std::size_t i = 0; i < x.size(); ++i) x[i] += dt * v[i];  // update_positions
        for (std::size_t n = 0; n < m.size(); ++n) work += m[n] * g * -dt * v[3 * n + 2];
        t += dt;
        dt_prev = dt;
    }
    double kinetic() const {
        double e = 0;
        for (std::size_t n = 0; n < m.size(); ++n)
            e += 0.5 * m[n] * (v[3 * n] * v[3 * n] + v[3 * n + 1] * v[3 * n + 1] + v[3 * n + 2] * v[3 * n + 2]);
        return e;
    }
};

TEST(RigidWall, FallingMassStopsAndEnergyIsAccounted) {
    Points p({0.3, 0.2, 0.5}, {0, 0, 0}, 0.0);
    const double dt = 1e-4;
    for (int i = 0; i < 5000; ++i) p.step(dt);
    EXPECT_NEAR(p.x[2], 0.0, 1e-12);  // lands exactly on the wall and stays
    EXPECT_GE(p.x[2], -1e-12);
    // Energy: kinetic + removed by the wall = gravity work. The test's kinetic energy uses the
    // half-step velocity, which differs from the trapezoidal work by at most m g dt |v|max.
    EXPECT_NEAR(p.kinetic() + p.st.energy, p.work, 2.0 * 9.81 * 1e-4 * 3.2);
    EXPECT_NEAR(p.st.energy, 2.0 * 9.81 * 0.5, 0.01 * 9.81);  // all of m g h, to O(g dt) per landing
    // Resting: the wall carries the weight (force on the structure, along +z).
    EXPECT_NEAR(rigid_wall_force(p.st, 0)[2], 2.0 * 9.81, 1e-9);
}

// Two walls: each keeps its own energy (glstat's one stonewall line per wall), and they add up
// to the total. A second wall at z = 0 only under the second mass (finite in x) takes that mass's
// landing; the first wall (infinite, z = -1) never sees the masses.
TEST(RigidWall, EachWallKeepsItsOwnEnergy) {
    Points p({0.3, 0.2, 0.5, 5.3, 0.2, 0.8}, {0, 0, 0, 0, 0, 0}, 0.0);
    p.walls.clear();
    RigidWall low = make_planar_wall(1, {0, 0, -1}, {0, 0, 0}, 0.0, 1.0);
    RigidWall pad = make_planar_wall(2, {4, -1, 0}, {4, -1, 1}, 0.0, 1.0);
    make_finite(pad, {5, -1, 0}, 2.0, 2.0);  // x in [4, 6], y in [-1, 1]: only the second mass
    const std::vector<index_t> both{0, 1};
    for (RigidWall* w : {&low, &pad}) assign_wall_nodes(*w, both, {}, {}, 0);
    p.walls = {low, pad};
    initialise_rigid_wall_state(p.walls, p.st);
    prepare_rigid_wall_workspace(p.walls, p.ws);
    ASSERT_EQ(p.st.wall_energy.size(), 2u);
    const double dt = 1e-4;
    for (int i = 0; i < 6000; ++i) p.step(dt);
    EXPECT_NEAR(p.st.wall_energy[0] + p.st.wall_energy[1], p.st.energy, 1e-12 * p.st.energy);
    EXPECT_NEAR(p.st.wall_energy[1], 2.0 * 9.81 * 0.8, 0.01 * 9.81);  // mass 2 from 0.8 onto the pad
    EXPECT_NEAR(p.st.wall_energy[0], 2.0 * 9.81 * 1.5, 0.01 * 9.81);  // mass 1 from 0.5 to -1
}

TEST(RigidWall, CoulombFrictionStopDistance) {
    for (double mu : {0.3, 0.9}) {
        const double v0 = 2.0;
        Points p({0, 0, 0, 0, 1, 0}, {v0, 0, 0, v0, 0, 0}, mu);
        const double dt = 1e-4;
        int i = 0;
        for (; i < 100000 && (i < 2 || p.v[0] > 0); ++i) p.step(dt);
        const double expect = v0 * v0 / (2 * mu * 9.81);
        // Exact for Coulomb on the impulses, up to the last step: 1%.
        EXPECT_NEAR(p.x[0], expect, 0.01 * expect) << mu;
        EXPECT_NEAR(p.x[3], expect, 0.01 * expect) << mu;
        EXPECT_NEAR(p.x[2], 0.0, 1e-12);
        // Stopped, and stays stopped (static friction).
        for (int k = 0; k < 100; ++k) p.step(dt);
        EXPECT_NEAR(p.v[0], 0.0, 1e-15);
    }
}

TEST(RigidWall, FiniteWallOnlyInsideItsExtent) {
    Points p({0.5, 0.5, 0.1, 3.0, 0.5, 0.1}, {0, 0, -1, 0, 0, -1}, 0.0);
    make_finite(p.walls[0], {1, 0, 0}, 1.0, 1.0);  // [0,1] x [0,1]
    for (int i = 0; i < 2000; ++i) p.step(1e-4);
    EXPECT_NEAR(p.x[2], 0.0, 1e-12);  // stopped
    EXPECT_LT(p.x[5], -0.1);          // outside the extent: falls through
}

TEST(RigidWall, PenaltyWallBouncesARigidBody) {
    // A rigid cube dropped from 0.2 m with RWPNAL = 1: elastic penalty bounce back to the drop
    // height within 2%, energy (kinetic + potential + wall) constant within 2%.
    std::vector<real_t> x;
    const double a = 0.1, h0 = 0.2;
    const double q[8][3] = {{0, 0, 0}, {a, 0, 0}, {a, a, 0}, {0, a, 0}, {0, 0, a}, {a, 0, a}, {a, a, a}, {0, a, a}};
    for (const auto& c : q) x.insert(x.end(), {c[0], c[1], c[2] + h0});
    std::vector<real_t> v(24, 0), f0(24, 0), fcon(24, 0), mass(8, 0.125);
    rigid::RigidSystemBuilder builder(x);
    const index_t body = builder.add_body(1);
    const index_t hex[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    builder.add_hex8(body, hex, 1000.0);
    const rigid::RigidSystem rs = builder.build({}, {});
    rigid::RigidState rst;
    rigid::RigidWorkspace rws;
    rigid::prepare_rigid_workspace(rs, rws);
    rigid::initialise_rigid_state(rs, rst, x.data(), v.data());
    std::vector<RigidWall> walls{make_planar_wall(1, {0, 0, 0}, {0, 0, 1}, 0.0, 1.0)};
    const std::vector<index_t> all = {0, 1, 2, 3, 4, 5, 6, 7};
    assign_wall_nodes(walls[0], all, {}, rs.body_of_node, 1.0);
    ASSERT_EQ(walls[0].penalty_nodes.size(), 8u);
    ASSERT_TRUE(walls[0].nodes.empty());
    RigidWallState st;
    RigidWallWorkspace ws;
    initialise_rigid_wall_state(walls, st);
    prepare_rigid_wall_workspace(walls, ws);
    const rigid::Vec3 g{0, 0, -9.81};
    rigid::gather_rigid_loads(rs, rst, rws, x.data(), f0.data(), f0.data(), fcon.data(), g, 0.0);
    const double dt = 1e-4, m = 1.0;
    const double e0 = m * 9.81 * (h0 + a / 2);
    double t = 0, dt_prev = 0, max_after = 0, min_z = 1, max_de = 0;
    bool bounced = false;
    for (int i = 0; i < 5000; ++i) {
        rigid::advance_rigid_bodies(rs, rst, {}, t, 0.5 * (dt_prev + dt), dt, x.data(), v.data());
        t += dt;
        dt_prev = dt;
        std::fill(fcon.begin(), fcon.end(), 0.0);
        compute_rigid_wall_penalty(walls, st, ws, x.data(), v.data(), mass.data(), t, dt, fcon.data());
        rigid::gather_rigid_loads(rs, rst, rws, x.data(), f0.data(), f0.data(), fcon.data(), g, dt);
        const double z = rst.bodies[0].x[2];
        min_z = std::min(min_z, x[2]);
        if (rst.bodies[0].v[2] > 0) bounced = true;
        if (bounced) max_after = std::max(max_after, z);
        const double e = rigid::body_kinetic_energy(rs.bodies[0], rst.bodies[0], 0.5 * dt) + m * 9.81 * z + st.energy;
        // Out of contact the balance holds to O(g dt); in contact the central-difference energy of
        // the penalty springs (omega dt = 0.5) oscillates by O((omega dt)^2 / 4) and returns.
        const bool touching = std::fabs(st.penalty_force[0][2]) > 0;
        if (!touching) max_de = std::max(max_de, std::fabs(e - e0) / e0);
    }
    EXPECT_TRUE(bounced);
    EXPECT_NEAR(max_after, h0 + a / 2, 0.02 * h0);
    EXPECT_LT(max_de, 0.02);
    EXPECT_GT(min_z, -0.1 * a);  // penetration below 10% of the element size
}

}  // namespace
}  // namespace myodyn::contact
