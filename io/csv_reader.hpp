// Reading back the numeric CSV files a run writes (diagnostics.csv, eta.csv, metrics.csv, ...).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sph::io {

struct CsvTable {
    std::vector<std::string> columns;      // the header's names
    std::vector<std::vector<double>> rows; // one per line; "nan" reads as NaN
};

// The whole file; throws std::runtime_error naming the file and the line when it cannot be opened, a
// cell is not a number, or a row's length differs from the header's.
CsvTable readCsvTable(const std::filesystem::path& path);

// The rows alone.
std::vector<std::vector<double>> readCsv(const std::filesystem::path& path);

} // namespace sph::io
