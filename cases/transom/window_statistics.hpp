// The wake's statistics over an averaging window of the transom probe's samples: what the probe reports
// at the end of a run, and what sph_transom_window recomputes from a run's eta.csv for another window.
#pragma once

#include "cases/transom/upstream_state.hpp"
#include "cases/transom/wake_metrics.hpp"

#include <vector>

namespace sph::cases {

// The probe's samples over a window, one entry per sample time.
struct WindowSamples {
    std::vector<std::vector<double>> eta; // eta at each station [m] (NaN: no water found)
    std::vector<double> wettedHeight;     // the water standing on the transom face [m]
    std::vector<double> bottomGap;        // mean gap between the flat bottom and the water below it [m]
    std::vector<double> bottomWetted;     // share of the bottom's stations wetted [-]
    std::vector<double> upstreamLevel;    // the water's level ahead of the bow [m] (NaN: not measured)
    std::vector<double> upstreamSpeed;    // the water's speed there, tank frame [m/s] (NaN likewise)
    std::vector<double> drag;             // the body's drag, mean since the previous sample [N/m]
    std::vector<double> bottomPressure;   // under the flat bottom, less hydrostatic [Pa] (NaN: not measured)

    void add(const std::vector<double>& etaAtStations, double wetted, double gap, double wettedShare,
             const UpstreamState& upstream, double dragSinceLast, double pressureUnderBottom) {
        eta.push_back(etaAtStations);
        wettedHeight.push_back(wetted);
        bottomGap.push_back(gap);
        bottomWetted.push_back(wettedShare);
        upstreamLevel.push_back(upstream.level);
        upstreamSpeed.push_back(upstream.speed);
        drag.push_back(dragSinceLast);
        bottomPressure.push_back(pressureUnderBottom);
    }
    int size() const { return static_cast<int>(eta.size()); }
};

struct WindowStatistics {
    int windowSamples = 0;
    WakeProfile profile;
    CrestMetrics crests;
    // The same from each half of the window alone: their spread is a measure of the statistical
    // uncertainty of the window's means (an unsteady wake over a window of a few periods).
    HalvesCrests halves;
    double lambdaOverLambda0 = 0.0;
    double dryFraction = 0.0;      // share of the samples with the face's wetted height below dryHeight [-]
    double meanWettedHeight = 0.0; // [m]
    double bottomMeanGap = 0.0;    // [m]
    double bottomWettedFraction = 0.0; // share of (station, sample) pairs wetted [-]
    UpstreamState upstream;            // means over the samples that measured it [m, m/s]
    double meanDrag = 0.0;             // the body's drag, mean over the window [N/m]
    // The pressure under the flat bottom less hydrostatic (bottom_pressure.hpp): its mean over the samples
    // that measured it and their standard deviation about it [Pa] (NaN: none measured it).
    double bottomPressureMean = 0.0, bottomPressureStd = 0.0;
};

// xi: the stations' distances behind the transom [m]; dryHeight: the face is dry below it [m].
WindowStatistics windowStatistics(const std::vector<double>& xi, const WindowSamples& samples, double lambda0,
                                  double dryHeight);

} // namespace sph::cases
