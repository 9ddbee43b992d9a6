// The water's pressure under a flat bottom, less its hydrostatic part.
#include "cases/transom/bottom_pressure.hpp"

#include <cmath>

namespace sph::cases {

double bottomPressure(const std::vector<Vec>& fluid, const std::vector<Real>& pressure, Real x0, Real x1,
                      Real bottomY, Real depth, Real rho0g) {
    double sum = 0.0;
    int n = 0;
    for (size_t k = 0; k < fluid.size(); ++k) {
        const Vec& r = fluid[k];
        if (r.x() < x0 || r.x() > x1 || r.y() >= bottomY || r.y() < bottomY - depth) continue;
        sum += pressure[k] + rho0g * r.y();
        ++n;
    }
    return n > 0 ? sum / n : std::nan("");
}

} // namespace sph::cases
