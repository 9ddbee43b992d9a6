// The transom stern against physical bounds (VALIDATION.md section 3) at the resolution the suite
// affords, T/dx = 2, in the default layout (3 lambda0 of developed wake, the default windows): Fn_T = 2
// and then 2.5 on one thread, about 7 minutes; and the regime's order at T/dx = 3. The same checks at
// the default T/dx = 3 are the long validation (tests/test_transom_validation.cpp).
#include "transom_validation.hpp"

// The bounds of tests/transom_validation.hpp at both Froude numbers. The Froude number the body meets is
// in the runs' summary (1.70 and 2.23 by the probe: the closed tank's surge); the long validation checks
// it. The transom's order (drier at Fn_T = 2.5 than at 2) is not checked here: at T/dx = 2 the face holds
// no water of its own at either (dry 90.1% and 87.3% of the window by the face rule of 2026-12-18,
// which reads the water within T/2 of the face; the rule's strip of 3 dx before it read the water
// rising 0.5-1.5 T behind the face as the face's: 4.0% and 5.1%), so T/dx = 2 cannot tell them apart;
// the regime's order is checked at T/dx = 3 below, and 2.5 against 2 in the long validation (94.3%
// against 90.1%).
TEST(Validation, TransomAtTwoParticlesPerDraft) {
    const sph::test::TransomRun fn2 = sph::test::runTransom(2.0, 2.0);
    const sph::test::TransomRun fn25 = sph::test::runTransom(2.5, 2.0);
    sph::test::expectWithinPhysicalBounds(fn2);
    sph::test::expectWithinPhysicalBounds(fn25);
    sph::test::expectWaterOnTheBottom(fn2, false);
    sph::test::expectWaterOnTheBottom(fn25, false);
    std::cout << "  transom dry: " << fn2.results.dryFraction << " (Fn_T = 2), " << fn25.results.dryFraction
              << " (2.5)\n";
}

// The ventilation regime's order (issue 19; tests/transom_validation.hpp) at the default T/dx = 3 (at
// T/dx = 2 the face is dry 95% of the window at Fn_T = 1.75 and 86% at 3: no order): the regime map's
// runs at Fn_T = 1.5 and 2.25, about 6 minutes on one thread (3 would take 20); each half of Fn_T =
// 2.25's window drier than either half of 1.5's (the map of 2026-12-18: halves 0.50 and 0.64 against 0.97
// and 0.81). Stated plainly: at T/dx = 3 the face holds no water of its own at any Froude number once the
// wake has developed (Fn_T 0.7-1.25 dry 75-78%, cases/transom/README.md, "The wet transom needs the
// resolution"); this order holds on the young wake of the short window and the stem bow's surge (the body
// meets Fn_T 1.15 at 1.5), and fails with the ramp bow (1.5 dry 100%). A check that finds the wet transom
// needs T/dx >= 6: the long validation's WetTransomAndRegimeOrderAtSixParticlesPerDraft (Fn_T 1.0 dry
// 0%, 1.5 94%; about 10 minutes on 2 cores, beyond the suite's budget until issue 18's speed).
TEST(Validation, TransomRegimeOrderAtThreeParticlesPerDraft) {
    const sph::test::TransomRun wetter = sph::test::runRegimePoint(1.5, 3.0);
    const sph::test::TransomRun drier = sph::test::runRegimePoint(2.25, 3.0);
    sph::test::expectDrierBeyondTheWindowsError(wetter, drier);
}
