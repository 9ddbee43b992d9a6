// Global diagnostics of the particle set.
#pragma once

#include "solver/particles.hpp"

namespace sph {

struct Diagnostics {
    Real kineticEnergy = 0.0;       // sum over fluid of m |v|^2 / 2 [J per m of span]
    Real maxDensityDeviation = 0.0; // max over fluid of |rho / rho0 - 1| [-]
    Real maxSpeed = 0.0;            // max over fluid of |v| [m/s]
    int fluidCount = 0;
    int particleCount = 0;
};

// Serial sums, so the figures do not depend on the thread count.
Diagnostics computeDiagnostics(const ParticleSet& ps, Real rho0);

} // namespace sph
