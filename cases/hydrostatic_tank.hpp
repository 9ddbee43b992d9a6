// Still water in a tank (VALIDATION.md section 1): the hydrostatic pressure check.
#pragma once

#include "solver/particles.hpp"

#include <vector>

namespace sph::cases {

struct HydrostaticTankParams {
    double length = 2.0;         // tank length [m]
    double wallHeight = 1.0;     // side wall height [m]
    double depth = 0.9;          // water depth H [m]
    double resolution = 30.0;    // particles across the depth [-]
    double c0Factor = 10.0;      // c0 / sqrt(g H) [-]
    double endTime = 10.0;       // [s]: past the lattice rearrangement (KE peaks near 5 s)
    double outputInterval = 0.1; // [s]
};

// Pressure error of the interior fluid against rho0 g (H - y), both divided by rho0 g H.
struct HydrostaticError {
    double maxError = 0.0; // max over interior particles [-]
    double rmsError = 0.0; // RMS over interior particles [-]
    int samples = 0;       // interior particles compared
};

// Interior: fluid particles at least `margin` [m] from the floor and the side walls.
HydrostaticError hydrostaticPressureError(const ParticleSet& ps, const HydrostaticTankParams& p, double rho0,
                                          double g, double margin);

} // namespace sph::cases
