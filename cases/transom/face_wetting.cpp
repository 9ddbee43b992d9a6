// The wetted height of a face from its lower edge (cases/face_wetting.hpp).
#include "cases/transom/face_wetting.hpp"

#include <algorithm>

namespace sph::cases {

Real wettedFaceHeight(const std::vector<Vec>& fluid, const FaceRule& rule) {
    const SurfaceRule& w = rule.water;
    const Real r2 = w.radius * w.radius;
    std::vector<Vec> near; // the strip and its neighbours
    for (const Vec& p : fluid)
        if (p.x() >= rule.xLo - w.radius && p.x() < rule.xHi + w.radius && p.y() >= rule.edgeY - w.radius)
            near.push_back(p);
    std::vector<Real> ys;
    for (const Vec& p : near) {
        if (p.x() < rule.xLo || p.x() >= rule.xHi || p.y() < rule.edgeY) continue;
        int below = 0;
        for (const Vec& b : near) below += b.y() < p.y() && (b - p).squaredNorm() < r2 ? 1 : 0;
        if (below >= w.minBelow) ys.push_back(p.y());
    }
    std::sort(ys.begin(), ys.end());
    if (ys.empty() || ys.front() >= rule.edgeY + w.dx) return 0.0;
    size_t last = 0;
    while (last + 1 < ys.size() && ys[last + 1] - ys[last] <= rule.maxGap) ++last;
    return ys[last] + 0.5 * w.dx - rule.edgeY;
}

} // namespace sph::cases
