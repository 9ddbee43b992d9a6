// Velocity of the moving body particles at a given time.
#include "solver/boundary_motion.hpp"

namespace sph {

void applyBodyVelocity(const PrescribedMotion& motion, Real t, ParticleSet& ps) {
    const Vec u = motion.velocity(t);
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a)
        if (ps.type[a] == ParticleType::Body) ps.v[a] = u;
}

} // namespace sph
