// Unit tests of particle shifting: its sums on a lattice, a displaced particle moved back toward its
// site, the free surface and its vicinity left alone, the step's cap, positions only and only when on.
#include "solver/kernel.hpp"
#include "solver/particle_shifting.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace sph;
using namespace sph::test;

namespace {

constexpr Real kDx = 0.01;
constexpr int kN = 15; // a 15 x 15 lattice: its centre is more than 2h from every edge

SolverSettings shiftingSettings(Real A) {
    SolverSettings s = freeSettings(kDx);
    s.shifting = A;
    return s;
}

int centreId() {
    return (kN / 2) * kN + kN / 2;
}

// The particles of ps after one rates pass (before) and then one shift with coefficient A (after), on
// the simulation's grid.
struct Shifted {
    ParticleSet before, after;
};
Shifted shifted(const ParticleSet& ps, Real A, ShiftNearSurface near = ShiftNearSurface::Dropped,
                Real maxPressure = std::numeric_limits<Real>::infinity()) {
    Simulation sim(ps, shiftingSettings(0.08));
    sim.evaluateRates(0.0);
    Shifted s{sim.particles(), sim.particles()};
    const CubicSplineKernel kernel(shiftingSettings(0.08).h());
    shiftParticles(s.after, sim.grid(), kernel.radius(), A, kernel.h(), near, maxPressure);
    return s;
}

// -sum_b V_b r_ab . grad_a W_ab over the lattice sites around one inside the bulk, with the paper's
// eq. 3 kernel derivative written out independently of solver/kernel.hpp: r_ab . grad W = r dW/dr.
Real latticeDivR(Real h) {
    const Real aD = 10.0 / (7.0 * M_PI * h * h);
    Real sum = 0.0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j) {
            const Real r = kDx * std::sqrt(Real(i * i + j * j));
            const Real q = r / h;
            if (r == 0.0 || q >= 2.0) continue;
            const Real dWdr =
                q < 1.0 ? aD * (-3.0 * q + 2.25 * q * q) / h : -aD * 0.75 * (2.0 - q) * (2.0 - q) / h;
            sum -= kDx * kDx * r * dWdr;
        }
    return sum;
}

} // namespace

// In the bulk of a regular lattice div r is the lattice sum (2 = d in the continuum; 2.02 for the cubic
// spline at h = 1.3 dx) and grad C = 0 by symmetry; at the top row div r falls below the free surface's
// threshold (about half the neighbours are missing), at the second it is above it.
TEST(Shifting, SumsOnALattice) {
    const ParticleSet out = shifted(lattice(kN, kDx, 1000.0), 0.08).before;
    const int c = indexOfId(out, centreId());
    EXPECT_NEAR(out.divR[c], latticeDivR(shiftingSettings(0.08).h()), 1e-12);
    EXPECT_NEAR(out.divR[c], 2.0, 0.05); // the continuum's d = 2, within the lattice sum's error
    EXPECT_LT(out.gradC[c].norm() * kDx, 1e-12);
    const int top = indexOfId(out, (kN / 2) * kN + kN - 1); // middle of the top row
    EXPECT_LT(out.divR[top], kFreeSurfaceDivR);
    EXPECT_GT(out.divR[top], 0.5);
    EXPECT_GT(out.divR[indexOfId(out, (kN / 2) * kN + kN - 2)], kFreeSurfaceDivR);
    // C rises into the fluid: the gradient at the top row points down.
    EXPECT_LT(out.gradC[top].y(), 0.0);
}

// A particle pushed toward one neighbour sits in a concentration that rises toward it: the shift moves
// it back toward its lattice site, and by no more than the cap.
TEST(Shifting, MovesADisplacedParticleBackTowardItsSite) {
    ParticleSet ps = lattice(kN, kDx, 1000.0);
    const int c = indexOfId(ps, centreId());
    const Vec site = ps.r[c];
    ps.r[c] += Vec(0.3 * kDx, 0.1 * kDx);
    const Shifted s = shifted(ps, 0.08);
    const int a = indexOfId(s.after, centreId());
    const Real before = (s.before.r[a] - site).norm();
    const Real after = (s.after.r[a] - site).norm();
    const Real h = shiftingSettings(0.08).h();
    EXPECT_LT(after, 0.99 * before); // at least 1% of the way back in one step
    EXPECT_LE(before - after, kShiftingMaxStepOverH * h * (1.0 + 1e-12));
    // A large coefficient is held at the cap.
    const Shifted capped = shifted(ps, 1000.0);
    const int b = indexOfId(capped.after, centreId());
    EXPECT_NEAR((capped.after.r[b] - capped.before.r[b]).norm(), kShiftingMaxStepOverH * h, 1e-12 * h);
}

// Neither the free surface (the lattice's edges) nor the fluid within 2h of it is shifted, nor are
// wall particles; the jittered bulk is.
TEST(Shifting, LeavesTheSurfaceItsVicinityAndWallsAlone) {
    ParticleSet ps = lattice(kN, kDx, 1000.0, 0.1, 7);
    for (int a = 0; a < ps.size(); ++a)
        if (ps.r[a].y() < -0.5 * (kN - 1) * kDx + 0.5 * kDx) ps.type[a] = ParticleType::Wall; // bottom row
    const Shifted s = shifted(ps, 0.08);
    const Real radius2 = std::pow(CubicSplineKernel(shiftingSettings(0.08).h()).radius(), 2);
    int moved = 0, surface = 0;
    for (int a = 0; a < s.after.size(); ++a) {
        const bool still = s.after.r[a] == s.before.r[a];
        bool nearSurface = false;
        for (int b = 0; b < s.before.size(); ++b)
            nearSurface |= s.before.isFluid(b) && s.before.divR[b] < kFreeSurfaceDivR &&
                           (s.before.r[a] - s.before.r[b]).squaredNorm() < radius2;
        if (!s.before.isFluid(a) || nearSurface) {
            EXPECT_TRUE(still) << "particle " << s.before.id[a];
        } else {
            moved += still ? 0 : 1;
        }
        surface += s.before.isFluid(a) && s.before.divR[a] < kFreeSurfaceDivR ? 1 : 0;
        // The top two rows lie within 2h = 2.6 dx of the top row's surface.
        if (s.before.r[a].y() > 0.5 * (kN - 1) * kDx - 1.5 * kDx) {
            EXPECT_TRUE(still) << "top-row particle " << s.before.id[a];
        }
    }
    EXPECT_GT(surface, 2 * kN); // the left, right and top edges (41 of their particles)
    EXPECT_GT(moved, 20);       // the jittered bulk was shifted
}

// delta+-SPH's treatment (Sun et al. 2017): near the surface each particle keeps the part of its shift
// along the surface, orthogonal to the normal n = the weighted mean of -grad C over the free-surface
// particles within 2h (brute force here: every particle, weights (1 - r^2 / 4h^2)^2); in the bulk the
// shift is the full one; a splash (div r < kSplashDivR) stays where it is.
TEST(Shifting, TangentialKeepsTheShiftAlongTheSurface) {
    ParticleSet ps = lattice(kN, kDx, 1000.0, 0.1, 11);
    ps.add(Vec(0.0, 0.5), Vec::Zero(), 1000.0, ps.m[0], ParticleType::Fluid); // a lone drop above
    const Real A = 0.08;
    const Shifted dropped = shifted(ps, A);
    const Shifted tangential = shifted(ps, A, ShiftNearSurface::Tangential);
    const Real h = shiftingSettings(A).h();
    const Real radius2 = std::pow(CubicSplineKernel(h).radius(), 2);
    const ParticleSet& before = tangential.before;
    int alongSurface = 0, bulk = 0;
    for (int a = 0; a < before.size(); ++a) {
        const Vec moved = tangential.after.r[a] - before.r[a];
        if (before.divR[a] < kSplashDivR) {
            EXPECT_TRUE(moved.isZero()) << "splash particle " << before.id[a];
            continue;
        }
        Vec normal = Vec::Zero();
        bool near = false;
        for (int b = 0; b < before.size(); ++b) {
            const Real q2 = (before.r[a] - before.r[b]).squaredNorm() / radius2;
            if (!before.isFluid(b) || before.divR[b] >= kFreeSurfaceDivR || q2 >= 1.0) continue;
            near = true;
            normal -= (1.0 - q2) * (1.0 - q2) * before.gradC[b];
        }
        Vec full = -A * h * h * before.gradC[a];
        if (near) {
            normal.normalize();
            full -= full.dot(normal) * normal;
            EXPECT_NEAR(moved.dot(normal), 0.0, 1e-12 * h) << "particle " << before.id[a];
            alongSurface += moved.norm() > 1e-6 * h ? 1 : 0;
            EXPECT_TRUE((dropped.after.r[a] - dropped.before.r[a]).isZero()); // the default leaves it
        } else {
            bulk += moved.norm() > 1e-6 * h ? 1 : 0;
        }
        const Real cap = kShiftingMaxStepOverH * h;
        if (full.norm() > cap) full *= cap / full.norm();
        EXPECT_NEAR((moved - full).norm(), 0.0, 1e-12 * h) << "particle " << before.id[a];
    }
    EXPECT_GT(alongSurface, 4 * kN); // the jittered rows within 2h of the edges moved along them
    EXPECT_GT(bulk, 20);
}

// One step with and without shifting from the same jittered lattice: the velocities and densities are
// bitwise the same (the shifting sums are their own accumulators, the shift moves positions only), the
// positions are not.
TEST(Shifting, MovesOnlyPositionsAndOnlyWhenOn) {
    const ParticleSet start = lattice(kN, kDx, 1000.0, 0.1, 3);
    Simulation off(start, shiftingSettings(0.0));
    Simulation on(start, shiftingSettings(0.08));
    off.step();
    on.step();
    const ParticleSet& a = off.particles();
    const ParticleSet& b = on.particles();
    ASSERT_EQ(a.id, b.id);
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(a.rho, b.rho);
    int moved = 0;
    for (int k = 0; k < a.size(); ++k) moved += a.r[k] != b.r[k] ? 1 : 0;
    EXPECT_GT(moved, 20);
}

// With a pressure limit only the particles below it are shifted: on a jittered lattice whose pressure
// rises with x (P = 2,000 x / dx Pa from its middle), the bulk particles left of the limit's P = 0 move
// and those right of it stay.
TEST(Shifting, MovesOnlyTheParticlesBelowThePressureLimit) {
    ParticleSet ps = lattice(kN, kDx, 1000.0, 0.1, 11);
    const SolverSettings s = shiftingSettings(0.08);
    for (int a = 0; a < ps.size(); ++a) ps.rho[a] = s.eos.density(2000.0 * ps.r[a].x() / kDx);
    const Shifted all = shifted(ps, 0.08);
    const Shifted limited = shifted(ps, 0.08, ShiftNearSurface::Dropped, 0.0);
    int movedBelow = 0, movedAbove = 0, movedWithout = 0;
    for (int a = 0; a < limited.after.size(); ++a) {
        const bool moved = limited.after.r[a] != limited.before.r[a];
        (limited.before.p[a] < 0.0 ? movedBelow : movedAbove) += moved ? 1 : 0;
        movedWithout += all.after.r[a] != all.before.r[a] && limited.before.p[a] >= 0.0 ? 1 : 0;
        if (moved) {
            EXPECT_EQ(limited.after.r[a], all.after.r[a]) << "the same shift where it applies";
        }
    }
    EXPECT_GT(movedBelow, 10);
    EXPECT_EQ(movedAbove, 0);
    EXPECT_GT(movedWithout, 10) << "without the limit those particles move";
}
