// The transom validation's run and its checks against physical bounds (VALIDATION.md section 3),
// shared by the suite's run at T/dx = 2 (label validation) and the long one at the default T/dx = 3
// (label validation_long).
#pragma once

#include "cases/case.hpp"
#include "cases/run/run_case.hpp"
#include "cases/transom/rewindow.hpp"
#include "cases/transom/transom.hpp"
#include "cases/transom/transom_probe.hpp"
#include "read_csv.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sph::test {

struct TransomRun {
    cases::TransomResults results;
    double maxDensityDeviation = 0.0;    // the largest |rho/rho0 - 1| of any frame
    double medianDensityDeviation = 0.0; // the median over the frames of their largest |rho/rho0 - 1|
    double maxSpeedOverC0 = 0.0;         // the largest fluid speed of any frame / c0
    std::string log;
    std::string stopped;       // the health monitor's message if it stopped the run, else empty
    std::filesystem::path dir; // the run's output folder
};

// Runs the transom case for p on `threads` threads into a temporary folder named `name`.
inline TransomRun runTransom(const cases::TransomParams& p, const std::string& name, int threads) {
    namespace fs = std::filesystem;
    omp_set_num_threads(threads);
    cases::CaseSetup setup = cases::makeTransomSetup(p, {}, name);
    TransomRun run;
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    run.dir = dir;
    std::ostringstream log;
    try {
        cases::runCase(setup, dir, log);
    } catch (const std::runtime_error& e) {
        run.stopped = e.what();
    }
    run.log = log.str();
    run.results = dynamic_cast<cases::TransomProbe&>(*setup.probes.front()).results();
    std::vector<double> deviations;
    for (const std::vector<double>& row : readCsv(dir / "diagnostics.csv")) {
        deviations.push_back(row[4]); // max_density_deviation
        run.maxSpeedOverC0 =
            std::max(run.maxSpeedOverC0, row[5] / setup.settings.eos.c0); // max_speed_m_per_s
    }
    if (!deviations.empty()) {
        run.maxDensityDeviation = *std::max_element(deviations.begin(), deviations.end());
        std::nth_element(deviations.begin(), deviations.begin() + deviations.size() / 2, deviations.end());
        run.medianDensityDeviation = deviations[deviations.size() / 2];
    }
    return run;
}

// The case's preset for Fn_T = froude at T/dx = resolution, one thread, in the default layout: 3 lambda0
// of developed wake behind the transom when the window opens (VALIDATION.md section 3: at least 3
// lambda0 of wake; a shorter one, 2 lambda0, measured the wavelength 5-7% long at both Froude numbers).
inline TransomRun runTransom(double froude, double resolution) {
    cases::TransomParams p;
    p.froude = froude;
    p.resolution = resolution;
    std::ostringstream name;
    name << "transom_validation_fn" << froude << "_res" << resolution;
    return runTransom(p, name.str(), 1);
}

// Bounds and their sources (VALIDATION.md section 3):
// - lambda / lambda0 in [0.75, 1.05]: linear theory lambda0 = 2 pi U^2 / g, shortened down to about
//   0.84 lambda0 by nonlinearity and further by viscosity (proposed there);
// - wave steepness (crest-to-trough height / length) at most 0.141, the limiting Stokes wave;
// - a1 / T in [0.5, 2]: linear theory puts the first crest about T above the still level;
// - no fluid particle inside the body, no wall or body particle lost;
// - the density deviation of the bulk below 3%: the median over the frames of each frame's largest
//   |rho/rho0 - 1| (section 4: 1-3% is the usual WCSPH range, larger means c0 is too low);
// - the largest deviation of any frame below the water-hammer bound max|v| / c0 (Joukowsky: an
//   impact at speed v compresses the water by v / c0). The largest deviation is a few particles where
//   a crest or spray lands, and it scales like U / c0, not like the bulk's (U / c0)^2: at Fn_T = 2,
//   T/dx = 3, going from c0 = 10 U to 14.5 U took it from 5.9% to 4.4% and the median from 2.3% to
//   1.1% (tests/README.md), so 3% on it would ask for c0 of about 20 U, not a compressibility fix.
// - the body's mean drag over the window positive: towed at constant speed through still water the body
//   does work on the water (the waves it radiates, the energy the viscosity dissipates), so the fluid's
//   mean force on it opposes its motion (wave resistance >= 0, Havelock; viscous drag >= 0). A negative
//   mean was the splash held by the walls' suction on the bow's vertical face (-3.5 to -5 rho g T^2 in
//   runs whose wave bounds all held; cases/transom/README.md, "The walls' suction above the water").
// The ventilation order (the transom drier at Fn_T = 2.5 than at 2; Peltonen et al. 2021: wet at 1.75,
// critical at 2.66, dry at 3.17) compares two runs: the tests check it themselves.
inline void expectWithinPhysicalBounds(const TransomRun& run) {
    std::cout << run.log;
    ASSERT_TRUE(run.stopped.empty()) << run.stopped;
    const cases::TransomResults& r = run.results;
    const cases::CrestMetrics& c = r.crests;
    std::cout << "  |rho/rho0 - 1|: largest of a frame " << run.maxDensityDeviation
              << ", median of the frames' " << run.medianDensityDeviation << ", water-hammer bound max|v|/c0 "
              << run.maxSpeedOverC0 << "\n";
    ASSERT_TRUE(c.found) << run.log;
    EXPECT_GT(r.windowSamples, 20);
    EXPECT_EQ(r.maxFluidInBody, 0);
    EXPECT_EQ(r.boundaryLost, 0);
    EXPECT_LT(run.medianDensityDeviation, 0.03);
    EXPECT_LT(run.maxDensityDeviation, run.maxSpeedOverC0);
    EXPECT_GE(r.lambdaOverLambda0, 0.75);
    EXPECT_LE(r.lambdaOverLambda0, 1.05);
    EXPECT_LE(c.steepness, 0.141);
    EXPECT_GE(c.a1, 0.5); // T = 1 m
    EXPECT_LE(c.a1, 2.0);
    EXPECT_GT(r.meanDrag, 0.0) << "the body pushed forward over the window";
}

// The water under the flat bottom (VALIDATION.md section 3: it stays on the bottom and leaves the body at
// the transom's edge; a gap is the tensile instability, never physics), over the window, T = 1 m:
// - from T/dx = 3 up (fullCriteria), issue 19's check: wetted (gap below T/4) in at least 90% of the
//   (station, sample) pairs and a mean gap of at most 0.1 T;
// - at the suite's T/dx = 2, where T/4 is half a particle spacing and 0.1 T a fifth of one, the mean gap
//   below the rule's own wetting threshold T/4 (without shifting, the default until 2026-12-17, the water
//   tore from the bottom: 0.34-0.75 T at T/dx = 3 and 0.40-0.81 T at T/dx = 2; the default's shift,
//   limited to the water below rho0 g T, wets it 81% of the time there, mean gap 0.13-0.14 T).
inline void expectWaterOnTheBottom(const TransomRun& run, bool fullCriteria) {
    const cases::TransomResults& r = run.results;
    std::cout << "  flat bottom: wetted " << r.bottomWettedFraction << ", mean gap " << r.bottomMeanGap
              << " T\n";
    EXPECT_LE(r.bottomMeanGap, 0.25);
    if (!fullCriteria) return;
    EXPECT_GE(r.bottomWettedFraction, 0.9);
    EXPECT_LE(r.bottomMeanGap, 0.1);
}

// The draft Froude number the body meets (the water's level and speed 10-30 T ahead of the bow,
// upstream_state.hpp) within 5% of the one it is towed at: the literature's regime boundaries lie 0.4-0.5
// apart in Fn_T (Peltonen et al. 2021: wet at 1.75, critical at 2.66, dry at 3.17; steady dry flow from
// about 2.2, Vanden-Broeck 1980), so 5% (0.1-0.125) keeps a run on its side of them. The closed tank's
// surge failed it (1.82 and 2.12 for 2 and 2.5 at T/dx = 3 with the ramp bow, 1.73 and 2.12 with the
// stem); the held channel holds the water's speed ahead at U but not its level, which a body's drag D
// holds at D / (2 rho g d (1 - U / sqrt(g d))) in a tank of depth d without ends (linear long-wave
// theory; cases/transom/README.md, "The tank's depth"). 0.4 lambda0 deep (the default from 2026-12-21 to
// 2026-12-24) Fn_T 2's level was that theory's (0.12-0.14 T against 0.121) and the body met 1.87; lambda0
// / 2 deep, the default since, 0.088 T against 0.090 and the body meets 1.92. At Fn_T 2.5 the level is
// 1.6 times the theory's (0.135 T against 0.085 at T/dx = 3; it falls with dx), so the body meets 2.35:
// the long validation fails it there, and the suite prints it.
inline void expectTheBodyMeetsItsFroudeNumber(const TransomRun& run, double froude) {
    const cases::TransomResults& r = run.results;
    std::cout << "  Froude number met " << r.effectiveFroude << " (towed at " << froude << "), level ahead "
              << r.upstream.level << " T\n";
    EXPECT_NEAR(r.effectiveFroude, froude, 0.05 * froude);
}

// A run in the layout of cases/transom/README.md, "The wet transom needs the resolution": the towed tank
// with half a lambda0 ahead of the bow at the end, the ramp bow, a ramp of 20 T/U, 4 lambda0 of travel
// before a window of windowLengths; Fn_T = froude at T/dx = resolution, the water depthOverLambda0 deep,
// the transom startGap lambda0 from the back wall; one thread.
inline TransomRun runWetTransomPoint(double froude, double resolution, double depthOverLambda0,
                                     double windowLengths, double startGap) {
    cases::TransomParams p;
    p.tank = cases::Tank::Towed;
    p.aheadGap = 0.5; // the study's tank (the default's)
    p.froude = froude;
    p.resolution = resolution;
    p.bow = cases::Bow::Ramp;
    p.rampTime = 20.0;
    p.startGap = startGap;
    p.developLengths = 4.0;
    p.windowLengths = windowLengths;
    p.depthOverLambda0 = depthOverLambda0;
    std::ostringstream name;
    name << "transom_wet_fn" << froude << "_res" << resolution;
    return runTransom(p, name.str(), 1);
}

// The transom's dry fraction over each half of a finished run's window (its eta.csv read back by the
// probe's own rules, cases/transom/rewindow.hpp): their spread is the window's statistical error.
inline std::pair<double, double> dryFractionHalves(const TransomRun& run) {
    const cases::RecordedTransomRun recorded = cases::readTransomRun(run.dir);
    const double middle = 0.5 * (recorded.windowStart + recorded.windowEnd);
    return {cases::statisticsOver(recorded, recorded.windowStart, middle).dryFraction,
            cases::statisticsOver(recorded, middle, recorded.windowEnd).dryFraction};
}

// The ventilation regime's order (issue 19): the transom drier at the higher Froude number beyond the
// window's statistical error, i.e. each half of the higher one's window drier than either half of the
// lower one's. Source: Peltonen et al. 2021 (wet at Fn_T = 1.75, critical at 2.66, dry at 3.17);
// steady dry-transom flow exists only above about 2.2 (Vanden-Broeck 1980).
inline void expectDrierBeyondTheWindowsError(const TransomRun& lower, const TransomRun& higher) {
    ASSERT_TRUE(lower.stopped.empty()) << lower.stopped;
    ASSERT_TRUE(higher.stopped.empty()) << higher.stopped;
    const auto [l1, l2] = dryFractionHalves(lower);
    const auto [h1, h2] = dryFractionHalves(higher);
    std::cout << "  transom dry: " << lower.results.dryFraction << " (halves " << l1 << ", " << l2 << ") and "
              << higher.results.dryFraction << " (halves " << h1 << ", " << h2 << ")\n";
    EXPECT_GT(std::min(h1, h2), std::max(l1, l2));
}

} // namespace sph::test
