// The open channel's hold on the speed at which the water passes the body (solver/stream_hold.hpp).
#include "solver/stream_hold.hpp"

namespace sph {

ZoneWater ZoneSum::water(Real dx, Real depth) const {
    // The weight's integral over the zone is (x1 - x0) / 2.
    const Real length = x1 - x0;
    return {weight * dx * dx / (0.5 * length) - depth, weight > 0.0 ? momentum / weight : 0.0};
}

ZoneWater zoneWater(const ParticleSet& ps, Real x0, Real x1, Real dx, Real depth, const Vec& along) {
    ZoneSum sum(x0, x1, along);
    for (int a = 0; a < ps.size(); ++a)
        if (ps.isFluid(a)) sum.add(ps.r[a], ps.v[a]);
    return sum.water(dx, depth);
}

Real streamHoldRate(const StreamHold& hold, const ZoneWater& water) {
    if (hold.speed <= 0.0 || hold.timeConstant <= 0.0) return 0.0;
    return (hold.speed - water.speed) / hold.timeConstant;
}

} // namespace sph
