// The time loop of a run.
#include "cases/run/run_case.hpp"

#include "cases/run/progress.hpp"
#include "cases/run/run_checkpoint.hpp"

#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/number_format.hpp"
#include "io/output_lock.hpp"
#include "io/vtu_writer.hpp"
#include "solver/diagnostics.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/health.hpp"
#include "solver/simulation.hpp"

#include <omp.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sph::cases {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

volatile std::sig_atomic_t interruptRequested = 0;

extern "C" void requestInterrupt(int) {
    interruptRequested = 1;
}

// While it lives, SIGINT and SIGTERM ask the time loop to checkpoint and stop after the current step; a
// second signal acts as usual (SA_RESETHAND), so a stuck run can still be killed.
class InterruptGuard {
  public:
    InterruptGuard() {
        interruptRequested = 0;
        struct sigaction action {};
        action.sa_handler = requestInterrupt;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESETHAND;
        sigaction(SIGINT, &action, &oldInt_);
        sigaction(SIGTERM, &action, &oldTerm_);
    }
    ~InterruptGuard() {
        sigaction(SIGINT, &oldInt_, nullptr);
        sigaction(SIGTERM, &oldTerm_, nullptr);
    }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
    bool requested() const { return interruptRequested != 0; }

  private:
    struct sigaction oldInt_ {};
    struct sigaction oldTerm_ {};
};

// Stops the run on a failed health check: the last good state (the start of the failing step) goes into
// the series as its last frame, the failing state into failure_step<N>.vtu beside it.
[[noreturn]] void stopUnhealthy(const Simulation& sim, const HealthReport& h, io::FrameSeries& frames,
                                const std::filesystem::path& outputDir) {
    const ParticleSet& ps = sim.particles();
    ParticleSet good = sim.stepStartState();
    applyEquationOfState(sim.settings().eos, good);
    const double tGood = sim.time() - sim.lastDt();
    frames.write(good, tGood);
    const std::string failure = "failure_step" + std::to_string(sim.stepCount()) + ".vtu";
    io::writeVtu(outputDir / failure, ps, io::defaultOutputFields(), {}, sim.time()); // every field
    const Diagnostics d = computeDiagnostics(good, sim.settings().eos.rho0);
    std::ostringstream msg;
    msg << std::setprecision(6) << "run stopped by the health monitor at t = " << sim.time() << " s, step "
        << sim.stepCount() << ": " << describe(h, sim.settings(), d.maxSpeed)
        << "; last good state (t = " << tGood << " s) is the series' last frame, the failing one " << failure;
    throw std::runtime_error(msg.str());
}

} // namespace

std::string effectiveConfig(const CaseSetup& setup) {
    const SolverSettings& s = setup.settings;
    const auto num = [](double v) { return io::shortestDecimal(v); }; // reads back bit for bit
    std::ostringstream out;
    out << "# sph_omp effective configuration; rerun with: sph_omp --config config.toml\n";
    out << "case = \"" << setup.name << "\"\n";
    out << "resolution = " << num(setup.resolution) << "\n";
    out << "scheme = \"" << toString(setup.scheme) << "\"\n";
    out << "end-time = " << num(setup.endTime) << "\n";
    out << "output-interval = " << num(setup.outputInterval) << "\n";
    out << "alpha = " << num(s.alpha) << "\n";
    out << "boundary-viscosity = " << num(s.boundaryViscosity) << "\n";
    out << "c0 = " << num(s.eos.c0) << "\n";
    out << "cfl = " << num(s.cfl) << "\n";
    out << "integrator = \"" << toString(s.integrator) << "\"\n";
    out << "eps = " << num(s.eps) << "\n";
    out << "xsph-walls = \"" << (s.xsphAgainstWalls ? "on" : "off") << "\"\n";
    out << "filter-interval = " << s.filterInterval << "\n";
    out << "viscosity = \"" << toString(s.viscosity) << "\"\n";
    out << "boundary = \"" << toString(s.boundary) << "\"\n";
    out << "boundary-floor = \"" << (s.boundaryDensityFloor ? "on" : "off") << "\"\n";
    // Every height, the default, is left out, and so is a bound on walls that hold no suction.
    if (std::isfinite(s.wallSuctionTop) && s.wallsHoldSuction())
        out << "suction-top = " << num(s.wallSuctionTop) << "\n";
    out << "density-band = " << num(s.densityBand) << "\n";
    out << "wall-repulsion = " << num(s.wallRepulsion) << "\n";
    out << "shifting = " << num(s.shifting) << "\n";
    out << "shifting-surface = \"" << toString(s.shiftNearSurface) << "\"\n";
    out << "pair-precision = \"" << toString(s.pairPrecision) << "\"\n";
    if (std::isfinite(s.shiftingMaxPressure)) // infinity, the default, is left out
        out << "shifting-max-pressure = " << num(s.shiftingMaxPressure) << "\n";
    out << "density-diffusion = " << num(s.densityDiffusion) << "\n";
    out << "tension-control = \"" << (s.tensionControl ? "on" : "off") << "\"\n";
    if (std::isfinite(s.eos.minPressure)) // no floor, the default, is left out
        out << "cavitation-pressure = " << num(s.eos.minPressure) << "\n";
    for (const auto& [key, value] : setup.configKeys) out << key << " = " << num(value) << "\n";
    for (const auto& [key, word] : setup.configWords) out << key << " = \"" << word << "\"\n";
    out << std::setprecision(6) << "# derived: dx = " << s.dx << " m, h = " << s.h()
        << " m (h/dx = " << s.hOverDx << "), rho0 = " << s.eos.rho0 << " kg/m^3, gamma = " << s.eos.gamma
        << ", c0 / reference speed = " << s.eos.c0 / setup.referenceSpeed << ", gravity ramp "
        << s.gravityRampTime << " s\n";
    out << "# particles = " << setup.particles.size() << ", threads = " << omp_get_max_threads() << "\n";
    for (const std::string& note : setup.notes) out << "# " << note << "\n";
    return out.str();
}

namespace {

// Where this process's wall time went: the step's phases (solver/step_profile.hpp), the health check and
// the probes, the frames, and the rest (checkpoints, the progress line), in % of the process's time.
void logTimeShares(std::ostream& log, const RunSummary& summary) {
    const double total = summary.processSeconds;
    if (total <= 0.0) return;
    const StepProfile& p = summary.profile;
    const double counted = p.total() + summary.monitorSeconds + summary.processOutputSeconds;
    const std::pair<const char*, double> shares[] = {{"rates passes", p.rates},
                                                     {"grid and neighbour list", p.grid},
                                                     {"wall pressure", p.wallPressure},
                                                     {"equation of state", p.derived},
                                                     {"time step", p.timeStep},
                                                     {"integration", p.integration},
                                                     {"shifting", p.shifting},
                                                     {"channel", p.channel},
                                                     {"density filter", p.filter},
                                                     {"health and probes", summary.monitorSeconds},
                                                     {"output", summary.processOutputSeconds},
                                                     {"the rest", std::max(0.0, total - counted)}};
    std::ostringstream line;
    line << "time (this process's " << std::setprecision(4) << total << " s):" << std::fixed
         << std::setprecision(1);
    const char* sep = " ";
    for (const auto& [name, seconds] : shares) {
        if (seconds < 5e-4 * total) continue;
        line << sep << name << " " << 100.0 * seconds / total << "%";
        sep = ", ";
    }
    log << line.str() << "\n";
}

// The summary line; wallBefore >= 0 for a resumed run: the wall time of its earlier processes [s].
void logSummary(std::ostream& log, const RunSummary& summary, double wallBefore) {
    log << "summary: " << summary.particles << " particles, " << summary.steps << " steps, "
        << std::setprecision(4) << summary.wallSeconds << " s wall";
    if (wallBefore >= 0.0) log << " (" << wallBefore << " s before the resume)";
    log << " (" << summary.outputSeconds << " s output), " << std::setprecision(3)
        << summary.particles * static_cast<double>(summary.steps) / summary.wallSeconds
        << " particle-steps/s, " << summary.frames << " frames";
    if (summary.maxFluidOutside > 0)
        log << "; fluid particles outside the domain: up to " << summary.maxFluidOutside
            << " (kept, in the edge cells of the grid)";
    log << "\n";
    logTimeShares(log, summary);
}

// The run's frames and diagnostics, opened fresh (with config.toml and the probes' files) or, resuming,
// where the checkpoint left them (the particles and clock to continue from go into `resumed`).
struct RunOutputs {
    io::FrameSeries frames;
    io::CsvWriter diagnostics;
};

RunOutputs openOutputs(CaseSetup& setup, const std::filesystem::path& outputDir, const std::string& config,
                       bool resume, ResumedRun& resumed) {
    const std::filesystem::path diagnosticsFile = outputDir / "diagnostics.csv";
    const std::vector<std::string> diagnosticsColumns{
        "time_s",   "step", "dt_s", "kinetic_energy_J_per_m", "max_density_deviation", "max_speed_m_per_s",
        "particles"};
    if (!resume) {
        io::writeFileAtomically(outputDir / "config.toml", config);
        for (auto& probe : setup.probes) probe->open(outputDir);
        RunOutputs out{io::FrameSeries(outputDir, setup.name, setup.outputFields, setup.extraFields),
                       io::CsvWriter(diagnosticsFile, diagnosticsColumns)};
        out.frames.clearEarlierRun();
        return out;
    }
    io::CheckpointReader checkpoint(outputDir / "checkpoint.bin");
    resumed = readCheckpoint(checkpoint, config);
    for (auto& probe : setup.probes) probe->resume(outputDir, checkpoint);
    RunOutputs out{io::FrameSeries(outputDir, setup.name, setup.outputFields, setup.extraFields),
                   io::CsvWriter(diagnosticsFile, diagnosticsColumns, resumed.diagnosticsBytes)};
    out.frames.resume(resumed.frameTimes);
    return out;
}

// One run's time loop: steps the simulation to the end time, checks its health after every step,
// samples the probes, writes the frames, the diagnostics and the checkpoints, and on Ctrl-C/SIGTERM
// writes a checkpoint and stops.
class TimeLoop {
  public:
    TimeLoop(CaseSetup& setup, Simulation& sim, RunOutputs& out, const LoopState& loop,
             const std::filesystem::path& outputDir, const std::string& config)
        : setup_(setup), sim_(sim), out_(out), loop_(loop), outputDir_(outputDir), config_(config),
          tolerance_(1e-9 * setup.endTime), dtFloor_(timeStepFloor(setup.settings)) {}

    // Runs to the end time; returns the loop state, its wall time that of the whole run.
    LoopState run(const RunControl& control, std::ostream& log) {
        if (!control.resume) {
            writeOutput();
            loop_.nextOutput = setup_.outputInterval;
        }
        Progress progress(log, setup_.endTime, sim_.time(), sim_.stepCount(), isatty(STDOUT_FILENO) != 0);
        const InterruptGuard interrupts;
        while (!finished()) {
            step();
            const bool last = finished();
            const bool interrupted = interrupts.requested() || sim_.stepCount() == control.interruptAfterStep;
            if (!last && (interrupted || (control.checkpointInterval > 0 &&
                                          secondsSince(lastCheckpoint_) >= control.checkpointInterval)))
                saveCheckpoint();
            if (!last && interrupted) {
                progress.done();
                std::ostringstream msg;
                msg << std::setprecision(6) << "run interrupted at t = " << sim_.time() << " s, step "
                    << sim_.stepCount() << ": its state is in " << checkpointFile().string()
                    << "; continue it with: sph_omp --resume " << outputDir_.string();
                throw RunInterrupted(msg.str());
            }
            progress.update(sim_.time(), sim_.stepCount(), secondsSince(start_), last);
        }
        progress.done();
        LoopState end = loop_;
        end.wallSeconds += secondsSince(start_);
        return end;
    }

    // Wall time this process spent in the health check and the probes after each step [s].
    double monitorSeconds() const { return monitorSeconds_; }

  private:
    bool finished() const { return sim_.time() >= setup_.endTime - tolerance_; }
    std::filesystem::path checkpointFile() const { return outputDir_ / "checkpoint.bin"; }

    // One step, its health check, the probes and, when due (or at the end), a frame.
    void step() {
        sim_.step();
        const auto monitorStart = Clock::now();
        const HealthReport health = checkHealth(sim_.particles(), setup_.settings, sim_.lastDt(), dtFloor_,
                                                setup_.bodyInterior, sim_.time());
        if (!health.ok()) stopUnhealthy(sim_, health, out_.frames, outputDir_);
        loop_.maxFluidOutside = std::max(loop_.maxFluidOutside, health.fluidOutside);
        for (auto& probe : setup_.probes) probe->sample(sim_);
        monitorSeconds_ += secondsSince(monitorStart);
        if (sim_.time() >= loop_.nextOutput - tolerance_ || finished()) {
            writeOutput();
            while (loop_.nextOutput <= sim_.time() + tolerance_) loop_.nextOutput += setup_.outputInterval;
        }
    }

    void writeOutput() {
        const Diagnostics d = computeDiagnostics(sim_.particles(), setup_.settings.eos.rho0);
        const auto t0 = Clock::now();
        out_.frames.write(sim_.particles(), sim_.time());
        loop_.outputSeconds += secondsSince(t0);
        out_.diagnostics.writeRow({sim_.time(), static_cast<double>(sim_.stepCount()), sim_.lastDt(),
                                   d.kineticEnergy, d.maxDensityDeviation, d.maxSpeed,
                                   static_cast<double>(d.particleCount)});
    }

    void saveCheckpoint() {
        LoopState now = loop_;
        now.wallSeconds += secondsSince(start_);
        writeCheckpoint(checkpointFile(), config_, sim_, now, out_.frames, out_.diagnostics, setup_.probes);
        lastCheckpoint_ = Clock::now();
    }

    CaseSetup& setup_;
    Simulation& sim_;
    RunOutputs& out_;
    LoopState loop_;
    const std::filesystem::path& outputDir_;
    const std::string& config_;
    const double tolerance_;
    const double dtFloor_;
    const Clock::time_point start_ = Clock::now();
    Clock::time_point lastCheckpoint_ = start_;
    double monitorSeconds_ = 0.0;
};

void logStart(std::ostream& log, const CaseSetup& setup, const Simulation& sim,
              const std::filesystem::path& outputDir, const LoopState* resumed) {
    log << "sph_omp: case " << setup.name << ", " << sim.particles().size()
        << " particles, dx = " << setup.settings.dx << " m, c0 = " << setup.settings.eos.c0
        << " m/s, end time " << setup.endTime << " s, " << omp_get_max_threads() << " threads, output "
        << outputDir.string() << "\n";
    if (resumed)
        log << "resuming from " << (outputDir / "checkpoint.bin").string() << " at t = " << sim.time()
            << " s, step " << sim.stepCount() << " (" << resumed->wallSeconds << " s of wall time before)\n";
    log << std::flush;
}

} // namespace

RunSummary runCase(CaseSetup& setup, const std::filesystem::path& outputDir, std::ostream& log,
                   const RunControl& control) {
    const std::string config = effectiveConfig(setup);
    if (!control.resume) io::prepareOutputFolder(outputDir);
    const io::OutputLock lock(outputDir); // held until the run ends; a second run into outputDir is refused
    ResumedRun resumed;
    RunOutputs outputs = openOutputs(setup, outputDir, config, control.resume, resumed);
    if (control.resume && setup.channel)
        setup.channel->resumeStream(resumed.streamCorrection, resumed.clock.time);
    Simulation sim(control.resume ? std::move(resumed.particles) : std::move(setup.particles), setup.settings,
                   setup.motion, resumed.clock, setup.channel);
    logStart(log, setup, sim, outputDir, control.resume ? &resumed.loop : nullptr);
    const StepProfile before = sim.profile(); // the set-up's grid is not the loop's
    TimeLoop loop(setup, sim, outputs, resumed.loop, outputDir, config);
    const LoopState end = loop.run(control, log);
    std::error_code ec;
    std::filesystem::remove(outputDir / "checkpoint.bin", ec); // the run is complete: nothing to resume

    RunSummary summary;
    summary.particles = sim.particles().size();
    summary.steps = sim.stepCount();
    summary.frames = outputs.frames.framesWritten();
    summary.simulatedTime = sim.time();
    summary.wallSeconds = end.wallSeconds;
    summary.outputSeconds = end.outputSeconds;
    summary.maxFluidOutside = end.maxFluidOutside;
    summary.profile = sim.profile().since(before);
    summary.monitorSeconds = loop.monitorSeconds();
    summary.processSeconds = end.wallSeconds - resumed.loop.wallSeconds;
    summary.processOutputSeconds = end.outputSeconds - resumed.loop.outputSeconds;
    std::ostringstream lines;
    for (auto& probe : setup.probes) probe->finish(sim, lines);
    logSummary(log, summary, control.resume ? resumed.loop.wallSeconds : -1.0);
    log << lines.str() << "output: " << outputs.frames.pvdPath().string() << "\n";
    return summary;
}

} // namespace sph::cases
