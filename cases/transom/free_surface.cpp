// Column-bin free-surface elevation through a cell grid over the candidate particles.
#include "cases/transom/free_surface.hpp"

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
    std::vector<size_t> order(xs.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return xs[a] < xs[b]; });
    // Calls f(s) for each station s whose bin holds x (binary search in the stations sorted by x).
    auto forEachBinOf = [&](Real x, auto&& f) {
        auto it = std::lower_bound(order.begin(), order.end(), x - rule.halfWidth,
                                   [&](size_t s, Real v) { return xs[s] < v; });
        for (; it != order.end() && xs[*it] <= x + rule.halfWidth; ++it)
            if (x >= xs[*it] - rule.halfWidth && x < xs[*it] + rule.halfWidth) f(*it);
    };
    for (size_t k = 0; k < sorted.size(); ++k) {
        const Vec& p = sorted[k];
        if (p.y() < rule.yMin) continue;
        const Real top = p.y() + 0.5 * rule.dx;
        // Skip particles that cannot raise any bin they fall in (a NaN bin can always be raised).
        bool useful = false;
        forEachBinOf(p.x(), [&](size_t s) { useful = useful || !(eta[s] >= top); });
        if (!useful) continue;
        int below = 0;
        grid.forEachNeighborRange(grid.cellOf(static_cast<int>(k)), [&](int begin, int end) {
            for (int b = begin; b < end; ++b)
                if (sorted[b].y() < p.y() && (sorted[b] - p).squaredNorm() < r2) ++below;
        });
        if (below < rule.minBelow) continue;
        forEachBinOf(p.x(), [&](size_t s) {
            if (!(eta[s] >= top)) eta[s] = top;
        });
    }
    return eta;
}

} // namespace sph::cases
