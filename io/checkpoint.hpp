// A checkpoint file: the binary record of a run's state from which --resume continues it.
#pragma once

#include "solver/types.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

namespace sph::io {

// Collects values in memory, then writes them through a temporary file and a rename, so a checkpoint
// on disk is always whole (an interrupted write leaves the previous one).
class CheckpointWriter {
  public:
    CheckpointWriter();
    template <class T> void put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>, "put takes plain values");
        putBytes(&value, sizeof(T));
    }
    template <class T> void put(const std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>, "put takes vectors of plain values");
        put<std::uint64_t>(values.size());
        putBytes(values.data(), values.size() * sizeof(T));
    }
    void put(const std::vector<Vec>& values); // as x0 y0 x1 y1 ...
    void put(const std::string& text);
    void save(const std::filesystem::path& path) const;

  private:
    void putBytes(const void* data, std::size_t bytes);
    std::string buffer_;
};

// Reads a checkpoint back in the order it was written; a file that is not a checkpoint, or ends
// early, throws std::runtime_error naming the file.
class CheckpointReader {
  public:
    explicit CheckpointReader(const std::filesystem::path& path);
    template <class T> T get() {
        static_assert(std::is_trivially_copyable_v<T>, "get returns plain values");
        T value;
        getBytes(&value, sizeof(T));
        return value;
    }
    template <class T> void get(std::vector<T>& values) {
        static_assert(std::is_trivially_copyable_v<T>, "get fills vectors of plain values");
        values.resize(getCount(sizeof(T)));
        getBytes(values.data(), values.size() * sizeof(T));
    }
    void get(std::vector<Vec>& values);
    std::string getString();
    // Reads a string and throws if it is not `expected` (a section or field name).
    void expect(const std::string& expected);
    // Reads a count of elements of at least elementBytes each, checked against what is left.
    std::size_t getCount(std::size_t elementBytes);
    const std::filesystem::path& path() const { return path_; }

  private:
    void getBytes(void* data, std::size_t bytes);
    [[noreturn]] void broken(const std::string& why) const;
    std::filesystem::path path_;
    std::string data_;
    std::size_t offset_ = 0;
};

// Cuts the file at path back to `bytes` (its size when a checkpoint was written), so that a resumed run
// appends where the checkpoint left it; throws std::runtime_error if the file is missing or shorter.
void truncateForResume(const std::filesystem::path& path, std::uintmax_t bytes);

} // namespace sph::io
