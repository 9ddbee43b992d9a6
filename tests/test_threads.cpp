// Unit test of determinism: 1 and 2 threads give bitwise identical particles.
#include "cases/registry.hpp"
#include "solver/simulation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

using namespace sph;

namespace {

ParticleSet runDamBreak(int threads, int steps, BoundaryModel boundary) {
    omp_set_num_threads(threads);
    cases::RunOverrides o;
    o.boundary = boundary;
    o.resolution = 12;
    o.filterInterval = 5; // the MLS filter runs too
    cases::CaseSetup setup = cases::findCase("dam_break")->make(o);
    Simulation sim(std::move(setup.particles), setup.settings, setup.motion);
    for (int k = 0; k < steps; ++k) sim.step();
    return sim.particles();
}

} // namespace

class Threads : public ::testing::TestWithParam<BoundaryModel> {};

TEST_P(Threads, OneAndTwoThreadsGiveBitwiseIdenticalParticles) {
    const ParticleSet one = runDamBreak(1, 120, GetParam());
    const ParticleSet two = runDamBreak(2, 120, GetParam());
    omp_set_num_threads(2);
    ASSERT_EQ(one.size(), two.size());
    ASSERT_EQ(one.id, two.id); // same order after the same reorders
    EXPECT_EQ(std::memcmp(one.r.data(), two.r.data(), one.r.size() * sizeof(Vec)), 0);
    EXPECT_EQ(std::memcmp(one.v.data(), two.v.data(), one.v.size() * sizeof(Vec)), 0);
    EXPECT_EQ(std::memcmp(one.rho.data(), two.rho.data(), one.rho.size() * sizeof(Real)), 0);
    // The run did something: the column has started to collapse.
    Real maxSpeed = 0.0;
    for (const Vec& v : one.v) maxSpeed = std::max(maxSpeed, v.norm());
    EXPECT_GT(maxSpeed, 0.01);
}

INSTANTIATE_TEST_SUITE_P(EveryBoundary, Threads,
                         ::testing::Values(BoundaryModel::Dynamic, BoundaryModel::PressureExtrapolation,
                                           BoundaryModel::Combined),
                         [](const auto& param) { return toString(param.param); });
