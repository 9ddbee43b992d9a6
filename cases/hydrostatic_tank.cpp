// The hydrostatic tank case: water at rest initialised with hydrostatic density.
#include "cases/hydrostatic_tank.hpp"

#include "cases/geometry.hpp"
#include "cases/registry.hpp"
#include "io/csv_writer.hpp"
#include "solver/simulation.hpp"

#include <cmath>
#include <memory>

namespace sph::cases {
namespace {

class PressureProfileProbe : public Probe {
  public:
    explicit PressureProfileProbe(HydrostaticTankParams p) : p_(p) {}
    void open(const std::filesystem::path& dir) override { path_ = dir / "pressure_profile.csv"; }
    void sample(const Simulation&) override {}
    void save(io::CheckpointWriter&) override {} // it samples nothing; finish() writes its file
    void resume(const std::filesystem::path& dir, io::CheckpointReader&) override { open(dir); }
    void finish(const Simulation& sim, std::ostream& summary) override {
        const ParticleSet& ps = sim.particles();
        const double rho0 = sim.settings().eos.rho0;
        const double g = -sim.settings().gravity.y();
        io::CsvWriter csv(path_, {"x", "y", "p", "p_exact", "error_over_rho0gH"});
        const double scale = rho0 * g * p_.depth;
        for (int a = 0; a < ps.size(); ++a) {
            if (!ps.isFluid(a)) continue;
            const double exact = rho0 * g * (p_.depth - ps.r[a].y());
            csv.writeRow({ps.r[a].x(), ps.r[a].y(), ps.p[a], exact, (ps.p[a] - exact) / scale});
        }
        const HydrostaticError e = hydrostaticPressureError(ps, p_, rho0, g, 2.0 * sim.kernel().h());
        summary << "hydrostatic pressure error / (rho0 g H) over " << e.samples << " interior particles: max "
                << e.maxError << ", RMS " << e.rmsError << "\n";
    }

  private:
    HydrostaticTankParams p_;
    std::filesystem::path path_;
};

CaseSetup makeHydrostaticTank(const RunOverrides& o) {
    HydrostaticTankParams p;
    p.resolution = resolvedResolution(o, p.resolution);
    CaseSetup setup;
    setup.name = "hydrostatic_tank";
    setup.resolution = p.resolution;
    SolverSettings& s = setup.settings;
    s.dx = p.depth / p.resolution;
    const double g = -s.gravity.y();
    setup.referenceSpeed = std::sqrt(g * p.depth);
    s.eos.c0 = p.c0Factor * setup.referenceSpeed;
    s.alpha = 0.1;
    const double dx = s.dx;
    p.length = snapToLattice(p.length, dx);
    p.wallHeight = snapToLattice(p.wallHeight, dx);
    const double margin = (kWallLayers + 2) * dx;
    s.domain = {Vec(-margin, -margin), Vec(p.length + margin, p.wallHeight + margin)};
    setup.endTime = p.endTime;
    setup.outputInterval = p.outputInterval;
    applyCommonOverrides(o, setup);

    const TaitEos eos = s.eos;
    auto rhoAt = [&](Real y) { return hydrostaticDensity(eos, g, p.depth, y); };
    addFluidBlock(setup.particles, Vec(0, 0), Vec(p.length, p.depth), dx, rhoAt);
    addTankWalls(setup.particles, Vec(0, 0), Vec(p.length, p.wallHeight), dx, rhoAt);
    setup.probes.push_back(std::make_unique<PressureProfileProbe>(p));
    setup.notes.push_back("tank " + std::to_string(p.length) + " m x " + std::to_string(p.wallHeight) +
                          " m, water depth H = " + std::to_string(p.depth) +
                          " m, hydrostatic initial density");
    return setup;
}

} // namespace

HydrostaticError hydrostaticPressureError(const ParticleSet& ps, const HydrostaticTankParams& p, double rho0,
                                          double g, double margin) {
    HydrostaticError e;
    double sum2 = 0.0;
    const double scale = rho0 * g * p.depth;
    for (int a = 0; a < ps.size(); ++a) {
        const Vec& x = ps.r[a];
        if (!ps.isFluid(a) || x.y() < margin || x.x() < margin || x.x() > p.length - margin) continue;
        const double err = std::abs(ps.p[a] - rho0 * g * (p.depth - x.y())) / scale;
        e.maxError = std::max(e.maxError, err);
        sum2 += err * err;
        ++e.samples;
    }
    e.rmsError = e.samples ? std::sqrt(sum2 / e.samples) : 0.0;
    return e;
}

CaseInfo hydrostaticTankCase() {
    return {"hydrostatic_tank", "still water in a 2 m x 1 m tank, depth 0.9 m (hydrostatic pressure check)",
            "particles across the water depth H", makeHydrostaticTank};
}

} // namespace sph::cases
