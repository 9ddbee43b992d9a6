// Lattice fills for fluid and boundary particles.
#include "cases/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace sph::cases {
namespace {

void fillLattice(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx, ParticleType t,
                 const std::function<Real(Real)>& rhoAt) {
    addLatticeParticles(ps, lo, hi, dx, rhoAt, [t](const Vec&) { return t; });
}

} // namespace

void addLatticeParticles(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx,
                         const std::function<Real(Real)>& rhoAt,
                         const std::function<std::optional<ParticleType>(const Vec&)>& typeAt) {
    const int nx = static_cast<int>(std::lround((hi.x() - lo.x()) / dx));
    const int ny = static_cast<int>(std::lround((hi.y() - lo.y()) / dx));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const Vec x = lo + Vec((i + 0.5) * dx, (j + 0.5) * dx);
            const std::optional<ParticleType> t = typeAt(x);
            if (!t) continue;
            const Real rho = rhoAt(x.y());
            ps.add(x, Vec::Zero(), rho, rho * dx * dx, *t);
        }
}

Real snapToLattice(Real length, Real dx) {
    return std::max(1.0, std::round(length / dx)) * dx;
}

Real hydrostaticDensity(const TaitEos& eos, Real g, Real ySurface, Real y) {
    return y < ySurface ? eos.density(eos.rho0 * g * (ySurface - y)) : eos.rho0;
}

void addFluidBlock(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx,
                   const std::function<Real(Real)>& rhoAt) {
    fillLattice(ps, lo, hi, dx, ParticleType::Fluid, rhoAt);
}

void addBoundaryBlock(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx, ParticleType t,
                      const std::function<Real(Real)>& rhoAt) {
    fillLattice(ps, lo, hi, dx, t, rhoAt);
}

void addTankWalls(ParticleSet& ps, const Vec& lo, const Vec& hi, Real dx,
                  const std::function<Real(Real)>& rhoAt) {
    const Real t = kWallLayers * dx;
    addBoundaryBlock(ps, Vec(lo.x() - t, lo.y() - t), Vec(hi.x() + t, lo.y()), dx, ParticleType::Wall, rhoAt);
    addBoundaryBlock(ps, Vec(lo.x() - t, lo.y()), Vec(lo.x(), hi.y()), dx, ParticleType::Wall, rhoAt);
    addBoundaryBlock(ps, Vec(hi.x(), lo.y()), Vec(hi.x() + t, hi.y()), dx, ParticleType::Wall, rhoAt);
}

} // namespace sph::cases
