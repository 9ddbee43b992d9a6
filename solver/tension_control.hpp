// Where the tensile instability control applies: the fluid away from its free surface.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/kernel.hpp"
#include "solver/particles.hpp"

namespace sph {

// Sets ps.bulk to 1 for each fluid particle with no free-surface fluid particle (div r below
// kFreeSurfaceDivR of solver/particle_shifting.hpp, itself included) within the kernel's support, 0 for
// every other particle: Sun et al. 2018's control keeps the sum form of the pressure gradient within the
// support of the surface, where that form is what holds P = 0 (the difference form would push a surface
// particle in tension out of the water). div r = -sum_b V_b r_ab . grad_a W_ab over every neighbour, for
// the current positions, is left in ps.divR; the grid must be valid for them.
void markBulk(ParticleSet& ps, const neighbors::CellGrid& grid, const CubicSplineKernel& kernel);

} // namespace sph
