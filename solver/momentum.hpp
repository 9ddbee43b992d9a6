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
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& a,
                           RateAccumulator& b) {
        const Real pi = Viscosity::pi(in, q);
        Real pressure = in.ps.pOverRho2[q.a] + in.ps.pOverRho2[q.b];
        if constexpr (wallsOnlyPush) {
            const Real wa = in.ps.wall[q.a], wb = in.ps.wall[q.b];
            const Real againstWall = wa > wb ? wa : wb;
            pressure -= againstWall * (pressure < 0.0 ? pressure : 0.0);
        }
        Real pressureA = pressure, pressureB = pressure;
        if constexpr (tensionControl) {
            const Real pa = in.ps.p[q.a], pb = in.ps.p[q.b];
            const Real difference = (pb - pa) * q.rhobarInv * q.rhobarInv;
            const Real ownA = in.ps.bulk[q.a] * pa < 0.0 ? difference : pressure;
            const Real ownB = in.ps.bulk[q.b] * pb < 0.0 ? -difference : pressure;
            pressureA = in.ps.wall[q.a] != 0.0 ? ownB : ownA;
            pressureB = in.ps.wall[q.b] != 0.0 ? ownA : ownB;
        }
        const Real fa = in.ps.m[q.b] * (pressureA + pi);
        const Real fb = in.ps.m[q.a] * (pressureB + pi);
        a.dvx -= fa * q.gx;
        a.dvy -= fa * q.gy;
        b.dvx += fb * q.gx;
        b.dvy += fb * q.gy;
    }
};

} // namespace sph
