// Unit tests of the open channel (solver/open_channel.hpp): the exchange of particles at its ends, a
// uniform stream through an empty channel (exact: it stays uniform, at its level, speed and hydrostatic
// pressure, also when a stream hold speeds it up), and the same particles at 1 and 2 threads.
#include "cases/geometry.hpp"
#include "solver/open_channel.hpp"
#include "solver/simulation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

using namespace sph;

namespace {

// A channel of depth d with fluid on x in [0, length], buffers of 3 dx at both ends, a damping zone of
// 1 m, the belt 3 dx beyond each buffer; the stream ramps to (-U, 0) over rampTime.
struct ChannelCase {
    Real dx = 0.04, depth = 0.4, length = 4.0, U = 1.0, rampTime = 0.5;
    ParticleSet particles;
    SolverSettings settings;
    OpenChannel channel;

    ChannelCase() {
        const Real W = cases::kWallLayers * dx;
        settings.dx = dx;
        settings.eos.c0 = 10.0 * std::sqrt(9.81 * depth);
        settings.boundary = BoundaryModel::PressureExtrapolation;
        settings.boundaryDensityFloor = false;
        settings.boundaryViscosity = 0.0;
        settings.domain = {Vec(-W - 8 * dx, -depth - 6 * dx), Vec(length + W + 8 * dx, 0.5)};
        const Vec u(-U, 0.0);
        const Real tRamp = rampTime;
        channel.stream = PrescribedMotion{[u, tRamp](Real t) { return rampedVelocity(u, tRamp, t); }};
        channel.inflowX = length;
        channel.outflowX = 0.0;
        channel.bufferWidth = W;
        channel.dampingEnd = 1.0;
        channel.dampingRate = 15.0 * U / 1.0;
        channel.beltStart = -W - 3 * dx;
        channel.beltLength = length + 2 * W + 6 * dx;
        channel.depth = depth;
        channel.dx = dx;
        const TaitEos eos = settings.eos;
        auto rhoAt = [&](Real y) { return cases::hydrostaticDensity(eos, 9.81, 0.0, y); };
        cases::addFluidBlock(particles, Vec(-W, -depth), Vec(length + W, 0.0), dx, rhoAt);
        for (int a = 0; a < particles.size(); ++a)
            if (particles.r[a].x() < 0.0 || particles.r[a].x() > length)
                particles.type[a] = ParticleType::Buffer;
        cases::addBoundaryBlock(particles, Vec(channel.beltStart, -depth - W),
                                Vec(channel.beltStart + channel.beltLength, -depth), dx, ParticleType::Body,
                                rhoAt);
        for (int a = 0; a < particles.size(); ++a) particles.id[a] = a;
    }

    Simulation simulation() const { return Simulation(particles, settings, std::nullopt, {}, channel); }
};

// With a stream hold asking 1.1 U of the water over [1.5, 3.5) from t = 0, so that it moves the stream
// from the first step on.
ParticleSet runChannel(int threads, int steps) {
    omp_set_num_threads(threads);
    ChannelCase c;
    c.channel.hold = StreamHold{1.1 * c.U, 1.5, 3.5, 0.2, 0.0};
    Simulation sim = c.simulation();
    for (int k = 0; k < steps; ++k) sim.step();
    return sim.particles();
}

} // namespace

TEST(OpenChannel, ExchangeKeepsTheBufferWholeAndDropsWhatLeaves) {
    OpenChannel c;
    c.stream = PrescribedMotion{[](Real) { return Vec(-2.0, 0.0); }};
    c.inflowX = 10.0;
    c.outflowX = 0.0;
    c.bufferWidth = 0.3;
    c.beltStart = -0.5;
    c.beltLength = 11.0;
    c.dampingEnd = 1.0;
    c.depth = 0.1;
    c.dx = 0.1;
    ParticleSet ps;
    ps.add(Vec(9.99, -0.05), Vec(-1.0, 0.0), 1001.0, 0.01, ParticleType::Buffer); // crossed inflowX
    ps.add(Vec(10.2, -0.05), Vec(-1.0, 0.0), 1001.0, 0.01, ParticleType::Buffer); // still in the buffer
    ps.add(Vec(-0.01, -0.1), Vec(-1.5, 0.2), 1002.0, 0.01, ParticleType::Fluid);  // crossed outflowX
    ps.add(Vec(-0.31, -0.1), Vec(-2.0, 0.0), 1002.0, 0.01, ParticleType::Buffer); // past the outflow buffer
    ps.add(Vec(-0.51, -0.6), Vec(-2.0, 0.0), 1003.0, 0.01, ParticleType::Body);   // past the belt's start
    ps.add(Vec(5.0, -0.1), Vec(-2.0, 0.0), 1000.0, 0.01, ParticleType::Fluid);    // in the channel
    ParticleSet kept = ps; // the exchange that leaves the gather to its caller (Simulation::step)
    OpenChannel other = c;
    std::vector<int> keep;
    ASSERT_TRUE(other.exchange(kept, 0.0, keep));
    EXPECT_EQ(kept.size(), 7) << "the particles to drop are still there";
    EXPECT_EQ(keep, (std::vector<int>{0, 1, 2, 4, 5, 6})) << "all but the one past the outflow buffer";
    kept.reorder(keep, false);
    c.exchange(ps, 0.0);
    ASSERT_EQ(ps.size(), 6); // one dropped, one added
    EXPECT_EQ(kept.id, ps.id);
    EXPECT_EQ(kept.r, ps.r);
    EXPECT_EQ(kept.v, ps.v);
    EXPECT_FALSE(other.exchange(kept, 0.0, keep)) << "none left to drop";
    EXPECT_TRUE(keep.empty());
    std::set<int> ids(ps.id.begin(), ps.id.end());
    EXPECT_EQ(ids.size(), 6u) << "ids stay unique";
    EXPECT_EQ(ids.count(3), 0u) << "the particle past the outflow buffer is dropped";
    auto withId = [&](int id) {
        for (int a = 0; a < ps.size(); ++a)
            if (ps.id[a] == id) return a;
        return -1;
    };
    const int entered = withId(0), copy = withId(6), leaving = withId(2), belt = withId(4);
    ASSERT_GE(entered, 0);
    ASSERT_GE(copy, 0) << "the copy takes the next id";
    EXPECT_EQ(ps.type[entered], ParticleType::Fluid);
    EXPECT_EQ(ps.type[copy], ParticleType::Buffer);
    EXPECT_NEAR(ps.r[copy].x(), 9.99 + 0.3, 1e-12);
    EXPECT_EQ(ps.r[copy].y(), -0.05);
    EXPECT_EQ(ps.rho[copy], 1001.0);
    EXPECT_EQ(ps.m[copy], 0.01);
    EXPECT_EQ(ps.type[withId(1)], ParticleType::Buffer);
    EXPECT_EQ(ps.type[leaving], ParticleType::Buffer);
    // No water over the damping zone: the level is -d, and the outflow runs slower than the stream.
    EXPECT_NEAR(ps.v[leaving].x(), -2.0 + std::sqrt(9.81 / 0.1) * 0.1, 1e-12);
    EXPECT_EQ(ps.v[leaving].y(), 0.0);
    EXPECT_EQ(ps.rho[leaving], 1002.0);
    EXPECT_NEAR(ps.r[belt].x(), -0.51 + 11.0, 1e-12);
    EXPECT_EQ(ps.type[withId(5)], ParticleType::Fluid);
    EXPECT_EQ(ps.p.size(), ps.r.size()) << "every field has every particle";
}

TEST(OpenChannel, OutflowLevelIsTheWatersMeanLevelOverTheDampingZone) {
    ChannelCase c;
    EXPECT_NEAR(c.channel.outflowLevel(c.particles), 0.0, 1e-3 * c.dx); // the lattice at the still level
    ParticleSet raised = c.particles;
    for (int i = 0; i < 100; ++i) // one more row over the zone: the level rises by dx
        raised.add(Vec((i + 0.5) * c.dx, 0.5 * c.dx), Vec::Zero(), 1000.0, 1000.0 * c.dx * c.dx,
                   ParticleType::Fluid);
    EXPECT_NEAR(c.channel.outflowLevel(raised), c.dx, 1e-3 * c.dx);
    // Sommerfeld's long wave leaves: the outflow runs faster by sqrt(g / d) eta after an exchange.
    c.channel.exchange(raised, 1.0);
    EXPECT_NEAR(c.channel.outflowVelocity(1.0).x(), -c.U - std::sqrt(9.81 / c.depth) * c.dx, 1e-3);
}

TEST(OpenChannel, InflowAnswersTheLevelOverItsZone) {
    ChannelCase c;
    c.channel.inflowZone = 1.0;
    EXPECT_NEAR(c.channel.inflowLevel(c.particles), 0.0, 1e-3 * c.dx); // the lattice at the still level
    ParticleSet raised = c.particles;
    for (int i = 0; i < 25; ++i) // one more row over the inflow zone [3, 4]: the level rises by dx
        raised.add(Vec(c.length - (i + 0.5) * c.dx, 0.5 * c.dx), Vec::Zero(), 1000.0, 1000.0 * c.dx * c.dx,
                   ParticleType::Fluid);
    EXPECT_NEAR(c.channel.inflowLevel(raised), c.dx, 1e-3 * c.dx);
    EXPECT_NEAR(c.channel.outflowLevel(raised), 0.0, 1e-3 * c.dx) << "the outflow's zone is not the inflow's";
    // A long wave leaving upstream: the inflow runs slower by sqrt(g / d) eta after an exchange, and its
    // buffer takes that velocity.
    c.channel.exchange(raised, 1.0);
    const Real expected = -c.U + std::sqrt(9.81 / c.depth) * c.dx;
    EXPECT_NEAR(c.channel.inflowVelocity(1.0).x(), expected, 1e-3);
    c.channel.applyBoundaryVelocity(raised, 1.0);
    for (int a = 0; a < raised.size(); ++a) {
        if (raised.type[a] == ParticleType::Buffer && raised.r[a].x() > c.length) {
            EXPECT_NEAR(raised.v[a].x(), expected, 1e-3);
        }
    }
    // Without a zone the inflow is the stream's, whatever the level.
    c.channel.inflowZone = 0.0;
    c.channel.exchange(raised, 1.0);
    EXPECT_EQ(c.channel.inflowVelocity(1.0), c.channel.stream.velocity(1.0));
}

namespace {

// With heldSpeed > 0 a stream hold over [1.5, 3.5) m asks the water there to pass at heldSpeed U (time
// constant 0.2 s from the ramp's end): the stream speeds up to it and stays uniform.
void expectUniformStreamKeepsItsLevelSpeedAndPressure(Real inflowZone, Real heldSpeed = 0.0) {
    // Exact: the stream stays uniform, at the still level, the speed U and hydrostatic pressure.
    // Tolerances (proposed, VALIDATION.md section 1's): pressure and speed within 3%, the RMS vertical
    // speed within 3% of U (the particles' own noise; one particle may reach about 5%), the level within
    // one dx, and the fluid's particles within 3% of the start's.
    ChannelCase c;
    c.channel.inflowZone = inflowZone;
    const Real speed = heldSpeed > 0.0 ? heldSpeed * c.U : c.U;
    if (heldSpeed > 0.0) c.channel.hold = StreamHold{speed, 1.5, 3.5, 0.2, c.rampTime};
    Simulation sim = c.simulation();
    int fluidAtStart = 0;
    for (int a = 0; a < c.particles.size(); ++a) fluidAtStart += c.particles.isFluid(a);
    long entered = 0;
    while (sim.time() < 3.0) sim.step(); // the water has moved 2.75 m of the channel's 4
    const ParticleSet& ps = sim.particles();
    int fluid = 0, inside = 0;
    Real vx = 0.0, vy2 = 0.0, pBottom = 0.0, yBottom = 0.0;
    int bottomCount = 0;
    std::vector<Real> top(20, -1e9); // highest fluid particle in bins of 0.1 m over x in [1.5, 3.5]
    for (int a = 0; a < ps.size(); ++a) {
        if (!ps.isFluid(a)) continue;
        ++fluid;
        entered += ps.id[a] >= c.particles.size();
        const Real x = ps.r[a].x();
        if (x < 1.5 || x >= 3.5) continue;
        ++inside;
        vx += ps.v[a].x();
        vy2 += ps.v[a].y() * ps.v[a].y();
        const int bin = static_cast<int>((x - 1.5) / 0.1);
        top[bin] = std::max(top[bin], ps.r[a].y());
        if (ps.r[a].y() < -c.depth + 3.0 * c.dx && ps.r[a].y() > -c.depth + 2.0 * c.dx) {
            pBottom += ps.p[a];
            yBottom += ps.r[a].y();
            ++bottomCount;
        }
    }
    ASSERT_GT(inside, 0);
    EXPECT_GT(entered, 0.5 * c.depth / c.dx * 2.0 / c.dx) << "the inflow fed the channel";
    EXPECT_NEAR(vx / inside, -speed, 0.03 * speed);
    EXPECT_NEAR(sim.channel()->streamCorrection(), speed - c.U, 0.03 * speed);
    EXPECT_LT(std::sqrt(vy2 / inside), 0.03 * c.U);
    for (Real y : top) EXPECT_NEAR(y, -0.5 * c.dx, c.dx);
    ASSERT_GT(bottomCount, 0);
    const Real yMean = yBottom / bottomCount;
    const Real pExact = 1000.0 * 9.81 * (0.0 - yMean);
    EXPECT_NEAR(pBottom / bottomCount, pExact, 0.03 * pExact);
    EXPECT_NEAR(fluid, fluidAtStart, 0.03 * fluidAtStart);
}

} // namespace

TEST(OpenChannel, UniformStreamKeepsItsLevelSpeedAndPressure) {
    expectUniformStreamKeepsItsLevelSpeedAndPressure(0.0);
}

// The same with the inflow answering the level over its last metre (no long wave to let out: the same
// stream).
TEST(OpenChannel, UniformStreamKeepsItsLevelWithTheInflowLettingWavesOut) {
    expectUniformStreamKeepsItsLevelSpeedAndPressure(1.0);
}

// The stream held so that the water passes at 1.1 U: it speeds up by 0.1 U and stays uniform.
TEST(OpenChannel, HeldStreamSpeedsUpToTheSpeedAskedAndStaysUniform) {
    expectUniformStreamKeepsItsLevelSpeedAndPressure(1.0, 1.1);
}

TEST(OpenChannel, OneAndTwoThreadsGiveBitwiseIdenticalParticles) {
    // 1,500 steps: the inflow has added particles and the outflow dropped some.
    const ParticleSet one = runChannel(1, 1500);
    const ParticleSet two = runChannel(2, 1500);
    omp_set_num_threads(2);
    ASSERT_EQ(one.size(), two.size());
    ASSERT_EQ(one.id, two.id);
    EXPECT_EQ(std::memcmp(one.r.data(), two.r.data(), one.r.size() * sizeof(Vec)), 0);
    EXPECT_EQ(std::memcmp(one.v.data(), two.v.data(), one.v.size() * sizeof(Vec)), 0);
    EXPECT_EQ(std::memcmp(one.rho.data(), two.rho.data(), one.rho.size() * sizeof(Real)), 0);
    const int start = ChannelCase().particles.size();
    EXPECT_GT(*std::max_element(one.id.begin(), one.id.end()), start) << "particles entered";
}
