// All-pairs neighbour search.
#include "neighbors/brute_force.hpp"

namespace sph::neighbors {

std::vector<std::vector<int>> bruteForceNeighbors(const std::vector<Eigen::Vector2d>& x, double radius) {
    const int n = static_cast<int>(x.size());
    std::vector<std::vector<int>> result(n);
    const double r2max = radius * radius;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            if ((x[i] - x[j]).squaredNorm() < r2max) result[i].push_back(j);
    return result;
}

} // namespace sph::neighbors
