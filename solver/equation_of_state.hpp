// Tait equation of state, paper eq. 6.
#pragma once

#include "solver/types.hpp"

#include <cmath>
#include <limits>

namespace sph {

// P = B ((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma; c = c0 (rho/rho0)^((gamma-1)/2).
struct TaitEos {
    Real rho0 = 1000.0; // reference density [kg/m^3]
    Real c0 = 10.0;     // reference sound speed [m/s]
    Real gamma = 7.0;   // polytropic index [-]
    // The lowest pressure the fluid holds [Pa]: below it water cavitates, so the equation of state gives
    // no more tension (p_v - p_atm = -98,985 Pa for water at 20 C, gauge); -infinity: no floor.
    Real minPressure = -std::numeric_limits<Real>::infinity();

    Real stiffness() const { return c0 * c0 * rho0 / gamma; }
    Real pressure(Real rho) const { return stiffness() * (std::pow(rho / rho0, gamma) - 1.0); }
    Real soundSpeed(Real rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
    // The density at which the pressure is P (inverse of pressure()).
    Real density(Real P) const { return rho0 * std::pow(1.0 + P / stiffness(), 1.0 / gamma); }
};

struct ParticleSet;

// Sets p, c and P/rho^2 of every particle from its density; p is held at eos.minPressure from below.
void applyEquationOfState(const TaitEos& eos, ParticleSet& ps);

} // namespace sph
