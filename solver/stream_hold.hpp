// Holds the speed at which an open channel's water passes a body at rest in it. A body with drag raises
// the water ahead of it and slows it (the afflux of hydraulics: the inflow lets the long wave out, so the
// water that enters is slower than the stream), so a stream at the prescribed speed passes the body
// slower than asked (cases/transom/README.md, "The stream held"). From `start` on, the stream's speed
// along its direction changes at the rate
//     d U_stream / dt = (speed - u) / timeConstant,
// u the water's mean speed along the stream over [from, to) (the water the body meets), until the water
// there passes it at `speed`. An integral control: its fixed point is the target whatever the afflux, and
// it acts on the whole stream at once (the frame's force), so the water in the zone answers within the
// step; the afflux's own answer, through the drag and a long wave, is slower and weaker.
#pragma once

#include "solver/particles.hpp"

#include <cmath>

namespace sph {

struct StreamHold {
    Real speed = 0.0;        // the water's speed along the stream over the zone to hold; 0: none [m/s]
    Real from = 0.0;         // the zone of the water the body meets: x in [from, to) [m]
    Real to = 0.0;           // [m]
    Real timeConstant = 0.0; // [s]
    Real start = 0.0;        // the hold acts from this time on (the end of the stream's ramp) [s]
};

// The water over a zone: its mean level above the undisturbed depth and its mean speed along a direction.
struct ZoneWater {
    Real level = 0.0; // [m]
    Real speed = 0.0; // [m/s]; 0 if the zone holds no fluid
};

// The sums behind a ZoneWater, taken one fluid particle at a time, so that several zones can be measured
// in one pass over the particles: the weight sin^2 across [x0, x1) (a particle's crossing changes it
// smoothly) and the weighted velocity along the unit vector `along`.
struct ZoneSum {
    Real x0 = 0.0;
    Real x1 = 0.0;
    Vec along = Vec::Zero();
    Real weight = 0.0;
    Real momentum = 0.0;

    ZoneSum(Real from, Real to, const Vec& direction) : x0(from), x1(to), along(direction) {}
    // Adds a fluid particle at r with velocity v (nothing outside the zone).
    void add(const Vec& r, const Vec& v) {
        const Real x = r.x();
        if (x < x0 || x >= x1) return;
        const Real s = std::sin(M_PI * (x - x0) / (x1 - x0));
        weight += s * s;
        momentum += s * s * v.dot(along);
    }
    // The particles' area (dx^2 each) as a level above `depth`, and their weighted mean speed.
    ZoneWater water(Real dx, Real depth) const;
};

// The fluid particles' ZoneSum over [x0, x1) as a ZoneWater; in index order, so the same at any thread
// count.
ZoneWater zoneWater(const ParticleSet& ps, Real x0, Real x1, Real dx, Real depth, const Vec& along);

// The rate of change of the stream's speed for the water measured over the hold's zone [m/s^2].
Real streamHoldRate(const StreamHold& hold, const ZoneWater& water);

} // namespace sph
