// One block of pairs (a, b_j), j < kLanes, as the rates passes evaluate them: b's fields loaded lane by
// lane, then the pair quantities and the terms in one vectorised loop, in the pair loop's precision T.
#pragma once

#include "solver/pair.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace sph {

// The pairs of one particle go through the terms this many at a time, one per vector lane.
constexpr int kLanes = 8;

// What a pair reads of one particle besides r and v, packed in T in the particles' order: one load per
// neighbour and one cache line instead of a load per field from seven arrays.
template <class T> struct alignas(8 * sizeof(T)) PairRecord {
    T rho, m, c, wall, pr, p, bulk, spare; // pr: P / rho^2
};

// Whether the pair loop in precision T reads b's fields from packed records: in single precision (32 bytes
// per particle; 1.05 times the step rate, scripts/benchmark/README.md), not in double (64 bytes per
// particle, and slower than the field arrays: measured 2026-12-18).
template <class T> constexpr bool kPackedRecords = std::is_same_v<T, float>;

// What the pair loops read of the particles and the constants they need, fixed for one pass: positions,
// velocities and densities in double (r_ab, v_ab and rho_a - rho_b are formed in double, then rounded to
// T), the other fields from the records (kPackedRecords) or their arrays.
template <class T> struct PairSources {
    const Real* r;   // x0 y0 x1 y1 ...
    const Real* v;   // the same for velocities
    const Real* rho; // densities
    const Real* m;
    const Real* c;
    const Real* wall;
    const Real* pOverRho2;
    const Real* p;
    const Real* bulk;
    const WallTangent* slip;  // read on its own beside the records (kSlip); null when no particle slides
    const PairRecord<T>* rec; // with kPackedRecords
    Real h, eta2;
    Real support2; // (2h)^2: a pair beyond it adds exactly zero
    // The gather pass's reach^2: the support's, or with sliding walls (2h + dx/2)^2, within which a wall
    // particle's segment still reaches the support (solver/wall_slip.hpp)
    Real reach2;
    Real minDist; // two particles at one point: r_ab = 0 gives grad W = 0, not 0 / 0

    // With kPackedRecords, fills `records` from the fields as they are now (the wall flag set).
    template <class Kernel>
    static PairSources of(const ParticleSet& ps, std::vector<PairRecord<T>>& records, const RateParams& prm,
                          const Kernel& k) {
        if constexpr (kPackedRecords<T>) {
            const int n = ps.size();
            records.resize(n);
#pragma omp parallel for schedule(static)
            for (int a = 0; a < n; ++a)
                records[a] = {T(ps.rho[a]),       T(ps.m[a]), T(ps.c[a]),    T(ps.wall[a]),
                              T(ps.pOverRho2[a]), T(ps.p[a]), T(ps.bulk[a]), T(0)};
        }
        return {ps.r.data()->data(),
                ps.v.data()->data(),
                ps.rho.data(),
                ps.m.data(),
                ps.c.data(),
                ps.wall.data(),
                ps.pOverRho2.data(),
                ps.p.data(),
                ps.bulk.data(),
                ps.slip.empty() ? nullptr : ps.slip.data(),
                kPackedRecords<T> ? records.data() : nullptr,
                prm.h,
                prm.eta2,
                k.radius() * k.radius(),
                ps.slip.empty() ? k.radius() * k.radius()
                                : (k.radius() + prm.slipHalfLength) * (k.radius() + prm.slipHalfLength),
                1e-9 * prm.h};
    }

    PairRecord<T> recordOf(int a) const {
        if constexpr (kPackedRecords<T>) return rec[a];
        return {T(rho[a]), T(m[a]), T(c[a]), T(wall[a]), T(pOverRho2[a]), T(p[a]), T(bulk[a]), T(0)};
    }
};

// Particle a's side of its pairs: position, velocity and density in double, its record and its sliding
// wall's tangent in T.
template <class T> struct Destination {
    int a;
    Real rx, ry, vx, vy, rho;
    PairRecord<T> own;
    T tx, ty;

    static Destination of(const PairSources<T>& s, int a) {
        const WallTangent t = s.slip ? s.slip[a] : WallTangent{};
        return {a,        s.r[2 * a],    s.r[2 * a + 1], s.v[2 * a], s.v[2 * a + 1],
                s.rho[a], s.recordOf(a), T(t.x),         T(t.y)};
    }
};

// b's side of one block, lane by lane: filled by plain loads before the block's vectorised loop, so that
// the loop reads contiguous lanes only: b's record per lane (kPackedRecords), or each field the terms
// read (`reads`) in an array of its own.
template <class T, unsigned reads> struct BlockLanes {
    T rx[kLanes], ry[kLanes], vx[kLanes], vy[kLanes], pad[kLanes], rhoAB[kLanes];
    PairRecord<T> R[kLanes];
    T rho_[kLanes], m_[kLanes], c_[kLanes], wall_[kLanes], pr_[kLanes], p_[kLanes], bulk_[kLanes];
    T tx[kLanes], ty[kLanes]; // the sliding wall's tangent, outside the records (read by few passes)

    // Lanes j < n take b = idx[j]; the others take a itself, `outside2` added to its r^2, so that they add
    // exactly zero.
    void load(const PairSources<T>& s, const Destination<T>& d, const int* idx, int n, Real outside2) {
        for (int j = 0; j < kLanes; ++j) {
            const int b = j < n ? idx[j] : d.a;
            rx[j] = T(d.rx - s.r[2 * b]);
            ry[j] = T(d.ry - s.r[2 * b + 1]);
            vx[j] = T(d.vx - s.v[2 * b]);
            vy[j] = T(d.vy - s.v[2 * b + 1]);
            pad[j] = T(j < n ? 0.0 : outside2);
            if constexpr ((reads & kDensityDifference) != 0) rhoAB[j] = T(d.rho - s.rho[b]);
            if constexpr ((reads & kSlip) != 0) {
                const WallTangent t = s.slip ? s.slip[b] : WallTangent{};
                tx[j] = T(t.x);
                ty[j] = T(t.y);
            }
            if constexpr (kPackedRecords<T>) {
                R[j] = s.rec[b];
            } else {
                rho_[j] = T(s.rho[b]);
                if constexpr ((reads & kMass) != 0) m_[j] = T(s.m[b]);
                if constexpr ((reads & kSound) != 0) c_[j] = T(s.c[b]);
                if constexpr ((reads & kWall) != 0) wall_[j] = T(s.wall[b]);
                if constexpr ((reads & kPOverRho2) != 0) pr_[j] = T(s.pOverRho2[b]);
                if constexpr ((reads & kPressure) != 0) p_[j] = T(s.p[b]);
                if constexpr ((reads & kBulk) != 0) bulk_[j] = T(s.bulk[b]);
            }
        }
    }

    // Lane j's fields.
    T rho(int j) const { return kPackedRecords<T> ? R[j].rho : rho_[j]; }
    T m(int j) const { return kPackedRecords<T> ? R[j].m : m_[j]; }
    T c(int j) const { return kPackedRecords<T> ? R[j].c : c_[j]; }
    T wall(int j) const { return kPackedRecords<T> ? R[j].wall : wall_[j]; }
    T pr(int j) const { return kPackedRecords<T> ? R[j].pr : pr_[j]; }
    T p(int j) const { return kPackedRecords<T> ? R[j].p : p_[j]; }
    T bulk(int j) const { return kPackedRecords<T> ? R[j].bulk : bulk_[j]; }
};

// The pair quantities of lane j. A pair at or beyond the support gets W = grad W = 0 and v_ab = mu_ab = 0,
// so every term adds exactly zero for it. One division per pair: X = r (r^2 + eta^2)(rho_a + rho_b) gives
// 1 / r for the kernel gradient, mu_ab and 1 / rhobar_ab. Branch-free, and always inlined: the vectorised
// loops call it, and GCC's inlining budget would otherwise leave it a call that stops their vectorisation.
template <class T, unsigned reads, class Kernel>
[[gnu::always_inline]] inline PairContext<T> pairOf(const PairSources<T>& s, const Kernel& kernel,
                                                    const Destination<T>& d, const BlockLanes<T, reads>& L,
                                                    int j) {
    const T rx = L.rx[j], ry = L.ry[j];
    const T r2 = rx * rx + ry * ry + L.pad[j];
    const T mask = r2 < T(s.support2) ? T(1) : T(0);
    const T vx = mask * L.vx[j];
    const T vy = mask * L.vy[j];
    const T root = std::sqrt(r2);
    const T dist = root > T(s.minDist) ? root : T(s.minDist);
    const T rhoSum = d.own.rho + L.rho(j);
    const T invX = T(1) / (dist * (r2 + T(s.eta2)) * rhoSum);
    const T D = dist * invX; // 1 / ((r^2 + eta^2)(rho_a + rho_b))
    T W, F;
    kernel.evaluate(dist, (r2 + T(s.eta2)) * rhoSum * invX, W, F);
    PairContext<T> q;
    q.rx = rx;
    q.ry = ry;
    q.vx = vx;
    q.vy = vy;
    q.r2 = r2;
    q.W = W;
    q.gx = F * rx;
    q.gy = F * ry;
    q.rhobarInv = T(2) * (r2 + T(s.eta2)) * D;
    q.mu = T(s.h) * (vx * rx + vy * ry) * rhoSum * D;
    q.rhobarInvOverR2 = T(2) * D;
    q.rhoA = d.own.rho;
    q.rhoB = L.rho(j);
    q.mA = (reads & kMass) != 0 ? d.own.m : T(0);
    q.mB = (reads & kMass) != 0 ? L.m(j) : T(0);
    q.cA = (reads & kSound) != 0 ? d.own.c : T(0);
    q.cB = (reads & kSound) != 0 ? L.c(j) : T(0);
    q.wallA = (reads & kWall) != 0 ? d.own.wall : T(0);
    q.wallB = (reads & kWall) != 0 ? L.wall(j) : T(0);
    q.prA = (reads & kPOverRho2) != 0 ? d.own.pr : T(0);
    q.prB = (reads & kPOverRho2) != 0 ? L.pr(j) : T(0);
    q.pA = (reads & kPressure) != 0 ? d.own.p : T(0);
    q.pB = (reads & kPressure) != 0 ? L.p(j) : T(0);
    q.bulkA = (reads & kBulk) != 0 ? d.own.bulk : T(0);
    q.bulkB = (reads & kBulk) != 0 ? L.bulk(j) : T(0);
    q.rhoAB = (reads & kDensityDifference) != 0 ? L.rhoAB[j] : T(0);
    q.txA = (reads & kSlip) != 0 ? d.tx : T(0);
    q.tyA = (reads & kSlip) != 0 ? d.ty : T(0);
    q.txB = (reads & kSlip) != 0 ? L.tx[j] : T(0);
    q.tyB = (reads & kSlip) != 0 ? L.ty[j] : T(0);
    return q;
}

// Per-lane partial sums of particle a's rates in T; the shifting sums only with `withShifting`.
template <class T, bool withShifting> struct LaneSums {
    T drho[kLanes] = {};
    T dvx[kLanes] = {};
    T dvy[kLanes] = {};
    T xsphX[kLanes] = {};
    T xsphY[kLanes] = {};
    T muMax[kLanes] = {};
    T gradCx[kLanes] = {};
    T gradCy[kLanes] = {};
    T divR[kLanes] = {};

    // Adds one pair's contribution to lane j (inside the vectorised loops).
    void add(int j, const RateSums<T>& c) {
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

    // The lanes summed in double, in a fixed order.
    RateAccumulator total() const {
        RateAccumulator acc;
        for (int j = 0; j < kLanes; ++j) {
            acc.drho += Real(drho[j]);
            acc.dvx += Real(dvx[j]);
            acc.dvy += Real(dvy[j]);
            acc.xsphX += Real(xsphX[j]);
            acc.xsphY += Real(xsphY[j]);
            acc.muMax = std::max(acc.muMax, Real(muMax[j]));
            if constexpr (withShifting) {
                acc.gradCx += Real(gradCx[j]);
                acc.gradCy += Real(gradCy[j]);
                acc.divR += Real(divR[j]);
            }
        }
        return acc;
    }
};

} // namespace sph
