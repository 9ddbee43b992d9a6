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
template <class Viscosity, bool wallsOnlyPush = false> struct Momentum {
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& acc) {
        const Real pi = Viscosity::pi(in, q);
        Real pressure = in.ps.pOverRho2[q.a] + in.ps.pOverRho2[q.b];
        if constexpr (wallsOnlyPush) pressure -= in.ps.wall[q.b] * (pressure < 0.0 ? pressure : 0.0);
        const Real f = in.ps.m[q.b] * (pressure + pi);
        acc.dvx -= f * q.gx;
        acc.dvy -= f * q.gy;
    }
};

} // namespace sph
