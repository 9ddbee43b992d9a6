// The rates passes with the artificial viscosity, the same coefficient against walls
// (solver/scheme_terms.hpp).
#include "solver/scheme_terms.hpp"

namespace sph::scheme {
template RatesFunction ratesFor<ArtificialViscosity>(const FluidOptions&, WallCoupling);
} // namespace sph::scheme
