// The transom probe: eta(xi, t) in the body frame, transom wetting, and the wake statistics.
#pragma once

#include "cases/transom/bottom_contact.hpp"
#include "cases/case.hpp"
#include "cases/transom/face_wetting.hpp"
#include "cases/transom/free_surface.hpp"
#include "cases/transom/transom.hpp"
#include "cases/transom/wake_metrics.hpp"
#include "io/csv_writer.hpp"

#include <fstream>
#include <memory>

namespace sph::cases {

struct TransomResults {
    CrestMetrics crests;
    // The same from each half of the window alone: their spread is a measure of the statistical
    // uncertainty of the window's means (an unsteady wake over a window of a few periods).
    HalvesCrests halves;
    WakeProfile profile;
    double dryFraction = 0.0;      // fraction of window samples with a dry transom face [-]
    double meanWettedHeight = 0.0; // time mean over the window of the wetted face height [m]
    // The water under the flat bottom (knuckle to transom) over the window: the mean gap between the
    // bottom and the water's top below it, and the share of (station, sample) pairs wetted.
    double bottomMeanGap = 0.0;        // [m]
    double bottomWettedFraction = 0.0; // [-]
    int windowSamples = 0;
    int maxFluidInBody = 0; // most fluid particles found inside the body at one sample
    int boundaryLost = 0;   // at the end: body particles off the body outline, walls off the domain
    double lambdaOverLambda0 = 0.0;
};

// Every sampleInterval: eta at stations xi = 0, spacing, ... behind the transom (free-surface rule of
// free_surface.hpp, bins one station wide, at least 4 fluid neighbours below within 2h), and the wetted
// height of the transom face: the water (the same neighbour test) standing on it from its bottom edge
// (-T) up, in a strip 3 dx wide behind the face, without a gap of more than 1.5 dx (face_wetting.hpp:
// neither a droplet nor a breaker's roof over the cavity wets a dry face); the face counts as dry when it is
// below kDryHeight T. Under the flat bottom, at stations one station spacing apart from the transom to the
// bow's knuckle, the gap between the bottom and the top of the water below it by the same rule
// (bottom_contact.hpp); a station is wetted when the gap is below kDryHeight T. Writes eta.csv, eta_xt.dat
// (gnuplot nonuniform matrix), and at the end profile.csv and metrics.csv.
class TransomProbe : public Probe {
  public:
    static constexpr double kDryHeight = 0.25; // dry transom: wetted height below this / T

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
    std::vector<std::vector<double>> window_;
    std::vector<double> windowWetted_;
    std::vector<double> windowBottomGap_;    // per window sample: mean gap under the bottom [m]
    std::vector<double> windowBottomWetted_; // per window sample: share of the bottom wetted [-]
    TransomResults results_;
};

} // namespace sph::cases
