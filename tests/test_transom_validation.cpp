// Long validation of the transom stern against physical bounds (VALIDATION.md section 3), at the
// default T/dx = 3 (label validation_long, not in the suite): Fn_T = 2 and 2.5 run side by side, one
// thread each (about 13 minutes on 2 cores, session 42: 759 s); Fn_T = 3 (about 13 minutes); and at
// T/dx = 6 the wet transom at Fn_T = 1.0 and the order against 1.5 (about 6 minutes), and the order of
// 1.5 and 2.5 in the held channel (about 38 minutes).
#include "transom_validation.hpp"

#include <thread>
#include <utility>

using namespace sph;
using namespace sph::cases;
using sph::test::TransomRun;

namespace {

// Particles per draft of the validation runs (the case's default).
constexpr double kResolution = 3.0;

// The two runs side by side, one thread each.
template <class First, class Second>
std::pair<TransomRun, TransomRun> sideBySide(First first, Second second) {
    TransomRun a, b;
    std::thread ta([&] { a = first(); });
    std::thread tb([&] { b = second(); });
    ta.join();
    tb.join();
    return {a, b};
}

} // namespace

// The bounds of tests/transom_validation.hpp at both Froude numbers, the transom drier at Fn_T = 2.5
// than at 2, and the Froude number the body meets. Its runs are the default runs of README.md (bitwise:
// the same particles at any thread count). With the sliding walls keeping the pressure along them
// (session 40) they fail the order (dry 96.7% at Fn_T 2 against 90.8%; run in session 42, 759 s) and
// pass every other check: at T/dx 3 the face holds no water of its own and realisations move the dry
// fraction by 87-97% at both, so this dx does not decide the order, and the check stays until the
// default's resolution does (cases/transom/README.md, "What stays wrong"). With the floor sliding as session
// 37 made it they passed every check (2026-12-25, 680 s: met 1.97 and 2.45, dry 86.0% against 93.6%). With
// the floor gripping (session 36) they passed the bottom's check, every bound and both Froude numbers (1.94
// and 2.39) and failed the order (dry 96.7% at Fn_T 2 against 93.3% at 2.5: at T/dx 3 the face holds no water
// of its own and realisations move it by 87-97% at both, README.md); with the hull sliding too
// (--hull slides, session 38, not the default) a1/T at 2.5 is 2.13, above its bound, and both faces
// are dry (100% and 99.7%). lambda0 / 2 deep (session 35) the order held (86.7% against 90.4%) and Fn_T
// 2.5's Froude number failed (2.35, the level 0.135 T); 0.4 lambda0 deep (session 34) both Froude numbers
// failed (1.87, 2.27).
TEST(TransomValidation, Froude2And25AgainstPhysicalBounds) {
    const auto [fn2, fn25] = sideBySide([] { return sph::test::runTransom(2.0, kResolution); },
                                        [] { return sph::test::runTransom(2.5, kResolution); });
    sph::test::expectWithinPhysicalBounds(fn2);
    sph::test::expectWithinPhysicalBounds(fn25);
    sph::test::expectWaterOnTheBottom(fn2, true);
    sph::test::expectWaterOnTheBottom(fn25, true);
    EXPECT_GT(fn25.results.dryFraction, fn2.results.dryFraction);
    sph::test::expectTheBodyMeetsItsFroudeNumber(fn2, 2.0);
    sph::test::expectTheBodyMeetsItsFroudeNumber(fn25, 2.5);
}

// VALIDATION.md section 5, high Froude number: Fn_T = 3 at T/dx = 3 with 4 lambda0 of travel after the
// ramp, which section 3.1 asks for to measure the first two crests (a wake of about 2 lambda0; with
// 2 lambda0 of travel the second crest, at 1.2 lambda0, lay at the edge of the developed wake, and
// lambda/lambda0 came out 0.80 with the dynamic boundary and 0.72 with the suction walls), and half a
// lambda0 of window: it must run (the health monitor stops it if a fluid particle gets inside the
// body), lose no boundary particle, and keep lambda/lambda0 within [0.75, 1.05] (section 3).
TEST(TransomValidation, HighFroude3) {
    TransomParams p;
    p.froude = 3.0;
    p.resolution = kResolution;
    p.developLengths = 4.0;
    p.windowLengths = 0.5;
    const TransomRun run = sph::test::runTransom(p, "transom_validation_fn3", 2);
    std::cout << run.log;
    ASSERT_TRUE(run.stopped.empty()) << run.stopped;
    EXPECT_EQ(run.results.boundaryLost, 0);
    EXPECT_EQ(run.results.maxFluidInBody, 0);
    EXPECT_GE(run.results.lambdaOverLambda0, 0.75);
    EXPECT_LE(run.results.lambdaOverLambda0, 1.05);
}

// The ventilation regime's order is not checked at the default T/dx = 3 (until 2026-12-20 Fn_T 1.75
// against 3, the regime map's runs): at T/dx = 3 no face holds water of its own once the wake has
// developed, and the suite's analogue (1.5 against 2.25) flipped under a perturbation of c0 by 1e-7
// (tests/README.md); with the ramp bow 1.75 reads a half of 100% dry. The order is checked where the face
// can hold water: below at T/dx = 6, and in the suite at 4.5
// (TransomWetToDryAtFourAndAHalfParticlesPerDraft).

// The wet transom and the regime's order where the model can hold water on the face (issue 19;
// cases/transom/README.md, "The wet transom needs the resolution"): at T/dx = 3 the face holds none at
// any Froude number once the wake has developed; at T/dx = 6 it is wet at Fn_T = 1.0. The ramp bow (no
// cavities), a ramp of 20 T/U, 4 lambda0 of travel before the window, water about 5 T deep; Fn_T = 1.0
// (window 6 lambda0) and 1.5 (window 4 lambda0) side by side, one thread each, about 10 minutes
// (2026-12-18: dry 0% (halves 0, 0) and 93.8% (98, 89), 551 s).
// Bounds: the transom wet at Fn_T = 1.0 at least half the time (the LES of Peltonen et al. 2021 is wet
// at 1.75, and steady dry-transom flow exists only above about 2.2, Vanden-Broeck 1980: a transom at 1.0
// is wet), and drier at 1.5 than at 1.0 beyond the window's error (the regime's order, the same
// sources).
TEST(TransomValidation, WetTransomAndRegimeOrderAtSixParticlesPerDraft) {
    const double startGap = TransomParams{}.startGap; // lambda0/4
    const auto [wet, drier] = sideBySide(
        [&] { return sph::test::runWetTransomPoint(1.0, 6.0, 0.8, 6.0, startGap); },
        [&] {
            return sph::test::runWetTransomPoint(1.5, 6.0, 1.0 / 3.0, 4.0, startGap); // the study's depth
        });
    ASSERT_TRUE(wet.stopped.empty()) << wet.stopped;
    EXPECT_LT(wet.results.dryFraction, 0.5);
    sph::test::expectDrierBeyondTheWindowsError(wet, drier);
}

// The regime's order in the default tank, the held channel, at T/dx = 6 in the regime map's layout (2
// lambda0 of travel before a window of 1 lambda0; cases/transom/README.md, "The ventilation regime"):
// Fn_T = 1.5 against 2.5, side by side, one thread each, about 38 minutes (2.5's run). Its runs take the
// map's options (session 42, the default: dry 35.7% (halves 21.4%, 50.0%) and 100% (100%, 100%), 2,293
// s; the map of session 33: dry 68% (halves 50%, 86%) and 100% (100%, 100%); session 27's
// code: 39% (7%, 71%) and 100%, and the test passed in 43 minutes; lambda0 / 2 deep, session 35: 46%
// (29%, 64%) and 100%, 29 minutes). Bound: drier at 2.5 beyond the
// window's error (Peltonen et al. 2021: wet at 1.75, critical at 2.66; Vanden-Broeck 1980: steady
// dry-transom flow only above about 2.2); the model's 1.5 is dry a good part of the time where the LES's
// is wet, which the same README puts down to the resolution. The bottom stays wetted at both (issue 19,
// item 1).
TEST(TransomValidation, RegimeOrderInTheHeldChannelAtSixParticlesPerDraft) {
    const auto mapPoint = [](double froude) {
        TransomParams p;
        p.froude = froude;
        p.resolution = 6.0;
        p.developLengths = 2.0;
        p.windowLengths = 1.0;
        std::ostringstream name;
        name << "transom_regime_held_fn" << froude << "_res6";
        return sph::test::runTransom(p, name.str(), 1);
    };
    const auto [wetter, drier] = sideBySide([&] { return mapPoint(1.5); }, [&] { return mapPoint(2.5); });
    sph::test::expectWaterOnTheBottom(wetter, true);
    sph::test::expectWaterOnTheBottom(drier, true);
    sph::test::expectDrierBeyondTheWindowsError(wetter, drier);
}
