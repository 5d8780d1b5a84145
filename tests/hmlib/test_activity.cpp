// test_activity.cpp - hlActivity: the seed's three-scale averages, hour-long scripted runs and table 4.6.
#include <hmlib/hlActivity.h>
#include <hmlib/hlObject.h>
#include <hmlib/hlTimer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace {

constexpr double kFrameMs = 1000.0 / 15.0;

// A scripted person for `durationMs` at 15 Hz: `body(t)` gives the head
// position, hands ride along at fixed offsets plus `handWave(t)`, and each
// hand's blob changes shape by a random amount drawn from `agitationPct`.
// Positions carry 1 cm of noise. Returns the activity at the end.
struct Scenario {
    std::function<Eigen::Vector3d(double)> body;
    std::function<Eigen::Vector3d(double)> handWave;
    double agitationMeanPct;
};

void run(const Scenario &scenario, double durationMs, hlTimer &timer, hlActivity &activity,
         unsigned seed = 7)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_real_distribution<double> shape(0.0, 2.0 * scenario.agitationMeanPct);
    auto noisy = [&](const Eigen::Vector3d &p) {
        return Eigen::Vector3d(p.x() + noise(rng), p.y() + noise(rng), p.z() + noise(rng));
    };
    hlObject head(TL_HL_HEAD), right(TL_HL_R_HAND), left(TL_HL_L_HAND);
    for (double t = 0.0; t < durationMs; t += kFrameMs) {
        const int completed = timer.update(t);
        const Eigen::Vector3d body = scenario.body(t), wave = scenario.handWave(t);
        head.integrate(t, hlStatus::Ok, noisy(body), 1.0);
        right.integrate(t, hlStatus::Ok, noisy(body + Eigen::Vector3d(-25, -35, -25) + wave), shape(rng));
        left.integrate(t, hlStatus::Ok, noisy(body + Eigen::Vector3d(25, -35, -25) - wave), shape(rng));
        activity.update(timer, completed, head, right, left);
    }
}

Eigen::Vector3d still(double) { return Eigen::Vector3d(0, 125, 110); }
Eigen::Vector3d noWave(double) { return Eigen::Vector3d::Zero(); }
// Walking 1 m/s back and forth along a 4 m stretch of the room.
Eigen::Vector3d walking(double t)
{
    const double phase = std::fmod(t / 1000.0, 8.0); // 4 s each way
    const double x = phase < 4.0 ? -200 + 100 * phase : 200 - 100 * (phase - 4.0);
    return Eigen::Vector3d(x, 165, 250);
}
// Moving objects about in place: hands sweep 30 cm at 0.5 Hz.
Eigen::Vector3d handling(double t)
{
    return Eigen::Vector3d(15.0 * std::sin(2 * M_PI * 0.5 * t / 1000.0), 0, 0);
}

constexpr double kHourMs = 3600.0 * 1000.0;

} // namespace

TEST(hlActivitySeries, MediumAndLongHoldTheSeedsAverages)
{
    hlTimerParams params; // 1 s samples, 4 per short, 20 shorts per medium, 20 mediums kept
    hlTimer timer(params);
    hlActivitySeries series(params);
    // One frame per 100 ms, value = index of the second: sample k is exactly k.
    timer.update(0.0);
    for (int frame = 0; frame <= 2 * 80 * 10; ++frame) {
        const double t = frame * 100.0;
        const int completed = frame == 0 ? 0 : timer.update(t);
        for (std::int64_t s = timer.samplesDone() - completed; s < timer.samplesDone(); ++s)
            series.closeSample(timer, s);
        series.add(std::floor(t / 1000.0));
    }
    // Two medium periods (160 s) done. Short period j of the second medium
    // period holds samples 80 + 4j .. 83 + 4j: mean 81.5 + 4j.
    for (int j = 0; j < 20; ++j)
        EXPECT_DOUBLE_EQ(series.mediumAt(j), 81.5 + 4 * j) << j;
    // Long slot 0: mean of samples 0..79 = 39.5; slot 1: 80..159 = 119.5.
    EXPECT_DOUBLE_EQ(series.longAt(0), 39.5);
    EXPECT_DOUBLE_EQ(series.longAt(1), 119.5);
    EXPECT_DOUBLE_EQ(series.latestShort(), 157.5); // samples 156..159
    EXPECT_DOUBLE_EQ(series.latestMedium(), 119.5);
}

TEST(hlActivitySeries, OpenShortIsTheMeanOfThePeriodSoFar)
{
    hlTimer timer; // 1 s samples, 4 per short period
    hlActivitySeries series;
    timer.update(0.0);
    // Six seconds of frames every 100 ms, value = index of the second: the
    // first short period (samples 0-3) closed, samples 4 and 5 closed in the
    // open one, and sample 6's first frame added.
    for (int frame = 0; frame <= 60; ++frame) {
        const double t = frame * 100.0;
        const int completed = frame == 0 ? 0 : timer.update(t);
        for (std::int64_t s = timer.samplesDone() - completed; s < timer.samplesDone(); ++s)
            series.closeSample(timer, s);
        series.add(std::floor(t / 1000.0));
    }
    EXPECT_DOUBLE_EQ(series.latestShort(), 1.5);          // samples 0..3
    EXPECT_DOUBLE_EQ(series.openShort(), (4 + 5 + 6) / 3.0); // samples 4, 5 and the open one
}

TEST(hlActivitySeries, GapsRepeatTheLastSample)
{
    hlTimer timer;
    hlActivitySeries series;
    timer.update(0.0);
    series.add(40.0);
    const int completed = timer.update(4500.0); // a 4.5 s gap in the frames
    ASSERT_EQ(completed, 4);
    for (std::int64_t s = 0; s < 4; ++s)
        series.closeSample(timer, s);
    EXPECT_DOUBLE_EQ(series.latestShort(), 40.0);
}

TEST(hlClassifyActivity, Table46AndTheCasesItLeavesOut)
{
    struct Case {
        double agitation, handMotion, bodyMotion;
        hlLevel concentration, physical, threshold;
    };
    using L = hlLevel;
    const Case cases[] = {
        {60, 60, 0, L::High, L::Medium, L::High},    // agitation + hand motion, no body
        {60, 0, 0, L::Medium, L::Low, L::Medium},    // agitation alone
        {0, 60, 60, L::Low, L::High, L::Low},        // hand + body motion
        {0, 60, 0, L::Medium, L::Medium, L::Medium}, // hand motion alone
        {0, 0, 0, L::Medium, L::Low, L::Medium},     // nothing active (left out)
        {60, 60, 60, L::Medium, L::High, L::Medium}, // everything active (left out)
        {60, 0, 60, L::Medium, L::High, L::Medium},  // agitation + body (left out)
        {0, 0, 60, L::Low, L::High, L::Low},         // body alone (left out)
    };
    for (const Case &c : cases) {
        SCOPED_TRACE(testing::Message() << c.agitation << " " << c.handMotion << " " << c.bodyMotion);
        const hlActivityClass result = hlClassifyActivity(c.agitation, c.handMotion, c.bodyMotion);
        EXPECT_EQ(result.concentration, c.concentration);
        EXPECT_EQ(result.physical, c.physical);
        EXPECT_EQ(result.priorityThreshold, c.threshold);
    }
    EXPECT_EQ(to_string(L::Medium), "medium");
}

// An hour sitting still (1 cm tracking noise, blobs flickering 1-2 %):
// nothing active, so "still": medium concentration, low physical activity.
TEST(hlActivity, HourStill)
{
    hlTimer timer;
    hlActivity activity;
    run({still, noWave, 1.0}, kHourMs, timer, activity);
    const hlActivityClass result = activity.classification();
    EXPECT_FALSE(result.agitated);
    EXPECT_FALSE(result.handsMoving);
    EXPECT_FALSE(result.bodyMoving);
    EXPECT_EQ(result.physical, hlLevel::Low);
    EXPECT_EQ(result.priorityThreshold, hlLevel::Medium);
    // Still means under the active threshold on every scale.
    EXPECT_LT(activity.handMotionSeries().latestMedium(), 20.0);
    EXPECT_LT(activity.bodyMotionSeries().latestMedium(), 20.0);
}

// An hour of typing: hands in place, blobs changing shape by 0-40 % a frame.
TEST(hlActivity, HourTyping)
{
    hlTimer timer;
    hlActivity activity;
    run({still, noWave, 20.0}, kHourMs, timer, activity);
    const hlActivityClass result = activity.classification();
    EXPECT_TRUE(result.agitated);
    EXPECT_FALSE(result.handsMoving);
    EXPECT_FALSE(result.bodyMoving);
    EXPECT_EQ(result.concentration, hlLevel::Medium);
    EXPECT_EQ(result.physical, hlLevel::Low);
    EXPECT_EQ(result.priorityThreshold, hlLevel::Medium);
    // Every long-term slot (20 x 80 s) is the typing level: over 20.
    for (int j = 0; j < activity.agitationSeries().longSize(); ++j)
        EXPECT_GT(activity.getAgitationLong(j), 20.0) << j;
}

// An hour walking about at 1 m/s, hands swinging with the body.
TEST(hlActivity, HourWalking)
{
    hlTimer timer;
    hlActivity activity;
    run({walking, noWave, 2.0}, kHourMs, timer, activity);
    const hlActivityClass result = activity.classification();
    EXPECT_FALSE(result.agitated);
    EXPECT_TRUE(result.handsMoving);
    EXPECT_TRUE(result.bodyMoving);
    EXPECT_EQ(result.concentration, hlLevel::Low);
    EXPECT_EQ(result.physical, hlLevel::High);
    EXPECT_EQ(result.priorityThreshold, hlLevel::Low);
    EXPECT_GT(activity.bodyMotion(), 80.0); // 100 cm/s is past the 60 cm/s full scale but for turns
}

// Handling objects in place while fiddling with them: table 4.6 row 1.
TEST(hlActivity, HandlingWithAgitation)
{
    hlTimer timer;
    hlActivity activity;
    run({still, handling, 20.0}, 600000.0, timer, activity);
    const hlActivityClass result = activity.classification();
    EXPECT_TRUE(result.agitated);
    EXPECT_TRUE(result.handsMoving);
    EXPECT_FALSE(result.bodyMoving);
    EXPECT_EQ(result.concentration, hlLevel::High);
    EXPECT_EQ(result.priorityThreshold, hlLevel::High);
}

// Memory is fixed by the timer parameters, whatever the length of the run,
// and the timer is where the long array says after an hour.
TEST(hlActivity, MemoryDoesNotGrowWithTheRun)
{
    hlTimer timer;
    hlActivity activity;
    run({walking, noWave, 2.0}, kHourMs, timer, activity);
    EXPECT_EQ(activity.agitationSeries().shortSize(), 4);
    EXPECT_EQ(activity.agitationSeries().mediumSize(), 20);
    EXPECT_EQ(activity.agitationSeries().longSize(), 20);
    EXPECT_EQ(timer.samplesDone(), 3599); // the last frame is at 3599.93 s
    EXPECT_EQ(timer.mediumsDone(), 44);   // 3599 s / 80 s
    EXPECT_EQ(timer.getLong(), 44 % 20);
}
