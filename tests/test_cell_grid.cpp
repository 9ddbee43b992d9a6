// Unit tests of the cell grid against the brute-force oracle.
#include "neighbors/brute_force.hpp"
#include "neighbors/cell_grid.hpp"
#include "neighbors/neighbor_count.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace sph::neighbors;

namespace {

// Neighbours (within radius) of every input point found through the grid, in input indices.
std::vector<std::vector<int>> gridNeighbors(const std::vector<Point>& x, double radius, const Box& box,
                                            double cellSize) {
    CellGrid grid;
    grid.build(x, cellSize, box);
    const auto& perm = grid.permutation();
    std::vector<Point> sorted(x.size());
    for (size_t k = 0; k < x.size(); ++k) sorted[k] = x[perm[k]];
    std::vector<std::vector<int>> result(x.size());
    for (size_t k = 0; k < x.size(); ++k)
        grid.forEachNeighborRange(grid.cellOf(static_cast<int>(k)), [&](int begin, int end) {
            for (int b = begin; b < end; ++b)
                if ((sorted[k] - sorted[b]).squaredNorm() < radius * radius)
                    result[perm[k]].push_back(perm[b]);
        });
    for (auto& list : result) std::sort(list.begin(), list.end());
    return result;
}

// n points uniform in [0, 1]^2.
std::vector<Point> randomPoints(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Point> x(n);
    for (auto& p : x) p = Point(u(rng), u(rng));
    return x;
}

void expectMatchesBruteForce(const std::vector<Point>& x, double radius, const Box& box, double cellSize) {
    EXPECT_EQ(gridNeighbors(x, radius, box, cellSize), bruteForceNeighbors(x, radius));
}

} // namespace

TEST(CellGrid, RandomPointsMatchBruteForce) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Point> x(800);
    for (auto& p : x) p = Point(u(rng), 0.5 * u(rng));
    expectMatchesBruteForce(x, 0.05, {Point(0, 0), Point(1, 0.5)}, 0.05);
    expectMatchesBruteForce(x, 0.05, {Point(0, 0), Point(1, 0.5)}, 0.07); // padded cells
}

TEST(CellGrid, PointsOnCellFacesMatchBruteForce) {
    std::vector<Point> x;
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) x.emplace_back(0.1 * i, 0.1 * j); // exactly on the faces of 0.1 cells
    expectMatchesBruteForce(x, 0.1000001, {Point(0, 0), Point(1, 1)}, 0.1000001);
    expectMatchesBruteForce(x, 0.15, {Point(0, 0), Point(1, 1)}, 0.15);
}

TEST(CellGrid, EmptyCellsSinglePointAndPointsOutsideTheBox) {
    expectMatchesBruteForce({Point(0.5, 0.5)}, 0.1, {Point(0, 0), Point(1, 1)}, 0.1);
    // Two clusters with empty cells between them, and points beyond the box (clamped).
    std::vector<Point> x{Point(0.01, 0.01), Point(0.02, 0.05), Point(0.95, 0.9),  Point(0.97, 0.93),
                         Point(1.3, 0.95),  Point(1.32, 0.96), Point(-0.2, -0.3), Point(-0.21, -0.29)};
    expectMatchesBruteForce(x, 0.1, {Point(0, 0), Point(1, 1)}, 0.1);
}

TEST(CellGrid, PermutationIsAStableCountingSortByCell) {
    const std::vector<Point> x = randomPoints(300, 7);
    CellGrid grid;
    grid.build(x, 0.1, {Point(0, 0), Point(1, 1)});
    std::vector<int> perm = grid.permutation();
    for (size_t k = 1; k < perm.size(); ++k) {
        ASSERT_LE(grid.cellOf(k - 1), grid.cellOf(k));
        if (grid.cellOf(k - 1) == grid.cellOf(k)) {
            EXPECT_LT(perm[k - 1], perm[k]); // input order kept
        }
    }
    std::sort(perm.begin(), perm.end());
    for (size_t k = 0; k < perm.size(); ++k) EXPECT_EQ(perm[k], static_cast<int>(k));
    EXPECT_EQ(grid.cellStart(grid.numCellsX() * grid.numCellsY()), 300);
}

// A build over a subset of the points (the open channel's drop folded into the step's gather) gives the
// order of a build over those points alone, named by their indices in the whole set.
TEST(CellGrid, BuildOverASubsetOrdersItAsTheSubsetAlone) {
    const std::vector<Point> x = randomPoints(400, 11);
    std::vector<int> subset;
    std::vector<Point> alone;
    for (int i = 0; i < 400; ++i) {
        if (i % 7 == 3 || i % 11 == 0) continue; // dropped
        subset.push_back(i);
        alone.push_back(x[i]);
    }
    const Box box{Point(0, 0), Point(1, 1)};
    CellGrid whole, part;
    whole.build(alone, 0.1, box);
    part.build(x, 0.1, box, subset);
    ASSERT_EQ(part.permutation().size(), subset.size());
    for (size_t k = 0; k < subset.size(); ++k) {
        EXPECT_EQ(part.permutation()[k], subset[whole.permutation()[k]]) << "position " << k;
        EXPECT_EQ(part.cellOf(k), whole.cellOf(k));
    }
    for (int c = 0; c <= whole.numCellsX() * whole.numCellsY(); ++c)
        ASSERT_EQ(part.cellStart(c), whole.cellStart(c)) << "cell " << c;
    part.build(x, 0.1, box, {});
    EXPECT_TRUE(part.permutation().empty());
}

TEST(NeighborCount, MatchesBruteForceWithoutSelf) {
    const std::vector<Point> x = randomPoints(500, 7);
    CellGrid grid;
    grid.build(x, 0.08, {Point(0, 0), Point(1, 1)});
    std::vector<Point> sorted(x.size());
    for (size_t k = 0; k < x.size(); ++k) sorted[k] = x[grid.permutation()[k]];
    const std::vector<int> counts = countNeighbors(grid, sorted, 0.06);
    const auto lists = bruteForceNeighbors(x, 0.06); // includes the point itself
    for (size_t k = 0; k < x.size(); ++k)
        EXPECT_EQ(counts[k], static_cast<int>(lists[grid.permutation()[k]].size()) - 1) << "point " << k;
    EXPECT_THROW(countNeighbors(grid, sorted, 0.1), std::invalid_argument);
}
