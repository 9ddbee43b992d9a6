// Sliding walls holding water (solver/wall_slip.hpp): still water against sliding vertical walls stays in
// hydrostatic balance and at rest, and a uniform pressure around a sliding body's corners pushes no fluid.
// The settings are the transom's scheme's (cases/transom/transom.cpp), the one that makes walls slide.
#include "cases/geometry.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace sph;

namespace {

constexpr Real kG = 9.81;

// The transom's walls and fluid terms at T/dx = 4.5 for T = 1 m (c0 as at Fn_T = 0.7, 12.5 U).
SolverSettings transomLikeSettings(Real dx) {
    SolverSettings s;
    s.dx = dx;
    s.eos.c0 = 27.4;
    s.alpha = 0.008;
    s.boundaryViscosity = 0.0;
    s.boundary = BoundaryModel::PressureExtrapolation;
    s.boundaryDensityFloor = false; // walls hold suction
    s.wallRepulsion = kG;
    s.shifting = 0.064;
    s.shiftingMaxPressure = 1000.0 * kG;
    return s;
}

// Still water 2 m deep in a tank 4 m long (hydrostatic density), its floor and side walls three layers
// thick; with `sides` the side walls slide (tangent vertical), with `floor` the floor (horizontal, the
// corners under the side walls included).
Simulation stillTank(Real dx, bool sides, bool floor, Real& depth, Real& length) {
    SolverSettings s = transomLikeSettings(dx);
    depth = cases::snapToLattice(2.0, dx);
    length = cases::snapToLattice(4.0, dx);
    s.domain = {Vec(-1.0, -1.0), Vec(length + 1.0, 4.0)};
    const TaitEos eos = s.eos;
    auto rhoAt = [&](Real y) { return cases::hydrostaticDensity(eos, kG, depth, y); };
    ParticleSet ps;
    cases::addFluidBlock(ps, Vec(0, 0), Vec(length, depth), dx, rhoAt);
    cases::addTankWalls(ps, Vec(0, 0), Vec(length, 3.0), dx, rhoAt);
    ps.slip.resize(ps.size());
    for (int a = 0; a < ps.size(); ++a) {
        if (ps.isFluid(a)) continue;
        if (ps.r[a].y() < 0.0 && floor) ps.slip[a] = {1.0f, 0.0f};
        if (ps.r[a].y() > 0.0 && sides) ps.slip[a] = {0.0f, 1.0f};
    }
    return Simulation(ps, s);
}

// The mean vertical acceleration at t = 0 of the fluid in column `col` (0 next to the left wall) between
// 0.5 and 1.5 m.
Real columnAcceleration(const ParticleSet& ps, Real dx, int col) {
    Real sum = 0.0;
    int n = 0;
    for (int a = 0; a < ps.size(); ++a)
        if (ps.isFluid(a) && std::abs(ps.r[a].x() - (col + 0.5) * dx) < 0.1 * dx && ps.r[a].y() > 0.5 &&
            ps.r[a].y() < 1.5) {
            sum += ps.dvdt[a].y();
            ++n;
        }
    return sum / n;
}

} // namespace

// Hydrostatic balance at the first step: the water's weight is carried by the pressure gradient, which
// along a vertical wall runs along the wall. Next to a sliding wall the fluid must take the same vertical
// acceleration as in the middle of the tank (the lattice's residual, about 0.2% of g) within 1% of g
// (ours: a tenth of what is left of the weight's imbalance when the pressure's part along the wall is only
// halved, and a twentieth of the 24% of g that dropping it left, which sank the water along the wall).
TEST(WallSlipTank, WaterAgainstASlidingWallIsInHydrostaticBalance) {
    const Real dx = 1.0 / 4.5;
    Real depth = 0.0, length = 0.0;
    for (const bool sides : {false, true}) {
        Simulation sim = stillTank(dx, sides, true, depth, length);
        sim.evaluateRates(0.0);
        const Real middle = columnAcceleration(sim.particles(), dx, 8);
        EXPECT_LT(std::abs(middle), 0.01 * kG);
        for (int col = 0; col < 3; ++col)
            EXPECT_NEAR(columnAcceleration(sim.particles(), dx, col), middle, 0.01 * kG)
                << "column " << col << (sides ? ", sliding" : ", gripping") << " side walls";
    }
}

// Still water in the tank with every wall sliding stays at rest, as with gripping side walls: after 5 s
// the fastest particle is below 5% of sqrt(g H) (ours: both tanks settle to 2-4%, the sliding one with
// the pressure along the walls dropped stirred itself to 50%) and the interior pressure's RMS error within
// 3% of rho0 g H (VALIDATION.md section 1's 3%, proposed there, on the RMS: at 9 particles across the
// depth and c0 = 6 sqrt(g H) single particles' errors still swing by 2.5-5% at 5-15 s in either tank).
TEST(WallSlipTank, StillWaterAgainstSlidingWallsStaysAtRest) {
    const Real dx = 1.0 / 4.5;
    for (const bool sides : {false, true}) {
        Real depth = 0.0, length = 0.0;
        Simulation sim = stillTank(dx, sides, true, depth, length);
        while (sim.time() < 5.0) sim.step();
        const ParticleSet& ps = sim.particles();
        const Real rho0 = sim.settings().eos.rho0, margin = 2.0 * sim.kernel().h();
        Real vmax = 0.0, pError = 0.0, sum2 = 0.0;
        int samples = 0;
        for (int a = 0; a < ps.size(); ++a) {
            if (!ps.isFluid(a)) continue;
            vmax = std::max(vmax, ps.v[a].norm());
            const Vec& r = ps.r[a];
            if (r.y() < margin || r.x() < margin || r.x() > length - margin) continue;
            const Real error = std::abs(ps.p[a] - rho0 * kG * (depth - r.y())) / (rho0 * kG * depth);
            pError = std::max(pError, error);
            sum2 += error * error;
            ++samples;
        }
        const Real rms = std::sqrt(sum2 / samples);
        std::cout << (sides ? "sliding" : "gripping")
                  << " side walls, still water after 5 s: max |v|/sqrt(gH) " << vmax / std::sqrt(kG * depth)
                  << ", pressure error / (rho0 g H) RMS " << rms << ", max " << pError << "\n";
        EXPECT_LT(vmax / std::sqrt(kG * depth), 0.05);
        EXPECT_LT(rms, 0.03);
    }
}

// A square body (16 dx a side, its particles sliding along the nearer side's tangent) in fluid at a
// uniform pressure, without gravity: the exact force on every fluid particle is zero. The gripping body's
// lattice gives zero to round-off; the sliding one's continuous segments against the fluid's points leave
// a residual by the corners, which must stay below 5% of P / (rho dx), the push of one neighbour's pressure
// (ours; dropping the pressure along the walls pushed the fluid by the corners at 53% of it, along them).
TEST(WallSlipTank, UniformPressureAroundASlidingBodysCornersPushesNoFluid) {
    const Real dx = 0.1, rho = 1010.0;
    SolverSettings s = transomLikeSettings(dx);
    s.gravity = Vec::Zero();
    s.shifting = 0.0;
    s.pairPrecision = PairPrecision::Double;
    s.domain = {Vec(-3.0, -3.0), Vec(3.0, 3.0)};
    const int n = 30, half = 8; // the lattice's and the body's half widths in dx
    for (const bool slides : {false, true}) {
        ParticleSet ps;
        for (int i = -n; i < n; ++i)
            for (int j = -n; j < n; ++j) {
                const Vec r((i + 0.5) * dx, (j + 0.5) * dx);
                const bool body = std::abs(r.x()) < half * dx && std::abs(r.y()) < half * dx;
                ps.add(r, Vec::Zero(), rho, 1000.0 * dx * dx,
                       body ? ParticleType::Wall : ParticleType::Fluid);
            }
        ps.slip.resize(ps.size());
        for (int a = 0; a < ps.size() && slides; ++a) {
            if (ps.isFluid(a)) continue;
            const bool nearerSide = half * dx - std::abs(ps.r[a].x()) < half * dx - std::abs(ps.r[a].y());
            ps.slip[a] = nearerSide ? WallTangent{0.0f, 1.0f} : WallTangent{1.0f, 0.0f};
        }
        Simulation sim(ps, s);
        sim.evaluateRates(0.0);
        const ParticleSet& out = sim.particles();
        Real worst = 0.0;
        for (int a = 0; a < out.size(); ++a)
            if (out.isFluid(a) &&
                out.r[a].cwiseAbs().maxCoeff() < (n - 4) * dx) // away from the lattice's edge
                worst = std::max(worst, out.dvdt[a].norm());
        const Real scale = out.p[0] / (rho * dx);
        std::cout << (slides ? "sliding" : "gripping")
                  << " body at uniform pressure: max |dv/dt| / (P / (rho dx)) " << worst / scale << "\n";
        EXPECT_LT(worst, (slides ? 0.05 : 1e-12) * scale);
    }
}
