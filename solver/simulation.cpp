// The step recipe: grid, rates, predictor, rates, corrector (or one Verlet update), shifting, filter,
// equation of state.
#include "solver/simulation.hpp"

#include "solver/mls_filter.hpp"
#include "solver/particle_shifting.hpp"
#include "solver/tension_control.hpp"
#include "solver/time_step.hpp"
#include "solver/wall_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {
namespace {

// Padding of the grid cells beyond the kernel support, in units of h.
constexpr Real kSkinOverH = 0.1;

// The Verlet integrator's plain Euler step every this many steps, which keeps the two interleaved
// sequences of its steps together (DualSPHysics' VerletSteps).
constexpr long kVerletEulerInterval = 40;

} // namespace

Simulation::Simulation(ParticleSet particles, const SolverSettings& settings,
                       std::optional<PrescribedMotion> motion, SimulationClock clock,
                       std::optional<OpenChannel> channel)
    : ps_(std::move(particles)), settings_(settings), motion_(std::move(motion)),
      channel_(std::move(channel)), kernel_(settings.h()),
      rates_(selectRatesFunction(settings, ps_.anyWallSlides())), skin_(kSkinOverH * settings.h()),
      slipReach_(ps_.anyWallSlides() ? 0.5 * settings.dx : 0.0), time_(clock.time), dt_(clock.dt),
      steps_(clock.steps) {
    params_.h = settings.h();
    params_.eta2 = 0.01 * params_.h * params_.h;
    params_.alpha = settings.alpha;
    params_.alphaBoundary = settings.alpha * settings.boundaryViscosity;
    params_.eps = settings.eps;
    params_.repulsionD = settings.wallRepulsion;
    params_.repulsionR0sq = kWallRepulsionRange * kWallRepulsionRange * settings.dx * settings.dx;
    params_.diffusion = 2.0 * settings.densityDiffusion * params_.h * settings.eos.c0;
    params_.slipHalfLength = 0.5 * settings.dx;
    rebuildGrid(false);
    updateDerived(time_);
}

Vec Simulation::gravityAt(Real t) const {
    const Real T = settings_.gravityRampTime;
    const Vec frame = channel_ ? channel_->frameForce(t) : Vec::Zero();
    if (T <= 0.0 || t >= T) return settings_.gravity + frame;
    return 0.5 * (1.0 - std::cos(M_PI * std::max(t, 0.0) / T)) * settings_.gravity + frame;
}

void Simulation::rebuildGrid(bool carryStepStart, const std::vector<int>* keep) {
    const PhaseTimer timer(profile_.grid);
    const Real cellSize = kernel_.radius() + skin_ + slipReach_;
    if (keep) {
        grid_.build(ps_.r, cellSize, settings_.domain, *keep);
    } else {
        grid_.build(ps_.r, cellSize, settings_.domain);
    }
    ps_.reorder(grid_.permutation(), carryStepStart);
    // The list's pairs reach the padded support, so it stays valid as long as the grid does.
    if (settings_.pairLoop == PairLoop::Symmetric) {
        slides_.clear();
        if (slipReach_ > 0.0) {
            slides_.resize(ps_.size());
            for (int a = 0; a < ps_.size(); ++a) slides_[a] = ps_.slip[a].x != 0.0f || ps_.slip[a].y != 0.0f;
        }
        halfList_.build(ps_.r, grid_, kernel_.radius() + skin_, slides_,
                        kernel_.radius() + slipReach_ + skin_);
    }
    // A build at a step's start is followed by saveStepStart, whose rStart holds its positions.
    builtInsideStep_ = carryStepStart;
    if (carryStepStart) rAtBuild_ = ps_.r;
    ++gridBuilds_;
}

void Simulation::ensureGrid() {
    const int n = ps_.size();
    const std::vector<Vec>& built = builtInsideStep_ ? rAtBuild_ : ps_.rStart;
    Real maxMove2 = 0.0;
    {
        const PhaseTimer timer(profile_.grid);
#pragma omp parallel for schedule(static) reduction(max : maxMove2)
        for (int a = 0; a < n; ++a) maxMove2 = std::max(maxMove2, (ps_.r[a] - built[a]).squaredNorm());
    }
    // Two particles approaching each other each by maxMove must stay within one padded cell.
    if (2.0 * std::sqrt(maxMove2) > skin_) rebuildGrid(true);
}

void Simulation::applyBoundaryVelocity(Real t) {
    if (motion_) applyBodyVelocity(*motion_, t, ps_);
    if (channel_) channel_->applyBoundaryVelocity(ps_, t);
}

void Simulation::updateDerived(Real t) {
    const PhaseTimer timer(profile_.derived);
    applyBoundaryVelocity(t);
    applyEquationOfState(settings_.eos, ps_);
}

void Simulation::evaluateRates(Real t) {
    params_.gravity = gravityAt(t);
    params_.hydrostatic = settings_.eos.rho0 / (settings_.eos.c0 * settings_.eos.c0) * params_.gravity;
    // The moving boundary's acceleration: the body's, or the channel's belt's, which runs with the stream.
    const Vec bodyAcceleration = motion_    ? motion_->acceleration(t)
                                 : channel_ ? channel_->frameForce(t)
                                            : Vec::Zero();
    if (settings_.boundary == BoundaryModel::PressureExtrapolation) {
        const PhaseTimer timer(profile_.wallPressure);
        const Real pMin = settings_.boundaryDensityFloor ? 0.0 : -std::numeric_limits<Real>::infinity();
        extrapolateWallPressure(ps_, grid_, kernel_, settings_.eos, params_.gravity, bodyAcceleration, pMin,
                                settings_.wallSuctionTop);
    } else if (settings_.boundary == BoundaryModel::Combined) {
        const PhaseTimer timer(profile_.wallPressure);
        raiseWallPressureToExtrapolated(ps_, grid_, kernel_, settings_.eos, params_.gravity,
                                        bodyAcceleration);
    }
    if (settings_.tensionControl) {
        const PhaseTimer timer(profile_.rates);
        markBulk(ps_, grid_, kernel_);
    }
    const PhaseTimer timer(profile_.rates);
    rates_(ps_, NeighborSearch{grid_, halfList_}, kernel_, params_, ratesScratch_);
    if (settings_.measureForceOn) {
        force_ = Vec::Zero();
        for (int a = 0; a < ps_.size(); ++a) // in index order: the same sum at any thread count
            if (ps_.type[a] == *settings_.measureForceOn) force_ += ps_.m[a] * ps_.dvdt[a];
    }
    ++profile_.rateEvaluations;
}

ParticleSet Simulation::stepStartState() const {
    ParticleSet s = ps_;
    s.r = ps_.rStart;
    const bool verlet = settings_.integrator == Integrator::Verlet;
    s.v = verlet ? ps_.vPrevious : ps_.vStart;
    s.rho = verlet ? ps_.rhoPrevious : ps_.rhoStart;
    return s;
}

void Simulation::saveStepStart() {
    const PhaseTimer timer(profile_.integration);
    ps_.rStart = ps_.r;
    // Verlet's step start of v and rho is its history once the step is taken (advanceVerlet): it keeps no
    // copy of its own (24 bytes per particle).
    if (settings_.integrator == Integrator::Verlet) {
        if (!ps_.vStart.empty()) std::vector<Vec>().swap(ps_.vStart);
        if (!ps_.rhoStart.empty()) std::vector<Real>().swap(ps_.rhoStart);
        return;
    }
    ps_.vStart = ps_.v;
    ps_.rhoStart = ps_.rho;
}

void Simulation::advance(Real dt) {
    const PhaseTimer timer(profile_.integration);
    const int n = ps_.size();
    const bool dynamic = hasContinuity(settings_.boundary);
    const Real rhoFloor = dynamic && settings_.boundaryDensityFloor ? settings_.eos.rho0 : 0.0;
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        ps_.r[a] = ps_.rStart[a] + dt * ps_.drdt[a];
        if (ps_.isFluid(a)) {
            ps_.rho[a] = ps_.rhoStart[a] + dt * ps_.drhodt[a];
            ps_.v[a] = ps_.vStart[a] + dt * ps_.dvdt[a];
        } else if (dynamic && ps_.isWallOrBody(a)) {
            ps_.rho[a] = std::max(ps_.rhoStart[a] + dt * ps_.drhodt[a], rhoFloor);
        } // else: a buffer's density is fixed; the extrapolated wall keeps its latest extrapolation's
    }
}

void Simulation::advanceVerlet(Real dt) {
    const PhaseTimer timer(profile_.integration);
    const int n = ps_.size();
    const bool dynamic = hasContinuity(settings_.boundary);
    const Real rhoFloor = dynamic && settings_.boundaryDensityFloor ? settings_.eos.rho0 : 0.0;
    const bool afterFilter = settings_.filterInterval > 0 && steps_ % settings_.filterInterval == 0;
    const bool euler = ps_.vPrevious.empty() || steps_ % kVerletEulerInterval == 0 || afterFilter;
    ps_.vPrevious.resize(n);
    ps_.rhoPrevious.resize(n);
    const Real span = euler ? dt : 2.0 * dt; // from phi^n, or from phi^{n-1}
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        const Vec vFrom = euler ? ps_.v[a] : ps_.vPrevious[a];
        const Real rhoFrom = euler ? ps_.rho[a] : ps_.rhoPrevious[a];
        ps_.vPrevious[a] = ps_.v[a];
        ps_.rhoPrevious[a] = ps_.rho[a];
        if (ps_.isFluid(a)) {
            ps_.r[a] += dt * ps_.drdt[a] + (0.5 * dt * dt) * ps_.dvdt[a];
            ps_.v[a] = vFrom + span * ps_.dvdt[a];
            ps_.rho[a] = rhoFrom + span * ps_.drhodt[a];
            continue;
        }
        ps_.r[a] += dt * ps_.v[a]; // the prescribed velocity at the step's middle
        if (dynamic && ps_.isWallOrBody(a)) ps_.rho[a] = std::max(rhoFrom + span * ps_.drhodt[a], rhoFloor);
    }
}

void Simulation::step() {
    bool dropping = false;
    if (channel_) {
        const PhaseTimer timer(profile_.channel);
        dropping = channel_->exchange(ps_, time_, kept_);
    }
    rebuildGrid(false, dropping ? &kept_ : nullptr); // the particles that left the channel dropped
    updateDerived(time_);
    const bool verlet = settings_.integrator == Integrator::Verlet;
    saveStepStart(); // Verlet's too: the health monitor's last good state is the step's start

    evaluateRates(time_);
    Real dt;
    {
        const PhaseTimer timer(profile_.timeStep);
        dt = computeTimeStep(ps_, kernel_.h(), settings_.eos.c0, settings_.cfl);
    }
    if (verlet) {
        {
            const PhaseTimer timer(profile_.derived);
            applyBoundaryVelocity(time_ + 0.5 * dt);
        }
        advanceVerlet(dt);
    } else {
        advance(0.5 * dt);
        ensureGrid();
        updateDerived(time_ + 0.5 * dt);
        evaluateRates(time_ + 0.5 * dt);
        advance(dt);
    }
    if (channel_) {
        const PhaseTimer timer(profile_.channel);
        channel_->damp(ps_, time_ + dt, dt);
        channel_->finishStep(time_ + dt);
    }
    if (settings_.shifting > 0.0) {
        ensureGrid();
        const PhaseTimer timer(profile_.shifting);
        shiftParticles(ps_, grid_, kernel_.radius(), settings_.shifting, kernel_.h(),
                       settings_.shiftNearSurface, settings_.shiftingMaxPressure);
    }

    time_ += dt;
    dt_ = dt;
    ++steps_;
    if (settings_.filterInterval > 0 && steps_ % settings_.filterInterval == 0) {
        ensureGrid();
        const PhaseTimer timer(profile_.filter);
        filterDensityMls(ps_, grid_, kernel_);
    }
    updateDerived(time_);
}

} // namespace sph
