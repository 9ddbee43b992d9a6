// A finished transom run read back from its folder, and its wake statistics over another window: how
// much developed wake the metrics need, measured on one run instead of one run per window.
#pragma once

#include "cases/transom/window_statistics.hpp"

#include <filesystem>
#include <vector>

namespace sph::cases {

struct RecordedTransomRun {
    double T = 0, U = 0, lambda0 = 0;      // draft [m], speed [m/s], 2 pi U^2 / g [m]
    double g = 9.81;                       // the layout's gravity [m/s^2]
    double rho0 = 1000.0;                  // the water's reference density [kg/m^3]
    double rampTime = 0;                   // [s]
    double windowStart = 0, windowEnd = 0; // the run's own window [s]
    std::vector<double> xi;                // the stations behind the transom [m]
    std::vector<double> time;              // the sample times [s]
    WindowSamples samples;                 // every sample of the run

    // The window that opens after `develop` lambda0 of travel beyond the ramp [s].
    double startAfter(double develop) const { return rampTime + develop * lambda0 / U; }
    double developOfRun() const { return (windowStart - rampTime) * U / lambda0; }
    double windowOfRun() const { return (windowEnd - windowStart) * U / lambda0; }
};

// Reads DIR/metrics.csv (the layout's rows) and DIR/eta.csv; throws std::runtime_error naming the file
// and what is missing.
RecordedTransomRun readTransomRun(const std::filesystem::path& dir);

// The statistics over the samples at start <= t <= end [s], the probe's own rules; a window that ends
// with the run takes every sample to its end, as the probe does. The transom face counts as dry when its
// wetted height is below dryHeightOverT T (the probe's TransomProbe::kDryHeight unless given). Throws
// std::invalid_argument when the window reaches past the run's end or holds no sample.
WindowStatistics statisticsOver(const RecordedTransomRun& run, double start, double end);
WindowStatistics statisticsOver(const RecordedTransomRun& run, double start, double end,
                                double dryHeightOverT);

} // namespace sph::cases
