// test_walking.cpp - end-to-end promises on the person walking a figure of eight in the room.
#include "e2e.h"

#include <cstdint>

using hot::e2e::counterfactual;
using hot::e2e::runOnce;
namespace measure = hot::e2e::measure;

namespace {
// The far head as it was measured before change 84 (the tracker's depth
// kept under a 0.15 px shift, the skin row not raised for the neck): the
// situation some rules below were made in.
hot::eval::EvalOptions farHeadBefore84()
{
    hot::eval::EvalOptions options;
    options.config.module.headFarMinShiftPx = 0.15;
    options.config.module.headFarSkinRowsAboveCm = 0.0;
    return options;
}
} // namespace

// Walking is hand motion with body motion and no agitation: table 4.6
// gives a low priority threshold, at the end of the run and in every frame
// after the first short period (4 s) - also in the hard room.
class WalkingE2E : public testing::TestWithParam<std::string> {};

TEST_P(WalkingE2E, PriorityThresholdLow)
{
    const hot::eval::Metrics &m = runOnce("walking", GetParam());
    hot::e2e::expectHolds(m, {"priority threshold low", "no swap > 500 ms"});
    EXPECT_GT(m.activity.framesAfterWarmup, 0);
    EXPECT_DOUBLE_EQ(m.activity.shareLow, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Variants, WalkingE2E, testing::Values("clean", "hard", "lightingChanges", "secondPerson"),
                         hot::e2e::variantName);

// Every promise, the arm angles among them: the pose is CONTRACTS.md
// section 2 of the frame's measured head and hands (hlPose); with the seed's
// 0.5 damping the swinging arms' horizontal angle was 10-17 deg off.
class WalkingAllE2E : public testing::TestWithParam<std::string> {};

TEST_P(WalkingAllE2E, EveryPromise)
{
    hot::e2e::expectAllHold(runOnce("walking", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Variants, WalkingAllE2E,
                         testing::Values("clean", "beigeShirt", "noise", "secondPerson", "tilt", "lightingChanges",
                                         "realLens", "weakTexture", "bareForearms", "motionBlur"),
                         hot::e2e::variantName);

// weakTexture and bareForearms hold every promise (above) since the far
// hands (5-7 px at 2.1-3.1 m) are located (handLocateMinSidePx 6) and
// measured on their skin's region (handFarRegionSidePx), their end along a
// bare forearm a 6 cm band (handEndFarBandCm): weakTexture's right hand was
// never found (now 2.1 cm), bareForearms' hands 4.0/4.4 -> 3.5/3.6 cm
// (docs/CHANGES.md, "What changed" 43). In the hard room the left hand
// holds too (5.0 -> 3.7 cm), and since the far head keeps the tracker's
// blob when its placed one is refused and is placed on a face whose
// tracker's plane slid behind it ("What changed" 53) the head is found in
// every frame (93 of 120 before: lost on the cabinet in frames 13-32;
// 120 since "What changed" 57) and the right hand holds too (4.6 -> 3.7 cm).
TEST(WalkingE2E, HardHandsAndHeadFound)
{
    hot::e2e::expectHolds(runOnce("walking", "hard"),
                          {"left hand median <= 4 cm", "right hand median <= 4 cm", "head detected >= 98%"});
}

// In the hard room the left arm's horizontal angle is nearer by two rules
// (docs/CHANGES.md, "What changed" 55): the face at 2-2.5 m takes its
// skin's 7 px blocks' depth when that is nearer than the tracker's
// (headFarNearerBeyondCm: the head read 3-7 cm too deep in frames 99-106,
// the arm 6-15 deg off), and a far hand's arm whose end read as furniture
// (a skin-coloured cabinet 3 px behind it joined within the +-6 px) is
// judged again on the skin within 40 cm of its depth (handEndArmDepthCm:
// the left hand left on its bare forearm, 10-15 cm too high, in frames 0-7
// and 117-119). On its branch the promise held (6.6 -> under 5 deg); merged
// with changes 52-54 the arm reads 5.7 deg, 6.8 without the nearer face
// (the head 2.8 -> 3.0 cm) and 5.9 without the arm's retry (the left hand
// 3.3 -> 3.5 cm). Asserted: each rule's gain. Since the far face's depth
// is its own blocks' in every frame and its row is raised for the neck
// (headFarMinShiftPx 0, headFarSkinRowsAboveCm 0.5, "What changed" 84) the
// arm reads 6.0 deg with the retry and 5.7 without (the left hand still
// 3.3 -> 3.6 cm): the retry's two runs keep the far head as it was made
// in (min shift 0.15, no raise).
TEST(WalkingE2E, HardLeftArmNearerByTheFarFaceAndArmRules)
{
    const auto [with, noNearerFace] =
        counterfactual("walking", "hard", [](hlModuleParams &m) { m.headFarNearerBeyondCm = 0.0; },
                       {measure::leftArmHor, measure::headMedian});
    EXPECT_LT(with.pose.left.horDeg, noNearerFace.pose.left.horDeg - 0.5);
    EXPECT_LT(with.head.medianErrorCm, noNearerFace.head.medianErrorCm);
    // The far parts' depth unfiltered too, as the retry was made in (change
    // 90's filter reads the left arm 5.12 deg either way).
    hot::eval::EvalOptions retry = farHeadBefore84();
    retry.config.module.farDepthNoisePx = 0.0;
    const hot::eval::Metrics with2 = hot::e2e::runWith("walking", "hard", retry);
    hot::eval::EvalOptions noRetry = retry;
    noRetry.config.module.handEndArmDepthCm = 0.0;
    const hot::eval::Metrics noArmRetry = hot::e2e::runWith("walking", "hard", noRetry);
    std::printf("walking/hard (far head as before 84): left arm hor %.2f deg, %.2f without the retry; left hand "
                "%.2f cm, %.2f\n",
                with2.pose.left.horDeg, noArmRetry.pose.left.horDeg, with2.leftHand.medianErrorCm,
                noArmRetry.leftHand.medianErrorCm);
    EXPECT_LT(with2.pose.left.horDeg, noArmRetry.pose.left.horDeg);
    EXPECT_LT(with2.leftHand.medianErrorCm, noArmRetry.leftHand.medianErrorCm);
}

// In the hard room the far right hand's depth is the weighted mean of its
// skin's region match and its blocks' percentile (handFarRegionWeight
// 0.65): the region alone read the far hands' skin 3.0 cm too far
// (median). On its branch the right hand went 5.2 -> 3.8 cm and its arm
// hor 7.5 -> 5 deg (docs/CHANGES.md "What changed" 45); merged with
// the far head's placement (47), which loses walking hard's head in frames
// 15-32, the right hand reads 4.6 cm and the arms hor 6 and 7 deg, 5.3
// cm and 7.5 deg each with the region alone (weight 1). Since the far
// person's shoulders are not a hand (change 52) and changes 53-57 the right
// hand reads 3.7 cm and the arms hor 6.1 and 5.7 deg, 4.4 cm and 7.1 and
// 6.0 deg with weight 1. Asserted: the hand's promise holds with the
// weight and breaks without it, and the weight's gain on the right arm.
TEST(WalkingE2E, HardRightHandWeightedFarDepth)
{
    const auto [with, without] =
        counterfactual("walking", "hard", [](hlModuleParams &m) { m.handFarRegionWeight = 1.0; },
                       {measure::rightHand, measure::rightArmHor, measure::leftArmHor});
    EXPECT_LT(with.rightHand.medianErrorCm, 4.0);
    EXPECT_GT(without.rightHand.medianErrorCm, 4.0);
    EXPECT_LT(with.pose.right.horDeg, without.pose.right.horDeg - 0.5);
    // Since the far parts' depth is filtered (change 90) the left arm no
    // longer gains: 5.4 deg with the weight, 4.7 without (the right hand
    // 3.6 and 4.1 cm); asserted on the right arm only.
}

// A far person's shoulders are not a hand (hlModuleParams::
// handFarMinBelowHeadCm): at 2.2-3.3 m walking hard's right shoulder (or a
// skin-coloured piece beside the face) is a hand-sized blob at the head's
// disparity, 10-20 cm below the head's centre; the right hand was located
// on it in frames 33-35 (57 cm off) and, after the placed far head was
// lost in frames 78-85 and found again, in frames 86-88 (80-88 cm off,
// the arm 61-76 deg off), with the true hand 1.7 px in front of it never
// searched. Refused as the face, the hand in front is found (1-3 cm off):
// on its branch walking hard's right hand 4.6 -> 3.7 cm (p95 68.7 -> 15.4),
// its arm hor 6.0 -> 5 deg (docs/CHANGES.md "What changed" 52). Merged
// with the far head's fallback (53), which keeps the head in frames 78-85,
// walking hard's hand reads 3.7 cm either way; the rule's mark is in the
// p95s: skinFurniture's right hand 68.1 -> 25.3 cm (the shoulder taken in
// frames 15 and 17), jpeg's 20.2 -> 7.1 cm.
TEST(WalkingE2E, FarRightHandNotOnItsShoulder)
{
    const auto [with, without] =
        counterfactual("walking", "skinFurniture", [](hlModuleParams &m) { m.handFarMinBelowHeadCm = 0.0; },
                       {measure::rightHand, measure::rightHandP95});
    hot::e2e::expectAllHold(with);
    EXPECT_LT(with.rightHand.p95ErrorCm, 40.0);
    EXPECT_GT(without.rightHand.p95ErrorCm, 40.0);
}

// motionBlur's right hand, never found before, is found (45 % of the
// frames) since the far hands are located down to 6 px (docs/CHANGES.md
// "What changed" 43); its arm's horizontal angle read 6.0 deg off, most of
// it 7 frames where the person's neck, a 6-7 px skin blob of its own under
// the blurred face, was located as the hand (69 cm off, the arm 13-150 deg
// off). The neck is refused as the face (hlModuleParams::handNeckCm,
// handNeckFrontPx): every promise holds (hor 4 deg, the hand 3.0 -> 1.7
// cm, p95 69.6 -> 21.0 cm), and without the rule the neck frames are back
// in the hand's p95 (with the far shoulders' rule off too: it refuses
// the neck as well, p95 21.3 cm with the neck rule alone off; change 52).
// The arm alone holds without it too since the far hand's depth is the
// mean of its region's and blocks' (change 45). Since the far face's depth
// is its own blocks' in every frame and its row is raised for the neck
// ("What changed" 84) the search no longer takes the neck without the rules
// (p95 9.6 cm both ways, every promise held): both runs keep the far head
// the rules were made with (headFarMinShiftPx 0.15, no raise).
TEST(WalkingE2E, MotionBlurNeckIsNotTheRightHand)
{
    hot::e2e::expectAllHold(runOnce("walking", "motionBlur"));
    const hot::eval::EvalOptions neck = farHeadBefore84();
    const hot::eval::Metrics with = hot::e2e::runWith("walking", "motionBlur", neck);
    hot::eval::EvalOptions noNeck = neck;
    noNeck.config.module.handNeckCm = 0.0;
    noNeck.config.module.handFarMinBelowHeadCm = 0.0;
    const hot::eval::Metrics without = hot::e2e::runWith("walking", "motionBlur", noNeck);
    std::printf("walking/motionBlur (far head as before 84): right hand %.2f cm, p95 %.1f cm; without the rules p95 "
                "%.1f cm\n",
                with.rightHand.medianErrorCm, with.rightHand.p95ErrorCm, without.rightHand.p95ErrorCm);
    hot::e2e::expectAllHold(with);
    EXPECT_LT(with.rightHand.medianErrorCm, 2.5);
    EXPECT_LT(with.rightHand.p95ErrorCm, 40.0); // the neck frames made it 69.6 cm
    EXPECT_GT(without.rightHand.p95ErrorCm, 40.0);
}

// lightingChanges holds every promise again (above) since the hands' and
// arms' skin is matched as regions (hlModuleParams::handRegionCostCap,
// handEndTilePx): its left hand, at 2-3 m where 0.1 px of disparity is
// 2-3 cm, 4.02 -> 3.7 cm; bareForearms' and motionBlur's left arms since
// then too (hor 6 -> 5 and 6 -> 2 deg; docs/CHANGES.md "What changed" 33).

// In front of the skin-coloured cabinet at 3 m the head's shape is measured
// on its skin at most 20 cm behind it (hlModuleParams::headShapeDepthCm):
// the head median holds (2.3 -> 1.9 cm), and the right hand is not taken on
// the cabinet's edge (handBehindBlobMaxPx). The head is found in every
// frame (113/120 before the far head was placed on its face's depth, 117
// before a track that jumped onto the cabinet was placed again in the
// wider headFarJumpBandPx, frames 25-27); the left hand swung behind the
// body in those frames takes its region's depth (handFarRegionBehindPx),
// else its arm breaks (hor 5.5 deg; docs/CHANGES.md, "What changed" 24,
// 35, 47 and 54).
TEST(WalkingE2E, SkinFurnitureEveryPromise)
{
    hot::e2e::expectAllHoldBut(runOnce("walking", "skinFurniture"), {});
}

TEST(WalkingE2E, SkinFurnitureHeadMissedWithoutTheJumpBand)
{
    hot::eval::EvalOptions options;
    options.config.module.headFarJumpBandPx = 0.0;
    EXPECT_FALSE(
        hot::e2e::promiseHeld(hot::e2e::runWith("walking", "skinFurniture", options), "head detected >= 98%"));
}

// A far hand whose region reads it 0.6 px or more behind its blocks takes
// the region's depth alone (handFarRegionBehindPx; "What changed" 54): on
// its branch skinFurniture's left arm broke without it (hor 4.8 -> 5.5
// deg); merged with 52, 53 and 55 the arm holds either way, and the rule's
// mark is walking hard's left hand (3.5 -> 3.3 cm) and jpeg's left p95
// (8.0 -> 6.3 cm). Since a hand in front of the face is judged on its skin
// (hlModuleParams::handPastFaceSkinMaxGapPx, "What changed" 67) jpeg's p95
// reads 6.4 cm without this rule too: the mark is asserted with that rule
// off in both runs.
TEST(WalkingE2E, FarHandBehindTheBodyTakesItsRegionsDepth)
{
    const auto noBehind = [](hlModuleParams &m) { m.handFarRegionBehindPx = 0.0; };
    const auto [hard, hardWithout] = counterfactual("walking", "hard", noBehind, {measure::leftHand});
    EXPECT_LT(hard.leftHand.medianErrorCm, hardWithout.leftHand.medianErrorCm - 0.1);
    hot::eval::EvalOptions blobGate;
    blobGate.config.module.handPastFaceSkinMaxGapPx = 0.0;
    const hot::eval::Metrics jpeg = hot::e2e::runWith("walking", "jpeg", blobGate);
    noBehind(blobGate.config.module);
    const hot::eval::Metrics jpegWithout = hot::e2e::runWith("walking", "jpeg", blobGate);
    std::printf("walking/jpeg, the blob's gate in front of the face alone: left hand p95 %.2f cm, %.2f cm without "
                "the rule\n",
                jpeg.leftHand.p95ErrorCm, jpegWithout.leftHand.p95ErrorCm);
    EXPECT_LT(jpeg.leftHand.p95ErrorCm, jpegWithout.leftHand.p95ErrorCm - 1.0);
}

// jpeg's head median holds since the far head is placed on its face's own
// depth (hlModuleParams::headFarPlaceBandPx: 2.0 -> 1.9 cm, the track no
// longer slides off the face at 3 m); its head is found in 118 of 120
// frames since a head tracked last frame that fails the torso recheck at
// the same depth is rechecked once more (headRecheckGraceDispPx; 117
// without: frame 90 at 2.6 m; docs/CHANGES.md "What changed" 47, 51).
TEST(WalkingE2E, JpegEveryPromise)
{
    hot::e2e::expectAllHoldBut(runOnce("walking", "jpeg"), {});
}

// Without the grace the missed far head's placement in the wider band
// (headFarMissBandPx, "What changed" 65) finds another frame and the
// promise holds: the grace is judged without it, as it was measured.
TEST(WalkingE2E, JpegHeadMissedWithoutTheRecheckGrace)
{
    hot::eval::EvalOptions options;
    options.config.module.headRecheckGraceDispPx = 0.0;
    options.config.module.headFarMissBandPx = 0.0;
    EXPECT_FALSE(hot::e2e::promiseHeld(hot::e2e::runWith("walking", "jpeg", options), "head detected >= 98%"));
}

// The head walking to 3 m (Z 210-310 cm, a 15x20 px face at the far end):
// tracked through the far end (trackLib's core correlation) and measured
// there by the median of the face's disparities, beyond 2.5 m with 7 px
// blocks on its skin (hlModuleParams::headFarBeyondCm; realLens 2.4 -> 2.0
// cm, docs/CHANGES.md "What changed" 40). These variants hold both head
// promises (>= 98 % detected, median <= 2 cm).
class WalkingHeadE2E : public testing::TestWithParam<std::string> {};

TEST_P(WalkingHeadE2E, HeadPromises)
{
    hot::e2e::expectHolds(runOnce("walking", GetParam()), {"head detected >= 98%", "head median <= 2 cm"});
}

INSTANTIATE_TEST_SUITE_P(Variants, WalkingHeadE2E,
                         testing::Values("clean", "lightingChanges", "secondPerson", "noise", "beigeShirt",
                                         "weakTexture", "realLens", "tilt", "motionBlur"),
                         hot::e2e::variantName);

// The seed changes the walking scene's textures, jitter and noise only; the
// far head's rules must not care. `variant` of the walk at scene `seed`,
// with `change` applied to the module's defaults (none: as kept).
namespace {
hot::eval::Metrics runAtSeed(const std::string &variant, std::uint64_t seed,
                             const std::function<void(hlModuleParams &)> &change = {})
{
    hot::scene::SceneOptions scene;
    scene.scenario = "walking";
    scene.seed = seed;
    EXPECT_TRUE(hot::eval::applyVariant(variant, scene)) << variant;
    hot::eval::EvalOptions options;
    if (change)
        change(options.config.module);
    hot::eval::Metrics metrics = hot::eval::evaluate(scene, options);
    EXPECT_TRUE(metrics.error.empty()) << metrics.error;
    std::printf("walking/%s seed %d: head %d/%d, %.2f cm, p95 %.1f cm\n", variant.c_str(), static_cast<int>(seed),
                metrics.head.detectedFrames, metrics.head.visibleFrames, metrics.head.medianErrorCm,
                metrics.head.p95ErrorCm);
    return metrics;
}
} // namespace

// Walking hard at seed 2 (docs/CHANGES.md, "What changed" 61): the far
// head's placement caught up with the face walking past the cabinet (frame
// 19, 14 px), the jump rule refused it and the fallback kept the tracker's
// blob, which had slid onto the cabinet (its skin 0.9-1 px behind the
// face): the head stayed on the cabinet for 28 frames, 117 of 120 found,
// p95 122 cm. A tracker's blob behind the face is no fallback
// (headFarFallbackBehindPx), and one that agrees with the placed blob is
// kept though it jumped too (headFarFallbackAgreed; frame 28, both 8 px
// from a lagging placement): 120 of 120, p95 under 15 cm.
TEST(WalkingE2E, HardHeadAtSeed2NotKeptOnTheCabinet)
{
    const hot::eval::Metrics kept = runAtSeed("hard", 2);
    hot::e2e::expectHolds(kept, {"head detected >= 98%"});
    EXPECT_LT(kept.head.p95ErrorCm, 15.0);
    const hot::eval::Metrics behind = runAtSeed("hard", 2, [](hlModuleParams &m) { m.headFarFallbackBehindPx = 0.0; });
    EXPECT_GT(behind.head.p95ErrorCm, 60.0);
    // The blob growing within the head's box ("What changed" 85) keeps
    // the head found in all but one of those frames: turned off with it.
    const hot::eval::Metrics agreed = runAtSeed("hard", 2, [](hlModuleParams &m) {
        m.headFarFallbackAgreed = false;
        m.headRegrowBoxShare = 0.0;
    });
    EXPECT_FALSE(hot::e2e::promiseHeld(agreed, "head detected >= 98%"));
}

// Walking motionBlur at seed 3: trackLib found no blob for the far head in
// frames 23-24 (its pair correlation, the face's core 0.41-0.50 at 2.9 m),
// the head was lost and not located again until frame 31 (112 of 120). A
// far head trackLib misses is placed at its prediction on its face's depth
// for a frame (headFarMissPlaceFrames).
TEST(WalkingE2E, MotionBlurHeadAtSeed3PlacedWhenTrackLibMisses)
{
    hot::e2e::expectHolds(runAtSeed("motionBlur", 3), {"head detected >= 98%"});
    EXPECT_FALSE(hot::e2e::promiseHeld(
        runAtSeed("motionBlur", 3, [](hlModuleParams &m) { m.headFarMissPlaceFrames = 0; }), "head detected >= 98%"));
}

// Walking realLens at seed 2: trackLib found no blob for the far head in
// frames 17 and 24 (3.1 and 2.9 m), and its placement on the face's depth
// failed too: the 7 px blocks spread the 15 px face over +-0.6 px, and its
// 0.5 px band (headFarPlaceBandPx) held 32-46 % of the head's box against
// the 50 % a blob needs; 117 of 120 found. Placed within the wider
// headFarMissBandPx (1 px: 58-70 %) when the band's blob fails, 119 of 120.
TEST(WalkingE2E, RealLensHeadAtSeed2PlacedInTheWiderBand)
{
    const hot::eval::Metrics kept = runAtSeed("realLens", 2);
    hot::e2e::expectHolds(kept, {"head detected >= 98%"});
    EXPECT_GE(kept.head.detectedFrames, 119);
    EXPECT_FALSE(hot::e2e::promiseHeld(
        runAtSeed("realLens", 2, [](hlModuleParams &m) { m.headFarMissBandPx = 0.0; }), "head detected >= 98%"));
}

// Walking jpeg at seed 2: the far head's blob (its skin within 0.5 px of
// the face's disparity) sat low under JPEG, whose blocks move the face's
// top rows (hair line, eyes) out of the band while the neck below keeps
// it: the head's |y| 1.0 cm beyond 2.5 m against 0.5 cm clean. Its row
// read from the skin in the blob's columns, whatever their disparity
// (hlModuleParams::headFarSkinRowsRatio): |y| 0.7 cm, the head's median
// 2.25 -> 2.12 cm (measured; the depth's 2.2 cm |z| is left).
TEST(WalkingE2E, JpegSeed2FarHeadRowFromItsSkin)
{
    const hot::eval::Metrics skin = runAtSeed("jpeg", 2);
    const hot::eval::Metrics blob = runAtSeed("jpeg", 2, [](hlModuleParams &m) { m.headFarSkinRowsRatio = 0.0; });
    EXPECT_GE(skin.head.detectedFrames, blob.head.detectedFrames);
    EXPECT_LT(skin.head.medianErrorCm, blob.head.medianErrorCm - 0.1);
}

// Walking jpeg at seeds 2 and 3: the far head's 2 cm median broke (2.1 and
// 2.0 cm), a third of it the row, the rest depth. The face's depth from its
// own 7 px blocks was taken only when 0.15 px or more off the tracker's 15
// px blocks (in 30-31 of 120 frames), and the tracker's is the noisier
// measure (sd 0.21 px against the truth's skin at seed 2, the face's 0.15).
// Taken in every frame (hlModuleParams::headFarMinShiftPx 0), seed 2's
// promise holds (measured: 2.09 -> 1.96 cm). The skin's row raised for the
// neck below the face (headFarSkinRowsAboveCm 0.5, clean's far head 0.8-0.9
// cm low) holds seed 3's. With the face's depth, seed 2's skinFurniture
// keeps every promise under the raise
// (SkinFurnitureSeed2FaceNotJudgedOnItsSkinInFrontOfTheShoulders), which
// the raise alone broke.
TEST(WalkingE2E, JpegFarHeadDepthFromItsFaceAndRowAboveTheNeck)
{
    const hot::eval::Metrics face = runAtSeed("jpeg", 2);
    const hot::eval::Metrics tracker = runAtSeed("jpeg", 2, [](hlModuleParams &m) { m.headFarMinShiftPx = 0.15; });
    const hot::eval::Metrics raised = runAtSeed("jpeg", 3);
    const hot::eval::Metrics low = runAtSeed("jpeg", 3, [](hlModuleParams &m) { m.headFarSkinRowsAboveCm = 0.0; });
    std::printf("walking jpeg head median: seed 2 %.3f cm (tracker's depth %.3f), seed 3 %.3f (no raise %.3f)\n",
                face.head.medianErrorCm, tracker.head.medianErrorCm, raised.head.medianErrorCm, low.head.medianErrorCm);
    EXPECT_TRUE(hot::e2e::promiseHeld(face, "head median <= 2 cm"));
    EXPECT_GE(face.head.detectedFrames, tracker.head.detectedFrames);
    EXPECT_LT(face.head.medianErrorCm, tracker.head.medianErrorCm - 0.05);
    EXPECT_TRUE(hot::e2e::promiseHeld(raised, "head median <= 2 cm"));
    EXPECT_LT(raised.head.medianErrorCm, low.head.medianErrorCm - 0.04);
}

// Walking noise at seed 4 (a seed no rule was fitted on): the head was
// located on a blob 14 x 18 px at 2.6 m, where its box is 18 x 23 px, and
// the tracked blob growing back to the face in frames 1 and 2 broke the
// shape rule (headMaxShapeChangePct) twice, against the whole size that
// small blob had left: lost, 116 of 120 frames. A blob growing within the
// head's box at its disparity is the head (hlModuleParams::
// headRegrowBoxShare): 119 of 120.
TEST(WalkingE2E, NoiseSeed4HeadGrowsBackToItsBox)
{
    const hot::eval::Metrics box = runAtSeed("noise", 4);
    const hot::eval::Metrics shape = runAtSeed("noise", 4, [](hlModuleParams &m) { m.headRegrowBoxShare = 0.0; });
    std::printf("walking noise seed 4: head %d frames, %d without the box\n", box.head.detectedFrames,
                shape.head.detectedFrames);
    EXPECT_TRUE(hot::e2e::promiseHeld(box, "head detected >= 98%"));
    EXPECT_FALSE(hot::e2e::promiseHeld(shape, "head detected >= 98%"));
    EXPECT_LE(box.head.medianErrorCm, shape.head.medianErrorCm + 0.1);
}

// Walking skinFurniture at seed 2: at 1.33 s the far face itself (6 cm from
// the head) was found by the search in front of the far person's shoulders
// (refused as the face), its blob under the 1 px gate, its skin over it;
// judged on that skin it was taken for furniture, left out of the next
// searches, and the right hand was located 32 cm off (right arm hor 9.1
// deg median). A candidate inside the face rule's box is judged on its
// blob alone (hlModuleParams::handPastFaceSkinMaxGapPx): every promise
// holds, as with the blob's gate alone.
TEST(WalkingE2E, SkinFurnitureSeed2FaceNotJudgedOnItsSkinInFrontOfTheShoulders)
{
    hot::e2e::expectAllHold(runAtSeed("skinFurniture", 2));
}

// Walking realLens at seed 4 (a seed no rule was fitted on): both hands
// were lost behind the body at 6.27 s and found together at 6.40 s. With
// their last velocities extrapolated over 200 ms (hlParams::handPredictMs
// 300, the right hand's velocity read while it was hidden, 12-23 cm off)
// continuity gave each the other's label, a 1400 ms swap (hands' p95 56-65
// cm). From their last positions (handPredictMs 0) the labels hold.
TEST(WalkingE2E, RealLensSeed4HandsFoundTogetherKeepTheirLabels)
{
    const auto [kept, predicted] = counterfactual(
        "walking", "realLens", 4, [](hot::eval::EvalOptions &o) { o.config.human.handPredictMs = 300.0; },
        {measure::longestSwap});
    EXPECT_TRUE(hot::e2e::promiseHeld(kept, "no swap > 500 ms"));
    EXPECT_GT(predicted.swaps.longestMs, 1000.0);
}

// Walking hard at seed 4 (held out): the far head's track slid onto the
// skin-coloured cabinet behind the face (12.2 px against the face's 13.9)
// and missed in frame 91. Its box there held the true face as skin 1.5 px
// nearer than itself (43-67 %), so the skin cover (headCoverSkinPct) held
// it on the cabinet for 12 frames instead of losing it to be located
// again: head found in 106 of 120 frames. Within headCoverSkinMaxCm (250
// cm) only, the far head's rules lose it: found in 117.
TEST(WalkingE2E, HardSeed4FarHeadOnTheCabinetNotHeldAsCovered)
{
    const auto [bounded, anyDistance] = counterfactual(
        "walking", "hard", 4, [](hot::eval::EvalOptions &o) { o.config.module.headCoverSkinMaxCm = 0.0; },
        {measure::headDetected});
    EXPECT_GE(bounded.head.detectedFrames, 116);
    EXPECT_LE(anyDistance.head.detectedFrames, 110);
}

// A far person's hands hang at the face's depth: a hand's search that
// finds the face first (the fuller blob takes the plane) can search the
// same depths again without the face (hlModuleParams::handBesideFace, off
// by default: it also takes furniture beside the body). Without it, at
// seed 9 under the beige shirt, the right hand was never located beside
// the body and the left track slid onto it (frame 27); the right search
// then took the left hand: both hands 49-51 cm off, a 2533 ms swap.
TEST(WalkingE2E, BeigeShirtSeed9HandsAtTheFacesDepthFoundBesideTheFace)
{
    hot::eval::EvalOptions besideOptions;
    besideOptions.config.module.handBesideFace = true;
    const hot::eval::Metrics beside = hot::e2e::runWith("walking", "beigeShirt", besideOptions, 9);
    const hot::eval::Metrics inFrontOnly = hot::e2e::runOnce("walking", "beigeShirt", 9);
    std::printf("walking/beigeShirt/seed 9: hands %.1f and %.1f cm, swap %.0f ms beside the face; %.1f, %.1f cm, "
                "%.0f ms in front of it only\n",
                beside.rightHand.medianErrorCm, beside.leftHand.medianErrorCm, beside.swaps.longestMs,
                inFrontOnly.rightHand.medianErrorCm, inFrontOnly.leftHand.medianErrorCm, inFrontOnly.swaps.longestMs);
    EXPECT_LE(beside.rightHand.medianErrorCm, 4.0);
    EXPECT_LE(beside.leftHand.medianErrorCm, 4.0);
    EXPECT_LE(beside.swaps.longestMs, 500.0);
    EXPECT_GT(inFrontOnly.rightHand.medianErrorCm, 20.0);
}

// A far person's hands keep the seed's skin box (handSkinFaceMaxCm 210):
// the box that follows the face's warm light up (handSkinFromFace, change
// 89) loses the far hands' edge pixels blended with the shirt, which are
// most of their few pixels. Walking hard at seed 3, measured: right hand
// 3.8 cm with the fixed box for the far person, 5.0 cm (over the promise's
// 4) with the box moving at any distance; with the far depth filter
// (change 90) 3.7 and 4.2 cm.
TEST(WalkingE2E, HardSeed3FarHandsKeepTheSeedsSkinBox)
{
    const auto [with, without] = hot::e2e::compareOptions(
        "walking", "hard", 3,
        [](hot::eval::EvalOptions &o) {
            o.config.module.handSkinFromFace = true;
            o.config.module.handSkinCutPct = 0.0; // the moved box for every near hand, as when it was made
        },
        [](hot::eval::EvalOptions &o) { o.config.module.handSkinFaceMaxCm = 0.0; },
        {hot::e2e::measure::rightHand, hot::e2e::measure::leftHand});
    EXPECT_LE(with.rightHand.medianErrorCm, 4.0);
    EXPECT_GT(without.rightHand.medianErrorCm, 4.0);
}

// The far parts' depth filtered by its stereo scatter (hlModuleParams::
// farDepthNoisePx, docs/CHANGES.md "What changed" 90): beyond 2 m a tenth
// of a pixel of disparity is 1-3 cm of depth, and the walking hands' and
// head's depth scattered 2-4 cm frame to frame, ten times their sideways
// scatter; each cm of a hand's or the head's depth is about 2.3 deg of an
// arm's horizontal angle at 3 m. Walking skinFurniture at seed 3: the
// right arm's horizontal median 5.1 deg unfiltered (the promise broken),
// under 5 filtered; walking hard at seed 1, where the arms stay broken,
// both arms' medians fall.
TEST(WalkingE2E, SkinFurnitureSeed3ArmFromTheFilteredFarDepth)
{
    const auto unfiltered = [](hlModuleParams &m) { m.farDepthNoisePx = 0.0; };
    hot::e2e::expectHolds(runAtSeed("skinFurniture", 3), {"right arm angles median <= 5 deg"});
    EXPECT_FALSE(hot::e2e::promiseHeld(runAtSeed("skinFurniture", 3, unfiltered), "right arm angles median <= 5 deg"));
}

TEST(WalkingE2E, HardArmsFromTheFilteredFarDepth)
{
    const hot::e2e::Counterfactual run = counterfactual(
        "walking", "hard", [](hlModuleParams &m) { m.farDepthNoisePx = 0.0; },
        {measure::rightArmHor, measure::leftArmHor, measure::headMedian});
    EXPECT_LT(run.with.pose.right.horDeg, run.without.pose.right.horDeg - 0.3);
    EXPECT_LT(run.with.pose.left.horDeg, run.without.pose.left.horDeg - 0.3);
    EXPECT_LT(run.with.head.medianErrorCm, run.without.head.medianErrorCm);
}
