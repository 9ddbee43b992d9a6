// The water's pressure under a body's flat bottom, less its hydrostatic part.
#pragma once

#include "solver/types.hpp"

#include <vector>

namespace sph::cases {

// The mean over the fluid particles at x0 <= x <= x1 within `depth` below a flat bottom at y = bottomY
// of p + rho0 g y: the pressure less that of still water whose level is y = 0 [Pa]; NaN when no particle
// is there. Under a steady flow it is the suction of the stream along the bottom (about -rho U^2 / 2
// times the speed-up); its fluctuation from sample to sample is the unsteadiness of the pressure on the
// hull, the weakly compressible fluid's sound waves included.
double bottomPressure(const std::vector<Vec>& fluid, const std::vector<Real>& pressure, Real x0, Real x1,
                      Real bottomY, Real depth, Real rho0g);

} // namespace sph::cases
