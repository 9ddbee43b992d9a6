// Monaghan's artificial viscosity, and its absence, as viscosity policies of the momentum term.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// Pi_ab = -alpha cbar_ab mu_ab / rhobar_ab if v_ab . r_ab < 0, else 0;
// mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2), eta^2 = 0.01 h^2   (paper eqs. 10-11, Monaghan 1992).
// Against a wall or body particle b the coefficient is alpha * boundaryFactor (DualSPHysics'
// ViscoBoundFactor): with 0 the boundary is free-slip and repels only through pressure.
struct ArtificialViscosity {
    static Real pi(const RateInputs& in, const PairContext& q, Real vr) {
        const Real mu = in.prm.h * vr / (q.r2 + in.prm.eta2);
        const Real cbar = 0.5 * (in.ps.c[q.a] + in.ps.c[q.b]);
        const Real alpha = in.ps.isFluid(q.b) ? in.prm.alpha : in.prm.alphaBoundary;
        return vr < 0.0 ? -alpha * cbar * mu * q.rhobarInv : 0.0;
    }
};

// Inviscid momentum: Pi_ab = 0.
struct NoViscosity {
    static Real pi(const RateInputs&, const PairContext&, Real) { return 0.0; }
};

} // namespace sph
