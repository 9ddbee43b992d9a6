// Instantiates the rates pass for each combination of viscosity model, XSPH switch and wall coupling.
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

// How the fluid meets wall and body particles.
enum class WallCoupling {
    DynamicFloored, // dynamic boundary, density >= rho0: the pair pressure term against a wall only pushes
    Dynamic,        // dynamic boundary without the floor: walls hold suction, the paper's symmetric term
    Extrapolated,   // pressure extrapolated from the fluid: holds suction, the paper's symmetric term
};

// Boundary particles: continuity with the dynamic boundary; nothing with the extrapolated wall pressure,
// whose pass sets their pressure before the rates.
template <class Viscosity, bool withXsph, WallCoupling coupling> RatesFunction ratesFor() {
    constexpr bool dynamicBoundary = coupling != WallCoupling::Extrapolated;
    using BoundaryTerms = std::conditional_t<dynamicBoundary, TermList<Continuity>, TermList<>>;
    using Pressure = Momentum<Viscosity, coupling == WallCoupling::DynamicFloored>;
    if constexpr (withXsph)
        return &computeRates<CubicSplineKernel, TermList<Continuity, Pressure, Xsph, SignalSpeed>,
                             BoundaryTerms>;
    else
        return &computeRates<CubicSplineKernel, TermList<Continuity, Pressure, SignalSpeed>, BoundaryTerms>;
}

template <class Viscosity, bool withXsph> RatesFunction ratesFor(WallCoupling coupling) {
    switch (coupling) {
    case WallCoupling::DynamicFloored:
        return ratesFor<Viscosity, withXsph, WallCoupling::DynamicFloored>();
    case WallCoupling::Dynamic:
        return ratesFor<Viscosity, withXsph, WallCoupling::Dynamic>();
    case WallCoupling::Extrapolated:
        break;
    }
    return ratesFor<Viscosity, withXsph, WallCoupling::Extrapolated>();
}

template <class Viscosity> RatesFunction ratesFor(bool withXsph, WallCoupling coupling) {
    return withXsph ? ratesFor<Viscosity, true>(coupling) : ratesFor<Viscosity, false>(coupling);
}

} // namespace

RatesFunction selectRatesFunction(const SolverSettings& s) {
    const bool withXsph = s.eps != 0.0;
    const WallCoupling coupling = s.boundary != BoundaryModel::Dynamic ? WallCoupling::Extrapolated
                                  : s.boundaryDensityFloor             ? WallCoupling::DynamicFloored
                                                                       : WallCoupling::Dynamic;
    switch (s.viscosity) {
    case ViscosityModel::None:
        return ratesFor<NoViscosity>(withXsph, coupling);
    case ViscosityModel::Artificial:
        break;
    }
    if (s.boundaryViscosity != 1.0) return ratesFor<ArtificialViscosityScaledAtWalls>(withXsph, coupling);
    return ratesFor<ArtificialViscosity>(withXsph, coupling);
}

std::string toString(ViscosityModel v) {
    return v == ViscosityModel::None ? "none" : "artificial";
}

std::string toString(BoundaryModel b) {
    return b == BoundaryModel::Dynamic ? "dynamic" : "extrapolated";
}

} // namespace sph
