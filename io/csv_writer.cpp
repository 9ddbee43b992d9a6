// CSV series with full double precision.
#include "io/csv_writer.hpp"

#include "io/checkpoint.hpp"

#include <cerrno>
#include <cstring>
#include <iomanip>
#include <stdexcept>
#include <system_error>

namespace sph::io {

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns)
    : path_(path), out_(path), columns_(columns.size()) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    for (size_t k = 0; k < columns.size(); ++k) out_ << (k ? "," : "") << columns[k];
    out_ << '\n' << std::setprecision(10);
    out_.flush();
}

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
                     std::uintmax_t bytes)
    : path_(path), columns_(columns.size()) {
    truncateForResume(path, bytes);
    out_.open(path, std::ios::in | std::ios::out); // neither truncated nor in append mode: tellp is the size
    out_.seekp(0, std::ios::end);
    if (!out_) throw std::runtime_error("cannot append to " + path.string());
    out_ << std::setprecision(10);
}

void CsvWriter::writeRow(const std::vector<double>& values) {
    if (values.size() != columns_)
        throw std::logic_error("CSV row size does not match header of " + path_.string());
    const std::streampos before = out_.tellp();
    errno = 0;
    for (size_t k = 0; k < values.size(); ++k) out_ << (k ? "," : "") << values[k];
    out_ << '\n';
    out_.flush();
    if (!out_) {
        const int err = errno;
        out_.close();
        std::error_code ec; // cut the partial row, so the file stays a whole CSV
        if (before >= 0) std::filesystem::resize_file(path_, static_cast<std::uintmax_t>(before), ec);
        throw std::runtime_error("cannot write " + path_.string() + ": " +
                                 (err != 0 ? std::strerror(err) : "write failed"));
    }
}

} // namespace sph::io
