// The rates passes with the artificial viscosity, its coefficient scaled against walls
// (solver/scheme_terms.hpp).
#include "solver/scheme_terms.hpp"

namespace sph::scheme {
template RatesFunction ratesFor<ArtificialViscosityScaledAtWalls>(const FluidOptions&, WallCoupling);
} // namespace sph::scheme
