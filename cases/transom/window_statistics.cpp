// The wake's statistics over an averaging window.
#include "cases/transom/window_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sph::cases {

WindowStatistics windowStatistics(const std::vector<double>& xi, const WindowSamples& samples, double lambda0,
                                  double dryHeight) {
    const auto mean = [](const std::vector<double>& v) {
        return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
    };
    WindowStatistics w;
    w.windowSamples = samples.size();
    w.profile = timeStatistics(xi, samples.eta);
    w.crests = analyseCrests(w.profile, lambda0);
    w.halves = crestsOfHalves(xi, samples.eta, lambda0);
    w.lambdaOverLambda0 = w.crests.lambda / lambda0;
    const std::vector<double>& wetted = samples.wettedHeight;
    const auto dry = std::count_if(wetted.begin(), wetted.end(), [&](double h) { return h < dryHeight; });
    w.dryFraction = wetted.empty() ? 0.0 : static_cast<double>(dry) / wetted.size();
    w.meanWettedHeight = mean(wetted);
    w.bottomMeanGap = mean(samples.bottomGap);
    w.bottomWettedFraction = mean(samples.bottomWetted);
    const auto meanOfMeasured = [](const std::vector<double>& v) {
        double sum = 0.0;
        int n = 0;
        for (double x : v)
            if (!std::isnan(x)) sum += x, ++n;
        return n > 0 ? sum / n : std::nan("");
    };
    w.upstream.level = meanOfMeasured(samples.upstreamLevel);
    w.upstream.speed = meanOfMeasured(samples.upstreamSpeed);
    w.meanDrag = meanOfMeasured(samples.drag);
    w.bottomPressureMean = meanOfMeasured(samples.bottomPressure);
    double squares = 0.0;
    int measured = 0;
    for (double p : samples.bottomPressure)
        if (!std::isnan(p)) squares += (p - w.bottomPressureMean) * (p - w.bottomPressureMean), ++measured;
    w.bottomPressureStd = measured > 0 ? std::sqrt(squares / measured) : std::nan("");
    return w;
}

} // namespace sph::cases
