// SPH continuity equation.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// d rho_a / dt = sum_b m_b v_ab . grad_a W_ab   (paper eq. 7)
// and for b, with v_ba . grad_b W_ba = v_ab . grad_a W_ab, d rho_b / dt gets m_a v_ab . grad_a W_ab.
struct Continuity {
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& a,
                           RateAccumulator& b) {
        const Real dot = q.vx * q.gx + q.vy * q.gy;
        a.drho += in.ps.m[q.b] * dot;
        b.drho += in.ps.m[q.a] * dot;
    }
};

} // namespace sph
