// Instantiates the rates pass for each combination of viscosity model and XSPH switch.
#include "solver/scheme.hpp"

#include "solver/artificial_viscosity.hpp"
#include "solver/continuity.hpp"
#include "solver/momentum.hpp"
#include "solver/rates.hpp"
#include "solver/signal_speed.hpp"
#include "solver/xsph.hpp"

namespace sph {
namespace {

using BoundaryTerms = TermList<Continuity>;

template <class Viscosity, bool withXsph> RatesFunction ratesFor() {
    if constexpr (withXsph)
        return &computeRates<CubicSplineKernel, TermList<Continuity, Momentum<Viscosity>, Xsph, SignalSpeed>,
                             BoundaryTerms>;
    else
        return &computeRates<CubicSplineKernel, TermList<Continuity, Momentum<Viscosity>, SignalSpeed>,
                             BoundaryTerms>;
}

template <class Viscosity> RatesFunction ratesFor(bool withXsph) {
    return withXsph ? ratesFor<Viscosity, true>() : ratesFor<Viscosity, false>();
}

} // namespace

RatesFunction selectRatesFunction(const SolverSettings& s) {
    const bool withXsph = s.eps != 0.0;
    switch (s.viscosity) {
    case ViscosityModel::None:
        return ratesFor<NoViscosity>(withXsph);
    case ViscosityModel::Artificial:
        break;
    }
    return ratesFor<ArtificialViscosity>(withXsph);
}

std::string toString(ViscosityModel v) {
    return v == ViscosityModel::None ? "none" : "artificial";
}

} // namespace sph
