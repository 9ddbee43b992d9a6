// The transom stern cases: the body's particles, the two tanks, output fields and presets (the layout:
// transom_layout.cpp).
#include "cases/transom/transom.hpp"

#include "cases/geometry.hpp"
#include "cases/registry.hpp"
#include "cases/transom/transom_probe.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sph::cases {
namespace {

constexpr double kPaperParticles = 480000.0; // the paper's particle count (its section 6)
const char* const kGenericName = "transom";  // the one transom case that takes --froude

// The body: kWallLayers layers of particles parallel to the sloped bow (the outer layer dx/2 inside
// it), layer k running from the bottom's lattice row k (y = -T + (k + 1/2) dx) to the vertical face's
// outer column (x = bow - dx/2) at a spacing of about dx (the outer one on up that column to the deck
// where the slope ends above the water, the ramp bow), so that the bow's surface, the knuckle where
// it meets the bottom and the stem where it meets the vertical face are as solid as a flat wall; the
// rest of the outline filled on the dx lattice, except the lattice points closer than 3/4 dx to a
// layer particle (and a hole that this leaves on the vertical face at some resolutions filled). A
// hull that slides (p.hullSlides) gives each particle the tangent of the outline's side nearest it.
void addTransomBody(ParticleSet& out, const TransomParams& p, const TransomLayout& L, ParticleType type,
                    const std::function<Real(Real)>& rhoAt) {
    const double T = L.T;
    const double dx = L.dx;
    const Vec knuckle(L.transomStart + (p.bodyLength - p.bowLength) * T, -T); // where the bottom turns up
    const Vec slope(p.bowLength * T, (1.0 + p.bowTop) * T);
    const Vec tangent = slope.normalized();
    const Vec inward(-tangent.y(), tangent.x()); // into the body
    auto inside = [&](const Vec& r) { return insideTransomBody(p, T, r.x() - L.transomStart, r.y(), 0.0); };
    const double faceX = L.transomStart + p.bodyLength * T - 0.5 * dx;
    std::vector<Vec> layers;
    for (int k = 0; k < kWallLayers; ++k) {
        const Vec start = knuckle + (k + 0.5) * dx * inward;
        // The bottom end: row k's last lattice point before the layer crosses that row, so that the
        // layer continues the bottom's row without a notch at the knuckle.
        const double rowY = knuckle.y() + (k + 0.5) * dx;
        const double crossX = start.x() + (rowY - start.y()) / tangent.y() * tangent.x() - L.transomStart;
        const Vec anchor(L.transomStart + (std::floor(crossX / dx - 0.5) + 0.5) * dx, rowY);
        const double sBottom = (anchor - start).dot(tangent);
        const double sTop = (faceX - start.x()) / tangent.x(); // the top end, on the outer column
        const int intervals = std::max(1, static_cast<int>(std::lround((sTop - sBottom) / dx)));
        layers.push_back(anchor);
        for (int i = 1; i <= intervals; ++i) {
            const Vec r = start + (sBottom + (sTop - sBottom) * i / intervals) * tangent;
            if (inside(r)) layers.push_back(r);
        }
        // The vertical face above a slope that ends above the water (the ramp bow): the outer layer goes
        // on up its outer column to the deck at a spacing of about dx, so that the face is as solid as
        // the slope whatever the body's length in dx (where it is not whole, no lattice column lies on
        // the face). The stem bow keeps the lattice there (and the hole's fix below).
        if (k == 0 && p.bowTop > 0.0) {
            const Vec stem = start + sTop * tangent;
            const double top = p.freeboard * T - 0.5 * dx;
            const int up = static_cast<int>(std::lround((top - stem.y()) / dx));
            for (int i = 1; i <= up; ++i) layers.emplace_back(faceX, stem.y() + (top - stem.y()) * i / up);
        }
    }
    ParticleSet lattice;
    addBoundaryBlock(lattice, Vec(L.transomStart, -T),
                     Vec(L.transomStart + p.bodyLength * T, p.freeboard * T), dx, type, rhoAt);
    std::vector<Vec> body = layers;
    for (const Vec& r : lattice.r) {
        if (!inside(r)) continue;
        bool clear = true;
        for (const Vec& q : layers) clear = clear && (r - q).squaredNorm() >= 0.5625 * dx * dx;
        if (clear) body.push_back(r);
    }
    // The layers end on the vertical face's outer column below a lattice row that they cleared (or
    // beside the lattice's last column, dx/2 or less from the face, where the body is not a whole
    // number of dx long): where that leaves more than 1.2 dx up to the next particle within dx/2 of
    // the column (1.53 dx at T/dx = 2.5, 1.26 dx at the paper's 10.77), one particle on the column
    // halfway closes the hole.
    double layersTop = -1e300;
    for (const Vec& q : layers)
        if (std::abs(q.x() - faceX) < 1e-9 * dx) layersTop = std::max(layersTop, q.y());
    double nextAbove = 1e300;
    for (const Vec& r : body)
        if (std::abs(r.x() - faceX) <= 0.5 * dx && r.y() > layersTop) nextAbove = std::min(nextAbove, r.y());
    if (nextAbove < 1e300 && nextAbove - layersTop > 1.2 * dx)
        body.emplace_back(faceX, 0.5 * (layersTop + nextAbove));
    const int first = out.size();
    if (p.hullSlides) out.slip.resize(first);
    for (const Vec& r : body) out.add(r, Vec::Zero(), rhoAt(r.y()), rhoAt(r.y()) * dx * dx, type);
    if (!p.hullSlides) return;
    for (int a = first; a < out.size(); ++a) {
        const Vec t = transomHullTangent(p, T, out.r[a].x() - L.transomStart, out.r[a].y());
        out.slip[a] = {static_cast<float>(t.x()), static_cast<float>(t.y())};
    }
}

// The towed tank: still water from x = 0 to the far wall, the body in it, the tank's walls; the body
// (type Body) towed with the ramp.
void addTowedTank(CaseSetup& setup, const TransomParams& p, const TransomLayout& L, double wallTop,
                  const std::function<Real(Real)>& rhoAt) {
    addLatticeParticles(setup.particles, Vec(0, -L.depth), Vec(L.tankLength, 0), L.dx, rhoAt,
                        [&](const Vec& r) -> std::optional<ParticleType> {
                            if (insideTransomBody(p, L.T, r.x() - L.transomStart, r.y(), -0.25 * L.dx))
                                return std::nullopt;
                            return ParticleType::Fluid;
                        });
    addTransomBody(setup.particles, p, L, ParticleType::Body, rhoAt);
    addTankWalls(setup.particles, Vec(0, -L.depth), Vec(L.tankLength, wallTop), L.dx, rhoAt);
    setup.motion = PrescribedMotion{[L](Real t) { return Vec(L.bodySpeed(t), 0.0); }};
}

// The open channel: the water from the outflow buffer to the inflow buffer, the body (type Wall) at
// rest in it, the bottom a belt (type Body) that runs with the stream, -bodySpeed(t) (open_channel.hpp),
// and slides (p.floorSlides: its particles' tangent along the stream, solver/wall_slip.hpp).
void addOpenChannel(CaseSetup& setup, const TransomParams& p, const TransomLayout& L,
                    const std::function<Real(Real)>& rhoAt) {
    const double W = L.bufferWidth;
    addLatticeParticles(setup.particles, Vec(-W, -L.depth), Vec(L.tankLength + W, 0), L.dx, rhoAt,
                        [&](const Vec& r) -> std::optional<ParticleType> {
                            if (insideTransomBody(p, L.T, r.x() - L.transomStart, r.y(), -0.25 * L.dx))
                                return std::nullopt;
                            const bool buffer = r.x() < 0.0 || r.x() > L.tankLength;
                            return buffer ? ParticleType::Buffer : ParticleType::Fluid;
                        });
    addTransomBody(setup.particles, p, L, ParticleType::Wall, rhoAt);
    const double beltStart = -W - kWallLayers * L.dx;
    const double beltLength = L.tankLength + 2.0 * (W + kWallLayers * L.dx);
    const int beltFirst = setup.particles.size();
    addBoundaryBlock(setup.particles, Vec(beltStart, -L.depth - kWallLayers * L.dx),
                     Vec(beltStart + beltLength, -L.depth), L.dx, ParticleType::Body, rhoAt);
    if (p.floorSlides) {
        setup.particles.slip.resize(setup.particles.size());
        for (int a = beltFirst; a < setup.particles.size(); ++a) setup.particles.slip[a] = {1.0f, 0.0f};
    }
    OpenChannel c;
    c.stream = PrescribedMotion{[L](Real t) { return Vec(-L.bodySpeed(t), 0.0); }};
    c.inflowX = L.tankLength;
    c.outflowX = 0.0;
    c.bufferWidth = W;
    c.dampingEnd = L.dampingEnd;
    // The deviation from the stream falls by e^-5 across the zone: the rate's integral over the
    // stream's passage, rate L / (3 U), is 5.
    c.dampingRate = 15.0 * L.U / L.dampingEnd;
    c.beltStart = beltStart;
    c.beltLength = beltLength;
    c.depth = L.depth;
    c.gravity = L.g;
    c.dx = L.dx;
    // The inflow lets out the long wave the body's drag sends upstream, answering the level over one
    // depth of water downstream of it (long waves are many depths long).
    c.inflowZone = L.depth;
    if (p.holdStream) {
        // The water the probe measures ahead of the bow (transom_probe.hpp), from the ramp's end on.
        const double bow = L.transomStart + p.bodyLength * L.T;
        c.hold.speed = L.U;
        c.hold.from = bow + TransomProbe::kUpstreamFrom * L.T;
        c.hold.to = std::min(bow + TransomProbe::kUpstreamTo * L.T,
                             L.tankLength - TransomProbe::kUpstreamWallGap * L.T);
        c.hold.timeConstant = p.holdTime * L.T / L.U;
        c.hold.start = L.rampTime;
    }
    setup.channel = c; // it runs the belt too
    // The speed in the tank's frame, for the render (the simulation's velocities are the body's frame's).
    setup.extraFields.push_back({"TankSpeed", [L](const ParticleSet& ps, double t, float* out) {
                                     const Vec frame(L.frameSpeed(t), 0.0);
                                     for (int a = 0; a < ps.size(); ++a)
                                         out[a] = static_cast<float>((ps.v[a] + frame).norm());
                                 }});
}

} // namespace

CaseSetup makeTransomSetup(TransomParams p, const RunOverrides& o, const std::string& name) {
    p.froude = checkedOption(o.froude, "--froude", 0.5, 6.0, p.froude);
    if (o.bow) p.bow = *o.bow;
    shapeBow(p);
    if (o.tank) setTank(p, *o.tank);
    if (o.draft) {
        if (!std::isfinite(*o.draft) || *o.draft <= 0.0 || *o.draft > 100.0)
            throw std::invalid_argument("--draft must be in (0, 100] m, got " + shortNumber(*o.draft));
        p.draft = *o.draft;
    }
    p.rampTime = checkedOption(o.ramp, "--ramp", 0.0, 200.0, p.rampTime, "T/U");
    p.windowLengths = checkedOption(o.window, "--window", 0.25, 20.0, windowLengthsOf(p), "lambda0");
    p.developLengths = checkedOption(o.develop, "--develop", 0.5, 40.0, p.developLengths, "lambda0");
    p.depthOverLambda0 = checkedOption(o.depth, "--depth", 0.1, 3.0, p.depthOverLambda0, "lambda0");
    if (o.startGap && p.tank == Tank::Channel)
        throw std::invalid_argument(
            "--start-gap applies to the towed tank (the channel places its body itself)");
    p.startGap = checkedOption(o.startGap, "--start-gap", 0.05, 10.0, p.startGap, "lambda0");
    if (o.holdStream && p.tank != Tank::Channel)
        throw std::invalid_argument("--hold-stream applies to the open channel (the towed body's speed is "
                                    "prescribed)");
    if (o.holdStream) p.holdStream = *o.holdStream;
    if (o.floorSlides && p.tank != Tank::Channel)
        throw std::invalid_argument("--floor applies to the open channel (the towed tank's floor is a wall "
                                    "at rest)");
    if (o.aheadGap && p.tank == Tank::Channel)
        throw std::invalid_argument("--ahead-gap applies to the towed tank (the channel's inflow is "
                                    "a fixed distance ahead of the bow)");
    p.aheadGap = checkedOption(o.aheadGap, "--ahead-gap", 0.0, 20.0, p.aheadGap, "lambda0");
    // The paper's dx is that of its 480,000 particles in the towed tank of its size (lambda0 / 3 deep, 6
    // lambda0 of travel and a window of 3 lambda0 below Fn_T 2.25 and 2 from it, half a lambda0 ahead of
    // the bow at the end; about the paper's 260 T x 20 T at Fn_T = 2.5), in any tank, at any travel and
    // window: T/dx 14.8 at Fn_T 2, 10.1 at 2.5 (the window of 4 lambda0 from 2.25, session 34's default,
    // had coarsened it to 9.1 there until session 35).
    TransomParams towed = p;
    towed.tank = Tank::Towed;
    towed.depthOverLambda0 = 1.0 / 3.0;
    towed.developLengths = 6.0;
    towed.aheadGap = 0.5;
    towed.windowLengths = p.froude < kLongWindowFroude ? 3.0 : 2.0;
    p.resolution = o.paperResolution ? std::sqrt(kPaperParticles / transomFluidArea(towed))
                                     : resolvedResolution(o, p.resolution);
    const TransomLayout L = transomLayout(p);

    CaseSetup setup;
    setup.name = name;
    setup.resolution = p.resolution;
    SolverSettings& s = setup.settings;
    s.dx = L.dx;
    setup.referenceSpeed = L.U;
    const double c0Factor = soundSpeedFactorOf(p);
    s.eos.c0 = c0Factor * L.U;
    const double atC0 = p.c0Factor / c0Factor; // alpha and shifting are given at p.c0Factor U
    // The paper leaves alpha free; its scheme here keeps the common 0.02 for waves (VALIDATION.md
    // section 4), the default here until 2026-12-17.
    s.alpha = o.scheme == Scheme::Paper ? 0.02 : p.alpha * atC0;
    const double wallTop = (p.freeboard + 1.0) * L.T;
    const double margin = (kWallLayers + 2) * L.dx + 2.0 * L.bufferWidth; // the channel's buffers and belt
    s.domain = {Vec(-margin, -L.depth - margin), Vec(L.tankLength + margin, wallTop + 3.0 * L.T)};
    setup.endTime = L.endTime;
    setup.outputInterval = p.outputInterval * L.T / L.U;
    // Walls and body hold suction (pressure extrapolated from the fluid, Adami et al. 2012, not floored),
    // so the water can stay on the body's flat bottom and the Fn_T = 2 transom is partly wet, and
    // Monaghan's repulsion keeps the fluid out of the body, which the suction alone let in (with the
    // dynamic boundary both transoms were dry, and at the paper's resolution fluid got in at the bow's
    // stem; README.md here, "The walls").
    s.boundary = BoundaryModel::PressureExtrapolation;
    s.boundaryDensityFloor = false;
    // Only at or below the still level: above it a splash on the bow's stem or ramp is at the air's
    // pressure, and walls that held its tension held it on the face, pulling the body forward
    // (README.md here, "The walls' suction above the water").
    s.wallSuctionTop = 0.0;
    s.wallRepulsion = p.wallRepulsion * L.g * L.T;
    // Particle shifting keeps the water under the flat bottom from tearing where it is in tension (the
    // tensile instability), and only there: below rho0 g T, so that it carries no water ahead of the
    // bow's stagnation zone (README.md here, "Shifting only where the water is near tension"); free-slip
    // walls keep the bottom's artificial boundary layer (as thick as the draft at Re_eff of about 100)
    // from slowing the water that leaves the transom; alpha 0.01 makes the transom drier at Fn_T = 2.5
    // than at 2 and keeps the wave inside its bounds (README.md here, "The water under the body").
    // --scheme paper restores the paper's model.
    s.shifting = p.shifting * atC0;
    s.shiftingMaxPressure = p.shiftingMaxPressure * s.eos.rho0 * L.g * L.T;
    s.boundaryViscosity = p.boundaryViscosity;
    s.measureForceOn = L.hullType(); // the drag
    applyCommonOverrides(o, setup);
    if (setup.scheme == Scheme::Paper) { // the paper's walls: plain particles
        p.floorSlides = false;
        p.hullSlides = false;
    }
    if (o.floorSlides) p.floorSlides = *o.floorSlides;
    if (o.hullSlides) p.hullSlides = *o.hullSlides;

    const TaitEos eos = s.eos;
    const double g = L.g;
    auto rhoAt = [&](Real y) { return hydrostaticDensity(eos, g, 0.0, y); };
    if (L.channel)
        addOpenChannel(setup, p, L, rhoAt);
    else
        addTowedTank(setup, p, L, wallTop, rhoAt);
    setup.outputFields = {io::OutputField::Velocity, io::OutputField::Pressure, io::OutputField::Type};
    setup.extraFields.push_back({"Xi", [L](const ParticleSet& ps, double t, float* out) {
                                     const double xt = L.transomX(t);
                                     for (int a = 0; a < ps.size(); ++a)
                                         out[a] = static_cast<float>(xt - ps.r[a].x());
                                 }});
    setup.probes.push_back(std::make_unique<TransomProbe>(p, L, s.h()));
    // Fluid deep inside the body stops the run (the probe's rule, checked every step).
    setup.bodyInterior = [p, L](const Vec& r, Real t) { return deepInsideTransomBody(p, L, r, t); };
    if (name == kGenericName) setup.configKeys.emplace_back("froude", p.froude);
    setup.configKeys.emplace_back("draft", p.draft);
    setup.configKeys.emplace_back("ramp", p.rampTime);
    setup.configKeys.emplace_back("window", p.windowLengths);
    setup.configKeys.emplace_back("develop", p.developLengths);
    setup.configKeys.emplace_back("depth", p.depthOverLambda0);
    if (p.tank == Tank::Towed) {
        setup.configKeys.emplace_back("start-gap", p.startGap);
        setup.configKeys.emplace_back("ahead-gap", p.aheadGap);
    }
    setup.configWords.emplace_back("tank", toString(p.tank));
    if (p.tank == Tank::Channel) {
        setup.configWords.emplace_back("hold-stream", p.holdStream ? "on" : "off");
        setup.configWords.emplace_back("floor", p.floorSlides ? "slides" : "grips");
    }
    setup.configWords.emplace_back("hull", p.hullSlides ? "slides" : "grips");
    setup.configWords.emplace_back("bow", toString(p.bow));

    std::ostringstream note;
    note << std::setprecision(4) << "Fn_T = " << p.froude << ", T = " << L.T << " m, U = " << L.U
         << " m/s, lambda0 = " << L.lambda0 / L.T << " T, finite-depth lambda = " << L.lambdaDepth / L.lambda0
         << " lambda0; body " << p.bodyLength << " T long, " << toString(p.bow)
         << " bow (its bottom sloping up at 1:" << p.bowLength / (1.0 + p.bowTop) << " over the last "
         << p.bowLength << " T to "
         << (p.bowTop > 0.0 ? shortNumber(p.bowTop) + " T above the water" : std::string("the waterline"))
         << "), freeboard " << p.freeboard << " T; " << (L.channel ? "open channel " : "towing tank ")
         << L.tankLength / L.T << " T x depth " << L.depth / L.T << " T; ramp " << p.rampTime
         << " T/U; window " << L.windowStart << "-" << L.endTime << " s";
    if (L.channel && p.holdStream)
        note << "; the stream's speed held from " << L.rampTime << " s so that the water "
             << TransomProbe::kUpstreamFrom << "-" << TransomProbe::kUpstreamTo
             << " T ahead of the bow passes "
             << "the body at U (time constant " << p.holdTime << " T/U)";
    if (!L.channel)
        note << "; the surge's echo from the far wall " << TransomLayout::kEchoAhead
             << " T ahead of the bow at " << L.echoTime << " s"
             << (L.echoTime < L.endTime ? " (before the run's end)" : "");
    note << "; effective Reynolds number U T / nu = "
         << effectiveReynoldsNumber(L.U, L.T, s.h(), s.alpha, s.eos.c0);
    setup.notes.push_back(note.str());
    return setup;
}

namespace {

CaseInfo transomInfo(const std::string& name, const std::string& description, double froude) {
    CaseInfo info{name, description, "particles across the draft T, or 'paper' (the paper's dx, about T/10)",
                  [name, froude](const RunOverrides& o) {
                      TransomParams p;
                      p.froude = froude;
                      return makeTransomSetup(p, o, name);
                  }};
    info.coarseResolution = 2.0;
    info.takesFroude = name == kGenericName;
    info.takesDraft = true;
    info.takesRamp = true;
    info.takesWindow = true;
    info.hasPaperResolution = true;
    return info;
}

} // namespace

CaseInfo transomCase() {
    return transomInfo(kGenericName,
                       "rectangular body of draft T towed at Fn_T = U/sqrt(gT) (--froude, default 2.5)", 2.5);
}
CaseInfo transomFn2Case() {
    return transomInfo("transom_fn2", "transom stern at Fn_T = 2: large fluctuations, partly ventilated",
                       2.0);
}
CaseInfo transomFn25Case() {
    return transomInfo("transom_fn2.5", "transom stern at Fn_T = 2.5: ventilated, breaking first crest", 2.5);
}

} // namespace sph::cases
