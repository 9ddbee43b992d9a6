// Unit tests of the half neighbour list against the brute-force oracle, and of its bands.
#include "neighbors/brute_force.hpp"
#include "neighbors/cell_grid.hpp"
#include "neighbors/half_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace sph::neighbors;

namespace {

// Points sorted by a grid of the given cell size, and the grid.
struct Sorted {
    CellGrid grid;
    std::vector<Point> x;
};

Sorted sortByGrid(const std::vector<Point>& input, double cellSize, const Box& box) {
    Sorted s;
    s.grid.build(input, cellSize, box);
    for (int k : s.grid.permutation()) s.x.push_back(input[k]);
    return s;
}

std::vector<Point> randomPoints(int n, unsigned seed, double lo, double hi) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<Point> x(n);
    for (auto& p : x) p = Point(u(rng), u(rng));
    return x;
}

// Every pair within radius is in the list of its lower index exactly once, in ascending order, and
// nothing else is.
void expectListEqualsBruteForce(const std::vector<Point>& input, double radius, double cellSize,
                                const Box& box) {
    const Sorted s = sortByGrid(input, cellSize, box);
    HalfNeighborList list;
    list.build(s.x, s.grid, radius);
    const auto all = bruteForceNeighbors(s.x, radius);
    ASSERT_EQ(list.size(), static_cast<int>(s.x.size()));
    long expectedPairs = 0;
    for (int a = 0; a < list.size(); ++a) {
        std::vector<int> expected;
        for (int b : all[a])
            if (b > a) expected.push_back(b);
        expectedPairs += static_cast<long>(expected.size());
        const std::vector<int> got(list.begin(a), list.begin(a) + list.count(a));
        EXPECT_EQ(got, expected) << "point " << a;
    }
    EXPECT_EQ(list.pairs(), expectedPairs);
}

} // namespace

TEST(HalfNeighborList, EqualsBruteForceOnRandomPoints) {
    const Box box{Point(0, 0), Point(1, 1)};
    expectListEqualsBruteForce(randomPoints(3000, 3, 0.0, 1.0), 0.03, 0.03, box);
    expectListEqualsBruteForce(randomPoints(3000, 4, 0.0, 1.0), 0.025, 0.03, box); // radius below the cell
}

TEST(HalfNeighborList, EqualsBruteForceWithPointsOutsideTheBoxAndOnCellFaces) {
    const Box box{Point(0, 0), Point(1, 1)};
    std::vector<Point> x = randomPoints(800, 5, -0.2, 1.2); // clamped into the border cells
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) x.push_back(Point(0.1 * i, 0.1 * j)); // on the faces of 0.1 cells
    expectListEqualsBruteForce(x, 0.1, 0.1, box);
}

// Far points: a pair is listed within the radius, or within the far radius when either point is far.
TEST(HalfNeighborList, FarPointsReachTheFarRadius) {
    const Box box{Point(0, 0), Point(1, 1)};
    const double radius = 0.025, farRadius = 0.03;
    const Sorted s = sortByGrid(randomPoints(3000, 6, 0.0, 1.0), farRadius, box);
    std::vector<unsigned char> far(s.x.size());
    for (std::size_t a = 0; a < far.size(); ++a) far[a] = a % 5 == 0;
    HalfNeighborList list;
    list.build(s.x, s.grid, radius, far, farRadius);
    const auto all = bruteForceNeighbors(s.x, farRadius);
    long farOnly = 0;
    for (int a = 0; a < list.size(); ++a) {
        std::vector<int> expected;
        for (int b : all[a]) {
            if (b <= a) continue;
            const bool near = (s.x[a] - s.x[b]).norm() < radius;
            if (near || far[a] || far[b]) expected.push_back(b);
            farOnly += !near && (far[a] || far[b]);
        }
        const std::vector<int> got(list.begin(a), list.begin(a) + list.count(a));
        EXPECT_EQ(got, expected) << "point " << a;
    }
    EXPECT_GT(farOnly, 100); // the far radius matters here
}

TEST(HalfNeighborList, OnePointAndNone) {
    const Box box{Point(0, 0), Point(1, 1)};
    expectListEqualsBruteForce({Point(0.5, 0.5)}, 0.1, 0.1, box);
    const Sorted s = sortByGrid({}, 0.1, box);
    HalfNeighborList list;
    list.build(s.x, s.grid, 0.1);
    EXPECT_EQ(list.size(), 0);
    EXPECT_EQ(list.pairs(), 0);
}

// The bands partition the points in whole cell rows, and a pair's higher point lies in its lower point's
// band or the next: so the even bands (and then the odd ones) write disjoint sets of points.
TEST(HalfNeighborList, BandsAreWholeRowsAndPairsReachOnlyTheNextBand) {
    const Box box{Point(0, 0), Point(1, 1)};
    const Sorted s = sortByGrid(randomPoints(20000, 6, 0.0, 1.0), 0.02, box);
    HalfNeighborList list;
    list.build(s.x, s.grid, 0.02);
    ASSERT_GT(list.numBands(), 8);
    EXPECT_LE(list.numBands(), HalfNeighborList::kTargetBands + 1);
    std::set<int> rowStarts;
    for (int row = 0; row <= s.grid.numCellsY(); ++row) rowStarts.insert(s.grid.rowStart(row));
    std::vector<int> bandOf(list.size());
    EXPECT_EQ(list.bandBegin(0), 0);
    EXPECT_EQ(list.bandEnd(list.numBands() - 1), list.size());
    for (int k = 0; k < list.numBands(); ++k) {
        EXPECT_TRUE(rowStarts.count(list.bandBegin(k))) << "band " << k << " starts inside a row";
        EXPECT_LT(list.bandBegin(k), list.bandEnd(k));
        for (int a = list.bandBegin(k); a < list.bandEnd(k); ++a) bandOf[a] = k;
    }
    for (int a = 0; a < list.size(); ++a)
        for (int j = 0; j < list.count(a); ++j) {
            const int b = list.begin(a)[j];
            EXPECT_TRUE(bandOf[b] == bandOf[a] || bandOf[b] == bandOf[a] + 1) << a << " " << b;
        }
}

// Each colour's bands are handed out heaviest first: every band of the colour once, in descending order
// of its pairs (ties in band order). Points in the upper half are 2.5 times denser, so the bands differ.
TEST(HalfNeighborList, EachColoursBandsComeHeaviestFirst) {
    const Box box{Point(0, 0), Point(1, 1)};
    std::vector<Point> x = randomPoints(16000, 7, 0.0, 1.0);
    std::vector<Point> dense = randomPoints(12000, 8, 0.0, 1.0);
    for (Point& p : dense) p.y() = 0.5 + 0.5 * p.y(); // the upper half: index order is not work order
    x.insert(x.end(), dense.begin(), dense.end());
    const Sorted s = sortByGrid(x, 0.02, box);
    HalfNeighborList list;
    list.build(s.x, s.grid, 0.02);
    ASSERT_GT(list.numBands(), 8);
    for (int colour = 0; colour < 2; ++colour) {
        const std::vector<int>& order = list.bandsByWork(colour);
        std::vector<int> sorted = order;
        std::sort(sorted.begin(), sorted.end());
        std::vector<int> expected;
        for (int k = colour; k < list.numBands(); k += 2) expected.push_back(k);
        EXPECT_EQ(sorted, expected) << "colour " << colour;
        auto pairsOf = [&](int k) {
            long n = 0;
            for (int a = list.bandBegin(k); a < list.bandEnd(k); ++a) n += list.count(a);
            return n;
        };
        for (size_t i = 1; i < order.size(); ++i) {
            EXPECT_GE(pairsOf(order[i - 1]), pairsOf(order[i])) << "colour " << colour << " at " << i;
            if (pairsOf(order[i - 1]) == pairsOf(order[i])) EXPECT_LT(order[i - 1], order[i]);
        }
        EXPECT_GT(pairsOf(order.front()), pairsOf(order.back())) << "the bands should differ";
    }
}
