// Running a case: the time loop with frames, diagnostics, probes, progress and the summary.
#pragma once

#include "cases/case.hpp"
#include "solver/step_profile.hpp"

#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>

namespace sph::cases {

struct RunSummary {
    long steps = 0;
    int particles = 0;
    int frames = 0;
    double simulatedTime = 0.0; // [s]
    double wallSeconds = 0.0;   // [s]
    double outputSeconds = 0.0; // wall time spent writing frames [s]
    int maxFluidOutside = 0;    // most fluid particles outside the domain after a step
    // This process's share of the run (a resumed run's earlier processes excluded):
    StepProfile profile;               // the step's phases [s]
    double monitorSeconds = 0.0;       // the health check and the probes after each step [s]
    double processSeconds = 0.0;       // wall time [s]
    double processOutputSeconds = 0.0; // frames [s]
};

// The configuration of the run as TOML: the options that reproduce it (readable by --config), and
// the derived figures as comments.
std::string effectiveConfig(const CaseSetup& setup);

// How a run checkpoints and whether it continues an earlier one.
struct RunControl {
    double checkpointInterval = 1800.0; // wall time between checkpoints [s]; 0 = only when interrupted
    bool resume = false;                // continue from outputDir/checkpoint.bin
    long interruptAfterStep = -1;       // tests: behave as if interrupted (SIGINT) after this step
};

// A run stopped by SIGINT or SIGTERM after writing its checkpoint; the message says how to resume.
struct RunInterrupted : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Runs the case to its end time, writing into outputDir (created if needed): config.toml,
// <case>.pvd with frames/, diagnostics.csv and the probes' files. Progress and the summary go to
// `log`. The health monitor checks every step (solver/health.hpp); on a failure the run stops with a
// std::runtime_error of one line (what, where, when, the likely cause), after adding the last good state
// as the series' last frame and writing the failing state to failure_step<N>.vtu; the frames and rows
// written before stay valid.
//
// Checkpoints: every control.checkpointInterval of wall time, and when SIGINT or SIGTERM arrives (the run
// then stops after the step with RunInterrupted), the state goes into outputDir/checkpoint.bin; a
// finished run removes it. With control.resume the run continues from it, with the same options (else
// std::invalid_argument), and its files, frames and particles come out as if it had not stopped.
RunSummary runCase(CaseSetup& setup, const std::filesystem::path& outputDir, std::ostream& log,
                   const RunControl& control = {});

} // namespace sph::cases
