// Counting-sort construction of the cell grid.
#include "neighbors/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sph::neighbors {

void CellGrid::build(const std::vector<Point>& x, double cellSize, const Box& box) {
    buildOver(x, cellSize, box, nullptr);
}

void CellGrid::build(const std::vector<Point>& x, double cellSize, const Box& box,
                     const std::vector<int>& subset) {
    buildOver(x, cellSize, box, &subset);
}

void CellGrid::buildOver(const std::vector<Point>& x, double cellSize, const Box& box,
                         const std::vector<int>* subset) {
    setUp(cellSize, box);
    countPoints(x, subset);
    scanCounts();
    scatterPoints(subset);
}

void CellGrid::setUp(double cellSize, const Box& box) {
    if (!(cellSize > 0.0)) throw std::invalid_argument("cell size must be positive");
    cellSize_ = cellSize;
    origin_ = box.lo;
    const Point extent = box.hi - box.lo;
    nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cellSize)));
    ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cellSize)));
}

int CellGrid::cellIndex(const Point& p) const {
    // Written so that NaN lands in cell 0 rather than in undefined behaviour.
    double fx = (p.x() - origin_.x()) / cellSize_;
    double fy = (p.y() - origin_.y()) / cellSize_;
    fx = fx >= 0.0 ? std::min(fx, static_cast<double>(nx_ - 1)) : 0.0;
    fy = fy >= 0.0 ? std::min(fy, static_cast<double>(ny_ - 1)) : 0.0;
    return static_cast<int>(fy) * nx_ + static_cast<int>(fx);
}

void CellGrid::countPoints(const std::vector<Point>& x, const std::vector<int>* subset) {
    const int n = static_cast<int>(subset ? subset->size() : x.size());
    pointCell_.resize(n);
    cellStart_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) pointCell_[i] = cellIndex(x[subset ? (*subset)[i] : i]);
    for (int i = 0; i < n; ++i) ++cellStart_[pointCell_[i] + 1];
}

void CellGrid::scanCounts() {
    for (size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
}

void CellGrid::scatterPoints(const std::vector<int>* subset) {
    // Serial and in input order: points of a cell keep their relative order, whatever the threads.
    const int n = static_cast<int>(pointCell_.size());
    perm_.resize(n);
    sortedCell_.resize(n);
    std::vector<int> next(cellStart_.begin(), cellStart_.end() - 1);
    for (int i = 0; i < n; ++i) {
        const int k = next[pointCell_[i]]++;
        perm_[k] = subset ? (*subset)[i] : i;
        sortedCell_[k] = pointCell_[i];
    }
}

} // namespace sph::neighbors
