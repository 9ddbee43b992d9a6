// Mean/RMS profiles and crest detection on the mean profile.
#include "cases/transom/wake_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace sph::cases {

WakeProfile timeStatistics(const std::vector<double>& xi, const std::vector<std::vector<double>>& samples) {
    WakeProfile p;
    p.xi = xi;
    p.mean.assign(xi.size(), std::nan(""));
    p.rms.assign(xi.size(), std::nan(""));
    for (size_t s = 0; s < xi.size(); ++s) {
        double sum = 0.0;
        int n = 0;
        for (const auto& row : samples)
            if (!std::isnan(row[s])) sum += row[s], ++n;
        if (n == 0) continue;
        const double mean = sum / n;
        double var = 0.0;
        for (const auto& row : samples)
            if (!std::isnan(row[s])) var += (row[s] - mean) * (row[s] - mean);
        p.mean[s] = mean;
        p.rms[s] = std::sqrt(var / n);
    }
    return p;
}

namespace {

// Index of the extreme (max if sign = 1, min if -1) of the mean over xi in (from, to]; -1 if none.
int extremeIn(const WakeProfile& p, double from, double to, double sign) {
    int best = -1;
    for (size_t s = 0; s < p.xi.size(); ++s) {
        if (p.xi[s] <= from || p.xi[s] > to || std::isnan(p.mean[s])) continue;
        if (best < 0 || sign * p.mean[s] > sign * p.mean[best]) best = static_cast<int>(s);
    }
    return best;
}

double maxSlope(const WakeProfile& p, int from, int to) {
    double slope = 0.0;
    for (int s = std::max(from, 1); s <= to && s + 1 < static_cast<int>(p.xi.size()); ++s) {
        const double d = (p.mean[s + 1] - p.mean[s - 1]) / (p.xi[s + 1] - p.xi[s - 1]);
        if (!std::isnan(d)) slope = std::max(slope, std::abs(d));
    }
    return slope;
}

} // namespace

CrestMetrics analyseCrests(const WakeProfile& p, double lambda0) {
    CrestMetrics m;
    for (size_t s = 0; s < p.xi.size(); ++s)
        if (!std::isnan(p.rms[s]) && p.rms[s] > m.maxRms) m.maxRms = p.rms[s], m.xiMaxRms = p.xi[s];
    const int c1 = extremeIn(p, 0.0, lambda0, 1.0);
    if (c1 < 0) return m;
    const int tr = extremeIn(p, p.xi[c1], p.xi[c1] + lambda0, -1.0);
    if (tr < 0) return m;
    const int c2 = extremeIn(p, p.xi[tr], p.xi[tr] + lambda0, 1.0);
    if (c2 < 0) return m;
    m.found = true;
    m.a1 = p.mean[c1], m.xi1 = p.xi[c1];
    m.trough = p.mean[tr], m.xiTrough = p.xi[tr];
    m.a2 = p.mean[c2], m.xi2 = p.xi[c2];
    m.slope1 = maxSlope(p, 0, c1);
    m.slope2 = maxSlope(p, tr, c2);
    m.lambda = m.xi2 - m.xi1;
    m.steepness = m.lambda > 0 ? (m.a1 - m.trough) / m.lambda : 0.0;
    return m;
}

HalvesCrests crestsOfHalves(const std::vector<double>& xi, const std::vector<std::vector<double>>& samples,
                            double lambda0) {
    const auto middle = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2);
    return {analyseCrests(timeStatistics(xi, {samples.begin(), middle}), lambda0),
            analyseCrests(timeStatistics(xi, {middle, samples.end()}), lambda0)};
}

double finiteDepthWavelength(double lambda0, double depth) {
    double lambda = lambda0;
    for (int k = 0; k < 200; ++k) lambda = lambda0 * std::tanh(2.0 * M_PI * depth / lambda);
    return lambda;
}

} // namespace sph::cases
