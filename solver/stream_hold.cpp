// The open channel's hold on the speed at which the water passes the body (solver/stream_hold.hpp).
#include "solver/stream_hold.hpp"

#include <cmath>

namespace sph {

ZoneWater zoneWater(const ParticleSet& ps, Real x0, Real x1, Real dx, Real depth, const Vec& along) {
    const Real length = x1 - x0;
    Real weight = 0.0, momentum = 0.0;
    for (int a = 0; a < ps.size(); ++a) {
        const Real x = ps.r[a].x();
        if (!ps.isFluid(a) || x < x0 || x >= x1) continue;
        const Real s = std::sin(M_PI * (x - x0) / length);
        weight += s * s;
        momentum += s * s * ps.v[a].dot(along);
    }
    // The weight's integral over the zone is length / 2.
    return {weight * dx * dx / (0.5 * length) - depth, weight > 0.0 ? momentum / weight : 0.0};
}

Real streamHoldRate(const StreamHold& hold, const ZoneWater& water) {
    if (hold.speed <= 0.0 || hold.timeConstant <= 0.0) return 0.0;
    return (hold.speed - water.speed) / hold.timeConstant;
}

} // namespace sph
