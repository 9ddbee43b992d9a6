// The transom stern against physical bounds (VALIDATION.md section 3) at the resolution the suite
// affords, T/dx = 2, in the default layout (3 lambda0 of developed wake, the default windows): Fn_T = 2
// and then 2.5 on one thread, about 7 minutes; and the regime's order. The same checks at the default
// T/dx = 3 are the long validation (tests/test_transom_validation.cpp).
#include "transom_validation.hpp"

// The bounds of tests/transom_validation.hpp at both Froude numbers, and the transom drier at
// Fn_T = 2.5 than at 2 (Peltonen et al. 2021). The Froude number the body meets is in the runs' summary
// (1.70 and 2.23 by the probe: the closed tank's surge); the long validation checks it.
TEST(Validation, TransomAtTwoParticlesPerDraft) {
    const sph::test::TransomRun fn2 = sph::test::runTransom(2.0, 2.0);
    const sph::test::TransomRun fn25 = sph::test::runTransom(2.5, 2.0);
    sph::test::expectWithinPhysicalBounds(fn2);
    sph::test::expectWithinPhysicalBounds(fn25);
    sph::test::expectWaterOnTheBottom(fn2, false);
    sph::test::expectWaterOnTheBottom(fn25, false);
    EXPECT_GT(fn25.results.dryFraction, fn2.results.dryFraction);
}

// The ventilation regime's order at the suite's T/dx = 2 (issue 19; tests/transom_validation.hpp): the
// regime map's runs at Fn_T = 1.75 (wet in the literature) and 3 (dry there), about 8 minutes on one
// thread; each half of Fn_T = 3's window drier than either half of 1.75's.
TEST(Validation, TransomRegimeOrderAtTwoParticlesPerDraft) {
    const sph::test::TransomRun wet = sph::test::runRegimePoint(1.75, 2.0);
    const sph::test::TransomRun dry = sph::test::runRegimePoint(3.0, 2.0);
    sph::test::expectDrierBeyondTheWindowsError(wet, dry);
}
