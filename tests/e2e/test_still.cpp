// test_still.cpp - end-to-end promises on the still standing person, clean, in the hard room and per hard case.
#include "e2e.h"

using hot::e2e::counterfactual;
using hot::e2e::runOnce;
namespace measure = hot::e2e::measure;

// The head is found in >= 98 % of the visible frames and tracked within
// 2 cm median of its centroid; the priority threshold of a person who does
// not move is medium (table 4.6 leaves the case out; docs/HMLIB.md says why
// medium). Bounds are the work item's promises.
class StillE2E : public testing::TestWithParam<std::string> {};

TEST_P(StillE2E, HeadAndThreshold)
{
    hot::e2e::expectHolds(runOnce("still", GetParam()),
                          {"head detected >= 98%", "head median <= 2 cm", "priority threshold medium", "no swap > 500 ms"});
}

INSTANTIATE_TEST_SUITE_P(Variants, StillE2E,
                         testing::Values("clean", "hard", "bareForearms", "skinFurniture", "beigeShirt",
                                         "lightingChanges", "jpeg", "noise", "motionBlur", "secondPerson",
                                         "weakTexture", "realLens", "tilt"),
                         hot::e2e::variantName);

// Short sleeves: the resting left arm is bent towards the camera, its skin
// spans only 12-13 cm from the shoulder but covers twice a hand's area
// (hlModuleParams::forearmMinAreaCm2): the hand is its end, within 4 cm
// median (10.1 -> 2.7 cm) with its arm's angles within 5 degrees. The right
// hand's end is found on its arm's skin matched per tile as one region
// (hlModuleParams::handEndTilePx): 4.1 -> 3.5 cm; its depth is measured
// also on the hand's own pixels at the arm's end, without the wrist's
// (hlModuleParams::handDepthBandCm): its arm's horizontal angle 5.0 -> 5
// deg (at the bound).
TEST(StillE2EBareForearms, HandsAtTheirEnds)
{
    hot::e2e::expectHolds(runOnce("still", "bareForearms"),
                          {"left hand median <= 4 cm", "left arm angles median <= 5 deg", "right hand median <= 4 cm",
                           "right arm angles median <= 5 deg"});
}

// The hard room (short sleeves among the rest): the right hand within 4 cm
// (4.7 -> 3.3 -> 2.5 cm, the tiles and the hand's own pixels as above),
// its arm's angles within 5 degrees (hor 6.6 -> 5 deg). Its blob is 7-8 px
// at 2 m, as small as walking's far hands: with the far hands' rules on it
// (hlModuleParams::handFarBeyondCm 0, the blob's size alone) and the far
// depth from the region alone (handFarRegionWeight 1) the arm reads hor
// 5.0 deg, just over the promise (docs/CHANGES.md "What changed" 44);
// with the far depth the mean of region and blocks (change 45) the far
// rules on it no longer break it. Since the head's centroid lies 4.0 cm
// behind the face ("What changed" 59; 3.5 before) the arm holds either way
// (4.4 deg; its angle is read from the head): the far rules' mark on this
// 2 m hand is now its p95, 6.1 cm as kept against 6.6 with them. The
// counterfactual keeps the hands' seed box (handSkinFromFace off), as when
// it was made: with the box that follows the face (change 91) the p95 reads
// 4.8 cm either way.
TEST(StillE2EHard, RightHandAtItsEnd)
{
    hot::e2e::expectHolds(runOnce("still", "hard"), {"right hand median <= 4 cm", "right arm angles median <= 5 deg"});
    const auto [with, without] = hot::e2e::compareOptions(
        "still", "hard", 1, [](hot::eval::EvalOptions &o) { o.config.module.handSkinFromFace = false; },
        [](hot::eval::EvalOptions &o) {
            o.config.module.handFarBeyondCm = 0.0;
            o.config.module.handFarRegionWeight = 1.0;
        },
        {hot::e2e::measure::rightHand, hot::e2e::measure::rightHandP95, hot::e2e::measure::rightArmHor});
    EXPECT_LT(with.rightHand.p95ErrorCm, without.rightHand.p95ErrorCm - 0.3)
        << "still hard with the far rules on a 2 m hand";
}

// The resting hands lie against the shirt, under the tracker's stereo block
// at 320x240; the module measures them on their own skin pixels (hlModule
// handBlockPx; a hand alone also as one region, handRegionCostCap: still
// tilt's right arm hor 5.1 -> 1 deg), and every promise holds: both hands within 4 cm median, arm
// angles within 5 degrees. Variants: those where it holds (docs/BENCHMARKS.md).
class StillAllE2E : public testing::TestWithParam<std::string> {};

TEST_P(StillAllE2E, AllPromisesHold)
{
    hot::e2e::expectAllHold(runOnce("still", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Variants, StillAllE2E,
                         testing::Values("clean", "beigeShirt", "lightingChanges", "noise", "motionBlur", "realLens",
                                         "secondPerson", "weakTexture", "skinFurniture", "jpeg", "tilt", "hard",
                                         "bareForearms"),
                         hot::e2e::variantName);

// Scene seed 3, short sleeves: the resting right hand's depth on its own
// pixels at the arm's end (its fingers, 0.6-0.8 px nearer than the window's
// skin, 2-3.7 cm too near) or on its window (the wrist behind it, 2-3.6 cm
// too far) flipped on the 0.65 px that took the band alone: the arm's
// horizontal angle 7.1 deg. The two weighed together
// (hlModuleParams::handDepthBandWeight), within 1.2 px of each other, give
// the hand's depth in every frame: within 2 cm, its arm within 4 deg.
// Since the arm across the body is judged by its length in the image
// (hlModuleParams::forearmMinSpanCm) the frames judged alone are at the
// arm's end too, on the short band, and the band alone costs less: 2.5 cm
// and 3.7 deg (7.1 deg before).
TEST(StillE2EBareForearms, SeedThreeRightHandBetweenItsFingersAndWrist)
{
    hot::e2e::expectHolds(runOnce("still", "bareForearms", 3),
                          {"right hand median <= 4 cm", "right arm angles median <= 5 deg"});
    const auto [with, without] = counterfactual("still", "bareForearms", 3,
                                                [](hot::eval::EvalOptions &o) {
                                                    o.config.module.handDepthBandWeight = 1.0;
                                                    o.config.module.handDepthBandMaxGapPx = 0.65;
                                                },
                                                {measure::rightHand, measure::rightArmHor});
    EXPECT_LT(with.rightHand.medianErrorCm, 2.5);
    EXPECT_LT(with.pose.right.horDeg, 4.0);
    EXPECT_GT(without.pose.right.horDeg, with.pose.right.horDeg + 0.5);
    EXPECT_GT(without.rightHand.medianErrorCm, with.rightHand.medianErrorCm + 0.4);
}

// Scene seed 3, the hard room: the resting right forearm lies across the
// body from its bent elbow, its skin 13-16 cm from the shoulder (JPEG
// takes the elbow's end off the 15-17 cm of bareForearms alone), under
// forearmMinExtentCm, and 74-93 cm2, under forearmMinAreaCm2: the hand was
// judged alone in 38 of 90 frames and measured at the tracker's blob,
// 2.7 cm too deep, its arm hor 8.4 deg in those frames (6.3 median). The
// skin is 12-14 cm long in the image, a hand alone 2-10
// (hlModuleParams::forearmMinSpanCm): the hand is the arm's end.
TEST(StillE2EHard, SeedThreeRightForearmAcrossTheBody)
{
    hot::e2e::expectHolds(runOnce("still", "hard", 3),
                          {"right hand median <= 4 cm", "right arm angles median <= 5 deg"});
    const auto [with, without] = counterfactual(
        "still", "hard", 3, [](hot::eval::EvalOptions &o) { o.config.module.forearmMinSpanCm = 0.0; },
        {measure::rightHand, measure::rightArmHor});
    EXPECT_LT(with.pose.right.horDeg, 5.0);
    EXPECT_GT(without.pose.right.horDeg, 5.5);
    EXPECT_LT(with.rightHand.medianErrorCm, without.rightHand.medianErrorCm - 0.3);
}
