// The rates pass: one gather loop over each particle's neighbours that runs the terms a scene uses.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/pair.hpp"
#include "solver/particle_shifting.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace sph {

// A compile-time list of physics terms, each with a static accumulate(inputs, pair, a, b) that adds the
// pair's contribution to particle a's rates and to particle b's (a pass that gathers over all neighbours
// uses a's only; the symmetric pass of rates_symmetric.hpp both).
template <class... Terms> struct TermList {
    static constexpr bool empty = sizeof...(Terms) == 0;
    template <class Term> using With = TermList<Terms..., Term>;
    template <class Term> static constexpr bool contains = (std::is_same_v<Term, Terms> || ...);
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& a,
                           RateAccumulator& b) {
        (Terms::accumulate(in, q, a, b), ...);
    }
};

// The true neighbours of a particle go through the terms this many at a time, one per vector lane.
constexpr int kLanes = 8;
// Neighbour indices gathered before they go through the terms (a dense flow has about 20).
constexpr int kListCapacity = 256;

// Per-lane partial sums of particle a's rates; the shifting sums only with `withShifting`.
template <bool withShifting> struct LaneSums {
    Real drho[kLanes] = {};
    Real dvx[kLanes] = {};
    Real dvy[kLanes] = {};
    Real xsphX[kLanes] = {};
    Real xsphY[kLanes] = {};
    Real muMax[kLanes] = {};
    Real gradCx[kLanes] = {};
    Real gradCy[kLanes] = {};
    Real divR[kLanes] = {};

    // Adds one pair's contribution to lane j (inside the vectorised loops).
    void add(int j, const RateAccumulator& c) {
        drho[j] += c.drho;
        dvx[j] += c.dvx;
        dvy[j] += c.dvy;
        xsphX[j] += c.xsphX;
        xsphY[j] += c.xsphY;
        muMax[j] = c.muMax > muMax[j] ? c.muMax : muMax[j];
        if constexpr (withShifting) {
            gradCx[j] += c.gradCx;
            gradCy[j] += c.gradCy;
            divR[j] += c.divR;
        }
    }

    // The lanes summed in a fixed order.
    RateAccumulator total() const {
        RateAccumulator acc;
        for (int j = 0; j < kLanes; ++j) {
            acc.drho += drho[j];
            acc.dvx += dvx[j];
            acc.dvy += dvy[j];
            acc.xsphX += xsphX[j];
            acc.xsphY += xsphY[j];
            acc.muMax = std::max(acc.muMax, muMax[j]);
            if constexpr (withShifting) {
                acc.gradCx += gradCx[j];
                acc.gradCy += gradCy[j];
                acc.divR += divR[j];
            }
        }
        return acc;
    }
};

// What the pair loop reads of the destination particle a.
struct Destination {
    int a;
    Real rx, ry, vx, vy, rho;
};

// What the pair loops read of the particles and the constants they need, fixed for one pass.
struct PairSources {
    const Real* r;   // x0 y0 x1 y1 ...
    const Real* v;   // the same for velocities
    const Real* rho; // densities
    Real h, eta2;
    Real support2; // (2h)^2: a pair beyond it adds exactly zero
    Real minDist;  // two particles at one point: r_ab = 0 gives grad W = 0, not 0 / 0

    template <class Kernel>
    static PairSources of(const ParticleSet& ps, const RateParams& prm, const Kernel& k) {
        return {ps.r.data()->data(),     ps.v.data()->data(), ps.rho.data(), prm.h, prm.eta2,
                k.radius() * k.radius(), 1e-9 * prm.h};
    }
};

// The pair quantities of d.a and b, `pad` added to r^2 (0, or enough to push a padding lane outside the
// support). A pair at or beyond the support gets W = grad W = 0 and v_ab = mu_ab = 0, so every term adds
// exactly zero for it. One division per pair: X = r (r^2 + eta^2)(rho_a + rho_b) gives 1 / r for the
// kernel gradient, mu_ab and 1 / rhobar_ab. Branch-free, and always inlined: the vectorised loops call
// it, and GCC's inlining budget would otherwise leave it a call that stops their vectorisation.
template <class Kernel>
[[gnu::always_inline]] inline PairContext pairOf(const PairSources& s, const Kernel& kernel,
                                                 const Destination& d, int b, Real pad) {
    const Real rx = d.rx - s.r[2 * b];
    const Real ry = d.ry - s.r[2 * b + 1];
    const Real r2 = rx * rx + ry * ry + pad;
    const Real mask = r2 < s.support2 ? 1.0 : 0.0;
    const Real vx = mask * (d.vx - s.v[2 * b]);
    const Real vy = mask * (d.vy - s.v[2 * b + 1]);
    const Real root = std::sqrt(r2);
    const Real dist = root > s.minDist ? root : s.minDist;
    const Real rhoSum = d.rho + s.rho[b];
    const Real invX = 1.0 / (dist * (r2 + s.eta2) * rhoSum);
    const Real D = dist * invX; // 1 / ((r^2 + eta^2)(rho_a + rho_b))
    Real W, F;
    kernel.evaluate(dist, (r2 + s.eta2) * rhoSum * invX, W, F);
    return PairContext{d.a,
                       b,
                       rx,
                       ry,
                       vx,
                       vy,
                       r2,
                       W,
                       F * rx,
                       F * ry,
                       2.0 * (r2 + s.eta2) * D,
                       s.h * (vx * rx + vy * ry) * rhoSum * D,
                       2.0 * D};
}

// Runs the terms over the neighbours list[0..count) of particle d.a, kLanes at a time. The list is padded
// to whole blocks with a itself, pushed outside the support, so a padded lane adds exactly zero. The loop
// has no branches and no calls, so the compiler vectorises it; each lane keeps its own sums, added in a
// fixed order at the end, so the result does not depend on the threads.
template <class Kernel, class Terms>
void sumOverList(const RateInputs& in, const Kernel& kernel, const Destination& d, int* list, int count,
                 LaneSums<Terms::template contains<ShiftingSums>>& sums) {
    const PairSources src = PairSources::of(in.ps, in.prm, kernel);
    const Real outside2 = 16.0 * src.support2; // q = 8
    Real pad[kLanes];
    const int padded = (count + kLanes - 1) / kLanes * kLanes;
    for (int k = count; k < padded; ++k) list[k] = d.a;
    for (int first = 0; first < padded; first += kLanes) {
        for (int j = 0; j < kLanes; ++j) pad[j] = first + j < count ? 0.0 : outside2;
#pragma omp simd
        for (int j = 0; j < kLanes; ++j) {
            const PairContext q = pairOf(src, kernel, d, list[first + j], pad[j]);
            RateAccumulator c, unused; // b's side is not needed when every particle gathers its own
            Terms::accumulate(in, q, c, unused);
            sums.add(j, c);
        }
    }
}

// Sums the terms over the neighbours b != a of particle a within the kernel support. The candidates of
// each contiguous cell-row range are tested in a vectorised loop and compacted, without branches, into
// a list of the true neighbours, which then goes through the terms (sumOverList). The order of the
// neighbours, and so of the sums, is fixed.
template <class Kernel, class Terms>
RateAccumulator sumOverNeighbors(const RateInputs& in, const neighbors::CellGrid& grid, const Kernel& kernel,
                                 int a) {
    const Real* const r = in.ps.r.data()->data();
    const Real support2 = kernel.radius() * kernel.radius();
    const Real rax = r[2 * a], ray = r[2 * a + 1];
    const Destination d{a, rax, ray, in.ps.v[a].x(), in.ps.v[a].y(), in.ps.rho[a]};
    LaneSums<Terms::template contains<ShiftingSums>> sums;
    int list[kListCapacity + kLanes]; // room for the padding of the last block
    int count = 0;
    int rangeBegin[3], rangeEnd[3];
    const int ranges = grid.neighborRanges(grid.cellOf(a), rangeBegin, rangeEnd);
    for (int range = 0; range < ranges; ++range) {
        const int end = rangeEnd[range];
        for (int first = rangeBegin[range]; first < end; first += kLanes) {
            if (count + kLanes > kListCapacity) {
                sumOverList<Kernel, Terms>(in, kernel, d, list, count, sums);
                count = 0;
            }
            int keep[kLanes];
            const int n = end - first;
            if (n >= kLanes) { // a whole block: a vectorised test
                const Real* const block = r + 2 * first;
#pragma omp simd
                for (int j = 0; j < kLanes; ++j) {
                    const Real rx = rax - block[2 * j];
                    const Real ry = ray - block[2 * j + 1];
                    keep[j] = (rx * rx + ry * ry < support2 ? 1 : 0) & (first + j != a ? 1 : 0);
                }
            } else { // the range's last, partial block: lanes past the end test a itself
                for (int j = 0; j < kLanes; ++j) {
                    const int b = j < n ? first + j : a;
                    const Real rx = rax - r[2 * b];
                    const Real ry = ray - r[2 * b + 1];
                    keep[j] = (rx * rx + ry * ry < support2 ? 1 : 0) & (b != a ? 1 : 0);
                }
            }
            for (int j = 0; j < kLanes; ++j) {
                list[count] = first + j;
                count += keep[j];
            }
        }
    }
    sumOverList<Kernel, Terms>(in, kernel, d, list, count, sums);
    return sums.total();
}

// Fills dvdt, drdt, drhodt and muMax of every particle, and gradC and divR when the fluid's terms
// include the shifting sums (left as they were otherwise). Fluid particles take FluidTerms, boundary
// particles (dynamic boundary condition) BoundaryTerms; each particle writes only its own rates.
// drdt = v_a + eps * XSPH sum for fluid, the prescribed velocity v_a for boundary particles.
// The wall field (the type as a number, for the terms that tell walls from fluid) is set first.
template <class Kernel, class FluidTerms, class BoundaryTerms>
void computeRates(ParticleSet& ps, const neighbors::CellGrid& grid, const Kernel& kernel,
                  const RateParams& prm) {
    const RateInputs in{ps, prm};
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) ps.wall[a] = ps.isWallOrBody(a) ? 1.0 : 0.0;
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        if (ps.isFluid(a)) {
            const RateAccumulator acc = sumOverNeighbors<Kernel, FluidTerms>(in, grid, kernel, a);
            ps.drhodt[a] = acc.drho;
            ps.dvdt[a] = Vec(acc.dvx, acc.dvy) + prm.gravity;
            ps.drdt[a] = ps.v[a] + prm.eps * Vec(acc.xsphX, acc.xsphY);
            ps.muMax[a] = acc.muMax;
            if constexpr (FluidTerms::template contains<ShiftingSums>) {
                ps.gradC[a] = Vec(acc.gradCx, acc.gradCy);
                ps.divR[a] = acc.divR;
            }
        } else {
            RateAccumulator acc;
            if constexpr (!BoundaryTerms::empty)
                acc = sumOverNeighbors<Kernel, BoundaryTerms>(in, grid, kernel, a);
            ps.drhodt[a] = acc.drho;
            ps.dvdt[a] = Vec::Zero();
            ps.drdt[a] = ps.v[a];
            ps.muMax[a] = 0.0;
            if constexpr (FluidTerms::template contains<ShiftingSums>) {
                ps.gradC[a] = Vec::Zero();
                ps.divR[a] = 0.0;
            }
        }
    }
}

} // namespace sph
