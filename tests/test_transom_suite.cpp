// The transom stern against physical bounds (VALIDATION.md section 3) at the resolution the suite
// affords, T/dx = 2, in the default layout (the open channel 0.625 lambda0 deep, the stream held so that the
// water ahead of the bow passes the body at U, 4 lambda0 of travel, the default windows): Fn_T = 2 and
// then 2.5 on one thread, about 3 minutes; and a wet transom against a dry one at T/dx = 4.5. The same
// checks at the default T/dx = 3 are the long validation (tests/test_transom_validation.cpp).
#include "transom_validation.hpp"

// The bounds of tests/transom_validation.hpp at both Froude numbers. The Froude number the body meets is
// in the runs' summary (each default's figures in tests/README.md; lambda0 / 2 deep, session 35, the water
// ahead passed at U, 0.058 and 0.156 T above the still level: 1.95 and 2.33 by the probe's (U - u) /
// sqrt(g (T + level)); 0.4 lambda0 deep 1.90 and 2.30; in the towed tank of before 1.86 and 2.28, its
// surge); the long validation checks it. The transom's order (drier at Fn_T = 2.5 than at 2) is not
// checked here: at T/dx = 2 the face holds no water of its own at either (dry 91.3% and 90.8% lambda0 / 2
// deep, session 35; 96.7% and 93.9% 0.4 lambda0 deep, session 34; towed 91.4% and 93.6% with the ramp
// bow, 90.1% and 87.3% with the stem), so T/dx = 2 cannot tell them apart; the first crest with the ramp:
// a1/T 0.79-0.85 at Fn_T = 2 over three realisations (c0 x 1, 1 +- 1e-7), where the stem's 0.35-0.53 fell
// below the bound in four of five (tests/README.md); the regime's order is checked at T/dx = 4.5 below,
// and 2.5 against 2 in the long validation (94.3% against 90.1% with the stem bow; not yet run with the
// ramp).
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

// The wet transom and the ventilation regime's order (issue 19; tests/transom_validation.hpp) where the
// model can hold water on the face, T/dx = 4.5 (at T/dx = 3 it holds none at any Froude number once the
// wake has developed: cases/transom/README.md, "The wet transom needs the resolution"), in the layout of
// that study: the ramp bow, a ramp of 20 T/U, the transom 2 lambda0 from the back wall, 4 lambda0 of
// travel before the window; Fn_T = 0.7 (4 lambda0 of window, water 1.6 lambda0 = 5 T deep) and 1.5
// (3 lambda0, lambda0/3 = 4.7 T deep, the default depth), about 6 minutes of one thread.
// Bounds: the transom wet at Fn_T = 0.7 at least half the time (the LES of Peltonen et al. 2021 is wet at
// 1.75, and steady dry-transom flow exists only above about 2.2, Vanden-Broeck 1980: a transom at 0.7 is
// wet), and drier at 1.5 beyond the window's error (the regime's order, the same sources; the model's
// 1.5 is dry, earlier than the LES, the resolution's doing: the same README).
// It replaces the order of Fn_T 1.5 and 2.25 at T/dx = 3 (until 2026-12-20), which a perturbation of c0
// by 1e-7 flipped (1.5's halves 0.86 and 1.00 against 2.25's 1.00 and 0.87): at T/dx = 3 both faces are
// dry once the wake has developed, and that order held on the young wake's chance (tests/README.md).
TEST(Validation, TransomWetToDryAtFourAndAHalfParticlesPerDraft) {
    const sph::test::TransomRun wet = sph::test::runWetTransomPoint(0.7, 4.5, 1.6, 4.0, 2.0);
    const sph::test::TransomRun drier = sph::test::runWetTransomPoint(1.5, 4.5, 1.0 / 3.0, 3.0, 2.0);
    ASSERT_TRUE(wet.stopped.empty()) << wet.stopped;
    EXPECT_LT(wet.results.dryFraction, 0.5);
    sph::test::expectDrierBeyondTheWindowsError(wet, drier);
}
