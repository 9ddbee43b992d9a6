// The dam-break case and its front probe.
#include "cases/dam_break.hpp"

#include "cases/geometry.hpp"
#include "cases/registry.hpp"
#include "io/csv_writer.hpp"
#include "solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>

namespace sph::cases {
namespace {

// Least-squares slope of Z over T for the samples with T in [lo, hi].
double fittedSpeed(const std::vector<FrontSample>& s, double lo, double hi) {
    double n = 0, st = 0, sz = 0, stt = 0, stz = 0;
    for (const FrontSample& f : s) {
        if (f.T < lo || f.T > hi) continue;
        n += 1;
        st += f.T;
        sz += f.Z;
        stt += f.T * f.T;
        stz += f.T * f.Z;
    }
    const double den = n * stt - st * st;
    return n >= 2 && den > 0 ? (n * stz - st * sz) / den : 0.0;
}

// The front is the leading edge of the fluid: the largest x of a fluid particle plus dx/2 (the
// edge of its volume), so that Z = 1 at T = 0.
class FrontProbe : public Probe {
  public:
    FrontProbe(double a, double dx) : a_(a), dx_(dx) {}
    void open(const std::filesystem::path& dir) override {
        csv_ = std::make_unique<io::CsvWriter>(dir / "front.csv", columns());
    }
    void save(io::CheckpointWriter& out) override {
        out.put(std::string("front probe"));
        out.put(nextT_);
        out.put(series_);
        out.put(csv_->bytes());
    }
    void resume(const std::filesystem::path& dir, io::CheckpointReader& in) override {
        in.expect("front probe");
        nextT_ = in.get<double>();
        in.get(series_);
        csv_ = std::make_unique<io::CsvWriter>(dir / "front.csv", columns(), in.get<std::uintmax_t>());
    }
    void sample(const Simulation& sim) override {
        const ParticleSet& ps = sim.particles();
        double xmax = -1e300;
        for (int a = 0; a < ps.size(); ++a)
            if (ps.isFluid(a)) xmax = std::max(xmax, ps.r[a].x());
        const double x = xmax + 0.5 * dx_;
        const double T = sim.time() * std::sqrt(2.0 * -sim.settings().gravity.y() / a_);
        series_.push_back({T, x / a_});
        if (T >= nextT_) {
            csv_->writeRow({T, x / a_, sim.time(), x});
            while (nextT_ <= T) nextT_ += 0.01;
        }
    }
    void finish(const Simulation&, std::ostream& summary) override {
        const FrontComparison c = compareWithMartinMoyce(series_);
        summary << std::setprecision(4) << "dam-break front vs Martin & Moyce Table 2 (" << c.points
                << " points): RMS(Z_sph - Z_exp) = " << c.rmsError
                << ", RMS relative = " << c.rmsRelativeError << ", front speed dZ/dT = " << c.frontSpeed
                << " (experiment " << c.experimentSpeed << ")\n";
    }

  private:
    static std::vector<std::string> columns() { return {"T", "Z", "t_s", "x_m"}; }
    double a_;
    double dx_;
    double nextT_ = 0.0;
    std::vector<FrontSample> series_;
    std::unique_ptr<io::CsvWriter> csv_;
};

CaseSetup makeDamBreak(const RunOverrides& o) {
    DamBreakParams p;
    p.resolution = resolvedResolution(o, p.resolution);
    CaseSetup setup;
    setup.name = "dam_break";
    setup.resolution = p.resolution;
    SolverSettings& s = setup.settings;
    const double a = p.width;
    const double g = -s.gravity.y();
    s.dx = a / p.resolution;
    setup.referenceSpeed = std::sqrt(g * 2.0 * a);
    s.eos.c0 = p.c0Factor * setup.referenceSpeed;
    s.alpha = 0.02;
    const double L = snapToLattice(p.tankLength * a, s.dx);
    const double margin = (kWallLayers + 2) * s.dx;
    s.domain = {Vec(-margin, -margin), Vec(L + margin, p.wallHeight * a + margin)};
    const double timeScale = std::sqrt(a / (2.0 * g)); // t = T * timeScale
    setup.endTime = p.endT * timeScale;
    setup.outputInterval = p.outputIntervalT * timeScale;
    applyCommonOverrides(o, setup);

    const TaitEos eos = s.eos;
    auto rhoAt = [&](Real y) { return hydrostaticDensity(eos, g, 2.0 * a, y); };
    addFluidBlock(setup.particles, Vec(0, 0), Vec(a, 2.0 * a), s.dx, rhoAt);
    addTankWalls(setup.particles, Vec(0, 0), Vec(L, snapToLattice(p.wallHeight * a, s.dx)), s.dx, rhoAt);
    setup.probes.push_back(std::make_unique<FrontProbe>(a, s.dx));
    std::ostringstream note;
    note << "column a = " << a << " m wide, 2a high, tank " << p.tankLength
         << " a long; T = t sqrt(2g/a), t = T * " << timeScale << " s";
    setup.notes.push_back(note.str());
    return setup;
}

} // namespace

bool frontAt(const std::vector<FrontSample>& series, double T, double& Z) {
    const auto hi = std::lower_bound(series.begin(), series.end(), T,
                                     [](const FrontSample& s, double t) { return s.T < t; });
    if (hi == series.begin() || hi == series.end()) return false;
    const auto lo = hi - 1;
    Z = lo->Z + (T - lo->T) / (hi->T - lo->T) * (hi->Z - lo->Z);
    return true;
}

const std::vector<FrontSample>& martinMoyceTable() {
    static const std::vector<FrontSample> table{{0.41, 1.11}, {0.84, 1.22}, {1.19, 1.44}, {1.43, 1.67},
                                                {1.63, 1.89}, {1.83, 2.11}, {1.98, 2.33}, {2.20, 2.56},
                                                {2.32, 2.78}, {2.51, 3.00}, {2.65, 3.22}, {2.83, 3.44},
                                                {2.98, 3.67}, {3.11, 3.89}, {3.33, 4.11}};
    return table;
}

FrontComparison compareWithMartinMoyce(const std::vector<FrontSample>& series) {
    FrontComparison c;
    double sum2 = 0.0, sumRel2 = 0.0;
    for (const FrontSample& e : martinMoyceTable()) {
        double Z;
        if (!frontAt(series, e.T, Z)) continue;
        sum2 += (Z - e.Z) * (Z - e.Z);
        sumRel2 += (Z - e.Z) * (Z - e.Z) / (e.Z * e.Z);
        ++c.points;
    }
    if (c.points > 0) {
        c.rmsError = std::sqrt(sum2 / c.points);
        c.rmsRelativeError = std::sqrt(sumRel2 / c.points);
    }
    c.frontSpeed = fittedSpeed(series, 1.43, 3.33);
    c.experimentSpeed = fittedSpeed(martinMoyceTable(), 1.43, 3.33);
    return c;
}

double rmsFrontDifference(const std::vector<FrontSample>& a, const std::vector<FrontSample>& b) {
    double sum2 = 0.0;
    int points = 0;
    for (const FrontSample& e : martinMoyceTable()) {
        double za, zb;
        if (!frontAt(a, e.T, za) || !frontAt(b, e.T, zb)) continue;
        sum2 += (za - zb) * (za - zb);
        ++points;
    }
    return points > 0 ? std::sqrt(sum2 / points) : std::nan("");
}

CaseInfo damBreakCase() {
    return {"dam_break", "Martin & Moyce (1952) water column of width a, height 2a, released against a wall",
            "particles across the column width a", makeDamBreak};
}

} // namespace sph::cases
