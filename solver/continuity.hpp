// SPH continuity equation.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// d rho_a / dt = sum_b m_b v_ab . grad_a W_ab   (paper eq. 7)
// and for b, with v_ba . grad_b W_ba = v_ab . grad_a W_ab, d rho_b / dt gets m_a v_ab . grad_a W_ab.
struct Continuity {
    static constexpr unsigned reads = kMass;
    template <class T>
    static void accumulate(const TermConstants<T>&, const PairContext<T>& q, RateSums<T>& a, RateSums<T>& b) {
        const T dot = q.vx * q.gx + q.vy * q.gy;
        a.drho += q.mB * dot;
        b.drho += q.mA * dot;
    }
};

} // namespace sph
