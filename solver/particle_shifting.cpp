// Particle shifting after the corrector (solver/particle_shifting.hpp).
#include "solver/particle_shifting.hpp"

#include <vector>

namespace sph {
namespace {

bool onFreeSurface(const ParticleSet& ps, int b) {
    return ps.isFluid(b) && ps.divR[b] < kFreeSurfaceDivR;
}

// True if a free-surface fluid particle lies within `radius` of particle a.
bool nearFreeSurface(const ParticleSet& ps, const neighbors::CellGrid& grid, Real radius2, int a) {
    int begin[3], end[3];
    const int ranges = grid.neighborRanges(grid.cellOf(a), begin, end);
    for (int range = 0; range < ranges; ++range)
        for (int b = begin[range]; b < end[range]; ++b)
            if (onFreeSurface(ps, b) && (ps.r[a] - ps.r[b]).squaredNorm() < radius2) return true;
    return false;
}

} // namespace

void shiftParticles(ParticleSet& ps, const neighbors::CellGrid& grid, Real radius, Real A, Real h) {
    const int n = ps.size();
    const Real maxStep = kShiftingMaxStepOverH * h;
    std::vector<Vec> delta(n, Vec::Zero()); // all shifts from the same positions, then applied
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        if (!ps.isFluid(a) || onFreeSurface(ps, a) || nearFreeSurface(ps, grid, radius * radius, a)) continue;
        delta[a] = -A * h * h * ps.gradC[a];
        const Real length = delta[a].norm();
        if (length > maxStep) delta[a] *= maxStep / length;
    }
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) ps.r[a] += delta[a];
}

} // namespace sph
