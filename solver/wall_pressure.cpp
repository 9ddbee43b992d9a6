// Wall pressure from the neighbouring fluid: one gather pass over the boundary particles.
#include "solver/wall_pressure.hpp"

#include <algorithm>
#include <cmath>

namespace sph {
namespace {

// The Shepard sums of wall particle w over its fluid neighbours: sum W, sum p W, sum rho r_wf W.
struct FluidSums {
    Real W = 0.0;
    Real pW = 0.0;
    Vec rhoRW = Vec::Zero();
};

FluidSums fluidSums(const ParticleSet& ps, const neighbors::CellGrid& grid, const CubicSplineKernel& kernel,
                    int w) {
    const Real support2 = kernel.radius() * kernel.radius();
    const Vec rw = ps.r[w];
    FluidSums s;
    grid.forEachNeighborRange(grid.cellOf(w), [&](int begin, int end) {
        for (int f = begin; f < end; ++f) {
            if (!ps.actsAsFluid(f)) continue;
            const Vec rwf = rw - ps.r[f];
            const Real r2 = rwf.squaredNorm();
            if (r2 >= support2) continue;
            const Real W = kernel.value(std::sqrt(r2));
            s.W += W;
            s.pW += ps.p[f] * W;
            s.rhoRW += (ps.rho[f] * W) * rwf;
        }
    });
    return s;
}

// Sets p, c and P / rho^2 of wall particle w from pressure p; returns the density of p (inverse EOS).
Real setPressure(ParticleSet& ps, const TaitEos& eos, int w, Real p) {
    const Real rho = eos.density(p);
    ps.p[w] = p;
    ps.c[w] = eos.soundSpeed(rho);
    ps.pOverRho2[w] = p / (rho * rho);
    return rho;
}

} // namespace

void extrapolateWallPressure(ParticleSet& ps, const neighbors::CellGrid& grid,
                             const CubicSplineKernel& kernel, const TaitEos& eos, const Vec& gravity,
                             const Vec& bodyAcceleration, Real pMin, Real suctionTop) {
    const int n = ps.size();
    // A pressure below -B/2 would need a density under 0.9 rho0: far outside weak compressibility.
    // Nor below the pressure at which the water cavitates (eos.minPressure).
    const Real lowest = std::max({pMin, eos.minPressure, -0.5 * eos.stiffness()});
    const Real lowestAboveTop = std::max(lowest, Real(0));
#pragma omp parallel for schedule(static)
    for (int w = 0; w < n; ++w) {
        if (!ps.isWallOrBody(w)) continue;
        const FluidSums s = fluidSums(ps, grid, kernel, w);
        const Vec a = ps.type[w] == ParticleType::Body ? bodyAcceleration : Vec::Zero();
        const Real floor = ps.r[w].y() > suctionTop ? lowestAboveTop : lowest;
        const Real p = s.W > 0.0 ? std::max((s.pW + (gravity - a).dot(s.rhoRW)) / s.W, floor) : 0.0;
        ps.rho[w] = setPressure(ps, eos, w, p);
    }
}

void raiseWallPressureToExtrapolated(ParticleSet& ps, const neighbors::CellGrid& grid,
                                     const CubicSplineKernel& kernel, const TaitEos& eos, const Vec& gravity,
                                     const Vec& bodyAcceleration) {
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int w = 0; w < n; ++w) {
        if (!ps.isWallOrBody(w)) continue;
        const FluidSums s = fluidSums(ps, grid, kernel, w);
        if (s.W == 0.0) continue;
        const Vec a = ps.type[w] == ParticleType::Body ? bodyAcceleration : Vec::Zero();
        const Real p = (s.pW + (gravity - a).dot(s.rhoRW)) / s.W;
        if (p > ps.p[w]) setPressure(ps, eos, w, p);
    }
}

} // namespace sph
