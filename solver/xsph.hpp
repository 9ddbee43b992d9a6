// XSPH transport-velocity correction.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// d r_a / dt = v_a + eps sum_b (m_b / rhobar_ab) v_ba W_ab   (paper eq. 12, Monaghan 1989);
// this term accumulates the sum, the driver multiplies by eps and adds v_a.
// b gets + m_a / rhobar_ab v_ab W_ab (v_ab = -v_ba). With withWalls (the paper's) wall and body
// particles take part in the mean; without, a pair with one counts zero (the fluid's mean over fluid
// neighbours only), at the price of reading the wall flags.
template <bool withWalls = true> struct XsphMean {
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& a,
                           RateAccumulator& b) {
        Real f = q.rhobarInv * q.W;
        if constexpr (!withWalls) f *= (1.0 - in.ps.wall[q.a]) * (1.0 - in.ps.wall[q.b]); // 1 or 0
        const Real fa = in.ps.m[q.b] * f;
        const Real fb = in.ps.m[q.a] * f;
        a.xsphX -= fa * q.vx;
        a.xsphY -= fa * q.vy;
        b.xsphX += fb * q.vx;
        b.xsphY += fb * q.vy;
    }
};

using Xsph = XsphMean<true>;

} // namespace sph
