// The water under a body's flat bottom: how far below the bottom its surface lies.
#pragma once

#include "cases/transom/free_surface.hpp"

#include <vector>

namespace sph::cases {

struct BottomContact {
    double meanGap = 0.0;        // mean over the stations of the gap under the bottom [m]
    double wettedFraction = 0.0; // share of the stations whose gap is below the wet gap [-]
};

// At each station x of `xs` (bins of rule.halfWidth each side) the top of the water below a flat
// bottom at y = bottomY, by the free-surface rule (free_surface.hpp: spray and droplets skipped);
// its gap is bottomY - top, at least 0 (a particle touching the bottom has its top there), and
// bottomY - rule.yMin where no water is found above rule.yMin. A station is wetted when its gap
// is below wetGap.
BottomContact bottomContact(const std::vector<Vec>& fluid, const std::vector<Real>& xs, Real bottomY,
                            Real wetGap, const SurfaceRule& rule);

} // namespace sph::cases
