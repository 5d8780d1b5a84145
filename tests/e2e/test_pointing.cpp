// test_pointing.cpp - end-to-end promises on pointing at the board behind the camera from 2 m.
#include "e2e.h"

using hot::e2e::runOnce;

// While the straight right arm points at a target, the point the stream
// reports on the board (Z = -50 cm) is within 20 cm median of the target
// (the promise, for a person 2 m away), with the head and the pointing
// hand within 2 and 4 cm median.
class PointingE2E : public testing::TestWithParam<std::string> {};

TEST_P(PointingE2E, PointingOnTheBoard)
{
    const hot::eval::Metrics &m = runOnce("pointing", GetParam());
    hot::e2e::expectAllHold(m); // also the resting left hand within 4 cm, no swap
    // reported in most frames the truth points: a pointing reported rarely would say little
    EXPECT_GE(m.pointing.reportedFrames, m.pointing.truthFrames / 2);
}

INSTANTIATE_TEST_SUITE_P(Variants, PointingE2E,
                         testing::Values("clean", "beigeShirt", "noise", "motionBlur", "weakTexture", "realLens",
                                         "lightingChanges", "secondPerson", "skinFurniture", "jpeg", "tilt",
                                         "hard", "bareForearms"),
                         hot::e2e::variantName);

// A located hand whose end lies on the other hand's measured point is the
// other hand's forearm (hlModuleParams::handLocateEndOffOther). Scene seed
// 2 in the hard room: with the covered head held (headCoverSkinPct) the
// head is tracked on while the right arm is raised before the face, and the
// left hand's search took the blob on the right forearm, its end 2 cm from
// the right hand: a 3267 ms swap, both hands 34-51 cm off, the pointing
// 604 cm off. Refused, every promise of the row holds.
TEST(PointingRule, HandEndingOnTheOtherHandIsNotLocated)
{
    hot::eval::EvalOptions off;
    off.config.module.handLocateEndOffOther = false;
    const hot::eval::Metrics &with = runOnce("pointing", "hard", 2);
    const hot::eval::Metrics without = hot::e2e::runWith("pointing", "hard", off, 2);
    std::printf("pointing/hard/seed 2: longest swap %.0f ms, left hand %.1f cm; %.0f ms, %.1f cm without the rule\n",
                with.swaps.longestMs, with.leftHand.medianErrorCm, without.swaps.longestMs,
                without.leftHand.medianErrorCm);
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
    EXPECT_GT(without.leftHand.medianErrorCm, 10.0);
}
