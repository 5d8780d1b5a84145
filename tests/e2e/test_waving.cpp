// test_waving.cpp - end-to-end promises on the waving hand (2 Hz beside the head).
#include "e2e.h"

using hot::e2e::runOnce;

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
