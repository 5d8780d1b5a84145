// test_strokes.cpp - end-to-end promises on the figure 4.13 strokes (a triangle, then an S-curve, right hand).
#include "e2e.h"

#include <functional>

using hot::e2e::counterfactual;
using hot::e2e::runOnce;
namespace measure = hot::e2e::measure;

// Every promise, the four strokes segmented (F1 >= 0.9) and classified
// included: the hand found in front of the face it was shadowed by
// (hlModuleParams::handPastFaceMinGapPx) and kept over its brief losses
// (hlObjectParams::lossHoldMs). Under noise, realLens, weakTexture and tilt
// the S's movement starts half-way (its hand lost where the S crosses the
// chest): called curved by hlMotion's bend test at its end, matched in tilt
// since movements start a frame before the speed rise
// (hlMotionParams::maxBendCm, startLeadMs); noise's first stroke stays
// straight over its depth step (hlMotionParams::depthWeight). Short
// sleeves (bareForearms): the resting left arm bent towards the camera is
// told from a hand alone by its skin's area
// (hlModuleParams::forearmMinAreaCm2) and the left hand is its end (13.9 ->
// 2.5 cm). secondPerson: the first stroke's hand, lost for two frames as
// it set off, starts its movement at the last frame it was seen
// (hlMotionParams::startLeadMs). hard: every promise since its strokes are
// judged after a miss as located hands are (hlModuleParams::
// handBehindBlobAfterMiss) and its right hand's skin is matched as a region
// (docs/CHANGES.md "What changed" 30 and 33). jpeg: every promise since
// a blob found in front of the rejected face must be 1 px nearer than it
// (hlModuleParams::handPastFaceMinGapPx; "What changed" 39).
class StrokesE2E : public testing::TestWithParam<std::string> {};

TEST_P(StrokesE2E, AllPromisesHold)
{
    hot::e2e::expectAllHold(runOnce("strokes", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Variants, StrokesE2E,
                         testing::Values("clean", "skinFurniture", "beigeShirt", "lightingChanges", "motionBlur", "noise",
                                         "realLens", "weakTexture", "tilt", "bareForearms", "secondPerson", "hard", "jpeg"),
                         hot::e2e::variantName);

// The head, found in >= 98 % of the visible frames within 2 cm median,
// also in the hard room and under each hard case (tilt since trackLib's
// sub-pixel fit stopped locking the face's disparities to whole pixels:
// 2.7 -> 1.6 cm). Bounds are the promises.
class StrokesHeadE2E : public testing::TestWithParam<std::string> {};

TEST_P(StrokesHeadE2E, Head)
{
    hot::e2e::expectHolds(runOnce("strokes", GetParam()),
                          {"head detected >= 98%", "head median <= 2 cm", "no swap > 500 ms"});
}

INSTANTIATE_TEST_SUITE_P(Variants, StrokesHeadE2E,
                         testing::Values("clean", "hard", "bareForearms", "skinFurniture", "beigeShirt",
                                         "lightingChanges", "jpeg", "noise", "motionBlur", "secondPerson",
                                         "weakTexture", "realLens", "tilt"),
                         hot::e2e::variantName);

// The stroking right hand, raised in front of the body, and the resting
// left one, within 4 cm median; in the hard room since a bare arm's skin is
// placed per tile (hlModuleParams::handEndTilePx): right hand 4.3 -> 4.0 cm,
// at the bound.
class StrokesHandE2E : public testing::TestWithParam<std::string> {};

TEST_P(StrokesHandE2E, RightHand)
{
    hot::e2e::expectHolds(runOnce("strokes", GetParam()), {"right hand median <= 4 cm", "left hand median <= 4 cm"});
}

INSTANTIATE_TEST_SUITE_P(Variants, StrokesHandE2E,
                         testing::Values("clean", "beigeShirt", "lightingChanges", "secondPerson", "weakTexture",
                                         "noise", "motionBlur", "realLens", "tilt", "jpeg", "hard"),
                         hot::e2e::variantName);

// The stroking right arm's damped angles within 5 degrees median: the hand's
// damping about its predicted position (hlObject) keeps the pose from
// lagging the moving hand. In the hard room too since the door piece at the
// image's edge is judged by its own skin's height
// (hlModuleParams::furnitureSkinGapPx: 44/35 -> 2/3 deg).
class StrokesArmE2E : public testing::TestWithParam<std::string> {};

TEST_P(StrokesArmE2E, RightArm)
{
    hot::e2e::expectHolds(runOnce("strokes", GetParam()), {"right arm angles median <= 5 deg"});
}

INSTANTIATE_TEST_SUITE_P(Variants, StrokesArmE2E,
                         testing::Values("clean", "bareForearms", "beigeShirt", "lightingChanges", "noise", "motionBlur",
                                         "realLens", "tilt", "secondPerson", "weakTexture", "jpeg", "hard"),
                         hot::e2e::variantName);

// The hard room: the four strokes segmented and classified. Mid-way through
// the first stroke the right hand's window, doubled after a miss, took the
// second person walking 4 m behind, whose face the 15 px block matches about 15 px
// off its true disparity, inside the hand's tracked range: measured 35 cm
// off, then lost, the stroke's movement started late (1067 ms for 500) and
// was not matched. Matched again with the hand's 7 px block that blob lies
// far behind itself and is refused, as when locating
// (hlModuleParams::handBehindBlobAfterMiss): the hand is located again on
// its way and the stroke is one movement (F1 0.75 -> 1.00).
TEST(StrokesHardE2E, StrokesSegmentedAndClassified)
{
    hot::e2e::expectHolds(runOnce("strokes", "hard"), {"strokes F1 >= 0.9", "strokes linear/non-linear correct"});
}

TEST(StrokesHardE2E, WithoutTheCheckAfterAMissTheFirstStrokeIsMissed)
{
    hot::scene::SceneOptions scene;
    scene.scenario = "strokes";
    ASSERT_TRUE(hot::eval::applyVariant("hard", scene));
    hot::eval::EvalOptions options;
    options.config.module.handBehindBlobAfterMiss = false;
    const hot::eval::Metrics m = hot::eval::evaluate(scene, options);
    ASSERT_TRUE(m.error.empty()) << m.error;
    EXPECT_LT(m.motion.f1, 0.9);
    EXPECT_LT(m.motion.matched, m.motion.truthSegments);
}

// JPEG: the right hand, 0.8 px in front of the face at 0.73 s, was located
// on the shirt's plane its 15 px block straddles (the striped sleeve's 19.2
// px, the hand at 21.8), tracked there, missed on pair correlation at 1.0 s,
// then tracked onto the back wall's alias and lost: the first stroke's
// movement covered 733-1067 ms of the script's 500-1300 and was not
// matched. With the 1 px gate (default) that blob is refused and the hand
// is located at 0.87 s at 21.4 px; with the former 0.5 px, the stroke is
// missed again. Since trackLib judges a blob measured off its peak again on
// the peak's own pixels (locate.surface_band, CHANGES.md 76) the hand is
// located on its own surface either way: these runs turn that off too.
// Strokes jpeg at seed 1 with the module's settings changed by `change`:
// its first stroke is missed (not matched, F1 under the promise's 0.9).
static void expectFirstStrokeMissed(const std::function<void(hlModuleParams &)> &change)
{
    hot::eval::EvalOptions options;
    options.config.tracker.locateSurfaceBandPx = 0.0;
    change(options.config.module);
    const hot::eval::Metrics m = hot::e2e::runWith("strokes", "jpeg", options);
    EXPECT_LT(m.motion.f1, 0.9);
    EXPECT_LT(m.motion.matched, m.motion.truthSegments);
}

TEST(StrokesJpegE2E, WithTheFormerHalfPixelGateTheFirstStrokeIsMissed)
{
    expectFirstStrokeMissed([](hlModuleParams &m) { m.handPastFaceMinGapPx = 0.5; });
}

// The same blob judged on its own skin (hlModuleParams::
// handPastFaceSkinMaxGapPx, which finds seed 3's resting left hand) reads
// 22.9 px, 3.7 px in front of the blob: the blob lies on the shirt's plane,
// not on the hand, and stays refused. Without that bound (10 px) it is
// taken, and the first stroke is missed as with the 0.5 px gate.
TEST(StrokesJpegE2E, TheBlobOnTheShirtsPlaneIsNotJudgedOnItsSkin)
{
    expectFirstStrokeMissed([](hlModuleParams &m) { m.handPastFaceSkinMaxGapPx = 10.0; });
}

// Scene seed 2, JPEG: through the 500 ms pause after the second stroke the
// right hand was found every other frame at one point, and hlObject's
// damping, fed a measurement every 133 ms after a stroke whose points
// jumped 10-20 cm in depth, kept its speed at 15-36 cm/s: the second and
// third strokes were one movement (1800-3800 ms, F1 0.57). Its points held
// within hlMotionParams::stillExtentCm end the second stroke in the pause.
// Since the hand's depth weighs its fingers' band with its window ("What
// changed" 64) the hand's points jump less and the stroke ends without the
// rule as well, so both runs take the band alone, as when the rule was
// made (handDepthBandWeight 1, handDepthBandMaxGapPx 0.65). With every
// default the rule still holds strokes hard at seed 3 (without it the S
// never ends: `hot_eval --seeds 1,2,3 --scenarios strokes` with
// `motion: { stillExtentCm: 0 }` breaks strokes hard at seed 3; seed 2's
// is broken either way).
TEST(StrokesJpegE2E, SeedTwoAHandHeldStillEndsItsStroke)
{
    hot::eval::EvalOptions options;
    options.config.module.handDepthBandWeight = 1.0;
    options.config.module.handDepthBandMaxGapPx = 0.65;
    const hot::eval::Metrics with = hot::e2e::runWith("strokes", "jpeg", options, 2);
    options.config.human.motion.stillExtentCm = 0.0;
    const hot::eval::Metrics without = hot::e2e::runWith("strokes", "jpeg", options, 2);
    std::printf("strokes/jpeg seed 2: F1 %.2f (%d/%d matched), %.2f (%d/%d) without the rule\n", with.motion.f1,
                with.motion.matched, with.motion.detectedSegments, without.motion.f1, without.motion.matched,
                without.motion.detectedSegments);
    hot::e2e::expectHolds(with, {"strokes F1 >= 0.9", "strokes linear/non-linear correct"});
    EXPECT_LT(without.motion.f1, 0.9);
    EXPECT_LT(without.motion.detectedSegments, without.motion.truthSegments); // two strokes merged
}

// Scene seed 3, a second person: the right hand, not located at rest (the
// face shadows it), is first found at 0.87 s already on its first stroke;
// the damped speed, counted from zero at that fix, reads 0, then under the
// start threshold, and crosses it two frames later: the movement started
// at 0.93 s and overlapped the stroke (0.5-1.3 s) by 367 of its 800 ms,
// unmatched (F1 0.75). Started at the speed's last minimum before the rise
// (hlMotionParams::startAtSpeedMinimum), here the hand's first fix, it
// overlaps by 433 ms and every stroke is matched. The same mechanism holds
// strokes clean, skinFurniture and noise at seed 5 (`hot_eval --seeds
// 1,2,3,4,5 --scenarios strokes`, CHANGES.md "What changed" 70). Since
// change 83 (locate.core_side) a small blob 24 cm off the hand passes on its
// core two frames before the hand's first fix, the speed rises from there
// and every stroke is matched without the rule too: both runs keep the
// situation the rule was made in, with the small blob's core not judged.
TEST(StrokesSecondPersonE2E, SeedThreeAStrokeStartsAtTheSpeedsLastMinimum)
{
    hot::eval::EvalOptions options;
    options.config.tracker.locateCoreSidePx = 0;
    const hot::eval::Metrics with = hot::e2e::runWith("strokes", "secondPerson", options, 3);
    options.config.human.motion.startAtSpeedMinimum = false;
    const hot::eval::Metrics without = hot::e2e::runWith("strokes", "secondPerson", options, 3);
    std::printf("strokes/secondPerson seed 3 (core not judged): F1 %.2f, %.2f without the rule\n", with.motion.f1,
                without.motion.f1);
    hot::e2e::expectAllHold(with);
    EXPECT_LT(without.motion.f1, 0.9);
    EXPECT_EQ(without.motion.matched, without.motion.truthSegments - 1); // the first stroke unmatched
}

// Seed 5: the right hand resting at the triangle's first corner (frames
// 0-12 and 55-73) is 9 px, smaller than the 15 px stereo block, and its
// upper skin pixels read the shirt's disparity behind it: trackLib's blob
// at the hand's peak (21.5 px) was centred between the two surfaces at the
// shirt's 18.8 px, its pair correlation there 0.42, and the hand was never
// located at rest. Judged again on the peak's own pixels (tlParams::
// locateSurfaceBandPx) it is located at 21.7 px (truth 21.8), 2.5 cm off:
// found in 77 of 90 frames, 56 without (measured at 1.0 px; the same at
// 0.5 and 0.75).
TEST(StrokesCleanE2E, SeedFiveTheRestingHandIsLocatedOnItsOwnSurface)
{
    const auto [with, without] = counterfactual(
        "strokes", "clean", 5, [](hot::eval::EvalOptions &o) { o.config.tracker.locateSurfaceBandPx = 0.0; },
        {measure::rightHandFound, measure::rightHand});
    hot::e2e::expectAllHold(with);
    EXPECT_GE(with.rightHand.detectedFrames, without.rightHand.detectedFrames + 15);
}

// The hands' box, when it follows the face (handSkinFromFace), follows its
// nr up with a warm light, not down with a cool one (handSkinMaxShiftDown
// 0): moved down it takes in the grey the light cooled, which joins the
// small blended hand. Seed 3's hard right hand, measured with the moved
// box for every hand (handSkinCutPct 0, as when the rule was made): 3.8 cm
// with the box moving up only, 4.1 cm (over the promise's 4) moving both
// ways by 8. With handSkinCutPct's default the tracked hand takes the
// seed's box (nothing beside it that the moved box cuts): 3.9 cm either way.
TEST(StrokesHardE2E, SeedThreeTheSkinBoxMovesUpOnly)
{
    const auto [with, without] = hot::e2e::compareOptions(
        "strokes", "hard", 3,
        [](hot::eval::EvalOptions &o) {
            o.config.module.handSkinFromFace = true;
            o.config.module.handSkinCutPct = 0.0;
        },
        [](hot::eval::EvalOptions &o) { o.config.module.handSkinMaxShiftDown = 8.0; },
        {measure::rightHand, measure::strokesF1});
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.rightHand.medianErrorCm, with.rightHand.medianErrorCm + 0.2);
}
