// The rates pass: one gather loop over each particle's neighbours that runs the terms a scene uses.
#pragma once

#include "neighbors/cell_grid.hpp"
#include "solver/pair.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

// A compile-time list of physics terms, each with a static accumulate(inputs, pair, accumulator).
template <class... Terms> struct TermList {
    static constexpr bool empty = sizeof...(Terms) == 0;
    static void accumulate(const RateInputs& in, const PairContext& q, RateAccumulator& acc) {
        (Terms::accumulate(in, q, acc), ...);
    }
};

// Candidates of a cell-row range are compacted into this many neighbour indices at a time.
constexpr int kNeighborChunk = 128;

// Sums the terms over the neighbours b != a within the kernel support of particle a. Each cell-row
// range is first compacted, without branches, into the indices of the true neighbours; the terms then
// run over that short list, so the accept/reject pattern of a disordered flow costs no mispredicted
// branches. The order of the neighbours, and so of the sums, is fixed.
template <class Kernel, class Terms>
RateAccumulator sumOverNeighbors(const RateInputs& in, const neighbors::CellGrid& grid, const Kernel& kernel,
                                 int a) {
    const ParticleSet& ps = in.ps;
    const Real support2 = kernel.radius() * kernel.radius();
    const Vec ra = ps.r[a];
    const Vec va = ps.v[a];
    const Real rhoa = ps.rho[a];
    RateAccumulator acc;
    int list[kNeighborChunk];
    grid.forEachNeighborRange(grid.cellOf(a), [&](int begin, int end) {
        for (int first = begin; first < end; first += kNeighborChunk) {
            const int last = std::min(end, first + kNeighborChunk);
            int count = 0;
            for (int b = first; b < last; ++b) {
                list[count] = b;
                count += ((ra - ps.r[b]).squaredNorm() < support2) & (b != a);
            }
            for (int k = 0; k < count; ++k) {
                const int b = list[k];
                const Vec rab = ra - ps.r[b];
                const Real r2 = rab.squaredNorm();
                Real W, F;
                kernel.evaluate(std::sqrt(r2), W, F);
                const PairContext q{a, b, rab, va - ps.v[b], r2, W, F * rab, 2.0 / (rhoa + ps.rho[b])};
                Terms::accumulate(in, q, acc);
            }
        }
    });
    return acc;
}

// Fills dvdt, drdt, drhodt and muMax of every particle. Fluid particles take FluidTerms, boundary
// particles (dynamic boundary condition) BoundaryTerms; each particle writes only its own rates.
// drdt = v_a + eps * XSPH sum for fluid, the prescribed velocity v_a for boundary particles.
template <class Kernel, class FluidTerms, class BoundaryTerms>
void computeRates(ParticleSet& ps, const neighbors::CellGrid& grid, const Kernel& kernel,
                  const RateParams& prm) {
    const RateInputs in{ps, prm};
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        if (ps.isFluid(a)) {
            const RateAccumulator acc = sumOverNeighbors<Kernel, FluidTerms>(in, grid, kernel, a);
            ps.drhodt[a] = acc.drho;
            ps.dvdt[a] = acc.dv + prm.gravity;
            ps.drdt[a] = ps.v[a] + prm.eps * acc.xsph;
            ps.muMax[a] = acc.muMax;
        } else {
            RateAccumulator acc;
            if constexpr (!BoundaryTerms::empty)
                acc = sumOverNeighbors<Kernel, BoundaryTerms>(in, grid, kernel, a);
            ps.drhodt[a] = acc.drho;
            ps.dvdt[a] = Vec::Zero();
            ps.drdt[a] = ps.v[a];
            ps.muMax[a] = 0.0;
        }
    }
}

} // namespace sph
