// A run's checkpoint: everything the time loop needs to continue it, bit for bit, in a new process.
#pragma once

#include "cases/case.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/vtu_writer.hpp"
#include "solver/simulation.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace sph::cases {

// The time loop's own state besides the simulation's.
struct LoopState {
    double nextOutput = 0.0;    // simulated time of the next frame [s]
    double outputSeconds = 0.0; // wall time spent writing frames so far [s]
    int maxFluidOutside = 0;    // most fluid particles outside the domain after a step so far
    double wallSeconds = 0.0;   // wall time of the run so far, earlier processes included [s]
};

// What a checkpoint gives back, up to the probes' sections (which the probes read themselves).
struct ResumedRun {
    ParticleSet particles;
    SimulationClock clock;
    Real streamCorrection = 0.0; // an open channel's stream hold's correction (solver/open_channel.hpp) [m/s]
    LoopState loop;
    std::vector<double> frameTimes;
    std::uintmax_t diagnosticsBytes = 0;
};

// Writes outputDir/checkpoint.bin (through a temporary and a rename): the effective configuration, the
// particles' state fields, the clock, an open channel's stream correction (0 without one), the loop
// state, the frames so far, the size of diagnostics.csv and each probe's section.
void writeCheckpoint(const std::filesystem::path& file, const std::string& config, const Simulation& sim,
                     const LoopState& loop, const io::FrameSeries& frames, io::CsvWriter& diagnostics,
                     const std::vector<std::unique_ptr<Probe>>& probes);

// Reads a checkpoint up to the probes' sections. Throws std::invalid_argument if it was written by a run
// with other options than `config` (naming the first line that differs), std::runtime_error if broken.
ResumedRun readCheckpoint(io::CheckpointReader& in, const std::string& config);

} // namespace sph::cases
