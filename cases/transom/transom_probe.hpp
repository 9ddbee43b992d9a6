// The transom probe: eta(xi, t) in the body frame, transom wetting, and the wake statistics.
#pragma once

#include "cases/case.hpp"
#include "cases/transom/bottom_contact.hpp"
#include "cases/transom/bottom_pressure.hpp"
#include "cases/transom/face_wetting.hpp"
#include "cases/transom/free_surface.hpp"
#include "cases/transom/transom.hpp"
#include "cases/transom/window_statistics.hpp"
#include "io/csv_writer.hpp"

#include <fstream>
#include <memory>

namespace sph::cases {

struct TransomResults : WindowStatistics {
    int maxFluidInBody = 0;       // most fluid particles found inside the body at one sample
    int boundaryLost = 0;         // at the end: body particles off the body outline, walls off the domain
    double effectiveFroude = 0.0; // the draft Froude number of the water the body meets (upstream_state.hpp)
};

// The face rule of the transom at xt (face_wetting.hpp): the strip kFaceStrip T behind the face, the
// edge at -T, water's gaps up to 1.5 dx, and water told from spray by `water`.
FaceRule transomFaceRule(double xt, double T, const SurfaceRule& water);

// Every sampleInterval: eta at stations xi = 0, spacing, ... behind the transom (free-surface rule of
// free_surface.hpp, bins one station wide, at least 4 fluid neighbours below within 2h), and the wetted
// height of the transom face: the water (the same neighbour test) standing on it from its bottom edge
// (-T) up, in a strip kFaceStrip T wide behind the face, without a gap of more than 1.5 dx
// (face_wetting.hpp: neither a droplet nor a breaker's roof over the cavity wets a dry face); the face
// counts as dry when it is below kDryHeight T. Under the flat bottom, at stations one station spacing
// apart from the transom to the bow's knuckle, the gap between the bottom and the top of the water below
// it by the same rule (bottom_contact.hpp); a station is wetted when the gap is below kDryHeight T. Ahead
// of the bow, the water's level and speed (upstream_state.hpp), from which the draft Froude number the
// body meets. The body's drag: the x-force of the fluid on its particles (the symmetric pass's
// reactions), every step, its mean since the previous sample in each row. The pressure of the water within
// T under the flat bottom, less hydrostatic (bottom_pressure.hpp), at each sample: its mean over the
// window and its standard deviation, the hull's unsteady pressure. Writes eta.csv (every sample:
// what the window's statistics read, so that sph_transom_window can recompute them for another window),
// eta_xt.dat (gnuplot nonuniform matrix), and at the end profile.csv and metrics.csv (with the layout's
// speed, lambda0 and times that place a window).
class TransomProbe : public Probe {
  public:
    static constexpr double kDryHeight = 0.25; // dry transom: wetted height below this / T
    // The strip behind the face whose water wets it, / T: a fixed share of the draft, so that the rule
    // reads the same water at every resolution (it holds the first column of fluid beside the face from
    // T/dx = 2, at dx/2 behind it). Until 2026-12-18 it was 3 dx wide: 1.5 T at T/dx = 2, 1 T at 3, so
    // that the water rising behind a dry face 0.5-1.5 T downstream counted as the face's own.
    static constexpr double kFaceStrip = 0.5;
    // The water ahead of the bow (upstream_state.hpp): from kUpstreamFrom to kUpstreamTo T ahead of the
    // bow (beyond the bow wave's near field, about its length, and within the surge), and at least
    // kUpstreamWallGap T from the far wall.
    static constexpr double kUpstreamFrom = 10.0, kUpstreamTo = 30.0, kUpstreamWallGap = 3.0;

    TransomProbe(const TransomParams& p, const TransomLayout& layout, double h);
    void open(const std::filesystem::path& dir) override;
    void sample(const Simulation& sim) override;
    void finish(const Simulation& sim, std::ostream& summary) override;
    void save(io::CheckpointWriter& out) override;
    void resume(const std::filesystem::path& dir, io::CheckpointReader& in) override;
    const TransomResults& results() const { return results_; }

  private:
    double wettedHeight(const std::vector<Vec>& fluid, double xt) const;
    std::vector<std::string> csvColumns() const;

    TransomParams p_;
    TransomLayout layout_;
    double h_;
    std::vector<double> xi_;
    std::vector<double> bottomAhead_; // stations under the flat bottom, distance ahead of the transom [m]
    SurfaceRule stationRule_;         // column bins one station wide, from 3 T below still water
    std::filesystem::path dir_;
    std::unique_ptr<io::CsvWriter> csv_;
    std::ofstream matrix_;
    double nextSample_ = 0.0;
    double dragImpulse_ = 0.0, dragTime_ = 0.0; // integral of the drag over time since the last sample
    WindowSamples window_;
    TransomResults results_;
};

} // namespace sph::cases
