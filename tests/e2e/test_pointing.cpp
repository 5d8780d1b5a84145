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
