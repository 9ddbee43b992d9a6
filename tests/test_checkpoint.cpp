// Checkpoint and resume: a run interrupted and resumed writes the same files, bit for bit, as one that
// ran through; a resume with other options or from a broken checkpoint is refused with the reason.
#include "cases/registry.hpp"
#include "cases/run/run_case.hpp"
#include "cases/transom/transom.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

using namespace sph;
namespace fs = std::filesystem;

namespace {

// Every file under dir, by its path relative to dir, with its bytes.
std::map<std::string, std::string> filesUnder(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        files[fs::relative(entry.path(), dir).string()] =
            std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    return files;
}

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("sph_omp_checkpoint_" + name);
    fs::remove_all(dir);
    return dir;
}

// Runs make() into dir through, and into dir + "_resumed" interrupted after `step` and resumed in a new
// setup (at `resumeThreads` threads, 0 = as many as before); expects the interruption, its message, and
// the same files in both folders.
template <class Make>
void expectResumeReproducesTheRun(const std::string& name, Make make, long step, int resumeThreads = 0) {
    const fs::path through = freshDir(name);
    const fs::path resumed = freshDir(name + "_resumed");
    std::ostringstream log;
    cases::RunControl plain;
    plain.checkpointInterval = 0.0;
    cases::CaseSetup a = make();
    const cases::RunSummary full = cases::runCase(a, through, log, plain);
    ASSERT_GT(full.steps, step + 5) << "the run must go on well past the interruption";

    cases::RunControl interrupt = plain;
    interrupt.interruptAfterStep = step;
    cases::CaseSetup b = make();
    std::string message;
    try {
        cases::runCase(b, resumed, log, interrupt);
    } catch (const cases::RunInterrupted& e) {
        message = e.what();
    }
    EXPECT_NE(message.find("sph_omp --resume " + resumed.string()), std::string::npos) << message;
    ASSERT_TRUE(fs::exists(resumed / "checkpoint.bin"));

    cases::RunControl resume = plain;
    resume.resume = true;
    cases::CaseSetup c = make();
    const int threads = omp_get_max_threads();
    if (resumeThreads > 0) omp_set_num_threads(resumeThreads);
    const cases::RunSummary second = cases::runCase(c, resumed, log, resume);
    omp_set_num_threads(threads);
    EXPECT_EQ(second.steps, full.steps);
    EXPECT_EQ(second.frames, full.frames);
    EXPECT_FALSE(fs::exists(resumed / "checkpoint.bin")) << "a finished run removes its checkpoint";

    const auto expected = filesUnder(through);
    const auto got = filesUnder(resumed);
    ASSERT_GE(expected.size(), 5u);
    for (const auto& [file, bytes] : expected) {
        const auto it = got.find(file);
        ASSERT_NE(it, got.end()) << file << " missing in the resumed run";
        EXPECT_TRUE(it->second == bytes) << file << " differs in the resumed run";
    }
    EXPECT_EQ(got.size(), expected.size());
}

// A short transom run whose averaging window starts at once (no ramp, no development length), sampled
// often, so that the probe's window statistics cross the checkpoint.
cases::CaseSetup shortTransom(double alpha = 0.02, cases::Tank tank = cases::Tank::Towed) {
    cases::TransomParams p;
    p.tank = tank;
    p.resolution = 2.0;
    p.rampTime = 0.0;
    p.developLengths = 0.0;
    p.windowLengths = 0.02;
    p.sampleInterval = 0.05;
    p.outputInterval = 0.1;
    p.alpha = alpha;
    return cases::makeTransomSetup(p, cases::RunOverrides{}, "transom");
}

cases::CaseSetup shortDamBreak() {
    cases::RunOverrides o;
    o.resolution = 10;
    o.endTime = 0.05;
    o.outputInterval = 0.01;
    return cases::findCase("dam_break")->make(o);
}

void interruptAfterFiveSteps(cases::CaseSetup setup, const fs::path& dir) {
    std::ostringstream log;
    cases::RunControl interrupt;
    interrupt.interruptAfterStep = 5;
    EXPECT_THROW(cases::runCase(setup, dir, log, interrupt), cases::RunInterrupted);
}

} // namespace

TEST(Checkpoint, ResumedTransomRunWritesTheSameFilesAsOneRunThrough) {
    expectResumeReproducesTheRun(
        "transom", [] { return shortTransom(); }, 25);
}

// In the open channel particles enter and leave on both sides of the checkpoint: the stream starts at
// once, and a column of the inflow's enters (and one of the outflow's leaves) about every 56 steps, the
// first between steps 22 and 36 (the frames' counts of fluid and buffer particles), the next after 80.
// The stream hold asks 5% more of the water than it has, so that the stream's correction moves on both
// sides of the checkpoint too. The Verlet integrator's (the default's) history, v and rho of the step
// before, is part of the state: resumed at step 45, not an Euler step (those come every 40 steps and after
// each density filter, every 30), so a history lost in the checkpoint would change the run.
TEST(Checkpoint, ResumedChannelRunWritesTheSameFilesAsOneRunThrough) {
    expectResumeReproducesTheRun(
        "channel",
        [] {
            cases::CaseSetup setup = shortTransom(0.02, cases::Tank::Channel);
            setup.channel->hold.speed *= 1.05;
            return setup;
        },
        45);
}

// The predictor-corrector (--scheme paper's), whose state has no history: in the channel, where
// particles enter and leave.
TEST(Checkpoint, ResumedPredictorCorrectorChannelRunWritesTheSameFilesAsOneRunThrough) {
    expectResumeReproducesTheRun(
        "channel_predictor_corrector",
        [] {
            cases::CaseSetup setup = shortTransom(0.02, cases::Tank::Channel);
            setup.settings.integrator = Integrator::PredictorCorrector;
            return setup;
        },
        45);
}

// Particles are the same at any thread count, so a run may be resumed at another one.
TEST(Checkpoint, RunResumedAtOneThreadWritesTheSameFiles) {
    if (omp_get_max_threads() < 2) omp_set_num_threads(2);
    expectResumeReproducesTheRun(
        "transom_one_thread", [] { return shortTransom(); }, 30, 1);
}

TEST(Checkpoint, ResumedDamBreakWritesTheSameFilesAsOneRunThrough) {
    expectResumeReproducesTheRun("dam_break", shortDamBreak, 40);
}

TEST(Checkpoint, ResumeWithOtherOptionsIsRefused) {
    const fs::path dir = freshDir("other_options");
    interruptAfterFiveSteps(shortTransom(), dir);
    std::ostringstream log;
    cases::RunControl resume;
    resume.resume = true;
    cases::CaseSetup b = shortTransom(0.05);
    try {
        cases::runCase(b, dir, log, resume);
        FAIL() << "resumed with another alpha";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("alpha = 0.02"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("alpha = 0.05"), std::string::npos) << e.what();
    }
}

TEST(Checkpoint, BrokenOrMissingCheckpointIsReported) {
    const fs::path dir = freshDir("broken");
    interruptAfterFiveSteps(shortDamBreak(), dir);
    std::ostringstream log;
    const fs::path file = dir / "checkpoint.bin";
    fs::resize_file(file, fs::file_size(file) / 2);
    cases::RunControl resume;
    resume.resume = true;
    auto messageOf = [&] {
        cases::CaseSetup b = shortDamBreak();
        try {
            cases::runCase(b, dir, log, resume);
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(messageOf().find("is broken: it ends early"), std::string::npos);
    fs::remove(file);
    EXPECT_NE(messageOf().find("no checkpoint"), std::string::npos);
}
