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
template <class Viscosity, bool wallsOnlyPush = false> struct Momentum {
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& a,
                           RateAccumulator& b) {
        const Real pi = Viscosity::pi(in, q);
        Real pressure = in.ps.pOverRho2[q.a] + in.ps.pOverRho2[q.b];
        if constexpr (wallsOnlyPush) {
            const Real wa = in.ps.wall[q.a], wb = in.ps.wall[q.b];
            const Real againstWall = wa > wb ? wa : wb;
            pressure -= againstWall * (pressure < 0.0 ? pressure : 0.0);
        }
        const Real f = pressure + pi;
        const Real fa = in.ps.m[q.b] * f;
        const Real fb = in.ps.m[q.a] * f;
        a.dvx -= fa * q.gx;
        a.dvy -= fa * q.gy;
        b.dvx += fb * q.gx;
        b.dvy += fb * q.gy;
    }
};

} // namespace sph
