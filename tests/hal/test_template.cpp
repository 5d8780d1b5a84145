// test_template.cpp - the skeleton backend's synthetic stereo pattern: size, timestamps, disparity, determinism.
#include <hal/hal.h>

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

namespace {

cv::Mat matOf(const halImage &image)
{
    return cv::Mat(image.height, image.width, CV_8UC3, image.data, static_cast<size_t>(image.stride));
}

} // namespace

TEST(Template, GivesTheRequestedSizeRateAndFrameCount)
{
    halOptions options{};
    options.width = 160;
    options.height = 120;
    options.fps = 20.0;
    char err[256] = "";
    halGrabber *grabber = halOpen("template", "5", &options, err, sizeof err);
    ASSERT_NE(grabber, nullptr) << err;
    ASSERT_EQ(halStart(grabber), HAL_SUCCESS);
    EXPECT_EQ(halFrameCount(grabber), 5);
    halPair pair;
    for (long index = 0; index < 5; ++index) {
        ASSERT_EQ(halGrab(grabber, &pair), HAL_SUCCESS) << halError(grabber);
        EXPECT_EQ(pair.index, index);
        EXPECT_NEAR(pair.tMs, index * 50.0, 1e-9); // 20 fps = 50 ms, rounding only
        EXPECT_EQ(pair.left.width, 160);
        EXPECT_EQ(pair.left.height, 120);
        EXPECT_EQ(pair.left.channels, 3);
        // The right view is the left one shifted by 8 px: exactly, since
        // both come from the same synthetic image.
        cv::Mat left = matOf(pair.left), right = matOf(pair.right);
        EXPECT_EQ(cv::norm(left.colRange(8, 160), right.colRange(0, 152), cv::NORM_INF), 0.0);
    }
    EXPECT_EQ(halGrab(grabber, &pair), HAL_EOF);
    halClose(grabber);
}

TEST(Template, ThePatternMoves)
{
    char err[256] = "";
    halGrabber *grabber = halOpen("template", "", nullptr, err, sizeof err);
    ASSERT_NE(grabber, nullptr) << err;
    ASSERT_EQ(halStart(grabber), HAL_SUCCESS);
    EXPECT_EQ(halFrameCount(grabber), -1); // endless
    halPair pair;
    ASSERT_EQ(halGrab(grabber, &pair), HAL_SUCCESS);
    cv::Mat first = matOf(pair.left).clone();
    for (int i = 0; i < 10; ++i)
        ASSERT_EQ(halGrab(grabber, &pair), HAL_SUCCESS);
    // After 10 frames at 15 fps the disc has moved 0.67 rad along its circle:
    // tens of pixels, so the images must differ.
    EXPECT_GT(cv::norm(first, matOf(pair.left), cv::NORM_L1), 0.0);
    halClose(grabber);
}

TEST(Template, RejectsABadSource)
{
    char err[256] = "";
    EXPECT_EQ(halOpen("template", "many", nullptr, err, sizeof err), nullptr);
    EXPECT_NE(std::string(err).find("many"), std::string::npos) << err;
}
