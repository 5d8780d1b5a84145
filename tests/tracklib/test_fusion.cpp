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

namespace {

// tlFindBlob by its definition, every placement's count summed pixel by
// pixel over the whole window: the best count, ties to the placement
// nearest the window centre, then the first in row order; the region of the
// placements within 2 % of the blob's area of the best along its row and
// column; the centroid and the median (element pixels / 2 in order) of the
// plane's pixels there. RETURN false when no placement reaches `threshold`.
bool referenceFindBlob(const cv::Mat &mask, const cv::Mat &disp, int blobWidth, int blobHeight, double dispCenter,
                       double tolerance, double threshold, const cv::Rect &window, tlPoint &location,
                       double &confidence)
{
    const int blobW = std::min(blobWidth, window.width), blobH = std::min(blobHeight, window.height);
    const float low = static_cast<float>(dispCenter - tolerance), high = static_cast<float>(dispCenter + tolerance);
    auto inPlane = [&](int x, int y) {
        const float d = disp.at<float>(y, x);
        return mask.at<unsigned char>(y, x) != 0 && d >= low && d <= high;
    };
    const int placementsX = window.width - blobW + 1, placementsY = window.height - blobH + 1;
    cv::Mat counts(placementsY, placementsX, CV_32S, cv::Scalar(0));
    for (int y = 0; y < placementsY; ++y)
        for (int x = 0; x < placementsX; ++x)
            for (int v = 0; v < blobH; ++v)
                for (int u = 0; u < blobW; ++u)
                    counts.at<int>(y, x) += inPlane(window.x + x + u, window.y + y + v);
    int bestCount = -1, bestX = 0, bestY = 0;
    long bestDistance = 0;
    for (int y = 0; y < placementsY; ++y)
        for (int x = 0; x < placementsX; ++x) {
            const int count = counts.at<int>(y, x);
            const long dx = 2L * x - (window.width - blobW), dy = 2L * y - (window.height - blobH);
            if (count > bestCount || (count == bestCount && dx * dx + dy * dy < bestDistance)) {
                bestCount = count;
                bestX = x;
                bestY = y;
                bestDistance = dx * dx + dy * dy;
            }
        }
    confidence = 100.0 * bestCount / (static_cast<double>(blobW) * blobH);
    if (bestCount <= 0 || confidence < threshold)
        return false;
    const double nearBest = bestCount - 0.02 * blobW * blobH;
    int firstX = bestX, lastX = bestX, firstY = bestY, lastY = bestY;
    while (firstX > 0 && counts.at<int>(bestY, firstX - 1) >= nearBest)
        --firstX;
    while (lastX + 1 < placementsX && counts.at<int>(bestY, lastX + 1) >= nearBest)
        ++lastX;
    while (firstY > 0 && counts.at<int>(firstY - 1, bestX) >= nearBest)
        --firstY;
    while (lastY + 1 < placementsY && counts.at<int>(lastY + 1, bestX) >= nearBest)
        ++lastY;
    double sumU = 0.0, sumV = 0.0;
    std::vector<float> disparities;
    for (int y = window.y + firstY; y < window.y + lastY + blobH; ++y)
        for (int x = window.x + firstX; x < window.x + lastX + blobW; ++x)
            if (inPlane(x, y)) {
                sumU += x;
                sumV += y;
                disparities.push_back(disp.at<float>(y, x));
            }
    std::sort(disparities.begin(), disparities.end());
    location.ix = sumU / disparities.size();
    location.iy = sumV / disparities.size();
    location.id = disparities[disparities.size() / 2];
    return true;
}

} // namespace

// Random masks of blocks and speckle (plateaus and ties among equally full
// placements), disparities in and out of the plane, random blobs, windows
// and thresholds (some at or under 2 %, where the search is not narrowed to
// the plane): tlFindBlob gives the definition's answer, to the bit.
TEST(FindBlob, SameAnswerAsTheDefinitionOnRandomMaps)
{
    cv::RNG rng(4546);
    int found = 0;
    for (int trial = 0; trial < 600; ++trial) {
        Maps maps = makeMaps(rng.uniform(20, 90), rng.uniform(20, 70));
        const int blocks = rng.uniform(1, 5);
        for (int k = 0; k < blocks; ++k) {
            const cv::Rect rect(rng.uniform(0, maps.mask.cols), rng.uniform(0, maps.mask.rows), rng.uniform(2, 30),
                                rng.uniform(2, 30));
            paintBlob(maps, rect & cv::Rect(0, 0, maps.mask.cols, maps.mask.rows),
                      static_cast<float>(rng.uniform(8.0, 14.0)), rng.uniform(0.5, 1.0));
        }
        for (int k = rng.uniform(0, 60); k > 0; --k) { // speckle at random depths, some invalid
            const int x = rng.uniform(0, maps.mask.cols), y = rng.uniform(0, maps.mask.rows);
            maps.mask.at<unsigned char>(y, x) = 255;
            maps.disp.at<float>(y, x) = k % 5 == 0 ? TL_DISP_INVALID : static_cast<float>(rng.uniform(5.0, 16.0));
        }
        const int x = rng.uniform(0, maps.mask.cols / 2), y = rng.uniform(0, maps.mask.rows / 2);
        const cv::Rect window(x, y, rng.uniform(1, maps.mask.cols - x + 1), rng.uniform(1, maps.mask.rows - y + 1));
        const tlWindow tlWin{window.x, window.y, window.width, window.height};
        const int blobW = rng.uniform(1, 25), blobH = rng.uniform(1, 25);
        const double centre = rng.uniform(9.0, 13.0), tolerance = rng.uniform(0.0, 3.0);
        const double threshold = trial % 4 == 0 ? rng.uniform(0.0, 2.0) : rng.uniform(2.0, 90.0);
        tlPoint expected{}, got{};
        double expectedFill = 0.0, gotFill = 0.0;
        const bool want =
            referenceFindBlob(maps.mask, maps.disp, blobW, blobH, centre, tolerance, threshold, window, expected,
                              expectedFill);
        const int status = tlFindBlob(&maps.dispView, &maps.maskView, blobW, blobH, centre, tolerance, threshold,
                                      &tlWin, &got, &gotFill);
        ASSERT_EQ(status, want ? TL_SUCCESS : TL_ENOTFOUND) << "trial " << trial;
        if (!want)
            continue;
        ++found;
        // the same integer sums, divided from another origin
        EXPECT_NEAR(got.ix, expected.ix, 1e-9) << "trial " << trial;
        EXPECT_NEAR(got.iy, expected.iy, 1e-9) << "trial " << trial;
        EXPECT_EQ(got.id, expected.id) << "trial " << trial;
        EXPECT_EQ(gotFill, expectedFill) << "trial " << trial;
    }
    EXPECT_GT(found, 120);
}
