// Sampling the free surface behind the transom and the statistics over the steady window.
#include "cases/transom/transom_probe.hpp"

#include "solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sph::cases {

TransomProbe::TransomProbe(const TransomParams& p, const TransomLayout& layout, double h)
    : p_(p), layout_(layout), h_(h) {
    stationRule_.halfWidth = 0.5 * p.stationSpacing * layout.T;
    stationRule_.radius = 2.0 * h;
    stationRule_.dx = layout.dx;
    stationRule_.yMin = -3.0 * layout.T;
    const double spacing = p.stationSpacing * layout.T;
    const int n = static_cast<int>(std::floor(p.wakeLengths * layout.lambda0 / spacing + 1e-9)) + 1;
    for (int k = 0; k < n; ++k) xi_.push_back(k * spacing);
    const int nBottom = static_cast<int>(std::floor((p.bodyLength - p.bowLength) / p.stationSpacing + 1e-9));
    for (int k = 0; k < nBottom; ++k) bottomAhead_.push_back((k + 0.5) * spacing);
}

std::vector<std::string> TransomProbe::csvColumns() const {
    std::vector<std::string> columns{"t_s",
                                     "transom_x_m",
                                     "wetted_height_m",
                                     "fluid_in_body",
                                     "bottom_gap_m",
                                     "bottom_wetted_fraction",
                                     "upstream_level_m",
                                     "upstream_speed_m_per_s",
                                     "drag_N_per_m",
                                     "bottom_pressure_Pa"};
    for (double xi : xi_) {
        std::ostringstream name;
        name << "eta_xi" << xi / layout_.T << "T";
        columns.push_back(name.str());
    }
    return columns;
}

void TransomProbe::open(const std::filesystem::path& dir) {
    dir_ = dir;
    csv_ = std::make_unique<io::CsvWriter>(dir / "eta.csv", csvColumns());
    matrix_.open(dir / "eta_xt.dat");
    matrix_ << xi_.size();
    for (double xi : xi_) matrix_ << ' ' << xi / layout_.lambda0;
    matrix_ << '\n';
}

void TransomProbe::save(io::CheckpointWriter& out) {
    // 2: bottom contact; 3: its share wetted; 4: upstream; 5: drag; 6: the pressure under the bottom
    out.put(std::string("transom probe 6"));
    out.put(nextSample_);
    out.put(results_.maxFluidInBody);
    out.put<std::uint64_t>(window_.eta.size());
    for (const std::vector<double>& eta : window_.eta) out.put(eta);
    out.put(window_.wettedHeight);
    out.put(window_.bottomGap);
    out.put(window_.bottomWetted);
    out.put(window_.upstreamLevel);
    out.put(window_.upstreamSpeed);
    out.put(window_.drag);
    out.put(window_.bottomPressure);
    out.put(dragImpulse_);
    out.put(dragTime_);
    out.put(csv_->bytes());
    matrix_.flush();
    out.put(static_cast<std::uintmax_t>(matrix_.tellp()));
}

void TransomProbe::resume(const std::filesystem::path& dir, io::CheckpointReader& in) {
    dir_ = dir;
    in.expect("transom probe 6");
    nextSample_ = in.get<double>();
    results_.maxFluidInBody = in.get<int>();
    window_.eta.resize(in.getCount(sizeof(std::uint64_t)));
    for (std::vector<double>& eta : window_.eta) in.get(eta);
    in.get(window_.wettedHeight);
    in.get(window_.bottomGap);
    in.get(window_.bottomWetted);
    in.get(window_.upstreamLevel);
    in.get(window_.upstreamSpeed);
    in.get(window_.drag);
    in.get(window_.bottomPressure);
    dragImpulse_ = in.get<double>();
    dragTime_ = in.get<double>();
    csv_ = std::make_unique<io::CsvWriter>(dir / "eta.csv", csvColumns(), in.get<std::uintmax_t>());
    io::truncateForResume(dir / "eta_xt.dat", in.get<std::uintmax_t>());
    matrix_.open(dir / "eta_xt.dat", std::ios::in | std::ios::out); // tellp is the size, as in CsvWriter
    matrix_.seekp(0, std::ios::end);
    if (!matrix_) throw std::runtime_error("cannot append to " + (dir / "eta_xt.dat").string());
}

// A gap of more than 1.5 dx between the water's particles is air; water has 4 fluid neighbours below it
// within 2h, as for the free surface.
FaceRule transomFaceRule(double xt, double T, const SurfaceRule& water) {
    return FaceRule{xt - TransomProbe::kFaceStrip * T, xt, -T, 1.5 * water.dx, water};
}

double TransomProbe::wettedHeight(const std::vector<Vec>& fluid, double xt) const {
    return wettedFaceHeight(fluid, transomFaceRule(xt, layout_.T, stationRule_));
}

void TransomProbe::sample(const Simulation& sim) {
    const double t = sim.time();
    // The force on the body (settings.measureForceOn, set by the case) at the step's last rates pass.
    dragImpulse_ -= sim.forceOn().x() * sim.lastDt(); // the drag opposes the motion through the water: -x
    dragTime_ += sim.lastDt();
    if (t < nextSample_) return;
    while (nextSample_ <= t) nextSample_ += p_.sampleInterval * layout_.T / layout_.U;
    const ParticleSet& ps = sim.particles();
    const double xt = layout_.transomX(t);
    std::vector<Vec> fluid, velocity;
    std::vector<Real> pressure;
    fluid.reserve(ps.size());
    velocity.reserve(ps.size());
    pressure.reserve(ps.size());
    int inBody = 0;
    for (int a = 0; a < ps.size(); ++a) {
        if (!ps.isFluid(a)) continue;
        fluid.push_back(ps.r[a]);
        pressure.push_back(ps.p[a]);
        velocity.push_back(ps.v[a] + Vec(layout_.frameSpeed(t), 0.0)); // the tank's frame
        inBody += deepInsideTransomBody(p_, layout_, ps.r[a], t);
    }
    results_.maxFluidInBody = std::max(results_.maxFluidInBody, inBody);
    std::vector<double> xs(xi_.size());
    for (size_t k = 0; k < xi_.size(); ++k) xs[k] = xt - xi_[k];
    const std::vector<double> eta = surfaceElevation(fluid, xs, stationRule_);
    const double wetted = wettedHeight(fluid, xt);
    std::vector<double> bottomXs;
    for (double ahead : bottomAhead_) bottomXs.push_back(xt + ahead);
    const BottomContact bottom =
        bottomContact(fluid, bottomXs, -layout_.T, kDryHeight * layout_.T, stationRule_);
    // The water within T below the flat bottom, half a draft clear of the transom's edge and the knuckle.
    const double underBottom = bottomPressure(fluid, pressure, xt + 0.5 * layout_.T,
                                              xt + (p_.bodyLength - p_.bowLength - 0.5) * layout_.T,
                                              -layout_.T, layout_.T, sim.settings().eos.rho0 * layout_.g);
    const double bow = xt + p_.bodyLength * layout_.T;
    const UpstreamState upstream = upstreamState(
        fluid, velocity, bow + kUpstreamFrom * layout_.T,
        std::min(bow + kUpstreamTo * layout_.T, layout_.tankLength - kUpstreamWallGap * layout_.T),
        p_.stationSpacing * layout_.T, stationRule_);

    const double drag = dragTime_ > 0.0 ? dragImpulse_ / dragTime_ : std::nan("");
    dragImpulse_ = dragTime_ = 0.0;
    std::vector<double> row{t,
                            xt,
                            wetted,
                            static_cast<double>(inBody),
                            bottom.meanGap,
                            bottom.wettedFraction,
                            upstream.level,
                            upstream.speed,
                            drag,
                            underBottom};
    row.insert(row.end(), eta.begin(), eta.end());
    csv_->writeRow(row);
    matrix_ << t * layout_.U / layout_.T;
    for (double e : eta)
        matrix_ << ' ' << (std::isnan(e) ? std::string("NaN") : std::to_string(e / layout_.T));
    matrix_ << '\n' << std::flush;
    if (t >= layout_.windowStart)
        window_.add(eta, wetted, bottom.meanGap, bottom.wettedFraction, upstream, drag, underBottom);
}

void TransomProbe::finish(const Simulation& sim, std::ostream& summary) {
    const double T = layout_.T;
    TransomResults& r = results_;
    const ParticleSet& ps = sim.particles();
    const neighbors::Box& box = sim.settings().domain;
    const double xt = layout_.transomX(sim.time());
    const ParticleType hull = layout_.hullType();
    for (int a = 0; a < ps.size(); ++a) {
        const Vec& x = ps.r[a];
        if (ps.type[a] == hull)
            r.boundaryLost += !insideTransomBody(p_, T, x.x() - xt, x.y(), -0.5 * layout_.dx);
        else if (ps.isWallOrBody(a))
            r.boundaryLost +=
                !(x.x() >= box.lo.x() && x.x() <= box.hi.x() && x.y() >= box.lo.y() && x.y() <= box.hi.y());
    }
    static_cast<WindowStatistics&>(r) = windowStatistics(xi_, window_, layout_.lambda0, kDryHeight * T);
    const double dragScale = sim.settings().eos.rho0 * layout_.g * T * T; // rho g T^2 [N/m]
    const double pressureScale = sim.settings().eos.rho0 * layout_.g * T; // rho g T [Pa]
    r.effectiveFroude = effectiveFroude(layout_.U, T, layout_.g, r.upstream);
    // The speed of the water far ahead relative to the body at the end: the channel's stream (held so that
    // the water ahead of the bow passes at U, or U), the towed body's U.
    const double endSpeed = sim.channel() ? sim.channel()->streamVelocity(sim.time()).norm() : layout_.U;

    io::CsvWriter profile(dir_ / "profile.csv",
                          {"xi_m", "xi_over_T", "xi_over_lambda0", "mean_eta_over_T", "rms_eta_over_T"});
    for (size_t k = 0; k < xi_.size(); ++k)
        profile.writeRow(
            {xi_[k], xi_[k] / T, xi_[k] / layout_.lambda0, r.profile.mean[k] / T, r.profile.rms[k] / T});
    const CrestMetrics& c = r.crests;
    const std::vector<std::pair<std::string, double>> metrics{
        {"froude", p_.froude},
        {"resolution_T_over_dx", p_.resolution},
        {"window_samples", r.windowSamples},
        {"crests_found", c.found ? 1.0 : 0.0},
        {"a1_over_T", c.a1 / T},
        {"a1_first_half_over_T", r.halves.first.a1 / T},
        {"a1_second_half_over_T", r.halves.second.a1 / T},
        {"xi1_over_lambda0", c.xi1 / layout_.lambda0},
        {"trough_over_T", c.trough / T},
        {"a2_over_T", c.a2 / T},
        {"xi2_over_lambda0", c.xi2 / layout_.lambda0},
        {"slope1", c.slope1},
        {"slope2", c.slope2},
        {"lambda_over_lambda0", r.lambdaOverLambda0},
        {"lambda_first_half_over_lambda0", r.halves.first.lambda / layout_.lambda0},
        {"lambda_second_half_over_lambda0", r.halves.second.lambda / layout_.lambda0},
        {"lambda_depth_over_lambda0", layout_.lambdaDepth / layout_.lambda0},
        {"steepness", c.steepness},
        {"max_rms_over_T", c.maxRms / T},
        {"xi_max_rms_over_T", c.xiMaxRms / T},
        {"dry_fraction", r.dryFraction},
        {"mean_wetted_height_over_T", r.meanWettedHeight / T},
        {"bottom_wetted_fraction", r.bottomWettedFraction},
        {"bottom_mean_gap_over_T", r.bottomMeanGap / T},
        {"upstream_level_over_T", r.upstream.level / T},
        {"upstream_speed_over_U", r.upstream.speed / layout_.U},
        {"effective_froude", r.effectiveFroude},
        {"end_stream_speed_over_U", endSpeed / layout_.U},
        {"drag_over_rho_g_T2", r.meanDrag / dragScale},
        {"bottom_pressure_over_rho_g_T", r.bottomPressureMean / pressureScale},
        {"bottom_pressure_std_over_rho_g_T", r.bottomPressureStd / pressureScale},
        {"max_fluid_in_body", r.maxFluidInBody},
        {"boundary_particles_lost", r.boundaryLost},
        {"draft_m", T},
        {"speed_m_per_s", layout_.U},
        {"lambda0_m", layout_.lambda0},
        {"gravity_m_per_s2", layout_.g},
        {"rho0_kg_per_m3", sim.settings().eos.rho0},
        {"ramp_time_s", layout_.rampTime},
        {"window_start_s", layout_.windowStart},
        {"window_end_s", layout_.endTime}};
    std::ostringstream csv;
    csv << "metric,value\n" << std::setprecision(10);
    for (const auto& [name, value] : metrics) csv << name << ',' << value << '\n';
    std::ofstream(dir_ / "metrics.csv") << csv.str();

    summary << std::setprecision(3) << "transom Fn_T = " << p_.froude << ", T/dx = " << p_.resolution
            << ", effective Reynolds number U T / nu = "
            << effectiveReynoldsNumber(layout_.U, T, h_, sim.settings().alpha, sim.settings().eos.c0)
            << ", window " << layout_.windowStart << "-" << layout_.endTime << " s (" << r.windowSamples
            << " samples):\n"
            << "  first crest a1/T = " << c.a1 / T << " (window's halves " << r.halves.first.a1 / T << ", "
            << r.halves.second.a1 / T << ") at xi = " << c.xi1 / layout_.lambda0
            << " lambda0, second a2/T = " << c.a2 / T << " at " << c.xi2 / layout_.lambda0
            << " lambda0, trough " << c.trough / T << " T, slopes " << c.slope1 << ", " << c.slope2 << "\n"
            << "  lambda/lambda0 = " << r.lambdaOverLambda0 << " (halves "
            << r.halves.first.lambda / layout_.lambda0 << ", " << r.halves.second.lambda / layout_.lambda0
            << "; linear finite-depth " << layout_.lambdaDepth / layout_.lambda0 << "), steepness "
            << c.steepness << ", max RMS(eta)/T = " << c.maxRms / T << " at xi = " << c.xiMaxRms / T << " T\n"
            << "  transom dry " << 100.0 * r.dryFraction << "% of the window (the water standing on the face "
            << "within " << kFaceStrip << " T of it below " << kDryHeight << " T), mean wetted height "
            << r.meanWettedHeight / T << " T; flat bottom wetted " << 100.0 * r.bottomWettedFraction
            << "% (water within " << kDryHeight << " T of it), mean gap under it " << r.bottomMeanGap / T
            << " T\n"
            << "  ahead of the bow (" << kUpstreamFrom << "-" << kUpstreamTo << " T): the water's level "
            << r.upstream.level / T << " T, its speed " << r.upstream.speed / layout_.U
            << " U: the body meets Fn_T = (U - u) / sqrt(g (T + level)) = " << r.effectiveFroude
            << (sim.channel()
                    ? "; the channel's stream at the end " + shortNumber(endSpeed / layout_.U) + " U"
                    : std::string())
            << "\n"
            << "  the body's drag (mean over the window) " << r.meanDrag / dragScale << " rho g T^2; "
            << "the pressure within T under the flat bottom less hydrostatic "
            << r.bottomPressureMean / pressureScale << " rho g T, its standard deviation over the samples "
            << r.bottomPressureStd / pressureScale << " rho g T\n"
            << "  most fluid particles inside the body at a sample: " << r.maxFluidInBody
            << ", boundary particles lost: " << r.boundaryLost << "\n";
    if (!c.found)
        summary << "  WARNING: crests not found in the mean profile (window too short or wake undeveloped)\n";
}

} // namespace sph::cases
