// Particle shifting after the corrector (solver/particle_shifting.hpp).
#include "solver/particle_shifting.hpp"

#include <vector>

namespace sph {
namespace {

bool onFreeSurface(const ParticleSet& ps, int b) {
    return ps.isFluid(b) && ps.divR[b] < kFreeSurfaceDivR;
}

// The free surface within `radius` of particle a: whether there is any, and the kernel-like weighted
// sum of -grad C over its particles (the outward normal, not normalised; only if withNormal, else the
// search stops at the first surface particle).
struct SurfaceNearby {
    bool found = false;
    Vec normal = Vec::Zero();
};

SurfaceNearby surfaceNear(const ParticleSet& ps, const neighbors::CellGrid& grid, Real radius2, int a,
                          bool withNormal) {
    SurfaceNearby s;
    int begin[3], end[3];
    const int ranges = grid.neighborRanges(grid.cellOf(a), begin, end);
    for (int range = 0; range < ranges; ++range)
        for (int b = begin[range]; b < end[range]; ++b) {
            if (!onFreeSurface(ps, b)) continue;
            const Real q2 = (ps.r[a] - ps.r[b]).squaredNorm() / radius2;
            if (q2 >= 1.0) continue;
            s.found = true;
            if (!withNormal) return s;
            s.normal -= (1.0 - q2) * (1.0 - q2) * ps.gradC[b];
        }
    return s;
}

} // namespace

bool freeSurfaceWithin(const ParticleSet& ps, const neighbors::CellGrid& grid, Real radius, int a) {
    return surfaceNear(ps, grid, radius * radius, a, false).found;
}

void shiftParticles(ParticleSet& ps, const neighbors::CellGrid& grid, Real radius, Real A, Real h,
                    ShiftNearSurface nearSurface, Real maxPressure) {
    const int n = ps.size();
    const Real maxStep = kShiftingMaxStepOverH * h;
    const bool tangential = nearSurface == ShiftNearSurface::Tangential;
    std::vector<Vec> delta(n, Vec::Zero()); // all shifts from the same positions, then applied
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        if (!ps.isFluid(a) || (tangential && ps.divR[a] < kSplashDivR)) continue;
        if (!tangential && onFreeSurface(ps, a)) continue;
        if (ps.p[a] >= maxPressure) continue;
        Vec shift = -A * h * h * ps.gradC[a];
        const SurfaceNearby surface = surfaceNear(ps, grid, radius * radius, a, tangential);
        if (surface.found) {
            const Real length = surface.normal.norm();
            if (!tangential || length == 0.0) continue;
            const Vec normal = surface.normal / length;
            shift -= shift.dot(normal) * normal;
        }
        const Real length = shift.norm();
        if (length > maxStep) shift *= maxStep / length;
        delta[a] = shift;
    }
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) ps.r[a] += delta[a];
}

} // namespace sph
