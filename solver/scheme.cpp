// The one place where runtime options become the compile-time set of terms: picks the rates pass that
// solver/scheme_terms.hpp instantiates (in scheme_viscous.cpp, scheme_viscous_walls.cpp and
// scheme_inviscid.cpp) for the settings.
#include "solver/scheme.hpp"

#include "solver/scheme_terms.hpp"

#include <stdexcept>

namespace sph {
namespace scheme {
extern template RatesFunction ratesFor<ArtificialViscosity>(const FluidOptions&, WallCoupling);
extern template RatesFunction ratesFor<ArtificialViscosityScaledAtWalls>(const FluidOptions&, WallCoupling);
extern template RatesFunction ratesFor<NoViscosity, false>(const FluidOptions&, WallCoupling);
} // namespace scheme

using namespace scheme;

RatesFunction selectRatesFunction(const SolverSettings& s, bool wallsSlide) {
    const XsphMode xsph = s.eps == 0.0         ? XsphMode::Off
                          : s.xsphAgainstWalls ? XsphMode::WithWalls
                                               : XsphMode::FluidOnly;
    const FluidOptions fluid{xsph,
                             s.wallRepulsion != 0.0 || wallsSlide,
                             s.shifting != 0.0,
                             s.densityDiffusion != 0.0,
                             s.tensionControl,
                             s.pairLoop,
                             s.pairPrecision};
    const bool dynamic = hasContinuity(s.boundary);
    const WallCoupling coupling =
        dynamic ? (s.boundaryDensityFloor ? WallCoupling::DynamicFloored : WallCoupling::Dynamic)
                : (s.boundaryDensityFloor ? WallCoupling::ExtrapolatedFloored : WallCoupling::Extrapolated);
    switch (s.viscosity) {
    case ViscosityModel::None:
        if (s.tensionControl)
            throw std::invalid_argument(
                "the tensile instability control is built for the artificial viscosity");
        return ratesFor<NoViscosity, false>(fluid, coupling);
    case ViscosityModel::Artificial:
        break;
    }
    if (s.boundaryViscosity != 1.0) return ratesFor<ArtificialViscosityScaledAtWalls>(fluid, coupling);
    return ratesFor<ArtificialViscosity>(fluid, coupling);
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

std::string toString(ShiftNearSurface s) {
    return s == ShiftNearSurface::Tangential ? "tangential" : "dropped";
}

std::map<std::string, ShiftNearSurface> shiftNearSurfaceByName() {
    std::map<std::string, ShiftNearSurface> names;
    for (ShiftNearSurface s : {ShiftNearSurface::Dropped, ShiftNearSurface::Tangential})
        names[toString(s)] = s;
    return names;
}

std::string toString(Integrator i) {
    return i == Integrator::Verlet ? "verlet" : "predictor-corrector";
}

std::map<std::string, Integrator> integratorsByName() {
    return {{toString(Integrator::PredictorCorrector), Integrator::PredictorCorrector},
            {toString(Integrator::Verlet), Integrator::Verlet}};
}

std::string toString(PairPrecision p) {
    return p == PairPrecision::Double ? "double" : "single";
}

std::map<std::string, PairPrecision> pairPrecisionByName() {
    return {{toString(PairPrecision::Single), PairPrecision::Single},
            {toString(PairPrecision::Double), PairPrecision::Double}};
}

std::map<std::string, bool> onOffByName() {
    return {{"on", true}, {"off", false}};
}

} // namespace sph
