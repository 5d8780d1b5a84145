// test_typing.cpp - end-to-end promises on the seated typing scene, clean and with single hard cases.
#include "e2e.h"

using hot::e2e::runOnce;

// Every promise of the work item that applies to typing holds: head found
// in >= 98 % of the frames where it is visible, head within 2 cm and hands
// within 4 cm median of their truth centroids, no left/right swap longer
// than 500 ms, arm angles within 5 degrees median, and the priority
// threshold of table 4.6 for agitation without motion (medium). The bounds
// are the promises themselves. The variants are those under which all of
// them hold today (hot_eval's table, docs/BENCHMARKS.md, has the others):
// skinFurniture since the head's extent is its own connected skin and a
// hand tracked onto the cabinet's alias is dropped, lightingChanges since
// the hand size rule refuses the desk's slice in front of the face, hard
// since a located hand is its arm's end, not the bare forearm found behind
// it (handLocateArmEnd: left hand 18.1 -> 3.5 cm median).
class TypingE2E : public testing::TestWithParam<std::string> {};

TEST_P(TypingE2E, AllPromisesHold)
{
    hot::e2e::expectAllHold(runOnce("typing", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Variants, TypingE2E,
                         testing::Values("clean", "beigeShirt", "jpeg", "noise", "motionBlur", "secondPerson",
                                         "weakTexture", "realLens", "tilt", "bareForearms", "skinFurniture",
                                         "lightingChanges", "hard"),
                         hot::e2e::variantName);
