// test_timer.cpp - hlTimer counts sample/short/medium periods from frame timestamps only.
#include <hmlib/hlTimer.h>

#include <gtest/gtest.h>

TEST(hlTimer, FirstFrameSetsTheReference)
{
    hlTimer timer;
    EXPECT_FALSE(timer.started());
    EXPECT_EQ(timer.update(123456.0), 0);
    EXPECT_TRUE(timer.started());
    EXPECT_EQ(timer.samplesDone(), 0);
    // 999 ms later no sample is complete, at 1000 ms one is.
    EXPECT_EQ(timer.update(123456.0 + 999.0), 0);
    EXPECT_EQ(timer.update(123456.0 + 1000.0), 1);
    EXPECT_EQ(timer.samplesDone(), 1);
}

TEST(hlTimer, PeriodsFollowTheSeedsStructure)
{
    hlTimer timer; // 1 s samples, 4 per short period, 20 shorts per medium, 20 mediums kept
    timer.update(0.0);
    int shortEnds = 0, mediumEnds = 0;
    // 15 Hz frames for 160 s: exactly 40 short periods and 2 medium periods.
    for (int frame = 1; frame * (1000.0 / 15.0) <= 160000.0 + 1e-6; ++frame) {
        timer.update(frame * (1000.0 / 15.0));
        shortEnds += timer.doneShort();
        mediumEnds += timer.doneMedium();
    }
    EXPECT_EQ(timer.samplesDone(), 160);
    EXPECT_EQ(shortEnds, 40);
    EXPECT_EQ(mediumEnds, 2);
    EXPECT_EQ(timer.getShort(), 0);
    EXPECT_EQ(timer.getMedium(), 0);
    EXPECT_EQ(timer.getLong(), 2);
    EXPECT_TRUE(timer.closesShort(3));
    EXPECT_FALSE(timer.closesShort(4));
    EXPECT_TRUE(timer.closesMedium(79));
    EXPECT_FALSE(timer.closesMedium(78));
}

TEST(hlTimer, GapsAndBackwardTimesAreCounted)
{
    hlTimer timer;
    timer.update(0.0);
    EXPECT_EQ(timer.update(5500.0), 5); // a 5.5 s gap completes 5 samples at once
    EXPECT_TRUE(timer.doneShort());
    EXPECT_EQ(timer.update(4000.0), 0); // an earlier stamp is ignored
    EXPECT_EQ(timer.samplesDone(), 5);
    EXPECT_DOUBLE_EQ(timer.elapsedMs(), 5500.0);
}

TEST(hlTimer, DoesNotWrapWhereTheSeedsTimerDid)
{
    // The seed's 32-bit millisecond tick wrapped after 2^32 ms (49.7 days);
    // frame stamps past that must keep counting.
    hlTimer timer;
    const double wrapMs = 4294967296.0;
    timer.update(wrapMs - 500.0);
    EXPECT_EQ(timer.update(wrapMs + 1500.0), 2);
    timer.reset();
    timer.update(0.0);
    EXPECT_EQ(timer.update(100.0 * 24 * 3600 * 1000), 100LL * 24 * 3600);
    EXPECT_EQ(timer.samplesDone(), 100LL * 24 * 3600);
}
