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

// The fluid particles' area (dx^2 each) weighted by sin^2 across [x0, x1) (so that a particle's crossing
// changes it smoothly), as a level above `depth`, and their velocity along the unit vector `along`
// averaged with the same weights; in index order, so the same at any thread count.
ZoneWater zoneWater(const ParticleSet& ps, Real x0, Real x1, Real dx, Real depth, const Vec& along);

// The rate of change of the stream's speed for the water measured over the hold's zone [m/s^2].
Real streamHoldRate(const StreamHold& hold, const ZoneWater& water);

} // namespace sph
