// Unit tests of the sliding walls (solver/wall_slip.hpp): a wall particle with a tangent pushes fluid along
// its wall only by the pressure's mean over its segment, a uniform pressure along a straight sliding wall
// gives no force along it, and a fluid block on a sliding floor that runs past it takes no momentum along
// it.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sph;
using namespace sph::test;

namespace {

// The force on a compressed fluid particle at the origin and its reaction on one wall particle at rest
// 0.72 dx from it, below and to the side (inside the repulsion's range 0.8 dx), with the wall's tangent t.
struct PairForces {
    Vec onFluid, onWall;
};

PairForces forcesWithTangent(const Vec& t, Real repulsion, PairPrecision precision) {
    const Real dx = 0.01, mFluid = 1005.0 * dx * dx, mWall = 1000.0 * dx * dx;
    ParticleSet ps;
    ps.add(Vec(0.0, 0.0), Vec::Zero(), 1005.0, mFluid, ParticleType::Fluid); // P > 0
    ps.add(Vec(0.4 * dx, -0.6 * dx), Vec::Zero(), 1000.0, mWall, ParticleType::Wall);
    ps.slip.resize(2);
    ps.slip[1] = {float(t.x()), float(t.y())};
    SolverSettings s = freeSettings(dx);
    s.wallRepulsion = repulsion;
    s.pairPrecision = precision;
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    const ParticleSet& out = sim.particles();
    return {mFluid * out.dvdt[indexOfId(out, 0)], mWall * out.dvdt[indexOfId(out, 1)]};
}

} // namespace

// Gripping (t = 0), the pair's pressure and repulsion push the fluid along r_ab, which has a part along
// the wall; sliding along x, the part along the wall is the pressure's mean over the wall particle's
// segment, -m_w (P_f/rho_f^2 + P_w/rho_w^2) [W(|r + t dx/2|) - W(|r - t dx/2|)] / dx (solver/wall_slip.hpp,
// here with r = r_f - r_w), the repulsion's part is gone, and the normal part is the gripping one's, bit
// for bit; a tilted tangent leaves the same mean along itself (to the round-off of its float storage).
// The wall's reaction stays equal and opposite in each case. With or without the repulsion (the slip
// alone selects the walls' contact terms), in double and single pair precision.
TEST(WallSlip, SlidingWallPushesAlongItsNormalAndAlongItTheSegmentsMeanPressure) {
    const Real dx = 0.01, mFluid = 1005.0 * dx * dx, mWall = 1000.0 * dx * dx;
    const SolverSettings s = freeSettings(dx);
    const CubicSplineKernel kernel(s.h());
    const TaitEos eos = s.eos;
    const Vec r(-0.4 * dx, 0.6 * dx); // fluid minus wall
    auto meanAlong = [&](const Vec& t) {
        const Real pressure = eos.pressure(1005.0) / (1005.0 * 1005.0); // the wall's P = 0 (rho0)
        const Real mean =
            (kernel.value((r + 0.5 * dx * t).norm()) - kernel.value((r - 0.5 * dx * t).norm())) / dx;
        return -mFluid * mWall * pressure * mean;
    };
    for (const PairPrecision precision : {PairPrecision::Double, PairPrecision::Single}) {
        const Real roundOff = precision == PairPrecision::Double ? 1e-12 : 1e-6;
        for (const Real repulsion : {0.0, 10.0}) {
            const PairForces grip = forcesWithTangent(Vec::Zero(), repulsion, precision);
            const PairForces slide = forcesWithTangent(Vec(1.0, 0.0), repulsion, precision);
            const Vec tilt(0.6, 0.8);
            const PairForces tilted = forcesWithTangent(tilt, repulsion, precision);
            const Real scale = grip.onFluid.norm();
            ASSERT_GT(std::abs(grip.onFluid.x()), 0.1 * scale) << "the gripping force has a part along x";
            EXPECT_NEAR(slide.onFluid.x(), meanAlong(Vec(1.0, 0.0)), roundOff * scale);
            EXPECT_GT(std::abs(slide.onFluid.x() - grip.onFluid.x()), 0.01 * scale);
            EXPECT_EQ(slide.onFluid.y(), grip.onFluid.y());
            EXPECT_NEAR(tilted.onFluid.dot(tilt), meanAlong(tilt), 1e-6 * scale); // t stored in float
            EXPECT_GT(tilted.onFluid.norm(), 0.1 * scale);
            for (const PairForces& f : {grip, slide, tilted})
                EXPECT_NEAR((f.onFluid + f.onWall).norm(), 0.0, roundOff * scale);
        }
    }
}

namespace {

// The force along x on a fluid particle at uniform pressure, 1 dx above a straight wall of three rows of
// 40 particles (dynamic boundary at the fluid's density), s dx along from one of its particles.
Real pullAlongStraightWall(Real s, bool slides) {
    const Real dx = 0.01, rho = 1005.0;
    ParticleSet ps;
    ps.add(Vec(s * dx, dx), Vec::Zero(), rho, rho * dx * dx, ParticleType::Fluid);
    for (int i = -20; i < 20; ++i)
        for (int j = 0; j < 3; ++j)
            ps.add(Vec(i * dx, -j * dx), Vec::Zero(), rho, rho * dx * dx, ParticleType::Wall);
    if (slides) {
        ps.slip.resize(ps.size());
        for (int a = 1; a < ps.size(); ++a) ps.slip[a] = {1.0f, 0.0f};
    }
    Simulation sim(ps, freeSettings(dx));
    sim.evaluateRates(0.0);
    const ParticleSet& out = sim.particles();
    const int f = indexOfId(out, 0);
    return out.dvdt[f].x() / out.dvdt[f].norm();
}

} // namespace

// The hollows: at a uniform pressure a gripping wall pulls a fluid particle toward the nearest point
// above one of its particles (a force along the wall of about 0.7% of the push off it, the lattice's
// friction when the wall moves past); along a sliding wall the segments' means telescope, and the force
// along it is round-off wherever the particle is.
TEST(WallSlip, UniformPressureAlongAStraightSlidingWallGivesNoForceAlongIt) {
    for (const Real s : {0.1, 0.25, 0.4}) {
        EXPECT_GT(std::abs(pullAlongStraightWall(s, false)), 3e-3) << s;
        EXPECT_LT(std::abs(pullAlongStraightWall(s, true)), 1e-12) << s;
    }
}

// A jittered, compressed block of fluid at rest on three rows of floor running past it at 0.5 m/s, with
// the artificial viscosity against walls on: gripping, the floor's pressure, viscosity and repulsion pull
// the block along; sliding, the block's momentum along the floor does not change (the sum of m dv/dt
// along x over the fluid is round-off of the vertical push), as on a free-slip wall.
TEST(WallSlip, FluidOnASlidingFloorTakesNoMomentumAlongIt) {
    auto pullAlongFloor = [](bool slides) {
        const Real dx = 0.01;
        std::mt19937 rng(7);
        std::uniform_real_distribution<Real> jitter(-0.15 * dx, 0.15 * dx), squeeze(1000.0, 1010.0);
        ParticleSet ps;
        for (int i = 0; i < 16; ++i)
            for (int j = 0; j < 6; ++j)
                ps.add(Vec((i + 0.5) * dx + jitter(rng), (j + 0.5) * dx + jitter(rng)), Vec::Zero(),
                       squeeze(rng), 1000.0 * dx * dx, ParticleType::Fluid);
        for (int i = -3; i < 19; ++i)
            for (int j = 0; j < 3; ++j) {
                ps.add(Vec((i + 0.5) * dx, -(j + 0.5) * dx), Vec(0.5, 0.0), 1000.0, 1000.0 * dx * dx,
                       ParticleType::Body);
                if (!slides) continue;
                ps.slip.resize(ps.size());
                ps.slip.back() = {1.0f, 0.0f};
            }
        SolverSettings s = freeSettings(dx);
        s.alpha = 0.1;
        s.wallRepulsion = 1.0;
        Simulation sim(ps, s);
        sim.evaluateRates(0.0);
        const ParticleSet& out = sim.particles();
        Real along = 0.0, across = 0.0;
        for (int a = 0; a < out.size(); ++a)
            if (out.isFluid(a)) {
                along += out.m[a] * out.dvdt[a].x();
                across += out.m[a] * std::abs(out.dvdt[a].y());
            }
        EXPECT_GT(across, 0.0);
        return std::abs(along) / across;
    };
    EXPECT_GT(pullAlongFloor(false), 1e-3); // the lattice's grip
    EXPECT_LT(pullAlongFloor(true), 1e-12); // double pair precision: round-off
}
