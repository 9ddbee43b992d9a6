// Long validation of the transom stern against physical bounds (VALIDATION.md section 3), at T/dx = 3
// (label validation_long, not in the suite): Fn_T = 2 and 2.5 run side by side, one thread each.
#include "cases/case.hpp"
#include "cases/run_case.hpp"
#include "cases/transom.hpp"
#include "cases/transom_probe.hpp"
#include "read_csv.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace sph;
using namespace sph::cases;
namespace fs = std::filesystem;

namespace {

// Particles per draft of the validation runs (the case's default).
constexpr double kResolution = 3.0;

struct TransomRun {
    TransomResults results;
    double maxDensityDeviation = 0.0;    // the largest |rho/rho0 - 1| of any frame
    double medianDensityDeviation = 0.0; // the median over the frames of their largest |rho/rho0 - 1|
    double maxSpeedOverC0 = 0.0;         // the largest fluid speed of any frame / c0
    std::string log;
    std::string stopped; // the health monitor's message if it stopped the run, else empty
};

// Runs the transom case for p on `threads` threads into a temporary folder named `name`.
TransomRun runTransom(const TransomParams& p, const std::string& name, int threads) {
    omp_set_num_threads(threads);
    CaseSetup setup = makeTransomSetup(p, {}, name);
    TransomRun run;
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    std::ostringstream log;
    try {
        runCase(setup, dir, log);
    } catch (const std::runtime_error& e) {
        run.stopped = e.what();
    }
    run.log = log.str();
    run.results = dynamic_cast<TransomProbe&>(*setup.probes.front()).results();
    std::vector<double> deviations;
    for (const std::vector<double>& row : sph::test::readCsv(dir / "diagnostics.csv")) {
        deviations.push_back(row[4]); // max_density_deviation
        run.maxSpeedOverC0 = std::max(run.maxSpeedOverC0, row[5] / setup.settings.eos.c0); // max_speed_m_per_s
    }
    if (!deviations.empty()) {
        run.maxDensityDeviation = *std::max_element(deviations.begin(), deviations.end());
        std::nth_element(deviations.begin(), deviations.begin() + deviations.size() / 2, deviations.end());
        run.medianDensityDeviation = deviations[deviations.size() / 2];
    }
    return run;
}

// Fn_T = 2 or 2.5 at kResolution, one thread, in the default layout: 3 lambda0 of developed wake behind
// the transom when the window opens (VALIDATION.md section 3: at least 3 lambda0 of wake; a shorter one,
// 2 lambda0, measured the wavelength 5-7% long at both Froude numbers).
TransomRun runTransom(double froude) {
    TransomParams p;
    p.froude = froude;
    p.resolution = kResolution;
    std::ostringstream name;
    name << "transom_validation_fn" << froude;
    return runTransom(p, name.str(), 1);
}

} // namespace

// Bounds and their sources (VALIDATION.md section 3):
// - lambda / lambda0 in [0.75, 1.05]: linear theory lambda0 = 2 pi U^2 / g, shortened down to about
//   0.84 lambda0 by nonlinearity and further by viscosity (proposed there);
// - wave steepness (crest-to-trough height / length) at most 0.141, the limiting Stokes wave;
// - a1 / T in [0.5, 2]: linear theory puts the first crest about T above the still level;
// - the transom is dry a larger fraction of the time at Fn_T = 2.5 than at 2 (Peltonen et al. 2021:
//   wet at 1.75, critical at 2.66, dry at 3.17);
// - no fluid particle inside the body;
// - the density deviation of the bulk below 3%: the median over the frames of each frame's largest
//   |rho/rho0 - 1| (section 4: 1-3% is the usual WCSPH range, larger means c0 is too low);
// - the largest deviation of any frame below the water-hammer bound max|v| / c0 (Joukowsky: an
//   impact at speed v compresses the water by v / c0). The largest deviation is a few particles where
//   a crest or spray lands, and it scales like U / c0, not like the bulk's (U / c0)^2: at Fn_T = 2,
//   T/dx = 3, going from c0 = 10 U to 14.5 U took it from 5.9% to 4.4% and the median from 2.3% to
//   1.1% (README), so 3% on it would ask for c0 of about 20 U, not a compressibility fix.
TEST(TransomValidation, Froude2And25AgainstPhysicalBounds) {
    TransomRun fn2, fn25;
    std::thread a([&] { fn2 = runTransom(2.0); });
    std::thread b([&] { fn25 = runTransom(2.5); });
    a.join();
    b.join();
    for (const TransomRun* run : {&fn2, &fn25}) {
        std::cout << run->log;
        ASSERT_TRUE(run->stopped.empty()) << run->stopped;
        const TransomResults& r = run->results;
        const CrestMetrics& c = r.crests;
        std::cout << "  |rho/rho0 - 1|: largest of a frame " << run->maxDensityDeviation << ", median of the frames' "
                  << run->medianDensityDeviation << ", water-hammer bound max|v|/c0 " << run->maxSpeedOverC0 << "\n";
        ASSERT_TRUE(c.found) << run->log;
        EXPECT_GT(r.windowSamples, 20);
        EXPECT_EQ(r.maxFluidInBody, 0);
        EXPECT_EQ(r.boundaryLost, 0);
        EXPECT_LT(run->medianDensityDeviation, 0.03);
        EXPECT_LT(run->maxDensityDeviation, run->maxSpeedOverC0);
        EXPECT_GE(r.lambdaOverLambda0, 0.75);
        EXPECT_LE(r.lambdaOverLambda0, 1.05);
        EXPECT_LE(c.steepness, 0.141);
        EXPECT_GE(c.a1, 0.5); // T = 1 m
        EXPECT_LE(c.a1, 2.0);
    }
    EXPECT_GT(fn25.results.dryFraction, fn2.results.dryFraction);
}

// VALIDATION.md section 5, high Froude number: Fn_T = 3 at T/dx = 3 with 2 lambda0 of travel after the
// ramp (a wake of about one wavelength): it must run (the health monitor stops it if a fluid particle
// gets inside the body), lose no boundary particle, and keep lambda/lambda0 within [0.75, 1.05]
// (section 3). Passes since the knuckle's hole was closed (before, a fluid particle reached the bow's
// stem at t = 3.8 s; README).
TEST(TransomValidation, HighFroude3) {
    TransomParams p;
    p.froude = 3.0;
    p.resolution = kResolution;
    p.developLengths = 2.0;
    p.windowLengths = 0.5;
    const TransomRun run = runTransom(p, "transom_validation_fn3", 2);
    std::cout << run.log;
    ASSERT_TRUE(run.stopped.empty()) << run.stopped;
    EXPECT_EQ(run.results.boundaryLost, 0);
    EXPECT_EQ(run.results.maxFluidInBody, 0);
    EXPECT_GE(run.results.lambdaOverLambda0, 0.75);
    EXPECT_LE(run.results.lambdaOverLambda0, 1.05);
}
