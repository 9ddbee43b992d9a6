// Resize, append and reorder of the particle set, all driven by its one field list.
#include "solver/particles.hpp"

namespace sph {

void ParticleSet::resize(int n) {
    forEachField(*this, [n](std::string_view, FieldRole role, auto& field) {
        if (inUse(role, field)) field.resize(n);
    });
}

void ParticleSet::add(const Vec& position, const Vec& velocity, Real density, Real mass, ParticleType t) {
    const int n = size();
    resize(n + 1);
    r[n] = position;
    v[n] = velocity;
    rho[n] = density;
    m[n] = mass;
    type[n] = t;
    id[n] = n;
}

bool ParticleSet::anyWallSlides() const {
    for (int i = 0; i < static_cast<int>(slip.size()); ++i)
        if (isWallOrBody(i) && (slip[i].x != 0.0f || slip[i].y != 0.0f)) return true;
    return false;
}

void ParticleSet::reorder(const std::vector<int>& perm, bool carryStepStart) {
    const int n = static_cast<int>(perm.size());
    forEachField(*this, [&](std::string_view, FieldRole role, auto& field) {
        if (!inUse(role, field)) return;
        if (role == FieldRole::Scratch || (role == FieldRole::StepStart && !carryStepStart)) {
            field.resize(n); // not carried, but every field keeps every particle
            return;
        }
        std::decay_t<decltype(field)> sorted(n);
#pragma omp parallel for schedule(static)
        for (int k = 0; k < n; ++k) sorted[k] = field[perm[k]];
        field.swap(sorted);
    });
}

} // namespace sph
