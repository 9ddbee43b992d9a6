// Smoothing kernels (2D); the cubic spline of Monaghan & Lattanzio, paper eq. 3.
#pragma once

#include "solver/types.hpp"

#include <cmath>

namespace sph {

// W(q) = alpha_D (1 - 1.5 q^2 + 0.75 q^3) for q < 1, alpha_D (2 - q)^3 / 4 for 1 <= q < 2, else 0;
// q = r / h, alpha_D = 10 / (7 pi h^2). Support radius 2h.
class CubicSplineKernel {
  public:
    explicit CubicSplineKernel(Real h) : h_(h), invH_(1.0 / h), alphaD_(10.0 / (7.0 * M_PI * h * h)) {}

    static constexpr Real kSupport = 2.0; // support radius in units of h
    Real h() const { return h_; }
    Real radius() const { return kSupport * h_; }

    Real value(Real r) const {
        const Real q = r * invH_;
        if (q < 1.0) return alphaD_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        if (q < 2.0) {
            const Real t = 2.0 - q;
            return alphaD_ * 0.25 * t * t * t;
        }
        return 0.0;
    }

    // dW/dr divided by r, so that grad_a W_ab = rij * gradFactor(r). Finite at r = 0.
    Real gradFactor(Real r) const {
        const Real q = r * invH_;
        if (q < 1.0) return alphaD_ * invH_ * invH_ * (-3.0 + 2.25 * q);
        if (q < 2.0) {
            const Real t = 2.0 - q;
            return -alphaD_ * 0.75 * t * t * invH_ / r;
        }
        return 0.0;
    }

    // W(r) and gradFactor(r) together, sharing q and (2 - q); r > 0 expected for the gradient's 1/r
    // branch (at r = 0 the q < 1 branch applies).
    void evaluate(Real r, Real& W, Real& F) const {
        const Real q = r * invH_;
        if (q < 1.0) {
            W = alphaD_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
            F = alphaD_ * invH_ * invH_ * (-3.0 + 2.25 * q);
        } else {
            const Real t = q < 2.0 ? 2.0 - q : 0.0;
            W = alphaD_ * 0.25 * t * t * t;
            F = -alphaD_ * 0.75 * t * t * invH_ * invH_ / q;
        }
    }

  private:
    Real h_;
    Real invH_;
    Real alphaD_;
};

} // namespace sph
