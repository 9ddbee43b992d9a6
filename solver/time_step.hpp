// Variable time step in the form of Monaghan & Kos (1999).
#pragma once

#include "solver/particles.hpp"

namespace sph {

// dt = CFL min( min_a sqrt(h / |F_a|), min_a h / (c_a + muMax_a) ) over fluid particles, from the rates
// of the current evaluation (VALIDATION.md section 4). Without fluid, CFL h / c0.
Real computeTimeStep(const ParticleSet& ps, Real h, Real c0, Real cfl);

} // namespace sph
