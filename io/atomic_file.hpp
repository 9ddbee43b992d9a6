// Writing a file through a temporary and a rename, so a reader never sees it half written.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace sph::io {

// Writes content to path.tmp, then renames it over path. Throws std::runtime_error on failure.
void writeFileAtomically(const std::filesystem::path& path, const std::string& content);

// The same for content that write(out) streams to out, which may seek back over what it wrote (VTK
// does, to fill in offsets): no copy of the file is held in memory. write returns false, or the stream
// fails (every write to the file is checked, a full disk included), and path.tmp is removed, path is
// left as it was and std::runtime_error names the cause.
void writeFileAtomically(const std::filesystem::path& path, const std::function<bool(std::ostream&)>& write);

// Creates dir (and parents) and checks that a file can be written in it; throws
// std::runtime_error naming the folder when it cannot.
void prepareOutputFolder(const std::filesystem::path& dir);

} // namespace sph::io
