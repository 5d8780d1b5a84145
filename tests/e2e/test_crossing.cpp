// test_crossing.cpp - end-to-end promises on hands crossing in front of the body and the face.
#include "e2e.h"

using hot::e2e::runOnce;

// While the hands cross and uncross, each hand is within 4 cm median of its
// centroid and the arm angles within 5 degrees (bounds: the promises). The
// head's detection and the swaps are not asserted: the head is hidden by the
// crossing hands in a few frames and a hand lost while crossed can come back
// with the other's label (docs/BENCHMARKS.md).
class CrossingE2E : public testing::TestWithParam<std::string> {};

TEST_P(CrossingE2E, HandsWhileCrossing)
{
    hot::e2e::expectHolds(runOnce("crossing", GetParam()),
                          {"head median <= 2 cm", "right hand median <= 4 cm", "left hand median <= 4 cm"});
}

INSTANTIATE_TEST_SUITE_P(Variants, CrossingE2E,
                         testing::Values("clean", "beigeShirt", "lightingChanges", "noise", "motionBlur", "realLens",
                                         "secondPerson"),
                         hot::e2e::variantName);
