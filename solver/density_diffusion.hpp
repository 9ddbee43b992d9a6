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
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& a,
                           RateAccumulator& b) {
        const Real fluidPair = (1.0 - in.ps.wall[q.a]) * (1.0 - in.ps.wall[q.b]); // 1 or 0
        const Real psi =
            in.ps.rho[q.a] - in.ps.rho[q.b] - (in.prm.hydrostatic.x() * q.rx + in.prm.hydrostatic.y() * q.ry);
        const Real f = in.prm.diffusion * fluidPair * psi * (q.rx * q.gx + q.ry * q.gy) * q.rhobarInvOverR2;
        a.drho += in.ps.m[q.b] * f;
        b.drho -= in.ps.m[q.a] * f;
    }
};

} // namespace sph
