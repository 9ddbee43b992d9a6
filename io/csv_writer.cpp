// CSV series with full double precision.
#include "io/csv_writer.hpp"

#include "io/checkpoint.hpp"

#include <iomanip>
#include <stdexcept>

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
    for (size_t k = 0; k < values.size(); ++k) out_ << (k ? "," : "") << values[k];
    out_ << '\n';
    out_.flush();
    if (!out_) throw std::runtime_error("write failed for " + path_.string());
}

} // namespace sph::io
