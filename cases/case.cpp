// Overrides shared by every case, with their range checks.
#include "cases/case.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sph::cases {

std::string shortNumber(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
}

double checkedOption(const std::optional<double>& v, const char* option, double lo, double hi,
                     double fallback, const char* unit) {
    if (!v) return fallback;
    if (!std::isfinite(*v) || *v < lo || *v > hi)
        throw std::invalid_argument(std::string(option) + " must be in [" + shortNumber(lo) + ", " +
                                    shortNumber(hi) + "]" + (unit ? std::string(" ") + unit : "") + ", got " +
                                    shortNumber(*v));
    return *v;
}

void checkCaseOptions(const CaseInfo& info, const RunOverrides& o) {
    if (o.froude && !info.takesFroude)
        throw std::invalid_argument("--froude applies to the case 'transom', not to '" + info.name + "'");
    if (o.draft && !info.takesDraft) throw std::invalid_argument("case '" + info.name + "' takes no --draft");
    if (o.ramp && !info.takesRamp) throw std::invalid_argument("case '" + info.name + "' takes no --ramp");
    if (o.window && !info.takesWindow)
        throw std::invalid_argument("case '" + info.name + "' takes no --window");
    if (o.develop && !info.takesWindow)
        throw std::invalid_argument("case '" + info.name + "' takes no --develop");
    if (o.depth && !info.takesWindow)
        throw std::invalid_argument("case '" + info.name + "' takes no --depth");
    if (o.startGap && !info.takesWindow)
        throw std::invalid_argument("case '" + info.name + "' takes no --start-gap");
    if (o.aheadGap && !info.takesWindow)
        throw std::invalid_argument("case '" + info.name + "' takes no --ahead-gap");
    if (o.tank && !info.takesWindow) throw std::invalid_argument("case '" + info.name + "' takes no --tank");
    if (o.bow && !info.takesWindow) throw std::invalid_argument("case '" + info.name + "' takes no --bow");
    if (o.holdStream && !info.takesWindow)
        throw std::invalid_argument("case '" + info.name + "' takes no --hold-stream");
    if (o.floorSlides && !info.takesWindow)
        throw std::invalid_argument("case '" + info.name + "' takes no --floor");
    if (o.hullSlides && !info.takesWindow)
        throw std::invalid_argument("case '" + info.name + "' takes no --hull");
    if (o.paperResolution && !info.hasPaperResolution)
        throw std::invalid_argument("case '" + info.name + "' has no paper resolution");
}

double resolvedResolution(const RunOverrides& o, double defaultResolution) {
    return checkedOption(o.resolution, "--resolution", kCoarsestResolution, kFinestResolution,
                         defaultResolution, "particles");
}

std::string toString(Scheme s) {
    return s == Scheme::Paper ? "paper" : "case";
}

std::map<std::string, Scheme> schemesByName() {
    return {{toString(Scheme::Case), Scheme::Case}, {toString(Scheme::Paper), Scheme::Paper}};
}

std::string toString(Tank t) {
    return t == Tank::Channel ? "channel" : "towed";
}

std::map<std::string, Tank> tanksByName() {
    return {{toString(Tank::Towed), Tank::Towed}, {toString(Tank::Channel), Tank::Channel}};
}

std::string toString(Bow b) {
    return b == Bow::Ramp ? "ramp" : "stem";
}

std::map<std::string, Bow> bowsByName() {
    return {{toString(Bow::Stem), Bow::Stem}, {toString(Bow::Ramp), Bow::Ramp}};
}

std::map<std::string, bool> slidingByName() {
    return {{"slides", true}, {"grips", false}};
}

void applyCommonOverrides(const RunOverrides& o, CaseSetup& setup) {
    SolverSettings& s = setup.settings;
    if (o.scheme) setup.scheme = *o.scheme;
    if (setup.scheme == Scheme::Paper) {
        s.integrator = Integrator::PredictorCorrector;
        s.boundary = BoundaryModel::Dynamic;
        s.boundaryDensityFloor = true;
        s.wallSuctionTop = std::numeric_limits<double>::infinity();
        s.boundaryViscosity = 1.0;
        s.xsphAgainstWalls = true;
        s.wallRepulsion = 0.0;
        s.shifting = 0.0;
        s.shiftNearSurface = ShiftNearSurface::Dropped;
        s.shiftingMaxPressure = std::numeric_limits<double>::infinity();
        s.densityDiffusion = 0.0;
        s.tensionControl = false;
    }
    // The case's shifting coefficient is delta+-SPH's A = 4 CFL Ma (Sun et al. 2017: CFL Ma (2h)^2 / h^2)
    // at the case's CFL and c0: a shift per step, so it follows them (the shift per unit of time, about
    // U dt h, stays the same when c0 or the CFL number change). An explicit --shifting is taken as given.
    const double caseCfl = s.cfl;
    const double caseC0 = s.eos.c0;
    s.alpha = checkedOption(o.alpha, "--alpha", 0.0, 10.0, s.alpha);
    s.boundaryViscosity =
        checkedOption(o.boundaryViscosity, "--boundary-viscosity", 0.0, 10.0, s.boundaryViscosity);
    s.cfl = checkedOption(o.cfl, "--cfl", 1e-4, 10.0, s.cfl);
    s.eps = checkedOption(o.eps, "--eps", 0.0, 1.0, s.eps);
    if (o.c0 && o.c0Factor) throw std::invalid_argument("--c0 and --c0-factor exclude each other");
    if (o.c0Factor)
        s.eos.c0 = checkedOption(o.c0Factor, "--c0-factor", 0.1, 1000.0, 0.0) * setup.referenceSpeed;
    s.eos.c0 = checkedOption(o.c0, "--c0", 1e-3, 1e6, s.eos.c0);
    if (o.viscosity) s.viscosity = *o.viscosity;
    if (o.boundary) s.boundary = *o.boundary;
    if (o.boundaryFloor) s.boundaryDensityFloor = *o.boundaryFloor;
    s.wallSuctionTop = checkedOption(o.suctionTop, "--suction-top", -1e6, 1e6, s.wallSuctionTop, "m");
    if (o.suctionTop && !s.wallsHoldSuction())
        throw std::invalid_argument(
            "--suction-top applies to walls that hold suction (--boundary extrapolated "
            "--boundary-floor off)");
    if (o.xsphWalls) s.xsphAgainstWalls = *o.xsphWalls;
    s.densityBand = checkedOption(o.densityBand, "--density-band", 1e-4, 10.0, s.densityBand);
    s.wallRepulsion = checkedOption(o.wallRepulsion, "--wall-repulsion", 0.0, 1e6, s.wallRepulsion);
    if (!o.shifting) s.shifting *= (s.cfl / caseCfl) * (caseC0 / s.eos.c0);
    s.shifting = checkedOption(o.shifting, "--shifting", 0.0, 1.0, s.shifting);
    if (o.shiftingSurface) s.shiftNearSurface = *o.shiftingSurface;
    if (o.pairPrecision) s.pairPrecision = *o.pairPrecision;
    if (o.integrator) s.integrator = *o.integrator;
    s.shiftingMaxPressure = checkedOption(o.shiftingMaxPressure, "--shifting-max-pressure", -1e12, 1e12,
                                          s.shiftingMaxPressure, "Pa");
    if (o.tensionControl) s.tensionControl = *o.tensionControl;
    s.eos.minPressure =
        checkedOption(o.cavitationPressure, "--cavitation-pressure", -1e9, 0.0, s.eos.minPressure, "Pa");
    if (s.tensionControl && s.viscosity == ViscosityModel::None)
        throw std::invalid_argument("--tension-control on: the tensile instability control is built for the "
                                    "artificial viscosity, not --viscosity none");
    s.densityDiffusion =
        checkedOption(o.densityDiffusion, "--density-diffusion", 0.0, 1.0, s.densityDiffusion);
    if (o.filterInterval) {
        if (*o.filterInterval < 0) throw std::invalid_argument("--filter-interval must be >= 0 steps");
        s.filterInterval = *o.filterInterval;
    }
    setup.endTime = checkedOption(o.endTime, "--end-time", 0.0, 1e6, setup.endTime);
    setup.outputInterval =
        checkedOption(o.outputInterval, "--output-interval", 1e-9, 1e6, setup.outputInterval);
}

} // namespace sph::cases
