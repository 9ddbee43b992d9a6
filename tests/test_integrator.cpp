// Unit test of the predictor-corrector step: second-order convergence under time-dependent forcing; the
// Verlet integrator's the same, and exact in free fall.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace sph;
using namespace sph::test;

namespace {

// A lone fluid particle under gravity ramped in as g (1 - cos(pi t / T)) / 2 has
// v(t) = g/2 (t - T/pi sin(pi t/T)), y(t) = g/2 (t^2/2 + (T/pi)^2 (cos(pi t/T) - 1)) for t < T.
// Returns the error in (y, v) after `steps` steps at the given CFL number, relative to the exact.
std::pair<Real, Real> rampError(Real cfl, int steps, Integrator integrator = Integrator::PredictorCorrector) {
    const Real dx = 0.01;
    SolverSettings s = freeSettings(dx);
    s.integrator = integrator;
    s.gravity = Vec(0.0, -9.81);
    s.gravityRampTime = 0.5;
    s.cfl = cfl;
    s.eos.c0 = 0.65; // h / c0 = 0.02 s sets dt = CFL * 0.02 s (the force limit sqrt(h/g) is larger)
    s.domain = {Vec(-1, -10), Vec(1, 1)};
    ParticleSet ps;
    ps.add(Vec::Zero(), Vec::Zero(), 1000.0, 0.1, ParticleType::Fluid);
    Simulation sim(ps, s);
    for (int k = 0; k < steps; ++k) sim.step();
    const Real t = sim.time();
    const Real T = s.gravityRampTime;
    const Real g = -9.81;
    EXPECT_LT(t, T);
    const Real v = 0.5 * g * (t - T / M_PI * std::sin(M_PI * t / T));
    const Real y = 0.5 * g * (t * t / 2.0 + (T / M_PI) * (T / M_PI) * (std::cos(M_PI * t / T) - 1.0));
    return {std::abs(sim.particles().r[0].y() - y) / std::abs(y),
            std::abs(sim.particles().v[0].y() - v) / std::abs(v)};
}

} // namespace

TEST(Integrator, ConvergesAtSecondOrder) {
    // dt = CFL h / c0, so halving the CFL number halves dt; both runs cover t = 0.32 s of the 0.5 s ramp.
    const auto coarse = rampError(0.4, 40);
    const auto fine = rampError(0.2, 80);
    const Real orderY = std::log2(coarse.first / fine.first);
    const Real orderV = std::log2(coarse.second / fine.second);
    std::cout << "observed order: position " << orderY << ", velocity " << orderV << "\n";
    EXPECT_GT(coarse.first, 0.0);
    EXPECT_NEAR(orderY, 2.0, 0.3) << "position errors " << coarse.first << " -> " << fine.first;
    EXPECT_NEAR(orderV, 2.0, 0.3) << "velocity errors " << coarse.second << " -> " << fine.second;
}

// Verlet's v^{n+1} = v^{n-1} + 2 dt a^n is second order too; its Euler steps (the first, one after each
// density filter, every 30 steps here, and one every 40) each add a local error of order dt^2, so over a
// fixed time their share of the error falls only as dt. At these step counts (2 Euler steps in 40 steps,
// 4 in 80) the observed orders are printed and must be above 1.5 (1 would be a first-order scheme).
TEST(Integrator, VerletConvergesAboveFirstOrder) {
    const auto coarse = rampError(0.4, 40, Integrator::Verlet);
    const auto fine = rampError(0.2, 80, Integrator::Verlet);
    const Real orderY = std::log2(coarse.first / fine.first);
    const Real orderV = std::log2(coarse.second / fine.second);
    std::cout << "Verlet's observed order: position " << orderY << ", velocity " << orderV << " (errors "
              << coarse.first << " -> " << fine.first << ", " << coarse.second << " -> " << fine.second
              << ")\n";
    EXPECT_GT(coarse.first, 0.0);
    EXPECT_GT(orderY, 1.5);
    EXPECT_GT(orderV, 1.5);
}

// Under constant gravity both of Verlet's updates are exact (r^{n+1} = r^n + dt v^n + dt^2 g / 2,
// v^{n+1} = v^{n-1} + 2 dt g, and the Euler step's v^n + dt g): a lone particle falls as y = g t^2 / 2 to
// round-off over 100 steps, through its Euler steps (the first, after each filter every 30 steps, every
// 40th).
TEST(Integrator, VerletIsExactInFreeFall) {
    const Real dx = 0.01;
    SolverSettings s = freeSettings(dx);
    s.integrator = Integrator::Verlet;
    s.gravity = Vec(0.0, -9.81);
    s.eos.c0 = 0.65;
    s.domain = {Vec(-1, -100), Vec(1, 1)};
    ParticleSet ps;
    ps.add(Vec::Zero(), Vec(0.3, 0.0), 1000.0, 0.1, ParticleType::Fluid);
    Simulation sim(ps, s);
    for (int k = 0; k < 100; ++k) sim.step();
    const Real t = sim.time();
    const ParticleSet& out = sim.particles();
    EXPECT_NEAR(out.r[0].y(), -0.5 * 9.81 * t * t, 1e-12 * 9.81 * t * t);
    EXPECT_NEAR(out.v[0].y(), -9.81 * t, 1e-12 * 9.81 * t);
    EXPECT_NEAR(out.r[0].x(), 0.3 * t, 1e-12);
    ASSERT_EQ(out.vPrevious.size(), 1u) << "the history is in use";
}

namespace {

// A dynamic wall particle with one fluid particle leaving it: continuity lowers the wall's density,
// which the floor (the default) stops at rho0 and --boundary-floor off lets fall below it.
Real wallDensityAfterFluidLeaves(bool floor) {
    const Real dx = 0.01;
    SolverSettings s = freeSettings(dx);
    s.boundaryDensityFloor = floor;
    ParticleSet ps;
    ps.add(Vec::Zero(), Vec::Zero(), s.eos.rho0, s.eos.rho0 * dx * dx, ParticleType::Wall);
    ps.add(Vec(0.0, 0.7 * dx), Vec(0.0, 0.5), s.eos.rho0, s.eos.rho0 * dx * dx, ParticleType::Fluid);
    Simulation sim(ps, s);
    for (int k = 0; k < 5; ++k) sim.step();
    const ParticleSet& out = sim.particles();
    for (int i = 0; i < out.size(); ++i)
        if (out.type[i] == ParticleType::Wall) return out.rho[i];
    ADD_FAILURE() << "wall particle missing";
    return 0.0;
}

} // namespace

TEST(Integrator, DynamicBoundaryFloorKeepsWallDensityAtRho0) {
    const Real rho0 = SolverSettings().eos.rho0;
    const Real floored = wallDensityAfterFluidLeaves(true);
    const Real free = wallDensityAfterFluidLeaves(false);
    EXPECT_EQ(floored, rho0);
    EXPECT_LT(free, rho0 * (1.0 - 1e-6)) << "without the floor continuity must lower the wall's density";
}
