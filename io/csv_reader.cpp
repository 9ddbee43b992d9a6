// Reading numeric CSV files.
#include "io/csv_reader.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sph::io {

namespace {

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    return cells;
}

} // namespace

CsvTable readCsvTable(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    CsvTable table;
    std::string line;
    std::getline(in, line);
    table.columns = split(line);
    for (int number = 2; std::getline(in, line); ++number) {
        const std::vector<std::string> cells = split(line);
        if (cells.size() != table.columns.size())
            throw std::runtime_error(path.string() + " line " + std::to_string(number) + ": " +
                                     std::to_string(cells.size()) + " cells, the header has " +
                                     std::to_string(table.columns.size()));
        std::vector<double> row;
        for (const std::string& cell : cells) {
            char* end = nullptr;
            const double value = std::strtod(cell.c_str(), &end);
            if (cell.empty() || *end != '\0')
                throw std::runtime_error(path.string() + " line " + std::to_string(number) + ": '" + cell +
                                         "' is not a number");
            row.push_back(value);
        }
        table.rows.push_back(std::move(row));
    }
    return table;
}

std::vector<std::vector<double>> readCsv(const std::filesystem::path& path) {
    return readCsvTable(path).rows;
}

} // namespace sph::io
