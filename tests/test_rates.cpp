// Unit tests of the rate terms: a hand-computed five-particle set, a lattice at rest, momentum
// conservation, XSPH on uniform flow.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sph;
using namespace sph::test;

namespace {

// The paper's eq. 3 kernel derivative, written out independently of solver/kernel.hpp.
Real dWdr(Real r, Real h) {
    const Real q = r / h;
    const Real aD = 10.0 / (7.0 * M_PI * h * h);
    if (q < 1.0) return aD * (-3.0 * q + 2.25 * q * q) / h;
    if (q < 2.0) return -aD * 0.75 * (2.0 - q) * (2.0 - q) / h;
    return 0.0;
}

} // namespace

TEST(Rates, FiveParticleSetMatchesHandComputation) {
    const Real dx = 0.01;
    SolverSettings s = freeSettings(dx);
    s.alpha = 0.1;
    s.eps = 0.5;
    const Real h = s.h();
    ParticleSet ps;
    const Vec pos[5] = {Vec(0, 0), Vec(dx, 0), Vec(-0.9 * dx, 0.2 * dx), Vec(0.1 * dx, 1.1 * dx),
                        Vec(0, -dx)};
    const Vec vel[5] = {Vec(0.1, 0.0), Vec(-0.2, 0.05), Vec(0.3, 0.1), Vec(0.0, -0.4), Vec(0.05, 0.2)};
    const Real rho[5] = {1000.0, 1002.0, 998.0, 1005.0, 1001.0};
    for (int k = 0; k < 5; ++k) ps.add(pos[k], vel[k], rho[k], 0.1 * (k + 1), ParticleType::Fluid);
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    const ParticleSet& out = sim.particles();
    const int a = indexOfId(out, 0);

    // Independent evaluation of eqs. 6-11 for particle 0.
    const Real B = s.eos.c0 * s.eos.c0 * 1000.0 / 7.0;
    auto P = [&](Real r) { return B * (std::pow(r / 1000.0, 7.0) - 1.0); };
    auto c = [&](Real r) { return s.eos.c0 * std::pow(r / 1000.0, 3.0); };
    Real drho = 0.0;
    Vec dv = Vec::Zero();
    for (int b = 1; b < 5; ++b) {
        const Vec rab = pos[0] - pos[b];
        const Vec vab = vel[0] - vel[b];
        const Real r = rab.norm();
        const Vec gradW = dWdr(r, h) * rab / r;
        const Real mb = 0.1 * (b + 1);
        drho += mb * vab.dot(gradW);
        const Real vr = vab.dot(rab);
        const Real mu = h * vr / (r * r + 0.01 * h * h);
        const Real pi = vr < 0 ? -0.1 * 0.5 * (c(rho[0]) + c(rho[b])) * mu / (0.5 * (rho[0] + rho[b])) : 0.0;
        dv -= mb * (P(rho[0]) / (rho[0] * rho[0]) + P(rho[b]) / (rho[b] * rho[b]) + pi) * gradW;
    }
    ASSERT_GT(std::abs(drho), 1.0); // the set is not trivially balanced
    EXPECT_NEAR(out.drhodt[a], drho, 1e-10 * std::abs(drho));
    EXPECT_NEAR(out.dvdt[a].x(), dv.x(), 1e-10 * dv.norm());
    EXPECT_NEAR(out.dvdt[a].y(), dv.y(), 1e-10 * dv.norm());
}

TEST(Rates, LatticeAtRestHasZeroRatesInTheInterior) {
    const Real dx = 0.01;
    ParticleSet ps = lattice(15, dx, 1003.0);
    Simulation sim(ps, freeSettings(dx));
    sim.evaluateRates(0.0);
    const ParticleSet& out = sim.particles();
    const Real scale =
        3.0 * (out.p[0] / (1003.0 * 1003.0)) * 1000.0 * dx * dx / std::pow(dx, 3); // ~ 2 m P/rho^2 |grad W|
    int interior = 0;
    for (int a = 0; a < out.size(); ++a) {
        if (out.r[a].cwiseAbs().maxCoeff() > 4.0 * dx) continue; // full support inside the lattice
        ++interior;
        EXPECT_EQ(out.drhodt[a], 0.0);
        EXPECT_LT(out.dvdt[a].norm(), 1e-10 * scale);
    }
    EXPECT_EQ(interior, 81);
}

TEST(Rates, PairForcesConserveMomentum) {
    const Real dx = 0.01;
    ParticleSet ps = lattice(12, dx, 1000.0, 0.3);
    randomizeVelocityAndDensity(ps, 10.0, 5);
    SolverSettings s = freeSettings(dx);
    s.alpha = 0.5;
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    const ParticleSet& out = sim.particles();
    Vec total = Vec::Zero();
    Real magnitude = 0.0;
    for (int a = 0; a < out.size(); ++a) {
        total += out.m[a] * out.dvdt[a];
        magnitude += out.m[a] * out.dvdt[a].norm();
    }
    ASSERT_GT(magnitude, 0.0);
    EXPECT_LT(total.norm(), 1e-12 * magnitude);
}

TEST(Rates, XsphLeavesUniformFlowUnchanged) {
    const Real dx = 0.01;
    ParticleSet ps = lattice(10, dx, 1000.0, 0.3);
    const Vec U(1.5, -0.7);
    for (auto& v : ps.v) v = U;
    SolverSettings s = freeSettings(dx);
    s.eps = 0.5;
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    for (int a = 0; a < sim.particles().size(); ++a) EXPECT_EQ(sim.particles().drdt[a], U);
}

TEST(Rates, XsphMovesAParticleTowardsItsNeighboursVelocity) {
    const Real dx = 0.01;
    ParticleSet ps = lattice(7, dx, 1000.0);
    const int centre = 24;
    ps.v[centre] = Vec(1.0, 0.0);
    SolverSettings s = freeSettings(dx);
    s.eps = 0.5;
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    const int a = indexOfId(sim.particles(), centre);
    EXPECT_LT(sim.particles().drdt[a].x(), 1.0);
    EXPECT_GT(sim.particles().drdt[a].x(), 0.0);
}

// Fluid at rest over a wall row moving at 1 m/s (a towed body's bottom): with the walls in the XSPH mean
// (the paper's) the fluid's transport velocity is drawn toward the wall's, by eps sum_b m_b / rhobar W_ab
// (v_b - v_a) over the wall particles, written out here; with --xsph-walls off it stays the fluid's own.
TEST(Rates, XsphAgainstWallsOnlyWhenOn) {
    const Real dx = 0.01;
    auto transport = [&](bool walls) {
        ParticleSet ps;
        for (int i = -4; i <= 4; ++i) {
            ps.add(Vec(i * dx, 0.0), Vec::Zero(), 1000.0, 0.1, ParticleType::Fluid);
            ps.add(Vec(i * dx, dx), Vec(1.0, 0.0), 1000.0, 0.1, ParticleType::Wall);
        }
        SolverSettings s = freeSettings(dx);
        s.eps = 0.5;
        s.xsphAgainstWalls = walls;
        Simulation sim(ps, s);
        sim.evaluateRates(0.0);
        return sim.particles().drdt[indexOfId(sim.particles(), 8)]; // the middle fluid particle (i = 0)
    };
    const CubicSplineKernel kernel(freeSettings(dx).h());
    Real expected = 0.0;
    for (int i = -4; i <= 4; ++i) expected += 0.5 * 0.1 / 1000.0 * kernel.value(dx * std::sqrt(i * i + 1.0));
    EXPECT_NEAR(transport(true).x(), expected, 1e-12);
    EXPECT_GT(transport(true).x(), 0.1);
    EXPECT_EQ(transport(false), Vec::Zero());
}

// A fluid particle in tension (rho < rho0, P < 0) beside a wall particle at P = 0, at rest, no gravity:
// the paper's symmetric term -m_b (P_a/rho_a^2 + P_b/rho_b^2) grad W pulls it onto the wall; with the
// floored dynamic boundary (a wall never pulls) the pair's pressure term is max(..., 0) = 0. A second
// fluid particle in its place still pulls (the clamp is only against walls), and a wall in compression
// pushes the same with or without the floor.
TEST(Rates, FlooredWallNeverPullsAFluidParticleInTension) {
    const Real dx = 0.01;
    auto accelerationOfFluid = [&](ParticleType other, Real rhoOther, bool floor) {
        ParticleSet ps;
        ps.add(Vec(0.0, 0.0), Vec::Zero(), 995.0, 1000.0 * dx * dx, ParticleType::Fluid);
        ps.add(Vec(dx, 0.0), Vec::Zero(), rhoOther, 1000.0 * dx * dx, other);
        SolverSettings s = freeSettings(dx);
        s.boundaryDensityFloor = floor;
        Simulation sim(ps, s);
        sim.evaluateRates(0.0);
        return sim.particles().dvdt[indexOfId(sim.particles(), 0)];
    };
    const Real B = 20.0 * 20.0 * 1000.0 / 7.0;
    auto pOverRho2 = [&](Real rho) { return B * (std::pow(rho / 1000.0, 7.0) - 1.0) / (rho * rho); };
    const Real m = 1000.0 * dx * dx;
    const Real pull = m * pOverRho2(995.0) * dWdr(dx, freeSettings(dx).h()); // > 0: towards +x
    ASSERT_GT(pull, 0.0);
    EXPECT_NEAR(accelerationOfFluid(ParticleType::Wall, 1000.0, false).x(), pull, 1e-10 * pull);
    EXPECT_EQ(accelerationOfFluid(ParticleType::Wall, 1000.0, true), Vec::Zero());
    EXPECT_EQ(accelerationOfFluid(ParticleType::Body, 1000.0, true), Vec::Zero());
    EXPECT_NEAR(accelerationOfFluid(ParticleType::Fluid, 1000.0, true).x(), pull, 1e-10 * pull);
    const Vec push = accelerationOfFluid(ParticleType::Wall, 1010.0, false);
    ASSERT_LT(push.x(), 0.0);
    EXPECT_EQ(accelerationOfFluid(ParticleType::Wall, 1010.0, true), push);
}

// The same pair with the extrapolated wall pressure (no gravity): the wall takes the fluid's own tension,
// so without the floor the pull doubles (P_w/rho_w^2 = P_a/rho_a^2); with the floor (the default) the
// wall's pressure is 0 and the pair term max(..., 0) = 0: no pull either.
TEST(Rates, FlooredExtrapolatedWallNeverPullsEither) {
    const Real dx = 0.01;
    auto accelerationOfFluid = [&](bool floor) {
        ParticleSet ps;
        ps.add(Vec(0.0, 0.0), Vec::Zero(), 995.0, 1000.0 * dx * dx, ParticleType::Fluid);
        ps.add(Vec(dx, 0.0), Vec::Zero(), 1000.0, 1000.0 * dx * dx, ParticleType::Body);
        SolverSettings s = freeSettings(dx);
        s.boundary = BoundaryModel::PressureExtrapolation;
        s.boundaryDensityFloor = floor;
        Simulation sim(ps, s);
        sim.evaluateRates(0.0);
        return sim.particles().dvdt[indexOfId(sim.particles(), 0)];
    };
    const Real B = 20.0 * 20.0 * 1000.0 / 7.0;
    const Real pOverRho2 = B * (std::pow(0.995, 7.0) - 1.0) / (995.0 * 995.0);
    const Real pull = 1000.0 * dx * dx * pOverRho2 * dWdr(dx, freeSettings(dx).h());
    ASSERT_GT(pull, 0.0);
    EXPECT_NEAR(accelerationOfFluid(false).x(), 2.0 * pull, 1e-9 * pull);
    EXPECT_EQ(accelerationOfFluid(true), Vec::Zero());
}

// A fluid particle approaching a wall particle at rho0 (no pressure): the only force is the artificial
// viscosity, whose coefficient against walls is alpha times --boundary-viscosity: none at 0 (free slip),
// half at 0.5, all at 1; between two fluid particles the factor does not apply.
// Monaghan's (1994) wall repulsion (solver/wall_repulsion.hpp): a fluid particle at rest at r < r0 =
// 0.8 dx from a wall or body particle, all at rho0 (no pressure), gets exactly
// D [(r0/r)^12 - (r0/r)^4] r_ab / r^2; nothing beyond r0, nothing from a fluid particle, nothing with
// D = 0 (the term is then left out of the pass).
TEST(Rates, WallRepulsionPushesFluidOffCloseWallParticlesOnly) {
    const Real dx = 0.01, D = 10.0;
    auto accelerationOfFluid = [&](ParticleType other, Real distance, Real strength) {
        ParticleSet ps;
        ps.add(Vec(0.0, 0.0), Vec::Zero(), 1000.0, 1000.0 * dx * dx, ParticleType::Fluid);
        ps.add(Vec(distance, 0.0), Vec::Zero(), 1000.0, 1000.0 * dx * dx, other);
        SolverSettings s = freeSettings(dx);
        s.wallRepulsion = strength;
        Simulation sim(ps, s);
        sim.evaluateRates(0.0);
        return sim.particles().dvdt[indexOfId(sim.particles(), 0)];
    };
    const Real r = 0.5 * dx, q = kWallRepulsionRange * dx / r;
    const Real expected = -D * (std::pow(q, 12.0) - std::pow(q, 4.0)) / r; // r_ab = (-r, 0)
    ASSERT_LT(expected, 0.0);                                              // away from the wall at +x
    EXPECT_NEAR(accelerationOfFluid(ParticleType::Wall, r, D).x(), expected, 1e-12 * -expected);
    EXPECT_NEAR(accelerationOfFluid(ParticleType::Body, r, D).x(), expected, 1e-12 * -expected);
    EXPECT_EQ(accelerationOfFluid(ParticleType::Wall, r, D).y(), 0.0);
    EXPECT_EQ(accelerationOfFluid(ParticleType::Wall, 0.85 * dx, D), Vec::Zero());
    EXPECT_EQ(accelerationOfFluid(ParticleType::Fluid, r, D), Vec::Zero());
    EXPECT_EQ(accelerationOfFluid(ParticleType::Wall, r, 0.0), Vec::Zero());
}

// The repulsion's reaction on the wall particle (what the body's drag sums): equal and opposite to the
// force on the fluid particle, m_wall dv_wall/dt = -m_fluid dv_fluid/dt, also where the two masses differ
// (the transom's particles take rho(y) dx^2), with the wall particle first or second in the pair.
TEST(Rates, WallRepulsionReactsOnTheWallParticle) {
    const Real dx = 0.01, r = 0.5 * dx, mFluid = 1000.0 * dx * dx, mWall = 1030.0 * dx * dx;
    for (const bool wallFirst : {false, true}) {
        ParticleSet ps;
        const Vec fluidAt(0.0, 0.0), wallAt(0.6 * r, -0.8 * r);
        if (wallFirst) ps.add(wallAt, Vec::Zero(), 1000.0, mWall, ParticleType::Body);
        ps.add(fluidAt, Vec::Zero(), 1000.0, mFluid, ParticleType::Fluid);
        if (!wallFirst) ps.add(wallAt, Vec::Zero(), 1000.0, mWall, ParticleType::Body);
        SolverSettings s = freeSettings(dx);
        s.wallRepulsion = 10.0;
        Simulation sim(ps, s);
        sim.evaluateRates(0.0);
        const ParticleSet& out = sim.particles();
        const int fluid = wallFirst ? 1 : 0, wall = 1 - fluid;
        const Vec onFluid = mFluid * out.dvdt[indexOfId(out, fluid)];
        const Vec onWall = mWall * out.dvdt[indexOfId(out, wall)];
        ASSERT_GT(onFluid.norm(), 0.0);
        EXPECT_NEAR((onWall + onFluid).norm(), 0.0, 1e-6 * onFluid.norm()); // float pair arithmetic
        EXPECT_NEAR(onFluid.x() * 0.8 + onFluid.y() * 0.6, 0.0, 1e-6 * onFluid.norm()); // along r_ab
    }
}

TEST(Rates, BoundaryViscosityScalesTheViscosityAgainstWallsOnly) {
    const Real dx = 0.01;
    auto decelerationOfFluid = [&](ParticleType other, Real factor) {
        ParticleSet ps;
        ps.add(Vec(0.0, 0.0), Vec(1.0, 0.0), 1000.0, 1000.0 * dx * dx, ParticleType::Fluid);
        ps.add(Vec(dx, 0.0), Vec::Zero(), 1000.0, 1000.0 * dx * dx, other);
        SolverSettings s = freeSettings(dx);
        s.alpha = 0.1;
        s.boundaryViscosity = factor;
        Simulation sim(ps, s);
        sim.evaluateRates(0.0);
        return -sim.particles().dvdt[indexOfId(sim.particles(), 0)].x();
    };
    const Real full = decelerationOfFluid(ParticleType::Wall, 1.0);
    ASSERT_GT(full, 0.0);
    EXPECT_EQ(decelerationOfFluid(ParticleType::Wall, 0.0), 0.0);
    EXPECT_NEAR(decelerationOfFluid(ParticleType::Body, 0.5), 0.5 * full, 1e-12 * full);
    EXPECT_NEAR(decelerationOfFluid(ParticleType::Fluid, 0.0), decelerationOfFluid(ParticleType::Fluid, 1.0),
                1e-12 * full);
    EXPECT_GT(decelerationOfFluid(ParticleType::Fluid, 0.0), 0.0);
}

TEST(Rates, TwoParticlesAtOnePointGiveFiniteRates) {
    const Real dx = 0.01;
    ParticleSet ps = lattice(6, dx, 1000.0, 0.2);
    ps.r[14] = ps.r[15]; // coincident: r_ab = 0 must add nothing, not 0 / 0
    for (int a = 0; a < ps.size(); ++a) ps.v[a] = Vec(0.01 * a, -0.02 * a);
    SolverSettings s = freeSettings(dx);
    s.alpha = 0.1;
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    for (int a = 0; a < sim.particles().size(); ++a) {
        EXPECT_TRUE(std::isfinite(sim.particles().drhodt[a])) << a;
        EXPECT_TRUE(sim.particles().dvdt[a].allFinite()) << a;
        EXPECT_TRUE(sim.particles().drdt[a].allFinite()) << a;
    }
}

// h = 6 dx: about 450 neighbours each, more than the pass gathers at once (its list flushes).
TEST(Rates, ManyNeighboursMatchADirectSum) {
    const Real dx = 0.01;
    ParticleSet ps = lattice(30, dx, 1000.0, 0.3, 11);
    randomizeVelocityAndDensity(ps, 5.0, 3);
    SolverSettings s = freeSettings(dx);
    s.hOverDx = 6.0;
    s.alpha = 0.0;
    s.eps = 0.0;
    const Real h = s.h();
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    const ParticleSet& out = sim.particles();
    const Real B = s.eos.c0 * s.eos.c0 * 1000.0 / 7.0;
    auto P = [&](Real r) { return B * (std::pow(r / 1000.0, 7.0) - 1.0); };
    int checked = 0;
    for (int a = 0; a < out.size(); a += 37) {
        Real drho = 0.0, scale = 0.0;
        Vec dv = Vec::Zero();
        int neighbours = 0;
        for (int b = 0; b < out.size(); ++b) {
            const Vec rab = out.r[a] - out.r[b];
            const Real r = rab.norm();
            if (b == a || r >= 2.0 * h) continue;
            ++neighbours;
            const Vec gradW = dWdr(r, h) * rab / r;
            drho += out.m[b] * (out.v[a] - out.v[b]).dot(gradW);
            scale += out.m[b] * std::abs((out.v[a] - out.v[b]).dot(gradW));
            dv -= out.m[b] *
                  (P(out.rho[a]) / (out.rho[a] * out.rho[a]) + P(out.rho[b]) / (out.rho[b] * out.rho[b])) *
                  gradW;
        }
        if (neighbours <= 256) continue;
        ++checked;
        EXPECT_NEAR(out.drhodt[a], drho, 1e-10 * scale) << "particle " << a;
        EXPECT_NEAR(out.dvdt[a].x(), dv.x(), 1e-9 * (1.0 + dv.norm())) << "particle " << a;
        EXPECT_NEAR(out.dvdt[a].y(), dv.y(), 1e-9 * (1.0 + dv.norm())) << "particle " << a;
    }
    EXPECT_GT(checked, 5);
}
