// A finished transom run read back from its folder (sph_transom_window): over the run's own window the
// statistics recomputed from eta.csv are the probe's; other windows take their own samples; another dry
// threshold for the face gives its own dry fraction; a window past the run's end, or a folder that is
// not a run, is refused with the reason.
#include "cases/run/run_case.hpp"
#include "cases/transom/rewindow.hpp"
#include "cases/transom/transom.hpp"
#include "cases/transom/transom_probe.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace sph;
namespace fs = std::filesystem;

namespace {

// A transom run of a few hundred steps whose window holds about 30 samples (the wave is not developed:
// the statistics only have to agree). CTest runs each test in its own process, side by side, so each
// writes its own folder, named after the test.
struct ShortRun {
    fs::path dir =
        fs::temp_directory_path() /
        (std::string("sph_omp_rewindow_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    cases::TransomResults results;
    ShortRun() {
        cases::TransomParams p;
        p.resolution = 2.0;
        p.rampTime = 0.0;
        p.developLengths = 0.02;
        p.windowLengths = 0.04;
        p.sampleInterval = 0.05;
        p.outputInterval = 1.0;
        cases::CaseSetup setup = cases::makeTransomSetup(p, cases::RunOverrides{}, "transom");
        fs::remove_all(dir);
        std::ostringstream log;
        cases::runCase(setup, dir, log);
        results = dynamic_cast<cases::TransomProbe&>(*setup.probes.front()).results();
    }
};

const ShortRun& shortRun() {
    static const ShortRun run;
    return run;
}

// Equal up to eta.csv's 10 significant digits.
void expectClose(double a, double b, const char* what) {
    if (std::isnan(a) || std::isnan(b)) {
        EXPECT_EQ(std::isnan(a), std::isnan(b)) << what;
        return;
    }
    EXPECT_NEAR(a, b, 1e-8 * (1.0 + std::abs(b))) << what;
}

} // namespace

TEST(Rewindow, RunsOwnWindowGivesTheProbesStatistics) {
    const ShortRun& r = shortRun();
    const cases::RecordedTransomRun run = cases::readTransomRun(r.dir);
    EXPECT_NEAR(run.developOfRun(), 0.02, 1e-9);
    EXPECT_NEAR(run.windowOfRun(), 0.04, 1e-9);
    // The run's gravity and density, as its metrics.csv wrote them (the drag's scale rho g T^2).
    std::ifstream metrics(r.dir / "metrics.csv");
    const std::string text((std::istreambuf_iterator<char>(metrics)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("\ngravity_m_per_s2,9.81\n"), std::string::npos);
    EXPECT_NE(text.find("\nrho0_kg_per_m3,1000\n"), std::string::npos);
    EXPECT_EQ(run.g, 9.81);
    EXPECT_EQ(run.rho0, 1000.0);
    const cases::WindowStatistics w = cases::statisticsOver(run, run.startAfter(0.02), run.windowEnd);
    ASSERT_GT(r.results.windowSamples, 20);
    EXPECT_EQ(w.windowSamples, r.results.windowSamples);
    ASSERT_EQ(w.profile.mean.size(), r.results.profile.mean.size());
    for (size_t k = 0; k < w.profile.mean.size(); ++k) {
        expectClose(w.profile.mean[k], r.results.profile.mean[k], "mean eta");
        expectClose(w.profile.rms[k], r.results.profile.rms[k], "RMS eta");
    }
    EXPECT_EQ(w.crests.found, r.results.crests.found);
    expectClose(w.crests.a1, r.results.crests.a1, "a1");
    expectClose(w.crests.maxRms, r.results.crests.maxRms, "max RMS");
    expectClose(w.crests.slope1, r.results.crests.slope1, "slope of the first crest");
    expectClose(w.crests.slope2, r.results.crests.slope2, "slope of the second crest");
    expectClose(w.halves.first.a1, r.results.halves.first.a1, "a1 of the first half");
    EXPECT_EQ(w.dryFraction, r.results.dryFraction);
    expectClose(w.meanWettedHeight, r.results.meanWettedHeight, "wetted height");
    expectClose(w.bottomMeanGap, r.results.bottomMeanGap, "bottom gap");
    expectClose(w.bottomWettedFraction, r.results.bottomWettedFraction, "bottom wetted");
    expectClose(w.upstream.level, r.results.upstream.level, "upstream level");
    expectClose(w.upstream.speed, r.results.upstream.speed, "upstream speed");
    EXPECT_GT(w.upstream.level, -0.1); // measured, not NaN: the water ahead of the bow is found
    expectClose(w.meanDrag, r.results.meanDrag, "drag");
    EXPECT_GT(r.results.meanDrag, 0.0) << "the water resists the body's start";
    expectClose(w.bottomPressureMean, r.results.bottomPressureMean, "pressure under the bottom");
    expectClose(w.bottomPressureStd, r.results.bottomPressureStd, "its standard deviation");
    EXPECT_FALSE(std::isnan(r.results.bottomPressureMean)) << "the water under the bottom is found";
    EXPECT_GT(r.results.bottomPressureStd, 0.0);
}

TEST(Rewindow, ShorterWindowTakesItsOwnSamples) {
    const cases::RecordedTransomRun run = cases::readTransomRun(shortRun().dir);
    const double start = run.startAfter(0.03); // the second half of the run's window
    const cases::WindowStatistics half = cases::statisticsOver(run, start, run.windowEnd);
    const cases::WindowStatistics all = cases::statisticsOver(run, run.windowStart, run.windowEnd);
    EXPECT_GT(half.windowSamples, 0);
    EXPECT_LT(half.windowSamples, all.windowSamples);
    const cases::WindowStatistics early =
        cases::statisticsOver(run, run.startAfter(0.0), run.startAfter(0.02));
    EXPECT_GT(early.windowSamples, 0); // before the run's window: samples the probe did not average
}

// The face's dry threshold: the probe's by default; none of the samples is dry below the lowest wetted
// height of the window, all of them above the highest.
TEST(Rewindow, DryHeightSetsTheDryFraction) {
    const cases::RecordedTransomRun run = cases::readTransomRun(shortRun().dir);
    const cases::WindowStatistics probe = cases::statisticsOver(run, run.windowStart, run.windowEnd);
    EXPECT_EQ(cases::statisticsOver(run, run.windowStart, run.windowEnd, cases::TransomProbe::kDryHeight)
                  .dryFraction,
              probe.dryFraction);
    double lowest = 1e30, highest = -1e30;
    for (size_t k = 0; k < run.time.size(); ++k)
        if (run.time[k] >= run.windowStart) {
            lowest = std::min(lowest, run.samples.wettedHeight[k]);
            highest = std::max(highest, run.samples.wettedHeight[k]);
        }
    ASSERT_LT(lowest, 1e30);
    EXPECT_EQ(cases::statisticsOver(run, run.windowStart, run.windowEnd, 0.999 * lowest / run.T).dryFraction,
              0.0);
    EXPECT_EQ(cases::statisticsOver(run, run.windowStart, run.windowEnd, 1.001 * highest / run.T + 1e-9)
                  .dryFraction,
              1.0);
}

TEST(Rewindow, WindowPastTheEndOrNoRunIsRefused) {
    const cases::RecordedTransomRun run = cases::readTransomRun(shortRun().dir);
    try {
        cases::statisticsOver(run, run.startAfter(0.03), run.startAfter(0.07));
        FAIL() << "a window past the run's end";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("after the run's end"), std::string::npos) << e.what();
    }
    const fs::path empty = fs::temp_directory_path() / "sph_omp_rewindow_empty";
    fs::create_directories(empty);
    try {
        cases::readTransomRun(empty);
        FAIL() << "a folder without a run";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("metrics.csv"), std::string::npos) << e.what();
    }
}

// A run written before the probe measured the pressure under the bottom (eta.csv without its column, the
// stations right after the drag) reads back with the same statistics and no pressure (NaN).
TEST(Rewindow, ARunWithoutThePressureColumnReadsBack) {
    const fs::path old = fs::temp_directory_path() / "sph_omp_rewindow_without_pressure";
    fs::remove_all(old);
    fs::create_directories(old);
    fs::copy_file(shortRun().dir / "metrics.csv", old / "metrics.csv");
    std::ifstream in(shortRun().dir / "eta.csv");
    std::ofstream out(old / "eta.csv");
    std::string line;
    while (std::getline(in, line)) { // drop the tenth column
        size_t start = 0;
        for (int c = 0; c < 9; ++c) start = line.find(',', start) + 1;
        out << line.substr(0, start) << line.substr(line.find(',', start) + 1) << '\n';
    }
    out.close();
    const cases::RecordedTransomRun now = cases::readTransomRun(shortRun().dir);
    const cases::RecordedTransomRun before = cases::readTransomRun(old);
    ASSERT_EQ(before.xi, now.xi);
    const cases::WindowStatistics a = cases::statisticsOver(now, now.windowStart, now.windowEnd);
    const cases::WindowStatistics b = cases::statisticsOver(before, before.windowStart, before.windowEnd);
    EXPECT_EQ(b.dryFraction, a.dryFraction);
    EXPECT_EQ(b.meanDrag, a.meanDrag);
    EXPECT_EQ(b.crests.a1, a.crests.a1);
    EXPECT_FALSE(std::isnan(a.bottomPressureMean));
    EXPECT_TRUE(std::isnan(b.bottomPressureMean));
    EXPECT_TRUE(std::isnan(b.bottomPressureStd));
}
