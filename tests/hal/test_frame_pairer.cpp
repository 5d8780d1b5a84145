// test_frame_pairer.cpp - pairing of two cameras' frames by nearest timestamps on scripted streams: jitter, drift, drops, another rate.
#include "v4l2/frame_pairer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

using hal::FramePairer;
using hal::Side;

namespace {

constexpr double kPeriodMs = 1000.0 / 15.0;      // 15 fps
constexpr double kToleranceMs = kPeriodMs / 2.0; // the backend's default

struct Stamp {
    long id;
    double tMs;
};

/* A camera's stream: `count` frames at `periodMs` from `startMs`, each time
 * moved by uniform jitter of +-jitterMs, leaving out the ids in `lost`. */
std::vector<Stamp> stream(int count, double periodMs, double startMs, double jitterMs, unsigned seed,
                          const std::set<long> &lost = {})
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-jitterMs, jitterMs);
    std::vector<Stamp> stamps;
    for (long id = 0; id < count; ++id)
        if (!lost.count(id))
            stamps.push_back(Stamp{id, startMs + id * periodMs + (jitterMs > 0 ? jitter(random) : 0.0)});
    return stamps;
}

using IdPair = std::pair<long, long>;

/* Ground truth by brute force: a left and a right frame pair when each is the
 * other's nearest and they are within tolerance. */
std::vector<IdPair> mutualNearest(const std::vector<Stamp> &left, const std::vector<Stamp> &right)
{
    auto nearest = [](const Stamp &frame, const std::vector<Stamp> &others) {
        size_t best = 0;
        for (size_t i = 1; i < others.size(); ++i)
            if (std::fabs(others[i].tMs - frame.tMs) < std::fabs(others[best].tMs - frame.tMs))
                best = i;
        return best;
    };
    std::vector<IdPair> pairs;
    for (size_t i = 0; i < left.size(); ++i) {
        size_t j = nearest(left[i], right);
        if (nearest(right[j], left) == i && std::fabs(right[j].tMs - left[i].tMs) <= kToleranceMs)
            pairs.emplace_back(left[i].id, right[j].id);
    }
    return pairs;
}

struct Result {
    std::vector<IdPair> pairs;
    std::vector<double> pairMs, gapMs, expectedMeanMs;
    long droppedLeft = 0, droppedRight = 0;
};

/* Feeds the two streams in arrival order: a frame reaches the pairer
 * `latencyMs` after its timestamp (USB and driver delay, different per
 * camera), and the pairer is asked for pairs after every frame. */
Result run(const std::vector<Stamp> &left, const std::vector<Stamp> &right, double leftLatencyMs,
           double rightLatencyMs)
{
    struct Arrival {
        double atMs;
        Side side;
        Stamp stamp;
    };
    std::vector<Arrival> arrivals;
    for (const Stamp &s : left)
        arrivals.push_back(Arrival{s.tMs + leftLatencyMs, Side::Left, s});
    for (const Stamp &s : right)
        arrivals.push_back(Arrival{s.tMs + rightLatencyMs, Side::Right, s});
    std::stable_sort(arrivals.begin(), arrivals.end(),
                     [](const Arrival &a, const Arrival &b) { return a.atMs < b.atMs; });

    FramePairer<long> pairer(kPeriodMs, kToleranceMs);
    Result result;
    for (const Arrival &arrival : arrivals) {
        pairer.push(arrival.side, arrival.stamp.tMs, arrival.stamp.id);
        while (auto pair = pairer.pop()) {
            result.pairs.emplace_back(pair->left.payload, pair->right.payload);
            result.pairMs.push_back(pair->tMs);
            result.gapMs.push_back(std::fabs(pair->left.tMs - pair->right.tMs));
            result.expectedMeanMs.push_back(0.5 * (pair->left.tMs + pair->right.tMs));
        }
    }
    result.droppedLeft = pairer.dropped(Side::Left);
    result.droppedRight = pairer.dropped(Side::Right);
    return result;
}

/* The pairer may still hold the last pair when the streams end (it waits
 * for a frame that would prove it), so compare against the truth with at
 * most that one pair missing at the end. */
void expectMatchesTruth(const Result &result, const std::vector<IdPair> &truth)
{
    for (size_t i = 0; i < result.pairs.size() && i < truth.size(); ++i)
        if (result.pairs[i] != truth[i]) {
            ADD_FAILURE() << "first difference at pair " << i << ": got " << result.pairs[i].first << ","
                          << result.pairs[i].second << " truth " << truth[i].first << "," << truth[i].second;
            break;
        }
    ASSERT_LE(result.pairs.size(), truth.size());
    ASSERT_GE(result.pairs.size() + 1, truth.size());
    for (size_t i = 0; i < result.pairs.size(); ++i)
        EXPECT_EQ(result.pairs[i], truth[i]) << "pair " << i;
    for (size_t i = 0; i < result.pairs.size(); ++i) {
        EXPECT_LE(result.gapMs[i], kToleranceMs);
        EXPECT_DOUBLE_EQ(result.pairMs[i], result.expectedMeanMs[i]);
    }
}

} // namespace

TEST(FramePairer, SameRateWithJitterPairsEveryFrame)
{
    // +-4 ms of jitter is what USB webcams show; the right camera starts 7 ms
    // late and its frames reach the host 12 ms after capture.
    auto left = stream(200, kPeriodMs, 0.0, 4.0, 1);
    auto right = stream(200, kPeriodMs, 7.0, 4.0, 2);
    Result result = run(left, right, 5.0, 12.0);
    auto truth = mutualNearest(left, right);
    ASSERT_EQ(truth.size(), 200u);
    expectMatchesTruth(result, truth);
    for (const IdPair &pair : result.pairs)
        EXPECT_EQ(pair.first, pair.second); // same capture instant
    EXPECT_GE(result.pairs.size(), 199u);
    EXPECT_EQ(result.droppedLeft, 0);
    EXPECT_EQ(result.droppedRight, 0);
}

TEST(FramePairer, ClockDriftRepairsWithTheNeighbourAndDropsOne)
{
    // The right camera's crystal is 0.5 % slow: its offset grows by 0.33 ms a
    // frame and passes half a period after ~100 frames, when left frame k
    // starts pairing with right frame k-1 and one frame goes unpaired.
    auto left = stream(300, kPeriodMs, 0.0, 2.0, 3);
    auto right = stream(300, kPeriodMs * 1.005, 0.0, 2.0, 4);
    Result result = run(left, right, 8.0, 8.0);
    auto truth = mutualNearest(left, right);
    expectMatchesTruth(result, truth);
    EXPECT_GT(result.droppedLeft + result.droppedRight, 0);
    bool repaired = false;
    for (const IdPair &pair : result.pairs)
        repaired |= pair.first == pair.second + 1;
    EXPECT_TRUE(repaired);
}

TEST(FramePairer, OneCameraDroppingFramesDropsTheirPartners)
{
    const std::set<long> lost = {10, 11, 12, 50, 120};
    auto left = stream(150, kPeriodMs, 0.0, 3.0, 5);
    auto right = stream(150, kPeriodMs, 4.0, 3.0, 6, lost);
    Result result = run(left, right, 6.0, 6.0);
    expectMatchesTruth(result, mutualNearest(left, right));
    for (const IdPair &pair : result.pairs) {
        EXPECT_EQ(pair.first, pair.second);
        EXPECT_EQ(lost.count(pair.first), 0u);
    }
    EXPECT_EQ(result.droppedLeft, static_cast<long>(lost.size()));
    EXPECT_EQ(result.droppedRight, 0);
}

TEST(FramePairer, ACameraAtTwiceTheRateGivesItsNearestFrame)
{
    // Left at 30 fps, right at the asked 15 fps: every right frame has two
    // left frames within the 33 ms tolerance and must take the nearer one
    // (left 2k, 3 ms away, not left 2k+1, 30 ms away).
    auto left = stream(200, kPeriodMs / 2.0, 0.0, 1.0, 7);
    auto right = stream(100, kPeriodMs, 3.0, 1.0, 8);
    Result result = run(left, right, 4.0, 4.0);
    expectMatchesTruth(result, mutualNearest(left, right));
    for (const IdPair &pair : result.pairs)
        EXPECT_EQ(pair.first, 2 * pair.second);
    EXPECT_GE(result.pairs.size(), 99u);
    EXPECT_GE(result.droppedLeft, 99);
}

TEST(FramePairer, ResultDoesNotDependOnArrivalOrder)
{
    auto left = stream(120, kPeriodMs, 0.0, 5.0, 9, {30});
    auto right = stream(120, kPeriodMs, 11.0, 5.0, 10, {70, 71});
    Result interleaved = run(left, right, 3.0, 20.0);
    // One camera's frames arriving five frames (333 ms) late: less than the
    // pairer's 8-frame queue, so nothing overflows.
    Result leftFirst = run(left, right, 0.0, 333.0);
    Result rightFirst = run(left, right, 333.0, 0.0);
    const size_t common = std::min({interleaved.pairs.size(), leftFirst.pairs.size(), rightFirst.pairs.size()});
    ASSERT_GE(common, 115u); // 120 frames less the 3 lost and the last one held back
    for (size_t i = 0; i < common; ++i) {
        EXPECT_EQ(interleaved.pairs[i], leftFirst.pairs[i]);
        EXPECT_EQ(interleaved.pairs[i], rightFirst.pairs[i]);
    }
}

TEST(FramePairer, SilentCameraBoundsTheQueueAndOldFramesAreDropped)
{
    FramePairer<long> pairer(kPeriodMs, kToleranceMs, 4);
    for (long id = 0; id < 20; ++id)
        pairer.push(Side::Left, id * kPeriodMs, id);
    EXPECT_FALSE(pairer.pop().has_value());
    EXPECT_EQ(pairer.queued(Side::Left), 4u);
    EXPECT_EQ(pairer.dropped(Side::Left), 16);
    // A frame older than its side's previous one is refused.
    pairer.push(Side::Left, 0.0, 99);
    EXPECT_EQ(pairer.dropped(Side::Left), 17);
    // The right camera comes back next to left frame 19: left 16..18 are
    // too old to pair and are dropped, left 19 pairs.
    pairer.push(Side::Right, 19 * kPeriodMs + 2.0, 19);
    auto pair = pairer.pop();
    ASSERT_TRUE(pair.has_value());
    EXPECT_EQ(pair->left.payload, 19);
    EXPECT_EQ(pairer.dropped(Side::Left), 20);
}
