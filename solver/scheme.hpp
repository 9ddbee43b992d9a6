// The scheme: the one place where runtime options become the compile-time set of terms.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/kernel.hpp"
#include "solver/pair.hpp"
#include "solver/settings.hpp"

namespace sph {

using RatesFunction = void (*)(ParticleSet&, const neighbors::CellGrid&, const CubicSplineKernel&,
                               const RateParams&);

// Picks the rates pass for the viscosity model (and whether its coefficient differs at walls) and the
// XSPH switch of the settings: fluid particles get continuity, momentum with the viscosity policy,
// XSPH only when eps > 0, and the signal speed of the time step; boundary particles get continuity only with
// the dynamic boundary, nothing with the extrapolated wall pressure (its own pass, run before the rates, sets
// their pressure). With the dynamic boundary's density floor (a wall never pulls) the fluid's pair
// pressure term against a wall or body particle is kept >= 0 as well.
RatesFunction selectRatesFunction(const SolverSettings& s);

} // namespace sph
