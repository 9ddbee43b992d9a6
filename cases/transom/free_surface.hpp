// The free-surface elevation of column bins, robust to spray and droplets.
#pragma once

#include "solver/types.hpp"

#include <vector>

namespace sph::cases {

// The rule: the elevation of a bin [x - halfWidth, x + halfWidth) is the top (y + dx/2) of its highest
// fluid particle that has at least minBelow fluid neighbours below it (y_b < y_a) within `radius`;
// a droplet or a thin sheet of spray has fewer, so it is skipped. Particles below yMin are ignored;
// a bin with no qualifying particle has elevation NaN.
struct SurfaceRule {
    Real halfWidth = 0.0; // half width of a column bin [m]
    Real radius = 0.0;    // neighbour radius [m], the kernel support 2h
    int minBelow = 4;     // fluid neighbours below a surface particle [-]
    Real dx = 0.0;        // particle spacing [m]
    Real yMin = -1e300;   // lowest elevation considered [m]
};

// Elevation [m] at each bin centre in xs, from the fluid positions.
std::vector<Real> surfaceElevation(const std::vector<Vec>& fluid, const std::vector<Real>& xs,
                                   const SurfaceRule& rule);

} // namespace sph::cases
