// What a physics term sees of one particle pair, and what it adds to particle a's rates.
#pragma once

#include "solver/kernel.hpp"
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
    Real slipHalfLength = 0.0; // half a sliding wall particle's segment, dx / 2 [m] (solver/wall_slip.hpp)
};

// The fields of the two particles a term may read besides r, v and rho, which every pair reads. Each term
// names the ones it reads (`reads`): the double pass loads only those of its terms, the single one reads
// b's packed record whole (solver/pair_block.hpp), and the pair gets 0 for a field no term reads.
enum PairField : unsigned {
    kMass = 1u,               // m
    kSound = 2u,              // c
    kWall = 4u,               // the wall flag
    kPOverRho2 = 8u,          // P / rho^2
    kPressure = 16u,          // P
    kBulk = 32u,              // the bulk flag (tension control)
    kDensityDifference = 64u, // rho_a - rho_b, formed in double
    kSlip = 128u,             // the sliding wall's tangent
};

// The terms' constants in the pair loop's precision T.
template <class T> struct TermConstants {
    T alpha, alphaBoundary, repulsionD, repulsionR0sq, diffusion, hydrostaticX, hydrostaticY;
    T invH, kernelNorm, slipHalfLength; // 1 / h, the kernel's alpha_D, dx / 2 (solver/wall_slip.hpp)

    static TermConstants of(const RateParams& p) {
        return {T(p.alpha),           T(p.alphaBoundary), T(p.repulsionD),
                T(p.repulsionR0sq),   T(p.diffusion),     T(p.hydrostatic.x()),
                T(p.hydrostatic.y()), T(1.0 / p.h),       T(CubicSplineKernel::normalisation(p.h)),
                T(p.slipHalfLength)};
    }
};

// Pair quantities precomputed once for all terms (PySPH style), in the pair loop's precision T: a the
// destination, b the source. Plain scalars, so that the loop over a block of pairs vectorises; the two
// particles' fields come with the pair (those no term of the pass reads are left 0), so a term reads
// nothing but the pair. A padding lane of that loop (moved outside the support) gets W = grad W = 0 and
// v_ab = mu_ab = 0, so every term adds exactly zero there.
template <class T> struct PairContext {
    T rx, ry;          // r_ab = r_a - r_b [m], formed in double
    T vx, vy;          // v_ab = v_a - v_b [m/s], formed in double
    T r2;              // |r_ab|^2 [m^2]
    T W;               // W(|r_ab|, h) [1/m^2]
    T gx, gy;          // grad_a W_ab [1/m^3]
    T rhobarInv;       // 1 / rhobar_ab = 2 / (rho_a + rho_b) [m^3/kg]
    T mu;              // mu_ab = h v_ab . r_ab / (r_ab^2 + eta^2) [m/s]
    T rhobarInvOverR2; // 1 / (rhobar_ab (r_ab^2 + eta^2)) [m/kg]
    T rhoA, rhoB;      // densities [kg/m^3]
    T mA, mB;          // masses [kg]
    T cA, cB;          // sound speeds [m/s]
    T wallA, wallB;    // 1 for a wall or body particle, 0 for fluid
    T prA, prB;        // P / rho^2
    T pA, pB;          // pressures [Pa]
    T bulkA, bulkB;    // 1 for fluid away from its free surface
    T rhoAB;           // rho_a - rho_b [kg/m^3], formed in double
    T txA, tyA;        // a sliding wall particle's tangent (ParticleSet::slip), else 0
    T txB, tyB;
};

// Rates of particle a, summed over its neighbours b, in precision T.
template <class T> struct RateSums {
    T drho = 0;               // continuity [kg/m^3/s]
    T dvx = 0, dvy = 0;       // momentum, without gravity [m/s^2]
    T xsphX = 0, xsphY = 0;   // XSPH sum, without eps [m/s]
    T muMax = 0;              // max |mu_ab| [m/s]
    T gradCx = 0, gradCy = 0; // concentration gradient, for particle shifting [1/m]
    T divR = 0;               // divergence of position, for particle shifting [-]
};

using RateAccumulator = RateSums<Real>;

} // namespace sph
