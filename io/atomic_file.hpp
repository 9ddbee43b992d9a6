// Writing a file through a temporary and a rename, so a reader never sees it half written.
#pragma once

#include <filesystem>
#include <string>

namespace sph::io {

// Writes content to path.tmp, then renames it over path. Throws std::runtime_error on failure.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

// Creates dir (and parents) and checks that a file can be written in it; throws
// std::runtime_error naming the folder when it cannot.
void prepareOutputFolder(const std::filesystem::path& dir);

} // namespace sph::io
