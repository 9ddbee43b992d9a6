// Prescribed motion of the moving-body group of boundary particles.
#pragma once

#include "solver/particles.hpp"

#include <cmath>
#include <functional>

namespace sph {

// Velocity of the body as a function of time [m/s]; positions are integrated from it by the
// same predictor-corrector as the fluid.
struct PrescribedMotion {
    std::function<Vec(Real)> velocity;

    // d velocity / dt by a central difference over +-1 microsecond [m/s^2].
    Vec acceleration(Real t) const {
        constexpr Real d = 1e-6;
        return (velocity(t + d) - velocity(t - d)) / (2.0 * d);
    }
};

// A smooth start to a constant velocity U: U (1 - cos(pi t / tRamp)) / 2 for t < tRamp, then U.
inline Vec rampedVelocity(const Vec& U, Real tRamp, Real t) {
    if (tRamp <= 0.0 || t >= tRamp) return U;
    if (t <= 0.0) return Vec::Zero();
    return 0.5 * (1.0 - std::cos(M_PI * t / tRamp)) * U;
}

// Sets the velocity of every Body particle to motion.velocity(t).
void applyBodyVelocity(const PrescribedMotion& motion, Real t, ParticleSet& ps);

} // namespace sph
