// Repulsive force of wall and body particles on a fluid particle that comes too close.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// Monaghan's (1994, J. Comput. Phys. 110) repulsive boundary force in the Lennard-Jones form of SPHysics
// (p1 = 12, p2 = 4): for a fluid particle a within r0 of a wall or body particle b,
// dv_a/dt += D [(r0/r)^12 - (r0/r)^4] r_ab / r^2; zero beyond r0 and between fluid particles. r is held at
// >= r0/4 so that the force stays finite. A safeguard for walls that hold suction: to pass between two
// surface particles a fluid particle comes within dx/2 < r0 of both, so it must climb the force's barrier.
// The force acts on the pair's fluid particle (on a when b is a wall, on b along r_ba when a is) and its
// reaction on the wall particle, whose acceleration moves nothing but enters the body's drag
// (Simulation::force): m_fluid times the fluid's acceleration, divided by the wall particle's mass.
struct WallRepulsion {
    static constexpr unsigned reads = kWall | kMass;
    template <class T>
    static void accumulate(const TermConstants<T>& k, const PairContext<T>& q, RateSums<T>& a,
                           RateSums<T>& b) {
        const T r0sq = k.repulsionR0sq;
        const T invR2 = T(1) / (q.r2 > T(0.0625) * r0sq ? q.r2 : T(0.0625) * r0sq); // one division per pair
        const T s = r0sq * invR2;                                                   // (r0/r)^2
        const T s2 = s * s;
        const T inRange = q.r2 < r0sq ? T(1) : T(0);
        const T f = inRange * k.repulsionD * (s2 * s2 * s2 - s2) * invR2;
        const T fa = q.wallB * (T(1) - q.wallA) * f;    // on fluid a from wall b
        const T fb = q.wallA * (T(1) - q.wallB) * f;    // on fluid b from wall a
        const T invMass2 = T(1) / (q.mA * q.mB);        // the reactions' mass ratios, one division
        const T onA = fa + fb * q.mB * q.mB * invMass2; // a fluid's own term exact: the other one is 0
        const T onB = fb + fa * q.mA * q.mA * invMass2;
        a.dvx += onA * q.rx;
        a.dvy += onA * q.ry;
        b.dvx -= onB * q.rx;
        b.dvy -= onB * q.ry;
    }
};

} // namespace sph
