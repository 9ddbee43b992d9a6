// Solver settings: the physical and numerical parameters of a run, with units.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/types.hpp"

#include <limits>
#include <map>
#include <optional>
#include <string>

namespace sph {

enum class ViscosityModel { Artificial, None };

// Range r0 of the wall repulsion / dx: above the dx/2 at which a fluid particle passes between two
// surface particles, below the about 1 dx at which fluid rests against a wall.
constexpr Real kWallRepulsionRange = 0.8;

// How wall and body particles get their pressure.
enum class BoundaryModel {
    Dynamic,               // the paper's dynamic boundary particles (Crespo et al. 2007): continuity
    PressureExtrapolation, // from the neighbouring fluid (Adami et al. 2012)
    Combined,              // dynamic, its pressure raised to the extrapolated one where that is higher
};

// Whether wall and body particles carry a density of their own, by continuity.
inline bool hasContinuity(BoundaryModel b) {
    return b != BoundaryModel::PressureExtrapolation;
}

// How the rates pass visits the pairs: each pair once, writing both particles (the default), or every
// particle gathering over all its neighbours (each pair twice; kept as the reference and for the
// benchmark's A/B). Both give the same rates up to the order of the sums.
enum class PairLoop { Symmetric, Gather };

// The symmetric pass's precision for a pair's quantities and terms: single (float: twice the vector lanes;
// r_ab, v_ab and rho_a - rho_b formed in double, then rounded; every particle's sums and the integration
// in double) or double.
enum class PairPrecision { Single, Double };

// The time integration (solver/simulation.hpp): Verlet's (one rates evaluation a step: v and rho from the
// step before's over 2 dt, DualSPHysics' scheme; the default), or the paper's predictor-corrector (two;
// --scheme paper's).
enum class Integrator { PredictorCorrector, Verlet };

// What particle shifting does within the kernel support of the free surface (solver/particle_shifting.hpp).
enum class ShiftNearSurface {
    Dropped,    // no shift there (Lind et al. 2012)
    Tangential, // the shift's part along the surface (delta+-SPH, Sun et al. 2017)
};

struct SolverSettings {
    TaitEos eos;        // rho0 [kg/m^3], c0 [m/s], gamma [-]
    Real dx = 0.01;     // initial particle spacing [m]
    Real hOverDx = 1.3; // smoothing length / spacing [-]
    ViscosityModel viscosity = ViscosityModel::Artificial;
    Real alpha = 0.01;            // artificial viscosity coefficient [-]
    Real boundaryViscosity = 1.0; // factor on alpha against wall/body particles [-]; 0 = free slip
    Real eps = 0.5;               // XSPH coefficient [-]; 0 switches the XSPH pass off
    // Whether wall and body particles take part in a fluid particle's XSPH mean (the paper's, METHOD.md);
    // off, the fluid's transport velocity is not drawn toward the walls' (consistent with free-slip walls).
    bool xsphAgainstWalls = true;
    Integrator integrator = Integrator::Verlet;
    Real cfl = 0.2;                // Courant number of the Monaghan & Kos time step [-]
    int filterInterval = 30;       // MLS density filter every N steps; 0 = off
    Vec gravity = Vec(0.0, -9.81); // [m/s^2]
    Real gravityRampTime = 0.0;    // gravity ramps in as (1 - cos(pi t / T)) / 2 over T [s]; 0 = at once
    BoundaryModel boundary = BoundaryModel::Dynamic;
    Real densityBand = 0.3; // the health monitor stops a run whose fluid leaves rho0 (1 +- band) [-]
    // A wall never pulls: its pressure >= 0 (the dynamic boundary's density >= rho0, the extrapolated
    // pressure >= 0) and the pair pressure term against it >= 0. Off: walls hold suction.
    bool boundaryDensityFloor = true;
    // Walls that hold suction (the floor off, the extrapolated pressure) hold it only at or below this
    // height [m]: above it their pressure >= 0 (solver/wall_pressure.hpp); infinity: at every height.
    Real wallSuctionTop = std::numeric_limits<Real>::infinity();
    // Monaghan's repulsive force of wall and body particles on fluid closer than kWallRepulsionRange dx,
    // of strength D [m^2/s^2] (solver/wall_repulsion.hpp); 0 = off (the term is left out of the pass).
    Real wallRepulsion = 0.0;
    // Particle shifting after each step, delta r = -A h^2 grad C away from the free surface
    // (solver/particle_shifting.hpp): the coefficient A [-]; 0 = off (its sums are left out of the pass).
    Real shifting = 0.0;
    ShiftNearSurface shiftNearSurface = ShiftNearSurface::Dropped;
    // Only fluid whose pressure is below this is shifted [Pa]: the shift as a cure of the tension where
    // the water is near it; infinity: everywhere.
    Real shiftingMaxPressure = std::numeric_limits<Real>::infinity();
    // Density diffusion between fluid particles (delta-SPH, hydrostatic-consistent:
    // solver/density_diffusion.hpp): the coefficient delta [-]; 0 = off (the term is left out of the pass).
    Real densityDiffusion = 0.0;
    // Tensile instability control (Sun et al. 2018, solver/momentum.hpp): a fluid particle in tension takes
    // the pressure gradient of its fluid pairs in the difference form; off: the sum form everywhere.
    bool tensionControl = false;
    neighbors::Box domain{Vec::Zero(), Vec::Ones()}; // box of the neighbour grid [m]
    PairLoop pairLoop = PairLoop::Symmetric;
    // A pair's arithmetic in float (1.12 times the step rate, scripts/benchmark/README.md); sums and
    // integration stay double.
    PairPrecision pairPrecision = PairPrecision::Single;
    // The particles whose neighbours' force each rates pass sums (Simulation::forceOn: a body's drag,
    // from the symmetric pass's reactions); none: nothing summed.
    std::optional<ParticleType> measureForceOn;

    Real h() const { return hOverDx * dx; }
    // Whether the walls hold suction: the extrapolated pressure with the floor off (wallSuctionTop
    // bounds it only then).
    bool wallsHoldSuction() const {
        return boundary == BoundaryModel::PressureExtrapolation && !boundaryDensityFloor;
    }
};

std::string toString(ViscosityModel v);
std::string toString(BoundaryModel b);
// Every boundary model by its toString name, for the command lines.
std::map<std::string, BoundaryModel> boundaryModelsByName();
std::string toString(ShiftNearSurface s);
// Every treatment of the shift near the surface by its toString name, for the command lines.
std::map<std::string, ShiftNearSurface> shiftNearSurfaceByName();
std::string toString(Integrator i);
// Every integrator by its toString name, for the command lines.
std::map<std::string, Integrator> integratorsByName();
std::string toString(PairPrecision p);
// Every pair precision by its toString name, for the command lines.
std::map<std::string, PairPrecision> pairPrecisionByName();
// The switches' names on the command lines: on, off.
std::map<std::string, bool> onOffByName();

} // namespace sph
