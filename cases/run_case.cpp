// The time loop of a run.
#include "cases/run_case.hpp"

#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/vtu_writer.hpp"
#include "solver/diagnostics.hpp"
#include "solver/equation_of_state.hpp"
#include "solver/health.hpp"
#include "solver/simulation.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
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

// One progress line: rewritten in place on a terminal, plain lines every 10% otherwise.
class Progress {
  public:
    Progress(std::ostream& out, double endTime) : out_(out), endTime_(endTime), tty_(isatty(STDOUT_FILENO)) {}
    void update(double t, long steps, double wall, bool force = false) {
        const double fraction = endTime_ > 0 ? std::min(1.0, t / endTime_) : 1.0;
        if (tty_) {
            if (!force && wall - lastWall_ < 0.5) return;
        } else if (!force && fraction < nextFraction_) {
            return;
        }
        lastWall_ = wall;
        while (nextFraction_ <= fraction) nextFraction_ += 0.1;
        const double rate = wall > 0 ? steps / wall : 0.0;
        const double eta = fraction > 0 ? wall * (1.0 - fraction) / fraction : 0.0;
        std::ostringstream line;
        line << std::fixed << std::setprecision(4) << "t = " << t << " s  " << std::setprecision(1)
             << 100.0 * fraction << "%  step " << steps << "  " << rate << " steps/s  ETA "
             << std::setprecision(0) << eta << " s";
        if (tty_)
            out_ << "\r" << line.str() << "    " << std::flush;
        else
            out_ << line.str() << "\n" << std::flush;
    }
    void done() {
        if (tty_) out_ << "\n";
    }

  private:
    std::ostream& out_;
    double endTime_;
    bool tty_;
    double lastWall_ = -1.0;
    double nextFraction_ = 0.0;
};

// Stops the run on a failed health check: the last good state (the start of the failing step) goes into
// the series as its last frame, the failing state into failure_step<N>.vtu beside it.
[[noreturn]] void stopUnhealthy(const Simulation& sim, const HealthReport& h, io::FrameSeries& frames,
                                const std::filesystem::path& outputDir) {
    const ParticleSet& ps = sim.particles();
    ParticleSet good = ps;
    good.r = ps.rStart;
    good.v = ps.vStart;
    good.rho = ps.rhoStart;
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
    std::ostringstream out;
    out << std::setprecision(17); // the keys read back bit for bit
    out << "# sph_omp effective configuration; rerun with: sph_omp --config config.toml\n";
    out << "case = \"" << setup.name << "\"\n";
    out << "resolution = " << setup.resolution << "\n";
    out << "end-time = " << setup.endTime << "\n";
    out << "output-interval = " << setup.outputInterval << "\n";
    out << "alpha = " << s.alpha << "\n";
    out << "boundary-viscosity = " << s.boundaryViscosity << "\n";
    out << "c0 = " << s.eos.c0 << "\n";
    out << "cfl = " << s.cfl << "\n";
    out << "eps = " << s.eps << "\n";
    out << "filter-interval = " << s.filterInterval << "\n";
    out << "viscosity = \"" << toString(s.viscosity) << "\"\n";
    out << "boundary = \"" << toString(s.boundary) << "\"\n";
    out << "boundary-floor = \"" << (s.boundaryDensityFloor ? "on" : "off") << "\"\n";
    out << "density-band = " << s.densityBand << "\n";
    for (const auto& [key, value] : setup.configKeys) out << key << " = " << value << "\n";
    out << std::setprecision(6) << "# derived: dx = " << s.dx << " m, h = " << s.h()
        << " m (h/dx = " << s.hOverDx << "), rho0 = " << s.eos.rho0 << " kg/m^3, gamma = " << s.eos.gamma
        << ", c0 / reference speed = " << s.eos.c0 / setup.referenceSpeed << ", gravity ramp "
        << s.gravityRampTime << " s\n";
    out << "# particles = " << setup.particles.size() << ", threads = " << omp_get_max_threads() << "\n";
    for (const std::string& note : setup.notes) out << "# " << note << "\n";
    return out.str();
}

RunSummary runCase(CaseSetup& setup, const std::filesystem::path& outputDir, std::ostream& log) {
    io::prepareOutputFolder(outputDir);
    io::writeFileAtomically(outputDir / "config.toml", effectiveConfig(setup));
    io::FrameSeries frames(outputDir, setup.name, setup.outputFields, setup.extraFields);
    io::CsvWriter diagnostics(outputDir / "diagnostics.csv",
                              {"time_s", "step", "dt_s", "kinetic_energy_J_per_m", "max_density_deviation",
                               "max_speed_m_per_s", "particles"});
    for (auto& probe : setup.probes) probe->open(outputDir);

    Simulation sim(std::move(setup.particles), setup.settings, setup.motion);
    RunSummary summary;
    summary.particles = sim.particles().size();
    log << "sph_omp: case " << setup.name << ", " << summary.particles
        << " particles, dx = " << setup.settings.dx << " m, c0 = " << setup.settings.eos.c0
        << " m/s, end time " << setup.endTime << " s, " << omp_get_max_threads() << " threads, output "
        << outputDir.string() << "\n";

    const auto start = Clock::now();
    auto writeOutput = [&] {
        const Diagnostics d = computeDiagnostics(sim.particles(), setup.settings.eos.rho0);
        const auto t0 = Clock::now();
        frames.write(sim.particles(), sim.time());
        summary.outputSeconds += secondsSince(t0);
        diagnostics.writeRow({sim.time(), static_cast<double>(sim.stepCount()), sim.lastDt(), d.kineticEnergy,
                              d.maxDensityDeviation, d.maxSpeed, static_cast<double>(d.particleCount)});
    };
    writeOutput();
    Progress progress(log, setup.endTime);
    double nextOutput = setup.outputInterval;
    const double tolerance = 1e-9 * setup.endTime;
    const double dtFloor = timeStepFloor(setup.settings);
    while (sim.time() < setup.endTime - tolerance) {
        sim.step();
        const HealthReport health = checkHealth(sim.particles(), setup.settings, sim.lastDt(), dtFloor,
                                                setup.bodyInterior, sim.time());
        if (!health.ok()) stopUnhealthy(sim, health, frames, outputDir);
        summary.maxFluidOutside = std::max(summary.maxFluidOutside, health.fluidOutside);
        for (auto& probe : setup.probes) probe->sample(sim);
        const bool last = sim.time() >= setup.endTime - tolerance;
        if (sim.time() >= nextOutput - tolerance || last) {
            writeOutput();
            while (nextOutput <= sim.time() + tolerance) nextOutput += setup.outputInterval;
        }
        progress.update(sim.time(), sim.stepCount(), secondsSince(start), last);
    }
    progress.done();
    summary.steps = sim.stepCount();
    summary.frames = frames.framesWritten();
    summary.simulatedTime = sim.time();
    summary.wallSeconds = secondsSince(start);

    std::ostringstream lines;
    for (auto& probe : setup.probes) probe->finish(sim, lines);
    log << "summary: " << summary.particles << " particles, " << summary.steps << " steps, "
        << std::setprecision(4) << summary.wallSeconds << " s wall (" << summary.outputSeconds
        << " s output), " << std::setprecision(3)
        << summary.particles * static_cast<double>(summary.steps) / summary.wallSeconds
        << " particle-steps/s, " << summary.frames << " frames";
    if (summary.maxFluidOutside > 0)
        log << "; fluid particles outside the domain: up to " << summary.maxFluidOutside
            << " (kept, in the edge cells of the grid)";
    log << "\n" << lines.str() << "output: " << frames.pvdPath().string() << "\n";
    return summary;
}

} // namespace sph::cases
