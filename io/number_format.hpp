// Numbers written for people and read back by programs.
#pragma once

#include <string>

namespace sph::io {

// The shortest decimal form that reads back to the same double (0.2, not 0.20000000000000001).
std::string shortestDecimal(double value);

} // namespace sph::io
