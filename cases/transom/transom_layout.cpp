// The transom case's sizes and times (the tank, the window, the far wall's echo) and the body's outline.
#include "cases/transom/transom.hpp"

#include "cases/geometry.hpp"
#include "cases/transom/wake_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph::cases {
namespace {

double rampDistance(double U, double tRamp, double t) {
    if (t >= tRamp) return U * (t - 0.5 * tRamp);
    return 0.5 * U * (t - tRamp / M_PI * std::sin(M_PI * t / tRamp));
}

} // namespace

double TransomLayout::transomX(double t) const {
    return channel ? transomStart : transomStart + rampDistance(U, rampTime, std::max(t, 0.0));
}

double TransomLayout::bodySpeed(double t) const {
    return rampedVelocity(Vec(U, 0.0), rampTime, t).x();
}

double windowLengthsOf(const TransomParams& p) {
    if (p.windowLengths > 0.0) return p.windowLengths;
    return p.froude < kLongWindowFroude ? 3.0 : 4.0;
}

double soundSpeedFactorOf(const TransomParams& p) {
    constexpr double kC0FactorDepth = 0.4; // / lambda0: up to it c0Factor 10 keeps g d / c0^2 <= 0.8 pi %
    if (p.tank != Tank::Channel) return p.c0Factor;
    return p.c0Factor * std::sqrt(std::max(1.0, p.depthOverLambda0 / kC0FactorDepth));
}

TransomLayout transomLayout(const TransomParams& p) {
    TransomLayout L;
    L.T = p.draft;
    L.U = p.froude * std::sqrt(L.g * L.T);
    L.dx = L.T / p.resolution;
    L.lambda0 = 2.0 * M_PI * L.U * L.U / L.g;
    L.depth = snapToLattice(p.depthOverLambda0 * L.lambda0, L.dx);
    L.lambdaDepth = finiteDepthWavelength(L.lambda0, L.depth);
    L.rampTime = p.rampTime * L.T / L.U;
    L.windowStart = L.rampTime + p.developLengths * L.lambda0 / L.U;
    L.endTime = L.windowStart + windowLengthsOf(p) * L.lambda0 / L.U;
    L.channel = p.tank == Tank::Channel;
    if (L.channel) {
        L.bufferWidth = kWallLayers * L.dx; // the kernel's support, 2.6 dx
        L.dampingEnd = snapToLattice(p.dampingLengths * L.lambda0, L.dx);
        L.transomStart = snapToLattice(L.dampingEnd + (p.wakeLengths + 0.25) * L.lambda0, L.dx);
        L.tankLength = snapToLattice(L.transomStart + (p.bodyLength + p.channelAhead) * L.T, L.dx);
        L.echoTime = farWallEchoTime(L, p.bodyLength * L.T, TransomLayout::kEchoAhead * L.T); // none
        return L;
    }
    L.transomStart = snapToLattice(p.startGap * L.lambda0, L.dx);
    const double bowAtEnd = L.transomX(L.endTime) + p.bodyLength * L.T;
    if (p.aheadGap > 0.0) {
        L.tankLength = snapToLattice(bowAtEnd + p.aheadGap * L.lambda0, L.dx);
    } else {
        // Just long enough that the echo is back at kEchoAhead ahead of the bow at the run's end: the
        // wave leaving the bow's start runs c t_end to the wall and back, 2 wall - bowStart - point.
        const double bowStart = L.transomX(0.0) + p.bodyLength * L.T;
        const double point = bowAtEnd + TransomLayout::kEchoAhead * L.T;
        const double wall = 0.5 * (point + bowStart + std::sqrt(L.g * L.depth) * L.endTime);
        L.tankLength = std::ceil(wall / L.dx - 1e-9) * L.dx; // on the lattice, not short of it
    }
    L.echoTime = farWallEchoTime(L, p.bodyLength * L.T, TransomLayout::kEchoAhead * L.T);
    return L;
}

double farWallEchoTime(const TransomLayout& L, double bodyLength, double ahead) {
    if (L.channel) return std::numeric_limits<double>::infinity();
    const double c = std::sqrt(L.g * L.depth);
    const double bowStart = L.transomX(0.0) + bodyLength;
    const double wallTime = (L.tankLength - bowStart) / c;
    // The echo's distance ahead of the point falls monotonically (both move towards each other).
    auto gap = [&](double t) {
        return L.tankLength - c * (t - wallTime) - (L.transomX(t) + bodyLength + ahead);
    };
    double lo = wallTime, hi = 2.0 * wallTime + 1.0;
    if (gap(lo) <= 0.0) return lo;
    while (gap(hi) > 0.0) hi *= 2.0;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

bool insideTransomBody(const TransomParams& p, double T, double xRel, double y, double inset) {
    const double length = p.bodyLength * T;
    if (xRel < inset || xRel > length - inset || y > p.freeboard * T - inset) return false;
    const double bowStart = length - p.bowLength * T;
    const double bottom =
        xRel <= bowStart ? -T : -T + (1.0 + p.bowTop) * T * (xRel - bowStart) / (p.bowLength * T);
    // Inset measured vertically on the sloped part: close enough for a slope of 1:3.
    return y > bottom + inset;
}

Vec transomHullTangent(const TransomParams& p, double T, double xRel, double y) {
    const double length = p.bodyLength * T;
    const double bowStart = length - p.bowLength * T;
    const Vec knuckle(bowStart, -T), stemFoot(length, p.bowTop * T);
    const Vec edge(0.0, -T), transomTop(0.0, p.freeboard * T), stemTop(length, p.freeboard * T);
    struct Side {
        Vec from, to;
    };
    const Side sides[] = {
        {edge, knuckle}, {knuckle, stemFoot}, {edge, transomTop}, {stemFoot, stemTop}, {transomTop, stemTop}};
    const Vec r(xRel, y);
    double nearest = std::numeric_limits<double>::infinity();
    Vec tangent = Vec(1.0, 0.0);
    for (const Side& s : sides) {
        const Vec d = s.to - s.from;
        const double along = std::clamp((r - s.from).dot(d) / d.squaredNorm(), 0.0, 1.0);
        const double distance = (r - s.from - along * d).norm();
        if (distance < nearest - 1e-9 * T) {
            nearest = distance;
            tangent = d.normalized();
        }
    }
    return tangent;
}

bool deepInsideTransomBody(const TransomParams& p, const TransomLayout& L, const Vec& r, double t) {
    return insideTransomBody(p, L.T, r.x() - L.transomX(t), r.y(), 0.5 * L.dx);
}

double effectiveReynoldsNumber(double U, double T, double h, double alpha, double c0) {
    return 8.0 * U * T / (alpha * h * c0);
}

double transomFluidArea(const TransomParams& p) {
    TransomParams unit = p;
    unit.draft = 1.0;
    unit.resolution = 1e6; // no snapping
    const TransomLayout L = transomLayout(unit);
    const double submerged = (p.bodyLength - p.bowLength) + 0.5 * p.bowLength / (1.0 + p.bowTop);
    return L.tankLength * L.depth - submerged;
}

void shapeBow(TransomParams& p) {
    const BowShape s = bowShapeOf(p.bow);
    p.bodyLength = s.bodyLength;
    p.bowLength = s.bowLength;
    p.bowTop = s.bowTop;
}

void setTank(TransomParams& p, Tank tank) {
    p.tank = tank;
    const TankSizes& sizes = tank == Tank::Channel ? kChannelSizes : kTowedSizes;
    p.depthOverLambda0 = sizes.depthOverLambda0;
    p.developLengths = sizes.developLengths;
}

} // namespace sph::cases
