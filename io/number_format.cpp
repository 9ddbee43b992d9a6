// Shortest round-trip decimal, through std::to_chars.
#include "io/number_format.hpp"

#include <charconv>
#include <stdexcept>

namespace sph::io {

std::string shortestDecimal(double value) {
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, value);
    if (r.ec != std::errc()) throw std::logic_error("shortestDecimal: buffer too small");
    return std::string(buf, r.ptr);
}

} // namespace sph::io
