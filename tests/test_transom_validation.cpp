// Long validation of the transom stern against physical bounds (VALIDATION.md section 3), at the
// default T/dx = 3 (label validation_long, not in the suite): Fn_T = 2 and 2.5 run side by side, one
// thread each, about 26 minutes on 2 cores; Fn_T = 3; and the regime's order (Fn_T = 1.75 and 3).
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
// than at 2, and the Froude number the body meets (fails today: the closed tank's surge).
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

// The ventilation regime's order at the default T/dx = 3 (issue 19; tests/transom_validation.hpp):
// the regime map's runs at Fn_T = 1.75 (wet in the literature) and 3 (dry there), side by side, one
// thread each; each half of Fn_T = 3's window drier than either half of 1.75's.
TEST(TransomValidation, RegimeOrderFroude175And3) {
    const auto [wet, dry] = sideBySide([] { return sph::test::runRegimePoint(1.75, kResolution); },
                                       [] { return sph::test::runRegimePoint(3.0, kResolution); });
    sph::test::expectDrierBeyondTheWindowsError(wet, dry);
}
