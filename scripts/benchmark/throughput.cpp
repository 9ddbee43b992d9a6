// sph_benchmark: throughput of one case at one size and the thread count of OMP_NUM_THREADS.
// Runs warm-up steps, then `repeats` blocks of `steps` steps, and reports the median block: particle-steps
// per second, neighbour pairs per second and nanoseconds per pair per core in the fused rates pass, mean
// neighbours, the split of a step, the cost of each physics term alone, the output share at the case's
// frame interval, and the peak memory per particle. One CSV row per run (scripts/benchmark.sh drives it).
#include "cases/registry.hpp"
#include "io/vtu_writer.hpp"
#include "neighbors/neighbor_count.hpp"
#include "solver/artificial_viscosity.hpp"
#include "solver/continuity.hpp"
#include "solver/momentum.hpp"
#include "solver/rates.hpp"
#include "solver/scheme.hpp"
#include "solver/signal_speed.hpp"
#include "solver/simulation.hpp"
#include "solver/xsph.hpp"

#include <CLI/CLI.hpp>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <vector>

namespace {

using namespace sph;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Resident set size now [bytes], from /proc/self/statm.
double residentBytes() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

double peakResidentBytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return 1024.0 * static_cast<double>(usage.ru_maxrss); // ru_maxrss is in KiB on Linux
}

// The case at about `target` particles (with the wall options of `o`): resolution scaled from a
// coarse trial (count ~ resolution^2), at least the coarsest --resolution takes (the transom at
// 20,000 particles asks for 1.95 and gets 2, 21,067 particles).
cases::CaseSetup setupWithParticles(const cases::CaseInfo& info, double target, cases::RunOverrides o) {
    double resolution = 2.0 * info.coarseResolution;
    for (int pass = 0; pass < 3; ++pass) {
        o.resolution = resolution;
        const double n = info.make(o).particles.size();
        resolution = std::max(cases::kCoarsestResolution, resolution * std::sqrt(target / n));
    }
    o.resolution = resolution;
    return info.make(o);
}

// The CSV's case: the case's name, /gather for the gather pass, then each wall option given
// (transom_fn2.5/dynamic/floor-on/D=0), then /single for the pair terms in single precision.
std::string rowLabel(const std::string& caseName, const cases::RunOverrides& walls, PairLoop pairLoop) {
    std::string label = caseName;
    if (pairLoop == PairLoop::Gather) label += "/gather";
    if (walls.boundary) label += "/" + toString(*walls.boundary);
    if (walls.boundaryFloor) label += *walls.boundaryFloor ? "/floor-on" : "/floor-off";
    if (walls.wallRepulsion) label += "/D=" + cases::shortNumber(*walls.wallRepulsion);
    return label;
}

// Median seconds of `repeats` calls of f.
template <class F> double medianSeconds(int repeats, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        const auto t0 = Clock::now();
        f();
        t.push_back(seconds(t0));
    }
    return median(t);
}

// One physics term alone over the current state, as its own gather pass (the boundary does nothing).
template <class Term> double termSeconds(Simulation& sim, const RateParams& prm, int repeats) {
    std::vector<PairRecord<Real>> records;
    return medianSeconds(repeats, [&] {
        computeRates<CubicSplineKernel, TermList<Term>, TermList<>>(sim.particles(), sim.grid(), sim.kernel(),
                                                                    prm, records);
    });
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"sph_benchmark: throughput of one sph_omp case at one size, at OMP_NUM_THREADS threads"};
    std::string caseName = "dam_break";
    double particles = 100000;
    int warmup = 10;
    int steps = 40;
    int repeats = 3;
    std::string csv;
    std::vector<std::string> names;
    for (const auto& c : cases::registeredCases()) names.push_back(c.name);
    app.add_option("--case", caseName, "Case [default dam_break]")->check(CLI::IsMember(names));
    app.add_option("--particles", particles, "Target particle count [-] (the resolution is derived)")
        ->check(CLI::Range(1000.0, 1e8));
    app.add_option("--warmup", warmup, "Steps before timing [-]")->check(CLI::Range(0, 100000));
    app.add_option("--steps", steps, "Steps per timed block [-]")->check(CLI::Range(1, 100000));
    app.add_option("--repeats", repeats, "Timed blocks; the median is reported [-]")
        ->check(CLI::Range(1, 100));
    app.add_option("--csv", csv, "Append one row to this CSV file (header written if new)");
    const std::map<std::string, BoundaryModel> boundaryNames = boundaryModelsByName();
    cases::RunOverrides walls;
    app.add_option("--boundary", walls.boundary,
                   "Wall/body pressure model [default: the case's]; the CSV's case "
                   "becomes CASE/MODEL (and /floor-on|off, /D=VALUE for the two options below)")
        ->transform(CLI::CheckedTransformer(boundaryNames, CLI::ignore_case));
    const std::map<std::string, bool> onOff = onOffByName();
    app.add_option("--boundary-floor", walls.boundaryFloor, "Wall density floor on/off [default: the case's]")
        ->transform(CLI::CheckedTransformer(onOff, CLI::ignore_case));
    app.add_option("--wall-repulsion", walls.wallRepulsion,
                   "Wall repulsion strength D [m^2/s^2], 0 = off [default: the case's]");
    PairLoop pairLoop = PairLoop::Symmetric;
    const std::map<std::string, PairLoop> pairLoops{{"symmetric", PairLoop::Symmetric},
                                                    {"gather", PairLoop::Gather}};
    app.add_option(
           "--pair-loop", pairLoop,
           "Rates pass: symmetric (each pair once, the solver's) or gather (each particle over all its "
           "neighbours, for an A/B) [default symmetric]; the CSV's case gets /gather")
        ->transform(CLI::CheckedTransformer(pairLoops, CLI::ignore_case));
    PairPrecision precision = PairPrecision::Double;
    app.add_option("--pair-precision", precision,
                   "The symmetric pass's pair terms in double or single precision [default double, as "
                   "the tables before single was the solver's; the solver's default is single]; the CSV's "
                   "case gets /single")
        ->transform(CLI::CheckedTransformer(pairPrecisionByName(), CLI::ignore_case));
    Integrator integrator = Integrator::PredictorCorrector;
    app.add_option(
           "--integrator", integrator,
           "predictor-corrector (the paper's, two rates passes a step) or verlet (one, the solver's "
           "default) [default predictor-corrector, as the tables before verlet was the solver's]; the "
           "CSV's case gets /verlet")
        ->transform(CLI::CheckedTransformer(integratorsByName(), CLI::ignore_case));
    CLI11_PARSE(app, argc, argv);

    try {
        const double rssBefore = residentBytes();
        const cases::CaseInfo* info = cases::findCase(caseName);
        cases::CaseSetup setup = setupWithParticles(*info, particles, walls);
        setup.settings.pairLoop = pairLoop;
        setup.settings.pairPrecision = precision;
        std::string label = rowLabel(caseName, walls, pairLoop);
        if (pairLoop == PairLoop::Symmetric && precision == PairPrecision::Single) label += "/single";
        setup.settings.integrator = integrator;
        if (integrator == Integrator::Verlet) label += "/verlet";
        const int threads = omp_get_max_threads();
        const int n = setup.particles.size();
        const std::vector<io::OutputField> fields = setup.outputFields;
        const std::vector<io::ExtraField> extras = setup.extraFields;
        const double outputInterval = setup.outputInterval;
        Simulation sim(std::move(setup.particles), setup.settings, setup.motion);
        const double setupBytesPerParticle = (peakResidentBytes() - rssBefore) / n;
        for (int i = 0; i < warmup; ++i) sim.step();

        // Timed blocks: wall time and the profile of each.
        std::vector<double> wall, grid, derived, wallP, rates, timeStep, integration, shifting, filter,
            passes;
        for (int r = 0; r < repeats; ++r) {
            const StepProfile p0 = sim.profile();
            const auto t0 = Clock::now();
            for (int i = 0; i < steps; ++i) sim.step();
            wall.push_back(seconds(t0));
            const StepProfile& p1 = sim.profile();
            grid.push_back(p1.grid - p0.grid);
            derived.push_back(p1.derived - p0.derived);
            wallP.push_back(p1.wallPressure - p0.wallPressure);
            rates.push_back(p1.rates - p0.rates);
            timeStep.push_back(p1.timeStep - p0.timeStep);
            integration.push_back(p1.integration - p0.integration);
            shifting.push_back(p1.shifting - p0.shifting);
            filter.push_back(p1.filter - p0.filter);
            passes.push_back(static_cast<double>(p1.rateEvaluations - p0.rateEvaluations));
        }
        // The stepping's own memory: the set-up (case, simulation) and the steps, before the term timings
        // and the frame below add theirs.
        const double stepBytesPerParticle = (peakResidentBytes() - rssBefore) / n;
        const double tBlock = median(wall);
        const double tRates = median(rates);
        const double evaluations = median(passes); // rates passes per block: 2 a step, Verlet's 1

        // Pairs of the rates pass: fluid particles, and boundary particles where they take continuity.
        const ParticleSet& ps = sim.particles();
        const std::vector<int> counts = neighbors::countNeighbors(sim.grid(), ps.r, sim.kernel().radius());
        const bool boundaryPairs = hasContinuity(sim.settings().boundary);
        double pairs = 0.0, passParticles = 0.0, fluid = 0.0;
        for (int a = 0; a < n; ++a) {
            fluid += ps.isFluid(a);
            if (!ps.isFluid(a) && !boundaryPairs) continue;
            pairs += counts[a];
            passParticles += 1.0;
        }

        // Each term alone over the same state.
        RateParams prm;
        prm.h = sim.kernel().h();
        prm.eta2 = 0.01 * prm.h * prm.h;
        prm.alpha = prm.alphaBoundary = sim.settings().alpha;
        prm.eps = sim.settings().eps;
        prm.gravity = sim.settings().gravity;
        const double tContinuity = termSeconds<Continuity>(sim, prm, 5);
        const double tMomentum = termSeconds<Momentum<ArtificialViscosity, true>>(sim, prm, 5);
        const double tXsph = termSeconds<Xsph>(sim, prm, 5);
        const double tSignal = termSeconds<SignalSpeed>(sim, prm, 5);

        // One frame with the case's fields, and the share of the run it costs at the case's interval.
        const auto dir =
            std::filesystem::temp_directory_path() / ("sph_benchmark_" + std::to_string(getpid()));
        io::FrameSeries frames(dir, caseName, fields, extras);
        const double tFrame = medianSeconds(3, [&] { frames.write(ps, sim.time()); });
        std::filesystem::remove_all(dir);
        const double tStep = tBlock / steps;
        const double stepsPerFrame = outputInterval / sim.lastDt();
        const double outputShare = tFrame / (tFrame + stepsPerFrame * tStep);

        const double bytesPerParticle = (peakResidentBytes() - rssBefore) / n;
        const double particleSteps = n * steps / tBlock;
        const double pairsPerSecond = pairs * evaluations / tRates;
        const double nsPerPairCore = 1e9 * tRates * threads / (pairs * evaluations);

        const std::vector<std::pair<std::string, double>> row{
            {"case", 0},
            {"particles", n},
            {"fluid_particles", fluid},
            {"threads", threads},
            {"steps", steps},
            {"step_ms", 1e3 * tStep},
            {"particle_steps_per_s", particleSteps},
            {"pairs_per_s", pairsPerSecond},
            {"ns_per_pair_core", nsPerPairCore},
            {"mean_neighbours", pairs / passParticles},
            {"grid_pct", 100 * median(grid) / tBlock},
            {"derived_pct", 100 * median(derived) / tBlock},
            {"wall_pressure_pct", 100 * median(wallP) / tBlock},
            {"rates_pct", 100 * tRates / tBlock},
            {"time_step_pct", 100 * median(timeStep) / tBlock},
            {"integration_pct", 100 * median(integration) / tBlock},
            {"shifting_pct", 100 * median(shifting) / tBlock},
            {"filter_pct", 100 * median(filter) / tBlock},
            {"rates_pass_ms", 1e3 * tRates / evaluations},
            {"continuity_pass_ms", 1e3 * tContinuity},
            {"momentum_pass_ms", 1e3 * tMomentum},
            {"xsph_pass_ms", 1e3 * tXsph},
            {"signal_speed_pass_ms", 1e3 * tSignal},
            {"frame_ms", 1e3 * tFrame},
            {"output_pct_at_interval", 100 * outputShare},
            {"bytes_per_particle", bytesPerParticle},
            {"setup_bytes_per_particle", setupBytesPerParticle},
            {"step_bytes_per_particle", stepBytesPerParticle},
        };
        std::cout << std::setprecision(4);
        for (const auto& [key, value] : row) {
            if (key == "case")
                std::cout << "case " << label << "\n";
            else
                std::cout << "  " << std::left << std::setw(24) << key << value << "\n";
        }
        if (!csv.empty()) {
            const bool fresh = !std::filesystem::exists(csv) || std::filesystem::file_size(csv) == 0;
            std::ofstream out(csv, std::ios::app);
            if (!out) throw std::runtime_error("cannot open " + csv + " for appending");
            out << std::setprecision(6);
            if (fresh) {
                for (size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << row[k].first;
                out << "\n";
            }
            out << label;
            for (size_t k = 1; k < row.size(); ++k) out << "," << row[k].second;
            out << "\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "sph_benchmark: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
