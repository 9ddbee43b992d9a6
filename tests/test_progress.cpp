// Unit tests of the progress line.
#include "cases/run/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

using namespace sph::cases;

namespace {

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

} // namespace

// In a log: the first call, every further 10% of the simulated time, at least every kLogInterval of
// wall time between them, and a forced last line; nothing else.
TEST(Progress, LogGetsALineEveryTenthAndOnLongRunsEveryFewMinutes) {
    std::ostringstream log;
    Progress p(log, 10.0, 0.0, 0, false);
    p.update(0.0, 0, 0.0);    // line: the start
    p.update(0.5, 5, 1.0);    // 5%: nothing
    p.update(1.0, 10, 2.0);   // 10%: line
    p.update(1.5, 15, 250.0); // 15%, 248 s after the last line: nothing
    const double late = 2.0 + Progress::kLogInterval;
    p.update(1.6, 16, late);              // 16%, the interval since the last line: line
    p.update(1.7, 17, late + 10.0);       // nothing
    p.update(1.8, 18, late + 20.0, true); // forced: line
    const auto out = lines(log.str());
    ASSERT_EQ(out.size(), 4u) << log.str();
    EXPECT_EQ(out[0].rfind("t = 0.0000 s  0.0%  step 0", 0), 0u) << out[0];
    EXPECT_EQ(out[1], "t = 1.0000 s  10.0%  step 10  5.0 steps/s  ETA 18 s");
    EXPECT_EQ(out[2].rfind("t = 1.6000 s  16.0%  step 16", 0), 0u) << out[2];
    EXPECT_EQ(out[3].rfind("t = 1.8000 s  18.0%  step 18", 0), 0u) << out[3];
}

// A resumed run counts its rate and time left from where it resumed.
TEST(Progress, ResumedRunCountsFromTheResume) {
    std::ostringstream log;
    Progress p(log, 10.0, 5.0, 1000, false);
    p.update(5.0, 1000, 0.0);
    p.update(6.0, 1100, 10.0);
    const auto out = lines(log.str());
    ASSERT_EQ(out.size(), 2u) << log.str();
    EXPECT_EQ(out[1], "t = 6.0000 s  60.0%  step 1100  10.0 steps/s  ETA 40 s");
}

// On a terminal: one line rewritten in place, at most twice a second, ended by done().
TEST(Progress, TerminalRewritesOneLine) {
    std::ostringstream tty;
    Progress p(tty, 10.0, 0.0, 0, true);
    p.update(0.0, 0, 0.0);
    p.update(0.1, 1, 0.2); // too soon
    p.update(0.2, 2, 0.6);
    p.done();
    const std::string s = tty.str();
    EXPECT_EQ(std::count(s.begin(), s.end(), '\r'), 2);
    EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);
    EXPECT_EQ(s.back(), '\n');
}
