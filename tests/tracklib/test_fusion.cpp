// test_fusion.cpp - colour/disparity histogram, plane extraction and the best-blob search (tlFilter.h) on maps with exact truth.
#include "layered_scene.h"

#include <tracklib/trackLib.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>


namespace {

struct Maps {
    cv::Mat mask;
    cv::Mat disp;
    tlImage maskView;
    tlDispImage dispView;
};

// An empty mask and an all-invalid disparity map of 160x120.
Maps makeMaps(int width = 160, int height = 120)
{
    Maps maps;
    maps.mask = cv::Mat::zeros(height, width, CV_8U);
    maps.disp = cv::Mat(height, width, CV_32F, cv::Scalar(TL_DISP_INVALID));
    maps.maskView = tlImageView(maps.mask);
    maps.dispView = tlDispView(maps.disp);
    return maps;
}

// Sets `rect` in the mask with a fraction `fill` of its pixels (a regular
// pattern, so the count is exact) at disparity `d`.
int paintBlob(Maps &maps, cv::Rect rect, float d, double fill = 1.0)
{
    int set = 0;
    for (int row = rect.y; row < rect.y + rect.height; ++row)
        for (int col = rect.x; col < rect.x + rect.width; ++col) {
            const int index = (row - rect.y) * rect.width + (col - rect.x);
            // pixel i is set when floor((i + 1) fill) > floor(i fill): exactly round(fill n)
            if (std::floor((index + 1) * fill) > std::floor(index * fill)) {
                maps.mask.at<unsigned char>(row, col) = 255;
                ++set;
            }
            maps.disp.at<float>(row, col) = d;
        }
    return set;
}

} // namespace

TEST(BuildHistogram, PeakIsAtTheDisparityWithTheLargestArea)
{
    Maps maps = makeMaps();
    paintBlob(maps, cv::Rect(10, 10, 30, 20), 23.4f); // 600 px
    paintBlob(maps, cv::Rect(60, 60, 20, 20), 10.2f); // 400 px
    // background with a valid disparity but outside the colour mask: not counted
    maps.disp(cv::Rect(100, 0, 60, 120)).setTo(31.0f);
    int histogram[64];
    EXPECT_EQ(tlBuildHistogram(&maps.maskView, &maps.dispView, nullptr, 1.0, histogram, 64), 23);
    EXPECT_EQ(histogram[23], 600);
    EXPECT_EQ(histogram[10], 400);
    EXPECT_EQ(histogram[31], 0);
    // finer bins: 23.4 falls in [23.0, 23.5)
    int fine[128];
    EXPECT_EQ(tlBuildHistogram(&maps.maskView, &maps.dispView, nullptr, 0.5, fine, 128), 46);
    EXPECT_EQ(fine[20], 400);
    // restricted to a window holding only the second blob
    const tlWindow window{50, 50, 40, 40};
    EXPECT_EQ(tlBuildHistogram(&maps.maskView, &maps.dispView, &window, 1.0, histogram, 64), 10);
}

TEST(BuildHistogram, IgnoresInvalidDisparityAndReportsEmpty)
{
    Maps maps = makeMaps();
    maps.mask(cv::Rect(0, 0, 50, 50)).setTo(255); // colour but no disparity
    int histogram[64];
    EXPECT_EQ(tlBuildHistogram(&maps.maskView, &maps.dispView, nullptr, 1.0, histogram, 64),
              TL_ENOTFOUND);
    EXPECT_EQ(tlBuildHistogram(&maps.maskView, &maps.dispView, nullptr, 0.0, histogram, 64),
              TL_EINVAL);
    EXPECT_EQ(tlBuildHistogram(&maps.maskView, nullptr, nullptr, 1.0, histogram, 64), TL_EINVAL);
}

TEST(ExtractPlane, KeepsMaskPixelsInTheDisparityRange)
{
    Maps maps = makeMaps();
    const int near = paintBlob(maps, cv::Rect(10, 10, 30, 30), 30.0f, 0.75);
    paintBlob(maps, cv::Rect(60, 10, 30, 30), 20.0f);
    paintBlob(maps, cv::Rect(110, 10, 30, 30), 34.5f); // just outside [28, 34]
    cv::Mat plane(maps.mask.size(), CV_8U, cv::Scalar(77));
    tlImage planeView = tlImageView(plane);
    EXPECT_EQ(tlExtractPlane(&maps.dispView, &maps.maskView, 28.0, 34.0, nullptr, &planeView), near);
    EXPECT_EQ(near, 675);
    EXPECT_EQ(cv::countNonZero(plane(cv::Rect(10, 10, 30, 30))), near);
    EXPECT_EQ(cv::countNonZero(plane), near);
}

// The seed's tlFindBlob returned the first placement over the threshold in
// scan order; the best one must win. A weak blob (85% full) comes first, a
// full one later: with threshold 80 both qualify, the full one is returned.
TEST(FindBlob, PicksTheBestBlobNotTheFirst)
{
    Maps maps = makeMaps();
    paintBlob(maps, cv::Rect(5, 5, 20, 20), 15.0f, 0.85);
    paintBlob(maps, cv::Rect(110, 80, 20, 20), 15.0f);
    tlPoint location{};
    double confidence = 0.0;
    ASSERT_EQ(tlFindBlob(&maps.dispView, &maps.maskView, 20, 20, 15.0, 2.0, 80.0, nullptr,
                         &location, &confidence),
              TL_SUCCESS);
    // the full blob's centroid is (119.5, 89.5); exact up to float rounding
    EXPECT_NEAR(location.ix, 119.5, 1e-9);
    EXPECT_NEAR(location.iy, 89.5, 1e-9);
    EXPECT_NEAR(location.id, 15.0, 1e-6);
    EXPECT_NEAR(confidence, 100.0, 1e-9);
}

TEST(FindBlob, ThresholdAndDisparityDecide)
{
    Maps maps = makeMaps();
    paintBlob(maps, cv::Rect(5, 5, 20, 20), 15.0f, 0.6); // too sparse for 80 %
    paintBlob(maps, cv::Rect(60, 60, 20, 20), 25.0f);    // full, but another plane
    tlPoint location{};
    EXPECT_EQ(tlFindBlob(&maps.dispView, &maps.maskView, 20, 20, 15.0, 2.0, 80.0, nullptr,
                         &location, nullptr),
              TL_ENOTFOUND);
    double confidence = 0.0;
    ASSERT_EQ(tlFindBlob(&maps.dispView, &maps.maskView, 20, 20, 15.0, 2.0, 50.0, nullptr,
                         &location, &confidence),
              TL_SUCCESS);
    EXPECT_NEAR(confidence, 60.0, 1e-9);
    // truth: the centroid of the pixels actually set (the sparse pattern is not centred)
    const cv::Moments truth = cv::moments(maps.mask(cv::Rect(0, 0, 40, 40)), true);
    EXPECT_NEAR(location.ix, truth.m10 / truth.m00, 1e-9);
    EXPECT_NEAR(location.iy, truth.m01 / truth.m00, 1e-9);
}

// The disparity reported is the median over the blob: robust to a minority
// of wrong matches (here 20% at the far end of the tolerance).
TEST(FindBlob, ReportsTheMedianDisparity)
{
    Maps maps = makeMaps();
    paintBlob(maps, cv::Rect(40, 40, 20, 20), 18.25f);
    maps.disp(cv::Rect(40, 40, 20, 4)).setTo(20.0f); // 80 of 400 pixels
    tlPoint location{};
    ASSERT_EQ(tlFindBlob(&maps.dispView, &maps.maskView, 20, 20, 18.0, 2.0, 80.0, nullptr,
                         &location, nullptr),
              TL_SUCCESS);
    EXPECT_FLOAT_EQ(static_cast<float>(location.id), 18.25f);
}

// Equal blobs: the one nearest the window centre (the prediction) wins.
TEST(FindBlob, TiesGoToTheWindowCentre)
{
    Maps maps = makeMaps();
    paintBlob(maps, cv::Rect(10, 50, 16, 16), 12.0f);
    paintBlob(maps, cv::Rect(90, 50, 16, 16), 12.0f);
    const tlWindow window{20, 20, 120, 80}; // centre u = 80: the right blob is nearer
    tlPoint location{};
    ASSERT_EQ(tlFindBlob(&maps.dispView, &maps.maskView, 16, 16, 12.0, 1.0, 90.0, &window,
                         &location, nullptr),
              TL_SUCCESS);
    EXPECT_NEAR(location.ix, 97.5, 1e-9);
    EXPECT_NEAR(location.iy, 57.5, 1e-9);
}

// A blob bigger than the window is searched at the window's size.
TEST(FindBlob, BlobLargerThanWindowIsClipped)
{
    Maps maps = makeMaps();
    paintBlob(maps, cv::Rect(30, 30, 40, 40), 20.0f);
    const tlWindow window{40, 40, 20, 20};
    tlPoint location{};
    double confidence = 0.0;
    ASSERT_EQ(tlFindBlob(&maps.dispView, &maps.maskView, 60, 60, 20.0, 1.0, 80.0, &window,
                         &location, &confidence),
              TL_SUCCESS);
    EXPECT_NEAR(confidence, 100.0, 1e-9);
    EXPECT_NEAR(location.ix, 49.5, 1e-9);
    EXPECT_EQ(tlFindBlob(&maps.dispView, &maps.maskView, 0, 10, 20.0, 1.0, 80.0, &window,
                         &location, nullptr),
              TL_EINVAL);
}

// An object larger than the blob gives many equally full placements; the
// location must be the object's centroid, not the corner nearest the window
// centre (the tie-break) - exact on a clean mask.
TEST(FindBlob, ObjectLargerThanTheBlobIsMeasuredWhole)
{
    Maps maps = makeMaps();
    paintBlob(maps, cv::Rect(100, 70, 30, 36), 22.0f); // centre (114.5, 87.5)
    tlPoint location{};
    double confidence = 0.0;
    ASSERT_EQ(tlFindBlob(&maps.dispView, &maps.maskView, 20, 24, 22.0, 2.0, 80.0, nullptr,
                         &location, &confidence),
              TL_SUCCESS);
    EXPECT_NEAR(location.ix, 114.5, 1e-9);
    EXPECT_NEAR(location.iy, 87.5, 1e-9);
    EXPECT_NEAR(confidence, 100.0, 1e-9);
}
