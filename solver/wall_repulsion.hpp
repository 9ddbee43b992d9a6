// Repulsive force of wall and body particles on a fluid particle that comes too close.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// Monaghan's (1994, J. Comput. Phys. 110) repulsive boundary force in the Lennard-Jones form of SPHysics
// (p1 = 12, p2 = 4): for a fluid particle a within r0 of a wall or body particle b,
// dv_a/dt += D [(r0/r)^12 - (r0/r)^4] r_ab / r^2; zero beyond r0 and between fluid particles. r is held at
// >= r0/4 so that the force stays finite. A safeguard for walls that hold suction: to pass between two
// surface particles a fluid particle comes within dx/2 < r0 of both, so it must climb the force's barrier.
// The pair's force acts on its fluid particle only: on a when b is a wall, on b (along r_ba) when a is.
struct WallRepulsion {
    static constexpr unsigned reads = kWall;
    template <class T>
    static void accumulate(const TermConstants<T>& k, const PairContext<T>& q, RateSums<T>& a,
                           RateSums<T>& b) {
        const T r0sq = k.repulsionR0sq;
        const T invR2 = T(1) / (q.r2 > T(0.0625) * r0sq ? q.r2 : T(0.0625) * r0sq); // one division per pair
        const T s = r0sq * invR2;                                                   // (r0/r)^2
        const T s2 = s * s;
        const T inRange = q.r2 < r0sq ? T(1) : T(0);
        const T f = inRange * k.repulsionD * (s2 * s2 * s2 - s2) * invR2;
        const T fa = q.wallB * (T(1) - q.wallA) * f;
        const T fb = q.wallA * (T(1) - q.wallB) * f;
        a.dvx += fa * q.rx;
        a.dvy += fa * q.ry;
        b.dvx -= fb * q.rx;
        b.dvy -= fb * q.ry;
    }
};

} // namespace sph
