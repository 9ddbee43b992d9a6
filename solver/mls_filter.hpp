// Moving-least-squares density filter of Colagrossi & Landrini (2003).
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/kernel.hpp"
#include "solver/particles.hpp"

namespace sph {

// rho_a <- sum_b m_b W^MLS_ab, W^MLS_ab = (beta_0 + beta_1 x_ab + beta_2 y_ab) W_ab,
// beta = A^-1 (1,0,0)^T, A = sum_b W_ab (m_b/rho_b) [1 x y; x x^2 xy; y xy y^2]_ab   (paper eqs. 16-18).
// Applied to fluid particles only; where A is near-singular (few neighbours, spray) the zeroth-order
// Shepard correction sum_b m_b W_ab / sum_b (m_b/rho_b) W_ab is used instead.
void filterDensityMls(ParticleSet& ps, const neighbors::CellGrid& grid, const CubicSplineKernel& kernel);

} // namespace sph
