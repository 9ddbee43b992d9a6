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
    static constexpr unsigned reads = withWalls ? kMass : kMass | kWall;
    template <class T>
    static void accumulate(const TermConstants<T>&, const PairContext<T>& q, RateSums<T>& a, RateSums<T>& b) {
        T f = q.rhobarInv * q.W;
        if constexpr (!withWalls) f *= (T(1) - q.wallA) * (T(1) - q.wallB); // 1 or 0
        const T fa = q.mB * f;
        const T fb = q.mA * f;
        a.xsphX -= fa * q.vx;
        a.xsphY -= fa * q.vy;
        b.xsphX += fb * q.vx;
        b.xsphY += fb * q.vy;
    }
};

using Xsph = XsphMean<true>;

} // namespace sph
