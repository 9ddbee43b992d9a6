// Unit tests of the rules that read the transom's flow: the free surface, the wetted face, the water
// under the bottom and ahead of the bow.
#include "cases/transom/bottom_contact.hpp"
#include "cases/transom/bottom_pressure.hpp"
#include "cases/transom/face_wetting.hpp"
#include "cases/transom/free_surface.hpp"
#include "cases/transom/transom_probe.hpp"
#include "cases/transom/upstream_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace sph;
using namespace sph::cases;

TEST(FreeSurface, FindsTheTopOfAColumnAndSkipsSpray) {
    const double dx = 0.1;
    std::vector<Vec> fluid;
    // Water from y = -1 to a surface at y = 0.5 x (for x in [0, 2)), on the dx lattice.
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 40; ++j) {
            const Vec p((i + 0.5) * dx, -1.0 + (j + 0.5) * dx);
            if (p.y() < 0.5 * p.x()) fluid.push_back(p);
        }
    fluid.emplace_back(0.55, 2.0); // a droplet far above
    fluid.emplace_back(0.56, 2.05);
    SurfaceRule rule;
    rule.halfWidth = 0.05;
    rule.radius = 0.26;
    rule.dx = dx;
    const std::vector<double> xs{0.55, 1.05, 1.55, 5.0};
    const std::vector<double> eta = surfaceElevation(fluid, xs, rule);
    for (int k = 0; k < 3; ++k) {
        // The top particle of column x is the highest lattice row below 0.5 x; eta is its top, + dx/2.
        double top = -1.0 + 0.5 * dx;
        while (top + dx < 0.5 * xs[k]) top += dx;
        EXPECT_NEAR(eta[k], top + 0.5 * dx, 1e-9) << "x = " << xs[k]; // not the droplet at y = 2
    }
    EXPECT_TRUE(std::isnan(eta[3])); // no water there
}

// A face whose lower edge is at y = 0, the strip behind it x in [-0.3, 0): water standing on it to
// y = 0.6, a roof of water over an air gap from 1.0 to 1.2 (a breaker over the cavity), spray above;
// or the water leaving the edge (a dry face) with a roof above it, or spray at the edge over a cavity.
TEST(FaceWetting, CountsOnlyTheWaterStandingOnTheFace) {
    const double dx = 0.1;
    auto column = [&](double from, double to, std::vector<Vec>& fluid) {
        for (int i = -3; i < 6; ++i) // the strip and 3 dx beyond it on each side
            for (double y = from + 0.5 * dx; y < to; y += dx) fluid.emplace_back(-0.3 + (i + 0.5) * dx, y);
    };
    SurfaceRule water;
    water.radius = 0.26;
    water.dx = dx;
    const FaceRule rule{-0.3, 0.0, 0.0, 1.5 * dx, water};
    std::vector<Vec> wet, dry, droplet;
    column(-0.5, 0.6, wet); // the water below the edge too, as under the body
    column(1.0, 1.2, wet);
    wet.emplace_back(-0.15, 2.0);
    EXPECT_NEAR(wettedFaceHeight(wet, rule), 0.6, 1e-9);
    column(-0.5, 0.0, dry); // the water leaves the edge: the face is dry under the roof
    column(0.4, 0.6, dry);
    // (The highest particle with water below it, the rule before 2026-12-15, read this roof as 0.6.)
    EXPECT_EQ(wettedFaceHeight(dry, rule), 0.0);
    column(-1.0, -0.5, droplet);       // the water has dropped 0.5 below the edge
    droplet.emplace_back(-0.15, 0.05); // two particles of spray at the edge: not water
    droplet.emplace_back(-0.15, 0.18);
    EXPECT_EQ(wettedFaceHeight(droplet, rule), 0.0);
    EXPECT_EQ(wettedFaceHeight({}, rule), 0.0);
    std::vector<Vec> outside = wet;
    for (Vec& p : outside) p.x() += 2.0; // all of it beyond the strip
    EXPECT_EQ(wettedFaceHeight(outside, rule), 0.0);
}

// The transom's face rule reads the same water at every resolution: the water rising 0.6-1.4 T behind a
// dry face is not the face's (the rule's strip of 3 dx before 2026-12-18 was 1.5 T and 1 T wide at T/dx
// 2 and 3 and counted it: wetted 0.6 T), while water touching the face to 0.45 T above its edge wets it
// at T/dx 2, 3 and 4.5 (to the spacing, the height's resolution).
TEST(FaceWetting, TheTransomsStripIsTheSameShareOfTheDraftAtEveryResolution) {
    const double T = 1.0, xt = 0.0;
    for (const double resolution : {2.0, 3.0, 4.5}) {
        const double dx = T / resolution;
        SurfaceRule water;
        water.radius = 2.0 * 1.3 * dx;
        water.dx = dx;
        const FaceRule rule = transomFaceRule(xt, T, water);
        // Water at x in [xt - to, xt - from] behind the face up to `top`, and the water below the edge.
        auto lattice = [&](double from, double to, double top) {
            std::vector<Vec> fluid;
            for (double x = xt - 0.5 * dx; x > xt - 4.0 * T; x -= dx)
                for (double y = -2.0 * T + 0.5 * dx; y < (xt - x > from && xt - x < to ? top : -T); y += dx)
                    fluid.emplace_back(x, y);
            return fluid;
        };
        EXPECT_EQ(wettedFaceHeight(lattice(0.6 * T, 1.4 * T, -0.4 * T), rule), 0.0) << "T/dx " << resolution;
        const double wetted = wettedFaceHeight(lattice(0.0, 1.0 * T, -0.55 * T), rule);
        EXPECT_GE(wetted, TransomProbe::kDryHeight * T) << "T/dx " << resolution;
        EXPECT_NEAR(wetted, 0.45 * T, dx) << "T/dx " << resolution;
    }
}

TEST(BottomContact, GapsUnderAFlatBottom) {
    const double dx = 0.1, bottom = 0.0;
    std::vector<Vec> fluid;
    // Under a bottom at y = 0: water touching it for x in [0, 1), its top 0.6 below it for x in [1, 2),
    // none for x in [2, 3) but a droplet; and water above the bottom's level (not under it) at x in [1, 2).
    for (int i = 0; i < 30; ++i)
        for (int j = 0; j < 20; ++j) {
            const Vec p((i + 0.5) * dx, -2.0 + (j + 0.5) * dx);
            if (p.x() < 1.0 || (p.x() < 2.0 && p.y() < -0.6)) fluid.push_back(p);
            if (p.x() >= 1.0 && p.x() < 2.0 && j < 5) fluid.emplace_back(p.x(), 0.05 + j * dx);
        }
    fluid.emplace_back(2.55, -0.1); // a droplet under the bottom: skipped by the rule
    SurfaceRule rule;
    rule.halfWidth = 0.25;
    rule.radius = 0.26;
    rule.dx = dx;
    rule.yMin = -3.0;
    const BottomContact c = bottomContact(fluid, {0.5, 1.5, 2.5}, bottom, 0.25, rule);
    // Gaps 0, 0.6 and, with no water above yMin, bottom - yMin = 3: mean 1.2; one station of three wet.
    EXPECT_NEAR(c.meanGap, (0.0 + 0.6 + 3.0) / 3.0, 1e-9);
    EXPECT_NEAR(c.wettedFraction, 1.0 / 3.0, 1e-12);
}

// The pressure under a flat bottom at y = -1 less hydrostatic: still water's hydrostatic pressure reads 0,
// a uniform excess reads itself; only the water within the depth below the bottom and between x0 and x1
// counts (the water beside it, above it and deeper carries a different pressure here), and none gives NaN.
TEST(BottomPressure, ThePressureUnderTheBottomLessHydrostatic) {
    const double rho0g = 1000.0 * 9.81, dx = 0.1;
    std::vector<Vec> fluid;
    std::vector<Real> still, raised;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 30; ++j) {
            const Vec r(-1.0 + (i + 0.5) * dx, -3.0 + (j + 0.5) * dx);
            const bool counted = r.x() >= 0.0 && r.x() <= 2.0 && r.y() < -1.0 && r.y() >= -2.0;
            fluid.push_back(r);
            still.push_back(-rho0g * r.y());
            raised.push_back(-rho0g * r.y() + (counted ? 500.0 : 1e6));
        }
    EXPECT_NEAR(bottomPressure(fluid, still, 0.0, 2.0, -1.0, 1.0, rho0g), 0.0, 1e-9);
    EXPECT_NEAR(bottomPressure(fluid, raised, 0.0, 2.0, -1.0, 1.0, rho0g), 500.0, 1e-9);
    EXPECT_TRUE(std::isnan(bottomPressure(fluid, still, 5.0, 6.0, -1.0, 1.0, rho0g)));
}

// Water ahead of the bow: a layer whose surface stands at 0.3 for x in [0, 4) and at 0.1 for x in [4, 8),
// moving at 0.5 m/s (and, below y = -1, at 0.1 m/s): over [2, 6) the level is the bins' mean 0.2 and the
// speed the mean over every particle there; a region without water gives NaN; the effective Froude
// number is the body's speed relative to that water over the depth of its bottom below the level.
TEST(UpstreamState, LevelAndSpeedOfTheWaterAhead) {
    const double dx = 0.1;
    std::vector<Vec> fluid, velocity;
    for (int i = 0; i < 80; ++i)
        for (int j = 0; j < 40; ++j) {
            const double x = (i + 0.5) * dx, top = x < 4.0 ? 0.3 : 0.1, y = top - (j + 0.5) * dx;
            fluid.emplace_back(x, y);
            velocity.emplace_back(y < -1.0 ? 0.1 : 0.5, 0.0);
        }
    SurfaceRule rule;
    rule.radius = 0.26;
    rule.dx = dx;
    rule.halfWidth = 0.25;
    const UpstreamState s = upstreamState(fluid, velocity, 2.0, 6.0, 0.5, rule);
    EXPECT_NEAR(s.level, 0.2, 1e-9);
    double sum = 0.0;
    int n = 0;
    for (size_t k = 0; k < fluid.size(); ++k)
        if (fluid[k].x() >= 2.0 && fluid[k].x() < 6.0) sum += velocity[k].x(), ++n;
    EXPECT_NEAR(s.speed, sum / n, 1e-12);
    EXPECT_GT(s.speed, 0.1);
    EXPECT_LT(s.speed, 0.5);
    const UpstreamState none = upstreamState(fluid, velocity, 9.0, 12.0, 0.5, rule);
    EXPECT_TRUE(std::isnan(none.level));
    EXPECT_TRUE(std::isnan(none.speed));
    const UpstreamState still{0.0, 0.0};
    EXPECT_NEAR(effectiveFroude(2.0 * std::sqrt(9.81), 1.0, 9.81, still), 2.0, 1e-12);
    const UpstreamState raised{0.44, 0.1 * 2.0 * std::sqrt(9.81)};
    EXPECT_NEAR(effectiveFroude(2.0 * std::sqrt(9.81), 1.0, 9.81, raised), 2.0 * 0.9 / 1.2, 1e-12);
}
