// Building the half neighbour list chunk by chunk, and its bands of cell rows.
#include "neighbors/half_list.hpp"

#include <algorithm>

namespace sph::neighbors {

namespace {

constexpr int kBlock = 8;

// Writes the points b in [begin, end) within sqrt(r2) of point a to out, in order, and returns how many:
// the distances of a block of kBlock candidates in a vectorised loop, then a branch-free compaction. out
// has room for end - begin entries. With far points (far non-null) b is kept within sqrt(farR2) when it
// or a (aFar) is far.
template <bool withFar>
int writeWithin(const double* xy, int a, int begin, int end, double r2, double farR2, bool aFar,
                const unsigned char* far, int* out) {
    const double ax = xy[2 * a], ay = xy[2 * a + 1];
    auto within = [&](int b) {
        const double dx = ax - xy[2 * b], dy = ay - xy[2 * b + 1];
        double reach2 = r2;
        if constexpr (withFar) reach2 = aFar || far[b] != 0 ? farR2 : r2;
        return dx * dx + dy * dy < reach2 ? 1 : 0;
    };
    int keep[kBlock];
    int count = 0;
    for (int first = begin; first < end; first += kBlock) {
        const int n = end - first < kBlock ? end - first : kBlock;
        if (n == kBlock) {
#pragma omp simd
            for (int j = 0; j < kBlock; ++j) keep[j] = within(first + j);
        } else {
            for (int j = 0; j < n; ++j) keep[j] = within(first + j);
        }
        for (int j = 0; j < n; ++j) {
            out[count] = first + j;
            count += keep[j];
        }
    }
    return count;
}

} // namespace

void HalfNeighborList::build(const std::vector<Point>& x, const CellGrid& grid, double radius,
                             const std::vector<unsigned char>& far, double farRadius) {
    points_ = static_cast<int>(x.size());
    const int numChunks = (points_ + kChunk - 1) / kChunk;
    chunks_.resize(numChunks);
    const double r2 = radius * radius, farR2 = farRadius * farRadius;
    const unsigned char* const farOf = far.empty() ? nullptr : far.data();
    const double* const xy = x.empty() ? nullptr : x.data()->data(); // x0 y0 x1 y1 ...
#pragma omp parallel for schedule(dynamic, 1)
    for (int c = 0; c < numChunks; ++c) {
        Chunk& chunk = chunks_[c];
        const int first = c * kChunk;
        const int last = std::min(points_, first + kChunk);
        chunk.start.resize(last - first + 1);
        // Filled through a local handle: the chunks' vector headers share cache lines, and updating them
        // at every point from two threads made the build 2.2 times slower (46 against 21 ms on 2 threads
        // at 558,209 particles).
        std::vector<int> index = std::move(chunk.index);
        index.clear();
        std::vector<int> scratch; // one point's candidates, compacted to its neighbours
        for (int a = first; a < last; ++a) {
            chunk.start[a - first] = static_cast<int>(index.size());
            int begin[2], end[2];
            const int ranges = grid.forwardRanges(a, begin, end);
            int candidates = 0;
            for (int k = 0; k < ranges; ++k) candidates += end[k] - begin[k];
            if (static_cast<int>(scratch.size()) < candidates) scratch.resize(candidates);
            int count = 0;
            for (int k = 0; k < ranges; ++k)
                count += farOf ? writeWithin<true>(xy, a, begin[k], end[k], r2, farR2, farOf[a] != 0, farOf,
                                                   scratch.data() + count)
                               : writeWithin<false>(xy, a, begin[k], end[k], r2, farR2, false, nullptr,
                                                    scratch.data() + count);
            index.insert(index.end(), scratch.data(), scratch.data() + count);
        }
        const int used = static_cast<int>(index.size());
        chunk.index = std::move(index);
        chunk.start[last - first] = used;
    }
    buildBands(grid);
}

long HalfNeighborList::pairsBefore(int a) const {
    if (a == points_) return chunkPairsBefore_.back();
    return chunkPairsBefore_[a / kChunk] + chunks_[a / kChunk].start[a % kChunk];
}

long HalfNeighborList::pairs() const {
    return chunkPairsBefore_.empty() ? 0 : chunkPairsBefore_.back();
}

// Whole cell rows, closed when a band holds a kTargetBands-th of the points: each band is at least one
// row, so a band's pairs reach at most into the next band's first row.
void HalfNeighborList::buildBands(const CellGrid& grid) {
    bandStart_.assign(1, 0);
    const long target = std::max<long>(1, (static_cast<long>(points_) + kTargetBands - 1) / kTargetBands);
    for (int row = 1; row <= grid.numCellsY(); ++row) {
        const int start = grid.rowStart(row);
        if (start - bandStart_.back() >= target && start < points_) bandStart_.push_back(start);
    }
    bandStart_.push_back(points_);
    // The pairs of points before each chunk, so that a band's pairs are two lookups (pairsBefore).
    chunkPairsBefore_.assign(chunks_.size() + 1, 0);
    for (size_t c = 0; c < chunks_.size(); ++c)
        chunkPairsBefore_[c + 1] = chunkPairsBefore_[c] + static_cast<long>(chunks_[c].index.size());
    const int bands = numBands();
    std::vector<long> work(bands);
    for (int k = 0; k < bands; ++k) work[k] = pairsBefore(bandEnd(k)) - pairsBefore(bandBegin(k));
    for (int colour = 0; colour < 2; ++colour) {
        std::vector<int>& order = bandsByWork_[colour];
        order.clear();
        for (int k = colour; k < bands; k += 2) order.push_back(k);
        std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return work[i] > work[j]; });
    }
}

} // namespace sph::neighbors
