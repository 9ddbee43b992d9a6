// Validation against VALIDATION.md: hydrostatic pressure (section 1) and the Martin & Moyce dam-break
// front (section 2), each at the case's default resolution. The figures are printed.
#include "cases/dam_break.hpp"
#include "cases/hydrostatic_tank.hpp"
#include "cases/registry.hpp"
#include "cases/run/run_case.hpp"
#include "read_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace sph;
using sph::test::readCsv;
namespace fs = std::filesystem;

namespace {

fs::path runDefault(const std::string& name, const cases::RunOverrides& o = {}, const std::string& tag = "") {
    const fs::path dir = fs::temp_directory_path() / ("sph_omp_validation_" + name + tag);
    fs::remove_all(dir);
    cases::CaseSetup setup = cases::findCase(name)->make(o);
    cases::runCase(setup, dir, std::cout);
    return dir;
}

} // namespace

// VALIDATION.md section 1: p = rho0 g (H - y) at rest. Tolerances (proposed there): pressure within 3%
// of rho0 g H in the interior (two smoothing lengths from the walls, away from the boundary
// particles' gap), kinetic energy decaying and small: max |v| below 1% of sqrt(g H) at the end.
// Run with each boundary model: the paper's dynamic boundary, the wall pressure extrapolated from the
// fluid (Adami et al. 2012), and the combined one (dynamic, raised to the extrapolated pressure).
class HydrostaticTank : public ::testing::TestWithParam<BoundaryModel> {};

TEST_P(HydrostaticTank, SettlesToHydrostaticPressure) {
    cases::RunOverrides o;
    o.boundary = GetParam();
    const fs::path dir = runDefault("hydrostatic_tank", o, "_" + toString(GetParam()));
    const auto profile = readCsv(dir / "pressure_profile.csv");
    cases::HydrostaticTankParams p;
    double maxError = 0.0, sum2 = 0.0;
    int n = 0;
    const double margin = 2.0 * 1.3 * p.depth / p.resolution;
    for (const auto& row : profile) {
        if (row[1] < margin || row[0] < margin || row[0] > p.length - margin) continue;
        maxError = std::max(maxError, std::abs(row[4]));
        sum2 += row[4] * row[4];
        ++n;
    }
    const auto diag = readCsv(dir / "diagnostics.csv");
    double peakEnergy = 0.0;
    for (const auto& row : diag) peakEnergy = std::max(peakEnergy, row[3]);
    const double finalEnergy = diag.back()[3];
    const double finalSpeed = diag.back()[5] / std::sqrt(9.81 * p.depth);
    std::cout << "hydrostatic (" << toString(GetParam()) << " boundary): " << n
              << " interior particles, max |p - p_exact| / (rho0 g H) = " << maxError
              << ", RMS = " << std::sqrt(sum2 / n) << "; kinetic energy peak " << peakEnergy << " J/m, final "
              << finalEnergy << " J/m; final max |v| / sqrt(gH) = " << finalSpeed << "\n";
    EXPECT_GT(n, 1000);
    EXPECT_LT(maxError, 0.03);
    EXPECT_LT(finalEnergy, peakEnergy);
    EXPECT_LT(finalSpeed, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Validation, HydrostaticTank,
                         ::testing::Values(BoundaryModel::Dynamic, BoundaryModel::PressureExtrapolation,
                                           BoundaryModel::Combined),
                         [](const auto& param) { return toString(param.param); });

// VALIDATION.md section 2. Tolerance: two established SPH codes with artificial viscosity show an RMS
// relative front error of 5-14% on this case (they run ahead of the experiment), and digitisations
// differ by 5-10%; we require RMS relative error <= 15%. Front speed: within [1.2, 2.0] (2.0 = Ritter's
// ideal bound 2 sqrt(gH); the experiment fits 1.32).
class DamBreak : public ::testing::TestWithParam<Integrator> {};

TEST_P(DamBreak, FrontAgainstMartinMoyce) {
    cases::RunOverrides o;
    o.integrator = GetParam();
    const fs::path dir = runDefault("dam_break", o, "_" + toString(GetParam()));
    std::vector<cases::FrontSample> series;
    for (const auto& row : readCsv(dir / "front.csv")) series.push_back({row[0], row[1]});
    const cases::FrontComparison c = cases::compareWithMartinMoyce(series);
    std::cout << "dam break: " << c.points << " table points, RMS(Z_sph - Z_exp) = " << c.rmsError
              << ", RMS relative = " << c.rmsRelativeError << ", dZ/dT = " << c.frontSpeed << " (experiment "
              << c.experimentSpeed << ")\n";
    EXPECT_EQ(c.points, 15);
    EXPECT_LE(c.rmsRelativeError, 0.15);
    EXPECT_GE(c.frontSpeed, 1.2);
    EXPECT_LE(c.frontSpeed, 2.0);
}

// The paper's predictor-corrector, and Verlet's one evaluation a step against the same bounds.
INSTANTIATE_TEST_SUITE_P(EveryIntegrator, DamBreak,
                         ::testing::Values(Integrator::PredictorCorrector, Integrator::Verlet),
                         [](const auto& info) {
                             return info.param == Integrator::Verlet ? "Verlet" : "PredictorCorrector";
                         });
