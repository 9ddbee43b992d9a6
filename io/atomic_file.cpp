// Atomic file replacement and output-folder checks.
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <streambuf>
#include <system_error>
#include <vector>

namespace sph::io {

namespace {

// Writes bytes [p, p + left) to fd; false (errno set) on the first failed write.
bool writeAll(int fd, const char* p, size_t left) {
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        left -= static_cast<size_t>(n);
    }
    return true;
}

// An output stream buffer over a file descriptor, with seeking: it keeps the first failed write's errno
// (error()), after which it takes no more.
class FileBuffer : public std::streambuf {
  public:
    explicit FileBuffer(int fd) : fd_(fd), buffer_(1 << 16) {
        setp(buffer_.data(), buffer_.data() + buffer_.size());
    }
    int error() const { return error_; }
    // Writes what is buffered; false on a failed write.
    bool flushBuffer() {
        if (error_ != 0) return false;
        const char* const begin = pbase();
        const size_t bytes = static_cast<size_t>(pptr() - pbase());
        setp(buffer_.data(), buffer_.data() + buffer_.size());
        if (!writeAll(fd_, begin, bytes)) {
            error_ = errno != 0 ? errno : EIO;
            return false;
        }
        return true;
    }

  protected:
    int_type overflow(int_type c) override {
        if (!flushBuffer()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return flushBuffer() ? 0 : -1; }
    pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
        if (!flushBuffer()) return pos_type(off_type(-1));
        const int whence = dir == std::ios_base::beg   ? SEEK_SET
                           : dir == std::ios_base::cur ? SEEK_CUR
                                                       : SEEK_END;
        const off_t at = ::lseek(fd_, static_cast<off_t>(off), whence);
        if (at < 0) {
            error_ = errno;
            return pos_type(off_type(-1));
        }
        return pos_type(static_cast<off_type>(at));
    }
    pos_type seekpos(pos_type pos, std::ios_base::openmode which) override {
        return seekoff(off_type(pos), std::ios_base::beg, which);
    }

  private:
    int fd_;
    std::vector<char> buffer_;
    int error_ = 0;
};

// Opens path.tmp for writing; throws naming path when it cannot.
int openTemporary(const std::filesystem::path& path, const std::filesystem::path& tmp) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
    return fd;
}

// Closes fd, then renames tmp over path when `written` and the close succeeded; otherwise removes tmp
// and throws with `err` (or the close's errno).
void finish(const std::filesystem::path& path, const std::filesystem::path& tmp, int fd, bool written,
            int err) {
    const bool closed = ::close(fd) == 0;
    if (!written || !closed) {
        if (written) err = errno;
        std::error_code ec;
        std::filesystem::remove(tmp, ec); // no partial file left behind
        throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(err));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec)
        throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                                 ec.message());
}

std::filesystem::path temporaryOf(const std::filesystem::path& path) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    return tmp;
}

} // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
    const std::filesystem::path tmp = temporaryOf(path);
    const int fd = openTemporary(path, tmp);
    const bool written = writeAll(fd, content.data(), content.size());
    finish(path, tmp, fd, written, errno);
}

void writeFileAtomically(const std::filesystem::path& path, const std::function<bool(std::ostream&)>& write) {
    const std::filesystem::path tmp = temporaryOf(path);
    const int fd = openTemporary(path, tmp);
    FileBuffer buffer(fd);
    bool written = false;
    try {
        std::ostream out(&buffer);
        written = write(out) && out.flush().good() && buffer.flushBuffer();
    } catch (...) {
        ::close(fd);
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw;
    }
    finish(path, tmp, fd, written, buffer.error() != 0 ? buffer.error() : EIO);
}

void prepareOutputFolder(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw std::runtime_error("cannot create output folder '" + dir.string() + "'" +
                                 (ec ? ": " + ec.message() : ""));
    const std::filesystem::path probe = dir / ".sph_omp_write_test";
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("output folder '" + dir.string() + "' is not writable");
    ::close(fd);
    std::filesystem::remove(probe, ec);
}

} // namespace sph::io
