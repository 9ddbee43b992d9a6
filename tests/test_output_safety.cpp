// Unit tests of what keeps a run's output folder whole: the folder lock, a failed write that names its
// cause and leaves no partial file, numbers that read back exactly, and the option-name suggestion.
#include "cases/run/closest_name.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/number_format.hpp"
#include "io/output_lock.hpp"
#include "io/vtu_writer.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <random>
#include <sstream>

using namespace sph;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Files may grow to at most `bytes` while alive (writes past it fail with EFBIG, as a full disk fails
// with ENOSPC); the process's limit and SIGXFSZ's handler are restored on destruction.
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &saved_);
        oldHandler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = saved_;
        limit.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, oldHandler_);
    }

  private:
    rlimit saved_{};
    void (*oldHandler_)(int) = nullptr;
};

} // namespace

TEST(OutputSafety, ShortestDecimalReadsBackExactly) {
    EXPECT_EQ(io::shortestDecimal(0.2), "0.2");
    EXPECT_EQ(io::shortestDecimal(0.08), "0.08");
    EXPECT_EQ(io::shortestDecimal(30.0), "30");
    EXPECT_EQ(io::shortestDecimal(9.81), "9.81");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    for (int k = 0; k < 10000; ++k) {
        const double v = u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20);
        EXPECT_EQ(std::stod(io::shortestDecimal(v)), v) << io::shortestDecimal(v);
    }
}

TEST(OutputSafety, SecondLockOnAFolderIsRefusedWithTheHoldersPid) {
    const fs::path dir = freshDir("sph_omp_test_lock");
    {
        const io::OutputLock first(dir);
        try {
            const io::OutputLock second(dir);
            FAIL() << "a second lock on one folder was granted";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("in use by another run"), std::string::npos) << what;
            EXPECT_NE(what.find("process " + std::to_string(getpid())), std::string::npos) << what;
            EXPECT_NE(what.find(dir.string()), std::string::npos) << what;
        }
    }
    EXPECT_NO_THROW(io::OutputLock again(dir)); // released with its holder
}

TEST(OutputSafety, FailedAtomicWriteNamesTheCauseAndLeavesTheOldFile) {
    const fs::path dir = freshDir("sph_omp_test_write_fail");
    const fs::path file = dir / "series.pvd";
    io::writeFileAtomically(file, "old and whole");
    {
        const FileSizeLimit limit(64);
        try {
            io::writeFileAtomically(file, std::string(4096, 'x'));
            FAIL() << "a write past the file size limit succeeded";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("cannot write " + file.string() + ": File too large"), std::string::npos)
                << what;
            EXPECT_EQ(what.find(".tmp"), std::string::npos) << what;
        }
    }
    EXPECT_EQ(readFile(file), "old and whole");
    EXPECT_FALSE(fs::exists(dir / "series.pvd.tmp"));
}

// The streamed form (what the VTU frames use): what it writes may seek back over itself, a failed write
// is named by its cause and leaves the old file whole and no temporary.
TEST(OutputSafety, StreamedAtomicWriteSeeksBackAndFailsWhole) {
    const fs::path dir = freshDir("sph_omp_test_stream_write");
    const fs::path file = dir / "frame.vtu";
    io::writeFileAtomically(file, [](std::ostream& out) {
        out << "hello world";
        const auto end = out.tellp();
        out.seekp(0);
        out << "J";
        out.seekp(end);
        out << "!";
        return true;
    });
    EXPECT_EQ(readFile(file), "Jello world!");
    {
        const FileSizeLimit limit(64);
        try {
            io::writeFileAtomically(file, [](std::ostream& out) {
                out << std::string(200000, 'x'); // more than the stream's buffer, so it reaches the file
                return out.good();
            });
            FAIL() << "a streamed write past the file size limit succeeded";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("cannot write " + file.string() + ": File too large"), std::string::npos)
                << what;
        }
    }
    EXPECT_EQ(readFile(file), "Jello world!");
    EXPECT_FALSE(fs::exists(dir / "frame.vtu.tmp"));
    EXPECT_THROW(io::writeFileAtomically(file, [](std::ostream&) { return false; }), std::runtime_error);
    EXPECT_EQ(readFile(file), "Jello world!");
}

TEST(OutputSafety, FailedFrameLeavesNoPartialFrameAndAWholeSeries) {
    const fs::path dir = freshDir("sph_omp_test_frame_fail");
    ParticleSet ps;
    for (int i = 0; i < 2000; ++i) ps.add(Vec(0.01 * i, 0.0), Vec::Zero(), 1000.0, 1.0, ParticleType::Fluid);
    io::FrameSeries series(dir, "run", io::defaultOutputFields());
    series.write(ps, 0.0);
    const std::string pvdBefore = readFile(series.pvdPath());
    {
        const FileSizeLimit limit(4096); // the frame (tens of kB) cannot be written, the .pvd could
        try {
            series.write(ps, 0.5);
            FAIL() << "a frame past the file size limit was written";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("frame_00001.vtu: File too large"), std::string::npos) << what;
        }
    }
    EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00001.vtu"));
    EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00001.vtu.tmp"));
    EXPECT_EQ(readFile(series.pvdPath()), pvdBefore);
}

TEST(OutputSafety, FailedCsvRowIsCutSoTheFileStaysWhole) {
    const fs::path dir = freshDir("sph_omp_test_csv_fail");
    const fs::path file = dir / "eta.csv";
    io::CsvWriter csv(file, {"a", "b"});
    csv.writeRow({1.0, 2.0});
    const std::string before = readFile(file);
    {
        const FileSizeLimit limit(before.size() + 4); // room for part of a row, not all of it
        EXPECT_THROW(csv.writeRow({123456.789, 987654.321}), std::runtime_error);
    }
    EXPECT_EQ(readFile(file), before);
}

TEST(OutputSafety, ClosestNameSuggestsTheIntendedOption) {
    const std::vector<std::string> known{"resolution", "output", "output-interval", "end-time", "cfl"};
    EXPECT_EQ(cases::closestName("resolutoin", known), "resolution");
    EXPECT_EQ(cases::closestName("endtime", known), "end-time");
    EXPECT_EQ(cases::closestName("ouptut", known), "output");
    EXPECT_EQ(cases::closestName("zzzqqq", known), "");
}
