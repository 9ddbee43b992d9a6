// The gap between a flat bottom and the water below it, station by station.
#include "cases/transom/bottom_contact.hpp"

#include <algorithm>
#include <cmath>

namespace sph::cases {

BottomContact bottomContact(const std::vector<Vec>& fluid, const std::vector<Real>& xs, Real bottomY,
                            Real wetGap, const SurfaceRule& rule) {
    BottomContact c;
    if (xs.empty()) return c;
    std::vector<Vec> below;
    for (const Vec& p : fluid)
        if (p.y() < bottomY) below.push_back(p);
    const std::vector<Real> top = surfaceElevation(below, xs, rule);
    int wetted = 0;
    for (Real t : top) {
        const Real gap = std::isnan(t) ? bottomY - rule.yMin : std::max<Real>(0.0, bottomY - t);
        c.meanGap += gap;
        wetted += gap < wetGap;
    }
    c.meanGap /= static_cast<double>(xs.size());
    c.wettedFraction = static_cast<double>(wetted) / static_cast<double>(xs.size());
    return c;
}

} // namespace sph::cases
