// Pressure, sound speed and P/rho^2 for every particle, from the Tait equation of state.
#include "solver/equation_of_state.hpp"

#include "solver/particles.hpp"

#include <algorithm>

namespace sph {

void applyEquationOfState(const TaitEos& eos, ParticleSet& ps) {
    const int n = ps.size();
    const Real B = eos.stiffness();
    const Real halfGammaMinusOne = 0.5 * (eos.gamma - 1.0);
    const bool integerGamma = eos.gamma == 7.0;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) {
        const Real ratio = ps.rho[i] / eos.rho0;
        Real ratioGamma;
        Real ratioHalf;
        if (integerGamma) {
            const Real r3 = ratio * ratio * ratio;
            ratioGamma = r3 * r3 * ratio;
            ratioHalf = r3;
        } else {
            ratioGamma = std::pow(ratio, eos.gamma);
            ratioHalf = std::pow(ratio, halfGammaMinusOne);
        }
        ps.p[i] = std::max(B * (ratioGamma - 1.0), eos.minPressure);
        ps.c[i] = eos.c0 * ratioHalf;
        ps.pOverRho2[i] = ps.p[i] / (ps.rho[i] * ps.rho[i]);
    }
}

} // namespace sph
