// Repulsive force of wall and body particles on a fluid particle that comes too close.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// Monaghan's (1994, J. Comput. Phys. 110) repulsive boundary force in the Lennard-Jones form of SPHysics
// (p1 = 12, p2 = 4): for a fluid particle a within r0 of a wall or body particle b,
// dv_a/dt += D [(r0/r)^12 - (r0/r)^4] r_ab / r^2; zero beyond r0 and between fluid particles. r is held at
// >= r0/4 so that the force stays finite. A safeguard for walls that hold suction: to pass between two
// surface particles a fluid particle comes within dx/2 < r0 of both, so it must climb the force's barrier.
struct WallRepulsion {
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& acc) {
        const Real r0sq = in.prm.repulsionR0sq;
        const Real invR2 = 1.0 / (q.r2 > 0.0625 * r0sq ? q.r2 : 0.0625 * r0sq); // one division per pair
        const Real s = r0sq * invR2;                                            // (r0/r)^2
        const Real s2 = s * s;
        const Real inRange = q.r2 < r0sq ? 1.0 : 0.0; // no load under the condition: the loop vectorises
        const Real f = inRange * in.ps.wall[q.b] * in.prm.repulsionD * (s2 * s2 * s2 - s2) * invR2;
        acc.dvx += f * q.rx;
        acc.dvy += f * q.ry;
    }
};

} // namespace sph
