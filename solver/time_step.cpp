// Monaghan & Kos time step: an OpenMP min-reduction over the fluid particles.
#include "solver/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

Real computeTimeStep(const ParticleSet& ps, Real h, Real c0, Real cfl) {
    const int n = ps.size();
    Real dtForce = std::numeric_limits<Real>::infinity();
    Real dtSound = h / c0;
#pragma omp parallel for schedule(static) reduction(min : dtForce, dtSound)
    for (int a = 0; a < n; ++a) {
        if (!ps.isFluid(a)) continue;
        const Real f = ps.dvdt[a].norm();
        if (f > 0.0) dtForce = std::min(dtForce, std::sqrt(h / f));
        dtSound = std::min(dtSound, h / (ps.c[a] + ps.muMax[a]));
    }
    return cfl * std::min(dtForce, dtSound);
}

} // namespace sph
