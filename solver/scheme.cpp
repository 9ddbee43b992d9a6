// Instantiates the rates pass for each combination of viscosity model, XSPH, wall-repulsion, shifting and
// density-diffusion switches and wall coupling.
#include "solver/scheme.hpp"

#include "solver/artificial_viscosity.hpp"
#include "solver/continuity.hpp"
#include "solver/density_diffusion.hpp"
#include "solver/momentum.hpp"
#include "solver/particle_shifting.hpp"
#include "solver/rates.hpp"
#include "solver/rates_symmetric.hpp"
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

// XSPH: off, over every neighbour (the paper's), or over the fluid neighbours only.
enum class XsphMode { Off, WithWalls, FluidOnly };

// The fluid's optional terms, each left out of the pass when off.
struct FluidOptions {
    XsphMode xsph;
    bool repulsion;
    bool shifting;
    bool diffusion;
    PairLoop pairLoop;
};

template <class FluidTerms, class BoundaryTerms>
void gather(ParticleSet& ps, const NeighborSearch& nbrs, const CubicSplineKernel& kernel,
            const RateParams& prm) {
    computeRates<CubicSplineKernel, FluidTerms, BoundaryTerms>(ps, nbrs.grid, kernel, prm);
}

template <class FluidTerms, class BoundaryTerms>
void symmetric(ParticleSet& ps, const NeighborSearch& nbrs, const CubicSplineKernel& kernel,
               const RateParams& prm) {
    computeRatesSymmetric<CubicSplineKernel, FluidTerms, BoundaryTerms>(ps, nbrs.half, kernel, prm);
}

// Boundary particles: continuity with the dynamic boundary; nothing with the extrapolated wall pressure,
// whose pass sets their pressure before the rates. Fluid particles: continuity, momentum, XSPH if on,
// the signal speed, the wall repulsion if on, the shifting sums if on, and the density diffusion if on.
template <class Viscosity, XsphMode xsph, bool withRepulsion, bool withShifting, bool withDiffusion,
          WallCoupling coupling>
RatesFunction ratesFor(PairLoop pairLoop) {
    constexpr bool dynamicBoundary =
        coupling == WallCoupling::DynamicFloored || coupling == WallCoupling::Dynamic;
    using BoundaryTerms = std::conditional_t<dynamicBoundary, TermList<Continuity>, TermList<>>;
    using Pressure = Momentum<Viscosity, wallsOnlyPush(coupling)>;
    using Base = std::conditional_t<
        xsph == XsphMode::Off, TermList<Continuity, Pressure, SignalSpeed>,
        TermList<Continuity, Pressure, XsphMean<xsph == XsphMode::WithWalls>, SignalSpeed>>;
    using WithRepulsion =
        std::conditional_t<withRepulsion, typename Base::template With<WallRepulsion>, Base>;
    using WithShifting =
        std::conditional_t<withShifting, typename WithRepulsion::template With<ShiftingSums>, WithRepulsion>;
    using FluidTerms =
        std::conditional_t<withDiffusion, typename WithShifting::template With<DensityDiffusion>,
                           WithShifting>;
    return pairLoop == PairLoop::Symmetric ? &symmetric<FluidTerms, BoundaryTerms>
                                           : &gather<FluidTerms, BoundaryTerms>;
}

template <class Viscosity, XsphMode xsph, bool withRepulsion, bool withShifting, bool withDiffusion>
RatesFunction ratesFor(WallCoupling coupling, PairLoop pairLoop) {
    switch (coupling) {
    case WallCoupling::DynamicFloored:
        return ratesFor<Viscosity, xsph, withRepulsion, withShifting, withDiffusion,
                        WallCoupling::DynamicFloored>(pairLoop);
    case WallCoupling::Dynamic:
        return ratesFor<Viscosity, xsph, withRepulsion, withShifting, withDiffusion, WallCoupling::Dynamic>(
            pairLoop);
    case WallCoupling::ExtrapolatedFloored:
        return ratesFor<Viscosity, xsph, withRepulsion, withShifting, withDiffusion,
                        WallCoupling::ExtrapolatedFloored>(pairLoop);
    case WallCoupling::Extrapolated:
        break;
    }
    return ratesFor<Viscosity, xsph, withRepulsion, withShifting, withDiffusion, WallCoupling::Extrapolated>(
        pairLoop);
}

template <class Viscosity, XsphMode xsph, bool withRepulsion, bool withShifting>
RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    return f.diffusion ? ratesFor<Viscosity, xsph, withRepulsion, withShifting, true>(coupling, f.pairLoop)
                       : ratesFor<Viscosity, xsph, withRepulsion, withShifting, false>(coupling, f.pairLoop);
}

template <class Viscosity, XsphMode xsph, bool withRepulsion>
RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    return f.shifting ? ratesFor<Viscosity, xsph, withRepulsion, true>(f, coupling)
                      : ratesFor<Viscosity, xsph, withRepulsion, false>(f, coupling);
}

template <class Viscosity, XsphMode xsph>
RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    return f.repulsion ? ratesFor<Viscosity, xsph, true>(f, coupling)
                       : ratesFor<Viscosity, xsph, false>(f, coupling);
}

template <class Viscosity> RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    switch (f.xsph) {
    case XsphMode::Off:
        return ratesFor<Viscosity, XsphMode::Off>(f, coupling);
    case XsphMode::FluidOnly:
        return ratesFor<Viscosity, XsphMode::FluidOnly>(f, coupling);
    case XsphMode::WithWalls:
        break;
    }
    return ratesFor<Viscosity, XsphMode::WithWalls>(f, coupling);
}

} // namespace

RatesFunction selectRatesFunction(const SolverSettings& s) {
    const XsphMode xsph = s.eps == 0.0         ? XsphMode::Off
                          : s.xsphAgainstWalls ? XsphMode::WithWalls
                                               : XsphMode::FluidOnly;
    const FluidOptions fluid{xsph, s.wallRepulsion != 0.0, s.shifting != 0.0, s.densityDiffusion != 0.0,
                             s.pairLoop};
    const bool dynamic = hasContinuity(s.boundary);
    const WallCoupling coupling =
        dynamic ? (s.boundaryDensityFloor ? WallCoupling::DynamicFloored : WallCoupling::Dynamic)
                : (s.boundaryDensityFloor ? WallCoupling::ExtrapolatedFloored : WallCoupling::Extrapolated);
    switch (s.viscosity) {
    case ViscosityModel::None:
        return ratesFor<NoViscosity>(fluid, coupling);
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

std::map<std::string, bool> onOffByName() {
    return {{"on", true}, {"off", false}};
}

} // namespace sph
