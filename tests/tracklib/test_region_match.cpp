// test_region_match.cpp - tlTrackerMatchRegion: one disparity for a masked region, on layered scenes with exact truth.
#include "layered_scene.h"

#include <gtest/gtest.h>

#include <vector>

using namespace hot_test;

namespace {

constexpr int kSupersample = 8; // columns rendered per image column (a camera integrates over its pixels)

// The still scene's resting hand at 320x240: a weakly textured ellipse 9 x 14 px
// in front of a strongly textured shirt 1.75 px behind it. Returned at the
// image's scale (the mask is computed there).
LayeredScene handOnShirt(double handDisparity)
{
    LayeredScene scene;
    scene.layers.push_back(wallLayer(scene, 8.0, cv::Vec3d(90, 110, 120), 3));
    Layer shirt = rectangle(160, 120, 60, 80, handDisparity - 1.75, cv::Vec3d(200, 80, 60), 5);
    shirt.textureContrast = 0.8;
    shirt.textureCellPx = 1.5;
    scene.layers.push_back(shirt);
    Layer hand = ellipse(150.3, 122.0, 4.6, 7.0, handDisparity, colourFromChromaticity(97, 76, 420), 9);
    hand.textureContrast = 0.15;
    scene.layers.push_back(hand);
    return scene;
}

// Renders `scene` kSupersample times wider and averages each group of
// columns (the layered scene's outlines are whole pixels; a camera's edge
// pixels mix both sides, which is what places an edge to a fraction of a
// pixel), adds noise, and hands the pair to `tracker`.
int setSupersampled(tlTracker *tracker, const LayeredScene &scene, double noiseSigma)
{
    LayeredScene wide = scene;
    wide.width = scene.width * kSupersample;
    for (Layer &layer : wide.layers) {
        layer.centreU = (layer.centreU + 0.5) * kSupersample - 0.5;
        layer.halfWidth *= kSupersample;
        layer.disparity *= kSupersample;
        layer.textureCellPx *= kSupersample;
    }
    wide.layers.front() = wallLayer(wide, wide.layers.front().disparity, wide.layers.front().colourBgr, 3);
    cv::Mat wideLeft, wideRight, left, right;
    renderPair(wide, wideLeft, wideRight);
    cv::resize(wideLeft, left, cv::Size(scene.width, scene.height), 0, 0, cv::INTER_AREA);
    cv::resize(wideRight, right, cv::Size(scene.width, scene.height), 0, 0, cv::INTER_AREA);
    LayeredScene noisy = scene;
    noisy.noiseSigma = noiseSigma;
    detail::degrade(noisy, left, 0);
    detail::degrade(noisy, right, 1);
    tlImage leftView = tlImageView(left), rightView = tlImageView(right);
    return tlTrackerSetImages(tracker, &leftView, &rightView, 0.0);
}

// The left view's pixels whose centre lies inside `layer` (an ellipse), as a full-frame mask.
std::vector<unsigned char> maskOf(const LayeredScene &scene, const Layer &layer)
{
    std::vector<unsigned char> mask(static_cast<size_t>(scene.width) * scene.height, 0);
    for (int v = 0; v < scene.height; ++v)
        for (int u = 0; u < scene.width; ++u) {
            const double nu = (u - layer.centreU) / layer.halfWidth, nv = (v - layer.centreV) / layer.halfHeight;
            if (nu * nu + nv * nv <= 1.0)
                mask[static_cast<size_t>(v) * scene.width + u] = 255;
        }
    return mask;
}

} // namespace

TEST(RegionMatch, SmallSurfaceInFrontOfTexturedOneAtSubpixelDisparities)
{
    for (const double truth : {20.0, 20.3, 20.55, 20.8}) {
        const LayeredScene scene = handOnShirt(truth);
        TrackerPtr tracker(makeTracker(scene));
        ASSERT_TRUE(tracker);
        ASSERT_EQ(setSupersampled(tracker.get(), scene, 2.0), TL_SUCCESS);
        std::vector<unsigned char> mask = maskOf(scene, scene.layers.back());
        const tlImage maskView{scene.width, scene.height, scene.width, 1, mask.data()};
        const tlWindow window{140, 110, 22, 24};
        double disparity = 0.0, cost = -1.0;
        ASSERT_EQ(tlTrackerMatchRegion(tracker.get(), &maskView, &window, 17, 25, 40, &disparity, &cost), TL_SUCCESS);
        // 0.15 px is 1.3 cm at the still scene's 1.8 m (measured: within
        // 0.01-0.09 px at these four disparities).
        EXPECT_NEAR(disparity, truth, 0.15) << "hand at " << truth;
        EXPECT_GE(cost, 0.0);
        EXPECT_LT(cost, 6.0) << "noise 2 per channel, a good match";
    }
}

TEST(RegionMatch, OnlyTheMaskedPixelsInsideTheWindowCount)
{
    const LayeredScene scene = handOnShirt(20.4);
    TrackerPtr tracker(makeTracker(scene));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(setSupersampled(tracker.get(), scene, 0.0), TL_SUCCESS);
    // The shirt's pixels right of the hand, masked: the shirt's disparity.
    std::vector<unsigned char> mask(static_cast<size_t>(scene.width) * scene.height, 0);
    for (int v = 100; v < 140; ++v)
        for (int u = 170; u < 190; ++u)
            mask[static_cast<size_t>(v) * scene.width + u] = 255;
    const tlImage maskView{scene.width, scene.height, scene.width, 1, mask.data()};
    double disparity = 0.0;
    ASSERT_EQ(tlTrackerMatchRegion(tracker.get(), &maskView, nullptr, 14, 24, 40, &disparity, nullptr), TL_SUCCESS);
    EXPECT_NEAR(disparity, 20.4 - 1.75, 0.1);
    // A window holding none of them finds nothing.
    const tlWindow elsewhere{20, 20, 30, 30};
    EXPECT_EQ(tlTrackerMatchRegion(tracker.get(), &maskView, &elsewhere, 14, 24, 40, &disparity, nullptr), TL_ENOTFOUND);
}

TEST(RegionMatch, RejectsBadArguments)
{
    const LayeredScene scene = handOnShirt(20.0);
    TrackerPtr tracker(makeTracker(scene));
    ASSERT_TRUE(tracker);
    std::vector<unsigned char> mask(static_cast<size_t>(scene.width) * scene.height, 255);
    const tlImage maskView{scene.width, scene.height, scene.width, 1, mask.data()};
    double disparity = 0.0;
    EXPECT_EQ(tlTrackerMatchRegion(tracker.get(), &maskView, nullptr, 0, 10, 40, &disparity, nullptr), TL_ENOIMAGES);
    ASSERT_EQ(setScene(tracker.get(), scene, 0.0), TL_SUCCESS);
    EXPECT_EQ(tlTrackerMatchRegion(nullptr, &maskView, nullptr, 0, 10, 40, &disparity, nullptr), TL_EINVAL);
    EXPECT_EQ(tlTrackerMatchRegion(tracker.get(), nullptr, nullptr, 0, 10, 40, &disparity, nullptr), TL_EINVAL);
    EXPECT_EQ(tlTrackerMatchRegion(tracker.get(), &maskView, nullptr, 0, 10, 40, nullptr, nullptr), TL_EINVAL);
    EXPECT_EQ(tlTrackerMatchRegion(tracker.get(), &maskView, nullptr, 10, 9, 40, &disparity, nullptr), TL_EINVAL);
    EXPECT_EQ(tlTrackerMatchRegion(tracker.get(), &maskView, nullptr, 0, 10, 0, &disparity, nullptr), TL_EINVAL);
    const tlImage small{scene.width / 2, scene.height, scene.width, 1, mask.data()};
    EXPECT_EQ(tlTrackerMatchRegion(tracker.get(), &small, nullptr, 0, 10, 40, &disparity, nullptr), TL_EINVAL);
    const tlWindow negative{0, 0, -1, 5};
    EXPECT_EQ(tlTrackerMatchRegion(tracker.get(), &maskView, &negative, 0, 10, 40, &disparity, nullptr), TL_EINVAL);
}

namespace {

// The cost as tlTrackerMatchRegion computed it before its sums were taken
// over row runs (one sample at a time, at each eighth on its own): the
// mean over the samples and channels of min(|8 left - f R(x1 - 1) - (8 - f)
// R(x1)|, 8 cap) / 8, x1 = x - whole; samples whose match leaves the image
// skipped. RETURN -1 when none is left.
double referenceCost(const cv::Mat &left, const cv::Mat &right, const std::vector<cv::Point> &samples, int whole,
                     int eighths, int cap)
{
    const int step = eighths > 0 ? 1 : 0;
    long long sum = 0;
    int counted = 0;
    for (const cv::Point &s : samples) {
        const int x1 = s.x - whole, x0 = x1 - step;
        if (x0 < 0 || x0 + 1 >= right.cols)
            continue;
        const cv::Vec3b l = left.at<cv::Vec3b>(s.y, s.x), at = right.at<cv::Vec3b>(s.y, x1);
        const cv::Vec3b before = eighths > 0 ? right.at<cv::Vec3b>(s.y, x1 - 1) : cv::Vec3b();
        for (int c = 0; c < 3; ++c)
            sum += std::min<long long>(std::llabs(8LL * l[c] - eighths * before[c] - (8 - eighths) * at[c]), 8LL * cap);
        ++counted;
    }
    return counted > 0 ? (static_cast<double>(sum) / 8.0) / (3.0 * counted) : -1.0;
}

// The search as it was: every whole disparity, the 17 eighths around the
// best one, the parabola through the best eighth and its neighbours.
bool referenceMatch(const cv::Mat &left, const cv::Mat &right, const std::vector<cv::Point> &samples, int minDisp,
                    int maxDisp, int cap, double &disparity, double &cost)
{
    double bestD = -1.0, bestCost = 0.0;
    for (int d = minDisp; d <= maxDisp; ++d) {
        const double c = referenceCost(left, right, samples, d, 0, cap);
        if (c >= 0.0 && (bestD < 0.0 || c < bestCost)) {
            bestD = d;
            bestCost = c;
        }
    }
    if (bestD < 0.0)
        return false;
    double costs[17];
    for (int k = -8; k <= 8; ++k) {
        const double d = bestD + k / 8.0;
        const int inEighths = static_cast<int>(bestD) * 8 + k;
        const int whole = inEighths >= 0 ? inEighths / 8 : -((-inEighths + 7) / 8);
        costs[k + 8] = d < minDisp || d > maxDisp ? -1.0
                                                  : referenceCost(left, right, samples, whole, inEighths - whole * 8, cap);
    }
    int bestStep = 8;
    for (int i = 0; i <= 16; ++i)
        if (costs[i] >= 0.0 && costs[i] < costs[bestStep])
            bestStep = i;
    double offset = 0.0;
    if (bestStep > 0 && bestStep < 16 && costs[bestStep - 1] >= 0.0 && costs[bestStep + 1] >= 0.0) {
        const double curvature = costs[bestStep - 1] + costs[bestStep + 1] - 2.0 * costs[bestStep];
        if (curvature > 0.0)
            offset = 0.5 * (costs[bestStep - 1] - costs[bestStep + 1]) / curvature;
    }
    disparity = bestD + (bestStep - 8 + offset) / 8.0;
    cost = costs[bestStep];
    return true;
}

} // namespace

// The sums over row runs (vectorised, the eighths sharing their terms) are
// the per-sample sums: on random textures, masks, windows (some at the
// image's edges, where samples leave the image), ranges and caps (some
// above 255), the same disparity and cost to the bit.
TEST(RegionMatch, SameBitsAsThePerSampleCost)
{
    constexpr int kWidth = 64, kHeight = 24;
    tlTracker *raw = tlTrackerCreate(nullptr);
    ASSERT_TRUE(raw);
    TrackerPtr tracker(raw);
    tlCalib calib;
    tlCalibRectifiedPair(&calib, kWidth, kHeight, 300.0, 12.0, 150.0, 0.0);
    ASSERT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS);
    cv::RNG rng(20261214);
    int compared = 0, clipped = 0;
    for (int trial = 0; trial < 200; ++trial) {
        // A left view, and a right one shifting it by a whole disparity
        // with smooth texture (so the match has a clear minimum), noise.
        cv::Mat left(kHeight, kWidth, CV_8UC3), right(kHeight, kWidth, CV_8UC3);
        cv::Mat coarse(kHeight / 4 + 1, kWidth / 4 + 1, CV_8UC3);
        rng.fill(coarse, cv::RNG::UNIFORM, 0, 256);
        cv::resize(coarse, left, left.size(), 0, 0, cv::INTER_LINEAR);
        // Half of the windows reach the right edge, a third of the ranges
        // start at 0 (where the last column's match leaves the image); the
        // shift lies in the range (the edges matter where the best is).
        const int minDisp = trial % 3 == 0 ? 0 : rng.uniform(0, 8), maxDisp = minDisp + rng.uniform(0, 14);
        const int shift = rng.uniform(minDisp, maxDisp + 1);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x)
                right.at<cv::Vec3b>(y, x) = left.at<cv::Vec3b>(y, std::min(kWidth - 1, x + shift));
        cv::Mat noise(kHeight, kWidth, CV_8UC3);
        rng.fill(noise, cv::RNG::UNIFORM, 0, 7);
        right += noise;
        tlImage leftView = tlImageView(left), rightView = tlImageView(right);
        ASSERT_EQ(tlTrackerSetImages(tracker.get(), &leftView, &rightView, 0.0), TL_SUCCESS);
        std::vector<unsigned char> mask(static_cast<size_t>(kWidth) * kHeight, 0);
        const double density = rng.uniform(0.2, 1.0);
        for (unsigned char &m : mask)
            m = rng.uniform(0.0, 1.0) < density ? 255 : 0;
        const tlImage maskView{kWidth, kHeight, kWidth, 1, mask.data()};
        const int wx = rng.uniform(0, kWidth - 1), wy = rng.uniform(0, kHeight - 1);
        const int ww = trial % 2 == 1 ? kWidth - wx : rng.uniform(1, kWidth - wx + 1);
        const tlWindow window{wx, wy, ww, rng.uniform(1, kHeight - wy + 1)};
        const int cap = trial % 5 == 0 ? 300 : rng.uniform(1, 80);
        std::vector<cv::Point> samples;
        for (int y = window.y; y < window.y + window.height; ++y)
            for (int x = window.x; x < window.x + window.width; ++x)
                if (mask[static_cast<size_t>(y) * kWidth + x])
                    samples.emplace_back(x, y);
        double expected = 0.0, expectedCost = 0.0, disparity = -1.0, cost = -1.0;
        const bool found = !samples.empty() &&
                           referenceMatch(left, right, samples, minDisp, maxDisp, cap, expected, expectedCost);
        const int status = tlTrackerMatchRegion(tracker.get(), &maskView, &window, minDisp, maxDisp, cap, &disparity, &cost);
        if (!found) {
            EXPECT_EQ(status, TL_ENOTFOUND) << "trial " << trial;
            continue;
        }
        ASSERT_EQ(status, TL_SUCCESS) << "trial " << trial;
        EXPECT_EQ(disparity, expected) << "trial " << trial;
        EXPECT_EQ(cost, expectedCost) << "trial " << trial;
        ++compared;
        clipped += window.x <= maxDisp || (minDisp == 0 && window.x + window.width == kWidth);
    }
    // Most trials find a region, and some have samples leaving the image.
    EXPECT_GT(compared, 150);
    EXPECT_GT(clipped, 40);
}
