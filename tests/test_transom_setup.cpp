// Unit tests of the transom case's layout and settings: the tank, the walls' model and the shift, the
// paper's scheme, the window and the far wall's echo (the body's particles: test_transom_body.cpp).
#include "cases/case.hpp"
#include "cases/transom/transom.hpp"
#include "cases/transom/transom_probe.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace sph;
using namespace sph::cases;

TEST(Transom, ChannelLayoutHoldsTheWakeAheadOfTheDampingZone) {
    for (double froude : {1.5, 2.0, 2.5, 3.0}) {
        TransomParams p;
        p.froude = froude;
        p.tank = Tank::Channel;
        const TransomLayout L = transomLayout(p);
        EXPECT_TRUE(L.channel);
        EXPECT_EQ(L.transomX(0.0), L.transomX(L.endTime)); // the body at rest
        EXPECT_EQ(L.frameSpeed(L.endTime), L.U);
        // The wake's stations (3 lambda0 behind the transom) end before the damping zone.
        EXPECT_GE(L.transomX(0.0) - p.wakeLengths * L.lambda0, L.dampingEnd);
        EXPECT_GE(L.dampingEnd, L.lambda0 - L.dx);
        // The probe's water ahead of the bow, 10-30 T, ends at least 3 T before the inflow.
        EXPECT_LE(L.transomX(0.0) + (p.bodyLength + TransomProbe::kUpstreamTo) * L.T,
                  L.tankLength - TransomProbe::kUpstreamWallGap * L.T);
        EXPECT_GE(L.bufferWidth, 2.0 * 1.3 * L.dx); // the kernel's support
        // Shorter than the towed tank of the same Froude number.
        TransomParams towed = p;
        setTank(towed, Tank::Towed);
        EXPECT_LT(L.tankLength, 0.75 * transomLayout(towed).tankLength) << froude;
    }
}

// The default tank is the open channel 0.625 lambda0 deep (deeper than VALIDATION.md's lambda0 / 2, where
// Fn_T 2.5's afflux made the body meet 2.35) with 4 lambda0 of travel before the window and the stream
// held at U over the probe's water ahead of the bow; --tank
// towed gives the towed tank's own depth (lambda0 / 3) and travel (6 lambda0), and --depth and --develop
// still refine either. A channel deeper than 0.4 lambda0 takes c0 up by sqrt(depth / 0.4 lambda0), so
// that its hydrostatic compression g d / c0^2 stays 0.8 pi % (under VALIDATION.md's density bound of 3%);
// the towed tank keeps c0 = 10 U.
TEST(Transom, DefaultTankIsTheHeldChannelAndTowedKeepsItsOwnSizes) {
    const CaseSetup channel = makeTransomSetup(TransomParams{}, RunOverrides{}, "transom_fn2.5");
    const TransomLayout L = transomLayout(TransomParams{});
    ASSERT_TRUE(channel.channel.has_value());
    EXPECT_TRUE(L.channel);
    EXPECT_NEAR(L.depth, 0.625 * L.lambda0, L.dx);
    EXPECT_NEAR(L.windowStart, L.rampTime + 4.0 * L.lambda0 / L.U, 1e-9 * L.windowStart);
    const double c0 = channel.settings.eos.c0;
    EXPECT_NEAR(c0, 12.5 * L.U, 1e-9 * c0);
    // The compression at the channel's depth (snapped to the lattice: within dx / depth, 1.7%) is 0.4
    // lambda0's at c0 = 10 U, 0.8 pi %.
    EXPECT_NEAR(L.g * L.depth / (c0 * c0), 0.008 * M_PI, 0.02 * 0.008 * M_PI);
    TransomParams shallow;
    shallow.depthOverLambda0 = 0.3;
    EXPECT_EQ(soundSpeedFactorOf(shallow), 10.0) << "shallower than 0.4 lambda0: c0 stays 10 U";
    TransomParams deepTowed;
    setTank(deepTowed, Tank::Towed);
    deepTowed.depthOverLambda0 = 1.6;
    EXPECT_EQ(soundSpeedFactorOf(deepTowed), 10.0) << "the towed tank keeps c0 = 10 U at any depth";
    EXPECT_EQ(channel.channel->hold.speed, L.U);
    EXPECT_EQ(channel.channel->hold.start, L.rampTime);
    const double bow = L.transomStart + TransomParams{}.bodyLength * L.T;
    EXPECT_NEAR(channel.channel->hold.from, bow + TransomProbe::kUpstreamFrom * L.T, 1e-9);
    EXPECT_NEAR(channel.channel->hold.to, bow + TransomProbe::kUpstreamTo * L.T, 1e-9);
    RunOverrides towed;
    towed.tank = Tank::Towed;
    const CaseSetup tank = makeTransomSetup(TransomParams{}, towed, "transom_fn2.5");
    EXPECT_FALSE(tank.channel.has_value());
    TransomParams q;
    setTank(q, Tank::Towed);
    const TransomLayout T = transomLayout(q);
    EXPECT_NEAR(T.depth, T.lambda0 / 3.0, T.dx);
    EXPECT_EQ(tank.settings.eos.c0, 10.0 * T.U);
    EXPECT_NEAR(T.windowStart, T.rampTime + 6.0 * T.lambda0 / T.U, 1e-9 * T.windowStart);
    EXPECT_EQ(tank.endTime, T.endTime);
    RunOverrides off;
    off.holdStream = false;
    EXPECT_EQ(makeTransomSetup(TransomParams{}, off, "transom_fn2.5").channel->hold.speed, 0.0);
}

TEST(Transom, LayoutLeavesRoomForTheWakeAndTheBody) {
    TransomParams p;
    setTank(p, Tank::Towed);
    p.froude = 2.5;
    const TransomLayout L = transomLayout(p);
    EXPECT_NEAR(L.lambda0 / L.T, 2 * M_PI * 2.5 * 2.5, 1e-9); // 39.27
    // At the window start the body has travelled 6 lambda0 after the ramp: wake of 3 lambda0.
    EXPECT_GE(L.transomX(L.windowStart) - L.transomStart, 6.0 * L.lambda0);
    // The bow stops half a wavelength before the far wall.
    EXPECT_LE(L.transomX(L.endTime) + p.bodyLength * L.T, L.tankLength - 0.5 * L.lambda0 + L.dx);
    EXPECT_GE(L.depth, L.lambda0 / 3.0 - L.dx);
    // The body: the transom face and the sloped bow.
    EXPECT_TRUE(insideTransomBody(p, L.T, 0.1, -0.9, 0.0));
    EXPECT_FALSE(insideTransomBody(p, L.T, -0.1, -0.5, 0.0));
    EXPECT_FALSE(insideTransomBody(p, L.T, 9.5, -0.5, 0.0)); // under the bow slope
    EXPECT_TRUE(insideTransomBody(p, L.T, 9.5, -0.1, 0.0));
}

// The transom's walls hold suction (extrapolated pressure, no floor) with Monaghan's repulsion of
// strength g T, free slip (no artificial viscosity against them), with particle shifting (A = 0.08) of
// the fluid below rho0 g T and alpha 0.01 at c0 = 10 U (both in proportion to 10 U / c0 at another
// depth's c0: the same viscosity alpha h c0 / 8 and shift per unit of time), at every resolution, the
// paper's (the dx of its 480,000 particles) included; the options override them.
TEST(Transom, WallsAndShiftingAtEveryResolution) {
    TransomParams p;
    p.froude = 2.5;
    p.draft = 2.0;
    RunOverrides paper;
    paper.paperResolution = true;
    TransomParams towed = p;
    setTank(towed, Tank::Towed);
    const CaseSetup setup = makeTransomSetup(towed, paper, "transom_fn2.5");
    // The paper's dx is that of its 480,000 particles in the towed tank of its size (lambda0 / 3 deep, 6
    // lambda0 of travel and a window of 2 lambda0 at Fn_T 2.5, half a lambda0 ahead of the bow at the
    // end), in any other tank, travel or window too (here the default channel, one 2 lambda0 / 3 deep, a
    // shorter towed travel and the default window of 4 lambda0): T/dx 10.1, as in session 31.
    TransomParams paperTank = towed;
    paperTank.windowLengths = 2.0;
    EXPECT_NEAR(makeTransomSetup(paperTank, paper, "transom_fn2.5").particles.size(), 480000, 0.05 * 480000);
    EXPECT_NEAR(p.draft / setup.settings.dx, 10.1, 0.05);
    TransomParams deep = p;
    deep.depthOverLambda0 = 2.0 / 3.0;
    TransomParams shorter = towed;
    shorter.developLengths = 3.0;
    EXPECT_DOUBLE_EQ(makeTransomSetup(p, paper, "transom_fn2.5").settings.dx, setup.settings.dx);
    EXPECT_DOUBLE_EQ(makeTransomSetup(deep, paper, "transom_fn2.5").settings.dx, setup.settings.dx);
    EXPECT_DOUBLE_EQ(makeTransomSetup(shorter, paper, "transom_fn2.5").settings.dx, setup.settings.dx);
    p.resolution = 2.0;
    const CaseSetup coarse = makeTransomSetup(p, RunOverrides{}, "transom_fn2.5");
    for (const CaseSetup* s : {&setup, &coarse}) {
        EXPECT_EQ(s->settings.boundary, BoundaryModel::PressureExtrapolation);
        EXPECT_FALSE(s->settings.boundaryDensityFloor);
        EXPECT_EQ(s->settings.wallSuctionTop, 0.0);              // suction only below the still level
        EXPECT_DOUBLE_EQ(s->settings.wallRepulsion, 9.81 * 2.0); // g T, T = 2 m
        // 10 U / c0: 1 towed, 0.8 in the channel 0.625 lambda0 deep
        const double atC0 = 10.0 * s->referenceSpeed / s->settings.eos.c0;
        EXPECT_DOUBLE_EQ(s->settings.shifting, 0.08 * atC0);
        EXPECT_DOUBLE_EQ(s->settings.shiftingMaxPressure, 1000.0 * 9.81 * 2.0); // rho0 g T
        EXPECT_EQ(s->settings.boundaryViscosity, 0.0);
        EXPECT_DOUBLE_EQ(s->settings.alpha, 0.01 * atC0);
    }
    EXPECT_EQ(setup.settings.alpha, 0.01) << "the towed tank, lambda0 / 3 deep, keeps c0 = 10 U";
    EXPECT_EQ(setup.settings.shifting, 0.08);
    RunOverrides dynamic;
    dynamic.boundary = BoundaryModel::Dynamic;
    dynamic.boundaryFloor = true;
    dynamic.wallRepulsion = 0.0;
    dynamic.shifting = 0.0;
    dynamic.shiftingMaxPressure = -1.0;
    dynamic.boundaryViscosity = 1.0;
    const CaseSetup chosen = makeTransomSetup(p, dynamic, "transom_fn2.5");
    EXPECT_EQ(chosen.settings.boundary, BoundaryModel::Dynamic);
    EXPECT_TRUE(chosen.settings.boundaryDensityFloor);
    EXPECT_EQ(chosen.settings.wallRepulsion, 0.0);
    EXPECT_EQ(chosen.settings.shifting, 0.0);
    EXPECT_EQ(chosen.settings.shiftingMaxPressure, -1.0);
    EXPECT_EQ(chosen.settings.boundaryViscosity, 1.0);
    RunOverrides higher;
    higher.suctionTop = 1.5;
    EXPECT_EQ(makeTransomSetup(p, higher, "transom_fn2.5").settings.wallSuctionTop, 1.5);
    // A bound on a suction the walls do not hold is a mistake, not a no-op.
    dynamic.suctionTop = 1.5;
    EXPECT_THROW(makeTransomSetup(p, dynamic, "transom_fn2.5"), std::invalid_argument);
}

// The case's shifting coefficient is delta+-SPH's A = 4 CFL Ma (Sun et al. 2017), 0.08 at the case's CFL
// 0.2 and c0 = 10 U: a shift per step, so with a stiffer fluid or a larger step it follows CFL / c0 and
// the shift per unit of time stays the same; an explicit --shifting is taken as given.
TEST(Transom, ShiftingFollowsTheSoundSpeedAndTheCourantNumber) {
    TransomParams p;
    p.froude = 2.5;
    p.resolution = 2.0;
    RunOverrides o;
    o.c0Factor = 40.0;
    EXPECT_DOUBLE_EQ(makeTransomSetup(p, o, "transom_fn2.5").settings.shifting, 0.02);
    o.cfl = 0.3;
    EXPECT_DOUBLE_EQ(makeTransomSetup(p, o, "transom_fn2.5").settings.shifting, 4.0 * 0.3 * (1.0 / 40.0));
    o.shifting = 0.05;
    EXPECT_EQ(makeTransomSetup(p, o, "transom_fn2.5").settings.shifting, 0.05);
    RunOverrides c0;
    const double u = 2.5 * std::sqrt(9.81 * 1.0);
    c0.c0 = 20.0 * u;
    EXPECT_NEAR(makeTransomSetup(p, c0, "transom_fn2.5").settings.shifting, 0.04, 1e-12);
}

// --scheme paper sets the paper's model (the predictor-corrector, dynamic boundary particles floored at
// rho0, no-slip walls, no repulsion, no shifting) over the case's choices; single options given with it
// refine it.
TEST(Transom, PaperSchemeAndItsRefinements) {
    TransomParams p;
    p.froude = 2.5;
    p.resolution = 2.0;
    RunOverrides o;
    o.scheme = Scheme::Paper;
    const CaseSetup paper = makeTransomSetup(p, o, "transom_fn2.5");
    EXPECT_EQ(paper.scheme, Scheme::Paper);
    EXPECT_EQ(paper.settings.integrator, Integrator::PredictorCorrector);
    EXPECT_EQ(paper.settings.boundary, BoundaryModel::Dynamic);
    EXPECT_TRUE(paper.settings.boundaryDensityFloor);
    EXPECT_EQ(paper.settings.boundaryViscosity, 1.0);
    EXPECT_EQ(paper.settings.wallRepulsion, 0.0);
    EXPECT_EQ(paper.settings.shifting, 0.0);
    EXPECT_EQ(paper.settings.shiftingMaxPressure, std::numeric_limits<double>::infinity());
    EXPECT_EQ(paper.settings.wallSuctionTop, std::numeric_limits<double>::infinity());
    EXPECT_EQ(paper.settings.alpha, 0.02);
    EXPECT_EQ(makeTransomSetup(p, RunOverrides{}, "transom_fn2.5").scheme, Scheme::Case);
    EXPECT_EQ(makeTransomSetup(p, RunOverrides{}, "transom_fn2.5").settings.integrator, Integrator::Verlet);
    o.shifting = 0.08;
    o.integrator = Integrator::Verlet;
    o.boundary = BoundaryModel::PressureExtrapolation;
    const CaseSetup refined = makeTransomSetup(p, o, "transom_fn2.5");
    EXPECT_DOUBLE_EQ(refined.settings.shifting, 0.08);
    EXPECT_EQ(refined.settings.boundary, BoundaryModel::PressureExtrapolation);
    EXPECT_TRUE(refined.settings.boundaryDensityFloor);
    EXPECT_EQ(refined.settings.integrator, Integrator::Verlet);
}

// The averaging window: 3 lambda0 of travel below Fn_T = 2.25 (an intermittently wet transom), 4 from
// 2.25 on (the breaking crest's slow cycle of about 5 lambda0), unless set; the layout's window lasts
// that travel at U, and --window overrides it.
TEST(Transom, WindowIsThreeBelowFroude225AndFourFromIt) {
    TransomParams p;
    for (const auto& [froude, window] : {std::pair{2.0, 3.0}, std::pair{2.5, 4.0}, std::pair{3.0, 4.0}}) {
        p.froude = froude;
        EXPECT_DOUBLE_EQ(windowLengthsOf(p), window) << "Fn_T " << froude;
        const TransomLayout L = transomLayout(p);
        EXPECT_NEAR((L.endTime - L.windowStart) * L.U / L.lambda0, window, 1e-12);
    }
    p.windowLengths = 1.5;
    EXPECT_DOUBLE_EQ(windowLengthsOf(p), 1.5);
    RunOverrides o;
    o.window = 0.5;
    const CaseSetup setup = makeTransomSetup(TransomParams{}, o, "transom_fn2.5");
    const TransomLayout L = transomLayout([] {
        TransomParams q;
        q.windowLengths = 0.5;
        return q;
    }());
    EXPECT_NEAR(setup.endTime, L.endTime, 1e-9);
}

// The far wall's echo of the surge (TransomLayout::echoTime): with no ramp the bow moves at U from the
// start, the long wave at c = sqrt(g d) reaches the wall Lw ahead of it and comes back, and meets the
// point `a` ahead of the bow at t = (2 Lw - a) / (c + U) (Lamb 1932, art. 169: long waves travel at
// sqrt(g d) and a wall reflects them). More room ahead delays it by 2 / (c + U) per metre of room.
TEST(Transom, FarWallEchoOfTheSurge) {
    TransomParams p;
    p.tank = Tank::Towed;
    p.rampTime = 0.0;
    const TransomLayout L = transomLayout(p);
    const double c = std::sqrt(L.g * L.depth), a = TransomLayout::kEchoAhead * L.T;
    const double wallAhead = L.tankLength - (L.transomStart + p.bodyLength * L.T);
    EXPECT_NEAR(L.echoTime, (2.0 * wallAhead - a) / (c + L.U), 1e-9 * L.echoTime);
    p.aheadGap += 1.0;
    const TransomLayout roomier = transomLayout(p);
    EXPECT_NEAR(roomier.echoTime - L.echoTime, 2.0 * (roomier.tankLength - L.tankLength) / (c + L.U), 1e-6);
    // A ramp delays the bow, so the echo comes back later.
    p.rampTime = 5.0;
    EXPECT_GT(transomLayout(p).echoTime, roomier.echoTime);
    // --ahead-gap 0: the tank just long enough that the echo is back at the run's end, within one dx
    // of tank (2 dx / (c + U) of time), with a ramp, at either Froude number and depth.
    for (double froude : {2.0, 2.5})
        for (double depth : {1.0 / 3.0, 2.0 / 3.0}) {
            TransomParams q;
            q.tank = Tank::Towed;
            q.froude = froude;
            q.depthOverLambda0 = depth;
            q.aheadGap = 0.0;
            const TransomLayout E = transomLayout(q);
            const double slack = 2.0 * E.dx / (std::sqrt(E.g * E.depth) + E.U);
            EXPECT_GE(E.echoTime, E.endTime) << froude << " " << depth;
            EXPECT_LT(E.echoTime, E.endTime + slack) << froude << " " << depth;
        }
    p.tank = Tank::Channel;
    EXPECT_TRUE(std::isinf(transomLayout(p).echoTime));
}
