// A uniform 2D cell grid built by counting sort, so that each row of neighbouring cells is one
// contiguous range of (reordered) points.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace sph::neighbors {

using Point = Eigen::Vector2d;

struct Box {
    Point lo;
    Point hi;
};

// Built in three named phases (Cabana style): count points per cell, exclusive scan into cell
// offsets, deterministic scatter into a permutation. The grid never moves data: the caller applies
// permutation() to every field, after which the points of cell c are [cellStart(c), cellStart(c+1)).
class CellGrid {
  public:
    // cellSize must be at least the interaction radius. Points outside the box are clamped into the
    // border cells, which keeps every true neighbour in the 3x3 block (clamping is monotone).
    void build(const std::vector<Point>& x, double cellSize, const Box& box);
    // The same over the points x[subset[i]] only (subset ascending): permutation() then names only them,
    // by their index in x, in the order a build over the subset's points alone would give.
    void build(const std::vector<Point>& x, double cellSize, const Box& box, const std::vector<int>& subset);

    // permutation()[k] is the old index of the point that goes to position k.
    const std::vector<int>& permutation() const { return perm_; }
    int numCellsX() const { return nx_; }
    int numCellsY() const { return ny_; }
    double cellSize() const { return cellSize_; }
    // Cell of the k-th point in sorted order.
    int cellOf(int k) const { return sortedCell_[k]; }
    int cellStart(int c) const { return cellStart_[c]; }

    // The same ranges as forEachNeighborRange, written to begin/end; returns how many (at most 3).
    int neighborRanges(int c, int (&begin)[3], int (&end)[3]) const {
        int count = 0;
        forEachNeighborRange(c, [&](int b, int e) {
            begin[count] = b;
            end[count] = e;
            ++count;
        });
        return count;
    }

    // The ranges that may hold points after point k (in sorted order) within cellSize of it: the rest of
    // its row of cells (from k + 1) and the row above; points before k are never needed when each pair
    // is visited once, from its lower index. Returns how many ranges (at most 2) were written.
    int forwardRanges(int k, int (&begin)[2], int (&end)[2]) const {
        const int c = sortedCell_[k];
        const int cx = c % nx_;
        const int cy = c / nx_;
        const int x0 = cx > 0 ? cx - 1 : 0;
        const int x1 = cx < nx_ - 1 ? cx + 1 : nx_ - 1;
        int count = 0;
        const int sameEnd = cellStart_[cy * nx_ + x1 + 1];
        if (k + 1 < sameEnd) {
            begin[count] = k + 1;
            end[count] = sameEnd;
            ++count;
        }
        if (cy + 1 < ny_) {
            const int b = cellStart_[(cy + 1) * nx_ + x0];
            const int e = cellStart_[(cy + 1) * nx_ + x1 + 1];
            if (b < e) {
                begin[count] = b;
                end[count] = e;
                ++count;
            }
        }
        return count;
    }
    // Sorted index of the first point of cell row `row` (row = numCellsY() gives the number of points).
    int rowStart(int row) const { return cellStart_[row * nx_]; }

    // Calls f(begin, end) for the three contiguous ranges (rows dy = -1, 0, 1, columns cx-1..cx+1)
    // of sorted points that may lie within cellSize of a point in cell c.
    template <class F> void forEachNeighborRange(int c, F&& f) const {
        const int cx = c % nx_;
        const int cy = c / nx_;
        const int x0 = cx > 0 ? cx - 1 : 0;
        const int x1 = cx < nx_ - 1 ? cx + 1 : nx_ - 1;
        const int y0 = cy > 0 ? cy - 1 : 0;
        const int y1 = cy < ny_ - 1 ? cy + 1 : ny_ - 1;
        for (int row = y0; row <= y1; ++row) {
            const int begin = cellStart_[row * nx_ + x0];
            const int end = cellStart_[row * nx_ + x1 + 1];
            if (begin < end) f(begin, end);
        }
    }

  private:
    int cellIndex(const Point& p) const;
    // Both builds: over every point of x (subset null) or over x[(*subset)[i]] only.
    void buildOver(const std::vector<Point>& x, double cellSize, const Box& box,
                   const std::vector<int>* subset);
    void setUp(double cellSize, const Box& box);
    void countPoints(const std::vector<Point>& x, const std::vector<int>* subset);
    void scanCounts();
    void scatterPoints(const std::vector<int>* subset);

    double cellSize_ = 0.0;
    Point origin_ = Point::Zero();
    int nx_ = 0;
    int ny_ = 0;
    std::vector<int> pointCell_;  // cell of each point, input order
    std::vector<int> cellStart_;  // nx*ny+1 offsets
    std::vector<int> perm_;       // sorted position -> input index
    std::vector<int> sortedCell_; // cell of each point, sorted order
};

} // namespace sph::neighbors
