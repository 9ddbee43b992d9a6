// Density diffusion (delta-SPH) in its hydrostatic-consistent form.
#pragma once

#include "solver/pair.hpp"

namespace sph {

// d rho_a / dt += 2 delta h c0 sum_b psi_ab (r_ab . grad_a W_ab) / (r_ab^2 + eta^2) V_b
// (Molteni & Colagrossi 2009), psi_ab = rho_a - rho_b less its hydrostatic part, rho0 g . r_ab / c0^2
// (Fourtakas et al. 2019, linearised over the kernel's support), so still water keeps its hydrostatic
// density. With r_ab . grad_a W_ab < 0 it is a Laplacian of the dynamic density: a peak falls, a trough
// fills. Between fluid particles only (Fourtakas et al.: a wall's density stays its own); the pair's volume
// is m / rhobar_ab on both sides, so b gets the opposite with m_a and the pair carries no net mass.
struct DensityDiffusion {
    static constexpr unsigned reads = kWall | kMass | kDensityDifference;
    template <class T>
    static void accumulate(const TermConstants<T>& k, const PairContext<T>& q, RateSums<T>& a,
                           RateSums<T>& b) {
        const T fluidPair = (T(1) - q.wallA) * (T(1) - q.wallB); // 1 or 0
        const T psi = q.rhoAB - (k.hydrostaticX * q.rx + k.hydrostaticY * q.ry);
        const T f = k.diffusion * fluidPair * psi * (q.rx * q.gx + q.ry * q.gy) * q.rhobarInvOverR2;
        a.drho += q.mB * f;
        b.drho -= q.mA * f;
    }
};

} // namespace sph
