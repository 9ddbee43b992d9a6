// Reading a transom run's samples back and recomputing the window's statistics.
#include "cases/transom/rewindow.hpp"

#include "cases/transom/transom_probe.hpp"
#include "io/csv_reader.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sph::cases {

namespace {

// eta.csv: t, transom x, wetted height, fluid in body, gap, share wetted, upstream level and speed, drag,
// the pressure under the bottom (from 2026-12-18, session 19; before it the stations followed the drag),
// stations
constexpr int kDragColumn = 8;

double metric(const std::map<std::string, double>& m, const std::string& name,
              const std::filesystem::path& f) {
    const auto it = m.find(name);
    if (it == m.end())
        throw std::runtime_error(f.string() + " has no '" + name + "' (written by an older sph_omp?)");
    return it->second;
}

} // namespace

RecordedTransomRun readTransomRun(const std::filesystem::path& dir) {
    const std::filesystem::path metricsFile = dir / "metrics.csv";
    std::map<std::string, double> m;
    {
        std::ifstream in(metricsFile);
        if (!in)
            throw std::runtime_error("cannot read " + metricsFile.string() + " (not a finished transom run)");
        std::string line;
        std::getline(in, line);
        while (std::getline(in, line)) {
            const auto comma = line.find(',');
            if (comma != std::string::npos) m[line.substr(0, comma)] = std::stod(line.substr(comma + 1));
        }
    }
    RecordedTransomRun run;
    run.T = metric(m, "draft_m", metricsFile);
    run.U = metric(m, "speed_m_per_s", metricsFile);
    run.lambda0 = metric(m, "lambda0_m", metricsFile);
    // Runs before 2026-12-17 (session 15) did not write these two: they ran at 9.81 and 1000.
    if (m.count("gravity_m_per_s2")) run.g = m.at("gravity_m_per_s2");
    if (m.count("rho0_kg_per_m3")) run.rho0 = m.at("rho0_kg_per_m3");
    run.rampTime = metric(m, "ramp_time_s", metricsFile);
    run.windowStart = metric(m, "window_start_s", metricsFile);
    run.windowEnd = metric(m, "window_end_s", metricsFile);

    const std::filesystem::path etaFile = dir / "eta.csv";
    const io::CsvTable eta = io::readCsvTable(etaFile);
    if (eta.columns.size() <= kDragColumn + 1 || eta.columns[kDragColumn] != "drag_N_per_m")
        throw std::runtime_error(etaFile.string() + ": not the columns of a transom probe's eta.csv");
    const bool withPressure = eta.columns[kDragColumn + 1] == "bottom_pressure_Pa";
    const size_t firstStation = kDragColumn + (withPressure ? 2 : 1);
    for (size_t c = firstStation; c < eta.columns.size(); ++c) {
        const std::string& name = eta.columns[c]; // eta_xi<xi/T>T
        if (name.rfind("eta_xi", 0) != 0 || name.back() != 'T')
            throw std::runtime_error(etaFile.string() + ": column '" + name + "' is not a station");
        run.xi.push_back(std::stod(name.substr(6, name.size() - 7)) * run.T);
    }
    for (const std::vector<double>& row : eta.rows) {
        run.time.push_back(row[0]);
        run.samples.add(std::vector<double>(row.begin() + firstStation, row.end()), row[2], row[4], row[5],
                        UpstreamState{row[6], row[7]}, row[kDragColumn],
                        withPressure ? row[kDragColumn + 1] : std::nan(""));
    }
    return run;
}

WindowStatistics statisticsOver(const RecordedTransomRun& run, double start, double end) {
    return statisticsOver(run, start, end, TransomProbe::kDryHeight);
}

WindowStatistics statisticsOver(const RecordedTransomRun& run, double start, double end,
                                double dryHeightOverT) {
    const bool toTheEnd = std::abs(end - run.windowEnd) <= 1e-9 * run.windowEnd;
    if (end > run.windowEnd && !toTheEnd) {
        std::ostringstream msg;
        msg << "the window ends at " << end << " s, after the run's end at " << run.windowEnd << " s";
        throw std::invalid_argument(msg.str());
    }
    WindowSamples in;
    for (size_t k = 0; k < run.time.size(); ++k)
        if (run.time[k] >= start && (toTheEnd || run.time[k] <= end))
            in.add(run.samples.eta[k], run.samples.wettedHeight[k], run.samples.bottomGap[k],
                   run.samples.bottomWetted[k],
                   UpstreamState{run.samples.upstreamLevel[k], run.samples.upstreamSpeed[k]},
                   run.samples.drag[k], run.samples.bottomPressure[k]);
    if (in.size() == 0) {
        std::ostringstream msg;
        msg << "no sample between " << start << " s and " << end << " s";
        throw std::invalid_argument(msg.str());
    }
    return windowStatistics(run.xi, in, run.lambda0, dryHeightOverT * run.T);
}

} // namespace sph::cases
