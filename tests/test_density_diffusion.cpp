// Unit tests of the density diffusion term (solver/density_diffusion.hpp): its rate is delta h c0 times
// the Laplacian of the density, it leaves a hydrostatic column alone where the plain form does not, it
// skips wall pairs, and the pairs add up to no net change of sum m rho.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sph;
using namespace sph::test;

namespace {

constexpr Real kDx = 0.01;
constexpr Real kDelta = 0.1;

SolverSettings diffusionSettings() {
    SolverSettings s = freeSettings(kDx);
    s.densityDiffusion = kDelta;
    s.eps = 0.0;
    s.filterInterval = 0;
    return s;
}

// The particles after one rates pass (every velocity zero: continuity, momentum and XSPH add nothing to
// the density rate, so drhodt is the diffusion alone).
ParticleSet ratesOf(const ParticleSet& ps, const SolverSettings& s) {
    Simulation sim(ps, s);
    sim.evaluateRates(0.0);
    return sim.particles();
}

// Whether p is farther than the kernel's support (2h) plus one spacing from every edge of the n x n
// lattice centred on the origin.
bool inBulk(const Vec& p, int n, Real h) {
    const Real edge = 0.5 * (n - 1) * kDx - 2.0 * h - kDx;
    return std::abs(p.x()) < edge && std::abs(p.y()) < edge;
}

} // namespace

// rho = rho0 (1 + e sin k x) on a lattice at rest: the rate is delta h c0 d2 rho / dx2 =
// -delta h c0 k^2 e rho0 sin k x. The tolerance, 1.5% of the amplitude, is the Laplacian's discretisation
// error on the lattice: the kernel's lattice sum (div r = 2.02 against the continuum's 2, 1%) and the
// truncation of order (k h)^2 / 12 (0.35% at a wavelength of 40 dx).
TEST(DensityDiffusion, RateIsDeltaHC0TimesTheLaplacianOfTheDensity) {
    const int n = 61;
    const Real rho0 = 1000.0, e = 1e-3, k = 2.0 * M_PI / (40.0 * kDx);
    ParticleSet ps = lattice(n, kDx, rho0);
    for (int i = 0; i < ps.size(); ++i) ps.rho[i] = rho0 * (1.0 + e * std::sin(k * ps.r[i].x()));
    const SolverSettings s = diffusionSettings();
    const ParticleSet out = ratesOf(ps, s);
    const Real amplitude = kDelta * s.h() * s.eos.c0 * k * k * e * rho0;
    int checked = 0;
    Real worst = 0.0;
    for (int i = 0; i < out.size(); ++i) {
        if (!inBulk(out.r[i], n, s.h())) continue;
        const Real expected = -amplitude * std::sin(k * out.r[i].x());
        worst = std::max(worst, std::abs(out.drhodt[i] - expected) / amplitude);
        ++checked;
    }
    EXPECT_GT(checked, 1000);
    EXPECT_LT(worst, 0.015);
}

// A column of still water in gravity, its density the Tait equation's of the hydrostatic pressure. Near
// its free surface (the top rows, where the kernel is cut) the plain Laplacian of the density is far from
// zero (about 57 kg/m^3/s here). The hydrostatic-consistent form takes the linear hydrostatic part out, and
// what remains is delta h c0 times the true Laplacian of the Tait density, its curvature
// rho'' = rho0 (1/gamma)(1/gamma - 1)(rho0 g / B)^2 at the surface (-0.094 kg/m^3/s): within 10% of it (the
// lattice's 1% and the cut kernel's one-sided sum over a curvature that changes by 5% over the column).
TEST(DensityDiffusion, LeavesTheHydrostaticDensityAlone) {
    const int n = 31;
    ParticleSet ps = lattice(n, kDx, 1000.0);
    SolverSettings s = diffusionSettings();
    s.gravity = Vec(0.0, -9.81);
    const Real top = 0.5 * (n - 1) * kDx + 0.5 * kDx;
    for (int i = 0; i < ps.size(); ++i) ps.rho[i] = s.eos.density(s.eos.rho0 * 9.81 * (top - ps.r[i].y()));
    const ParticleSet consistent = ratesOf(ps, s);
    SolverSettings plainSettings = s;
    plainSettings.gravity = Vec::Zero(); // the same densities, nothing subtracted: the plain form
    const ParticleSet plain = ratesOf(ps, plainSettings);
    const Real g = s.eos.gamma, slope = s.eos.rho0 * 9.81 / s.eos.stiffness();
    const Real curvatureRate = kDelta * s.h() * s.eos.c0 * s.eos.rho0 / g * (1.0 / g - 1.0) * slope * slope;
    int checked = 0;
    Real worstConsistent = 0.0, plainAtSurface = 0.0;
    for (int i = 0; i < consistent.size(); ++i) {
        const Vec& p = consistent.r[i];
        if (std::abs(p.x()) > 0.5 * (n - 1) * kDx - 2.0 * s.h() - kDx) continue; // away from the sides
        if (p.y() < top - 2.0 * s.h()) continue;                                 // the top rows
        worstConsistent = std::max(worstConsistent, std::abs(consistent.drhodt[i] - curvatureRate));
        plainAtSurface = std::max(plainAtSurface, std::abs(plain.drhodt[i]));
        ++checked;
    }
    EXPECT_GT(checked, 20);
    EXPECT_GT(plainAtSurface, 100.0 * std::abs(curvatureRate));
    EXPECT_LT(worstConsistent, 0.1 * std::abs(curvatureRate));
}

// A wall particle's density is its own: no diffusion between fluid and wall (Fourtakas et al. 2019), so a
// density step between a fluid lattice and a wall row gives no rate on either side.
TEST(DensityDiffusion, LeavesWallPairsAlone) {
    const int n = 15;
    ParticleSet ps = lattice(n, kDx, 1000.0);
    for (int i = 0; i < ps.size(); ++i)
        if (ps.r[i].y() < -0.5 * (n - 1) * kDx + 0.5 * kDx) {
            ps.type[i] = ParticleType::Wall;
            ps.rho[i] = 1010.0;
        }
    const ParticleSet out = ratesOf(ps, diffusionSettings());
    for (int i = 0; i < out.size(); ++i) EXPECT_EQ(out.drhodt[i], 0.0) << "particle " << out.id[i];
}

// Each pair adds m_b f to a and -m_a f to b: sum m drho / dt is zero to round-off on a jittered lattice
// of random densities, against the sum of the magnitudes.
TEST(DensityDiffusion, PairsAddUpToNothing) {
    ParticleSet ps = lattice(21, kDx, 1000.0, 0.2, 7);
    randomizeVelocityAndDensity(ps, 5.0, 3);
    for (int i = 0; i < ps.size(); ++i) ps.v[i] = Vec::Zero();
    const ParticleSet out = ratesOf(ps, diffusionSettings());
    Real sum = 0.0, magnitude = 0.0;
    for (int i = 0; i < out.size(); ++i) {
        sum += out.m[i] * out.drhodt[i];
        magnitude += std::abs(out.m[i] * out.drhodt[i]);
    }
    EXPECT_GT(magnitude, 0.0);
    EXPECT_LT(std::abs(sum), 1e-12 * magnitude);
}
