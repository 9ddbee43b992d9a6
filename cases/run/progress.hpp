// The progress line of a run: simulated time, share done, step, rate and the time left.
#pragma once

#include <ostream>

namespace sph::cases {

// On a terminal one line rewritten in place (at most twice a second); otherwise (a log file) a plain
// line at every further 10% of the simulated time and, on long runs, at least every
// kLogInterval seconds of wall time, so that a log shows a run is alive.
class Progress {
  public:
    static constexpr double kLogInterval = 300.0; // [s] of wall time

    // A resumed run starts at t0 after steps0 steps: the rate and the time left count from there.
    Progress(std::ostream& out, double endTime, double t0, long steps0, bool terminal);
    // t the simulated time [s], steps the step count, wall the wall time since the start [s]; force
    // writes the line whatever is due (the last step).
    void update(double t, long steps, double wall, bool force = false);
    void done(); // ends the line on a terminal

  private:
    double fractionAt(double t) const;

    std::ostream& out_;
    double endTime_;
    bool terminal_;
    double start_;
    long steps0_;
    double lastWall_ = -1.0;
    double nextFraction_;
};

} // namespace sph::cases
