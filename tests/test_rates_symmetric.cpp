// Unit test of the symmetric rates pass (each pair once) against the gather pass (each particle over
// all its neighbours), on a disordered flow with walls, for every set of terms the scheme can choose.
#include "cases/registry.hpp"
#include "solver/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sph;

namespace {

// A dam break after 150 steps (the column collapsing: disordered, against the walls).
ParticleSet disorderedState(const cases::CaseSetup& setup) {
    Simulation sim(setup.particles, setup.settings, setup.motion);
    for (int k = 0; k < 150; ++k) sim.step();
    return sim.particles();
}

// The largest |x - y| over a field, relative to the field's largest |x|.
template <class F> double relativeDifference(int n, F&& pair) {
    double diff = 0.0, scale = 0.0;
    for (int a = 0; a < n; ++a) {
        const auto [x, y] = pair(a);
        diff = std::max(diff, std::abs(x - y));
        scale = std::max(scale, std::abs(x));
    }
    return scale > 0.0 ? diff / scale : diff;
}

// The symmetric pass at `precision` against the gather pass (double). In double only the order of the sums
// differs: round-off, about 1e-16 per term (tolerance 1e-12). In single precision each pair's quantities
// and terms round to float (2^-24 = 6e-8 per operation, some 30 operations per pair, about 20 neighbours,
// and the pressure terms' cancellation in the sum): tolerance 1e-5 of the field's largest value (2026-12-18:
// 2e-8 to 2e-6 measured); the action-reaction balance, a's lane sums rounded in float and b's reactions
// added in double, to 1e-6 of the forces' sum of magnitudes (1e-8 to 3e-8 measured).
void expectSymmetricEqualsGather(cases::RunOverrides o, PairPrecision precision, bool wallsSlide) {
    o.resolution = 14;
    cases::CaseSetup setup = cases::findCase("dam_break")->make(o);
    if (wallsSlide) { // the floor along x, the side walls along y (solver/wall_slip.hpp)
        ParticleSet& ps = setup.particles;
        ps.slip.resize(ps.size());
        for (int a = 0; a < ps.size(); ++a)
            if (ps.isWallOrBody(a))
                ps.slip[a] = ps.r[a].y() < 0.0 ? WallTangent{1.0f, 0.0f} : WallTangent{0.0f, 1.0f};
    }
    const ParticleSet state = disorderedState(setup);
    SolverSettings gatherSettings = setup.settings;
    gatherSettings.pairLoop = PairLoop::Gather;
    SolverSettings symmetricSettings = setup.settings;
    symmetricSettings.pairLoop = PairLoop::Symmetric;
    symmetricSettings.pairPrecision = precision;
    Simulation gather(state, gatherSettings, setup.motion);
    Simulation symmetric(state, symmetricSettings, setup.motion);
    gather.evaluateRates(0.1);
    symmetric.evaluateRates(0.1);
    const ParticleSet& g = gather.particles();
    const ParticleSet& s = symmetric.particles();
    ASSERT_EQ(g.id, s.id);
    const int n = g.size();
    const bool single = precision == PairPrecision::Single;
    const double tol = single ? 1e-5 : 1e-12;
    const double balanceTol = single ? 1e-6 : 1e-12;
    EXPECT_LT(relativeDifference(n, [&](int a) { return std::pair(g.drhodt[a], s.drhodt[a]); }), tol);
    // The fluid's accelerations (a wall's dvdt is the symmetric pass's reaction, zero in the gather pass).
    auto fluidOnly = [&](const Vec& v, int a) { return g.isFluid(a) ? v : Vec::Zero(); };
    EXPECT_LT(
        relativeDifference(n, [&](int a) { return std::pair(g.dvdt[a].x(), fluidOnly(s.dvdt[a], a).x()); }),
        tol);
    EXPECT_LT(
        relativeDifference(n, [&](int a) { return std::pair(g.dvdt[a].y(), fluidOnly(s.dvdt[a], a).y()); }),
        tol);
    // Action and reaction: the walls' reactions balance the pair forces on the fluid (round-off); the
    // tensile instability control gives that up between fluid particles in tension, by design.
    Vec total = Vec::Zero(), scale = Vec::Zero();
    for (int a = 0; a < n; ++a) {
        const Vec f = s.m[a] * (s.isFluid(a) ? Vec(s.dvdt[a] - gatherSettings.gravity) : s.dvdt[a]);
        total += f;
        scale += f.cwiseAbs();
    }
    if (!o.tensionControl.value_or(false)) {
        EXPECT_LT(total.norm(), balanceTol * scale.norm());
    } else {
        int controlled = 0; // the difference form is in use: fluid in tension away from the surface
        for (int a = 0; a < n; ++a) controlled += s.bulk[a] == 1.0 && s.p[a] < 0.0 ? 1 : 0;
        EXPECT_GT(controlled, 10);
    }
    EXPECT_LT(relativeDifference(n, [&](int a) { return std::pair(g.drdt[a].x(), s.drdt[a].x()); }), tol);
    EXPECT_LT(relativeDifference(n, [&](int a) { return std::pair(g.drdt[a].y(), s.drdt[a].y()); }), tol);
    EXPECT_LT(relativeDifference(n, [&](int a) { return std::pair(g.muMax[a], s.muMax[a]); }), tol);
    if (o.shifting && *o.shifting > 0.0) {
        EXPECT_LT(relativeDifference(n, [&](int a) { return std::pair(g.gradC[a].x(), s.gradC[a].x()); }),
                  tol);
        EXPECT_LT(relativeDifference(n, [&](int a) { return std::pair(g.divR[a], s.divR[a]); }), tol);
    }
    // The state is not trivial: the rates are far from zero.
    double maxAcc = 0.0;
    for (int a = 0; a < n; ++a) maxAcc = std::max(maxAcc, (g.dvdt[a] - gatherSettings.gravity).norm());
    EXPECT_GT(maxAcc, 1.0);
}

void expectSymmetricEqualsGather(const cases::RunOverrides& o, bool wallsSlide = false) {
    for (PairPrecision precision : {PairPrecision::Double, PairPrecision::Single}) {
        SCOPED_TRACE(toString(precision));
        expectSymmetricEqualsGather(o, precision, wallsSlide);
    }
}

} // namespace

TEST(SymmetricRates, EqualGatherWithTheDynamicBoundary) {
    expectSymmetricEqualsGather({});
}

TEST(SymmetricRates, EqualGatherWithSuctionWallsRepulsionAndScaledViscosity) {
    cases::RunOverrides o;
    o.boundary = BoundaryModel::PressureExtrapolation;
    o.boundaryFloor = false;
    o.wallRepulsion = 1.0;
    o.boundaryViscosity = 0.5;
    expectSymmetricEqualsGather(o);
}

TEST(SymmetricRates, EqualGatherWithFlooredWallsShiftingAndNoXsph) {
    cases::RunOverrides o;
    o.boundary = BoundaryModel::Combined;
    o.shifting = 0.08;
    o.eps = 0.0;
    expectSymmetricEqualsGather(o);
}

// Sliding walls: their pairs reach dx/2 beyond the support (a segment inside it), in the list's far pairs
// and the gather pass's reach alike.
TEST(SymmetricRates, EqualGatherWithSlidingWallsAndSuction) {
    cases::RunOverrides o;
    o.boundary = BoundaryModel::PressureExtrapolation;
    o.boundaryFloor = false;
    o.wallRepulsion = 1.0;
    expectSymmetricEqualsGather(o, true);
}

TEST(SymmetricRates, EqualGatherWithDensityDiffusionAndTensionControl) {
    cases::RunOverrides o;
    o.densityDiffusion = 0.1;
    o.tensionControl = true;
    expectSymmetricEqualsGather(o);
}

TEST(SymmetricRates, WallsCarryTheWeightOfTheWaterAtRest) {
    // The reactions summed over the walls (Simulation::forceOn) are the water's force on them: at rest,
    // its weight down and nothing sideways. Tolerance 3%, VALIDATION.md section 1's for the pressure.
    cases::RunOverrides o;
    o.resolution = 20;
    cases::CaseSetup setup = cases::findCase("hydrostatic_tank")->make(o);
    setup.settings.measureForceOn = ParticleType::Wall;
    Simulation sim(setup.particles, setup.settings, setup.motion);
    sim.evaluateRates(1e3); // after any gravity ramp
    double weight = 0.0;
    for (int a = 0; a < sim.particles().size(); ++a)
        if (sim.particles().isFluid(a)) weight += sim.particles().m[a] * -setup.settings.gravity.y();
    EXPECT_NEAR(sim.forceOn().y(), -weight, 0.03 * weight);
    EXPECT_NEAR(sim.forceOn().x(), 0.0, 1e-6 * weight);
    setup.settings.measureForceOn.reset();
    Simulation unmeasured(setup.particles, setup.settings, setup.motion);
    unmeasured.evaluateRates(1e3);
    EXPECT_EQ(unmeasured.forceOn(), Vec::Zero()) << "nothing summed unless asked";
}
