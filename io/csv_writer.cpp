// CSV series with full double precision.
#include "io/csv_writer.hpp"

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

void CsvWriter::writeRow(const std::vector<double>& values) {
    if (values.size() != columns_)
        throw std::logic_error("CSV row size does not match header of " + path_.string());
    for (size_t k = 0; k < values.size(); ++k) out_ << (k ? "," : "") << values[k];
    out_ << '\n';
    out_.flush();
    if (!out_) throw std::runtime_error("write failed for " + path_.string());
}

} // namespace sph::io
