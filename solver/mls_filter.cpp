// MLS density filter: one gather pass, a 3x3 solve per fluid particle.
#include "solver/mls_filter.hpp"

#include <Eigen/LU>
#include <vector>

namespace sph {
namespace {

// Reciprocal condition number below which A_a is treated as singular (coordinates scaled by h).
constexpr Real kMinRcond = 1e-4;

Real filteredDensity(const ParticleSet& ps, const neighbors::CellGrid& grid, const CubicSplineKernel& kernel,
                     int a) {
    const Real support2 = kernel.radius() * kernel.radius();
    const Real invH = 1.0 / kernel.h();
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    auto forNeighbors = [&](auto&& f) {
        grid.forEachNeighborRange(grid.cellOf(a), [&](int begin, int end) {
            for (int b = begin; b < end; ++b) {
                const Vec rab = ps.r[a] - ps.r[b];
                const Real r2 = rab.squaredNorm();
                if (r2 < support2) f(b, rab * invH, kernel.value(std::sqrt(r2)));
            }
        });
    };
    forNeighbors([&](int b, const Vec& x, Real W) {
        const Eigen::Vector3d basis(1.0, x.x(), x.y());
        A.noalias() += (W * ps.m[b] / ps.rho[b]) * (basis * basis.transpose());
    });
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(A);
    if (lu.rcond() > kMinRcond) {
        const Eigen::Vector3d beta = lu.solve(Eigen::Vector3d(1.0, 0.0, 0.0));
        Real rho = 0.0;
        forNeighbors([&](int b, const Vec& x, Real W) {
            rho += ps.m[b] * (beta[0] + beta[1] * x.x() + beta[2] * x.y()) * W;
        });
        return rho;
    }
    Real mass = 0.0;
    Real volume = 0.0;
    forNeighbors([&](int b, const Vec&, Real W) {
        mass += ps.m[b] * W;
        volume += ps.m[b] / ps.rho[b] * W;
    });
    return mass / volume;
}

} // namespace

void filterDensityMls(ParticleSet& ps, const neighbors::CellGrid& grid, const CubicSplineKernel& kernel) {
    const int n = ps.size();
    std::vector<Real> filtered(n);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a)
        filtered[a] = ps.isFluid(a) ? filteredDensity(ps, grid, kernel, a) : ps.rho[a];
    ps.rho.swap(filtered);
}

} // namespace sph
