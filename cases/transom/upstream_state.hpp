// The water ahead of the bow: its level and speed. A body with drag, towed through a closed 2D tank of
// finite depth, pushes a surge ahead of it (the long-wave speed sqrt(g d) is above U at the tank's
// depth): the water there stands above the still level and moves with the body, and the transom runs
// at a lower draft Froude number than the towing speed says (cases/transom/README.md).
#pragma once

#include "cases/transom/free_surface.hpp"

#include <vector>

namespace sph::cases {

struct UpstreamState {
    Real level = 0.0; // mean free-surface elevation over the region [m]; NaN if the region holds no water
    Real speed = 0.0; // mean horizontal velocity of the fluid in the region, tank frame [m/s]; NaN likewise
};

// Over x in [from, to): the free surface of bins `spacing` apart by `rule` (their mean), and the mean
// x-velocity of every fluid particle in the region at any depth. `velocity[k]` belongs to `fluid[k]`.
UpstreamState upstreamState(const std::vector<Vec>& fluid, const std::vector<Vec>& velocity, Real from,
                            Real to, Real spacing, const SurfaceRule& rule);

// The draft Froude number the body meets: (U - u) / sqrt(g (T + level)), the water's speed relative to
// the body over the depth of its bottom below the water's level ahead.
double effectiveFroude(double U, double T, double g, const UpstreamState& s);

} // namespace sph::cases
