// test_crossing.cpp - end-to-end promises on hands crossing in front of the body and the face.
#include "e2e.h"

using hot::e2e::counterfactual;
using hot::e2e::runOnce;
namespace measure = hot::e2e::measure;

// While the hands cross and uncross, each hand is within 4 cm median of its
// centroid and the arm angles within 5 degrees (bounds: the promises).
class CrossingE2E : public testing::TestWithParam<std::string> {};

TEST_P(CrossingE2E, HandsWhileCrossing)
{
    hot::e2e::expectHolds(runOnce("crossing", GetParam()),
                          {"head median <= 2 cm", "right hand median <= 4 cm", "left hand median <= 4 cm"});
}

INSTANTIATE_TEST_SUITE_P(Variants, CrossingE2E,
                         testing::Values("clean", "beigeShirt", "lightingChanges", "noise", "motionBlur", "realLens",
                                         "secondPerson", "weakTexture", "tilt", "bareForearms"),
                         hot::e2e::variantName);

// The labels follow the hands through the crossing (no swap over 500 ms):
// a hand passing in front of the face keeps being tracked, a lost hand is
// searched for on the other side while the hands are crossed, and the head
// hidden by a hand stays occluded instead of lost (docs/HMLIB.md).
class CrossingLabelsE2E : public testing::TestWithParam<std::string> {};

TEST_P(CrossingLabelsE2E, NoSwap)
{
    hot::e2e::expectHolds(runOnce("crossing", GetParam()), {"no swap > 500 ms"});
}

INSTANTIATE_TEST_SUITE_P(Variants, CrossingLabelsE2E, testing::Values("noise", "realLens", "tilt", "bareForearms"),
                         hot::e2e::variantName);

// Every promise, the head's detection and the swaps included; the hard
// room too since changes 45, 46 and 48 together (docs/BENCHMARKS.md).
class CrossingAllE2E : public testing::TestWithParam<std::string> {};

TEST_P(CrossingAllE2E, AllPromises)
{
    hot::e2e::expectAllHold(runOnce("crossing", GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Variants, CrossingAllE2E,
                         testing::Values("clean", "hard", "skinFurniture", "beigeShirt", "lightingChanges",
                                         "jpeg", "noise", "motionBlur", "realLens", "secondPerson", "weakTexture",
                                         "tilt", "bareForearms"),
                         hot::e2e::variantName);

// A tracked hand does not jump (hlModuleParams::handMaxSpeedCmS): with the
// rig tilted, a hand's measured location moved more than 300 cm/s in one
// frame (the rendered hands move at most 230) when the tracking window held
// the other hand or the arm. Rejected, the hand is lost and located again.
// Since change 60 the lone hand's relabelling (hlParams::handLoneMemoryMs,
// off by default since change 82, as in the counterfactual below) also
// repaired seed 1's swap: without both rules the right hand carries the
// left one's label for 1600 ms (3800 ms before the jump rule,
// hlModuleParams::handJumpOntoOtherCm), without either one alone for none.
// At seed 3 the speed rule alone keeps the head: found in 92 of 92 visible
// frames with it, 90 without. Since a head covered by skin nearer than its
// face is held without a tracked hand (hlModuleParams::headCoverSkinPct,
// "What changed" 72) the head held keeps both (no swap at seed 1, 92 of 92
// at seed 3 without the rules): the counterfactuals turn it off too.
TEST(CrossingRule, TrackedHandDoesNotJump)
{
    const auto noSpeed = [](hot::eval::EvalOptions &o) {
        o.config.module.handMaxSpeedCmS = 0.0;
        o.config.module.headCoverSkinPct = 0.0;
    };
    const auto [with, without] = counterfactual("crossing", "tilt", 1,
                                                [&noSpeed](hot::eval::EvalOptions &o) {
                                                    noSpeed(o);
                                                    o.config.human.handLoneMemoryMs = 0.0;
                                                },
                                                {measure::longestSwap});
    const auto [atSeed3, atSeed3NoSpeed] = counterfactual("crossing", "tilt", 3, noSpeed, {measure::headDetected});
    EXPECT_LE(with.swaps.longestMs, 500.0);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
    EXPECT_GE(atSeed3.head.detectionRate, 0.98);
    EXPECT_LT(atSeed3NoSpeed.head.detectionRate, 0.98);
}

// A hand's track that jumps onto where the other hand was just seen is a
// miss (hlModuleParams::handJumpOntoOtherCm). Scene seed 2, the rig
// tilted: where the hands meet before the face the right hand's track
// jumped 14.5 cm off its prediction onto the left hand, seen there the
// frame before, and the left hand's search then took the right hand
// (longest swap 3933 ms, left hand 28.2 cm median, both arms 20-41 deg);
// with the rule every promise holds (no swap over 500 ms). Since the
// hidden hand is named by where the tracked one was heading
// (hlParams::handHiddenContinuityCm, "What changed" 82) the left hand,
// found afresh at the right track's prediction, mends that swap without
// this rule (0 ms): the counterfactual turns it off too (4000 ms).
TEST(CrossingRule, TrackJumpingOntoTheOtherHandIsAMiss)
{
    const auto [with, without] = counterfactual(
        "crossing", "tilt", 2,
        [](hot::eval::EvalOptions &o) {
            o.config.module.handJumpOntoOtherCm = 0.0;
            o.config.human.handHiddenContinuityCm = 0.0;
        },
        {measure::longestSwap, measure::leftHand});
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
    EXPECT_GT(without.leftHand.medianErrorCm, 10.0);
}

// A hand hidden behind the other one before the face and found afresh
// beside it is named by the sides of the head (hlParams::handHiddenBehindCm,
// handHiddenBeforeFaceCm). Scene seed 2, weak texture: the left hand hid
// behind the right one before the face (its track refused as on it), the
// right hand's track slid with its own prediction onto it as the hands
// parted, and the left hand's search found the right one at its rest; the
// found hand took the label the tracked one left (longest swap 3933 ms,
// left hand 4.8 cm median). With the rule every promise holds.
TEST(CrossingRule, HandHiddenBeforeTheFaceIsNamedByItsSide)
{
    const auto [with, without] = counterfactual(
        "crossing", "weakTexture", 2, [](hot::eval::EvalOptions &o) { o.config.human.handHiddenBehindCm = 0.0; },
        {measure::longestSwap, measure::leftHand});
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
}

// The hidden hand found afresh beside the tracked one takes the other
// label when it lies where the tracked hand was heading and the tracked
// hand's measurement left that place (hlParams::handHiddenContinuityCm).
// Scene seed 5, the rig tilted: the left hand hid behind the right one
// before the face; as they parted the right hand's track jumped 15 px up
// onto the left hand while the right one moved down, and the left label's
// search found the right hand 1.5 cm from the track's prediction, 4.6 cm
// on the right of the head, inside the sides' 5 cm margin (a 3933 ms
// swap, the left hand 19.1 cm median). With the rule every promise holds.
TEST(CrossingRule, HiddenHandFoundWhereTheTrackedOneWasHeading)
{
    const auto [with, without] = counterfactual(
        "crossing", "tilt", 5, [](hot::eval::EvalOptions &o) { o.config.human.handHiddenContinuityCm = 0.0; },
        {measure::longestSwap, measure::leftHand});
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
    EXPECT_GT(without.leftHand.medianErrorCm, 10.0);
}

// A hand whose track reached the blob the other label took this frame
// reclaims it when the blob continues it (hlParams::handReclaimCm). Scene
// seed 4, motion blur: where the hands cross at the chest the left hand's
// track was refused twice as faster than a hand (motion blur's depth, 20-22
// cm in z), and in frame 21 the right label's search, the right hand lost
// since the face, took the left hand 45 cm below the head; the left track,
// on the same blob 11 cm from where its hand was heading, was refused as on
// the other hand, and the right hand was found next frame as the left (a
// 1333 ms swap). With the rule every promise holds.
TEST(CrossingRule, TrackReachingTheOtherLabelsBlobReclaimsIt)
{
    const auto [with, without] = counterfactual(
        "crossing", "motionBlur", 4, [](hot::eval::EvalOptions &o) { o.config.human.handReclaimCm = 0.0; },
        {measure::longestSwap});
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
}

// A tracked hand on the other hand's blob is kept while the two ends lie
// crossed (hlModuleParams::handOnOtherCrossedCm). Scene seed 9, bare
// forearms: as the crossed right hand rises to the face its track's blob
// lies on its forearm, 10 cm from the left hand's blob, while its end is
// the hand (the ends crossed by 7.4 and 11.7 cm); refused on the blobs, the
// right hand was lost there with the head covered, found again on its
// forearm and then named as the left (a 2267 ms swap, the right hand 6.4
// cm median). With the rule every promise holds.
TEST(CrossingRule, CrossedHandsOnEachOthersForearmAreJudgedByTheirEnds)
{
    const auto [with, without] = counterfactual(
        "crossing", "bareForearms", 9, [](hot::eval::EvalOptions &o) { o.config.module.handOnOtherCrossedCm = 0.0; },
        {measure::longestSwap, measure::rightHand});
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
    EXPECT_GT(without.rightHand.medianErrorCm, 5.0);
}

// A located hand whose blob is its skin's far end is judged by the lead
// from the blob (hlModuleParams::handBlobAtFarEndCm). Scene seed 3, the
// hard mix: the right label's search took the crossed left hand, which
// findHandEnd, reading the skin from the right shoulder, ended at the
// forearms' crossing; the lead from there ran back to the blob, towards
// the right shoulder, and the hand was kept (a 533 ms swap). With the rule
// every promise holds.
TEST(CrossingRule, CrossedHandAtItsSkinsFarEndIsJudgedFromItsBlob)
{
    const auto [with, without] = counterfactual(
        "crossing", "hard", 3, [](hot::eval::EvalOptions &o) { o.config.module.handBlobAtFarEndCm = 0.0; },
        {measure::longestSwap});
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.swaps.longestMs, 500.0);
}

// Hands found alone after the head was lost are named by the sides, not
// by the hands' last places (hlParams::handLoneMemoryMs, off by default
// since the covered head is held). Scene seed 4, the real lens: the head's
// track slid onto the crossed left hand before the face and was lost with
// both hands; the right hand, found again 667 ms later where the left one
// had last been seen, took its label with the rule (a 3533 ms swap, the
// right hand 19.3 cm median). Without it the side of the head names it.
TEST(CrossingRule, HandsDroppedWithTheHeadAreNamedByTheirSides)
{
    const auto [with, without] = counterfactual(
        "crossing", "realLens", 4, [](hot::eval::EvalOptions &o) { o.config.human.handLoneMemoryMs = 1000.0; },
        {measure::longestSwap, measure::rightHand});
    EXPECT_LE(with.swaps.longestMs, 500.0);
    EXPECT_LE(with.rightHand.medianErrorCm, 4.0);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
    EXPECT_GT(without.rightHand.medianErrorCm, 10.0);
}

// Crossed hands are named by where their arms lead
// (hlModuleParams::handArmLeadCm): a located hand between the shoulders
// whose bare forearm runs back towards the other shoulder is that hand's.
// Crossing hard at scene seed 3 swapped the labels for 600 ms without the
// rule (400 ms with it, every promise held), as measured on its branch.
// Merged with change 75 (handArmEndMaxApartCm, CHANGES.md 75) the right
// hand's search takes the crossed left hand in frame 83 instead of the
// surface behind it that this rule then refused: 533 ms. Both runs keep
// the situation the rule was made in, with that bound off.
TEST(CrossingRule, CrossedHandsAreNamedByTheirArms)
{
    hot::eval::EvalOptions lead;
    lead.config.module.handArmEndMaxApartCm = 0.0;
    const hot::eval::Metrics with = hot::e2e::runWith("crossing", "hard", lead, 3);
    hot::eval::EvalOptions noLead = lead;
    noLead.config.module.handArmLeadCm = 0.0;
    const hot::eval::Metrics without = hot::e2e::runWith("crossing", "hard", noLead, 3);
    std::printf("crossing/hard/seed 3: longest swap %.0f ms, %.0f ms without the rule\n", with.swaps.longestMs,
                without.swaps.longestMs);
    hot::e2e::expectAllHold(with);
    EXPECT_LE(with.swaps.longestMs, 450.0);
    EXPECT_GE(without.swaps.longestMs, 550.0);
}

// A hand passing in front of a face still half in view leaves the head
// tracked (docs/HMLIB.md, the trackLib module): the face regrowing from
// behind the leaving hand is no size change (hlModuleParams::
// headRegrowWhole), and a covered face is tracked from its visible part
// (trackCoveredHeadFillPct). Under noise the head was found in 86 of 92
// visible frames without either; since the covered head is also held when
// it shrinks behind the hand (change 23), noise needs only the covered fill
// (91 of 92 without it), and realLens the regrowing (88 of 92 without it).
// Since a hand up to 3 cm below the head's box covers it too
// (hlModuleParams::headCoverBelowCm, "What changed" 34) either rule keeps
// realLens' head: the counterfactual turns both off. The head held covered
// by the skin nearer than its face (headCoverSkinPct, "What changed" 72)
// keeps both heads too, and is turned off with them, and so is the blob
// growing within the head's box (headRegrowBoxShare, "What changed" 85),
// which also lets the face regrow from behind the hand.
TEST(CrossingRule, HalfVisibleHeadStaysTracked)
{
    const auto [withRealLens, noRegrow] = counterfactual("crossing", "realLens",
                                                         [](hlModuleParams &m) {
                                                             m.headRegrowWhole = false;
                                                             m.headRegrowBoxShare = 0.0;
                                                             m.headCoverBelowCm = 0.0;
                                                             m.headCoverSkinPct = 0.0;
                                                         },
                                                         {measure::headDetected});
    const auto [withNoise, noCoveredFill] = counterfactual("crossing", "noise",
                                                           [](hlModuleParams &m) {
                                                               m.trackCoveredHeadFillPct = 0.0;
                                                               m.headCoverSkinPct = 0.0;
                                                           },
                                                           {measure::headDetected});
    EXPECT_GE(withNoise.head.detectionRate, 0.98);
    EXPECT_LE(withNoise.head.medianErrorCm, 2.0);
    EXPECT_GE(withRealLens.head.detectionRate, 0.98);
    EXPECT_LT(noRegrow.head.detectionRate, 0.98);
    EXPECT_LT(noCoveredFill.head.detectedFrames, withNoise.head.detectedFrames);
}

// In the hard room a hand track refused as another surface (by the
// large-surface rule or the speed bound) is tracked again in a small window around its prediction
// (hlModuleParams::handRetrackWinCm) instead of being dropped and located
// again: crossing hard's left hand 4.5 -> 2.9 cm, longest swap 600 ->
// 467 ms, left arm angles 3/7 -> 2/3 deg (hot_eval). The left arm's
// angles are no longer asserted: since an arm's skin is placed per tile
// (hlModuleParams::handEndTilePx) they read hor 6.0 deg (the trade in
// docs/CHANGES.md "What changed" 33), the left hand 4.0 cm.
TEST(CrossingRule, RefusedHandIsTrackedAgainNearItsPrediction)
{
    const auto [with, without] =
        counterfactual("crossing", "hard", [](hlModuleParams &m) { m.handRetrackWinCm = 0.0; },
                       {measure::leftHand, measure::longestSwap});
    hot::e2e::expectHolds(with, {"left hand median <= 4 cm", "no swap > 500 ms"});
    // Since the arms' tiles (change 33) the run without the retrack holds
    // too (left hand 3.4 cm, longest swap 467 ms): its counterfactual is
    // printed, no longer asserted.
}

// A bare forearm whose hand is raised before the face (docs/HMLIB.md, the
// trackLib module): the tracked blob stays on the forearm below the face,
// and the face, at the arm's depth within 3 px, joined the arm's skin and
// made its end too wide for a hand; the hand was measured at the forearm,
// 13-24 cm off, the head was not held covered and was lost with 69 % of it
// in view. The face left out of the arm (hlModuleParams::handFaceGapPx),
// the head is found in every visible frame; without it in 90 of 92. Since a
// hand up to 3 cm below the head's box covers it too (hlModuleParams::
// headCoverBelowCm, "What changed" 34) either rule keeps the head: the
// counterfactual turns both off, and the head held covered by the skin
// nearer than its face (headCoverSkinPct, "What changed" 72), which keeps
// it too.
TEST(CrossingRule, HandRaisedBeforeFaceKeepsHeadHeld)
{
    const auto [with, without] = counterfactual("crossing", "bareForearms",
                                                [](hlModuleParams &m) {
                                                    m.handFaceGapPx = 0.0;
                                                    m.headCoverBelowCm = 0.0;
                                                    m.headCoverSkinPct = 0.0;
                                                },
                                                {measure::headDetected});
    EXPECT_GE(with.head.detectionRate, 0.98);
    EXPECT_LT(without.head.detectionRate, 0.98);
}

// In the hard room the hands rising before the face are measured 10-20 cm
// down their bare forearms, and a covered head, tracked from its first miss
// in the occluded window, jumped 66 px onto the resting forearm (a head's
// shape there at 40 % fill) and was lost. A covered head's track may not
// move more than headCoveredMaxJumpCm (20 cm) in a frame, and a hand just
// below the head's box still covers it (headCoverBelowCm): head 89 -> 90
// of 92 visible frames on its branch. A head missed last frame is held to
// the same bound, covered or not (headMissedMaxJumpCm): the hand measured
// 15 cm below the face did not cover it, and the missed head's track
// jumped 42 cm onto the left forearm and stayed there 8 frames (head p95
// 22.9 cm, 88 of 92 frames; now 5.4 cm, 89 of 92, the left hand 4.0 ->
// 2.9 cm and the left arm within 5 deg; docs/CHANGES.md "What changed"
// 34 and 38). Since the raised forearm's hand is found at its top
// (handEndRaisedBandCm, "What changed" 48) it covers the head, and either
// rule keeps the head (91 of 92, p95 4.6 cm without the jump bound): the
// counterfactual turns both off. Both runs keep the hands' seed box
// (handSkinFromFace off), as when the rules were made: with the box that
// follows the face (change 91) the run without them keeps the head on the
// face (p95 4.8 cm either way).
TEST(CrossingRule, CoveredHeadDoesNotJumpOntoTheForearm)
{
    const auto [with, without] = hot::e2e::compareOptions(
        "crossing", "hard", 1, [](hot::eval::EvalOptions &o) { o.config.module.handSkinFromFace = false; },
        [](hot::eval::EvalOptions &o) {
            o.config.module.headMissedMaxJumpCm = 0.0;
            o.config.module.handEndRaisedBandCm = 0.0;
            // the recheck catches the jump at once, as before change 51
            o.config.module.headRecheckGraceDispPx = 0.0;
        },
        {measure::headDetected, measure::headP95});
    hot::e2e::expectHolds(with, {"head median <= 2 cm", "left hand median <= 4 cm", "left arm angles median <= 5 deg",
                                 "no swap > 500 ms"});
    EXPECT_GE(with.head.detectedFrames, 89);
    EXPECT_LE(with.head.p95ErrorCm, 10.0);  // on the face, not the forearm (42 cm off)
    EXPECT_GT(without.head.p95ErrorCm, 20.0);
}

// In the hard room the right hand rising before the face was read 15-25 cm
// down its bare forearm (frames 7-13 and 65-69): the elbow and the raised
// hand are equally far from the shoulder, so the arm's end band held the
// whole forearm and was too wide for a hand. Such a band, spanning 20 cm
// or more in height with its top above the shoulder, now has its hand at
// its top (hlModuleParams::handEndRaisedBandCm): the right hand 5.5 -> 3.8
// cm on its branch (3.2 merged with changes 45 and 46) and the head found
// in 91 instead of 89 of its 92 visible frames (the hand measured before
// the face covers it). Off, both got worse again; the head only with the
// head held covered by the skin nearer than its face off too
// (headCoverSkinPct, "What changed" 72: it holds the head without the hand
// measured there). Since the merge of changes 70-74 the run without the
// rule no longer crosses the promises (right hand 3.3 -> 3.95 cm, head 92
// -> 91 of its 92 frames without it), so the test asserts the gain. Both
// runs keep the hands' seed box (handSkinFromFace off), as when the rule
// was made: with the box that follows the face (change 91) the run without
// it reads 3.3 cm and 92 frames, against 3.1 and 92 with it. Since
// change 93's crossed-hands rules the run without it reads 3.47 cm and 91
// frames, against 3.10 and 92 with it (the bound 0.4 -> 0.3 cm).
TEST(CrossingRule, RaisedForearmEndsInItsTopHand)
{
    const auto [with, without] = hot::e2e::compareOptions(
        "crossing", "hard", 1, [](hot::eval::EvalOptions &o) { o.config.module.handSkinFromFace = false; },
        [](hot::eval::EvalOptions &o) {
            o.config.module.handEndRaisedBandCm = 0.0;
            o.config.module.headCoverSkinPct = 0.0;
        },
        {measure::rightHand, measure::headDetected});
    hot::e2e::expectHolds(with, {"right hand median <= 4 cm", "head detected >= 98%", "head median <= 2 cm"});
    EXPECT_GT(without.rightHand.medianErrorCm, with.rightHand.medianErrorCm + 0.3);
    EXPECT_LT(without.head.detectedFrames, with.head.detectedFrames);
}

// A head missed with no tracked hand before it is covered all the same by
// the skin nearer than its face in its box (hlModuleParams::
// headCoverSkinPct), and a held covered head is reported at its last place
// while its face's skin is still there (headCoveredReportOk). Scene seed 2
// under JPEG: the right hand, tracked onto the face's depth, was lost a
// frame before the head missed; the head was lost and located afresh only
// once 93 % of it was in view, a frame after it was visible again (69 %):
// 90 of 92 visible frames. Held, it is reported there in the frames its
// face beside the hand is still in its box: 92 of 92. Held but reported
// occluded, it misses as before: in that frame trackLib finds no blob in
// its window (26 % of its box skin at its depth), and it is reported
// occluded at its last place, 4.1 cm off.
TEST(CrossingRule, HeadCoveredByALostHandIsHeld)
{
    const auto [with, without] = counterfactual(
        "crossing", "jpeg", 2, [](hot::eval::EvalOptions &o) { o.config.module.headCoverSkinPct = 0.0; },
        {measure::headDetected, measure::headMedian});
    const auto [held, occluded] = counterfactual(
        "crossing", "jpeg", 2, [](hot::eval::EvalOptions &o) { o.config.module.headCoveredReportOk = false; },
        {measure::headDetected});
    hot::e2e::expectAllHold(with);
    EXPECT_LE(with.head.medianErrorCm, without.head.medianErrorCm + 0.1); // the held frames do not move it
    EXPECT_LT(without.head.detectionRate, 0.98);
    EXPECT_LT(occluded.head.detectionRate, 0.98);
}

// The face's moved skin box (hlModuleParams::handSkinFromFace) is kept for
// a tracked hand only while it cuts a surface at the hand's depth beside
// it (handSkinCutPct): in the hard room the warm light lifts the face's nr
// 3-4 above the seed's centre, and the box moved up cut the crossing hands'
// own edge pixels blended with the shirt (the right hand 8 % of its pixels
// in the first frames), nothing else at their depth. Scene seed 4, hard:
// every promise holds; with the moved box for every hand the hands swap
// 1467 ms and both are 7-21 cm off (the labels part at frame 2, the left
// one on its forearm's elbow end beside the skin-coloured cabinet). Both
// runs turn off change 93's crossed-hands rules (handOnOtherCrossedCm,
// handBlobAtFarEndCm), as when the rule was made: with them the moved box
// for every hand no longer parts the labels here (left hand 2.2 cm,
// longest swap 200 ms).
TEST(CrossingRule, HardSeed4HandsKeepTheSeedsBoxBesideNoSurfaceItCuts)
{
    const auto [with, without] = hot::e2e::compareOptions(
        "crossing", "hard", 4,
        [](hot::eval::EvalOptions &o) {
            o.config.module.handOnOtherCrossedCm = 0.0;
            o.config.module.handBlobAtFarEndCm = 0.0;
        },
        [](hot::eval::EvalOptions &o) { o.config.module.handSkinCutPct = 0.0; },
        {measure::rightHand, measure::leftHand, measure::longestSwap});
    hot::e2e::expectAllHold(with);
    EXPECT_GT(without.leftHand.medianErrorCm, 10.0);
    EXPECT_GT(without.swaps.longestMs, 1000.0);
}
