// sph_omp command line: pick a case, override its parameters, run it.
#include "cases/registry.hpp"
#include "cases/run/choice.hpp"
#include "cases/run/closest_name.hpp"
#include "cases/run/run_case.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

namespace {

std::vector<std::string> caseNames() {
    std::vector<std::string> names;
    for (const auto& c : sph::cases::registeredCases()) names.push_back(c.name);
    return names;
}

std::string caseList() {
    std::string out;
    for (const auto& c : sph::cases::registeredCases())
        out += "  " + c.name + ": " + c.description + "; --resolution = " + c.resolutionMeaning + "\n";
    return out;
}

// CLI11 says "INI was not able to parse KEY" of an unknown key in a config file: name the key, the file
// and the closest known option instead.
std::string describeParseError(const CLI::App& app, const CLI::ParseError& e) {
    const std::string prefix = "INI was not able to parse ";
    const std::string what = e.what();
    if (what.rfind(prefix, 0) != 0) return what;
    const std::string key = what.substr(prefix.size());
    std::vector<std::string> known;
    for (const CLI::Option* opt : app.get_options())
        for (const std::string& name : opt->get_lnames()) known.push_back(name);
    const CLI::Option* config = app.get_config_ptr();
    const std::string file =
        config != nullptr && !config->results().empty() ? config->results().back() : "the config file";
    std::string line = "unknown option '" + key + "' in " + file;
    const std::string closest = sph::cases::closestName(key, known);
    if (!closest.empty()) line += " (did you mean '" + closest + "'?)";
    return line;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"sph_omp: weakly compressible SPH (cubic spline, Tait EOS, artificial viscosity, XSPH, "
                 "predictor-corrector, MLS filter, dynamic boundaries) in 2D with OpenMP.\n"
                 "Threads: set OMP_NUM_THREADS. SI units throughout.\nCases:\n" +
                 caseList()};
    std::string caseName;
    std::string output;
    bool listCases = false;
    sph::cases::RunOverrides o;
    app.set_config("--config", "", "Read options from a TOML file (e.g. a run's config.toml)");
    app.allow_config_extras(CLI::config_extras_mode::error);
    app.add_option("--case", caseName, "Case to run")->check(CLI::IsMember(caseNames()));
    app.add_flag("--list-cases", listCases, "List the cases with a one-line description and exit");
    app.add_option("--output", output, "Output folder (default: ./<case>)");
    std::string resolution;
    app.add_option(
        "--resolution", resolution,
        "Particles across the case's reference length (see the case list) [-], or 'paper' for the "
        "transom (its dx: that of its 480,000 particles in its towed tank, about 10 across the draft); "
        "default: the case's");
    app.add_option("--froude", o.froude,
                   "Transom: draft Froude number Fn_T = U / sqrt(g T) [-]; default 2.5");
    app.add_option("--draft", o.draft, "Transom: draft T [m]; default 1");
    app.add_option("--ramp", o.ramp,
                   "Transom: time over which the body's speed ramps from 0 to U, (1 - cos) / 2 [T/U]; "
                   "default 5");
    app.add_option("--window", o.window,
                   "Transom: the body's travel during the averaging window of the wake's statistics "
                   "[lambda0] (the towed tank grows with it); default 3 below Fn_T = 2.25 (an intermittently "
                   "wet transom), else 4 (the breaking crest's slow cycle)");
    app.add_option("--develop", o.develop,
                   "Transom: the body's travel after the ramp before the averaging window opens [lambda0] "
                   "(towed: the developed wake behind the transom is about half of it, and the tank grows "
                   "with it); default 6 towed, 4 in the channel");
    app.add_option(
        "--depth", o.depth,
        "Transom: the water's depth [lambda0]; a deeper one holds less water ahead of the bow "
        "(the afflux; towed, the surge) at proportionally more particles; in a channel deeper "
        "than 0.4 the case's c0 rises as sqrt(depth / 0.4) from 10 U (12.5 U at 0.625), and alpha and the "
        "shift fall as 1 / c0, so that the deep water's compression g d / c0^2 stays 2.5% and "
        "Re_eff stays; at 1/3 the towed tank is transcritical (U / sqrt(g d) = 0.69) and its "
        "surge grows through the run (cases/transom/README.md, \"The tank\"); default 0.625 in "
        "the channel, 1/3 towed");
    app.add_option(
        "--start-gap", o.startGap,
        "Transom, towed tank: the transom face's distance from the back wall at the start "
        "[lambda0]; at low Fn_T lambda0 is short and the default puts the face within a few T of "
        "the wall (cases/transom/README.md, \"The wet transom needs the resolution\"); default 1/4");
    app.add_option("--ahead-gap", o.aheadGap,
                   "Transom, towed tank: the room ahead of the bow at the run's end [lambda0]; the surge the "
                   "body's drag sends ahead comes back from the far wall, and the run's note says when it "
                   "reaches the water the probe measures ahead of the bow (cases/transom/README.md, \"The "
                   "developed wake\"); 0 sizes the tank so that the echo comes back there just at the run's "
                   "end; default 1/2");
    app.add_option("--tank", o.tank,
                   "Transom: channel (the body at rest in an open channel: the water enters at the still "
                   "level through an inflow that lets long waves out, its speed held so that it passes the "
                   "body at U (--hold-stream), and leaves through a damping zone and an outflow; the body's "
                   "drag holds the water ahead of it a little above the still level, its afflux) or towed "
                   "(the body towed through a closed tank of still water; the surge its drag pushes ahead "
                   "runs to the far wall and back, and the tank grows with the travel); default channel")
        ->transform(sph::cases::choiceOf(sph::cases::tanksByName()));
    app.add_option("--bow", o.bow,
                   "Transom: the bow's shape: stem (the bottom rises at 1:3 over 3 T to the still waterline, "
                   "then a vertical stem; the water turning the stem's corner sheds cavities that run under "
                   "the bottom at Fn_T 2.5) or ramp (the same slope over 7.5 T to 1.5 T above the water, the "
                   "body 15 T long; no cavities, less surge: cases/transom/README.md); default ramp")
        ->transform(sph::cases::choiceOf(sph::cases::bowsByName()));
    app.add_option("--hold-stream", o.holdStream,
                   "Transom, channel: on: after the ramp the stream's speed is set, with a time constant of "
                   "10 T/U, so that the water 10-30 T ahead of the bow passes the body at U (the body's drag "
                   "raises and slows the water ahead of it, the afflux); off: the stream keeps the speed U, "
                   "and the water meets the body slower; default on")
        ->transform(sph::cases::choiceOf(sph::onOffByName()));
    app.add_option("--floor", o.floorSlides,
                   "Transom, channel: slides (the belt under the water is a free-slip floor: its particles "
                   "exert no friction along it, solver/wall_slip.hpp) or grips (the particle floor's "
                   "friction, the default until 2026-12-25: it held the water ahead of the bow higher, "
                   "cases/transom/README.md); default slides (--scheme paper: grips)")
        ->transform(sph::cases::choiceOf(sph::cases::slidingByName()));
    app.add_option("--hull", o.hullSlides,
                   "Transom: slides (the body's particles exert no friction along the side of the hull "
                   "nearest each, solver/wall_slip.hpp; at the transom's edge the bottom's) or grips (the "
                   "particle wall's friction); default grips (at T/dx 3 the two give nearly the same "
                   "flow: cases/transom/README.md, \"The sliding walls keep the pressure along them\")")
        ->transform(sph::cases::choiceOf(sph::cases::slidingByName()));
    app.add_option("--end-time", o.endTime, "Simulated time to run [s]; default: the case's");
    app.add_option("--output-interval", o.outputInterval,
                   "Simulated time between frames [s]; default: the case's");
    app.add_option(
           "--scheme", o.scheme,
           "Physics choices applied together, before the single options below that refine them: "
           "case (the case's own; the transom's: walls that hold suction with a repulsion, free "
           "slip, the channel's floor sliding, particle shifting, alpha 0.01; Verlet's integrator) "
           "or paper (the paper's model: the predictor-corrector, dynamic boundary particles with "
           "density >= rho0, no-slip walls, the floor gripping, no wall repulsion, no particle "
           "shifting, no density diffusion, no tension control; the transom's alpha 0.02); default "
           "case")
        ->transform(sph::cases::choiceOf(sph::cases::schemesByName()));
    app.add_option(
        "--alpha", o.alpha,
        "Artificial viscosity coefficient alpha [-]; default: the case's (transom 0.01 x 10 U / the "
        "depth's c0, 0.008 at the default depth's 12.5 U; dam break 0.02, tank 0.1)");
    app.add_option(
        "--wall-repulsion", o.wallRepulsion,
        "Monaghan's repulsive force of wall/body particles on fluid closer than 0.8 dx, strength "
        "D [m^2/s^2] (a safeguard for walls that hold suction, --boundary-floor off), 0 = off; default: "
        "the case's (transom g T, the others 0)");
    app.add_option(
        "--shifting", o.shifting,
        "Particle shifting after each step, delta r = -A h^2 grad C, away from the free surface "
        "(keeps the water from tearing where it is in tension): the coefficient A [-], 0 = off; "
        "default: the case's (transom 0.08 at its CFL 0.2 and c0 = 10 U, which keeps the water on the body's "
        "flat bottom; the others 0), in proportion to CFL / c0 when --cfl or --c0 change it (delta+-SPH's "
        "A = 4 CFL Ma, Sun et al. 2017: the same shift per unit of time)");
    app.add_option("--shifting-surface", o.shiftingSurface,
                   "What shifting does within the kernel support of the free surface: dropped (no shift "
                   "there, Lind et al. 2012) or tangential (the shift's part along the surface, delta+-SPH, "
                   "Sun et al. 2017); default dropped")
        ->transform(sph::cases::choiceOf(sph::shiftNearSurfaceByName()));
    app.add_option(
        "--shifting-max-pressure", o.shiftingMaxPressure,
        "Shift only fluid whose pressure is below this [Pa] (the shift as a cure of the tension "
        "where the water is near it: it keeps the water on the transom's bottom and carries less of "
        "it ahead of the bow, cases/transom/README.md); default: the case's (transom rho0 g T, "
        "9810 at T = 1 m; the others no limit)");
    app.add_option(
        "--density-diffusion", o.densityDiffusion,
        "Density diffusion between fluid particles, 2 delta h c0 times the Laplacian of the density "
        "less its hydrostatic part (delta-SPH, Molteni & Colagrossi 2009, in the form of Fourtakas "
        "et al. 2019): the coefficient delta [-], 0 = off; default 0 (delta-SPH uses 0.1)");
    app.add_option("--cavitation-pressure", o.cavitationPressure,
                   "The lowest (gauge) pressure the water holds [Pa]: below it the fluid's and the walls' "
                   "pressure is held at it, as water cavitates (p_v - p_atm = -98985 Pa at 20 C); in "
                   "[-1e9, 0]; default: no floor");
    app.add_option("--boundary-viscosity", o.boundaryViscosity,
                   "Factor on alpha between fluid and wall/body particles [-], 0 = free-slip walls; "
                   "default: the case's (transom 0, the others 1)");
    auto* c0 =
        app.add_option("--c0", o.c0, "Reference sound speed c0 [m/s]; default: c0-factor x reference speed");
    auto* c0f = app.add_option(
        "--c0-factor", o.c0Factor,
        "c0 / the case's reference speed [-]; default 10 (transom: 10 sqrt(depth / 0.4 lambda0) in "
        "a channel deeper than 0.4 lambda0, 12.5 at the default 0.625)");
    c0->excludes(c0f);
    app.add_option("--cfl", o.cfl, "Courant number of the Monaghan & Kos time step [-]; default 0.2");
    app.add_option(
           "--integrator", o.integrator,
           "Time integration: verlet (one rates evaluation a step: v and rho advance over 2 dt from the "
           "step before's, r by dt v + dt^2 a / 2, and a plain Euler step every 40 steps and after each "
           "density filter; DualSPHysics' scheme, scripts/benchmark/README.md) or predictor-corrector "
           "(the paper's, eqs. 13-15: two rates evaluations a step); default verlet, with --scheme paper "
           "predictor-corrector")
        ->transform(sph::cases::choiceOf(sph::integratorsByName()));
    app.add_option("--eps", o.eps, "XSPH coefficient epsilon [-], 0 = XSPH off; default 0.5");
    const std::map<std::string, sph::ViscosityModel> viscosityNames{
        {"artificial", sph::ViscosityModel::Artificial}, {"none", sph::ViscosityModel::None}};
    app.add_option("--viscosity", o.viscosity,
                   "Viscosity model: artificial (Monaghan) or none; default artificial")
        ->transform(sph::cases::choiceOf(viscosityNames));
    const std::map<std::string, sph::BoundaryModel> boundaryNames = sph::boundaryModelsByName();
    app.add_option(
           "--boundary", o.boundary,
           "Wall/body pressure: dynamic (the paper's dynamic boundary particles: density by "
           "continuity), extrapolated (from the fluid, Adami et al. 2012) or combined (dynamic, raised "
           "to the extrapolated pressure where that is higher); default: the case's")
        ->transform(sph::cases::choiceOf(boundaryNames));
    const std::map<std::string, bool> onOff = sph::onOffByName();
    app.add_option(
           "--boundary-floor", o.boundaryFloor,
           "on: a wall never pulls: a wall/body particle's pressure >= 0 (its density >= rho0) and the "
           "fluid's pair pressure term against it >= 0, not even fluid in tension; off: a wall holds "
           "suction; default: the case's")
        ->transform(sph::cases::choiceOf(onOff));
    app.add_option("--suction-top", o.suctionTop,
                   "Walls that hold suction (--boundary-floor off, --boundary extrapolated) hold it only at "
                   "or below this height [m]: above it a wall/body particle's pressure >= 0 (a splash on a "
                   "face above the water is at the air's pressure); default: the case's (transom: the "
                   "still level, 0; the others: every height)");
    app.add_option(
           "--tension-control", o.tensionControl,
           "on: a fluid particle in tension (P < 0) takes the pressure gradient of its fluid pairs in "
           "the difference form, sum m_b (P_b - P_a) / rhobar^2 grad W, so that suction pulls no two "
           "particles together (tensile instability control, Sun et al. 2018); off: the sum form "
           "everywhere (the paper's); default: the case's")
        ->transform(sph::cases::choiceOf(onOff));
    app.add_option("--xsph-walls", o.xsphWalls,
                   "on: wall and body particles take part in the fluid's XSPH mean (the paper's); off: the "
                   "mean is over fluid neighbours only, so the fluid is not carried with the walls "
                   "(consistent with free-slip walls); default: on")
        ->transform(sph::cases::choiceOf(onOff));
    app.add_option("--pair-precision", o.pairPrecision,
                   "Precision of a neighbour pair's quantities and terms: single (float: 1.12 times the step "
                   "rate, scripts/benchmark/README.md; r_ab, v_ab and rho_a - rho_b formed in double, then "
                   "rounded; each particle's sums, the time step and the integration in double) or double; "
                   "default single")
        ->transform(sph::cases::choiceOf(sph::pairPrecisionByName()));
    app.add_option("--density-band", o.densityBand,
                   "Health monitor: stop when a fluid density leaves rho0 (1 +- band) [-]; default 0.3");
    app.add_option("--filter-interval", o.filterInterval,
                   "MLS density filter every N steps, 0 = off; default 30");
    sph::cases::RunControl control;
    double checkpointMinutes = control.checkpointInterval / 60.0;
    app.add_option("--checkpoint-interval", checkpointMinutes,
                   "Wall time between checkpoints (OUTPUT/checkpoint.bin; also written on Ctrl-C or SIGTERM, "
                   "which stop the run) [min], 0 = only on Ctrl-C/SIGTERM; default 30")
        ->check(CLI::Range(0.0, 1e6));
    std::string resume;
    app.add_option("--resume", resume,
                   "Continue the interrupted run in this folder from its checkpoint, with the options of its "
                   "config.toml (no other options but --checkpoint-interval)");
    try {
        app.parse(argc, argv);
        if (!resume.empty()) {
            for (const CLI::Option* opt : app.get_options())
                if (opt->count() > 0 && opt->get_name() != "--resume" &&
                    opt->get_name() != "--checkpoint-interval")
                    throw CLI::ValidationError("--resume takes its options from " + resume +
                                               "/config.toml: do not give " + opt->get_name());
            const std::string configFile = (std::filesystem::path(resume) / "config.toml").string();
            if (!std::filesystem::is_regular_file(configFile))
                throw CLI::ValidationError("--resume: no " + configFile);
            const std::vector<const char*> args{argv[0], "--config", configFile.c_str(), "--output",
                                                resume.c_str()};
            app.parse(static_cast<int>(args.size()), args.data());
            control.resume = true;
        }
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "sph_omp: error: " << describeParseError(app, e) << "\n";
        return 2;
    }
    control.checkpointInterval = 60.0 * checkpointMinutes;
    if (listCases) {
        for (const auto& c : sph::cases::registeredCases())
            std::cout << c.name << "  " << c.description << "\n";
        return 0;
    }
    if (caseName.empty()) {
        std::cerr << "sph_omp: error: no case given: use --case NAME (see --list-cases)\n";
        return 2;
    }
    try {
        if (resolution == "paper") {
            o.paperResolution = true;
        } else if (!resolution.empty()) {
            size_t used = 0;
            try {
                o.resolution = std::stod(resolution, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != resolution.size())
                throw std::invalid_argument("--resolution must be a number or 'paper', got '" + resolution +
                                            "'");
        }
        const sph::cases::CaseInfo& info = *sph::cases::findCase(caseName);
        sph::cases::checkCaseOptions(info, o);
        sph::cases::CaseSetup setup = info.make(o);
        const std::string dir = output.empty() ? caseName : output;
        sph::cases::runCase(setup, dir, std::cout, control);
    } catch (const sph::cases::RunInterrupted& e) {
        std::cerr << "sph_omp: " << e.what() << "\n";
        return 130;
    } catch (const std::invalid_argument& e) {
        std::cerr << "sph_omp: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "sph_omp: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
