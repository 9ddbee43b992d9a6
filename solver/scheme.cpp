// Instantiates the rates pass for each combination of viscosity model, XSPH and wall-repulsion switches
// and wall coupling.
#include "solver/scheme.hpp"

#include "solver/artificial_viscosity.hpp"
#include "solver/continuity.hpp"
#include "solver/momentum.hpp"
#include "solver/rates.hpp"
#include "solver/signal_speed.hpp"
#include "solver/wall_repulsion.hpp"
#include "solver/xsph.hpp"

#include <type_traits>

namespace sph {
namespace {

// How the fluid meets wall and body particles.
// Floored: the wall's pressure >= 0 and the pair pressure term against a wall >= 0 (it only pushes);
// otherwise walls hold suction and the pair term is the paper's symmetric one.
enum class WallCoupling {
    DynamicFloored,      // dynamic boundary (continuity), density >= rho0
    Dynamic,             // dynamic boundary, no floor
    ExtrapolatedFloored, // pressure extrapolated from the fluid, >= 0
    Extrapolated,        // pressure extrapolated from the fluid, no floor
};

constexpr bool wallsOnlyPush(WallCoupling c) {
    return c == WallCoupling::DynamicFloored || c == WallCoupling::ExtrapolatedFloored;
}

// Boundary particles: continuity with the dynamic boundary; nothing with the extrapolated wall pressure,
// whose pass sets their pressure before the rates. Fluid particles: continuity, momentum, XSPH if on,
// the signal speed, and the wall repulsion if on.
template <class Viscosity, bool withXsph, bool withRepulsion, WallCoupling coupling>
RatesFunction ratesFor() {
    constexpr bool dynamicBoundary =
        coupling == WallCoupling::DynamicFloored || coupling == WallCoupling::Dynamic;
    using BoundaryTerms = std::conditional_t<dynamicBoundary, TermList<Continuity>, TermList<>>;
    using Pressure = Momentum<Viscosity, wallsOnlyPush(coupling)>;
    using Base = std::conditional_t<withXsph, TermList<Continuity, Pressure, Xsph, SignalSpeed>,
                                    TermList<Continuity, Pressure, SignalSpeed>>;
    using FluidTerms = std::conditional_t<withRepulsion, typename Base::template With<WallRepulsion>, Base>;
    return &computeRates<CubicSplineKernel, FluidTerms, BoundaryTerms>;
}

template <class Viscosity, bool withXsph, bool withRepulsion> RatesFunction ratesFor(WallCoupling coupling) {
    switch (coupling) {
    case WallCoupling::DynamicFloored:
        return ratesFor<Viscosity, withXsph, withRepulsion, WallCoupling::DynamicFloored>();
    case WallCoupling::Dynamic:
        return ratesFor<Viscosity, withXsph, withRepulsion, WallCoupling::Dynamic>();
    case WallCoupling::ExtrapolatedFloored:
        return ratesFor<Viscosity, withXsph, withRepulsion, WallCoupling::ExtrapolatedFloored>();
    case WallCoupling::Extrapolated:
        break;
    }
    return ratesFor<Viscosity, withXsph, withRepulsion, WallCoupling::Extrapolated>();
}

template <class Viscosity> RatesFunction ratesFor(bool withXsph, bool withRepulsion, WallCoupling coupling) {
    if (withRepulsion)
        return withXsph ? ratesFor<Viscosity, true, true>(coupling)
                        : ratesFor<Viscosity, false, true>(coupling);
    return withXsph ? ratesFor<Viscosity, true, false>(coupling)
                    : ratesFor<Viscosity, false, false>(coupling);
}

} // namespace

RatesFunction selectRatesFunction(const SolverSettings& s) {
    const bool withXsph = s.eps != 0.0;
    const bool withRepulsion = s.wallRepulsion != 0.0;
    const bool dynamic = hasContinuity(s.boundary);
    const WallCoupling coupling =
        dynamic ? (s.boundaryDensityFloor ? WallCoupling::DynamicFloored : WallCoupling::Dynamic)
                : (s.boundaryDensityFloor ? WallCoupling::ExtrapolatedFloored : WallCoupling::Extrapolated);
    switch (s.viscosity) {
    case ViscosityModel::None:
        return ratesFor<NoViscosity>(withXsph, withRepulsion, coupling);
    case ViscosityModel::Artificial:
        break;
    }
    if (s.boundaryViscosity != 1.0)
        return ratesFor<ArtificialViscosityScaledAtWalls>(withXsph, withRepulsion, coupling);
    return ratesFor<ArtificialViscosity>(withXsph, withRepulsion, coupling);
}

std::string toString(ViscosityModel v) {
    return v == ViscosityModel::None ? "none" : "artificial";
}

std::string toString(BoundaryModel b) {
    switch (b) {
    case BoundaryModel::Dynamic:
        return "dynamic";
    case BoundaryModel::PressureExtrapolation:
        return "extrapolated";
    case BoundaryModel::Combined:
        break;
    }
    return "combined";
}

std::map<std::string, BoundaryModel> boundaryModelsByName() {
    std::map<std::string, BoundaryModel> names;
    for (BoundaryModel b :
         {BoundaryModel::Dynamic, BoundaryModel::PressureExtrapolation, BoundaryModel::Combined})
        names[toString(b)] = b;
    return names;
}

std::map<std::string, bool> onOffByName() { return {{"on", true}, {"off", false}}; }

} // namespace sph
