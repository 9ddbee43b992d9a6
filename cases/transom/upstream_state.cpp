// The water's level and speed ahead of the bow.
#include "cases/transom/upstream_state.hpp"

#include <cmath>

namespace sph::cases {

UpstreamState upstreamState(const std::vector<Vec>& fluid, const std::vector<Vec>& velocity, Real from,
                            Real to, Real spacing, const SurfaceRule& rule) {
    const Real nan = std::nan("");
    std::vector<Real> xs;
    for (Real x = from + 0.5 * spacing; x < to; x += spacing) xs.push_back(x);
    Real levelSum = 0.0, speedSum = 0.0;
    int bins = 0, particles = 0;
    for (Real eta : surfaceElevation(fluid, xs, rule))
        if (!std::isnan(eta)) levelSum += eta, ++bins;
    for (size_t k = 0; k < fluid.size(); ++k)
        if (fluid[k].x() >= from && fluid[k].x() < to) speedSum += velocity[k].x(), ++particles;
    UpstreamState s;
    s.level = bins > 0 ? levelSum / bins : nan;
    s.speed = particles > 0 ? speedSum / particles : nan;
    return s;
}

double effectiveFroude(double U, double T, double g, const UpstreamState& s) {
    return (U - s.speed) / std::sqrt(g * (T + s.level));
}

} // namespace sph::cases
