// Sliding walls: a wall or body particle of a free-slip wall exerts no force along its wall on fluid.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// A wall of particles is rough: fluid next to it settles into the hollows between its particles, and the
// pair forces (pressure, viscosity, repulsion) of a lattice that moves past it drag it along, a friction
// that the free-slip wall it stands for does not have (cases/transom/README.md, "The floor's friction").
// For a pair of a fluid particle and a wall particle with tangent t (ParticleSet::slip, the unit tangent
// of its wall in either sense; zero for a wall that grips), the pair's momentum rates on both sides lose
// their part along t, dv -= (dv . t) t: the wall pushes the fluid only along its normal, and its reaction
// (the wall's drag) stays equal and opposite. Last in a pass's terms: it acts on the sum of the terms
// before it, and a pair of two fluid or two wall particles keeps its rates unchanged.
struct WallSlip {
    static constexpr unsigned reads = kWall | kSlip;
    template <class T>
    static void accumulate(const TermConstants<T>&, const PairContext<T>& q, RateSums<T>& a, RateSums<T>& b) {
        const T wallB = q.wallB * (T(1) - q.wallA), wallA = q.wallA * (T(1) - q.wallB); // fluid-wall pairs
        const T tx = wallB * q.txB + wallA * q.txA;
        const T ty = wallB * q.tyB + wallA * q.tyA;
        const T alongA = a.dvx * tx + a.dvy * ty;
        const T alongB = b.dvx * tx + b.dvy * ty;
        a.dvx -= alongA * tx;
        a.dvy -= alongA * ty;
        b.dvx -= alongB * tx;
        b.dvy -= alongB * ty;
    }
};

} // namespace sph
