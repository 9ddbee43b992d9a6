// Unit tests of the health monitor: each problem is found, reported by the smallest id, and described.
#include "solver/health.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace sph;
using namespace sph::test;

namespace {

struct Fixture {
    SolverSettings s = freeSettings(0.01);
    ParticleSet ps = lattice(10, 0.01, 1000.0);
    Real dt = 1e-4;
    HealthReport check() const { return checkHealth(ps, s, dt, timeStepFloor(s)); }
};

} // namespace

TEST(Health, AHealthyLatticePasses) {
    const Fixture f;
    const HealthReport h = f.check();
    EXPECT_TRUE(h.ok());
    EXPECT_EQ(h.fluidOutside, 0);
}

TEST(Health, ReportsTheSmallestFaultyIdWithItsProblem) {
    Fixture f;
    f.ps.v[indexOfId(f.ps, 42)].x() = std::numeric_limits<Real>::quiet_NaN();
    f.ps.rho[indexOfId(f.ps, 17)] = 1400.0; // 40% above rho0, band 30%
    HealthReport h = f.check();
    EXPECT_EQ(h.problem, HealthProblem::DensityBand);
    EXPECT_EQ(h.id, 17);
    EXPECT_NEAR(h.value, 0.4, 1e-12);
    EXPECT_EQ(h.position, f.ps.r[indexOfId(f.ps, 17)]);
    f.ps.rho[indexOfId(f.ps, 17)] = 1000.0;
    h = f.check();
    EXPECT_EQ(h.problem, HealthProblem::NonFinite);
    EXPECT_EQ(h.id, 42);
    EXPECT_EQ(h.field, "velocity");
    f.s.densityBand = 0.5; // a wider band accepts 40%
    f.ps.v[indexOfId(f.ps, 42)].x() = 0.0;
    f.ps.rho[indexOfId(f.ps, 17)] = 1400.0;
    EXPECT_TRUE(f.check().ok());
}

TEST(Health, FluidOutsideIsCountedAWallOutsideIsAnError) {
    Fixture f;
    f.ps.r[indexOfId(f.ps, 5)] = Vec(2.0, 0.0); // the box is [-1, 1]^2
    f.ps.r[indexOfId(f.ps, 6)] = Vec(0.0, -3.0);
    HealthReport h = f.check();
    EXPECT_TRUE(h.ok());
    EXPECT_EQ(h.fluidOutside, 2);
    f.ps.type[indexOfId(f.ps, 6)] = ParticleType::Body;
    h = f.check();
    EXPECT_EQ(h.problem, HealthProblem::BoundaryEscaped);
    EXPECT_EQ(h.id, 6);
    EXPECT_EQ(h.fluidOutside, 1);
}

TEST(Health, TimeStepBelowTheFloorOrNotFiniteIsAnError) {
    Fixture f;
    f.dt = 0.5 * timeStepFloor(f.s);
    EXPECT_EQ(f.check().problem, HealthProblem::TimeStepFloor);
    f.dt = std::numeric_limits<Real>::infinity();
    EXPECT_EQ(f.check().problem, HealthProblem::TimeStepFloor);
    f.dt = 2.0 * timeStepFloor(f.s);
    EXPECT_TRUE(f.check().ok());
}

TEST(Health, DescriptionNamesTheLikelyCause) {
    Fixture f;
    f.ps.rho[indexOfId(f.ps, 3)] = 600.0;
    const HealthReport h = f.check();
    f.s.eos.c0 = 20.0;
    f.s.gravity = Vec::Zero();
    f.s.cfl = 1.0;
    EXPECT_NE(describe(h, f.s, 1.0).find("CFL too large"), std::string::npos) << describe(h, f.s, 1.0);
    // Verlet runs the dam break stably to CFL 0.8: a CFL of 0.5 is not what it blames there; the
    // predictor-corrector does (stable to about 0.3).
    f.s.integrator = Integrator::PredictorCorrector;
    f.s.cfl = 0.5;
    EXPECT_NE(describe(h, f.s, 1.0).find("CFL too large (0.5, stable up to about 0.3)"), std::string::npos);
    f.s.integrator = Integrator::Verlet;
    EXPECT_EQ(describe(h, f.s, 1.0).find("CFL too large"), std::string::npos) << describe(h, f.s, 1.0);
    f.s.cfl = 1.0;
    EXPECT_NE(describe(h, f.s, 1.0).find("stable up to about 0.8"), std::string::npos)
        << describe(h, f.s, 1.0);
    f.s.integrator = Integrator::PredictorCorrector;
    f.s.cfl = 0.2;
    EXPECT_NE(describe(h, f.s, 5.0).find("c0 too low"), std::string::npos) << describe(h, f.s, 5.0);
    const std::string quiet = describe(h, f.s, 1.0);
    EXPECT_EQ(quiet.find("c0 too low"), std::string::npos) << quiet;
    EXPECT_NE(quiet.find("particle 3"), std::string::npos) << quiet;
    EXPECT_EQ(quiet.find('\n'), std::string::npos);
}

TEST(Health, FluidInsideTheBodyIsAnError) {
    Fixture f;
    // A body covering x > 0.02 m at t = 0, moving at 1 m/s in x.
    const BodyInterior body = [](const Vec& r, Real t) { return r.x() > 0.02 + t; };
    HealthReport h = checkHealth(f.ps, f.s, f.dt, timeStepFloor(f.s), body, 0.0);
    EXPECT_EQ(h.problem, HealthProblem::FluidInBody);
    int smallest = 1 << 30;
    for (int a = 0; a < f.ps.size(); ++a)
        if (f.ps.r[a].x() > 0.02) smallest = std::min(smallest, f.ps.id[a]);
    EXPECT_EQ(h.id, smallest);
    EXPECT_NE(describe(h, f.s, 1.0).find("inside the body"), std::string::npos) << describe(h, f.s, 1.0);
    h = checkHealth(f.ps, f.s, f.dt, timeStepFloor(f.s), body, 1.0); // the body has moved on
    EXPECT_TRUE(h.ok());
    // Only fluid counts: with every particle but id 5 a body particle, an all-covering body finds id 5.
    for (int a = 0; a < f.ps.size(); ++a)
        if (f.ps.id[a] != 5) f.ps.type[a] = ParticleType::Body;
    const BodyInterior everywhere = [](const Vec&, Real) { return true; };
    h = checkHealth(f.ps, f.s, f.dt, timeStepFloor(f.s), everywhere, 0.0);
    EXPECT_EQ(h.problem, HealthProblem::FluidInBody);
    EXPECT_EQ(h.id, 5);
    f.ps.type[indexOfId(f.ps, 5)] = ParticleType::Body;
    EXPECT_TRUE(checkHealth(f.ps, f.s, f.dt, timeStepFloor(f.s), everywhere, 0.0).ok());
}
