// Monaghan's artificial viscosity, and its absence, as viscosity policies of the momentum term.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// Pi_ab = -alpha cbar_ab mu_ab / rhobar_ab if v_ab . r_ab < 0, else 0;
// mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2), eta^2 = 0.01 h^2   (paper eqs. 10-11, Monaghan 1992).
// With scaledAtWalls the coefficient against a wall or body particle b is alphaBoundary = alpha times
// the boundary factor (DualSPHysics' ViscoBoundFactor; 0 = free slip), at the price of reading b's wall
// flag (one more field per neighbour: the scheme uses it only when the factor is not 1).
// mu_ab comes precomputed with the pair (its sign is that of v_ab . r_ab).
template <bool scaledAtWalls> struct MonaghanViscosity {
    static constexpr unsigned reads = scaledAtWalls ? kSound | kWall : kSound;
    template <class T> static T pi(const TermConstants<T>& k, const PairContext<T>& q) {
        const T cbar = T(0.5) * (q.cA + q.cB);
        T alpha = k.alpha;
        if constexpr (scaledAtWalls) { // both loaded first: no load under the condition, so it vectorises
            const T alphaWall = k.alphaBoundary;
            alpha = q.wallA + q.wallB != T(0) ? alphaWall : alpha;
        }
        return q.mu < T(0) ? -alpha * cbar * q.mu * q.rhobarInv : T(0);
    }
};

using ArtificialViscosity = MonaghanViscosity<false>;
using ArtificialViscosityScaledAtWalls = MonaghanViscosity<true>;

// Inviscid momentum: Pi_ab = 0.
struct NoViscosity {
    static constexpr unsigned reads = 0;
    template <class T> static T pi(const TermConstants<T>&, const PairContext<T>&) { return T(0); }
};

} // namespace sph
