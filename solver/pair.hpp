// What a physics term sees of one particle pair, and what it adds to particle a's rates.
#pragma once

#include "solver/particles.hpp"

namespace sph {

// Constants of the rate terms, fixed for one evaluation.
struct RateParams {
    Real h = 0.0;                  // smoothing length [m]
    Real eta2 = 0.0;               // 0.01 h^2 [m^2], regularises mu_ab
    Real alpha = 0.0;              // artificial viscosity coefficient between fluid particles [-]
    Real alphaBoundary = 0.0;      // the same against wall and body particles [-]
    Real eps = 0.0;                // XSPH coefficient [-]
    Vec gravity = Vec::Zero();     // body force at this time [m/s^2]
    Real repulsionD = 0.0;         // wall repulsion strength D [m^2/s^2] (solver/wall_repulsion.hpp)
    Real repulsionR0sq = 0.0;      // wall repulsion range r0^2 [m^2]
    Real diffusion = 0.0;          // density diffusion 2 delta h c0 [m^2/s] (solver/density_diffusion.hpp)
    Vec hydrostatic = Vec::Zero(); // rho0 gravity / c0^2: the hydrostatic density gradient [kg/m^4]
};

// Read-only view of the particles for the terms.
struct RateInputs {
    const ParticleSet& ps;
    const RateParams& prm;
};

// Pair quantities precomputed once for all terms (PySPH style): a the destination, b the source.
// Plain scalars, so that the rates pass's loop over neighbours vectorises. A padding lane of that loop
// (b = a, moved outside the support) gets W = grad W = 0 and v_ab = mu_ab = 0, so every term adds
// exactly zero there.
struct PairContext {
    int a;
    int b;
    Real rx, ry;          // r_ab = r_a - r_b [m]
    Real vx, vy;          // v_ab = v_a - v_b [m/s]
    Real r2;              // |r_ab|^2 [m^2]
    Real W;               // W(|r_ab|, h) [1/m^2]
    Real gx, gy;          // grad_a W_ab [1/m^3]
    Real rhobarInv;       // 1 / rhobar_ab = 2 / (rho_a + rho_b) [m^3/kg]
    Real mu;              // mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2) [m/s]
    Real rhobarInvOverR2; // 1 / (rhobar_ab (r_ab^2 + eta^2)) [m/kg]
};

// Rates of particle a, summed over its neighbours b.
struct RateAccumulator {
    Real drho = 0.0;                 // continuity [kg/m^3/s]
    Real dvx = 0.0, dvy = 0.0;       // momentum, without gravity [m/s^2]
    Real xsphX = 0.0, xsphY = 0.0;   // XSPH sum, without eps [m/s]
    Real muMax = 0.0;                // max |mu_ab| [m/s]
    Real gradCx = 0.0, gradCy = 0.0; // concentration gradient, for particle shifting [1/m]
    Real divR = 0.0;                 // divergence of position, for particle shifting [-]
};

} // namespace sph
