// An exclusive lock on a run's output folder for the run's lifetime, so two runs never share one.
#pragma once

#include <filesystem>

namespace sph::io {

// Holds flock(LOCK_EX) on DIR/.sph_omp.lock (which records the holder's process id) until destroyed;
// the kernel releases it when the process dies, so a killed run leaves no stale lock. Throws
// std::runtime_error naming the folder and the holder's process id when another process holds it.
class OutputLock {
  public:
    explicit OutputLock(const std::filesystem::path& dir);
    ~OutputLock();
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

  private:
    int fd_ = -1;
};

} // namespace sph::io
