// The open channel's exchange of particles at its ends, its damping zone, its stream and its frame force
// (solver/open_channel.hpp).
#include "solver/open_channel.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph {

namespace {

// The unit vector along u, or zero.
Vec directionOf(const Vec& u) {
    const Real speed = u.norm();
    return speed > 0.0 ? Vec(u / speed) : Vec(Vec::Zero());
}

// The stream's velocity u plus sqrt(g / d) eta along it.
Vec withLongWave(const Vec& u, Real gravity, Real depth, Real eta) {
    const Real speed = u.norm();
    if (speed == 0.0) return u;
    return u + std::sqrt(gravity / depth) * eta * u / speed;
}

} // namespace

Real OpenChannel::outflowLevel(const ParticleSet& ps) const {
    return zoneWater(ps, outflowX, dampingEnd, dx, depth, Vec::Zero()).level;
}

Real OpenChannel::inflowLevel(const ParticleSet& ps) const {
    return inflowZone > 0.0 ? zoneWater(ps, inflowX - inflowZone, inflowX, dx, depth, Vec::Zero()).level
                            : 0.0;
}

Vec OpenChannel::holdDirection() const {
    return directionOf(stream.velocity(hold.start));
}

Vec OpenChannel::streamVelocity(Real t) const {
    const Vec u = stream.velocity(t);
    if (hold.speed <= 0.0) return u;
    const Real correction = correction_ + correctionRate_ * (t - correctionTime_);
    return u + correction * holdDirection();
}

Vec OpenChannel::frameForce(Real t) const {
    if (hold.speed <= 0.0) return stream.acceleration(t);
    return stream.acceleration(t) + correctionRate_ * holdDirection();
}

Vec OpenChannel::outflowVelocity(Real t) const {
    return withLongWave(streamVelocity(t), gravity, depth, outflowLevel_);
}

Vec OpenChannel::inflowVelocity(Real t) const {
    return withLongWave(streamVelocity(t), gravity, depth, -inflowLevel_);
}

void OpenChannel::finishStep(Real t) {
    correction_ += correctionRate_ * (t - correctionTime_);
    correctionTime_ = t;
    correctionRate_ = 0.0;
}

void OpenChannel::resumeStream(Real correction, Real t) {
    correction_ = correction;
    correctionTime_ = t;
    correctionRate_ = 0.0;
}

bool OpenChannel::exchange(ParticleSet& ps, Real t, std::vector<int>& keep) {
    const int n = ps.size();
    // One pass over the particles measures the zones (each particle as it was at the step's start) and
    // sorts the particles; a fluid particle that joins the outflow buffer takes the outflow's velocity,
    // known once the pass has measured its zone.
    ZoneSum outflow(outflowX, dampingEnd, Vec::Zero());
    ZoneSum inflow(inflowX - inflowZone, inflowX, Vec::Zero());
    const bool holding = hold.speed > 0.0 && t >= hold.start;
    ZoneSum held(hold.from, hold.to, holding ? holdDirection() : Vec(Vec::Zero()));
    const Real middle = 0.5 * (inflowX + outflowX); // inflow buffer upstream of it, outflow downstream
    std::vector<int> entered; // inflow buffer particles that became fluid: each leaves a copy behind
    std::vector<int> leaving; // fluid that joined the outflow buffer
    std::vector<int> dropped; // outflow buffer particles out of the channel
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
                dropped.push_back(a);
            }
            break;
        case ParticleType::Fluid:
            outflow.add(r, ps.v[a]);
            if (inflowZone > 0.0) inflow.add(r, ps.v[a]);
            if (holding) held.add(r, ps.v[a]);
            if (r.x() < outflowX) {
                ps.type[a] = ParticleType::Buffer;
                leaving.push_back(a);
            }
            break;
        default:
            break;
        }
    }
    outflowLevel_ = outflow.water(dx, depth).level;
    inflowLevel_ = inflowZone > 0.0 ? inflow.water(dx, depth).level : 0.0;
    correctionTime_ = t;
    correctionRate_ = holding ? streamHoldRate(hold, held.water(dx, depth)) : 0.0;
    const Vec u = outflowVelocity(t);
    for (const int a : leaving) ps.v[a] = u;
    const int added = static_cast<int>(entered.size());
    if (added > 0) {
        ps.resize(n + added);
        ParticleSet::forEachField(ps, [&](std::string_view, FieldRole role, auto& field) {
            if (!ParticleSet::inUse(role, field)) return;
            for (int k = 0; k < added; ++k) field[n + k] = field[entered[k]];
        });
        for (int k = 0; k < added; ++k) {
            ps.r[n + k].x() += bufferWidth;
            ps.type[n + k] = ParticleType::Buffer;
            ps.id[n + k] = ++lastId;
        }
    }
    keep.clear();
    if (dropped.empty()) return false;
    keep.reserve(n + added - dropped.size());
    auto next = dropped.begin();
    for (int a = 0; a < n + added; ++a) {
        if (next != dropped.end() && *next == a) {
            ++next;
            continue;
        }
        keep.push_back(a);
    }
    return true;
}

void OpenChannel::exchange(ParticleSet& ps, Real t) {
    std::vector<int> keep;
    if (exchange(ps, t, keep)) ps.reorder(keep, false);
}

void OpenChannel::applyBoundaryVelocity(ParticleSet& ps, Real t) const {
    const Vec in = inflowVelocity(t);
    const Vec out = outflowVelocity(t);
    const Vec belt = streamVelocity(t);
    const Real middle = 0.5 * (inflowX + outflowX);
    const int n = ps.size();
#pragma omp parallel for schedule(static)
    for (int a = 0; a < n; ++a) {
        if (ps.type[a] == ParticleType::Buffer) ps.v[a] = ps.r[a].x() > middle ? in : out;
        if (ps.type[a] == ParticleType::Body) ps.v[a] = belt;
    }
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
