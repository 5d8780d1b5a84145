// test_waving.cpp - end-to-end promises on the waving hand (2 Hz beside the head).
#include "e2e.h"

using hot::e2e::counterfactual;
using hot::e2e::runOnce;
namespace measure = hot::e2e::measure;

// Every promise: head found in >= 98 % of the visible frames within 2 cm
// median; the waving right hand and the resting left one within 4 cm
// median, their arm angles within 5 degrees median; no left/right swap
// longer than 500 ms. Bounds are the promises.
class WavingE2E : public testing::TestWithParam<std::string> {};

TEST_P(WavingE2E, HeadAndWavingHand)
{
    hot::e2e::expectAllHold(runOnce("waving", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Variants, WavingE2E,
                         testing::Values("clean", "beigeShirt", "lightingChanges", "noise", "motionBlur",
                                         "secondPerson", "weakTexture", "jpeg", "realLens", "skinFurniture", "hard",
                                         "tilt", "bareForearms"),
                         hot::e2e::variantName);

// In the hard room no hand carries the other's label for more than 500 ms
// (also asserted with every promise above).
TEST(WavingE2E, NoLongSwapInTheHardRoom)
{
    hot::e2e::expectHolds(runOnce("waving", "hard"), {"no swap > 500 ms"});
}

// With handSkinFromFace the hands' box follows the face's nr only
// (handSkinMaxShiftNg 0): JPEG's chroma blur moves the face's mean ng by
// +0.8, and the box moved 1 in ng by it lost the resting left hand (0 of 60
// frames found): its blob, found in front of the rejected face, read 0.8 px
// in front of it, under handPastFaceMinGapPx. Judged on its skin there
// (handPastFaceSkinMaxGapPx, 1.0 px nearer than its blob) it is found in
// every frame with the box moved too. Asserted: with the option the left
// hand is found in every visible frame and its promise holds; moved in ng
// too, in every frame, and in under half with the blob's gate alone.
TEST(WavingE2E, JpegHandSkinFromFaceNotMovedInNg)
{
    hot::eval::EvalOptions nrOnly, withNg;
    nrOnly.config.module.handSkinFromFace = true;
    withNg.config.module.handSkinFromFace = true;
    // the moved box for every hand, as when the rule was made
    nrOnly.config.module.handSkinCutPct = 0.0;
    withNg.config.module.handSkinCutPct = 0.0;
    withNg.config.module.handSkinMaxShiftNg = 8.0;
    const hot::eval::Metrics with = hot::e2e::runWith("waving", "jpeg", nrOnly);
    const hot::eval::Metrics moved = hot::e2e::runWith("waving", "jpeg", withNg);
    withNg.config.module.handPastFaceSkinMaxGapPx = 0.0;
    const hot::eval::Metrics movedBlobGate = hot::e2e::runWith("waving", "jpeg", withNg);
    std::printf("waving/jpeg: left hand found %d/%d nr only, %d/%d moved in ng, %d/%d with the blob's gate alone\n",
                with.leftHand.detectedFrames, with.leftHand.visibleFrames, moved.leftHand.detectedFrames,
                moved.leftHand.visibleFrames, movedBlobGate.leftHand.detectedFrames,
                movedBlobGate.leftHand.visibleFrames);
    EXPECT_EQ(with.leftHand.detectedFrames, with.leftHand.visibleFrames);
    hot::e2e::expectHolds(with, {"left hand median <= 4 cm"});
    EXPECT_EQ(moved.leftHand.detectedFrames, moved.leftHand.visibleFrames);
    EXPECT_LT(2 * movedBlobGate.leftHand.detectedFrames, movedBlobGate.leftHand.visibleFrames);
}

// The resting left hand of the hard room at another scene seed: the
// skin-coloured cabinet 40 cm behind it joined its bare forearm within the
// arm's +-6 px, the arm's end read as furniture and the hand stayed at its
// blob, 1-3 cm too deep; judged again on the skin within 20 cm behind the
// blob (handEndNearArmDepthCm) the hand is its arm's end. At seed 2 the
// left arm's hor angle read 6.0 deg (median) without the rule, 1-2 with
// it; the bounds are the promises (5 deg, the hand 4 cm).
TEST(WavingE2E, HardLeftArmAtSeedTwoWithItsCabinetLeftOut)
{
    auto run = [](double nearArmDepthCm) {
        hot::scene::SceneOptions scene;
        scene.scenario = "waving";
        scene.seed = 2;
        EXPECT_TRUE(hot::eval::applyVariant("hard", scene));
        hot::eval::EvalOptions options;
        options.config.module.handEndNearArmDepthCm = nearArmDepthCm;
        hot::eval::Metrics metrics = hot::eval::evaluate(scene, options);
        EXPECT_TRUE(metrics.error.empty()) << metrics.error;
        return metrics;
    };
    const hot::eval::Metrics with = run(hlModuleParams{}.handEndNearArmDepthCm), without = run(0.0);
    std::printf("waving/hard seed 2: left arm hor %.2f deg, left hand %.2f cm; %.2f deg, %.2f cm without the rule\n",
                with.pose.left.horDeg, with.leftHand.medianErrorCm, without.pose.left.horDeg,
                without.leftHand.medianErrorCm);
    hot::e2e::expectAllHold(with);
    EXPECT_LE(with.pose.left.horDeg, 5.0);
    EXPECT_GT(without.pose.left.horDeg, 5.0);
}

// JPEG at scene seed 3: the resting left hand (1.4 px in front of the
// face, within the locate tolerance of it) loses its plane to the face and
// is found by the search in front of the rejected face, its blob only 0.68
// px in front of it (the 15 px block holds the shirt beside the 8 px hand),
// under the 1 px gate (hlModuleParams::handPastFaceMinGapPx): it was never
// found. Judged on its own skin, 1.8 px in front of the face and 1.1 px
// in front of its blob (handPastFaceSkinMaxGapPx), it is located in the
// first frame (1.6 cm median). Bounds: every promise, the hand in every
// visible frame; never found without the rule.
TEST(WavingE2E, JpegSeedThreeRestingHandJudgedOnItsSkinInFrontOfTheFace)
{
    const auto [with, without] = counterfactual(
        "waving", "jpeg", 3, [](hot::eval::EvalOptions &o) { o.config.module.handPastFaceSkinMaxGapPx = 0.0; },
        {measure::leftHandFound, measure::leftHand});
    hot::e2e::expectAllHold(with);
    EXPECT_EQ(with.leftHand.detectedFrames, with.leftHand.visibleFrames);
    EXPECT_EQ(without.leftHand.detectedFrames, 0);
}

// JPEG at scene seed 4: at the first frame the raised right hand (d 19.0
// px) and a skin-coloured surface 64 cm behind it (d 14.2 px), the same
// blob in the image, were both accepted, and the surface, farther from the
// shoulder, won as the arm's end (hlModuleParams::handLocateArmEnd); the
// hand was tracked at its depth onto the background below it (right hand
// 29.5 cm median, its arm 33.5 deg). Two candidates are one arm only
// within handArmEndMaxApartCm (45 cm) of each other: every promise holds.
// Seed 4 is no longer held out for this rule.
TEST(WavingE2E, JpegSeedFourSurfaceBehindTheRaisedHandIsNotItsArm)
{
    const auto [with, without] = counterfactual(
        "waving", "jpeg", 4, [](hot::eval::EvalOptions &o) { o.config.module.handArmEndMaxApartCm = 0.0; },
        {measure::rightHand, measure::rightHandP95});
    hot::e2e::expectAllHold(with);
    EXPECT_LE(with.rightHand.medianErrorCm, 2.5);
    EXPECT_GT(without.rightHand.medianErrorCm, 15.0);
}

// The rolled rig (tilt) at scene seed 2: the resting left hand's blob is 8 x
// 8 px, all skin, but measured at 19.2 px (the shirt's disparity beside it in
// the 15 px stereo block; its skin reads 20.3) its box's pair correlation
// read 0.37, and trackLib's locate refused it in every frame: never found.
// Its central two thirds, 5 x 5 px, read 0.88, over the 0.8 a patch that
// small must reach (locate.core_side, 8 px: the threshold times 8 over the
// core's side). Bounds: every promise, the hand in every visible frame with
// the rule and in none without it.
TEST(WavingE2E, TiltSeedTwoSmallRestingHandJudgedOnItsCore)
{
    const auto [with, without] = counterfactual(
        "waving", "tilt", 2,
        [](hot::eval::EvalOptions &o) {
            o.config.tracker.locateCoreSidePx = 0;
            o.config.tracker.locateShiftPx = 0; // the box a pixel nearer passes too (locate.shift)
        },
        {measure::leftHandFound, measure::leftHand});
    hot::e2e::expectAllHold(with);
    EXPECT_EQ(with.leftHand.detectedFrames, with.leftHand.visibleFrames);
    EXPECT_EQ(without.leftHand.detectedFrames, 0);
}

// The same rolled rig at scene seed 8: the resting left hand's 8 x 8 px blob
// reads 19.26 px (its skin 19.98), its box correlates 0.44 there and its
// core 0.79, just under the 0.8 the core's size asks: never found. One
// whole pixel nearer the box reads 0.54 (locate.shift, 1 px: a wrong shift,
// an alias, is off by many pixels). Bounds: every promise, the hand in every
// visible frame with the rule and in none without it.
TEST(WavingE2E, TiltSeedEightSmallRestingHandJudgedAPixelNearer)
{
    const auto [with, without] = counterfactual(
        "waving", "tilt", 8, [](hot::eval::EvalOptions &o) { o.config.tracker.locateShiftPx = 0; },
        {measure::leftHandFound, measure::leftHand});
    hot::e2e::expectAllHold(with);
    EXPECT_EQ(with.leftHand.detectedFrames, with.leftHand.visibleFrames);
    EXPECT_EQ(without.leftHand.detectedFrames, 0);
}
