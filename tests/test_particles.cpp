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

TEST(ParticleSet, EveryFieldHasTheParticleCount) {
    ParticleSet ps;
    ps.resize(17);
    int fields = 0, history = 0;
    ParticleSet::forEachField(ps, [&](std::string_view name, FieldRole role, const auto& f) {
        EXPECT_EQ(f.size(), role == FieldRole::History ? 0u : 17u)
            << name << " (a history: empty until used)";
        ++fields;
        history += role == FieldRole::History;
    });
    EXPECT_EQ(fields, 22);
    EXPECT_EQ(history, 2);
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
    ps.add(Vec(9, 0), Vec::Zero(), 1000.0, 1.0, ParticleType::Fluid);
    ASSERT_EQ(ps.rhoPrevious.size(), 4u);
    EXPECT_EQ(ps.rhoPrevious[3], 0.0);
}
