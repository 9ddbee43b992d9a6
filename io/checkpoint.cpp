// Checkpoint files: a magic line, then the values in the order they were put.
#include "io/checkpoint.hpp"

#include "io/atomic_file.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

namespace sph::io {
namespace {

const std::string kMagic = "sph_omp checkpoint 1\n";

} // namespace

CheckpointWriter::CheckpointWriter() : buffer_(kMagic) {}

void CheckpointWriter::putBytes(const void* data, std::size_t bytes) {
    buffer_.append(static_cast<const char*>(data), bytes);
}

void CheckpointWriter::put(const std::vector<Vec>& values) {
    put<std::uint64_t>(values.size());
    for (const Vec& v : values) {
        put(v.x());
        put(v.y());
    }
}

void CheckpointWriter::put(const std::string& text) {
    put<std::uint64_t>(text.size());
    putBytes(text.data(), text.size());
}

void CheckpointWriter::save(const std::filesystem::path& path) const {
    writeFileAtomically(path, buffer_);
}

CheckpointReader::CheckpointReader(const std::filesystem::path& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("no checkpoint '" + path.string() + "' to resume from");
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (data_.compare(0, kMagic.size(), kMagic) != 0) broken("not an sph_omp checkpoint");
    offset_ = kMagic.size();
}

void CheckpointReader::broken(const std::string& why) const {
    throw std::runtime_error("checkpoint '" + path_.string() + "' is broken: " + why);
}

void CheckpointReader::getBytes(void* data, std::size_t bytes) {
    if (bytes > data_.size() - offset_) broken("it ends early");
    std::memcpy(data, data_.data() + offset_, bytes);
    offset_ += bytes;
}

std::size_t CheckpointReader::getCount(std::size_t elementBytes) {
    const auto count = get<std::uint64_t>();
    if (count > (data_.size() - offset_) / elementBytes) broken("it ends early");
    return static_cast<std::size_t>(count);
}

void CheckpointReader::get(std::vector<Vec>& values) {
    values.resize(getCount(2 * sizeof(Real)));
    for (Vec& v : values) {
        const Real x = get<Real>();
        v = Vec(x, get<Real>());
    }
}

std::string CheckpointReader::getString() {
    std::string text(getCount(1), '\0');
    getBytes(text.data(), text.size());
    return text;
}

void CheckpointReader::expect(const std::string& expected) {
    const std::string found = getString();
    if (found != expected) broken("expected '" + expected + "', found '" + found + "'");
}

void truncateForResume(const std::filesystem::path& path, std::uintmax_t bytes) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec || size < bytes)
        throw std::runtime_error("cannot resume: '" + path.string() +
                                 "' is missing or shorter than at the checkpoint");
    std::filesystem::resize_file(path, bytes, ec);
    if (ec)
        throw std::runtime_error("cannot resume: cannot truncate '" + path.string() + "': " + ec.message());
}

} // namespace sph::io
