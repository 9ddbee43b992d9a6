// Each pair of neighbours once: the list of every point's neighbours of higher index, built from the cell
// grid once per step, and the bands of cell rows that let threads visit the pairs without two of them
// ever writing to one point.
#pragma once

#include "neighbors/cell_grid.hpp"

#include <vector>

namespace sph::neighbors {

// The neighbours b > a of every point a within `radius` (the grid's cell size or less), or within
// `farRadius` (also no more than the cell size) when either point is marked far, in ascending order, and a
// partition of the points into bands of whole cell rows. A pair's lower point is in the same row as the other
// or in the row below, so visiting band k writes only to bands k and k + 1: the even bands can run in
// parallel, then the odd ones, and every sum is made in an order fixed by the points alone, whatever the
// number of threads. Build it after the points are sorted by the grid.
class HalfNeighborList {
  public:
    // Bands aim at this many per list; fewer when the grid has fewer occupied rows.
    static constexpr int kTargetBands = 32;

    // far: one flag a point (nonzero: far), or empty for none.
    void build(const std::vector<Point>& x, const CellGrid& grid, double radius,
               const std::vector<unsigned char>& far = {}, double farRadius = 0.0);

    // The neighbours of point a: count(a) of them from begin(a).
    const int* begin(int a) const {
        const Chunk& c = chunks_[a / kChunk];
        return c.index.data() + c.start[a % kChunk];
    }
    int count(int a) const {
        const Chunk& c = chunks_[a / kChunk];
        return c.start[a % kChunk + 1] - c.start[a % kChunk];
    }
    int size() const { return points_; }
    long pairs() const;

    int numBands() const { return static_cast<int>(bandStart_.size()) - 1; }
    int bandBegin(int k) const { return bandStart_[k]; }
    int bandEnd(int k) const { return bandStart_[k + 1]; }
    // The bands of one colour (0: even, 1: odd), the most pairs first (ties: the lower band first): handed
    // to threads in this order, the last band taken is a light one, so the threads finish together. Within
    // a colour no two bands write one point, so the order changes no sum.
    const std::vector<int>& bandsByWork(int colour) const { return bandsByWork_[colour]; }

  private:
    // Points are listed in chunks of fixed size, each built by one thread into its own array.
    static constexpr int kChunk = 4096;
    struct Chunk {
        std::vector<int> start; // the chunk's points + 1 offsets into index
        std::vector<int> index;
    };
    void buildBands(const CellGrid& grid);
    // The pairs listed for the points before a (0 <= a <= size()).
    long pairsBefore(int a) const;

    int points_ = 0;
    std::vector<Chunk> chunks_;
    std::vector<int> bandStart_;
    std::vector<long> chunkPairsBefore_; // the pairs of the chunks before each, and all at the end
    std::vector<int> bandsByWork_[2];
};

} // namespace sph::neighbors
