// The rates pass: one gather loop over each particle's neighbours that runs the terms a scene uses.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/pair_block.hpp"
#include "solver/particle_shifting.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace sph {

// A compile-time list of physics terms, each with a static accumulate(constants, pair, a, b) that adds the
// pair's contribution to particle a's rates and to particle b's (a pass that gathers over all neighbours
// uses a's only; the symmetric pass of rates_symmetric.hpp both), and the fields it reads (`reads`).
template <class... Terms> struct TermList {
    static constexpr bool empty = sizeof...(Terms) == 0;
    static constexpr unsigned reads = (0u | ... | Terms::reads);
    template <class Term> using With = TermList<Terms..., Term>;
    template <class Term> static constexpr bool contains = (std::is_same_v<Term, Terms> || ...);
    template <class T>
    static void accumulate(const TermConstants<T>& k, const PairContext<T>& q, RateSums<T>& a,
                           RateSums<T>& b) {
        (Terms::accumulate(k, q, a, b), ...);
    }
};

// Neighbour indices gathered before they go through the terms (a dense flow has about 20).
constexpr int kListCapacity = 256;

// Runs the terms over the neighbours list[0..count) of particle d.a, kLanes at a time, in double. The last
// block is padded with a itself, pushed outside the support, so a padded lane adds exactly zero. The
// loop over a block has no branches, calls or indexed loads, so the compiler vectorises it; each lane
// keeps its own sums, added in a fixed order at the end, so the result does not depend on the threads.
template <class Kernel, class Terms>
void sumOverList(const PairSources<Real>& src, const TermConstants<Real>& k, const Kernel& kernel,
                 const Destination<Real>& d, const int* list, int count,
                 LaneSums<Real, Terms::template contains<ShiftingSums>>& sums) {
    const Real outside2 = 16.0 * src.support2; // q = 8
    BlockLanes<Real, Terms::reads> lanes;
    for (int first = 0; first < count; first += kLanes) {
        lanes.load(src, d, list + first, count - first, outside2);
#pragma omp simd
        for (int j = 0; j < kLanes; ++j) {
            const PairContext<Real> q = pairOf(src, kernel, d, lanes, j);
            RateAccumulator c, unused; // b's side is not needed when every particle gathers its own
            Terms::accumulate(k, q, c, unused);
            sums.add(j, c);
        }
    }
}

// Sums the terms over the neighbours b != a of particle a within the kernel support. The candidates of
// each contiguous cell-row range are tested in a vectorised loop and compacted, without branches, into
// a list of the true neighbours, which then goes through the terms (sumOverList). The order of the
// neighbours, and so of the sums, is fixed.
template <class Kernel, class Terms>
RateAccumulator sumOverNeighbors(const PairSources<Real>& src, const TermConstants<Real>& k,
                                 const neighbors::CellGrid& grid, const Kernel& kernel, int a) {
    const Real* const r = src.r;
    const Real reach2 = src.reach2;
    const Real rax = r[2 * a], ray = r[2 * a + 1];
    const auto d = Destination<Real>::of(src, a);
    LaneSums<Real, Terms::template contains<ShiftingSums>> sums;
    int list[kListCapacity];
    int count = 0;
    int rangeBegin[3], rangeEnd[3];
    const int ranges = grid.neighborRanges(grid.cellOf(a), rangeBegin, rangeEnd);
    for (int range = 0; range < ranges; ++range) {
        const int end = rangeEnd[range];
        for (int first = rangeBegin[range]; first < end; first += kLanes) {
            if (count + kLanes > kListCapacity) {
                sumOverList<Kernel, Terms>(src, k, kernel, d, list, count, sums);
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
                    keep[j] = (rx * rx + ry * ry < reach2 ? 1 : 0) & (first + j != a ? 1 : 0);
                }
            } else { // the range's last, partial block: lanes past the end test a itself
                for (int j = 0; j < kLanes; ++j) {
                    const int b = j < n ? first + j : a;
                    const Real rx = rax - r[2 * b];
                    const Real ry = ray - r[2 * b + 1];
                    keep[j] = (rx * rx + ry * ry < reach2 ? 1 : 0) & (b != a ? 1 : 0);
                }
            }
            for (int j = 0; j < kLanes; ++j) {
                list[count] = first + j;
                count += keep[j];
            }
        }
    }
    sumOverList<Kernel, Terms>(src, k, kernel, d, list, count, sums);
    return sums.total();
}

// Fills dvdt, drdt, drhodt and muMax of every particle, and gradC and divR when the fluid's terms
// include the shifting sums (left as they were otherwise). Fluid particles take FluidTerms, boundary
// particles (dynamic boundary condition) BoundaryTerms; each particle writes only its own rates.
// drdt = v_a + eps * XSPH sum for fluid, the prescribed velocity v_a for boundary particles.
// The wall field (the type as a number, for the terms that tell walls from fluid) is set first.
template <class Kernel, class FluidTerms, class BoundaryTerms>
void computeRates(ParticleSet& ps, const neighbors::CellGrid& grid, const Kernel& kernel,
                  const RateParams& prm, std::vector<PairRecord<Real>>& records) {
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) ps.wall[a] = ps.isWallOrBody(a) ? 1.0 : 0.0;
    const auto src = PairSources<Real>::of(ps, records, prm, kernel);
    const auto k = TermConstants<Real>::of(prm);
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        if (ps.isFluid(a)) {
            const RateAccumulator acc = sumOverNeighbors<Kernel, FluidTerms>(src, k, grid, kernel, a);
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
                acc = sumOverNeighbors<Kernel, BoundaryTerms>(src, k, grid, kernel, a);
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
