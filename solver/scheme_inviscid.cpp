// The rates passes with no viscosity (and no tensile instability control) (solver/scheme_terms.hpp).
#include "solver/scheme_terms.hpp"

namespace sph::scheme {
template RatesFunction ratesFor<NoViscosity, false>(const FluidOptions&, WallCoupling);
} // namespace sph::scheme
