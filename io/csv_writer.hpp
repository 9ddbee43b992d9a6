// A CSV series: a header, then one flushed row per call, so an interrupted run keeps its rows.
#pragma once

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

namespace sph::io {

class CsvWriter {
  public:
    CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);
    // Reopens a series written before for appending, cut back to `bytes` (its size at a checkpoint).
    CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
              std::uintmax_t bytes);
    void writeRow(const std::vector<double>& values);
    // Bytes written so far (header included).
    std::uintmax_t bytes() { return static_cast<std::uintmax_t>(out_.tellp()); }
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
    std::ofstream out_;
    size_t columns_;
};

} // namespace sph::io
