// The rates pass that visits each pair of neighbours once and writes both particles (action-reaction).
#pragma once

#include "neighbors/half_list.hpp"
#include "solver/rates.hpp"

namespace sph {

// The pair's contributions to the kLanes neighbours b of one block, scattered after the block.
template <class T, bool withShifting> struct SourceSums {
    T drho[kLanes], dvx[kLanes], dvy[kLanes], xsphX[kLanes], xsphY[kLanes], muMax[kLanes];
    T gradCx[kLanes], gradCy[kLanes], divR[kLanes];

    // Lane j's contribution (inside the vectorised loop).
    void set(int j, const RateSums<T>& c) {
        drho[j] = c.drho;
        dvx[j] = c.dvx;
        dvy[j] = c.dvy;
        xsphX[j] = c.xsphX;
        xsphY[j] = c.xsphY;
        muMax[j] = c.muMax;
        if constexpr (withShifting) {
            gradCx[j] = c.gradCx;
            gradCy[j] = c.gradCy;
            divR[j] = c.divR;
        }
    }
};

// The rates the pass sums into, as plain arrays (a Vec field as x0 y0 x1 y1 ...).
struct RateTargets {
    Real* drho;
    Real* dv;
    Real* xsph; // drdt holds the XSPH sum until the pass's end
    Real* muMax;
    Real* gradC;
    Real* divR;

    static RateTargets of(ParticleSet& ps) {
        return {ps.drhodt.data(), ps.dvdt.data()->data(),  ps.drdt.data()->data(),
                ps.muMax.data(),  ps.gradC.data()->data(), ps.divR.data()};
    }

    // Adds lane j of a block's contributions to particle b's rates (muMax the larger). Each component is
    // added on its own, straight from the block's arrays: no temporary record, whose narrow stores a wide
    // load would wait on.
    template <class T, bool withShifting> void add(int b, const SourceSums<T, withShifting>& s, int j) const {
        drho[b] += Real(s.drho[j]);
        dv[2 * b] += Real(s.dvx[j]);
        dv[2 * b + 1] += Real(s.dvy[j]);
        xsph[2 * b] += Real(s.xsphX[j]);
        xsph[2 * b + 1] += Real(s.xsphY[j]);
        const Real mu = Real(s.muMax[j]);
        muMax[b] = mu > muMax[b] ? mu : muMax[b];
        if constexpr (withShifting) {
            gradC[2 * b] += Real(s.gradCx[j]);
            gradC[2 * b + 1] += Real(s.gradCy[j]);
            divR[b] += Real(s.divR[j]);
        }
    }

    // Adds c to particle a's rates.
    template <bool withShifting> void add(int a, const RateAccumulator& c) const {
        drho[a] += c.drho;
        dv[2 * a] += c.dvx;
        dv[2 * a + 1] += c.dvy;
        xsph[2 * a] += c.xsphX;
        xsph[2 * a + 1] += c.xsphY;
        muMax[a] = c.muMax > muMax[a] ? c.muMax : muMax[a];
        if constexpr (withShifting) {
            gradC[2 * a] += c.gradCx;
            gradC[2 * a + 1] += c.gradCy;
            divR[a] += c.divR;
        }
    }
};

// Particle a's pairs with its neighbours b > a of the half list, kLanes at a time, in precision T: the
// terms give both sides of each pair in one evaluation; a's side goes to its lane sums, b's is added to
// b's rates right after the block (the lanes of one block hold distinct b, so the additions are
// independent).
template <class T, class Kernel, class Terms>
void visitPairsOf(const PairSources<T>& src, const TermConstants<T>& k, const RateTargets& out,
                  const Kernel& kernel, const neighbors::HalfNeighborList& list, int a) {
    constexpr bool withShifting = Terms::template contains<ShiftingSums>;
    const int count = list.count(a);
    if (count == 0) return;
    const int* const nb = list.begin(a);
    const auto d = Destination<T>::of(src, a);
    const Real outside2 = 16.0 * src.support2;
    LaneSums<T, withShifting> sums;
    SourceSums<T, withShifting> block;
    BlockLanes<T, Terms::reads> lanes;
    for (int first = 0; first < count; first += kLanes) {
        const int n = count - first < kLanes ? count - first : kLanes;
        lanes.load(src, d, nb + first, n, outside2);
#pragma omp simd
        for (int j = 0; j < kLanes; ++j) {
            const PairContext<T> q = pairOf(src, kernel, d, lanes, j);
            RateSums<T> ca, cb;
            Terms::accumulate(k, q, ca, cb);
            sums.add(j, ca);
            block.set(j, cb);
        }
        for (int j = 0; j < n; ++j) out.add(nb[first + j], block, j);
    }
    out.add<withShifting>(a, sums.total());
}

// The rates of computeRates (rates.hpp), each pair evaluated once. The list's pairs reach up to its build
// radius (the kernel's support plus the grid's skin); those beyond the support add exactly zero. The
// pairs are visited band by band of the list, the even bands in parallel and then the odd ones (a band's
// pairs reach at most into the next band), each band by one thread in index order: no two threads write
// one particle, and every sum's order is fixed by the particles alone, so the result is bitwise the same
// at any number of threads. Every pair takes the fluid's terms on both sides; a wall or body particle
// keeps its density rate, only when BoundaryTerms has continuity, and in dvdt the reaction of its pairs
// (the gather pass leaves it zero).
template <class T, class Kernel, class FluidTerms, class BoundaryTerms>
void computeRatesSymmetric(ParticleSet& ps, const neighbors::HalfNeighborList& list, const Kernel& kernel,
                           const RateParams& prm, std::vector<PairRecord<T>>& records) {
    static_assert(FluidTerms::template contains<Continuity>, "the fluid's terms include continuity");
    static_assert(BoundaryTerms::empty || std::is_same_v<BoundaryTerms, TermList<Continuity>>,
                  "boundary particles take continuity or nothing, both contained in the fluid's terms");
    constexpr bool withShifting = FluidTerms::template contains<ShiftingSums>;
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        ps.wall[a] = ps.isWallOrBody(a) ? 1.0 : 0.0;
        ps.drhodt[a] = 0.0;
        ps.dvdt[a] = Vec::Zero();
        ps.drdt[a] = Vec::Zero(); // the XSPH sum, until the end
        ps.muMax[a] = 0.0;
        if constexpr (withShifting) {
            ps.gradC[a] = Vec::Zero();
            ps.divR[a] = 0.0;
        }
    }
    const auto src = PairSources<T>::of(ps, records, prm, kernel);
    const auto constants = TermConstants<T>::of(prm);
    const RateTargets out = RateTargets::of(ps);
    for (int colour = 0; colour < 2; ++colour) {
        const std::vector<int>& bands = list.bandsByWork(colour);
        const int count = static_cast<int>(bands.size());
#pragma omp parallel for schedule(dynamic, 1)
        for (int i = 0; i < count; ++i)
            for (int a = list.bandBegin(bands[i]); a < list.bandEnd(bands[i]); ++a)
                visitPairsOf<T, Kernel, FluidTerms>(src, constants, out, kernel, list, a);
    }
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        if (ps.isFluid(a)) {
            ps.dvdt[a] += prm.gravity;
            ps.drdt[a] = ps.v[a] + prm.eps * ps.drdt[a];
        } else {
            if constexpr (BoundaryTerms::empty) ps.drhodt[a] = 0.0;
            // dvdt keeps the pairs' reaction: the force per unit mass of its neighbours on it (the
            // fluid's on a wall, for the body's drag; its motion is prescribed, so nothing integrates it).
            ps.drdt[a] = ps.v[a];
            ps.muMax[a] = 0.0;
            if constexpr (withShifting) {
                ps.gradC[a] = Vec::Zero();
                ps.divR[a] = 0.0;
            }
        }
    }
}

} // namespace sph
