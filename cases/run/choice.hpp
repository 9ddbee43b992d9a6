// Command-line options that take one of a few names (an enum or on/off), with an error that lists them.
#pragma once

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <string>

namespace sph::cases {

// A CLI11 transform from a name of `names` (any case) to its value, as the integer CLI11 reads an enum
// or a bool from; anything else fails with "must be one of a, b, c, got 'x'".
template <class E> CLI::Validator choiceOf(const std::map<std::string, E>& names) {
    std::string list;
    for (const auto& entry : names) list += (list.empty() ? "" : ", ") + entry.first;
    return CLI::Validator(
        [names, list](std::string& input) -> std::string {
            std::string lower = input;
            std::transform(lower.begin(), lower.end(), lower.begin(),
                           [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
            const auto it = names.find(lower);
            if (it == names.end()) return "must be one of " + list + ", got '" + input + "'";
            input = std::to_string(static_cast<int>(it->second));
            return {};
        },
        "{" + list + "}");
}

} // namespace sph::cases
