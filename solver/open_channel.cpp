// The open channel's exchange of particles at its ends, its damping zone and its frame force
// (solver/open_channel.hpp).
#include "solver/open_channel.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph {

namespace {

// The water's mean level over [x0, x1) above the undisturbed depth: the fluid particles' area (dx^2
// each) weighted by sin^2 across the zone (whose integral is (x1 - x0) / 2), in index order, so the sum
// is the same at any thread count.
Real levelOver(const ParticleSet& ps, Real x0, Real x1, Real dx, Real depth) {
    const Real length = x1 - x0;
    Real area = 0.0;
    for (int a = 0; a < ps.size(); ++a) {
        const Real x = ps.r[a].x();
        if (!ps.isFluid(a) || x < x0 || x >= x1) continue;
        const Real s = std::sin(M_PI * (x - x0) / length);
        area += s * s;
    }
    return area * dx * dx / (0.5 * length) - depth;
}

// The stream's velocity u plus sqrt(g / d) eta along it.
Vec withLongWave(const Vec& u, Real gravity, Real depth, Real eta) {
    const Real speed = u.norm();
    if (speed == 0.0) return u;
    return u + std::sqrt(gravity / depth) * eta * u / speed;
}

} // namespace

Real OpenChannel::outflowLevel(const ParticleSet& ps) const {
    return levelOver(ps, outflowX, dampingEnd, dx, depth);
}

Real OpenChannel::inflowLevel(const ParticleSet& ps) const {
    return inflowZone > 0.0 ? levelOver(ps, inflowX - inflowZone, inflowX, dx, depth) : 0.0;
}

Vec OpenChannel::outflowVelocity(Real t) const {
    return withLongWave(stream.velocity(t), gravity, depth, outflowLevel_);
}

Vec OpenChannel::inflowVelocity(Real t) const {
    return withLongWave(stream.velocity(t), gravity, depth, -inflowLevel_);
}

void OpenChannel::exchange(ParticleSet& ps, Real t) {
    const int n = ps.size();
    outflowLevel_ = outflowLevel(ps);
    inflowLevel_ = inflowLevel(ps);
    const Vec u = outflowVelocity(t);
    const Real middle = 0.5 * (inflowX + outflowX); // inflow buffer upstream of it, outflow downstream
    std::vector<int> keep;
    std::vector<int> entered; // inflow buffer particles that became fluid: each leaves a copy behind
    keep.reserve(n);
    std::int32_t lastId = 0;
    for (int a = 0; a < n; ++a) {
        lastId = std::max(lastId, ps.id[a]);
        Vec& r = ps.r[a];
        switch (ps.type[a]) {
        case ParticleType::Body:
            if (r.x() < beltStart) r.x() += beltLength;
            break;
        case ParticleType::Buffer:
            if (r.x() > middle && r.x() < inflowX) {
                ps.type[a] = ParticleType::Fluid;
                entered.push_back(a);
            } else if (r.x() < middle && r.x() < outflowX - bufferWidth) {
                continue; // out of the channel: dropped
            }
            break;
        case ParticleType::Fluid:
            if (r.x() < outflowX) {
                ps.type[a] = ParticleType::Buffer;
                ps.v[a] = u;
            }
            break;
        default:
            break;
        }
        keep.push_back(a);
    }
    const int dropped = n - static_cast<int>(keep.size());
    if (!entered.empty()) {
        const int added = static_cast<int>(entered.size());
        ps.resize(n + added);
        ParticleSet::forEachField(ps, [&](std::string_view, FieldRole, auto& field) {
            for (int k = 0; k < added; ++k) field[n + k] = field[entered[k]];
        });
        for (int k = 0; k < added; ++k) {
            ps.r[n + k].x() += bufferWidth;
            ps.type[n + k] = ParticleType::Buffer;
            ps.id[n + k] = ++lastId;
            keep.push_back(n + k);
        }
    }
    if (dropped > 0) {
        ps.reorder(keep, false);
        ps.resize(static_cast<int>(keep.size())); // the fields a reorder does not carry
    }
}

void OpenChannel::applyBufferVelocity(ParticleSet& ps, Real t) const {
    const Vec in = inflowVelocity(t);
    const Vec out = outflowVelocity(t);
    const Real middle = 0.5 * (inflowX + outflowX);
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a)
        if (ps.type[a] == ParticleType::Buffer) ps.v[a] = ps.r[a].x() > middle ? in : out;
}

void OpenChannel::damp(ParticleSet& ps, Real t, Real dt) const {
    const Vec u = outflowVelocity(t);
    const Real length = dampingEnd - outflowX;
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        const Real x = ps.r[a].x();
        if (!ps.isFluid(a) || x >= dampingEnd || x < outflowX) continue;
        const Real s = (dampingEnd - x) / length;
        ps.v[a] = u + std::exp(-dampingRate * s * s * dt) * (ps.v[a] - u);
    }
}

} // namespace sph
