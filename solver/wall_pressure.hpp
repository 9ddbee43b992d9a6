// Wall and body pressure extrapolated from the fluid (Adami, Hu & Adams 2012, J. Comput. Phys. 231).
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/kernel.hpp"
#include "solver/particles.hpp"

#include <limits>

namespace sph {

// For every wall or body particle w with fluid neighbours f:
//   p_w = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf,   r_wf = r_w - r_f,
// a_w the particle's acceleration (zero for walls, bodyAcceleration for bodies), bounded below by
// max(pMin, -B/2); then rho_w from the inverse equation of state, c_w and P_w / rho_w^2. Unlike the
// dynamic boundary, the wall's pressure follows the fluid's: with pMin <= -B/2 suction included (a wall
// neither pushes nor pulls a fluid at uniform pressure), with pMin = 0 (the floored walls) it carries the
// fluid's compression but no suction. Above the height suctionTop [m] the bound is max(pMin, 0) whatever
// pMin: water splashed onto a face above the free surface is at the air's pressure, and a wall there that
// held the splash's tension would hold it on the face. A boundary particle without fluid neighbours takes
// p = 0 and rho = rho0.
void extrapolateWallPressure(ParticleSet& ps, const neighbors::CellGrid& grid,
                             const CubicSplineKernel& kernel, const TaitEos& eos, const Vec& gravity,
                             const Vec& bodyAcceleration, Real pMin,
                             Real suctionTop = std::numeric_limits<Real>::infinity());

// The combined boundary: a dynamic boundary particle's pressure (from its own density, by continuity)
// raised to the extrapolated p_w above where that is higher, so that a wall or body particle the flow
// runs past (at a convex corner, e.g. the transom body's stem) still carries the stagnation pressure of
// the fluid around it. Its density, the continuity state, is left as it is; c_w and P_w / rho_w^2 follow
// the raised pressure. Particles without fluid neighbours keep their pressure.
void raiseWallPressureToExtrapolated(ParticleSet& ps, const neighbors::CellGrid& grid,
                                     const CubicSplineKernel& kernel, const TaitEos& eos, const Vec& gravity,
                                     const Vec& bodyAcceleration);

} // namespace sph
