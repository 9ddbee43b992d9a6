// Statistics of the wave behind a transom: mean and RMS profiles, crests, wavelength, ventilation.
#pragma once

#include <vector>

namespace sph::cases {

// Time statistics per station of eta(xi, t) over the steady window.
struct WakeProfile {
    std::vector<double> xi;   // distance behind the transom [m]
    std::vector<double> mean; // time mean of eta [m]
    std::vector<double> rms;  // time RMS of eta minus its mean [m]
};

// Samples[k][s] is eta at time k and station s (NaN where no water was found: skipped).
WakeProfile timeStatistics(const std::vector<double>& xi, const std::vector<std::vector<double>>& samples);

// Crests of the mean profile. Crest 1 is the highest point within one lambda0 behind the transom,
// the trough the lowest point within one lambda0 behind crest 1, crest 2 the highest point within
// one lambda0 behind the trough. The slope of a crest is the largest |d eta_mean / d xi| (central
// differences) on its rising face: from the transom (crest 1) or the trough (crest 2) up to the
// crest. lambda = xi2 - xi1; the steepness of the first wave is (a1 - trough) / lambda.
struct CrestMetrics {
    bool found = false;
    double a1 = 0, xi1 = 0;          // first crest elevation and position [m]
    double trough = 0, xiTrough = 0; // trough between the crests [m]
    double a2 = 0, xi2 = 0;          // second crest [m]
    double slope1 = 0, slope2 = 0;   // crest slopes [-]
    double lambda = 0;               // crest spacing [m]
    double steepness = 0;            // (a1 - trough) / lambda [-]
    double maxRms = 0, xiMaxRms = 0; // largest RMS of eta and its station [m]
};

CrestMetrics analyseCrests(const WakeProfile& p, double lambda0);

// The crests of the mean profile of each half of the samples (the first half has the odd sample, if
// any, in the second): their spread measures the statistical uncertainty of the window's means.
struct HalvesCrests {
    CrestMetrics first, second;
};
HalvesCrests crestsOfHalves(const std::vector<double>& xi, const std::vector<std::vector<double>>& samples,
                            double lambda0);

// Linear finite-depth wavelength: lambda = lambda0 tanh(2 pi d / lambda), by fixed-point iteration.
double finiteDepthWavelength(double lambda0, double depth);

} // namespace sph::cases
