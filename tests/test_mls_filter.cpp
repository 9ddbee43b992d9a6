// Unit tests of the MLS density filter: a linear density field is reproduced exactly.
#include "solver/mls_filter.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

TEST(MlsFilter, ReproducesALinearDensityFieldExactly) {
    const Real dx = 0.01;
    ParticleSet ps = lattice(16, dx, 1000.0, 0.25, 11);
    auto linear = [](const Vec& x) { return 1000.0 * (1.0 + 0.5 * x.x() - 0.8 * x.y()); };
    for (int a = 0; a < ps.size(); ++a) ps.rho[a] = linear(ps.r[a]);
    Simulation sim(ps, freeSettings(dx));
    ParticleSet& p = sim.particles();
    filterDensityMls(p, sim.grid(), sim.kernel());
    int checked = 0;
    for (int a = 0; a < p.size(); ++a) {
        EXPECT_NEAR(p.rho[a], linear(p.r[a]), 1e-9 * 1000.0) << "particle at " << p.r[a].transpose();
        ++checked;
    }
    EXPECT_EQ(checked, 256);
}

TEST(MlsFilter, ShepardFallbackKeepsAnIsolatedParticle) {
    ParticleSet ps;
    ps.add(Vec(0.1, 0.1), Vec::Zero(), 1010.0, 0.1, ParticleType::Fluid);
    Simulation sim(ps, freeSettings(0.01));
    filterDensityMls(sim.particles(), sim.grid(), sim.kernel());
    EXPECT_NEAR(sim.particles().rho[0], 1010.0, 1e-9);
}

TEST(MlsFilter, SmoothsANoisyDensity) {
    const Real dx = 0.01;
    ParticleSet ps = lattice(16, dx, 1000.0);
    for (int a = 0; a < ps.size(); ++a) ps.rho[a] = 1000.0 + ((a % 2) ? 5.0 : -5.0);
    Simulation sim(ps, freeSettings(dx));
    filterDensityMls(sim.particles(), sim.grid(), sim.kernel());
    const ParticleSet& p = sim.particles();
    for (int a = 0; a < p.size(); ++a)
        if (p.r[a].cwiseAbs().maxCoeff() < 4.0 * dx) {
            EXPECT_LT(std::abs(p.rho[a] - 1000.0), 2.5);
        }
}

// Particles on one line: A_a is singular (no spread across the line), so the filter falls back to
// Shepard's weighted mean, which lies between the neighbours' densities (a solve of the singular system
// would give round-off's values instead).
TEST(MlsFilter, ShepardFallbackOnALineOfParticles) {
    const Real dx = 0.01;
    ParticleSet ps;
    for (int i = 0; i < 9; ++i)
        ps.add(Vec(0.1 + i * dx, 0.1), Vec::Zero(), 1000.0 + 3.0 * i * i, 1000.0 * dx * dx,
               ParticleType::Fluid);
    Simulation sim(ps, freeSettings(dx));
    filterDensityMls(sim.particles(), sim.grid(), sim.kernel());
    const ParticleSet& p = sim.particles();
    for (int a = 0; a < p.size(); ++a) {
        EXPECT_TRUE(std::isfinite(p.rho[a]));
        EXPECT_GE(p.rho[a], 1000.0);
        EXPECT_LE(p.rho[a], 1000.0 + 3.0 * 64);
    }
}
