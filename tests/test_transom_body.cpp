// Unit tests of the transom body's particles and the walls that slide: the body's surface has no hole,
// the channel's floor slides, and the hull's tangents (--hull).
#include "cases/case.hpp"
#include "cases/transom/transom.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace sph;
using namespace sph::cases;

// The body's surface has no hole a fluid particle fits into: walking the outline dx/2 inside it (the
// transom face, the bottom, the knuckle, the sloped bow, the stem, the vertical bow face) in steps of
// dx/20, the nearest body particle is never farther than 0.6 dx (0.5 dx on a lattice row; the hole
// the slope layers used to leave at the knuckle gave 0.63-0.84 dx), on the whole outline at every
// resolution. Where the layers' tops and the face's lattice column interleave (half-integer T/dx, the
// paper's 10.77) a spot 0.74 (0.65) dx from the nearest particle was left on the vertical face
// until one particle closed it; the T/dx = 2.5 transom let a fluid particle in there.
TEST(Transom, BodySurfaceHasNoHoles) {
    for (Bow bow : {Bow::Stem, Bow::Ramp})
        for (double resolution : {2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 10.77}) { // 10.77: ~the paper's
            TransomParams p;
            p.froude = 2.0;
            p.resolution = resolution;
            p.bow = bow;
            p.tank = Tank::Towed; // the hull is Body there (Wall in the channel), the outline the same
            shapeBow(p);
            const CaseSetup setup = makeTransomSetup(p, RunOverrides{}, "transom");
            const TransomLayout L = transomLayout(p);
            const double dx = L.dx;
            const double T = L.T;
            std::vector<Vec> body;
            for (int i = 0; i < setup.particles.size(); ++i)
                if (setup.particles.type[i] == ParticleType::Body) body.push_back(setup.particles.r[i]);
            // The outline dx/2 inside, relative to the transom face, as a polyline.
            const double in = 0.5 * dx;
            const double knuckleX = (p.bodyLength - p.bowLength) * T;
            const double slope = (1.0 + p.bowTop) / p.bowLength;
            const double rise = in * std::sqrt(1.0 + slope * slope); // the inset slope lies this much higher
            const std::vector<Vec> outline{Vec(in, p.freeboard * T - in), Vec(in, -T + in),
                                           Vec(knuckleX - (rise - in) / slope, -T + in),
                                           Vec(p.bodyLength * T - in, p.bowTop * T + rise - slope * in),
                                           Vec(p.bodyLength * T - in, p.freeboard * T - in)};
            double worst = 0.0;
            Vec worstAt = Vec::Zero();
            for (std::size_t k = 0; k + 1 < outline.size(); ++k) {
                const Vec a = outline[k];
                const Vec b = outline[k + 1];
                const int steps = static_cast<int>(std::ceil((b - a).norm() / (0.05 * dx)));
                for (int s = 0; s <= steps; ++s) {
                    const Vec q = a + (b - a) * (static_cast<double>(s) / steps);
                    const Vec at = q + Vec(L.transomStart, 0.0);
                    double nearest = 1e30;
                    for (const Vec& r : body) nearest = std::min(nearest, (r - at).norm());
                    if (nearest > worst) {
                        worst = nearest;
                        worstAt = q;
                    }
                }
            }
            EXPECT_LE(worst, 0.6 * dx)
                << toString(bow) << " bow, T/dx = " << resolution << ": a hole at xi = " << worstAt.x() / T
                << " T, y = " << worstAt.y() / T << " T (nearest body particle " << worst / dx << " dx away)";
        }
}

// The channel's floor (the belt, type Body) slides by default: each of its particles has the tangent along
// the stream, and no other particle has one; --floor grips and --scheme paper (the paper's plain particle
// walls) leave every particle gripping; --floor is refused for the towed tank, whose floor is a wall.
TEST(Transom, ChannelFloorSlidesUnlessAskedToGrip) {
    TransomParams p;
    p.resolution = 2.0;
    auto slidingCount = [&](const RunOverrides& o) {
        const CaseSetup setup = makeTransomSetup(p, o, "transom_fn2.5");
        const ParticleSet& ps = setup.particles;
        int sliding = 0, belt = 0;
        EXPECT_TRUE(ps.slip.empty() || static_cast<int>(ps.slip.size()) == ps.size());
        for (int a = 0; a < ps.size(); ++a) {
            belt += ps.type[a] == ParticleType::Body;
            if (ps.slip.empty() || (ps.slip[a].x == 0.0f && ps.slip[a].y == 0.0f)) continue;
            EXPECT_EQ(ps.type[a], ParticleType::Body) << "only the belt slides";
            EXPECT_EQ(ps.slip[a].x, 1.0f);
            EXPECT_EQ(ps.slip[a].y, 0.0f);
            ++sliding;
        }
        EXPECT_GT(belt, 0);
        return sliding == belt ? 1 : sliding == 0 ? 0 : -1; // all, none, or some of the belt
    };
    EXPECT_EQ(slidingCount(RunOverrides{}), 1);
    RunOverrides grips;
    grips.floorSlides = false;
    EXPECT_EQ(slidingCount(grips), 0);
    RunOverrides paper;
    paper.scheme = Scheme::Paper;
    EXPECT_EQ(slidingCount(paper), 0);
    paper.floorSlides = true; // a single option refines the paper's scheme
    EXPECT_EQ(slidingCount(paper), 1);
    RunOverrides towed;
    towed.tank = Tank::Towed;
    towed.floorSlides = true;
    EXPECT_THROW(makeTransomSetup(p, towed, "transom_fn2.5"), std::invalid_argument);
}

// The hull's tangents (--hull slides): the side of the outline nearest a point, the bottom's on the
// transom edge's diagonal (the rule's tie), the nearer side's either side of the knuckle, the slope's on
// the bow, vertical on the transom's face.
TEST(Transom, HullTangentIsTheNearestSidesBottomFirstAtCorners) {
    TransomParams p; // the ramp bow: 15 T long, the slope over the last 7.5 T up to 1.5 T above the water
    const double T = 2.0;
    const Vec slope = Vec(7.5, 2.5).normalized();
    auto expectTangent = [&](double xRel, double y, const Vec& expected) {
        const Vec t = transomHullTangent(p, T, xRel, y);
        EXPECT_NEAR(t.x(), expected.x(), 1e-12) << xRel << ", " << y;
        EXPECT_NEAR(t.y(), expected.y(), 1e-12) << xRel << ", " << y;
    };
    expectTangent(3.0 * T, -0.9 * T, Vec(1, 0));  // above the flat bottom
    expectTangent(0.1 * T, -0.5 * T, Vec(0, 1));  // inside the transom's face
    expectTangent(0.1 * T, -0.9 * T, Vec(1, 0));  // the edge's diagonal: the bottom's
    expectTangent(0.05 * T, -0.9 * T, Vec(0, 1)); // nearer the face
    expectTangent(-0.2 * T, -1.2 * T, Vec(1, 0)); // behind and below the edge: the bottom's end
    expectTangent(11.0 * T, -0.5 * T, slope);     // inside the bow's slope
    expectTangent(14.9 * T, 2.0 * T, Vec(0, 1));  // the stem above the slope
    expectTangent(7.4 * T, -0.9 * T, Vec(1, 0));  // either side of the knuckle
    expectTangent(8.0 * T, -0.9 * T, slope);
}

// The hull grips by default; --hull slides gives each of its particles (type Wall in the channel, Body
// in the towed tank) a unit tangent along its nearest side, so that the bottom's outer row slides along
// the stream and the transom's outer column along the vertical; --scheme paper grips.
TEST(Transom, HullSlidesOnlyWhenAsked) {
    TransomParams p;
    p.resolution = 2.0;
    auto hullTangents = [&](const RunOverrides& o, Tank tank) {
        RunOverrides run = o;
        run.tank = tank;
        TransomParams q = p;
        setTank(q, tank);
        const CaseSetup setup = makeTransomSetup(q, run, "transom_fn2.5");
        const TransomLayout L = transomLayout(q);
        const ParticleSet& ps = setup.particles;
        int hull = 0, sliding = 0, bottomRow = 0, faceColumn = 0;
        for (int a = 0; a < ps.size(); ++a) {
            if (ps.type[a] != L.hullType()) continue; // the channel's belt and the towed tank's walls
            ++hull;
            if (ps.slip.empty() || (ps.slip[a].x == 0.0f && ps.slip[a].y == 0.0f)) continue;
            ++sliding;
            EXPECT_NEAR(std::hypot(ps.slip[a].x, ps.slip[a].y), 1.0, 1e-6); // float storage
            const double xRel = ps.r[a].x() - L.transomStart, y = ps.r[a].y();
            if (y < -L.T + L.dx && xRel > 1.0 * L.dx && xRel < 5.0 * L.T) {
                ++bottomRow;
                EXPECT_EQ(ps.slip[a].x, 1.0f);
                EXPECT_EQ(ps.slip[a].y, 0.0f);
            }
            if (xRel < L.dx && y > -L.T + 1.0 * L.dx && y < 0.0) {
                ++faceColumn;
                EXPECT_EQ(ps.slip[a].x, 0.0f);
                EXPECT_EQ(ps.slip[a].y, 1.0f);
            }
        }
        EXPECT_GT(hull, 0);
        if (sliding == 0) return 0;
        EXPECT_EQ(sliding, hull) << "every hull particle slides";
        EXPECT_GT(bottomRow, 0);
        EXPECT_GT(faceColumn, 0);
        return 1;
    };
    RunOverrides slides;
    slides.hullSlides = true;
    RunOverrides paper = slides;
    paper.scheme = Scheme::Paper;
    paper.hullSlides.reset();
    for (Tank tank : {Tank::Channel, Tank::Towed}) {
        EXPECT_EQ(hullTangents(RunOverrides{}, tank), 0);
        EXPECT_EQ(hullTangents(slides, tank), 1);
        EXPECT_EQ(hullTangents(paper, tank), 0);
    }
}
