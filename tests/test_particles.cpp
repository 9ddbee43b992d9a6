// Unit tests of the particle set's field list: resize and reorder.
#include "solver/particles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace sph;

TEST(ParticleSet, ReorderPreservesIdFieldPairs) {
    ParticleSet ps;
    for (int i = 0; i < 50; ++i)
        ps.add(Vec(i, -i), Vec(2 * i, 3 * i), 1000.0 + i, 0.5 * i,
               i % 3 ? ParticleType::Fluid : ParticleType::Wall);
    // Step-start copies are in use once set (a predictor-corrector's step sets all three).
    ps.rStart.resize(50);
    ps.rhoStart.resize(50);
    for (int i = 0; i < 50; ++i) {
        ps.rStart[i] = Vec(7 * i, 0);
        ps.rhoStart[i] = 10.0 * i;
    }
    std::vector<int> perm(50);
    for (int i = 0; i < 50; ++i) perm[i] = i;
    std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
    ps.reorder(perm, true);
    for (int k = 0; k < 50; ++k) {
        const int i = ps.id[k];
        EXPECT_EQ(i, perm[k]);
        EXPECT_EQ(ps.r[k], Vec(i, -i));
        EXPECT_EQ(ps.v[k], Vec(2 * i, 3 * i));
        EXPECT_EQ(ps.rho[k], 1000.0 + i);
        EXPECT_EQ(ps.m[k], 0.5 * i);
        EXPECT_EQ(ps.type[k], i % 3 ? ParticleType::Fluid : ParticleType::Wall);
        EXPECT_EQ(ps.rStart[k], Vec(7 * i, 0));
        EXPECT_EQ(ps.rhoStart[k], 10.0 * i);
    }
}

// Every field is sized to the particle count but a history or step-start copy or a property, which waits
// for its first use (Verlet keeps no step start of v and rho: 24 bytes per particle; a case without
// sliding walls no tangents: 8).
TEST(ParticleSet, EveryFieldHasTheParticleCount) {
    ParticleSet ps;
    ps.resize(17);
    int fields = 0, history = 0, stepStart = 0, properties = 0;
    ParticleSet::forEachField(ps, [&](std::string_view name, FieldRole role, const auto& f) {
        const bool unused =
            role == FieldRole::History || role == FieldRole::StepStart || role == FieldRole::Property;
        EXPECT_EQ(f.size(), unused ? 0u : 17u) << name << " (empty until used)";
        ++fields;
        history += role == FieldRole::History;
        stepStart += role == FieldRole::StepStart;
        properties += role == FieldRole::Property;
    });
    EXPECT_EQ(fields, 23);
    EXPECT_EQ(history, 2);
    EXPECT_EQ(stepStart, 3);
    EXPECT_EQ(properties, 1);
    ps.slip.resize(17); // in use: carried through a reorder with its particle
    ps.slip[3] = {1.0f, 0.0f};
    std::vector<int> perm(17);
    for (int k = 0; k < 17; ++k) perm[k] = 16 - k;
    ps.reorder(perm, false);
    EXPECT_EQ(ps.slip[13].x, 1.0f);
    EXPECT_EQ(ps.slip[3].x, 0.0f);
    ps.rStart.assign(17, Vec::Zero()); // in use: sized with the rest from now on
    ps.resize(20);
    EXPECT_EQ(ps.rStart.size(), 20u);
    EXPECT_TRUE(ps.vStart.empty());
}

// The Verlet integrator's history, once in use, is sized, reordered and appended to like the state.
TEST(ParticleSet, HistoryInUseFollowsTheParticles) {
    ParticleSet ps;
    for (int i = 0; i < 4; ++i) ps.add(Vec(i, 0), Vec::Zero(), 1000.0, 1.0, ParticleType::Fluid);
    ps.rhoPrevious = {10.0, 11.0, 12.0, 13.0};
    ps.vPrevious = {Vec(0, 1), Vec(1, 1), Vec(2, 1), Vec(3, 1)};
    ps.reorder({3, 1, 2}, false); // drops particle 0
    EXPECT_EQ(ps.rhoPrevious, (std::vector<Real>{13.0, 11.0, 12.0}));
    EXPECT_EQ(ps.vPrevious[0], Vec(3, 1));
    EXPECT_EQ(ps.p.size(), 3u) << "a field the reorder does not carry still has every particle";
    ps.add(Vec(9, 0), Vec::Zero(), 1000.0, 1.0, ParticleType::Fluid);
    ASSERT_EQ(ps.rhoPrevious.size(), 4u);
    EXPECT_EQ(ps.rhoPrevious[3], 0.0);
}
