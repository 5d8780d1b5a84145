// test_human.cpp - hlHuman driven by a scripted tracker with no images: statuses, hand rules, swaps, motions.
#include "scripted_tracker.h"
#include "trajectories.h"

#include <hmlib/hlHuman.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

const Eigen::Vector3d kHead(0, 150, 120), kRight(-30, 110, 95), kLeft(30, 110, 95);

ScriptedTracker::Script fixed(const Eigen::Vector3d &p, int status = TL_OK)
{
    return [p, status](double) { return ScriptedResult{status, p, 0.0}; };
}

void runFrames(hlHuman &human, ScriptedTracker &tracker, int frames, double t0 = 0.0)
{
    for (int frame = 0; frame < frames; ++frame) {
        tracker.nowMs = t0 + frame * trajectories::kFrameMs;
        ASSERT_EQ(human.update(tracker.nowMs), 0);
    }
}

} // namespace

TEST(hlHuman, StillPersonGivesThePose)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    tracker.scripts[TL_HL_R_HAND] = fixed(kRight);
    tracker.scripts[TL_HL_L_HAND] = fixed(kLeft);
    hlHuman human(tracker);
    EXPECT_EQ(human.status(), hlStatus::Init);
    runFrames(human, tracker, 20);
    EXPECT_EQ(human.status(), hlStatus::Ok);
    EXPECT_EQ(to_string(human.status()), "ok");
    // Located once, tracked afterwards.
    EXPECT_EQ(tracker.locateCalls[TL_HL_HEAD], 1);
    EXPECT_EQ(tracker.trackCalls[TL_HL_HEAD], 19);
    const hlArmPose right = hlPose::armPose(kHead, kRight, -1);
    EXPECT_NEAR(human.pose().right().radius, right.radius, 1e-6);
    EXPECT_NEAR(human.pose().right().vertAngle, right.vertAngle, 1e-6);
    EXPECT_NEAR(human.pose().left().horAngle, hlPose::armPose(kHead, kLeft, +1).horAngle, 1e-6);
    EXPECT_EQ(human.handSwaps(), 0);
}

TEST(hlHuman, NoHandsWithoutAHead)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_R_HAND] = fixed(kRight);
    tracker.scripts[TL_HL_L_HAND] = fixed(kLeft);
    hlHuman human(tracker);
    runFrames(human, tracker, 10);
    EXPECT_EQ(human.status(), hlStatus::Init);
    EXPECT_EQ(tracker.locateCalls[TL_HL_R_HAND], 0);
    EXPECT_EQ(tracker.locateCalls[TL_HL_L_HAND], 0);
    EXPECT_FALSE(human.rightHand().present());

    // The head appears, then is lost: the hands go with it.
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    runFrames(human, tracker, 5, 1000.0);
    EXPECT_EQ(human.status(), hlStatus::Ok);
    tracker.scripts[TL_HL_HEAD] = fixed(kHead, TL_LOST);
    runFrames(human, tracker, 1, 2000.0);
    EXPECT_EQ(human.status(), hlStatus::Lost);
    EXPECT_EQ(human.rightHand().status(), hlStatus::Lost);
    EXPECT_EQ(human.leftHand().status(), hlStatus::Lost);
}

TEST(hlHuman, OccludedHandMakesThePersonOccluded)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    tracker.scripts[TL_HL_R_HAND] = fixed(kRight);
    tracker.scripts[TL_HL_L_HAND] = [](double t) {
        return ScriptedResult{t < 500.0 ? TL_OK : TL_OCCLUDED, kLeft, 0.0};
    };
    hlHuman human(tracker);
    runFrames(human, tracker, 10);
    EXPECT_EQ(human.status(), hlStatus::Occluded);
    EXPECT_EQ(human.leftHand().status(), hlStatus::Occluded);
    EXPECT_TRUE(human.leftHand().present());
}

// Hands found on the wrong sides of the head are relabelled (one swap).
TEST(hlHuman, HandsFoundOnTheWrongSidesAreSwapped)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    tracker.scripts[TL_HL_R_HAND] = fixed(kLeft); // the tracker mislabels them
    tracker.scripts[TL_HL_L_HAND] = fixed(kRight);
    hlHuman human(tracker);
    runFrames(human, tracker, 1);
    EXPECT_EQ(human.handSwaps(), 1);
    EXPECT_LT(human.rightHand().location().x(), kHead.x());
    EXPECT_GT(human.leftHand().location().x(), kHead.x());
}

// Hands that cross while tracked keep their labels: the label follows the
// hand by continuity, no swap.
TEST(hlHuman, CrossingHandsKeepTheirLabels)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    // Over 2 s the right hand moves from -30 to +30 in X and the left back.
    auto crossing = [](double sign) {
        return [sign](double t) {
            const double x = sign * (-30.0 + 60.0 * std::min(t / 2000.0, 1.0));
            return ScriptedResult{TL_OK, Eigen::Vector3d(x, 110, 95 + sign * 10), 0.0};
        };
    };
    tracker.scripts[TL_HL_R_HAND] = crossing(+1.0);
    tracker.scripts[TL_HL_L_HAND] = crossing(-1.0);
    hlHuman human(tracker);
    runFrames(human, tracker, 45);
    EXPECT_EQ(human.handSwaps(), 0);
    EXPECT_NEAR(human.rightHand().location().x(), 30.0, 0.1);
    EXPECT_NEAR(human.leftHand().location().x(), -30.0, 0.1);
}

// The figure 4.13 strokes of the right hand reach the human's events.
TEST(hlHuman, MotionEventsOfFigure413)
{
    ScriptedTracker tracker;
    const auto samples = trajectories::sampleStrokes(trajectories::figure413(), 500.0, 1.0, 3);
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    tracker.scripts[TL_HL_L_HAND] = fixed(kLeft + Eigen::Vector3d(20, 0, 0));
    std::size_t next = 0;
    tracker.scripts[TL_HL_R_HAND] = [&](double) {
        return ScriptedResult{TL_OK, samples[std::min(next, samples.size() - 1)].position, 0.0};
    };
    hlHuman human(tracker);
    int linear = 0, curved = 0;
    for (next = 0; next < samples.size(); ++next) {
        tracker.nowMs = samples[next].tMs;
        ASSERT_EQ(human.update(tracker.nowMs), 0);
        for (const hlMotionEvent &event : human.events()) {
            EXPECT_EQ(hlObjectName(event.object), "right_hand");
            (event.motion.linear() ? linear : curved)++;
        }
    }
    EXPECT_EQ(linear, 3);
    EXPECT_EQ(curved, 1);
    EXPECT_EQ(human.handSwaps(), 0);
}

TEST(hlHuman, AdvisorReadsThePerson)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    tracker.scripts[TL_HL_R_HAND] = fixed(kRight);
    tracker.scripts[TL_HL_L_HAND] = fixed(kLeft);
    hlHuman human(tracker);
    runFrames(human, tracker, 100);
    const hlPersonState state = human.personState();
    EXPECT_EQ(state.status, hlStatus::Ok);
    EXPECT_EQ(state.activity.priorityThreshold, hlLevel::Medium); // still
    hlOutputAdvisor advisor;
    const hlAdvice advice = advisor.advise(hlLevel::Medium, hlModalityVisual | hlModalityAudio, state);
    EXPECT_TRUE(advice.deliverNow);
    EXPECT_EQ(advice.modality, hlModalityVisual);
}

// A hand found again while the other one is tracked takes the label the
// tracked one leaves, even on the "wrong" side: the hands may be crossed.
TEST(hlHuman, HandFoundBesideATrackedHandKeepsContinuity)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    // Both hands found on their sides; the right hand then crosses to +X
    // (tracked) while the left one is lost, and the left one is found again
    // at -X.
    tracker.scripts[TL_HL_R_HAND] = [](double t) {
        return ScriptedResult{TL_OK, Eigen::Vector3d(t < 200.0 ? -20.0 : 20.0, 120, 95), 0.0};
    };
    tracker.scripts[TL_HL_L_HAND] = [](double t) {
        const bool lost = t > 150.0 && t < 600.0;
        return ScriptedResult{lost ? TL_LOST : TL_OK, Eigen::Vector3d(t < 200.0 ? 25.0 : -20.0, 115, 95), 0.0};
    };
    hlHuman human(tracker);
    runFrames(human, tracker, 15);
    EXPECT_EQ(human.handSwaps(), 0);
    EXPECT_EQ(human.leftHand().status(), hlStatus::Ok);
    // 0.5 cm: the damping about the predicted position (hlObject) settles
    // the right hand's 40 cm jump to 0.14 cm 12 frames later, not exactly.
    EXPECT_NEAR(human.rightHand().location().x(), 20.0, 0.5);
    EXPECT_NEAR(human.leftHand().location().x(), -20.0, 0.5);
}

// Crossed hands lost together and found again, each by the other hand's
// search (each is searched for on its own side of the head), keep their
// labels by continuity: the predictions are about 1 cm off for the right
// assignment, 24 cm for the one by sides.
TEST(hlHuman, CrossedHandsFoundByTheOtherSearchKeepTheirLabels)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    // The physical right hand moves from -20 to +20 cm in X over 1 s at
    // 40 cm/s, the left one the other way; both are lost at 620-780 ms (a
    // face between them); at 800 ms the right label's search finds the left
    // hand and the left label's search the right hand.
    auto right = [](double t) { return Eigen::Vector3d(-20.0 + 40.0 * t / 1000.0, 115, 95); };
    auto left = [](double t) { return Eigen::Vector3d(20.0 - 40.0 * t / 1000.0, 110, 100); };
    auto script = [&](bool isRight) {
        return [=](double t) {
            if (t > 620.0 && t < 780.0)
                return ScriptedResult{TL_LOST, Eigen::Vector3d::Zero(), 0.0};
            const bool crossedSearch = t >= 780.0;
            return ScriptedResult{TL_OK, isRight != crossedSearch ? right(t) : left(t), 0.0};
        };
    };
    tracker.scripts[TL_HL_R_HAND] = script(true);
    tracker.scripts[TL_HL_L_HAND] = script(false);
    hlHuman human(tracker);
    runFrames(human, tracker, 13); // frames 0-12, the last at 800 ms
    ASSERT_TRUE(human.rightHand().justLocated());
    EXPECT_EQ(human.handSwaps(), 1);
    EXPECT_NEAR(human.rightHand().location().x(), right(800.0).x(), 1e-9); // +12: crossed, and right
    EXPECT_NEAR(human.rightHand().location().y(), 115.0, 1e-9);
    EXPECT_NEAR(human.leftHand().location().x(), left(800.0).x(), 1e-9);
}

// One crossed hand lost, then found by the other hand's search while that
// hand is lost too: its prediction, not its side, names it.
TEST(hlHuman, CrossedHandFoundAloneFollowsItsPrediction)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = fixed(kHead);
    // The right hand moves from -20 to +20 cm over 1 s (lost from 900 ms);
    // the left one rests at +25 cm, then crosses to -25 cm at 500-900 ms
    // (lost at 900-1100 ms). From 1100 ms the left hand's search (+X side)
    // finds the right hand, at +20 cm.
    tracker.scripts[TL_HL_R_HAND] = [](double t) {
        return ScriptedResult{t > 900.0 ? TL_LOST : TL_OK,
                              Eigen::Vector3d(-20.0 + 40.0 * std::min(t / 1000.0, 1.0), 115, 95), 0.0};
    };
    tracker.scripts[TL_HL_L_HAND] = [](double t) {
        if (t > 900.0 && t < 1100.0)
            return ScriptedResult{TL_LOST, Eigen::Vector3d::Zero(), 0.0};
        const double x = 25.0 - 50.0 * std::clamp((t - 500.0) / 400.0, 0.0, 1.0);
        return ScriptedResult{TL_OK, t < 900.0 ? Eigen::Vector3d(x, 110, 100) : Eigen::Vector3d(20, 115, 95), 0.0};
    };
    hlHuman human(tracker);
    runFrames(human, tracker, 18); // the last frame at 1133 ms
    EXPECT_EQ(human.handSwaps(), 1);
    EXPECT_EQ(human.rightHand().status(), hlStatus::Ok);
    EXPECT_NEAR(human.rightHand().location().x(), 20.0, 1e-9);
    EXPECT_FALSE(human.leftHand().present());
    // By sides alone it would be the left hand.
    hlParams sidesOnly;
    sidesOnly.handMemoryMs = 0.0;
    ScriptedTracker again = tracker;
    hlHuman bySide(again, sidesOnly);
    runFrames(bySide, again, 18);
    EXPECT_EQ(bySide.handSwaps(), 0);
    EXPECT_EQ(bySide.leftHand().status(), hlStatus::Ok);
    EXPECT_NEAR(bySide.leftHand().location().x(), 20.0, 1e-9);
}

// The head lost while the right hand rises before the face drops both
// hands (no hands without a head) for longer than handMemoryMs; when the
// head is found again, the left hand's search finds the crossed right hand
// just past the midline, where the right one's search does not reach. The
// hands' last places, not the side of the head, name it
// (hlParams::handLoneMemoryMs): 17 cm from the right hand's, 38 cm from the
// left one's (crossing jpeg at seed 2 and realLens at seed 3 the same way).
// Off by default since the covered head is held: the rule is switched on.
TEST(hlHuman, HandFoundAloneAfterTheHeadWasLostFollowsTheLastPlaces)
{
    ScriptedTracker tracker;
    tracker.scripts[TL_HL_HEAD] = [](double t) {
        return ScriptedResult{t > 750.0 && t < 1100.0 ? TL_LOST : TL_OK, kHead, 0.0};
    };
    // The right hand before the chin until the head is lost; the left one
    // at rest. From 1100 ms the left label's search finds the right hand.
    const Eigen::Vector3d chin(4, 135, 100), crossed(8, 120, 100), rest(15, 85, 110);
    tracker.scripts[TL_HL_R_HAND] = [=](double t) {
        return ScriptedResult{t < 750.0 ? TL_OK : TL_LOST, chin, 0.0};
    };
    tracker.scripts[TL_HL_L_HAND] = [=](double t) {
        return ScriptedResult{t < 750.0 || t > 1100.0 ? TL_OK : TL_LOST, t < 750.0 ? rest : crossed, 0.0};
    };
    auto run = [&](const hlParams &params) {
        ScriptedTracker again = tracker;
        hlHuman human(again, params);
        runFrames(human, again, 18); // the last frame at 1133 ms, the hands last seen at 733 ms
        return std::pair{human.rightHand().status() == hlStatus::Ok ? human.rightHand().location().x() : NAN,
                         human.handSwaps()};
    };
    hlParams lone;
    lone.handLoneMemoryMs = 1000.0; // off by default since change 82
    const auto [rightX, swaps] = run(lone);
    EXPECT_EQ(swaps, 1);
    EXPECT_NEAR(rightX, crossed.x(), 1e-9);
    // By the side of the head it is the left hand (8 cm past the midline).
    hlParams sides;
    sides.handLoneMemoryMs = 0.0;
    const auto [noRightX, noSwaps] = run(sides);
    EXPECT_EQ(noSwaps, 0);
    EXPECT_TRUE(std::isnan(noRightX));
}
