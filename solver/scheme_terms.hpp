// The rates pass's term lists for each combination of the scheme's switches: included by the files that
// instantiate them, one viscosity each (scheme_viscous*.cpp, scheme_inviscid.cpp), so that they compile
// side by side; solver/scheme.cpp picks one at run time.
#pragma once

#include "solver/artificial_viscosity.hpp"
#include "solver/continuity.hpp"
#include "solver/density_diffusion.hpp"
#include "solver/momentum.hpp"
#include "solver/particle_shifting.hpp"
#include "solver/rates.hpp"
#include "solver/rates_symmetric.hpp"
#include "solver/scheme.hpp"
#include "solver/signal_speed.hpp"
#include "solver/wall_repulsion.hpp"
#include "solver/wall_slip.hpp"
#include "solver/xsph.hpp"

#include <type_traits>

namespace sph::scheme {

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
    bool wallContact; // Monaghan's wall repulsion and the sliding walls, one choice: the repulsion at D = 0
                      // and the slip of walls with no tangent add exactly nothing
    bool shifting;
    bool diffusion;
    bool tensionControl;
    PairLoop pairLoop;
    PairPrecision pairPrecision;
};

template <class FluidTerms, class BoundaryTerms>
void gather(ParticleSet& ps, const NeighborSearch& nbrs, const CubicSplineKernel& kernel,
            const RateParams& prm, RatesScratch& scratch) {
    computeRates<CubicSplineKernel, FluidTerms, BoundaryTerms>(ps, nbrs.grid, kernel, prm, scratch.double_);
}

template <class FluidTerms, class BoundaryTerms>
void symmetricSingle(ParticleSet& ps, const NeighborSearch& nbrs, const CubicSplineKernel& kernel,
                     const RateParams& prm, RatesScratch& scratch) {
    computeRatesSymmetric<float, CubicSplineKernel, FluidTerms, BoundaryTerms>(ps, nbrs.half, kernel, prm,
                                                                               scratch.single);
}

template <class FluidTerms, class BoundaryTerms>
void symmetricDouble(ParticleSet& ps, const NeighborSearch& nbrs, const CubicSplineKernel& kernel,
                     const RateParams& prm, RatesScratch& scratch) {
    computeRatesSymmetric<double, CubicSplineKernel, FluidTerms, BoundaryTerms>(ps, nbrs.half, kernel, prm,
                                                                                scratch.double_);
}

// Boundary particles: continuity with the dynamic boundary; nothing with the extrapolated wall pressure,
// whose pass sets their pressure before the rates. Fluid particles: continuity, momentum, XSPH if on,
// the signal speed, with the walls' contact terms the repulsion, the shifting sums if on, the density
// diffusion if on, and last, with the contact terms, the sliding walls' slip (on the sum of the terms before
// it).
template <class Viscosity, bool tensionControl, XsphMode xsph, bool withWallContact, bool withShifting,
          bool withDiffusion, WallCoupling coupling>
RatesFunction ratesFor(PairLoop pairLoop, PairPrecision precision) {
    constexpr bool dynamicBoundary =
        coupling == WallCoupling::DynamicFloored || coupling == WallCoupling::Dynamic;
    using BoundaryTerms = std::conditional_t<dynamicBoundary, TermList<Continuity>, TermList<>>;
    using Pressure = Momentum<Viscosity, wallsOnlyPush(coupling), tensionControl>;
    using Base = std::conditional_t<
        xsph == XsphMode::Off, TermList<Continuity, Pressure, SignalSpeed>,
        TermList<Continuity, Pressure, XsphMean<xsph == XsphMode::WithWalls>, SignalSpeed>>;
    using WithContact =
        std::conditional_t<withWallContact, typename Base::template With<WallRepulsion>, Base>;
    using WithShifting =
        std::conditional_t<withShifting, typename WithContact::template With<ShiftingSums>, WithContact>;
    using WithDiffusion =
        std::conditional_t<withDiffusion, typename WithShifting::template With<DensityDiffusion>,
                           WithShifting>;
    using FluidTerms =
        std::conditional_t<withWallContact,
                           typename WithDiffusion::template With<WallSlip<wallsOnlyPush(coupling)>>,
                           WithDiffusion>;
    if (pairLoop == PairLoop::Gather) return &gather<FluidTerms, BoundaryTerms>;
    return precision == PairPrecision::Single ? &symmetricSingle<FluidTerms, BoundaryTerms>
                                              : &symmetricDouble<FluidTerms, BoundaryTerms>;
}

template <class Viscosity, bool tc, XsphMode xsph, bool withWallContact, bool withShifting,
          bool withDiffusion>
RatesFunction ratesFor(WallCoupling coupling, PairLoop pairLoop, PairPrecision precision) {
    switch (coupling) {
    case WallCoupling::DynamicFloored:
        return ratesFor<Viscosity, tc, xsph, withWallContact, withShifting, withDiffusion,
                        WallCoupling::DynamicFloored>(pairLoop, precision);
    case WallCoupling::Dynamic:
        return ratesFor<Viscosity, tc, xsph, withWallContact, withShifting, withDiffusion,
                        WallCoupling::Dynamic>(pairLoop, precision);
    case WallCoupling::ExtrapolatedFloored:
        return ratesFor<Viscosity, tc, xsph, withWallContact, withShifting, withDiffusion,
                        WallCoupling::ExtrapolatedFloored>(pairLoop, precision);
    case WallCoupling::Extrapolated:
        break;
    }
    return ratesFor<Viscosity, tc, xsph, withWallContact, withShifting, withDiffusion,
                    WallCoupling::Extrapolated>(pairLoop, precision);
}

template <class Viscosity, bool tc, XsphMode xsph, bool withWallContact, bool withShifting>
RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    return f.diffusion
               ? ratesFor<Viscosity, tc, xsph, withWallContact, withShifting, true>(coupling, f.pairLoop,
                                                                                    f.pairPrecision)
               : ratesFor<Viscosity, tc, xsph, withWallContact, withShifting, false>(coupling, f.pairLoop,
                                                                                     f.pairPrecision);
}

template <class Viscosity, bool tc, XsphMode xsph, bool withWallContact>
RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    return f.shifting ? ratesFor<Viscosity, tc, xsph, withWallContact, true>(f, coupling)
                      : ratesFor<Viscosity, tc, xsph, withWallContact, false>(f, coupling);
}

template <class Viscosity, bool tc, XsphMode xsph>
RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    return f.wallContact ? ratesFor<Viscosity, tc, xsph, true>(f, coupling)
                         : ratesFor<Viscosity, tc, xsph, false>(f, coupling);
}

template <class Viscosity, bool tc> RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    switch (f.xsph) {
    case XsphMode::Off:
        return ratesFor<Viscosity, tc, XsphMode::Off>(f, coupling);
    case XsphMode::FluidOnly:
        return ratesFor<Viscosity, tc, XsphMode::FluidOnly>(f, coupling);
    case XsphMode::WithWalls:
        break;
    }
    return ratesFor<Viscosity, tc, XsphMode::WithWalls>(f, coupling);
}

// The tensile instability control only with the artificial viscosity (an inviscid run in tension has
// no use for it), which keeps the instantiations' count down.
template <class Viscosity> RatesFunction ratesFor(const FluidOptions& f, WallCoupling coupling) {
    return f.tensionControl ? ratesFor<Viscosity, true>(f, coupling)
                            : ratesFor<Viscosity, false>(f, coupling);
}

} // namespace sph::scheme
