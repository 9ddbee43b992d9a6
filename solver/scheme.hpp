// The scheme: the one place where runtime options become the compile-time set of terms.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "neighbors/half_list.hpp"
#include "solver/kernel.hpp"
#include "solver/pair.hpp"
#include "solver/settings.hpp"

namespace sph {

// The neighbours as the rates pass finds them: the grid (gather) or the half list (symmetric), both
// built for the current positions.
struct NeighborSearch {
    const neighbors::CellGrid& grid;
    const neighbors::HalfNeighborList& half;
};

using RatesFunction = void (*)(ParticleSet&, const NeighborSearch&, const CubicSplineKernel&,
                               const RateParams&);

// Picks the rates pass for the viscosity model (and whether its coefficient differs at walls) and the
// XSPH switch of the settings: fluid particles get continuity, momentum with the viscosity policy,
// XSPH only when eps > 0, and the signal speed of the time step; boundary particles get continuity only with
// the dynamic boundary, nothing with the extrapolated wall pressure (its own pass, run before the rates, sets
// their pressure). With the dynamic boundary's density floor (a wall never pulls) the fluid's pair
// pressure term against a wall or body particle is kept >= 0 as well.
// settings.pairLoop picks the symmetric pass (each pair once) or the gather pass.
RatesFunction selectRatesFunction(const SolverSettings& s);

} // namespace sph
