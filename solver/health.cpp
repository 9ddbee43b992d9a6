// Health checks of the particle state, and the words for what went wrong.
#include "solver/health.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

namespace sph {
namespace {

bool finite(const Vec& x) {
    return std::isfinite(x.x()) && std::isfinite(x.y());
}

bool inside(const neighbors::Box& box, const Vec& x) {
    return x.x() >= box.lo.x() && x.y() >= box.lo.y() && x.x() <= box.hi.x() && x.y() <= box.hi.y();
}

// The problem of particle a, if any (the first of the checks that fails).
HealthProblem problemOf(const ParticleSet& ps, const SolverSettings& s, const BodyInterior& body, Real t,
                        int a) {
    if (!finite(ps.r[a]) || !finite(ps.v[a]) || !std::isfinite(ps.rho[a]) || !std::isfinite(ps.p[a]))
        return HealthProblem::NonFinite;
    if (ps.isFluid(a)) {
        if (std::abs(ps.rho[a] / s.eos.rho0 - 1.0) > s.densityBand) return HealthProblem::DensityBand;
        if (body && body(ps.r[a], t)) return HealthProblem::FluidInBody;
    } else if (!inside(s.domain, ps.r[a])) {
        return HealthProblem::BoundaryEscaped;
    }
    return HealthProblem::None;
}

std::string nonFiniteField(const ParticleSet& ps, int a) {
    if (!finite(ps.r[a])) return "position";
    if (!finite(ps.v[a])) return "velocity";
    if (!std::isfinite(ps.rho[a])) return "density";
    return "pressure";
}

} // namespace

Real timeStepFloor(const SolverSettings& s) {
    return 1e-3 * s.cfl * s.h() / s.eos.c0;
}

HealthReport checkHealth(const ParticleSet& ps, const SolverSettings& s, Real dt, Real dtFloor,
                         const BodyInterior& body, Real t) {
    HealthReport h;
    const int n = ps.size();
    int worstId = INT_MAX;
    int outside = 0;
#pragma omp parallel for schedule(static) reduction(min : worstId) reduction(+ : outside)
    for (int a = 0; a < n; ++a) {
        if (problemOf(ps, s, body, t, a) != HealthProblem::None) worstId = std::min(worstId, ps.id[a]);
        outside += ps.isFluid(a) && !inside(s.domain, ps.r[a]);
    }
    h.fluidOutside = outside;
    if (worstId != INT_MAX) {
        int a = 0;
        while (ps.id[a] != worstId) ++a;
        h.problem = problemOf(ps, s, body, t, a);
        h.id = worstId;
        h.position = ps.r[a];
        if (h.problem == HealthProblem::NonFinite) {
            h.field = nonFiniteField(ps, a);
        } else if (h.problem == HealthProblem::DensityBand) {
            h.field = "density";
            h.value = ps.rho[a] / s.eos.rho0 - 1.0;
        } else {
            h.field = "position";
        }
        return h;
    }
    if (!std::isfinite(dt) || !(dt >= dtFloor)) {
        h.problem = HealthProblem::TimeStepFloor;
        h.field = "time step";
        h.value = dt;
    }
    return h;
}

std::string describe(const HealthReport& h, const SolverSettings& s, Real maxSpeed) {
    std::ostringstream out;
    out.precision(4);
    const auto where = [&] {
        std::ostringstream w;
        w.precision(4);
        w << " at particle " << h.id << " (x = " << h.position.x() << ", y = " << h.position.y() << " m)";
        return w.str();
    };
    // The dam break's limits (solver/README.md): 0.3 with the predictor-corrector, 0.8 with Verlet.
    const Real stableCfl = s.integrator == Integrator::Verlet ? 0.8 : 0.3;
    const bool cflHigh = s.cfl > stableCfl;
    // Weak compressibility needs c0 well above the flow speed (Mach < 0.1-0.2) and above the hydrostatic
    // speed sqrt(g H) of the domain's height.
    const Real height = s.domain.hi.y() - s.domain.lo.y();
    const bool c0Low = maxSpeed > 0.2 * s.eos.c0 || s.eos.c0 < 3.0 * std::sqrt(s.gravity.norm() * height);
    std::ostringstream cfl;
    cfl << "CFL too large (" << s.cfl << ", stable up to about " << stableCfl << ")";
    std::ostringstream speeds;
    speeds.precision(3);
    speeds << "max |v| = " << maxSpeed << " m/s, c0 = " << s.eos.c0 << " m/s";
    switch (h.problem) {
    case HealthProblem::None:
        return "healthy";
    case HealthProblem::NonFinite:
        out << "NaN or Inf in the " << h.field << where() << ": "
            << (cflHigh ? cfl.str() : "the state blew up (try a smaller --cfl or a larger --alpha)");
        break;
    case HealthProblem::DensityBand:
        out << "density deviation " << h.value << " exceeds the band +-" << s.densityBand << where() << ": "
            << (cflHigh ? cfl.str()
                : c0Low ? "c0 too low for this flow (" + speeds.str() + ")"
                        : "the pressure field blew up (try a smaller --cfl or a larger --alpha; " +
                              speeds.str() + ")");
        break;
    case HealthProblem::TimeStepFloor:
        out << "time step " << h.value << " s fell below the floor " << timeStepFloor(s)
            << " s: particles collide or forces blow up (try a larger --alpha or a smaller --cfl; "
            << speeds.str() << ")";
        break;
    case HealthProblem::FluidInBody:
        out << "a fluid particle got inside the body" << where()
            << ": the body's boundary particles did not hold it off (too coarse a resolution for the flow "
               "at the bow, or too large a --cfl)";
        break;
    case HealthProblem::BoundaryEscaped:
        out << "a wall or body particle left the domain" << where()
            << ": the body's motion carries it out of the tank (end time too long for the tank?)";
        break;
    }
    return out.str();
}

} // namespace sph
