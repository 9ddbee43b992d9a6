// Wall-clock seconds spent in each phase of the step, summed over the steps of a run.
#pragma once

#include <chrono>

namespace sph {

struct StepProfile {
    double grid = 0.0;         // cell grid build and reorder of every field (step start and in-step)
    double derived = 0.0;      // equation of state and body velocity
    double wallPressure = 0.0; // extrapolated wall pressure pass (0 with the dynamic boundary)
    double rates = 0.0;        // the fused neighbour pass: continuity, momentum, XSPH, signal speed
    double timeStep = 0.0;     // Monaghan & Kos time step
    double integration = 0.0;  // copy of the step-start state, predictor and corrector updates
    double shifting = 0.0;     // particle shifting (its free-surface test and the shift)
    double channel = 0.0;      // an open channel's exchange of particles, damping and stream hold
    double filter = 0.0;       // MLS density filter
    long rateEvaluations = 0;  // rates passes (two per step; one with Verlet)

    // The seconds spent since `start`, an earlier copy of this profile.
    StepProfile since(const StepProfile& start) const {
        return {grid - start.grid,
                derived - start.derived,
                wallPressure - start.wallPressure,
                rates - start.rates,
                timeStep - start.timeStep,
                integration - start.integration,
                shifting - start.shifting,
                channel - start.channel,
                filter - start.filter,
                rateEvaluations - start.rateEvaluations};
    }

    double total() const {
        return grid + derived + wallPressure + rates + timeStep + integration + shifting + channel + filter;
    }
};

// Adds the seconds from its construction to its destruction to one phase of a StepProfile.
class PhaseTimer {
  public:
    explicit PhaseTimer(double& phase) : phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~PhaseTimer() {
        phase_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;

  private:
    double& phase_;
    std::chrono::steady_clock::time_point start_;
};

} // namespace sph
