// Helpers shared by the unit tests: small particle sets and settings.
#pragma once

#include "solver/simulation.hpp"

#include <random>

namespace sph::test {

// Settings for a free set of fluid particles with spacing dx: no gravity, a box around [-1, 1]^2.
inline SolverSettings freeSettings(Real dx) {
    SolverSettings s;
    s.dx = dx;
    s.gravity = Vec::Zero();
    s.domain = {Vec(-1.0, -1.0), Vec(1.0, 1.0)};
    s.eos.c0 = 20.0;
    // The terms' formulae are checked in double, to round-off; the single-precision pair loop against the
    // double one in test_rates_symmetric.cpp.
    s.pairPrecision = PairPrecision::Double;
    return s;
}

// An n x n lattice of fluid particles centred on the origin, optionally jittered by up to
// jitter * dx, with density rho and mass rho0 dx^2.
inline ParticleSet lattice(int n, Real dx, Real rho, Real jitter = 0.0, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-jitter * dx, jitter * dx);
    ParticleSet ps;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            ps.add(Vec((i - 0.5 * (n - 1)) * dx + u(rng), (j - 0.5 * (n - 1)) * dx + u(rng)), Vec::Zero(),
                   rho, 1000.0 * dx * dx, ParticleType::Fluid);
    return ps;
}

// Random velocities in [-1, 1]^2 m/s and densities rho0 (1 +- drho/1000) [kg/m^3] for every particle.
inline void randomizeVelocityAndDensity(ParticleSet& ps, Real drho, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    for (int a = 0; a < ps.size(); ++a) {
        ps.v[a] = Vec(u(rng), u(rng));
        ps.rho[a] = 1000.0 + drho * u(rng);
    }
}

// Index of the particle with the given id.
inline int indexOfId(const ParticleSet& ps, int id) {
    for (int a = 0; a < ps.size(); ++a)
        if (ps.id[a] == id) return a;
    return -1;
}

} // namespace sph::test
