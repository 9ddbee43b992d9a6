// What a case is: its particles, settings, motion, run length, output fields and probes.
#pragma once

#include "io/checkpoint.hpp"
#include "io/vtu_writer.hpp"
#include "solver/boundary_motion.hpp"
#include "solver/health.hpp"
#include "solver/open_channel.hpp"
#include "solver/particles.hpp"
#include "solver/settings.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace sph {
class Simulation;
}

namespace sph::cases {

// A set of physics choices applied together, before the single options that refine them.
enum class Scheme {
    Case,  // the case's own choices (the transom's: cases/transom/README.md)
    Paper, // the paper's model: the predictor-corrector, dynamic boundary particles with density >= rho0,
           // the artificial viscosity against walls as between fluid particles (no-slip), no wall
           // repulsion, no particle shifting, no density diffusion, no tensile instability control
};
std::string toString(Scheme s);
// Every scheme by its toString name, for the command line.
std::map<std::string, Scheme> schemesByName();

// Where the transom runs: towed through a closed tank of still water, or at rest in an open channel whose
// inflow fixes the water's level and speed upstream (solver/open_channel.hpp; cases/transom/README.md).
enum class Tank { Towed, Channel };
std::string toString(Tank t);
// Every tank by its toString name, for the command line.
std::map<std::string, Tank> tanksByName();

// The transom's bow: its bottom rises at 1:3 over 3 T to the still waterline and meets a vertical stem
// there (the default; the body 10 T long), or goes on rising over 7.5 T to 1.5 T above the water (the
// body 15 T long; cases/transom/README.md, "The bow's cavities").
enum class Bow { Stem, Ramp };
std::string toString(Bow b);
// Every bow by its toString name, for the command line.
std::map<std::string, Bow> bowsByName();
// --floor's and --hull's names: slides (true), grips (false).
std::map<std::string, bool> slidingByName();

// The run options the user may override; an empty value keeps the case's default.
struct RunOverrides {
    std::optional<Scheme> scheme;            // applied first, then the options below
    std::optional<double> resolution;        // particles across the case's reference length [-]
    std::optional<double> endTime;           // [s]
    std::optional<double> outputInterval;    // [s]
    std::optional<double> alpha;             // [-]
    std::optional<double> boundaryViscosity; // factor on alpha against walls and bodies [-]
    std::optional<double> c0;                // [m/s]
    std::optional<double> c0Factor;          // c0 / reference speed [-]
    std::optional<double> cfl;               // [-]
    std::optional<Integrator> integrator;
    std::optional<double> eps;         // [-]
    std::optional<int> filterInterval; // [steps]
    std::optional<ViscosityModel> viscosity;
    std::optional<BoundaryModel> boundary;
    std::optional<bool> xsphWalls;       // walls take part in the XSPH mean
    std::optional<bool> boundaryFloor;   // dynamic boundary: keep wall/body density >= rho0
    std::optional<double> suctionTop;    // walls hold suction only at or below this height [m]
    std::optional<double> densityBand;   // health monitor: allowed |rho/rho0 - 1| [-]
    std::optional<double> wallRepulsion; // Monaghan's wall repulsion strength D [m^2/s^2], 0 = off
    std::optional<double> shifting;      // particle shifting coefficient A [-], 0 = off
    // what shifting does within the kernel support of the free surface
    std::optional<ShiftNearSurface> shiftingSurface;
    // the symmetric pass's pair terms in float or double
    std::optional<PairPrecision> pairPrecision;
    std::optional<double> shiftingMaxPressure; // only fluid below this pressure is shifted [Pa]
    std::optional<double> densityDiffusion;    // density diffusion coefficient delta [-], 0 = off
    std::optional<bool> tensionControl;        // the difference form of the pressure gradient in tension
    std::optional<double> cavitationPressure;  // the lowest pressure the fluid holds [Pa]
    bool paperResolution = false;              // --resolution paper (cases that have one)
    std::optional<double> froude;              // transom: Fn_T [-]
    std::optional<double> draft;               // transom: T [m]
    std::optional<double> ramp;                // transom: speed ramp [T / U]
    std::optional<double> window;              // transom: travel during the averaging window [lambda0]
    std::optional<double> develop;             // transom: travel after the ramp before the window [lambda0]
    std::optional<double> depth;               // transom: water depth [lambda0]
    std::optional<double> startGap;            // transom, towed: transom to back wall at t = 0 [lambda0]
    std::optional<double> aheadGap;            // transom, towed: bow to far wall at the end [lambda0]
    std::optional<Tank> tank;                  // transom: towed tank or open channel
    std::optional<Bow> bow;                    // transom: the bow's shape
    std::optional<bool> holdStream;            // transom, channel: the water ahead held at U
    std::optional<bool> floorSlides;           // transom, channel: the belt slides (free slip) or grips
    std::optional<bool> hullSlides;            // transom: the body's walls slide (free slip) or grip
};

// Something a case records while it runs (front position, wave cuts, ...), in CSV in the output folder.
class Probe {
  public:
    virtual ~Probe() = default;
    virtual void open(const std::filesystem::path& outputDir) = 0;
    // Called after every step.
    virtual void sample(const Simulation& sim) = 0;
    // Called once at the end with the final state: writes the probe's files and summary lines.
    virtual void finish(const Simulation& sim, std::ostream& summary) = 0;
    // What sample() has gathered and how far its files go, for a checkpoint; resume() takes it back
    // in place of open() and reopens the files where the checkpoint left them.
    virtual void save(io::CheckpointWriter& out) = 0;
    virtual void resume(const std::filesystem::path& outputDir, io::CheckpointReader& in) = 0;
};

struct CaseSetup {
    std::string name;
    ParticleSet particles;
    SolverSettings settings;
    std::optional<PrescribedMotion> motion;
    std::optional<OpenChannel> channel; // an open channel's ends (solver/open_channel.hpp), if any
    double resolution = 0.0;            // particles across the reference length [-]
    Scheme scheme = Scheme::Case;
    double referenceSpeed = 0.0; // the speed c0 is a multiple of [m/s]
    double endTime = 0.0;        // [s]
    double outputInterval = 0.0; // [s]
    std::vector<io::OutputField> outputFields = io::defaultOutputFields();
    std::vector<io::ExtraField> extraFields;
    std::vector<std::unique_ptr<Probe>> probes;
    std::vector<std::string> notes; // case-specific lines for the configuration and summary
    BodyInterior bodyInterior;      // the moving body's interior, for the health monitor (empty: none)
    // Case-specific options that reproduce the run, written to config.toml as key = value.
    std::vector<std::pair<std::string, double>> configKeys;
    std::vector<std::pair<std::string, std::string>> configWords; // the same, for words
};

struct CaseInfo {
    std::string name;
    std::string description;
    std::string resolutionMeaning; // what --resolution counts, e.g. "particles across the column width a"
    std::function<CaseSetup(const RunOverrides&)> make;
    double coarseResolution = 8.0;   // coarsest sensible --resolution (smoke tests, quick looks)
    bool takesFroude = false;        // accepts --froude
    bool takesDraft = false;         // accepts --draft
    bool takesRamp = false;          // accepts --ramp
    bool takesWindow = false;        // accepts --window
    bool hasPaperResolution = false; // accepts --resolution paper
};

// Throws std::invalid_argument if the overrides use an option the case does not take.
void checkCaseOptions(const CaseInfo& info, const RunOverrides& o);

// Applies the overrides common to every case (alpha, c0, CFL, eps, filter, times) to a setup whose
// resolution-dependent parts the case has already built; checks ranges and throws
// std::invalid_argument naming the option.
void applyCommonOverrides(const RunOverrides& o, CaseSetup& setup);

// A number as the user would write it (0.2, 1e+06), not std::to_string's 0.200000.
std::string shortNumber(double x);

// The option's value if given, else `fallback`; throws naming the option (and the range's unit, if any)
// unless it lies in [lo, hi].
double checkedOption(const std::optional<double>& v, const char* option, double lo, double hi,
                     double fallback, const char* unit = nullptr);

// The coarsest and finest --resolution any case takes [particles per length scale].
inline constexpr double kCoarsestResolution = 2.0;
inline constexpr double kFinestResolution = 5000.0;

// Resolution to use: the override if given (checked in [kCoarsestResolution, kFinestResolution]),
// else the default.
double resolvedResolution(const RunOverrides& o, double defaultResolution);

} // namespace sph::cases
