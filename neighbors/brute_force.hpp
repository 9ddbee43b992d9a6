// All-pairs neighbour search, kept as the oracle for the cell grid's tests.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sph::neighbors {

// For each point i, the sorted indices j (j may equal i) with |x_i - x_j| < radius.
std::vector<std::vector<int>> bruteForceNeighbors(const std::vector<Eigen::Vector2d>& x, double radius);

} // namespace sph::neighbors
