// Basic numeric types of the solver: double precision scalars and Eigen 2-vectors.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace sph {

using Real = double;
using Vec = Eigen::Vector2d;

// What a particle is; stored as a field and written to the output as `Type`.
// Buffer: an open boundary's particle (solver/open_channel.hpp): fluid to its neighbours' sums, itself
// moved at a prescribed velocity with a fixed density.
enum class ParticleType : std::int32_t { Fluid = 0, Wall = 1, Body = 2, Buffer = 3 };

} // namespace sph
