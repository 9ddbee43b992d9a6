// sph_transom_window: a finished transom run's wake statistics over other windows, from its eta.csv.
#include "cases/transom/rewindow.hpp"
#include "cases/transom/transom_probe.hpp"
#include "io/csv_writer.hpp"

#include <CLI/CLI.hpp>

#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace {

using sph::cases::RecordedTransomRun;
using sph::cases::WindowStatistics;

void printRow(std::ostream& out, double develop, double window, double start, double end,
              const WindowStatistics& w, const RecordedTransomRun& run) {
    const double T = run.T, l0 = run.lambda0;
    const auto& c = w.crests;
    out << develop << ',' << window << ',' << start << ',' << end << ',' << w.windowSamples << ','
        << (c.found ? 1 : 0) << ',' << c.a1 / T << ',' << w.halves.first.a1 / T << ','
        << w.halves.second.a1 / T << ',' << c.xi1 / l0 << ',' << c.a2 / T << ',' << c.xi2 / l0 << ','
        << c.trough / T << ',' << w.lambdaOverLambda0 << ',' << w.halves.first.lambda / l0 << ','
        << w.halves.second.lambda / l0 << ',' << c.maxRms / T << ',' << c.xiMaxRms / T << ',' << w.dryFraction
        << ',' << w.meanWettedHeight / T << ',' << w.bottomWettedFraction << ',' << w.bottomMeanGap / T << ','
        << w.upstream.level / T << ',' << w.upstream.speed / run.U << ','
        << sph::cases::effectiveFroude(run.U, T, run.g, w.upstream) << ',' << c.slope1 << ',' << c.slope2
        << ',' << w.meanDrag / (run.rho0 * run.g * T * T) << ','
        << w.bottomPressureMean / (run.rho0 * run.g * T) << ','
        << w.bottomPressureStd / (run.rho0 * run.g * T) << '\n';
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"The wake statistics of a finished transom run (sph_omp --case transom...) over other "
                 "averaging windows, recomputed from its eta.csv by the probe's own rules: one CSV row per "
                 "--develop value on stdout (lengths / T, positions / lambda0, times in s)."};
    std::string dir;
    std::vector<double> develops;
    double window = 0.0;
    std::string profiles;
    double dryHeight = sph::cases::TransomProbe::kDryHeight;
    app.add_option("RUN_DIR", dir, "The run's output folder (metrics.csv and eta.csv)")->required();
    app.add_option("--develop", develops,
                   "The body's travel after the ramp before the window opens [lambda0], one row per value; "
                   "default: the run's own")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--window", window, "The window's length [lambda0]; default: the run's own")
        ->check(CLI::PositiveNumber);
    app.add_option(
        "--profiles", profiles,
        "Also write each window's mean and RMS profile to PREFIX<develop>.csv (xi/lambda0, mean/T, "
        "RMS/T)");
    app.add_option("--dry-height", dryHeight,
                   "The transom face counts as dry when the water stands on it less than this high [T]; "
                   "default: the probe's 0.25 (less than one particle spacing below T/dx = 4, where a "
                   "one-particle film counts as wet: cases/transom/README.md, \"What the dry fraction "
                   "measures\")")
        ->check(CLI::NonNegativeNumber);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        const RecordedTransomRun run = sph::cases::readTransomRun(dir);
        if (develops.empty()) develops.push_back(run.developOfRun());
        if (window == 0.0) window = run.windowOfRun();
        std::ostringstream table; // printed whole once every window has been computed
        table << std::setprecision(6)
              << "develop_over_lambda0,window_over_lambda0,window_start_s,window_end_s,samples,"
                 "crests_found,a1_over_T,a1_first_half_over_T,a1_second_half_over_T,xi1_over_lambda0,"
                 "a2_over_T,xi2_over_lambda0,trough_over_T,lambda_over_lambda0,"
                 "lambda_first_half_over_lambda0,lambda_second_half_over_lambda0,max_rms_over_T,"
                 "xi_max_rms_over_T,dry_fraction,mean_wetted_height_over_T,bottom_wetted_fraction,"
                 "bottom_mean_gap_over_T,upstream_level_over_T,upstream_speed_over_U,effective_froude,"
                 "slope1,slope2,drag_over_rho_g_T2,bottom_pressure_over_rho_g_T,"
                 "bottom_pressure_std_over_rho_g_T\n";
        for (double develop : develops) {
            const double start = run.startAfter(develop);
            const double end = start + window * run.lambda0 / run.U;
            const WindowStatistics w = sph::cases::statisticsOver(run, start, end, dryHeight);
            printRow(table, develop, window, start, end, w, run);
            if (!profiles.empty()) {
                std::ostringstream name;
                name << profiles << develop << ".csv";
                sph::io::CsvWriter csv(name.str(), {"xi_over_lambda0", "mean_eta_over_T", "rms_eta_over_T"});
                for (size_t k = 0; k < run.xi.size(); ++k)
                    csv.writeRow(
                        {run.xi[k] / run.lambda0, w.profile.mean[k] / run.T, w.profile.rms[k] / run.T});
            }
        }
        std::cout << table.str();
    } catch (const std::invalid_argument& e) {
        std::cerr << "sph_transom_window: " << e.what() << '\n';
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "sph_transom_window: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
