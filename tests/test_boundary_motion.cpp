// Unit tests of the prescribed body motion: the ramp, and body positions integrated from it.
#include "solver/boundary_motion.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

TEST(BoundaryMotion, RampIsSmoothAndReachesTheSpeed) {
    const Vec U(2.0, 0.0);
    EXPECT_EQ(rampedVelocity(U, 1.0, 0.0), Vec::Zero());
    EXPECT_NEAR(rampedVelocity(U, 1.0, 0.5).x(), 1.0, 1e-12);
    EXPECT_EQ(rampedVelocity(U, 1.0, 1.0), U);
    EXPECT_EQ(rampedVelocity(U, 1.0, 3.0), U);
    EXPECT_EQ(rampedVelocity(U, 0.0, 0.0), U); // impulsive start
}

TEST(BoundaryMotion, BodyParticlesFollowTheIntegratedRamp) {
    // A block of body particles in an empty box (no fluid: dt = CFL h / c0) moves with the ramp
    // U (1 - cos(pi t / T)) / 2, whose integral is U/2 (t - T/pi sin(pi t / T)); walls stay put.
    const Real dx = 0.01;
    SolverSettings s = freeSettings(dx);
    ParticleSet ps;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) ps.add(Vec(i * dx, j * dx), Vec::Zero(), 1000.0, 0.1, ParticleType::Body);
    ps.add(Vec(0.5, 0.5), Vec::Zero(), 1000.0, 0.1, ParticleType::Wall);
    const Vec U(1.0, 0.5);
    const Real T = 0.01;
    Simulation sim(ps, s, PrescribedMotion{[&](Real t) { return rampedVelocity(U, T, t); }});
    while (sim.time() < 0.006) sim.step();
    const Real t = sim.time();
    const Vec shift = 0.5 * U * (t - T / M_PI * std::sin(M_PI * t / T));
    const ParticleSet& out = sim.particles();
    for (int a = 0; a < out.size(); ++a) {
        if (out.type[a] == ParticleType::Wall) {
            EXPECT_EQ(out.r[a], Vec(0.5, 0.5));
            EXPECT_EQ(out.v[a], Vec::Zero());
            continue;
        }
        const Vec start((out.id[a] / 4) * dx, (out.id[a] % 4) * dx);
        EXPECT_NEAR((out.r[a] - start - shift).norm(), 0.0, 1e-3 * shift.norm());
        EXPECT_NEAR((out.v[a] - rampedVelocity(U, T, t)).norm(), 0.0, 1e-12);
    }
}
