// Unit tests of the transom's wake metrics (crests, wavelength); the layout and settings are in
// test_transom_setup.cpp.
#include "cases/transom/wake_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace sph::cases;

TEST(WakeMetrics, TimeStatisticsSkipMissingSamples) {
    const std::vector<double> xi{0.0, 1.0};
    const std::vector<std::vector<double>> samples{{1.0, 2.0}, {3.0, std::nan("")}, {5.0, 4.0}};
    const WakeProfile p = timeStatistics(xi, samples);
    EXPECT_DOUBLE_EQ(p.mean[0], 3.0);
    EXPECT_DOUBLE_EQ(p.rms[0], std::sqrt(8.0 / 3.0));
    EXPECT_DOUBLE_EQ(p.mean[1], 3.0);
    EXPECT_DOUBLE_EQ(p.rms[1], 1.0);
}

TEST(WakeMetrics, CrestsOfASyntheticWake) {
    // eta = -cos(2 pi xi / lambda): a trough at the transom, crests at lambda/2 and 3 lambda/2.
    const double lambda0 = 25.0, lambda = 22.0, a = 0.9;
    WakeProfile p;
    for (double xi = 0; xi <= 3 * lambda0; xi += 0.5) {
        p.xi.push_back(xi);
        p.mean.push_back(-a * std::cos(2 * M_PI * xi / lambda));
        p.rms.push_back(xi == 10.0 ? 0.4 : 0.1);
    }
    const CrestMetrics m = analyseCrests(p, lambda0);
    ASSERT_TRUE(m.found);
    EXPECT_NEAR(m.xi1, 0.5 * lambda, 0.5);
    EXPECT_NEAR(m.xi2, 1.5 * lambda, 0.5);
    EXPECT_NEAR(m.lambda, lambda, 0.5);
    EXPECT_NEAR(m.a1, a, 0.01);
    EXPECT_NEAR(m.a2, a, 0.01);
    EXPECT_NEAR(m.trough, -a, 0.01);
    EXPECT_NEAR(m.slope1, 2 * M_PI * a / lambda, 0.01); // max |d eta / d xi| of a sinusoid
    EXPECT_NEAR(m.steepness, 2 * a / lambda, 0.01);
    EXPECT_DOUBLE_EQ(m.maxRms, 0.4);
    EXPECT_DOUBLE_EQ(m.xiMaxRms, 10.0);
}

// Each half of the window gets its own crests: the first three samples a wave of amplitude 0.5, the
// last four one of 1.5 (seven samples: the odd one goes to the second half); the whole window's
// crest is their mean, 1.07.
TEST(WakeMetrics, CrestsOfEachHalfOfTheWindow) {
    const double lambda0 = 25.0, lambda = 22.0;
    std::vector<double> xi;
    for (double x = 0; x <= 3 * lambda0; x += 0.5) xi.push_back(x);
    std::vector<std::vector<double>> samples;
    for (int k = 0; k < 7; ++k) {
        const double a = k < 3 ? 0.5 : 1.5;
        std::vector<double> row;
        for (double x : xi) row.push_back(-a * std::cos(2 * M_PI * x / lambda));
        samples.push_back(row);
    }
    const HalvesCrests h = crestsOfHalves(xi, samples, lambda0);
    ASSERT_TRUE(h.first.found);
    ASSERT_TRUE(h.second.found);
    EXPECT_NEAR(h.first.a1, 0.5, 0.01);
    EXPECT_NEAR(h.second.a1, 1.5, 0.01);
    EXPECT_NEAR(h.first.lambda, lambda, 0.5);
    EXPECT_NEAR(analyseCrests(timeStatistics(xi, samples), lambda0).a1, (3 * 0.5 + 4 * 1.5) / 7, 0.01);
}

TEST(WakeMetrics, FiniteDepthShortensTheWave) {
    // lambda = lambda0 tanh(2 pi d / lambda): 0.4% shorter at d = lambda0/2, about 7% at lambda0/4
    // (VALIDATION.md section 3.1).
    EXPECT_NEAR(finiteDepthWavelength(1.0, 0.5), 0.996, 0.001);
    EXPECT_NEAR(finiteDepthWavelength(1.0, 0.25), 0.93, 0.01);
    const double l = finiteDepthWavelength(1.0, 0.3);
    EXPECT_NEAR(l, std::tanh(2 * M_PI * 0.3 / l), 1e-12);
}
