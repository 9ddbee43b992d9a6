// SPH momentum equation: symmetric pressure gradient plus a viscosity policy.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// d v_a / dt = - sum_b m_b (P_a/rho_a^2 + P_b/rho_b^2 + Pi_ab) grad_a W_ab + g   (paper eqs. 8-9);
// gravity is added once per particle by the rates driver.
// With wallsOnlyPush (the dynamic boundary with its density floor) the pressure part against a wall or
// body particle b is max(P_a/rho_a^2 + P_b/rho_b^2, 0): a wall never pulls, not even a fluid particle in
// tension, whose own negative P_a would otherwise draw it onto the wall particles (so fluid got into the
// transom body at its stem). Between fluid particles, and against walls that hold suction, the sum is
// the paper's.
// Each pair acts on both particles with equal and opposite forces: b gets + m_a (...) grad_a W_ab.
// A pair is "against a wall" when either particle is a wall or body particle (only the fluid side's
// momentum is used).
// With tensionControl (Sun et al. 2018's tensile instability control) a fluid particle in tension, P < 0,
// away from the free surface (ps.bulk, solver/tension_control.hpp), takes the pressure gradient in the
// difference form -(1/rho_a) grad P_a = -sum_b m_b (P_b - P_a) / rhobar_ab^2 grad_a W_ab, against fluid
// and wall neighbours alike: a uniform suction then pulls no two particles together, which is what tears
// water in tension apart in the sum form (the walls' part of the sum form alone would pull the fluid onto
// them). Between two fluid particles each side takes its own form, so there is no action-reaction within
// the fluid in tension; a wall or body particle takes its fluid neighbour's form, so that its reaction
// (the body's drag) stays equal and opposite.
template <class Viscosity, bool wallsOnlyPush = false, bool tensionControl = false> struct Momentum {
    static constexpr unsigned reads = Viscosity::reads | kMass | kPOverRho2 | (wallsOnlyPush ? kWall : 0u) |
                                      (tensionControl ? kPressure | kBulk | kWall : 0u);
    template <class T>
    static void accumulate(const TermConstants<T>& k, const PairContext<T>& q, RateSums<T>& a,
                           RateSums<T>& b) {
        const T pi = Viscosity::pi(k, q);
        T pressure = q.prA + q.prB;
        if constexpr (wallsOnlyPush) {
            const T againstWall = q.wallA > q.wallB ? q.wallA : q.wallB;
            pressure -= againstWall * (pressure < T(0) ? pressure : T(0));
        }
        T pressureA = pressure, pressureB = pressure;
        if constexpr (tensionControl) {
            const T difference = (q.pB - q.pA) * q.rhobarInv * q.rhobarInv;
            const T ownA = q.bulkA * q.pA < T(0) ? difference : pressure;
            const T ownB = q.bulkB * q.pB < T(0) ? -difference : pressure;
            pressureA = q.wallA != T(0) ? ownB : ownA;
            pressureB = q.wallB != T(0) ? ownA : ownB;
        }
        const T fa = q.mB * (pressureA + pi);
        const T fb = q.mA * (pressureB + pi);
        a.dvx -= fa * q.gx;
        a.dvy -= fa * q.gy;
        b.dvx += fb * q.gx;
        b.dvy += fb * q.gy;
    }
};

} // namespace sph
