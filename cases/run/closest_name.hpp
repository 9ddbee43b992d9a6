// The known name closest to a misspelt one, for error messages.
#pragma once

#include <string>
#include <vector>

namespace sph::cases {

// The entry of `known` at the smallest edit distance (Levenshtein) from `name`, or "" when none is
// within about a third of the name's length (then nothing close is known).
std::string closestName(const std::string& name, const std::vector<std::string>& known);

} // namespace sph::cases
