// Building blocks of case geometry: fluid blocks on a lattice and walls of boundary particles.
#pragma once

#include "solver/equation_of_state.hpp"
#include "solver/particles.hpp"

#include <functional>
#include <optional>

namespace sph::cases {

// Number of boundary layers: with h = 1.3 dx the support 2h = 2.6 dx is covered by three layers.
constexpr int kWallLayers = 3;

// The length nearest to `length` that holds a whole number of spacings dx, so that fluid blocks
// and walls built on the dx lattice meet without overlap or gap.
Real snapToLattice(Real length, Real dx);

// Density of a particle at height y below a free surface at ySurface, in hydrostatic equilibrium
// with gravity g: rho = EOS^-1(rho0 g (ySurface - y)), and rho0 above the surface.
Real hydrostaticDensity(const TaitEos& eos, Real g, Real ySurface, Real y);

// Adds a particle, density rhoAt(y) and mass rho dx^2, at every point x = lo + ((i + 1/2) dx,
// (j + 1/2) dx) of the dx lattice in [lo, hi] for which typeAt(x) gives a type, row by row from lo: for
// a case that keeps only some of the points, without a particle set of all of them first.
void addLatticeParticles(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx,
                         const std::function<Real(Real)>& rhoAt,
                         const std::function<std::optional<ParticleType>(const Vec&)>& typeAt);

// Fills [lo, hi] with fluid particles at (lo + (i + 1/2) dx, lo + (j + 1/2) dx), density rhoAt(y),
// mass rho dx^2.
void addFluidBlock(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx,
                   const std::function<Real(Real)>& rhoAt);

// Walls of kWallLayers layers around the open-topped box [lo, hi]: a floor under it (corners
// included) and two side walls up to hi.y, each particle a dx-square outside the box.
void addTankWalls(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx,
                  const std::function<Real(Real)>& rhoAt);

// Fills [lo, hi] with boundary particles of type t (a body or a wall block) on the dx lattice.
void addBoundaryBlock(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx, ParticleType t,
                      const std::function<Real(Real)>& rhoAt);

} // namespace sph::cases
