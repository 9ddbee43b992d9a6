// The fluid away from its free surface, for the tensile instability control (solver/tension_control.hpp).
#include "solver/tension_control.hpp"

#include "solver/particle_shifting.hpp"

#include <cmath>

namespace sph {

void markBulk(ParticleSet& ps, const neighbors::CellGrid& grid, const CubicSplineKernel& kernel) {
    const int n = ps.size();
    const Real radius2 = kernel.radius() * kernel.radius();
    // div r for the current positions, into ps.divR (a rates pass with shifting sums it again).
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        Real divR = 0.0;
        if (ps.isFluid(a)) {
            int begin[3], end[3];
            const int ranges = grid.neighborRanges(grid.cellOf(a), begin, end);
            for (int range = 0; range < ranges; ++range)
                for (int b = begin[range]; b < end[range]; ++b) {
                    const Real r2 = (ps.r[a] - ps.r[b]).squaredNorm();
                    if (b == a || r2 >= radius2) continue;
                    Real W, F;
                    kernel.evaluate(std::sqrt(r2), W, F);
                    divR -= ps.m[b] / ps.rho[b] * F * r2;
                }
        }
        ps.divR[a] = divR;
    }
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a)
        ps.bulk[a] = ps.isFluid(a) && !freeSurfaceWithin(ps, grid, kernel.radius(), a) ? 1.0 : 0.0;
}

} // namespace sph
