// Writing and reading a run's checkpoint.
#include "cases/run/run_checkpoint.hpp"

#include <sstream>
#include <stdexcept>

namespace sph::cases {
namespace {

// The option lines of an effective configuration (its comments, the thread count among them, left out).
std::vector<std::string> optionLines(const std::string& config) {
    std::vector<std::string> lines;
    std::istringstream in(config);
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#') lines.push_back(line);
    return lines;
}

void checkSameOptions(const std::string& saved, const std::string& config) {
    const std::vector<std::string> a = optionLines(saved);
    const std::vector<std::string> b = optionLines(config);
    for (size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
        const std::string was = k < a.size() ? a[k] : "(nothing)";
        const std::string now = k < b.size() ? b[k] : "(nothing)";
        if (was != now)
            throw std::invalid_argument("the checkpoint was written by a run with other options: '" + was +
                                        "' there, '" + now + "' now");
    }
}

} // namespace

void writeCheckpoint(const std::filesystem::path& file, const std::string& config, const Simulation& sim,
                     const LoopState& loop, const io::FrameSeries& frames, io::CsvWriter& diagnostics,
                     const std::vector<std::unique_ptr<Probe>>& probes) {
    io::CheckpointWriter out;
    out.put(config);
    const ParticleSet& ps = sim.particles();
    out.put<std::int64_t>(ps.size());
    ParticleSet::forEachField(ps, [&](std::string_view name, FieldRole role, const auto& field) {
        if (role == FieldRole::StepStart || role == FieldRole::Scratch) return; // the others: empty if unused
        out.put(std::string(name));
        out.put(field);
    });
    const SimulationClock clock = sim.clock();
    out.put(std::string("clock"));
    out.put(clock.time);
    out.put(clock.dt);
    out.put(clock.steps);
    out.put(std::string("stream"));
    out.put(sim.channel() ? sim.channel()->streamCorrection() : Real(0.0));
    out.put(loop);
    out.put(frames.frameTimes());
    out.put(diagnostics.bytes());
    for (const auto& probe : probes) probe->save(out);
    out.save(file);
}

ResumedRun readCheckpoint(io::CheckpointReader& in, const std::string& config) {
    checkSameOptions(in.getString(), config);
    ResumedRun run;
    const auto n = in.get<std::int64_t>();
    ParticleSet::forEachField(run.particles, [&](std::string_view name, FieldRole role, auto& field) {
        if (role != FieldRole::StepStart && role != FieldRole::Scratch) {
            in.expect(std::string(name));
            in.get(field);
            if (static_cast<std::int64_t>(field.size()) != n && !(role != FieldRole::State && field.empty()))
                throw std::runtime_error("checkpoint '" + in.path().string() + "' is broken: field " +
                                         std::string(name) + " has " + std::to_string(field.size()) +
                                         " values for " + std::to_string(n) + " particles");
        }
    });
    run.particles.resize(static_cast<int>(n)); // the other fields, zero
    in.expect("clock");
    run.clock.time = in.get<Real>();
    run.clock.dt = in.get<Real>();
    run.clock.steps = in.get<long>();
    in.expect("stream");
    run.streamCorrection = in.get<Real>();
    run.loop = in.get<LoopState>();
    in.get(run.frameTimes);
    run.diagnosticsBytes = in.get<std::uintmax_t>();
    return run;
}

} // namespace sph::cases
