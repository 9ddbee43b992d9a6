// The scheme: the one place where runtime options become the compile-time set of terms.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "neighbors/half_list.hpp"
#include "solver/kernel.hpp"
#include "solver/pair_block.hpp"
#include "solver/settings.hpp"

namespace sph {

// The neighbours as the rates pass finds them: the grid (gather) or the half list (symmetric), both
// built for the current positions.
struct NeighborSearch {
    const neighbors::CellGrid& grid;
    const neighbors::HalfNeighborList& half;
};

// The rates pass's scratch, kept from pass to pass so that it is allocated once: the packed records of
// what each pair reads in single precision (solver/pair_block.hpp; the double passes read the field
// arrays, and theirs stays empty).
struct RatesScratch {
    std::vector<PairRecord<float>> single;
    std::vector<PairRecord<double>> double_;
};

using RatesFunction = void (*)(ParticleSet&, const NeighborSearch&, const CubicSplineKernel&,
                               const RateParams&, RatesScratch&);

// Picks the rates pass for the viscosity model (and whether its coefficient differs at walls) and the
// XSPH switch of the settings: fluid particles get continuity, momentum with the viscosity policy,
// XSPH only when eps > 0, and the signal speed of the time step; boundary particles get continuity only with
// the dynamic boundary, nothing with the extrapolated wall pressure (its own pass, run before the rates, sets
// their pressure). With the dynamic boundary's density floor (a wall never pulls) the fluid's pair
// pressure term against a wall or body particle is kept >= 0 as well.
// settings.pairLoop picks the symmetric pass (each pair once) or the gather pass, settings.pairPrecision
// the symmetric pass's precision (the gather pass is in double). The walls' contact terms (Monaghan's
// repulsion, then the sliding walls' slip) come with a repulsion or with wallsSlide (some wall particles
// slide: ParticleSet::anyWallSlides).
RatesFunction selectRatesFunction(const SolverSettings& s, bool wallsSlide = false);

} // namespace sph
