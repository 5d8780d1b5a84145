// test_pointing.cpp - end-to-end promises on pointing at the board behind the camera from 2 m.
#include "e2e.h"

using hot::e2e::counterfactual;
using hot::e2e::runOnce;
namespace measure = hot::e2e::measure;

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
// 604 cm off. Refused, every promise of the row holds. Since the merge of
// changes 70-74 the run without the rule is milder (measured there: a 267
// ms swap and the left hand's p95 53 cm, against 0 ms and 3.7 cm with it),
// so the test asserts that difference. Since crossed hands are named by
// where their arms lead (handArmLeadCm, CHANGES.md 77) that rule refuses
// the same blob (its skin leads to the other shoulder): the counterfactual
// turns both off. Both runs keep the hands' seed box (handSkinFromFace
// off), as when the rules were made: with the box that follows the face
// (change 91) the left hand's p95 reads 29 cm with them, 53 without.
TEST(PointingRule, HandEndingOnTheOtherHandIsNotLocated)
{
    const auto [with, without] = hot::e2e::compareOptions(
        "pointing", "hard", 2, [](hot::eval::EvalOptions &o) { o.config.module.handSkinFromFace = false; },
        [](hot::eval::EvalOptions &o) {
            o.config.module.handLocateEndOffOther = false;
            o.config.module.handArmLeadCm = 0.0;
        },
        {measure::longestSwap, measure::leftHandP95});
    hot::e2e::expectAllHold(with);
    EXPECT_LE(with.leftHand.p95ErrorCm, 10.0);
    EXPECT_GT(without.leftHand.p95ErrorCm, 20.0);
    EXPECT_GT(without.swaps.longestMs, 200.0);
}
