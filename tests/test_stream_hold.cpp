// Unit tests of the open channel's stream hold (solver/stream_hold.hpp): the zone's water measured on a
// lattice (exact), and the hold's rate, zero where the water passes at the speed asked, whatever its level.
#include "cases/geometry.hpp"
#include "solver/stream_hold.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;

namespace {

// Water d = 0.4 m deep on the dx = 0.04 m lattice over x in [0, 4], moving at (-1.3, 0.2) m/s.
ParticleSet movingWater() {
    ParticleSet ps;
    cases::addFluidBlock(ps, Vec(0.0, -0.4), Vec(4.0, 0.0), 0.04, [](Real) { return 1000.0; });
    for (Vec& v : ps.v) v = Vec(-1.3, 0.2);
    return ps;
}

} // namespace

// The lattice's particles sample sin^2 at the midpoints of equal cells over whole half-periods, whose mean
// is 1/2 exactly: the level is the still one and the speed the particles', to round-off.
TEST(StreamHold, ZoneWaterIsTheLatticesLevelAndSpeed) {
    ParticleSet ps = movingWater();
    const ZoneWater w = zoneWater(ps, 1.0, 3.0, 0.04, 0.4, Vec(-1.0, 0.0));
    EXPECT_NEAR(w.level, 0.0, 1e-9);
    EXPECT_NEAR(w.speed, 1.3, 1e-12);
    // One more row over the zone, moving faster, raises its level by dx and its mean speed by the row's
    // share of the weight (1 in 11 rows); wall particles there count for nothing.
    for (int i = 0; i < 50; ++i) {
        ps.add(Vec(1.0 + (i + 0.5) * 0.04, 0.02), Vec(-2.4, 0.0), 1000.0, 1.6, ParticleType::Fluid);
        ps.add(Vec(1.0 + (i + 0.5) * 0.04, -0.42), Vec::Zero(), 1000.0, 1.6, ParticleType::Wall);
    }
    const ZoneWater raised = zoneWater(ps, 1.0, 3.0, 0.04, 0.4, Vec(-1.0, 0.0));
    EXPECT_NEAR(raised.level, 0.04, 1e-9);
    EXPECT_NEAR(raised.speed, (10.0 * 1.3 + 2.4) / 11.0, 1e-12);
    const ZoneWater empty = zoneWater(ps, 5.0, 6.0, 0.04, 0.4, Vec(-1.0, 0.0));
    EXPECT_NEAR(empty.level, -0.4, 1e-12);
    EXPECT_EQ(empty.speed, 0.0);
}

TEST(StreamHold, RateVanishesWhereTheWaterPassesAtTheSpeedAsked) {
    const StreamHold hold{7.83, 10.0, 30.0, 2.0, 0.0};
    // A known afflux: the water 0.1 m above the still level, at the speed asked: no change.
    EXPECT_EQ(streamHoldRate(hold, {0.1, 7.83}), 0.0);
    EXPECT_EQ(streamHoldRate(hold, {0.0, 7.83}), 0.0);
    // 10% slower: the stream speeds up at a tenth of the speed per time constant; 10% faster, slows.
    EXPECT_NEAR(streamHoldRate(hold, {0.1, 0.9 * 7.83}), 0.1 * 7.83 / 2.0, 1e-12);
    EXPECT_NEAR(streamHoldRate(hold, {0.1, 1.1 * 7.83}), -0.1 * 7.83 / 2.0, 1e-12);
    // No hold: no rate.
    EXPECT_EQ(streamHoldRate(StreamHold{}, {0.1, 0.5 * 7.83}), 0.0);
}
