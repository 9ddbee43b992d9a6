// The output folder's lock file, through flock.
#include "io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sph::io {

namespace {

std::string readHolder(int fd) {
    char buf[32] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    return pid.empty() ? "unknown" : pid;
}

} // namespace

OutputLock::OutputLock(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / ".sph_omp.lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw std::runtime_error("cannot lock output folder '" + dir.string() + "': " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        const std::string holder = readHolder(fd_);
        ::close(fd_);
        fd_ = -1;
        if (err == EWOULDBLOCK)
            throw std::runtime_error("output folder '" + dir.string() +
                                     "' is in use by another run (process " + holder +
                                     "); wait for it to end or choose another --output");
        throw std::runtime_error("cannot lock output folder '" + dir.string() + "': " + std::strerror(err));
    }
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd_, 0) != 0 ||
        ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        const int err = errno;
        ::close(fd_); // the constructor throws: no destructor will release it
        fd_ = -1;
        throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(err));
    }
}

OutputLock::~OutputLock() {
    if (fd_ >= 0) ::close(fd_); // releases the lock; the file stays, unlocked
}

} // namespace sph::io
