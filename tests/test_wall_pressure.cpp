// Unit tests of the wall pressure extrapolated from the fluid (Adami et al. 2012).
#include "solver/wall_pressure.hpp"

#include "solver/equation_of_state.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <limits>

using namespace sph;
using namespace sph::test;

namespace {

constexpr Real kDx = 0.02;

// Fluid of depth H over y in (0, H) and three rows of wall below, at x in [-0.3, 0.3]; the fluid
// density from p_fluid(y), the walls at rho0.
ParticleSet fluidOverWall(const TaitEos& eos, Real H, ParticleType wallType,
                          Real (*pressure)(Real y, Real H)) {
    ParticleSet ps;
    for (int i = -15; i < 15; ++i) {
        const Real x = (i + 0.5) * kDx;
        for (Real y = 0.5 * kDx; y < H; y += kDx)
            ps.add(Vec(x, y), Vec::Zero(), eos.density(pressure(y, H)), eos.rho0 * kDx * kDx,
                   ParticleType::Fluid);
        for (int k = 0; k < 3; ++k)
            ps.add(Vec(x, -(k + 0.5) * kDx), Vec::Zero(), eos.rho0, eos.rho0 * kDx * kDx, wallType);
    }
    return ps;
}

Real hydrostatic(Real y, Real H) {
    return 1000.0 * 9.81 * (H - y);
}
Real uniform(Real, Real) {
    return 500.0;
}

struct Extrapolated {
    ParticleSet ps;
    CubicSplineKernel kernel{1.3 * kDx};
};

constexpr Real kNoFloor = -std::numeric_limits<Real>::infinity();

// The wall pressure of ps by the extrapolation (replace = true, with floor pMin) or by the combined
// boundary's raise (replace = false), after the equation of state.
Extrapolated extrapolate(ParticleSet ps, const TaitEos& eos, const Vec& g, const Vec& bodyAcceleration,
                         Real pMin = kNoFloor, bool replace = true,
                         Real suctionTop = std::numeric_limits<Real>::infinity()) {
    Extrapolated e{std::move(ps)};
    neighbors::CellGrid grid;
    grid.build(e.ps.r, e.kernel.radius(), {Vec(-1.0, -1.0), Vec(1.0, 1.0)});
    e.ps.reorder(grid.permutation(), false);
    applyEquationOfState(eos, e.ps);
    if (replace)
        extrapolateWallPressure(e.ps, grid, e.kernel, eos, g, bodyAcceleration, pMin, suctionTop);
    else
        raiseWallPressureToExtrapolated(e.ps, grid, e.kernel, eos, g, bodyAcceleration);
    return e;
}

} // namespace

// In still water the formula is exact for a linear pressure at constant density; the density varies
// here by p / c0^2 (0.2% at c0 = 20 m/s and H = 0.4 m), so the wall pressure must be the hydrostatic
// rho0 g (H - y_w) within 0.5% of rho0 g H, on every wall particle that has fluid neighbours.
TEST(WallPressure, ContinuesTheHydrostaticPressureIntoTheWall) {
    TaitEos eos;
    eos.c0 = 20.0;
    const Real H = 0.4;
    const Extrapolated e = extrapolate(fluidOverWall(eos, H, ParticleType::Wall, hydrostatic), eos,
                                       Vec(0.0, -9.81), Vec::Zero());
    int walls = 0;
    for (int w = 0; w < e.ps.size(); ++w) {
        if (e.ps.isFluid(w) || e.ps.r[w].y() < -2.0 * kDx) continue; // the third row sees no fluid
        ++walls;
        EXPECT_NEAR(e.ps.p[w], hydrostatic(e.ps.r[w].y(), H), 0.005 * 1000.0 * 9.81 * H)
            << e.ps.r[w].transpose();
        EXPECT_NEAR(e.ps.rho[w], eos.density(e.ps.p[w]), 1e-9);
        EXPECT_NEAR(e.ps.pOverRho2[w], e.ps.p[w] / (e.ps.rho[w] * e.ps.rho[w]), 1e-12);
        EXPECT_NEAR(e.ps.c[w], eos.soundSpeed(e.ps.rho[w]), 1e-12);
    }
    EXPECT_GT(walls, 30);
}

// Without gravity, a body accelerating away from the fluid (downward, a = (0, -A)) must see a lower
// pressure than the fluid: p_w = p_f - rho A (y_f - y_w) on average over the kernel, i.e. exactly
// p_f + (g - a) . sum rho r_wf W / sum W. A wall (not a body) ignores the acceleration.
TEST(WallPressure, BodyAccelerationEntersWithItsSign) {
    TaitEos eos;
    eos.c0 = 20.0;
    const Real A = 5.0;
    for (ParticleType type : {ParticleType::Body, ParticleType::Wall}) {
        const Extrapolated e =
            extrapolate(fluidOverWall(eos, 0.4, type, uniform), eos, Vec::Zero(), Vec(0.0, -A));
        const Real rhoF = eos.density(500.0);
        bool checked = false;
        for (int w = 0; w < e.ps.size(); ++w) {
            if (e.ps.isFluid(w) || std::abs(e.ps.r[w].x()) > 0.05 || e.ps.r[w].y() < -kDx) continue;
            // The first wall row at y = -dx/2: mean distance to its fluid neighbours, weighted by W.
            Real sumW = 0.0, sumDy = 0.0;
            for (int f = 0; f < e.ps.size(); ++f) {
                const Real r = (e.ps.r[w] - e.ps.r[f]).norm();
                if (!e.ps.isFluid(f) || r >= e.kernel.radius()) continue;
                sumW += e.kernel.value(r);
                sumDy += e.kernel.value(r) * (e.ps.r[f].y() - e.ps.r[w].y());
            }
            const Real expected = type == ParticleType::Body ? 500.0 - rhoF * A * sumDy / sumW : 500.0;
            EXPECT_NEAR(e.ps.p[w], expected, 1e-9 * 500.0);
            if (type == ParticleType::Body) {
                EXPECT_LT(e.ps.p[w], 480.0);
            }
            checked = true;
        }
        EXPECT_TRUE(checked);
    }
}

// A wall under fluid in suction mirrors it (p_w = p_f at zero gravity) whatever its previous density:
// it neither pushes the fluid off (the dynamic boundary's floor at rho0 does) nor pulls harder.
TEST(WallPressure, MirrorsSuction) {
    TaitEos eos;
    eos.c0 = 20.0;
    for (Real wallRho : {1000.0, 1010.0, 990.0}) {
        ParticleSet ps = fluidOverWall(eos, 0.2, ParticleType::Wall, [](Real, Real) { return -300.0; });
        for (int a = 0; a < ps.size(); ++a)
            if (!ps.isFluid(a)) ps.rho[a] = wallRho;
        const Extrapolated e = extrapolate(ps, eos, Vec::Zero(), Vec::Zero());
        int walls = 0;
        for (int w = 0; w < e.ps.size(); ++w) {
            if (e.ps.isFluid(w) || e.ps.r[w].y() < -2.0 * kDx) continue;
            ++walls;
            EXPECT_NEAR(e.ps.p[w], -300.0, 1e-9);
        }
        EXPECT_GT(walls, 30);
    }
}

// The water holds no tension below its cavitation pressure (--cavitation-pressure, eos.minPressure): fluid
// whose density asks for -300 Pa takes the floor of -100 Pa from the equation of state, P/rho^2 with it, and
// the wall that mirrors it the same; fluid above the floor (compressed, +500 Pa) keeps its Tait pressure.
TEST(WallPressure, NeitherFluidNorWallHoldsTensionBelowTheCavitationPressure) {
    TaitEos eos;
    eos.c0 = 20.0;
    eos.minPressure = -100.0;
    const ParticleSet inSuction =
        fluidOverWall(eos, 0.2, ParticleType::Wall, [](Real, Real) { return -300.0; });
    const Extrapolated e = extrapolate(inSuction, eos, Vec::Zero(), Vec::Zero());
    int fluid = 0, walls = 0;
    for (int a = 0; a < e.ps.size(); ++a) {
        if (e.ps.isFluid(a)) {
            ++fluid;
            EXPECT_LT(eos.pressure(e.ps.rho[a]), -299.0); // the density is that of -300 Pa
            EXPECT_EQ(e.ps.p[a], -100.0);
            EXPECT_EQ(e.ps.pOverRho2[a], -100.0 / (e.ps.rho[a] * e.ps.rho[a]));
        } else if (e.ps.r[a].y() > -2.0 * kDx) {
            ++walls;
            EXPECT_NEAR(e.ps.p[a], -100.0, 1e-9);
        }
    }
    EXPECT_GT(fluid, 100);
    EXPECT_GT(walls, 30);
    // With gravity reversed the hydrostatic term would take the walls below the fluid's floor (to about
    // -100 - rho0 g 2 dx = -490 Pa): the floor holds them at it.
    const Extrapolated reversed = extrapolate(inSuction, eos, Vec(0.0, 9.81), Vec::Zero());
    for (int a = 0; a < reversed.ps.size(); ++a)
        if (!reversed.ps.isFluid(a) && reversed.ps.r[a].y() > -2.0 * kDx) EXPECT_EQ(reversed.ps.p[a], -100.0);
    const Extrapolated compressed =
        extrapolate(fluidOverWall(eos, 0.2, ParticleType::Wall, uniform), eos, Vec::Zero(), Vec::Zero());
    for (int a = 0; a < compressed.ps.size(); ++a)
        if (compressed.ps.isFluid(a)) EXPECT_NEAR(compressed.ps.p[a], 500.0, 1e-6);
}

// Floored (pMin = 0, the default --boundary-floor on): the same wall under suction takes p = 0 and
// rho = rho0, while under compression (+300 Pa) it still mirrors the fluid exactly.
TEST(WallPressure, FlooredWallCarriesCompressionButNoSuction) {
    TaitEos eos;
    eos.c0 = 20.0;
    for (Real pFluid : {-300.0, 300.0}) {
        ParticleSet ps = fluidOverWall(eos, 0.2, ParticleType::Wall, uniform);
        for (int a = 0; a < ps.size(); ++a)
            if (ps.isFluid(a)) ps.rho[a] = eos.density(pFluid);
        const Extrapolated e = extrapolate(ps, eos, Vec::Zero(), Vec::Zero(), 0.0);
        int walls = 0;
        for (int w = 0; w < e.ps.size(); ++w) {
            if (e.ps.isFluid(w) || e.ps.r[w].y() < -2.0 * kDx) continue;
            ++walls;
            EXPECT_NEAR(e.ps.p[w], std::max(pFluid, 0.0), 1e-9);
            EXPECT_NEAR(e.ps.rho[w], eos.density(std::max(pFluid, 0.0)), 1e-12);
        }
        EXPECT_GT(walls, 30);
    }
}

// Walls hold suction only at or below suctionTop (--suction-top; the transom's still level): with the
// floor off and suctionTop between the first wall row (y = -dx/2) and the second (-3dx/2), fluid in
// suction (-300 Pa) leaves the first row at p = 0, rho = rho0 and the second mirroring it exactly; under
// compression (+300 Pa) both rows carry it, as without the bound.
TEST(WallPressure, WallsAboveTheSuctionTopCarryCompressionButNoSuction) {
    TaitEos eos;
    eos.c0 = 20.0;
    const Real top = -kDx;
    for (Real pFluid : {-300.0, 300.0}) {
        ParticleSet ps = fluidOverWall(eos, 0.2, ParticleType::Body, uniform);
        for (int a = 0; a < ps.size(); ++a)
            if (ps.isFluid(a)) ps.rho[a] = eos.density(pFluid);
        const Extrapolated e = extrapolate(ps, eos, Vec::Zero(), Vec::Zero(), kNoFloor, true, top);
        int above = 0, below = 0;
        for (int w = 0; w < e.ps.size(); ++w) {
            if (e.ps.isFluid(w) || e.ps.r[w].y() < -2.0 * kDx) continue;
            const bool isAbove = e.ps.r[w].y() > top;
            ++(isAbove ? above : below);
            const Real expected = isAbove ? std::max(pFluid, 0.0) : pFluid;
            EXPECT_NEAR(e.ps.p[w], expected, 1e-9) << e.ps.r[w].transpose();
            EXPECT_NEAR(e.ps.rho[w], eos.density(expected), 1e-12);
        }
        EXPECT_EQ(above, 30);
        EXPECT_EQ(below, 30);
    }
}

// The combined boundary under hydrostatic water: a wall particle at rho0 (its own pressure 0) is raised
// to the extrapolated hydrostatic pressure (the same 0.5% of rho0 g H as above), one whose own density
// gives more (rho0 + 2%, 8.5 kPa at c0 = 20 m/s against at most 4.2 kPa) keeps its own; under
// suction none is lowered. The densities, the continuity state, are untouched; c and P / rho^2 follow p.
TEST(WallPressure, CombinedRaisesTheWallToTheExtrapolatedPressureOnly) {
    TaitEos eos;
    eos.c0 = 20.0;
    const Real H = 0.4;
    for (Real wallRho : {1000.0, 1020.0}) {
        ParticleSet ps = fluidOverWall(eos, H, ParticleType::Body, hydrostatic);
        for (int a = 0; a < ps.size(); ++a)
            if (!ps.isFluid(a)) ps.rho[a] = wallRho;
        const Extrapolated e = extrapolate(ps, eos, Vec(0.0, -9.81), Vec::Zero(), kNoFloor, false);
        int walls = 0;
        for (int w = 0; w < e.ps.size(); ++w) {
            if (e.ps.isFluid(w) || e.ps.r[w].y() < -2.0 * kDx) continue;
            ++walls;
            const Real expected = wallRho == 1000.0 ? hydrostatic(e.ps.r[w].y(), H) : eos.pressure(wallRho);
            EXPECT_NEAR(e.ps.p[w], expected, 0.005 * 1000.0 * 9.81 * H) << e.ps.r[w].transpose();
            EXPECT_EQ(e.ps.rho[w], wallRho);
            const Real rhoOfP = eos.density(e.ps.p[w]);
            EXPECT_NEAR(e.ps.pOverRho2[w], e.ps.p[w] / (rhoOfP * rhoOfP), 1e-12);
            EXPECT_NEAR(e.ps.c[w], eos.soundSpeed(rhoOfP), 1e-12);
        }
        EXPECT_GT(walls, 30);
    }
    ParticleSet suction = fluidOverWall(eos, 0.2, ParticleType::Wall, [](Real, Real) { return -300.0; });
    const Extrapolated e = extrapolate(suction, eos, Vec::Zero(), Vec::Zero(), kNoFloor, false);
    for (int w = 0; w < e.ps.size(); ++w) {
        if (!e.ps.isFluid(w)) {
            EXPECT_EQ(e.ps.p[w], 0.0);
        }
    }
}

// A boundary particle out of reach of the fluid takes p = 0 and rho = rho0.
TEST(WallPressure, IsolatedWallParticleIsAtRest) {
    TaitEos eos;
    ParticleSet ps;
    ps.add(Vec(0.0, 0.0), Vec::Zero(), 1010.0, 0.4, ParticleType::Wall);
    ps.add(Vec(0.5, 0.0), Vec::Zero(), 1000.0, 0.4, ParticleType::Fluid);
    const Extrapolated e = extrapolate(ps, eos, Vec(0.0, -9.81), Vec::Zero());
    const int w = indexOfId(e.ps, 0);
    EXPECT_EQ(e.ps.p[w], 0.0);
    EXPECT_EQ(e.ps.rho[w], eos.rho0);
}
