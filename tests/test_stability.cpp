// The stability suite (VALIDATION.md section 5), at coarse resolutions that fit the CTest suite: each
// setting either runs stably or is stopped by the health monitor with its message, never NaNs in the
// output. The figures are printed for the table in tests/README.md.
#include "cases/dam_break.hpp"
#include "cases/hydrostatic_tank.hpp"
#include "cases/registry.hpp"
#include "cases/run/run_case.hpp"
#include "cases/transom/transom.hpp"
#include "cases/transom/transom_probe.hpp"
#include "read_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;
namespace fs = std::filesystem;

namespace {

// What a run did: stopped by the health monitor (with its message) or finished, and its figures.
struct Outcome {
    bool stopped = false;
    std::string message;
    double maxDensityDeviation = 0.0;
    double finalKineticEnergy = 0.0;
    double peakKineticEnergy = 0.0;
    double finalMaxSpeed = 0.0;
    fs::path dir;
};

Outcome run(cases::CaseSetup& setup, const std::string& tag) {
    Outcome out;
    out.dir = fs::temp_directory_path() / ("sph_omp_stability_" + tag);
    fs::remove_all(out.dir);
    std::ostringstream log;
    try {
        cases::runCase(setup, out.dir, log);
    } catch (const std::runtime_error& e) {
        out.stopped = true;
        out.message = e.what();
    }
    for (const std::vector<double>& row : test::readCsv(out.dir / "diagnostics.csv")) {
        out.maxDensityDeviation = std::max(out.maxDensityDeviation, row[4]);
        out.peakKineticEnergy = std::max(out.peakKineticEnergy, row[3]);
        out.finalKineticEnergy = row[3];
        out.finalMaxSpeed = row[5];
    }
    return out;
}

Outcome runDamBreak(const cases::RunOverrides& o, const std::string& tag) {
    cases::CaseSetup setup = cases::findCase("dam_break")->make(o);
    return run(setup, "dam_break_" + tag);
}

std::vector<cases::FrontSample> frontSeries(const Outcome& r) {
    std::vector<cases::FrontSample> series;
    for (const std::vector<double>& row : test::readCsv(r.dir / "front.csv"))
        series.push_back({row[0], row[1]});
    return series;
}

cases::FrontComparison front(const Outcome& r) {
    return cases::compareWithMartinMoyce(frontSeries(r));
}

cases::RunOverrides coarseDamBreak() {
    cases::RunOverrides o;
    o.resolution = 20;
    return o;
}

} // namespace

// CFL 0.2 (the default, within the 0.2-0.3 of VALIDATION.md section 4) must run the whole dam break;
// CFL 3, ten times the limit, must be detected with the cause named and exit through the monitor.
TEST(Stability, CflBracket) {
    cases::RunOverrides o = coarseDamBreak();
    o.cfl = 0.2;
    const Outcome stable = runDamBreak(o, "cfl0.2");
    o.cfl = 3.0;
    const Outcome unstable = runDamBreak(o, "cfl3");
    std::cout << "CFL 0.2: " << (stable.stopped ? stable.message : "stable") << ", max |rho/rho0 - 1| "
              << stable.maxDensityDeviation << "\nCFL 3: " << unstable.message << "\n";
    EXPECT_FALSE(stable.stopped) << stable.message;
    EXPECT_TRUE(unstable.stopped);
    EXPECT_NE(unstable.message.find("CFL too large"), std::string::npos) << unstable.message;
}

// c0 = 5, 10, 20, 40 sqrt(g 2a): the density error of weak compressibility scales like (U / c0)^2
// (VALIDATION.md section 5). Check (proposed): it falls at least like (U / c0)^1 at each doubling, and
// the front speed stays within the physical bounds [1.2, 2] (section 2) at every c0.
TEST(Stability, SoundSpeedSweep) {
    double previous = 0.0;
    for (double factor : {5.0, 10.0, 20.0, 40.0}) {
        cases::RunOverrides o = coarseDamBreak();
        o.c0Factor = factor;
        const Outcome r = runDamBreak(o, "c0_" + std::to_string(static_cast<int>(factor)));
        ASSERT_FALSE(r.stopped) << r.message;
        const cases::FrontComparison c = front(r);
        std::cout << "c0/sqrt(g 2a) = " << factor << ": max |rho/rho0 - 1| = " << r.maxDensityDeviation
                  << ", front RMS relative " << c.rmsRelativeError << ", dZ/dT " << c.frontSpeed << "\n";
        if (previous > 0.0) {
            EXPECT_LE(r.maxDensityDeviation, previous / 2.0) << "c0 factor " << factor;
        }
        EXPECT_GE(c.frontSpeed, 1.2);
        EXPECT_LE(c.frontSpeed, 2.0);
        previous = r.maxDensityDeviation;
    }
}

// The stiff equation of state converges to one flow once the physical viscosity is held: Monaghan's
// artificial viscosity acts as nu = alpha h c0 / 8 (VALIDATION.md section 4), so a sweep of c0 at a
// fixed alpha also sweeps the viscosity. With alpha c0 held at the default's (alpha = 0.02 at
// c0 = 10 sqrt(g 2a)), c0 = 5, 10, 20, 40 sqrt(g 2a) differ only in compressibility, whose effect falls
// like (U / c0)^2 (section 5). Check (proposed): from c0 = 10 on (the c0 >= 10 sqrt(g H) of section 4) the
// front Z(T) of successive c0 differs by less than a quarter particle spacing (dx / 4 = 1 / 80 in Z at
// a/dx = 20; the front is the foremost particle, so this is below the probe's own resolution), and the
// step from 5 to 10 changes it more than the step from 10 to 20 (the compressibility effect falls).
TEST(Stability, SoundSpeedSweepAtFixedViscosity) {
    const cases::RunOverrides base = coarseDamBreak();
    const double quarterSpacing = 0.25 / *base.resolution;
    std::vector<double> factors{5.0, 10.0, 20.0, 40.0}, differences;
    std::vector<std::vector<cases::FrontSample>> fronts;
    for (double factor : factors) {
        cases::RunOverrides o = base;
        o.c0Factor = factor;
        const double alpha = 0.02 * 10.0 / factor;
        o.alpha = alpha;
        const Outcome r = runDamBreak(o, "fixed_nu_c0_" + std::to_string(static_cast<int>(factor)));
        ASSERT_FALSE(r.stopped) << r.message;
        fronts.push_back(frontSeries(r));
        if (fronts.size() >= 2)
            differences.push_back(cases::rmsFrontDifference(fronts[fronts.size() - 2], fronts.back()));
        std::cout << "c0/sqrt(g 2a) = " << factor << ", alpha = " << alpha
                  << ": max |rho/rho0 - 1| = " << r.maxDensityDeviation << ", front RMS relative "
                  << front(r).rmsRelativeError;
        if (!differences.empty())
            std::cout << ", RMS Z difference to c0 factor " << factors[fronts.size() - 2] << ": "
                      << differences.back();
        std::cout << "\n";
    }
    ASSERT_EQ(differences.size(), 3u);
    EXPECT_GT(differences[0], differences[1]) << "c0 5 -> 10 against 10 -> 20";
    EXPECT_LT(differences[1], quarterSpacing) << "c0 10 -> 20";
    EXPECT_LT(differences[2], quarterSpacing) << "c0 20 -> 40";
}

// alpha = 0, 0.01, 0.1: each run is stable or detected, never NaNs in its frames (the monitor checks
// every step); the stable ones keep the density within 3% (section 4).
TEST(Stability, ArtificialViscositySweep) {
    for (double alpha : {0.0, 0.01, 0.1}) {
        cases::RunOverrides o = coarseDamBreak();
        o.alpha = alpha;
        std::ostringstream tag;
        tag << "alpha" << alpha;
        const Outcome r = runDamBreak(o, tag.str());
        std::cout << "alpha " << alpha << ": " << (r.stopped ? r.message : "stable")
                  << ", max |rho/rho0 - 1| " << r.maxDensityDeviation << "\n";
        if (r.stopped) {
            EXPECT_NE(r.message.find("stopped by the health monitor"), std::string::npos) << r.message;
        } else {
            EXPECT_LT(r.maxDensityDeviation, 0.03);
        }
        EXPECT_TRUE(std::isfinite(r.maxDensityDeviation));
    }
}

// Still water for 40 s (four times the validation run) at H/dx = 15: no spurious growth of kinetic
// energy. Check (proposed, VALIDATION.md section 1): the final kinetic energy below its peak, and the
// final max |v| below 1% of sqrt(g H).
TEST(Stability, LongStillWaterRun) {
    cases::RunOverrides o;
    o.resolution = 15;
    o.endTime = 40.0;
    cases::CaseSetup setup = cases::findCase("hydrostatic_tank")->make(o);
    const Outcome r = run(setup, "still_water");
    const double depth = cases::HydrostaticTankParams{}.depth;
    std::cout << "still water 40 s: kinetic energy peak " << r.peakKineticEnergy << " J/m, final "
              << r.finalKineticEnergy << " J/m, final max |v|/sqrt(gH) "
              << r.finalMaxSpeed / std::sqrt(9.81 * depth) << "\n";
    ASSERT_FALSE(r.stopped) << r.message;
    EXPECT_LT(r.finalKineticEnergy, r.peakKineticEnergy);
    EXPECT_LT(r.finalMaxSpeed / std::sqrt(9.81 * depth), 0.01);
}

// The towed body started impulsively (full speed at t = 0) and with the default ramp over 5 T/U, at
// T/dx = 2 for 10 T/U: the impulsive start must not blow particles off or into the body (section 5):
// no boundary particle lost, no fluid particle inside the body, and the run stable.
TEST(Stability, ImpulsiveAndRampedTransomStart) {
    for (double ramp : {0.0, 5.0}) {
        cases::TransomParams p;
        p.froude = 2.5;
        p.resolution = 2.0;
        p.rampTime = ramp;
        cases::RunOverrides o;
        o.endTime = 10.0 * p.draft / (p.froude * std::sqrt(9.81 * p.draft));
        cases::CaseSetup setup = cases::makeTransomSetup(p, o, "transom");
        auto* probe = dynamic_cast<cases::TransomProbe*>(setup.probes.front().get());
        const Outcome r = run(setup, ramp == 0.0 ? "transom_impulsive" : "transom_ramped");
        const cases::TransomResults res = probe->results();
        std::cout << (ramp == 0.0 ? "impulsive" : "ramped 5 T/U")
                  << " start: " << (r.stopped ? r.message : "stable") << ", max |rho/rho0 - 1| "
                  << r.maxDensityDeviation << ", most fluid inside the body " << res.maxFluidInBody
                  << ", boundary lost " << res.boundaryLost << "\n";
        EXPECT_FALSE(r.stopped) << r.message;
        EXPECT_EQ(res.boundaryLost, 0);
        EXPECT_EQ(res.maxFluidInBody, 0);
    }
}

namespace {

// The transom at T/dx = `resolution` with `develop` lambda0 of travel after the ramp and a window of
// `window` lambda0 (the wake behind the transom grows at the group velocity U/2); its figures are printed.
Outcome runTransom(double froude, double alpha, double resolution, double develop, double window,
                   cases::TransomResults& res) {
    cases::TransomParams p;
    p.froude = froude;
    p.alpha = alpha;
    p.resolution = resolution;
    p.developLengths = develop;
    p.windowLengths = window;
    cases::RunOverrides o;
    cases::CaseSetup setup = cases::makeTransomSetup(p, o, "transom");
    auto* probe = dynamic_cast<cases::TransomProbe*>(setup.probes.front().get());
    std::ostringstream tag;
    tag << "transom_fn" << froude << "_alpha" << alpha << "_res" << resolution;
    const Outcome r = run(setup, tag.str());
    res = probe->results();
    std::cout << "transom Fn_T = " << froude << ", alpha = " << alpha << ", T/dx = " << resolution << ", "
              << develop + window << " lambda0 after the ramp: " << (r.stopped ? r.message : "stable")
              << ", max |rho/rho0 - 1| " << r.maxDensityDeviation << ", lambda/lambda0 "
              << res.lambdaOverLambda0 << ", a1/T " << res.crests.a1 / p.draft
              << ", most fluid inside the body " << res.maxFluidInBody << ", boundary lost "
              << res.boundaryLost << "\n";
    return r;
}

} // namespace

// High Froude numbers (VALIDATION.md section 5: spray, isolated particles, long waves; check no lost
// wall particles and the wavelength still near lambda0). Fn_T = 3 (lambda0 = 56.5 T) and 4 (100 T) at
// T/dx = 2 for 0.75 lambda0 after the ramp, which fits the suite (the wake is too short for a
// wavelength): stable, no boundary particle lost, no fluid inside the body. The wavelength check at
// Fn_T = 3, with a developed wake (4 minutes on 2 threads), is the long validation's
// TransomValidation.HighFroude3 (tests/test_transom_validation.cpp), reported in tests/README.md.
TEST(Stability, TransomAtFroude3And4) {
    for (double froude : {3.0, 4.0}) {
        cases::TransomResults res;
        const Outcome r = runTransom(froude, 0.02, 2.0, 0.5, 0.25, res);
        EXPECT_FALSE(r.stopped) << "Fn_T " << froude << ": " << r.message;
        EXPECT_EQ(res.boundaryLost, 0) << "Fn_T " << froude;
        EXPECT_EQ(res.maxFluidInBody, 0) << "Fn_T " << froude;
    }
}

// No artificial viscosity on the transom (Fn_T = 2.5, 0.75 lambda0 after the ramp): stable or detected
// by the monitor with its message, never NaNs; if it runs, no boundary particle is lost.
TEST(Stability, TransomWithoutArtificialViscosity) {
    cases::TransomResults res;
    const Outcome r = runTransom(2.5, 0.0, 2.0, 0.5, 0.25, res);
    if (r.stopped) {
        EXPECT_NE(r.message.find("stopped by the health monitor"), std::string::npos) << r.message;
    } else {
        EXPECT_EQ(res.boundaryLost, 0);
    }
    EXPECT_TRUE(std::isfinite(r.maxDensityDeviation));
}

// The sliding hull (--hull slides) with water at rest against the transom's face, Fn_T = 0.7: in the
// towed tank 1.6 lambda0 deep at T/dx = 3 and 4.5, and in the channel at 4.5. Before the sliding walls
// kept the pressure along them (solver/wall_slip.hpp) each of these runs stirred itself up and was stopped
// by the health monitor within 0.5-3 s; each must now run to its end with no fluid in the body and no
// boundary particle lost. (Whether the face stays wet at this resolution is not checked here: at T/dx = 3
// the gripping hull's face runs dry as well, cases/transom/README.md.)
TEST(Stability, SlidingHullHoldsWaterAgainstTheTransomFace) {
    struct Run {
        double resolution;
        cases::Tank tank;
    };
    for (const Run& spec :
         {Run{3.0, cases::Tank::Towed}, Run{4.5, cases::Tank::Towed}, Run{4.5, cases::Tank::Channel}}) {
        cases::RunOverrides o;
        o.froude = 0.7;
        o.resolution = spec.resolution;
        o.hullSlides = true;
        o.tank = spec.tank;
        if (spec.tank == cases::Tank::Towed) {
            o.depth = 1.6;
            o.startGap = 2.0;
            o.ramp = 20.0;
        }
        cases::CaseSetup setup = cases::findCase("transom")->make(o);
        auto* probe = dynamic_cast<cases::TransomProbe*>(setup.probes.front().get());
        const bool towed = spec.tank == cases::Tank::Towed;
        const Outcome r = run(setup, std::string("wet_face_") + (towed ? "towed_" : "channel_") +
                                         std::to_string(static_cast<int>(10 * spec.resolution)));
        const cases::TransomResults res = probe->results();
        std::cout << "sliding hull, wet face, Fn_T 0.7, " << (towed ? "towed" : "channel") << ", T/dx "
                  << spec.resolution << ": " << (r.stopped ? r.message : "ran to its end") << ", dry "
                  << 100.0 * res.dryFraction << "%, most fluid inside the body " << res.maxFluidInBody
                  << ", boundary lost " << res.boundaryLost << "\n";
        EXPECT_FALSE(r.stopped) << r.message;
        EXPECT_EQ(res.maxFluidInBody, 0);
        EXPECT_EQ(res.boundaryLost, 0);
    }
}
