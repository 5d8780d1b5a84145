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
