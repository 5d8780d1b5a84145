// test_still.cpp - end-to-end promises on the still standing person, clean, in the hard room and per hard case.
#include "e2e.h"

using hot::e2e::runOnce;

// The head is found in >= 98 % of the visible frames and tracked within
// 2 cm median of its centroid; the priority threshold of a person who does
// not move is medium (table 4.6 leaves the case out; docs/HMLIB.md says why
// medium). Bounds are the work item's promises. (The resting hands are not
// asserted: they lie against the shirt and are measured 10-13 cm too deep,
// see docs/BENCHMARKS.md.)
class StillE2E : public testing::TestWithParam<std::string> {};

TEST_P(StillE2E, HeadAndThreshold)
{
    hot::e2e::expectHolds(runOnce("still", GetParam()),
                          {"head detected >= 98%", "head median <= 2 cm", "priority threshold medium", "no swap > 500 ms"});
}

INSTANTIATE_TEST_SUITE_P(Variants, StillE2E,
                         testing::Values("clean", "hard", "bareForearms", "skinFurniture", "beigeShirt",
                                         "lightingChanges", "jpeg", "noise", "motionBlur", "secondPerson",
                                         "weakTexture", "realLens"),
                         hot::e2e::variantName);
