// Unit tests of the tensile instability control (solver/momentum.hpp, tensionControl): in tension the
// fluid's pressure gradient takes the difference form, which a uniform suction leaves at rest and which
// follows a linear pressure field; at P >= 0 the pass is the sum form bit for bit.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace sph;
using namespace sph::test;

namespace {

constexpr Real kDx = 0.01;
constexpr int kN = 21;

// The particles at rest (no viscous or XSPH part) with the pressure P(x) and the masses that make each
// volume dx^2, after one rates pass.
ParticleSet accelerationsOf(ParticleSet ps, bool tensionControl, const std::function<Real(Vec)>& pressure) {
    SolverSettings s = freeSettings(kDx);
    s.tensionControl = tensionControl;
    for (int i = 0; i < ps.size(); ++i) {
        ps.v[i] = Vec::Zero();
        ps.rho[i] = s.eos.density(pressure(ps.r[i]));
        ps.m[i] = ps.rho[i] * kDx * kDx; // each particle's volume m / rho the lattice's dx^2
    }
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    return sim.particles();
}

// Farther than the kernel's support plus one spacing from the lattice's edges.
bool inBulk(const Vec& p) {
    const Real edge = 0.5 * (kN - 1) * kDx - 2.0 * 1.3 * kDx - kDx;
    return std::abs(p.x()) < edge && std::abs(p.y()) < edge;
}

} // namespace

// A uniform suction of -2 kPa on a jittered lattice: the sum form pulls the particles toward their
// nearest neighbours (the tensile instability's clumping force, 2 P / rho^2 sum m_b grad W, non-zero as
// soon as the lattice is disordered); the difference form gives no force at all (round-off).
TEST(TensionControl, UniformSuctionPullsNoParticle) {
    const ParticleSet start = lattice(kN, kDx, 1000.0, 0.2, 5);
    const auto uniform = [](Vec) { return -2000.0; };
    const ParticleSet sum = accelerationsOf(start, false, uniform);
    const ParticleSet difference = accelerationsOf(start, true, uniform);
    Real largestSum = 0.0, largestDifference = 0.0;
    for (int i = 0; i < sum.size(); ++i) {
        if (!inBulk(sum.r[i])) continue;
        largestSum = std::max(largestSum, sum.dvdt[i].norm());
        largestDifference = std::max(largestDifference, difference.dvdt[i].norm());
    }
    EXPECT_GT(largestSum, 1.0); // [m/s^2]
    EXPECT_LT(largestDifference, 1e-9 * largestSum);
}

// P = -3 kPa + G x (in tension everywhere) on a regular lattice: the difference form's acceleration is
// -G / rho within 1.5%: the lattice sum's error of the kernel gradient's first moment (div r = 2.02
// against the continuum's 2, 1%) and the densities' 0.05% change across the lattice.
TEST(TensionControl, FollowsALinearPressureField) {
    const Real G = 2000.0; // [Pa/m]
    const ParticleSet out =
        accelerationsOf(lattice(kN, kDx, 1000.0), true, [&](Vec r) { return -3000.0 + G * r.x(); });
    int checked = 0;
    for (int i = 0; i < out.size(); ++i) {
        if (!inBulk(out.r[i])) continue;
        const Real expected = -G / out.rho[i];
        EXPECT_NEAR(out.dvdt[i].x(), expected, 0.015 * std::abs(expected)) << "particle " << out.id[i];
        EXPECT_NEAR(out.dvdt[i].y(), 0.0, 1e-9 * std::abs(expected));
        ++checked;
    }
    EXPECT_GT(checked, 100);
}

// Wherever P >= 0 the control changes nothing: the same particles bit for bit.
TEST(TensionControl, LeavesCompressionAlone) {
    const ParticleSet start = lattice(kN, kDx, 1000.0, 0.2, 9);
    const auto compressed = [](Vec r) { return 500.0 + 1000.0 * r.y() * r.y(); };
    const ParticleSet off = accelerationsOf(start, false, compressed);
    const ParticleSet on = accelerationsOf(start, true, compressed);
    for (int i = 0; i < off.size(); ++i) {
        EXPECT_EQ(off.dvdt[i].x(), on.dvdt[i].x());
        EXPECT_EQ(off.dvdt[i].y(), on.dvdt[i].y());
    }
}

// The control's region on a square of water: the outer row is the free surface (div r about 1.3, below
// 1.5), so every particle within the support 2h = 2.6 dx of it is outside the region (the rows 0, 1, 2
// from the edge), and the rows from the third inward are in it (the middle of each row checked).
TEST(TensionControl, RegionIsTheFluidBeyondTheSupportOfTheSurface) {
    const ParticleSet out = accelerationsOf(lattice(kN, kDx, 1000.0), true, [](Vec) { return 0.0; });
    const int middle = kN / 2;
    for (int row = 0; row <= middle; ++row) {
        const int id = middle * kN + (kN - 1 - row); // row `row` from the top, in the middle
        EXPECT_EQ(out.bulk[indexOfId(out, id)], row >= 3 ? 1.0 : 0.0) << "row " << row << " from the top";
    }
}
