// Particle shifting: moves fluid particles down the gradient of their concentration, away from clumps.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/pair.hpp"
#include "solver/settings.hpp"

#include <limits>

namespace sph {

// A fluid particle whose divergence of position is below this is on the free surface (2 in the bulk of
// a 2D lattice, about 1.3 on a flat surface; Lee et al. 2008). Neither it nor any fluid particle within
// the kernel support of it is shifted.
constexpr Real kFreeSurfaceDivR = 1.5;
// A fluid particle whose divergence of position is below this is a splash or a thin sheet (lambda < 0.4
// of Sun et al. 2017, with div r about 2 lambda): never shifted.
constexpr Real kSplashDivR = 0.8;
// The largest shift of one step / h: a safeguard where the concentration gradient is large.
constexpr Real kShiftingMaxStepOverH = 0.05;

// Whether a free-surface fluid particle (div r below kFreeSurfaceDivR, from ps.divR) lies within `radius`
// of particle a, itself included; the grid must be valid for the current positions.
bool freeSurfaceWithin(const ParticleSet& ps, const neighbors::CellGrid& grid, Real radius, int a);

// The sums the shift needs, gathered in the rates pass: the concentration gradient
// grad C_a = sum_b V_b grad_a W_ab and the divergence of position div r_a = -sum_b V_b r_ab . grad_a W_ab,
// V_b = m_b / rho_b, over fluid, wall and body neighbours (walls fill the space, so the fluid is not
// drawn into them).
// For b, with grad_b W_ba = -grad_a W_ab: grad C_b gets -V_a grad_a W_ab, div r_b -V_a r_ab . grad_a W_ab.
struct ShiftingSums {
    static constexpr unsigned reads = kMass;
    template <class T>
    static void accumulate(const TermConstants<T>&, const PairContext<T>& q, RateSums<T>& a, RateSums<T>& b) {
        const T va = q.mA / q.rhoA;
        const T vb = q.mB / q.rhoB;
        const T rg = q.rx * q.gx + q.ry * q.gy;
        a.gradCx += vb * q.gx;
        a.gradCy += vb * q.gy;
        a.divR -= vb * rg;
        b.gradCx -= va * q.gx;
        b.gradCy -= va * q.gy;
        b.divR -= va * rg;
    }
};

// delta r_a = -A h^2 grad C_a, at most kShiftingMaxStepOverH h long, for every fluid particle with no
// free-surface fluid particle (itself included) within the support `radius` (Lind et al. 2012,
// J. Comput. Phys. 231, away from the surface; the coefficient in the form of Sun et al. 2017's
// delta+-SPH, Comput. Phys. Commun. 215: A = CFL Ma (2h)^2 / h^2, 0.08 for CFL 0.2 and Ma 0.1).
// Near the surface (a free-surface particle within `radius`, itself included) `nearSurface` says what
// happens: Dropped leaves the particle where it is; Tangential (delta+-SPH's surface treatment, Sun et
// al. 2017) keeps the part of the shift along the surface, (I - n n) delta r, with n the outward normal
// of the surface there (the kernel-weighted mean of -grad C over the free-surface particles within
// `radius`), and leaves splashes (div r < kSplashDivR) alone. A particle whose pressure (ps.p, of the
// latest equation-of-state update) is maxPressure or more is not shifted. Uses the gradC and divR of the
// latest rates pass and a grid valid for the current positions; velocities and densities are left as they
// are.
void shiftParticles(ParticleSet& ps, const neighbors::CellGrid& grid, Real radius, Real A, Real h,
                    ShiftNearSurface nearSurface, Real maxPressure = std::numeric_limits<Real>::infinity());

} // namespace sph
