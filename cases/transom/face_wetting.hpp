// How high the water stands on a vertical face: the transom's wetted height.
#pragma once

#include "cases/transom/free_surface.hpp"
#include "solver/types.hpp"

#include <vector>

namespace sph::cases {

// The water standing on a face from its lower edge at y = edgeY: of the fluid particles in the strip
// x in [xLo, xHi), y >= edgeY, that have at least water.minBelow fluid neighbours below them within
// water.radius (water, not a droplet or thin spray: the free-surface rule's test, free_surface.hpp),
// sorted by height, the run that starts within dx = water.dx of the edge and goes on while consecutive
// heights differ by at most maxGap. The
// wetted height is the top (y + dx/2) of the run's last particle above the edge, 0 without such a
// particle within dx of the edge (a dry face). Water that does not reach down to the edge (a breaker's
// roof over the cavity behind a dry transom) is not counted.
struct FaceRule {
    Real xLo = 0.0, xHi = 0.0; // the strip [m]
    Real edgeY = 0.0;          // the face's lower edge [m]
    Real maxGap = 0.0;         // the largest gap within the water [m]
    SurfaceRule water;         // its radius, minBelow and dx tell water from spray
};

Real wettedFaceHeight(const std::vector<Vec>& fluid, const FaceRule& rule);

} // namespace sph::cases
