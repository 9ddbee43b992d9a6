// Martin & Moyce's (1952) dam break (VALIDATION.md section 2): the surge front against Table 2.
#pragma once

#include <vector>

namespace sph::cases {

struct DamBreakParams {
    double width = 0.05715;       // column width a [m] (Martin & Moyce Table 2); height 2a
    double tankLength = 6.0;      // tank length / a [-]: the front passes Z = 4.5 before the far wall
    double wallHeight = 2.5;      // side wall height / a [-]
    double resolution = 40.0;     // particles across a [-]
    double c0Factor = 10.0;       // c0 / sqrt(g 2a) [-]
    double endT = 3.4;            // run length in T = t sqrt(2 g / a) [-]
    double outputIntervalT = 0.1; // frame interval in T [-]
};

// Front position Z = x / a at dimensionless time T = t sqrt(2 g / a).
struct FrontSample {
    double T;
    double Z;
};

// The comparison with Martin & Moyce Table 2 (second-hand digitisation, VALIDATION.md section 2).
struct FrontComparison {
    double rmsError = 0.0;         // RMS over the table of Z_sph(T) - Z_exp(T) [-]
    double rmsRelativeError = 0.0; // RMS over the table of (Z_sph - Z_exp) / Z_exp [-]
    double frontSpeed = 0.0;       // least-squares dZ/dT over T in [1.43, 3.33] [-]
    double experimentSpeed = 0.0;  // the same fit to the table [-]
    int points = 0;                // table points inside the simulated time
};

// Martin & Moyce Table 2 (a = 0.05715 m): T and Z.
const std::vector<FrontSample>& martinMoyceTable();

// Z of a series (ascending T) interpolated linearly at T; false outside the series.
bool frontAt(const std::vector<FrontSample>& series, double T, double& Z);

// Z_sph interpolated linearly in T at each table time covered by the series.
FrontComparison compareWithMartinMoyce(const std::vector<FrontSample>& series);

// RMS over the table's times of Z_a(T) - Z_b(T), two runs compared (NaN if no table time is in both).
double rmsFrontDifference(const std::vector<FrontSample>& a, const std::vector<FrontSample>& b);

} // namespace sph::cases
