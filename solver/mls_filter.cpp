// MLS density filter: one gather pass per fluid particle and its 3x3 system solved in closed form.
#include "solver/mls_filter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph {
namespace {

// Reciprocal condition number (in the 1-norm, coordinates scaled by h) below which A_a is treated as
// singular.
constexpr Real kMinRcond = 1e-4;

// The largest column sum of |M| for a symmetric 3x3 matrix given by its upper triangle.
Real normOne(Real m00, Real m01, Real m02, Real m11, Real m12, Real m22) {
    using std::abs;
    return std::max(
        {abs(m00) + abs(m01) + abs(m02), abs(m01) + abs(m11) + abs(m12), abs(m02) + abs(m12) + abs(m22)});
}

// One gather: A_a's six entries and S_a = sum_b m_b W_ab (1, x_ab, y_ab); then rho_a = beta . S_a with
// beta = A_a^-1 (1,0,0)^T, A_a's first column of cofactors over its determinant (A_a is symmetric).
Real filteredDensity(const ParticleSet& ps, const neighbors::CellGrid& grid, const CubicSplineKernel& kernel,
                     int a) {
    const Real support2 = kernel.radius() * kernel.radius();
    const Real invH = 1.0 / kernel.h();
    Real a00 = 0.0, a01 = 0.0, a02 = 0.0, a11 = 0.0, a12 = 0.0, a22 = 0.0;
    Real s0 = 0.0, s1 = 0.0, s2 = 0.0;
    const Vec ra = ps.r[a];
    grid.forEachNeighborRange(grid.cellOf(a), [&](int begin, int end) {
        for (int b = begin; b < end; ++b) {
            const Vec rab = ra - ps.r[b];
            const Real r2 = rab.squaredNorm();
            if (r2 >= support2) continue;
            const Real x = rab.x() * invH, y = rab.y() * invH;
            const Real mW = ps.m[b] * kernel.value(std::sqrt(r2));
            const Real vW = mW / ps.rho[b];
            a00 += vW;
            a01 += vW * x;
            a02 += vW * y;
            a11 += vW * x * x;
            a12 += vW * x * y;
            a22 += vW * y * y;
            s0 += mW;
            s1 += mW * x;
            s2 += mW * y;
        }
    });
    const Real c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
    const Real c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
    const Real det = a00 * c00 + a01 * c01 + a02 * c02;
    // rcond = 1 / (|A|_1 |A^-1|_1), A^-1 = C / det: compared without the division.
    if (std::abs(det) >
        kMinRcond * normOne(a00, a01, a02, a11, a12, a22) * normOne(c00, c01, c02, c11, c12, c22))
        return (c00 * s0 + c01 * s1 + c02 * s2) / det;
    return s0 / a00; // Shepard: sum_b m_b W_ab / sum_b (m_b / rho_b) W_ab (a is its own neighbour: a00 > 0)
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
