// How high the water stands on a vertical face: the transom's wetted height.
#pragma once

#include "solver/types.hpp"

#include <vector>

namespace sph::cases {

// The water standing on a face from its lower edge at y = edgeY: of the fluid particles in the strip
// x in [xLo, xHi), y >= edgeY, sorted by height, the run that starts within dx of the edge and goes on
// while consecutive heights differ by at most maxGap. The wetted height is the top (y + dx/2) of the
// run's last particle above the edge, 0 without a particle within dx of the edge (a dry face). Water
// that does not reach down to the edge (a sheet of spray or a breaker's roof over the cavity behind a
// dry transom) is not counted.
Real wettedFaceHeight(const std::vector<Vec>& fluid, Real xLo, Real xHi, Real edgeY, Real dx, Real maxGap);

} // namespace sph::cases
