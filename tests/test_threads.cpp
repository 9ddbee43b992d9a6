// Unit test of determinism: 1 and 2 threads give bitwise identical particles.
#include "cases/registry.hpp"
#include "solver/simulation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

using namespace sph;

namespace {

ParticleSet runDamBreak(int threads, int steps, cases::RunOverrides o) {
    omp_set_num_threads(threads);
    o.resolution = 12;
    o.filterInterval = 5; // the MLS filter runs too
    cases::CaseSetup setup = cases::findCase("dam_break")->make(o);
    Simulation sim(std::move(setup.particles), setup.settings, setup.motion);
    for (int k = 0; k < steps; ++k) sim.step();
    return sim.particles();
}

void expectBitwiseIdentical(const cases::RunOverrides& o) {
    const ParticleSet one = runDamBreak(1, 120, o);
    const ParticleSet two = runDamBreak(2, 120, o);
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

} // namespace

class Threads : public ::testing::TestWithParam<BoundaryModel> {};

TEST_P(Threads, OneAndTwoThreadsGiveBitwiseIdenticalParticles) {
    cases::RunOverrides o;
    o.boundary = GetParam();
    expectBitwiseIdentical(o);
}

INSTANTIATE_TEST_SUITE_P(EveryBoundary, Threads,
                         ::testing::Values(BoundaryModel::Dynamic, BoundaryModel::PressureExtrapolation,
                                           BoundaryModel::Combined),
                         [](const auto& param) { return toString(param.param); });

// Walls that hold suction with the wall repulsion on (the pass with one more term).
TEST(Threads, WallRepulsionGivesBitwiseIdenticalParticles) {
    cases::RunOverrides o;
    o.boundary = BoundaryModel::PressureExtrapolation;
    o.boundaryFloor = false;
    o.wallRepulsion = 1.0; // [m^2/s^2], about the square of the surge's speed
    expectBitwiseIdentical(o);
}

// Particle shifting on (the pass with its sums, and the shift after the corrector).
TEST(Threads, ShiftingGivesBitwiseIdenticalParticles) {
    cases::RunOverrides o;
    o.shifting = 0.08;
    expectBitwiseIdentical(o);
}

// The tensile instability control on (the pair's two sides differ in tension).
TEST(Threads, TensionControlGivesBitwiseIdenticalParticles) {
    cases::RunOverrides o;
    o.tensionControl = true;
    expectBitwiseIdentical(o);
}

// Density diffusion on (one more term in the pass, on both sides of each pair).
TEST(Threads, DensityDiffusionGivesBitwiseIdenticalParticles) {
    cases::RunOverrides o;
    o.densityDiffusion = 0.1;
    expectBitwiseIdentical(o);
}

// The predictor-corrector (--scheme paper's; the default Verlet's history, carried through every reorder,
// is in every other test here).
TEST(Threads, PredictorCorrectorGivesBitwiseIdenticalParticles) {
    cases::RunOverrides o;
    o.integrator = Integrator::PredictorCorrector;
    expectBitwiseIdentical(o);
}

// The pair terms in single precision, with the transom's walls and shift (the packed records, float lane
// sums).
TEST(Threads, SinglePrecisionPairTermsGiveBitwiseIdenticalParticles) {
    cases::RunOverrides o;
    o.pairPrecision = PairPrecision::Single;
    o.boundary = BoundaryModel::PressureExtrapolation;
    o.boundaryFloor = false;
    o.wallRepulsion = 1.0;
    o.shifting = 0.08;
    expectBitwiseIdentical(o);
}
