// The progress line of a run.
#include "cases/run/progress.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace sph::cases {

Progress::Progress(std::ostream& out, double endTime, double t0, long steps0, bool terminal)
    : out_(out), endTime_(endTime), terminal_(terminal), start_(fractionAt(t0)), steps0_(steps0),
      nextFraction_(start_) {}

double Progress::fractionAt(double t) const {
    return endTime_ > 0 ? std::min(1.0, t / endTime_) : 1.0;
}

void Progress::update(double t, long steps, double wall, bool force) {
    const double fraction = fractionAt(t);
    if (!force) {
        if (terminal_ && wall - lastWall_ < 0.5) return;
        if (!terminal_ && fraction < nextFraction_ && wall - lastWall_ < kLogInterval) return;
    }
    lastWall_ = wall;
    while (nextFraction_ <= fraction) nextFraction_ += 0.1;
    const double rate = wall > 0 ? (steps - steps0_) / wall : 0.0;
    const double eta = fraction > start_ ? wall * (1.0 - fraction) / (fraction - start_) : 0.0;
    std::ostringstream line;
    line << std::fixed << std::setprecision(4) << "t = " << t << " s  " << std::setprecision(1)
         << 100.0 * fraction << "%  step " << steps << "  " << rate << " steps/s  ETA "
         << std::setprecision(0) << eta << " s";
    if (terminal_)
        out_ << "\r" << line.str() << "    " << std::flush;
    else
        out_ << line.str() << "\n" << std::flush;
}

void Progress::done() {
    if (terminal_) out_ << "\n";
}

} // namespace sph::cases
