// The fluid away from its free surface, for the tensile instability control (solver/tension_control.hpp).
#include "solver/tension_control.hpp"

#include "solver/particle_shifting.hpp"

#include <cmath>
#include <vector>

namespace sph {

void markBulk(ParticleSet& ps, const neighbors::CellGrid& grid, const CubicSplineKernel& kernel) {
    const int n = ps.size();
    const Real radius2 = kernel.radius() * kernel.radius();
    std::vector<char> surface(n, 0);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        if (!ps.isFluid(a)) continue;
        int begin[3], end[3];
        const int ranges = grid.neighborRanges(grid.cellOf(a), begin, end);
        Real divR = 0.0;
        for (int range = 0; range < ranges; ++range)
            for (int b = begin[range]; b < end[range]; ++b) {
                const Real r2 = (ps.r[a] - ps.r[b]).squaredNorm();
                if (b == a || r2 >= radius2) continue;
                Real W, F;
                kernel.evaluate(std::sqrt(r2), W, F);
                divR -= ps.m[b] / ps.rho[b] * F * r2;
            }
        surface[a] = divR < kFreeSurfaceDivR ? 1 : 0;
    }
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        ps.bulk[a] = 0.0;
        if (!ps.isFluid(a)) continue;
        bool nearSurface = false;
        int begin[3], end[3];
        const int ranges = grid.neighborRanges(grid.cellOf(a), begin, end);
        for (int range = 0; range < ranges && !nearSurface; ++range)
            for (int b = begin[range]; b < end[range] && !nearSurface; ++b)
                nearSurface = surface[b] && (ps.r[a] - ps.r[b]).squaredNorm() < radius2;
        ps.bulk[a] = nearSurface ? 0.0 : 1.0;
    }
}

} // namespace sph
