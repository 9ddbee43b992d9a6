// The viscous signal speed max_b |mu_ab| of the Monaghan & Kos time-step criterion.
#pragma once

#include "solver/pair.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

// muMax_a = max_b |h v_ab . r_ab / (r_ab^2 + eta^2)|   (Monaghan & Kos 1999)
// |mu_ab| = |mu_ba|: the pair's value goes to both.
struct SignalSpeed {
    static constexpr unsigned reads = 0;
    template <class T>
    static void accumulate(const TermConstants<T>&, const PairContext<T>& q, RateSums<T>& a, RateSums<T>& b) {
        const T mu = std::abs(q.mu);
        a.muMax = mu > a.muMax ? mu : a.muMax; // by value: std::max's reference stops the vectoriser
        b.muMax = mu > b.muMax ? mu : b.muMax;
    }
};

} // namespace sph
