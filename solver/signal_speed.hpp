// The viscous signal speed max_b |mu_ab| of the Monaghan & Kos time-step criterion.
#pragma once

#include "solver/pair.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

// muMax_a = max_b |h v_ab . r_ab / (r_ab^2 + eta^2)|   (Monaghan & Kos 1999)
struct SignalSpeed {
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& acc) {
        const Real mu = in.prm.h * q.vab.dot(q.rab) / (q.r2 + in.prm.eta2);
        acc.muMax = std::max(acc.muMax, std::abs(mu));
    }
};

} // namespace sph
