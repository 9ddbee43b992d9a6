// The wetted height of a face from its lower edge (cases/face_wetting.hpp).
#include "cases/face_wetting.hpp"

#include <algorithm>

namespace sph::cases {

Real wettedFaceHeight(const std::vector<Vec>& fluid, Real xLo, Real xHi, Real edgeY, Real dx, Real maxGap) {
    std::vector<Real> ys;
    for (const Vec& p : fluid)
        if (p.x() >= xLo && p.x() < xHi && p.y() >= edgeY) ys.push_back(p.y());
    std::sort(ys.begin(), ys.end());
    if (ys.empty() || ys.front() >= edgeY + dx) return 0.0;
    size_t last = 0;
    while (last + 1 < ys.size() && ys[last + 1] - ys[last] <= maxGap) ++last;
    return ys[last] + 0.5 * dx - edgeY;
}

} // namespace sph::cases
