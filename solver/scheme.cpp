// Instantiates the rates pass for each combination of viscosity model and XSPH switch.
#include "solver/scheme.hpp"

#include "solver/artificial_viscosity.hpp"
#include "solver/continuity.hpp"
#include "solver/momentum.hpp"
#include "solver/rates.hpp"
#include "solver/signal_speed.hpp"
#include "solver/xsph.hpp"

#include <type_traits>

namespace sph {
namespace {

// Boundary particles: continuity with the dynamic boundary; nothing with the extrapolated wall pressure,
// whose pass sets their pressure before the rates.
template <class Viscosity, bool withXsph, bool dynamicBoundary> RatesFunction ratesFor() {
    using BoundaryTerms = std::conditional_t<dynamicBoundary, TermList<Continuity>, TermList<>>;
    if constexpr (withXsph)
        return &computeRates<CubicSplineKernel, TermList<Continuity, Momentum<Viscosity>, Xsph, SignalSpeed>,
                             BoundaryTerms>;
    else
        return &computeRates<CubicSplineKernel, TermList<Continuity, Momentum<Viscosity>, SignalSpeed>,
                             BoundaryTerms>;
}

template <class Viscosity, bool withXsph> RatesFunction ratesFor(bool dynamicBoundary) {
    return dynamicBoundary ? ratesFor<Viscosity, withXsph, true>() : ratesFor<Viscosity, withXsph, false>();
}

template <class Viscosity> RatesFunction ratesFor(bool withXsph, bool dynamicBoundary) {
    return withXsph ? ratesFor<Viscosity, true>(dynamicBoundary)
                    : ratesFor<Viscosity, false>(dynamicBoundary);
}

} // namespace

RatesFunction selectRatesFunction(const SolverSettings& s) {
    const bool withXsph = s.eps != 0.0;
    const bool dynamicBoundary = s.boundary == BoundaryModel::Dynamic;
    switch (s.viscosity) {
    case ViscosityModel::None:
        return ratesFor<NoViscosity>(withXsph, dynamicBoundary);
    case ViscosityModel::Artificial:
        break;
    }
    if (s.boundaryViscosity != 1.0)
        return ratesFor<ArtificialViscosityScaledAtWalls>(withXsph, dynamicBoundary);
    return ratesFor<ArtificialViscosity>(withXsph, dynamicBoundary);
}

std::string toString(ViscosityModel v) {
    return v == ViscosityModel::None ? "none" : "artificial";
}

std::string toString(BoundaryModel b) {
    return b == BoundaryModel::Dynamic ? "dynamic" : "extrapolated";
}

} // namespace sph
