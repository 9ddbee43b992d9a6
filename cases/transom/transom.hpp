// The transom stern: a rectangular body of draft T towed at U = Fn_T sqrt(g T) through still water
// (the paper's section 5, VALIDATION.md section 3).
#pragma once

#include "cases/case.hpp"
#include "solver/types.hpp"

#include <string>

namespace sph::cases {

// The body's lengths for a bow shape, / T: stem (the bottom rises at 1:3 over 3 T to the still
// waterline, then a vertical stem; the body 10 T long) or ramp (the same slope on to 1.5 T above the
// water, the flat bottom 7.5 T; the body 15 T long).
struct BowShape {
    double bodyLength, bowLength, bowTop;
};
constexpr BowShape bowShapeOf(Bow bow) {
    return bow == Bow::Stem ? BowShape{10.0, 3.0, 0.0} : BowShape{15.0, 7.5, 1.5};
}
constexpr BowShape kRampBow = bowShapeOf(Bow::Ramp); // the default bow's lengths

// Each tank's default water depth / lambda0 and travel after the ramp before the window / lambda0
// (TransomParams, setTank).
struct TankSizes {
    double depthOverLambda0, developLengths;
};
constexpr TankSizes kChannelSizes{0.625, 4.0};
constexpr TankSizes kTowedSizes{1.0 / 3.0, 6.0};

// Lengths in units of the draft T, times in units of T / U, unless stated.
struct TransomParams {
    double froude = 2.5;     // Fn_T = U / sqrt(g T) [-]
    double draft = 1.0;      // T [m]
    double resolution = 3.0; // particles across the draft, T / dx [-]
    Bow bow = Bow::Ramp;     // the bow's shape; makeTransomSetup sets the three lengths below from it
    double bodyLength = kRampBow.bodyLength; // body length L_b / T, transom to bow
    double bowLength = kRampBow.bowLength; // length of the sloped bow / T: the bottom rises from -T to bowTop
    double bowTop = kRampBow.bowTop; // where the sloped bow meets the vertical stem, above still water / T
    double freeboard = 4.0;          // body top above still water / T (run-up U^2/2g 3.1 T, Fn 2.5)
    // Water depth / lambda0 (the tank's default: setTank): the channel's 0.625 (U / sqrt(g d) = 0.50; the
    // body's drag holds the water ahead of it above the still level, about as 1 / d: at 0.4, the default
    // until 2026-12-24, Fn_T 2's 0.12-0.14 T made the body meet Fn_T 1.87, at VALIDATION.md's 0.5 Fn_T
    // 2.5's 0.135 T made it meet 2.35, at 0.625 0.095 T, 2.39; cases/transom/README.md, "The tank's
    // depth"), the towed tank's 1/3 (transcritical, U / sqrt(g d) = 0.69: its surge grows;
    // cases/transom/README.md, "The tank").
    double depthOverLambda0 = kChannelSizes.depthOverLambda0;
    double rampTime = 5.0;  // speed ramp (1 - cos) / 2 over this time [T / U]
    double startGap = 0.25; // initial transom distance from the back wall / lambda0
    // Travel after the ramp before the window / lambda0 (the tank's default: setTank): the channel's 4 (the
    // wake's water has passed the body: the stations reach 3 lambda0), the towed tank's 6 (wake 3 lambda0).
    double developLengths = kChannelSizes.developLengths;
    double windowLengths = 0.0;  // travel during the averaging window / lambda0; 0: windowLengthsOf
    double aheadGap = 0.5;       // towed: bow to far wall at the end / lambda0; 0: the echo-free tank
    double wakeLengths = 3.0;    // stations from xi = 0 to this / lambda0
    double stationSpacing = 0.5; // station spacing / T
    double sampleInterval = 0.5; // eta sampling interval [T / U]
    double outputInterval = 2.5; // frame interval [T / U]
    double c0Factor = 10.0; // c0 / U towed, and in a channel up to 0.4 lambda0 deep [-] (soundSpeedFactorOf)
    // alpha and the shifting coefficient are given at c0 = c0Factor U; the case scales both by c0Factor U /
    // c0, so that alpha's viscosity alpha h c0 / 8 (Re_eff) and the shift per unit of time stay.
    double alpha = 0.01;        // artificial viscosity [-] (Re_eff 185 at T/dx = 3; README.md here)
    double wallRepulsion = 1.0; // Monaghan's wall repulsion strength D / (g T) [-]
    double shifting = 0.08;     // particle shifting coefficient A [-], 0 = off (cases/transom/README.md)
    double shiftingMaxPressure = 1.0; // only fluid below this pressure is shifted / (rho0 g T) [-]
    double boundaryViscosity = 0.0;   // factor on alpha against walls and body [-]: 0 = free-slip walls
    Tank tank = Tank::Channel;        // at rest in an open channel, or towed through a closed tank
    // The open channel (downstream to upstream): outflow buffer, damping zone, the wake's stations and a
    // quarter lambda0, the body, the water ahead of the bow, inflow buffer.
    double dampingLengths = 1.0; // channel: the damping zone / lambda0
    double channelAhead = 36.0;  // channel: from the bow to the inflow / T (the probe's 10-30 T, 3 T clear)
    // Channel: after the ramp the stream's speed is set so that the water 10-30 T ahead of the bow passes
    // the body at U (solver/stream_hold.hpp): the afflux would otherwise slow it.
    bool holdStream = true;
    double holdTime = 10.0; // channel: the hold's time constant [T / U]
    // Channel: the belt is a free-slip floor, its particles exerting no friction along it
    // (solver/wall_slip.hpp); a floor that grips (the lattice's friction, as much force on the stream as
    // the hull's drag until 2026-12-25) held the water ahead of the bow 1.6 times the long-wave theory's
    // height (cases/transom/README.md, "The floor's friction"). --scheme paper: the floor grips.
    bool floorSlides = true;
    // The hull slides as well (its particles' tangents along the nearest side of its outline,
    // transomHullTangent) or grips (README.md here, "The sliding walls keep the pressure along them";
    // HISTORY.md, "The hull's friction"). --scheme paper: it grips.
    bool hullSlides = false;
};

// Sizes and times derived from the parameters, in SI units.
struct TransomLayout {
    double g = 9.81;         // [m/s^2]
    double T = 0;            // draft [m]
    double U = 0;            // towing speed [m/s]
    double dx = 0;           // particle spacing [m]
    double lambda0 = 0;      // 2 pi U^2 / g [m]
    double lambdaDepth = 0;  // finite-depth linear wavelength [m]
    double depth = 0;        // water depth [m]
    double tankLength = 0;   // x of the water's upstream end: the far wall (towed), the inflow (channel) [m]
    double transomStart = 0; // initial x of the transom face [m]
    bool channel = false;    // the open channel: the frame is the body's, the water flows in -x
    double bufferWidth = 0;  // channel: width of the inflow and outflow buffers, beyond 0 and tankLength [m]
    double dampingEnd = 0;   // channel: the damping zone's upstream end; it starts at x = 0 [m]
    double rampTime = 0;     // [s]
    double windowStart = 0;  // start of the averaging window [s]
    double endTime = 0;      // [s]
    // Towed: when the long wave the bow sends ahead at the start, reflected by the far wall, is back at
    // kEchoAhead ahead of the bow (the far end of the probe's water ahead of it) [s]; infinite in the
    // channel. From then on the level the body meets holds the echo too (cases/transom/README.md).
    double echoTime = 0;
    static constexpr double kEchoAhead = 30.0; // [T]

    // x of the transom face at time t [m]: the integral of the ramped speed (towed), fixed (channel).
    double transomX(double t) const;
    // The body's speed through the still water at time t, the ramp's [m/s].
    double bodySpeed(double t) const;
    // The speed of the simulation's frame in the tank's at time t: the body's (channel) or 0 (towed)
    // [m/s]; a particle's velocity in the tank's frame is its velocity plus this in x.
    double frameSpeed(double t) const { return channel ? bodySpeed(t) : 0.0; }
    // The body's particles: the towed tank's moving boundary (Body), the channel's wall (Wall; its
    // bottom, the belt, is the moving boundary there).
    ParticleType hullType() const { return channel ? ParticleType::Wall : ParticleType::Body; }
};

TransomLayout transomLayout(const TransomParams& p);

// The echo's time (TransomLayout::echoTime) in a towed tank of this length and depth [s]: a long wave
// at sqrt(g depth), leaving the bow at t = 0, reflected by the far wall at x = tankLength, meets the
// point `ahead` in front of the bow, which follows the layout's transomX(t) + bodyLength.
double farWallEchoTime(const TransomLayout& L, double bodyLength, double ahead);

// The averaging window's travel / lambda0: p.windowLengths if set, else 3 below Fn_T = 2.25 and 4 above.
// Below about 2.2-2.3 no steady dry-transom flow exists (VALIDATION.md section 3): the transom is wet
// in bursts of 1-3 s that a window of 1 lambda0 (4 s at Fn_T = 2) samples by chance (dry 28% in one
// run, 78% in one with D 2% larger; 95% over 3 lambda0; README.md here). Above, the breaking first
// crest, the drag and the level ahead swing in a slow cycle of about 5 lambda0 of travel (Fn_T 2.5, T/dx
// 3), which a window of 2 lambda0 sampled at one phase (lambda/lambda0 0.83-1.08; README.md here, "The
// developed wake").
double windowLengthsOf(const TransomParams& p);

// The draft Froude number from which the breaking crest's slow cycle asks for the longer window (and
// below which the paper's reference tank had 3 lambda0 of window, 2 from it).
constexpr double kLongWindowFroude = 2.25;

// c0 / U: c0Factor, raised in a channel deeper than 0.4 lambda0 as sqrt(depth / 0.4 lambda0), so that the
// deep water's hydrostatic compression g d / c0^2 stays 0.8 pi % (2.5%) at c0Factor 10 against
// VALIDATION.md's density bound of 3% (g d / c0^2 = 2 pi (d / lambda0) (U / c0)^2): 12.5 at the channel's
// default 0.625 lambda0. The towed tank keeps c0Factor at any depth (the low-Froude studies' deep towed
// tanks, tests/test_transom_suite.cpp, were measured at c0 = 10 U).
double soundSpeedFactorOf(const TransomParams& p);

// The body outline: x in [transom, transom + L_b], y from the bottom (-T, rising linearly to 0 over
// the bow) to the freeboard. True if (x, y) relative to the transom's x lies within it, shrunk by `inset`.
bool insideTransomBody(const TransomParams& p, double T, double xRel, double y, double inset);

// The unit tangent of the body's outline nearest (xRel, y) (relative to the transom's x, as
// insideTransomBody): the bottom's (1, 0), the sloped bow's, the transom's and the stem's (0, 1), the
// deck's (1, 0). At a corner (a point as near two sides) the side first in that order wins: at the
// transom's edge and the knuckle the bottom, along which the water comes (README.md here, "The hull's
// friction").
Vec transomHullTangent(const TransomParams& p, double T, double xRel, double y);

// The rule for "a fluid particle inside the body" (the probe's count and the health monitor's check):
// r lies deeper than dx/2 inside the outline of the body at time t.
bool deepInsideTransomBody(const TransomParams& p, const TransomLayout& L, const Vec& r, double t);

// Sets the body's lengths (bodyLength, bowLength, bowTop) for p.bow.
void shapeBow(TransomParams& p);

// Sets p's tank and that tank's default depth and travel before the window (TransomParams).
void setTank(TransomParams& p, Tank tank);

struct CaseSetup;
struct RunOverrides;

// The transom case for these parameters (the resolution and Froude number of p, unless the
// overrides set them), named `name`.
CaseSetup makeTransomSetup(TransomParams p, const RunOverrides& o, const std::string& name);

// The effective Reynolds number U T / nu of the artificial viscosity, nu = alpha h c0 / 8 in 2D
// (Monaghan 2005; VALIDATION.md section 4): 0.8 (T/h) / alpha when c0 = 10 U.
double effectiveReynoldsNumber(double U, double T, double h, double alpha, double c0);

// Fluid area [T^2] of the initial tank (for sizing runs, e.g. the paper's 480,000 particles).
double transomFluidArea(const TransomParams& p);

} // namespace sph::cases
