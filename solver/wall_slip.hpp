// Sliding walls: a wall or body particle of a free-slip wall exerts no friction along its wall on fluid.
#pragma once

#include "solver/pair.hpp"

#include <cmath>

namespace sph {

// A wall of particles is rough: fluid next to it settles into the hollows between its particles, and the
// pair forces (pressure, viscosity, repulsion) of a lattice that moves past it drag it along, a friction
// that the free-slip wall it stands for does not have (cases/transom/README.md, "The floor's friction").
// A sliding wall particle (ParticleSet::slip: the unit tangent t of its wall, in either sense; zero for a
// wall that grips) stands for the segment of its wall from -dx/2 to dx/2 along t about it. For a pair of a
// fluid particle and such a wall particle, the pair's momentum rates on both sides lose their part along
// t, dv -= (dv . t) t, and take instead the pressure's part along t averaged over the segment: with a the
// fluid particle,
//   dv_a . t = -m_b (P_a / rho_a^2 + P_b / rho_b^2) <grad_a W_ab . t>,
//   <grad_a W_ab . t> = [W(|r_ab + t dx/2|) - W(|r_ab - t dx/2|)] / dx,
// the exact mean of the gradient along the segment (the same with a the wall). Along a row of segments the
// terms telescope: a uniform pressure along a straight wall gives no force along it wherever the fluid
// particle is (no hollows, no friction), while at the row's end (a corner, where the wall turns) the end
// segment's term stays, and a pressure that varies along the wall gives the wall's share of its gradient.
// Dropping the pressure along t altogether (this file's first form) took both away: water at rest against
// a vertical sliding wall then sank along it (its weight is carried by the pressure gradient along the
// wall), and fluid by a corner was pushed along the walls even at a uniform pressure, so that water at
// rest against the transom's face stirred itself until the run stopped (tests/test_wall_slip_tank.cpp). With
// wallsOnlyPush the pressure sum is floored at zero, as in the momentum term's. The reaction (the wall's
// drag) stays equal and opposite. Last in a pass's terms: it acts on the sum of the terms before it, and a
// pair of two fluid or two wall particles keeps its rates unchanged.
template <bool wallsOnlyPush = false> struct WallSlip {
    static constexpr unsigned reads = kWall | kSlip | kMass | kPOverRho2;
    template <class T>
    static void accumulate(const TermConstants<T>& k, const PairContext<T>& q, RateSums<T>& a,
                           RateSums<T>& b) {
        const T wallB = q.wallB * (T(1) - q.wallA), wallA = q.wallA * (T(1) - q.wallB); // fluid-wall pairs
        const T tx = wallB * q.txB + wallA * q.txA;
        const T ty = wallB * q.tyB + wallA * q.tyA;
        const T d = k.slipHalfLength;
        const T plusX = q.rx + d * tx, plusY = q.ry + d * ty, minusX = q.rx - d * tx, minusY = q.ry - d * ty;
        const T plus = std::sqrt(plusX * plusX + plusY * plusY) * k.invH;
        const T minus = std::sqrt(minusX * minusX + minusY * minusY) * k.invH;
        // Pairs up to dx/2 beyond the support come with a sliding wall particle (its segment may reach into
        // the support: Simulation's list, the gather pass's reach); a padding lane, a particle with itself,
        // has t = 0.
        const T meanGradient =
            k.kernelNorm * (CubicSplineKernel::shape(plus) - CubicSplineKernel::shape(minus)) / (T(2) * d);
        T pressure = q.prA + q.prB;
        if constexpr (wallsOnlyPush) pressure = pressure > T(0) ? pressure : T(0);
        const T alongA = a.dvx * tx + a.dvy * ty + q.mB * pressure * meanGradient;
        const T alongB = b.dvx * tx + b.dvy * ty - q.mA * pressure * meanGradient;
        a.dvx -= alongA * tx;
        a.dvy -= alongA * ty;
        b.dvx -= alongB * tx;
        b.dvy -= alongB * ty;
    }
};

} // namespace sph
