// test_motion.cpp - hlMotion/hlMotionSegmenter on the seed's figure 4.13 strokes, noise and waving.
#include "trajectories.h"

#include <hmlib/hlMotion.h>
#include <hmlib/hlObject.h>
#include <hmlib/hlTypes.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// Feeds scripted samples to a hand the way hlHuman does (the tracker says
// Ok with this world position) and collects the movements that end.
std::vector<hlMotion> segment(const std::vector<trajectories::Sample> &samples,
                              const hlMotionParams &params = {})
{
    hlObject hand(TL_HL_R_HAND, {}, params);
    std::vector<hlMotion> motions;
    for (const auto &sample : samples)
        if (auto ended = hand.integrate(sample.tMs, hlStatus::Ok, sample.position, 0.0))
            motions.push_back(*ended);
    return motions;
}

double angleError(double measuredDeg, double truthDeg)
{
    return std::abs(hlWrapDeg(measuredDeg - truthDeg));
}

// Checks one finished movement's angles against the stroke's truth, on the
// projections where the stroke has at least 10 cm of extent (elsewhere the
// angle is noise by construction; see hlMotionParams::minProjectedCm).
void expectAngles(const hlMotion &motion, const trajectories::Stroke &stroke, double toleranceDeg)
{
    const Eigen::Vector3d m = stroke.to - stroke.from;
    if (std::hypot(m.x(), m.y()) >= 10.0) {
        EXPECT_LT(angleError(motion.axy(), std::atan2(m.y(), m.x()) * kDegPerRad), toleranceDeg);
    }
    if (std::hypot(m.x(), m.z()) >= 10.0) {
        EXPECT_LT(angleError(motion.axz(), std::atan2(m.z(), m.x()) * kDegPerRad), toleranceDeg);
    }
    if (std::hypot(m.y(), m.z()) >= 10.0) {
        EXPECT_LT(angleError(motion.ayz(), std::atan2(m.z(), m.y()) * kDegPerRad), toleranceDeg);
    }
}

} // namespace

TEST(hlAngleFilter, SeedGainAndWrapAround)
{
    hlAngleFilter filter;
    filter.init(0.1, 0.2, 0.3); // the seed's axy P, Q, R
    filter.update(170.0);
    EXPECT_DOUBLE_EQ(filter.estimate, 170.0);
    // A measurement at -170 is 20 degrees away across the wrap, not 340:
    // gain (0.1 + 0.2) / (0.3 + 0.3) = 0.5 moves the estimate 10 degrees.
    filter.update(-170.0);
    EXPECT_NEAR(filter.estimate, 180.0, 1e-9);
    filter.update(-170.0);
    EXPECT_GT(filter.estimate, -180.0);
    EXPECT_LT(filter.estimate, -170.0);
}

TEST(hlMotion, StraightLineAnglesFollowTheContract)
{
    hlMotion motion;
    const Eigen::Vector3d start(0, 100, 50), direction(3, 4, 12); // |d| = 13
    motion.init(0.0, start, 50.0, start + direction / 13.0);
    for (int i = 2; i <= 30; ++i)
        motion.update(50.0 * i, start + direction * (i / 13.0));
    EXPECT_TRUE(motion.linear());
    // In progress, the Kalman estimates have converged on the chord angles.
    EXPECT_NEAR(motion.axy(), std::atan2(4.0, 3.0) * kDegPerRad, 1e-6);
    motion.finish(1500.0, start + direction * (30 / 13.0));
    EXPECT_EQ(motion.state(), hlMotionState::Finished);
    EXPECT_NEAR(motion.axy(), std::atan2(4.0, 3.0) * kDegPerRad, 1e-9);
    EXPECT_NEAR(motion.axz(), std::atan2(12.0, 3.0) * kDegPerRad, 1e-9);
    EXPECT_NEAR(motion.ayz(), std::atan2(12.0, 4.0) * kDegPerRad, 1e-9);
    hlMotion copy;
    motion.copyTo(copy);
    EXPECT_EQ(copy.endMs(), 1500.0);
    EXPECT_EQ(copy.axz(), motion.axz());
}

TEST(hlMotion, ARightAngleTurnIsNotLinear)
{
    hlMotion motion;
    Eigen::Vector3d p(0, 100, 50);
    motion.init(0.0, p, 50.0, p + Eigen::Vector3d(3, 0, 0));
    for (int i = 2; i <= 15; ++i)
        motion.update(50.0 * i, p + Eigen::Vector3d(3.0 * i, 0, 0));
    EXPECT_TRUE(motion.linear());
    for (int i = 1; i <= 15; ++i)
        motion.update(750.0 + 50.0 * i, p + Eigen::Vector3d(45, 3.0 * i, 0));
    EXPECT_FALSE(motion.linear());
}

// The seed's figure 4.13, without noise: exactly three linear segments with
// the strokes' angles, then one non-linear one.
TEST(hlMotionSegmenter, Figure413GivesThreeLinearAndOneCurvedSegment)
{
    const auto strokes = trajectories::figure413();
    const auto motions = segment(trajectories::sampleStrokes(strokes, 500.0, 0.0, 1));
    ASSERT_EQ(motions.size(), 4u);
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE(i);
        EXPECT_TRUE(motions[i].linear());
        EXPECT_FALSE(motions[i].periodic());
        expectAngles(motions[i], strokes[i], 5.0); // the tolerance
    }
    EXPECT_FALSE(motions[3].linear());
}

// 1 cm of noise on every position (a good stereo tracker at 1 m) must not
// split or merge segments nor move the angles out of 5 degrees: checked on
// 20 independent noise draws, every one of which must pass.
TEST(hlMotionSegmenter, Figure413WithOneCentimetreNoise)
{
    const auto strokes = trajectories::figure413();
    for (unsigned seed = 1; seed <= 20; ++seed) {
        SCOPED_TRACE(seed);
        const auto motions = segment(trajectories::sampleStrokes(strokes, 500.0, 1.0, seed));
        ASSERT_EQ(motions.size(), 4u);
        for (int i = 0; i < 3; ++i) {
            SCOPED_TRACE(i);
            EXPECT_TRUE(motions[i].linear());
            expectAngles(motions[i], strokes[i], 5.0);
        }
        EXPECT_FALSE(motions[3].linear());
    }
}

TEST(hlMotionSegmenter, NoisyStillHandMakesNoMovement)
{
    const Eigen::Vector3d rest(-20, 100, 70);
    for (unsigned seed = 1; seed <= 5; ++seed) {
        SCOPED_TRACE(seed);
        // 60 s of a still hand with 1 cm noise.
        const auto samples = trajectories::sampleWave(rest, 0.0, 1.0, 0.0, 30000.0, 1.0, seed);
        EXPECT_EQ(segment(samples).size(), 0u);
    }
}

// Waving at 2 Hz, 20 cm from side to side, for 4 s: one periodic movement
// whose period and extent match the script.
TEST(hlMotionSegmenter, WavingIsOnePeriodicMovement)
{
    for (unsigned seed = 1; seed <= 10; ++seed) {
        SCOPED_TRACE(seed);
        const auto samples =
            trajectories::sampleWave(Eigen::Vector3d(-30, 130, 80), 10.0, 2.0, 4000.0, 1000.0, 1.0, seed);
        const auto motions = segment(samples);
        ASSERT_EQ(motions.size(), 1u);
        const hlMotion &wave = motions[0];
        EXPECT_TRUE(wave.periodic());
        EXPECT_GE(wave.legCount(), 12); // 16 half-periods, minus the partial ones at both ends
        // 15 Hz sampling places a turning point up to half a frame (33 ms)
        // from the true extreme; averaged over the legs, 5 % of 500 ms.
        EXPECT_NEAR(wave.periodMs(), 500.0, 25.0);
        // Sampled extremes fall short of the peaks by up to 1 - cos(24 deg)
        // (9 %), noise pushes them out by about 1 cm: 20 cm within 3 cm.
        EXPECT_NEAR(wave.extentCm(), 20.0, 3.0);
        // The oscillation axis is X: axy near 0 or 180.
        EXPECT_LT(std::min(angleError(wave.axy(), 0.0), angleError(wave.axy(), 180.0)), 10.0);
    }
}

// The rendered S-curve's hand is often lost where the S starts (hot_eval
// strokes noise, tilt, weakTexture: its movement starts half-way), leaving
// the second half of the S: an L-turn of 9 points, too few for the local
// check (minIteration 10). The bend test at the end calls it curved, and
// leaves a straight stroke of the same chord and sampling straight.
TEST(hlMotionSegmenter, HalfAnSCurveIsNotLinear)
{
    const trajectories::Stroke s = trajectories::figure413()[3];
    const trajectories::Stroke straight{s.from, s.to, s.durationMs};
    const int kFrames = 12;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        SCOPED_TRACE(seed);
        for (const trajectories::Stroke &stroke : {s, straight}) {
            std::mt19937 rng(seed);
            std::normal_distribution<double> noise(0.0, 1.0);
            const auto noisy = [&](const Eigen::Vector3d &p) {
                return Eigen::Vector3d(p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
            };
            // From the middle of the stroke, sped up to the rendered S's
            // 1200 ms: 9 frames of movement, then rest.
            const Eigen::Vector3d middle = trajectories::strokeAt(stroke, 0.5);
            std::vector<trajectories::Sample> samples;
            double t = 0.0;
            for (int i = 0; i < 8; ++i, t += trajectories::kFrameMs)
                samples.push_back({t, noisy(middle)});
            for (int i = 0; i < kFrames; ++i, t += trajectories::kFrameMs) {
                const double tau = 0.5 + 0.5 * i / kFrames;
                samples.push_back({t, noisy(trajectories::strokeAt(stroke, tau))});
            }
            for (int i = 0; i < 15; ++i, t += trajectories::kFrameMs)
                samples.push_back({t, noisy(stroke.to)});
            const auto motions = segment(samples);
            ASSERT_EQ(motions.size(), 1u);
            EXPECT_EQ(motions[0].linear(), stroke.linear());
        }
    }
}

// Depth is the noisy axis of stereo: on the rendered strokes (hot_eval
// strokes noise) the still hand's depth steps 12 cm at the end of a stroke
// where its disparity locks onto the chest.
// Weighted by depthWeight the local check keeps the triangle straight; with
// depth weighed as x and y, these steps turn the strokes "curved".
TEST(hlMotionSegmenter, DepthStepsDoNotBendStraightStrokes)
{
    const auto strokes = trajectories::figure413();
    for (unsigned seed = 1; seed <= 20; ++seed) {
        SCOPED_TRACE(seed);
        auto samples = trajectories::sampleStrokes(strokes, 500.0, 1.0, seed);
        // The step: from 200 ms before each stroke's end, through the pause,
        // to 300 ms into the next stroke (as rendered: a step of the moving
        // hand, held while it is still).
        for (auto &sample : samples) {
            for (int i = 0; i < 3; ++i) {
                const double endMs = 500.0 + i * 1500.0 + 1000.0;
                if (sample.tMs >= endMs - 200.0 && sample.tMs < endMs + 800.0)
                    sample.position.z() -= 12.0;
            }
        }
        const auto motions = segment(samples);
        ASSERT_EQ(motions.size(), 4u);
        for (int i = 0; i < 3; ++i) {
            SCOPED_TRACE(i);
            EXPECT_TRUE(motions[i].linear());
        }
        EXPECT_FALSE(motions[3].linear());
    }
}

// The bend test leaves out the worst point: one frame of the hand found
// 15 cm off a straight stroke (a tracking outlier, hot_eval strokes jpeg)
// does not make it curved; two such frames do. Eight points: under
// minIteration, the local check does not run.
TEST(hlMotion, OneOutlierDoesNotBendAStroke)
{
    for (int outliers : {1, 2}) {
        SCOPED_TRACE(outliers);
        hlMotion motion;
        const Eigen::Vector3d from(-20, 115, 165), step(4, 0, 0);
        motion.init(0.0, from, 67.0, from + step);
        for (int i = 2; i < 8; ++i) {
            const bool off = i == 4 || (outliers == 2 && i == 5);
            motion.update(67.0 * i, from + i * step + Eigen::Vector3d(0, off ? 15.0 : 0.0, 0));
        }
        motion.finish(67.0 * 8, from + 8 * step);
        EXPECT_EQ(motion.linear(), outliers == 1);
    }
}

// The start is the frame before the first one over the start threshold
// (the damped speed lags the hand), unless that frame is of another track:
// after a loss the first frame over the threshold is the start. (That
// frame alone: hlMotionParams::startAtSpeedMinimum off; on, see below.)
TEST(hlMotionSegmenter, StartsAtTheFrameBeforeTheRise)
{
    for (bool lost : {false, true}) {
        SCOPED_TRACE(lost);
        hlMotionParams params;
        params.startAtSpeedMinimum = false;
        hlMotionSegmenter segmenter(params);
        const double frameMs = trajectories::kFrameMs;
        const auto at = [](int frame) { return Eigen::Vector3d(3.0 * frame, 100, 70); };
        segmenter.update(0.0, at(0), 0.0);
        segmenter.update(frameMs, at(1), 5.0);
        if (lost)
            segmenter.interrupt();
        for (int frame = 2; frame < 6; ++frame)
            segmenter.update(frame * frameMs, at(frame), 40.0);
        ASSERT_TRUE(segmenter.inMotion());
        const int startFrame = lost ? 2 : 1;
        EXPECT_DOUBLE_EQ(segmenter.current().startMs(), startFrame * frameMs);
        EXPECT_EQ(segmenter.current().startPoint(), at(startFrame));
    }
}

// From the frame before the rise, the start reaches back to the speed's
// last minimum within hlMotionParams::startLeadMs: the damped speed leaves
// its minimum where the hand sets off and crosses the start threshold one
// to three frames later. The speeds are strokes clean's at scene seed 5
// (the third stroke, set off at 3.13 s, read 2.0, 2.1, 2.3, 2.7, 14.4 cm/s
// before 26.2 over the threshold: the start read the 14.4 frame, 3.27 s,
// and the movement, lost at 3.53 s, overlapped the stroke by 267 of its
// 800 ms). Reached back 300 ms at most, to the frame of 2.1 cm/s; a still
// hand's noise stops it at its last dip (2.3 after 3.5); off, the frame
// before the rise.
TEST(hlMotionSegmenter, StartsAtTheSpeedsLastMinimumBeforeTheRise)
{
    struct Case {
        std::vector<double> speeds; // frames 0..; the rise (26.2) is frame 9, 300 ms before it frame 4.5
        int startAtMinimum;
    };
    const Case cases[] = {{{6.0, 4.0, 6.0, 5.0, 2.0, 2.1, 2.3, 2.7, 14.4, 26.2, 33.9, 61.6, 76.1}, 5},
                          {{6.0, 4.0, 6.0, 5.0, 2.0, 3.5, 2.3, 2.7, 14.4, 26.2, 33.9, 61.6, 76.1}, 6}};
    for (const Case &c : cases)
        for (bool atMinimum : {true, false}) {
            SCOPED_TRACE(testing::Message() << c.startAtMinimum << (atMinimum ? " at the minimum" : " off"));
            hlMotionParams params;
            params.startAtSpeedMinimum = atMinimum;
            hlMotionSegmenter segmenter(params);
            const double frameMs = trajectories::kFrameMs;
            const auto at = [](int frame) { return Eigen::Vector3d(frame < 8 ? 0.0 : 3.0 * (frame - 7), 100, 70); };
            for (size_t frame = 0; frame < c.speeds.size(); ++frame)
                segmenter.update(frame * frameMs, at(static_cast<int>(frame)), c.speeds[frame]);
            ASSERT_TRUE(segmenter.inMotion());
            const int startFrame = atMinimum ? c.startAtMinimum : 8;
            EXPECT_DOUBLE_EQ(segmenter.current().startMs(), startFrame * frameMs);
            EXPECT_EQ(segmenter.current().startPoint(), at(startFrame));
        }
}

// A hand found afresh reads 0 cm/s at its first fix (hlObject counts its
// velocity from zero): when the speed rises from there, the track's first
// frame is the start (strokes clean, scene seed 5: the hand first found at
// 0.87 s already on its first stroke, then 14.7 and 51.9 cm/s).
TEST(hlMotionSegmenter, AHandFoundMovingStartsAtItsFirstFix)
{
    hlMotionSegmenter segmenter;
    const double frameMs = trajectories::kFrameMs;
    const auto at = [](int frame) { return Eigen::Vector3d(4.0 * frame, 100, 70); };
    segmenter.interrupt(); // the hand was lost before
    const double speeds[] = {0.0, 14.7, 51.9, 89.8, 96.2}; // frames 13-17
    for (int k = 0; k < 5; ++k)
        segmenter.update((13 + k) * frameMs, at(13 + k), speeds[k]);
    ASSERT_TRUE(segmenter.inMotion());
    EXPECT_DOUBLE_EQ(segmenter.current().startMs(), 13 * frameMs);
    EXPECT_EQ(segmenter.current().startPoint(), at(13));
}

// A hand lost for two frames, within hlObjectParams::lossHoldMs, keeps its
// track: the speed measured when it is found again is taken over the whole
// gap, from the last frame it was seen, so that frame is the movement's
// start (strokes secondPerson: the first stroke's hand lost for two frames
// as it set off; starting at the frame it was found again, 200 ms late,
// the movement covered 367 of the stroke's 800 ms). Lost longer than the
// hold, the track restarts and so does the movement.
TEST(hlMotionSegmenter, StartReachesBackOverABriefLoss)
{
    for (int lostFrames : {2, 5}) {
        SCOPED_TRACE(lostFrames);
        hlObject hand(TL_HL_R_HAND);
        const double frameMs = trajectories::kFrameMs;
        const Eigen::Vector3d rest(-20, 115, 165);
        const Eigen::Vector3d step(-1.5, 3.5, 0); // 3.8 cm a frame: 57 cm/s
        int frame = 0;
        for (; frame < 6; ++frame)
            hand.integrate(frame * frameMs, hlStatus::Ok, rest, 0.0);
        const int lastSeen = frame - 1;
        for (int k = 0; k < lostFrames; ++k, ++frame)
            hand.integrate(frame * frameMs, hlStatus::Lost, Eigen::Vector3d::Zero(), 0.0);
        for (int k = 1; k <= 5; ++k, ++frame)
            hand.integrate(frame * frameMs, hlStatus::Ok, rest + (lostFrames + k) * step, 0.0);
        ASSERT_TRUE(hand.inMotion());
        if (lostFrames == 2) {
            EXPECT_DOUBLE_EQ(hand.currentMotion().startMs(), lastSeen * frameMs);
            EXPECT_EQ(hand.currentMotion().startPoint(), rest);
        } else {
            // Found afresh: nothing before the frame it was found again.
            EXPECT_GE(hand.currentMotion().startMs(), (lastSeen + lostFrames + 1) * frameMs);
        }
    }
}

// A hand that stops while its tracker alternates hit and miss (strokes
// jpeg, seed 2: found every other frame at one point through the 500 ms
// pause, its damped speed there 36, 15, 33, 31, 18 and 13 cm/s: hlObject's
// damping, fed a measurement every 133 ms after a stroke whose points
// jumped 10-20 cm in depth, oscillates as it decays). The mean stays over
// the 15 cm/s end threshold and, without hlMotionParams::stillExtentCm,
// the two strokes are one movement. Its points held at one place end the
// first stroke in the pause, at the damped test's end point (the first
// frame of the window under the end speed).
TEST(hlMotionSegmenter, AHandHeldStillEndsItsStrokeWhateverItsDampedSpeed)
{
    for (double stillCm : {3.0, 0.0}) {
        SCOPED_TRACE(stillCm);
        hlMotionParams params;
        params.stillExtentCm = stillCm;
        hlMotionSegmenter segmenter(params);
        const double frameMs = trajectories::kFrameMs;
        const Eigen::Vector3d rest(-50, 115, 165);
        const Eigen::Vector3d step(-1.2, -2.3, 0); // 2.6 cm a frame, 39 cm/s
        std::vector<hlMotion> motions;
        auto feed = [&](int frame, const Eigen::Vector3d &position, double speed) {
            if (auto ended = segmenter.update(frame * frameMs, position, speed))
                motions.push_back(*ended);
        };
        int frame = 0;
        for (; frame < 4; ++frame)
            feed(frame, rest - 12 * step, 0.0);
        for (int k = 11; k >= 0; --k, ++frame) // the first stroke, arriving at rest
            feed(frame, rest - k * step, 60.0);
        for (const double speed : {36.0, 15.0, 33.0, 31.0, 18.0, 13.0}) { // the pause
            feed(frame, rest, speed);
            frame += 2;
        }
        const int pauseEnd = frame;
        for (int k = 1; k <= 12; ++k, ++frame) // the second stroke
            feed(frame, rest + k * step, 60.0);
        for (int k = 0; k < 8; ++k, ++frame)
            feed(frame, rest + 12 * step, 5.0);
        if (stillCm > 0.0) {
            ASSERT_EQ(motions.size(), 2u);
            EXPECT_LT(motions[0].endMs(), pauseEnd * frameMs); // ended in the pause
            EXPECT_EQ(motions[0].endPoint(), rest);
            EXPECT_GE(motions[1].startMs(), motions[0].endMs());
        } else {
            ASSERT_EQ(motions.size(), 1u); // merged across the pause
        }
    }
}
