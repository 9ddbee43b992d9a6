// Atomic file replacement and output-folder checks.
#include "io/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace sph::io {

void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write " + tmp.string());
        out << content;
        out.flush();
        if (!out) throw std::runtime_error("write failed for " + tmp.string());
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
        throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                                 ec.message());
}

void prepareOutputFolder(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw std::runtime_error("cannot create output folder '" + dir.string() + "'" +
                                 (ec ? ": " + ec.message() : ""));
    const std::filesystem::path probe = dir / ".sph_omp_write_test";
    {
        std::ofstream out(probe);
        if (!out) throw std::runtime_error("output folder '" + dir.string() + "' is not writable");
    }
    std::filesystem::remove(probe, ec);
}

} // namespace sph::io
