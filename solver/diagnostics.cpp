// Kinetic energy, density deviation and speed over the fluid particles.
#include "solver/diagnostics.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

Diagnostics computeDiagnostics(const ParticleSet& ps, Real rho0) {
    Diagnostics d;
    d.particleCount = ps.size();
    for (int a = 0; a < ps.size(); ++a) {
        if (!ps.isFluid(a)) continue;
        ++d.fluidCount;
        const Real v2 = ps.v[a].squaredNorm();
        d.kineticEnergy += 0.5 * ps.m[a] * v2;
        d.maxSpeed = std::max(d.maxSpeed, std::sqrt(v2));
        d.maxDensityDeviation = std::max(d.maxDensityDeviation, std::abs(ps.rho[a] / rho0 - 1.0));
    }
    return d;
}

} // namespace sph
