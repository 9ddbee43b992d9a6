// Column-bin free-surface elevation through a cell grid over the candidate particles.
#include "cases/free_surface.hpp"

#include "neighbors/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph::cases {

std::vector<Real> surfaceElevation(const std::vector<Vec>& fluid, const std::vector<Real>& xs,
                                   const SurfaceRule& rule) {
    std::vector<Real> eta(xs.size(), std::numeric_limits<Real>::quiet_NaN());
    if (xs.empty()) return eta;
    const auto [xLo, xHi] = std::minmax_element(xs.begin(), xs.end());
    const Real lo = *xLo - rule.halfWidth - rule.radius;
    const Real hi = *xHi + rule.halfWidth + rule.radius;
    std::vector<Vec> near;
    Real yTop = rule.yMin;
    for (const Vec& p : fluid)
        if (p.x() >= lo && p.x() < hi && p.y() >= rule.yMin - rule.radius) {
            near.push_back(p);
            yTop = std::max(yTop, p.y());
        }
    if (near.empty()) return eta;
    neighbors::CellGrid grid;
    grid.build(near, rule.radius, {Vec(lo, rule.yMin - rule.radius), Vec(hi, yTop + rule.radius)});
    std::vector<Vec> sorted(near.size());
    for (size_t k = 0; k < near.size(); ++k) sorted[k] = near[grid.permutation()[k]];

    const Real r2 = rule.radius * rule.radius;
    // A particle's bins are found by binary search in the stations sorted by x.
    std::vector<size_t> order(xs.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return xs[a] < xs[b]; });
    for (size_t k = 0; k < sorted.size(); ++k) {
        const Vec& p = sorted[k];
        if (p.y() < rule.yMin) continue;
        // Skip particles that cannot raise any bin they fall in.
        auto first = std::lower_bound(order.begin(), order.end(), p.x() - rule.halfWidth,
                                      [&](size_t s, Real x) { return xs[s] < x; });
        bool useful = false;
        for (auto it = first; it != order.end() && xs[*it] <= p.x() + rule.halfWidth; ++it)
            if (p.x() >= xs[*it] - rule.halfWidth && p.x() < xs[*it] + rule.halfWidth &&
                !(eta[*it] >= p.y() + 0.5 * rule.dx))
                useful = true;
        if (!useful) continue;
        int below = 0;
        grid.forEachNeighborRange(grid.cellOf(static_cast<int>(k)), [&](int begin, int end) {
            for (int b = begin; b < end; ++b)
                if (sorted[b].y() < p.y() && (sorted[b] - p).squaredNorm() < r2) ++below;
        });
        if (below < rule.minBelow) continue;
        for (auto it = first; it != order.end() && xs[*it] <= p.x() + rule.halfWidth; ++it)
            if (p.x() >= xs[*it] - rule.halfWidth && p.x() < xs[*it] + rule.halfWidth)
                eta[*it] =
                    std::isnan(eta[*it]) ? p.y() + 0.5 * rule.dx : std::max(eta[*it], p.y() + 0.5 * rule.dx);
    }
    return eta;
}

} // namespace sph::cases
