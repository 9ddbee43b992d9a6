// Smoothing kernels (2D); the cubic spline of Monaghan & Lattanzio, paper eq. 3.
#pragma once

#include "solver/types.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

// W(q) = alpha_D (1 - 1.5 q^2 + 0.75 q^3) for q < 1, alpha_D (2 - q)^3 / 4 for 1 <= q < 2, else 0;
// q = r / h, alpha_D = 10 / (7 pi h^2). Support radius 2h.
class CubicSplineKernel {
  public:
    explicit CubicSplineKernel(Real h) : h_(h), invH_(1.0 / h), alphaD_(normalisation(h)) {}

    static Real normalisation(Real h) { return 10.0 / (7.0 * M_PI * h * h); }
    // W / alpha_D at q = r / h, branch-free, in precision T (a term's own kernel value, the sliding walls').
    template <class T> static T shape(T q) {
        const T t = std::max(T(2) - q, T(0));
        const T s = std::max(T(1) - q, T(0));
        return T(0.25) * t * t * t - s * s * s;
    }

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

    // W(r) and gradFactor(r) together, without branches: with t = max(2 - q, 0) and s = max(1 - q, 0),
    // W = alpha_D (t^3/4 - s^3) and dW/dq = alpha_D (3 s^2 - 3 t^2/4), which is the piecewise form
    // above on both intervals. q is floored at 1e-9, where the pair vector (and so the gradient) is 0.
    void evaluate(Real r, Real& W, Real& F) const {
        const Real q = std::max(r * invH_, 1e-9);
        const Real t = std::max(2.0 - q, 0.0);
        const Real s = std::max(1.0 - q, 0.0);
        W = alphaD_ * (0.25 * t * t * t - s * s * s);
        F = alphaD_ * invH_ * invH_ * (3.0 * s * s - 0.75 * t * t) / q;
    }

    // The same for r > 0 given r and 1 / r, without a division (the rates pass gets 1 / r from the
    // division it needs anyway), in the pair loop's precision T; W = F = 0 for q >= 2.
    template <class T> void evaluate(T r, T invR, T& W, T& F) const {
        const T q = r * T(invH_);
        const T t = std::max(T(2) - q, T(0));
        const T s = std::max(T(1) - q, T(0));
        W = T(alphaD_) * (T(0.25) * t * t * t - s * s * s);
        F = T(alphaD_) * T(invH_) * (T(3) * s * s - T(0.75) * t * t) * invR;
    }

  private:
    Real h_;
    Real invH_;
    Real alphaD_;
};

} // namespace sph
