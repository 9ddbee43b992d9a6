// The .pvd collection that makes the VTU frames one ParaView time series.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sph::io {

class PvdIndex {
  public:
    explicit PvdIndex(std::filesystem::path path) : path_(std::move(path)) {}
    // Adds a frame (file relative to the .pvd's folder) and rewrites the index atomically, so an
    // interrupted run leaves a valid series of the frames written so far.
    void addFrame(double time, const std::string& relativeFile);
    struct Entry {
        double time;
        std::string file;
    };
    const std::vector<Entry>& entries() const { return entries_; }
    // Replaces the entries and rewrites the index (a resumed run).
    void restore(std::vector<Entry> entries);
    const std::filesystem::path& path() const { return path_; }

  private:
    void write() const;
    std::filesystem::path path_;
    std::vector<Entry> entries_;
};

} // namespace sph::io
