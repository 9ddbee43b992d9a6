// The time loop's state and the predictor-corrector step recipe.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "neighbors/half_list.hpp"
#include "solver/boundary_motion.hpp"
#include "solver/kernel.hpp"
#include "solver/open_channel.hpp"
#include "solver/particles.hpp"
#include "solver/scheme.hpp"
#include "solver/settings.hpp"
#include "solver/step_profile.hpp"

#include <optional>
#include <vector>

namespace sph {

// Where a run is in time: a fresh run starts at zero; a resumed one at its checkpoint's.
struct SimulationClock {
    Real time = 0.0; // [s]
    Real dt = 0.0;   // the last step's [s]
    long steps = 0;
};

class Simulation {
  public:
    Simulation(ParticleSet particles, const SolverSettings& settings,
               std::optional<PrescribedMotion> motion = std::nullopt, SimulationClock clock = {},
               std::optional<OpenChannel> channel = std::nullopt);

    // Advances one time step (paper eqs. 13-15, the SPHysics predictor-corrector):
    //  1. rebuild the cell grid and reorder every field; save the state at t^n;
    //  2. rates at t^n; dt from them (Monaghan & Kos); predictor phi^{n+1/2} = phi^n + dt/2 rate^n;
    //  3. rates at t^{n+1/2}; phi^{n+1} = 2 (phi^n + dt/2 rate^{n+1/2}) - phi^n = phi^n + dt rate^{n+1/2};
    //  4. every filterInterval steps the MLS density filter; the EOS gives P^{n+1}.
    // With settings.integrator Verlet steps 2-3 are one rates evaluation at t^n and advanceVerlet (below):
    // one evaluation a step instead of two, at the price of the paper's scheme (DualSPHysics' Verlet).
    // Fluid particles take all three updates; boundary particles take density (dynamic boundary; with the
    // extrapolated wall pressure its pass sets their pressure before each rates pass), and positions from
    // their prescribed velocity (walls: zero). The grid's cells are padded by a skin, and it is
    // rebuilt inside the step only when particles have moved more than half the skin.
    // In an open channel (solver/open_channel.hpp) particles enter and leave at the step's start, buffer
    // particles move at the inflow's or outflow's velocity with their density fixed, and the damping zone
    // relaxes the fluid's velocity after the corrector; the belt (the Body particles) runs with the stream.
    void step();

    const ParticleSet& particles() const { return ps_; }
    // The particles as they were at the start of the last step (a failing step's last good state): the
    // positions from the step-start copy, v and rho from the predictor-corrector's copies or, with
    // Verlet, from its history (the walls' v there is the prescribed one at the step's middle).
    ParticleSet stepStartState() const;
    ParticleSet& particles() { return ps_; }
    const SolverSettings& settings() const { return settings_; }
    const CubicSplineKernel& kernel() const { return kernel_; }
    const std::optional<OpenChannel>& channel() const { return channel_; }
    const neighbors::CellGrid& grid() const { return grid_; }
    Real time() const { return time_; }
    Real lastDt() const { return dt_; }
    long stepCount() const { return steps_; }
    SimulationClock clock() const { return {time_, dt_, steps_}; }
    long gridBuilds() const { return gridBuilds_; }
    // Seconds per phase of the steps so far (and of evaluateRates calls).
    const StepProfile& profile() const { return profile_; }

    // The body force per unit mass at time t: gravity with the settings' ramp, plus an open channel's
    // frame force.
    Vec gravityAt(Real t) const;
    // Rates of the current state at the current time (used by the first step and by tests).
    void evaluateRates(Real t);
    // The force of their neighbours on the particles of settings().measureForceOn in the last rates
    // evaluation [N/m]: the sum of their m dvdt, for walls and bodies the symmetric pass's reactions
    // (zero in the gather pass, and when nothing is measured).
    Vec forceOn() const { return force_; }

  private:
    // Builds the grid and gathers every field into its order; with `keep`, over those particles only (the
    // others are dropped in the same gather).
    void rebuildGrid(bool carryStepStart, const std::vector<int>* keep = nullptr);
    void ensureGrid();
    void saveStepStart();
    void advance(Real dt); // phi = phi_start + dt * rate
    // Verlet: v^{n+1} = v^{n-1} + 2 dt dvdt^n, rho likewise, r^{n+1} = r^n + dt drdt^n + dt^2 dvdt^n / 2
    // for the fluid; from v^n and rho^n over dt (Euler) on the first step, every kVerletEulerInterval
    // steps and after a density filter. Boundary particles move with their velocity (set to the step's
    // middle) and take the density rate. The state of t^n becomes the history (ps.vPrevious, rhoPrevious).
    void advanceVerlet(Real dt);
    void applyBoundaryVelocity(Real t); // the body's and the channel's prescribed velocities at t
    void updateDerived(Real t);

    ParticleSet ps_;
    SolverSettings settings_;
    std::optional<PrescribedMotion> motion_;
    std::optional<OpenChannel> channel_;
    CubicSplineKernel kernel_;
    RatesFunction rates_;
    RatesScratch ratesScratch_;
    RateParams params_;
    neighbors::CellGrid grid_;
    neighbors::HalfNeighborList halfList_; // each pair once, built with the grid (symmetric pass only)
    std::vector<int> kept_; // the particles an open channel's exchange keeps when it drops some
    // Positions when the grid was last built inside a step (a step's own build is at its start, whose
    // positions rStart keeps: 16 bytes per particle spared while no build falls inside a step).
    std::vector<Vec> rAtBuild_;
    bool builtInsideStep_ = false;
    Real skin_;
    // How much farther than the support a sliding wall particle's pairs reach: half its segment, dx / 2
    // (solver/wall_slip.hpp: a segment within the support of a particle beyond it still counts); 0 when
    // no wall slides.
    Real slipReach_;
    std::vector<unsigned char> slides_; // per particle: a sliding wall (the list's far points)
    Real time_ = 0.0;
    Real dt_ = 0.0;
    long steps_ = 0;
    long gridBuilds_ = 0;
    Vec force_ = Vec::Zero(); // on the particles of settings_.measureForceOn, at the last rates
    StepProfile profile_;
};

} // namespace sph
