// test_filter.cpp - normalised-colour filter and morphology (tlFilter.h) against exact truth.
#include "layered_scene.h"

#include <tracklib/trackLib.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

using hot_test::colourFromChromaticity;

namespace {

const tlColorBounds kSkin{TL_SKIN_NR_MIN, TL_SKIN_NR_MAX, TL_SKIN_NG_MIN, TL_SKIN_NG_MAX};

// The definition of tlTypes.h, in doubles: the reference the filter must match.
bool referencePass(const cv::Vec3b &bgr, const tlColorBounds &bounds)
{
    const int sum = bgr[0] + bgr[1] + bgr[2];
    if (sum < 30)
        return false;
    const int nr = static_cast<int>(std::floor(255.0 * bgr[2] / sum));
    const int ng = static_cast<int>(std::floor(255.0 * bgr[1] / sum));
    return nr >= bounds.nrMin && nr <= bounds.nrMax && ng >= bounds.ngMin && ng <= bounds.ngMax;
}

cv::Vec3b toPixel(const cv::Vec3d &colour)
{
    return cv::Vec3b(cv::saturate_cast<unsigned char>(colour[0]),
                     cv::saturate_cast<unsigned char>(colour[1]),
                     cv::saturate_cast<unsigned char>(colour[2]));
}

unsigned char filterOne(const cv::Vec3b &pixel, const tlColorBounds &bounds)
{
    cv::Mat bgr(1, 1, CV_8UC3, cv::Scalar(pixel[0], pixel[1], pixel[2]));
    cv::Mat mask(1, 1, CV_8U, cv::Scalar(99));
    tlImage bgrView = tlImageView(bgr), maskView = tlImageView(mask);
    EXPECT_EQ(tlFilterColor(&bgrView, nullptr, &bounds, &maskView), TL_SUCCESS);
    return mask.at<unsigned char>(0, 0);
}

} // namespace

// Skin chromaticity does not depend on luminance (seed 4.2.1): the same
// (nr, ng) from very dark to very light skin must pass.
TEST(FilterColor, SkinTonesOfOneChromaticityPassFromDarkToLight)
{
    for (double nr : {88.0, 97.0, 107.0}) {
        for (double ng : {72.0, 76.0, 81.0}) {
            for (double sum : {60.0, 150.0, 300.0, 450.0, 650.0}) {
                const cv::Vec3b pixel = toPixel(colourFromChromaticity(nr, ng, sum));
                EXPECT_EQ(filterOne(pixel, kSkin), 255)
                    << "nr " << nr << " ng " << ng << " sum " << sum;
            }
        }
    }
}

// Colours just outside the box (one step of nr or ng beyond a bound, with an
// integer pixel chosen so its exact chromaticity is known) must fail.
TEST(FilterColor, NearMissColoursFail)
{
    // R+G+B = 255 makes nr = R and ng = G exactly.
    const cv::Vec3b insideCorner(255 - 85 - 70, 70, 85);
    EXPECT_EQ(filterOne(insideCorner, kSkin), 255);
    const cv::Vec3b insideOpposite(255 - 110 - 83, 83, 110);
    EXPECT_EQ(filterOne(insideOpposite, kSkin), 255);
    EXPECT_EQ(filterOne(cv::Vec3b(255 - 84 - 76, 76, 84), kSkin), 0);   // nr 84
    EXPECT_EQ(filterOne(cv::Vec3b(255 - 111 - 76, 76, 111), kSkin), 0); // nr 111
    EXPECT_EQ(filterOne(cv::Vec3b(255 - 97 - 69, 69, 97), kSkin), 0);   // ng 69
    EXPECT_EQ(filterOne(cv::Vec3b(255 - 97 - 84, 84, 97), kSkin), 0);   // ng 84
    // grey (nr = ng = 85): the wall colour of most rooms is not skin
    EXPECT_EQ(filterOne(cv::Vec3b(120, 120, 120), kSkin), 0);
}

TEST(FilterColor, DarkPixelsNeverPass)
{
    // chromaticity (97, 76) but R+G+B = 29: below the dark limit of tlFilter.h
    const cv::Vec3b dark(9, 9, 11);
    EXPECT_EQ(filterOne(dark, kSkin), 0);
    const cv::Vec3b justBright(10, 9, 11); // sum 30, nr 93, ng 76
    EXPECT_EQ(filterOne(justBright, kSkin), 255);
}

// Every pixel of a random image must agree exactly with the definition
// (zero tolerance: the filter is a pure function of integer inputs).
TEST(FilterColor, MatchesDefinitionOnRandomColours)
{
    cv::Mat bgr(300, 300, CV_8UC3);
    cv::RNG rng(42);
    rng.fill(bgr, cv::RNG::UNIFORM, 0, 256);
    // Bias a third of the rows towards skin and a sixth towards orange so
    // both outcomes are well represented for each box below.
    for (int row = 0; row < 150; ++row)
        for (int col = 0; col < bgr.cols; ++col) {
            const double sum = rng.uniform(20.0, 700.0);
            const bool orange = row >= 100;
            const double nr = orange ? rng.uniform(135.0, 165.0) : rng.uniform(80.0, 115.0);
            const double ng = orange ? rng.uniform(72.0, 98.0) : rng.uniform(65.0, 88.0);
            bgr.at<cv::Vec3b>(row, col) = toPixel(colourFromChromaticity(nr, ng, sum));
        }
    // the seed's skin box, an orange box, and bounds outside 0-255 (the
    // vector path's 16-bit lanes cannot hold them: the scalar path must agree)
    const tlColorBounds boundsCases[] = {kSkin, {140, 160, 78, 92}, {-5, 300, 60, 255}};
    for (const tlColorBounds &bounds : boundsCases) {
        cv::Mat mask(bgr.size(), CV_8U, cv::Scalar(99));
        tlImage bgrView = tlImageView(bgr), maskView = tlImageView(mask);
        ASSERT_EQ(tlFilterColor(&bgrView, nullptr, &bounds, &maskView), TL_SUCCESS);
        int mismatches = 0, passes = 0;
        for (int row = 0; row < bgr.rows; ++row)
            for (int col = 0; col < bgr.cols; ++col) {
                const bool expected = referencePass(bgr.at<cv::Vec3b>(row, col), bounds);
                const unsigned char got = mask.at<unsigned char>(row, col);
                mismatches += got != (expected ? 255 : 0);
                passes += expected;
            }
        EXPECT_EQ(mismatches, 0) << "bounds nr " << bounds.nrMin << "-" << bounds.nrMax;
        EXPECT_GT(passes, 1000); // the pass branch was really exercised
    }
}

// tlProcessImages: the object's window of the tracker's rectified left image
// is colour-filtered, and disparity is computed there over the object's
// range (around its disparity once tracked).
namespace {

// The filter's per-pixel loop before its vector path took one multiply-add
// per bound (the old vector path computed the same products in 32-bit
// lanes): the reference the rewrite must match to the bit.
void oldFilterColor(const cv::Mat &bgr, const cv::Rect &roi, const tlColorBounds &bounds, cv::Mat &mask)
{
    const int nrLow = bounds.nrMin, nrHigh = bounds.nrMax + 1;
    const int ngLow = bounds.ngMin, ngHigh = bounds.ngMax + 1;
    for (int row = roi.y; row < roi.y + roi.height; ++row)
        for (int col = roi.x; col < roi.x + roi.width; ++col) {
            const cv::Vec3b pixel = bgr.at<cv::Vec3b>(row, col);
            const int sum = pixel[0] + pixel[1] + pixel[2];
            const int red255 = 255 * pixel[2], green255 = 255 * pixel[1];
            const bool pass = sum >= 30 && nrLow * sum <= red255 && red255 < nrHigh * sum &&
                              ngLow * sum <= green255 && green255 < ngHigh * sum;
            mask.at<unsigned char>(row, col) = pass ? 255 : 0;
        }
}

} // namespace

// Random images (every colour, half of them near the box), random bounds
// (0 and 255 among them, where the vector path's 16-bit pairs are at their
// widest), windows at any offset and width (the vector steps and the
// scalar tail), inside a larger strided image: the same mask as the old
// loop, pixel for pixel.
TEST(FilterColor, SameBitsAsTheOldLoopOnRandomInputs)
{
    cv::RNG rng(4545);
    int checked = 0, passed = 0;
    for (int trial = 0; trial < 200; ++trial) {
        cv::Mat big(rng.uniform(10, 70), rng.uniform(40, 220), CV_8UC3);
        rng.fill(big, cv::RNG::UNIFORM, 0, 256);
        if (trial % 2 == 0)
            for (int row = 0; row < big.rows; ++row)
                for (int col = 0; col < big.cols; ++col)
                    big.at<cv::Vec3b>(row, col) = toPixel(colourFromChromaticity(
                        rng.uniform(70.0, 125.0), rng.uniform(60.0, 95.0), rng.uniform(10.0, 765.0)));
        const int innerX = rng.uniform(0, 4), innerY = rng.uniform(0, 4);
        cv::Mat bgr = big(cv::Rect(innerX, innerY, big.cols - innerX - rng.uniform(0, 4), big.rows - innerY));
        const int x = rng.uniform(0, bgr.cols / 2), y = rng.uniform(0, bgr.rows / 2);
        const cv::Rect window(x, y, rng.uniform(1, bgr.cols - x + 1), rng.uniform(1, bgr.rows - y + 1));
        const int corners[] = {0, 255};
        auto bound = [&](int k) { return trial % 7 == 0 ? corners[rng.uniform(0, 2)] : rng.uniform(k, k + 60); };
        int nr0 = bound(60), nr1 = bound(80), ng0 = bound(50), ng1 = bound(70);
        const tlColorBounds bounds{std::min(nr0, nr1), std::max(nr0, nr1), std::min(ng0, ng1), std::max(ng0, ng1)};
        cv::Mat got(bgr.size(), CV_8U, cv::Scalar(99)), expected(bgr.size(), CV_8U, cv::Scalar(99));
        tlImage bgrView = tlImageView(bgr), maskView = tlImageView(got);
        const tlWindow tlWin{window.x, window.y, window.width, window.height};
        ASSERT_EQ(tlFilterColor(&bgrView, &tlWin, &bounds, &maskView), TL_SUCCESS);
        oldFilterColor(bgr, window, bounds, expected);
        ASSERT_EQ(cv::countNonZero(got != expected), 0) << "trial " << trial;
        checked += window.area();
        passed += cv::countNonZero(expected(window) == 255);
    }
    EXPECT_GT(checked, 50000);
    EXPECT_GT(passed, checked / 20); // both outcomes well represented
}

TEST(ProcessImages, FiltersTheWindowAndComputesItsDisparity)
{
    hot_test::LayeredScene scene;
    scene.layers.push_back(hot_test::wallLayer(scene, 6.0, cv::Vec3d(125, 130, 135), 1));
    hot_test::Layer hand;
    hand.centreU = 160.0;
    hand.centreV = 120.0;
    hand.halfWidth = hand.halfHeight = 20.0;
    hand.disparity = 24.0;
    hand.colourBgr = colourFromChromaticity(97, 76, 420);
    scene.layers.push_back(hand);
    tlTracker *tracker = hot_test::makeTracker(scene);
    ASSERT_NE(tracker, nullptr);
    ASSERT_EQ(hot_test::setScene(tracker, scene, 0.0), TL_SUCCESS);
    tlObject *object = tlObjectCreate(tracker, TL_STD);
    object->window = tlWindow{120, 80, 80, 80};
    object->status = TL_OK; // tracked: disparity only within 24 +- 2
    object->location.id = 24.0;
    cv::Mat nrg(240, 320, CV_8U, cv::Scalar(99)), binary(240, 320, CV_8U, cv::Scalar(99));
    tlImage nrgView = tlImageView(nrg), binaryView = tlImageView(binary);
    ASSERT_EQ(tlProcessImagesMorph(tracker, object, &nrgView, &binaryView, 2, 4), TL_SUCCESS);
    // the reference: tlFilterColor + tlMorph on the tracker's own left image
    tlImage left;
    ASSERT_EQ(tlTrackerLeftImage(tracker, &left), TL_SUCCESS);
    cv::Mat expected(240, 320, CV_8U, cv::Scalar(99));
    tlImage expectedView = tlImageView(expected);
    tlFilterColor(&left, &object->window, &object->color, &expectedView);
    EXPECT_EQ(cv::countNonZero(nrg != expected), 0);
    tlMorph(&expectedView, &object->window, 2, 4);
    EXPECT_EQ(cv::countNonZero(binary != expected), 0);
    // the hand's 41x41 pixels pass (the noise-free render), give or take its outline
    EXPECT_NEAR(cv::countNonZero(nrg == 255), 41 * 41, 41 * 4);
    tlDispImage disp;
    ASSERT_EQ(tlTrackerDisparity(tracker, &object->window, 22, 26, &disp), TL_SUCCESS);
    const cv::Mat dispMat(disp.height, disp.width, CV_32F, disp.data, static_cast<size_t>(disp.stride));
    // the hand's centre was matched, within sub-pixel accuracy (0.25 px: noise-free texture)
    EXPECT_NEAR(dispMat.at<float>(120, 160), 24.0f, 0.25f);
    tlObjectDestroy(object);
    tlTrackerDestroy(tracker);
}

// Only the window is written; a view with a stride larger than its width
// (a cv::Mat ROI) is read and written correctly.
TEST(FilterColor, WritesOnlyInsideTheWindowAndHonoursStride)
{
    cv::Mat bigBgr(100, 120, CV_8UC3, cv::Scalar(40, 40, 200)); // red: not skin
    cv::Mat bgr = bigBgr(cv::Rect(10, 5, 80, 60));
    const cv::Vec3b skin = toPixel(colourFromChromaticity(97, 76, 400));
    bgr(cv::Rect(20, 10, 30, 30)).setTo(cv::Scalar(skin[0], skin[1], skin[2]));
    cv::Mat bigMask(100, 120, CV_8U, cv::Scalar(99));
    cv::Mat mask = bigMask(cv::Rect(3, 7, 80, 60));
    tlImage bgrView = tlImageView(bgr), maskView = tlImageView(mask);
    const tlWindow window{15, 5, 40, 40};
    ASSERT_EQ(tlFilterColor(&bgrView, &window, &kSkin, &maskView), TL_SUCCESS);
    for (int row = 0; row < mask.rows; ++row)
        for (int col = 0; col < mask.cols; ++col) {
            const bool inWindow = col >= 15 && col < 55 && row >= 5 && row < 45;
            const bool inSkin = col >= 20 && col < 50 && row >= 10 && row < 40;
            const int expected = !inWindow ? 99 : (inSkin ? 255 : 0);
            ASSERT_EQ(mask.at<unsigned char>(row, col), expected) << col << "," << row;
        }
    EXPECT_EQ(cv::countNonZero(bigMask != 99), 40 * 40); // nothing outside the view either
}

TEST(FilterColor, RejectsBadArguments)
{
    cv::Mat bgr(10, 10, CV_8UC3), mask(10, 11, CV_8U);
    tlImage bgrView = tlImageView(bgr), maskView = tlImageView(mask);
    EXPECT_EQ(tlFilterColor(&bgrView, nullptr, &kSkin, &maskView), TL_EINVAL);
    EXPECT_EQ(tlFilterColor(&bgrView, nullptr, nullptr, &maskView), TL_EINVAL);
    EXPECT_EQ(tlFilterColor(&maskView, nullptr, &kSkin, &bgrView), TL_EINVAL);
}

// The seed's opening (erode 2, dilate 4) removes speckle and keeps a shape
// where it was: a clean 21x21 square comes out 23x23 with the same centre
// (exact: OpenCV's default anchors would have moved it by 1 px).
TEST(Morph, RemovesSpeckleAndKeepsTheShapeCentred)
{
    cv::Mat mask = cv::Mat::zeros(120, 160, CV_8U);
    mask(cv::Rect(50, 40, 21, 21)).setTo(255); // centre (60, 50)
    cv::RNG rng(3);
    for (int speck = 0; speck < 200; ++speck) {
        const int col = rng.uniform(0, 160), row = rng.uniform(0, 120);
        if (col >= 45 && col < 76 && row >= 35 && row < 66)
            continue; // keep speckle off the square so the truth stays exact
        mask.at<unsigned char>(row, col) = 255;
    }
    tlImage view = tlImageView(mask);
    ASSERT_EQ(tlMorph(&view, nullptr, 2, 4), TL_SUCCESS);
    EXPECT_EQ(cv::countNonZero(mask), 23 * 23); // all 200 isolated specks gone
    const cv::Moments moments = cv::moments(mask, true);
    EXPECT_NEAR(moments.m10 / moments.m00, 60.0, 1e-9);
    EXPECT_NEAR(moments.m01 / moments.m00, 50.0, 1e-9);
}

TEST(Morph, TouchesOnlyTheWindow)
{
    cv::Mat mask = cv::Mat::zeros(60, 80, CV_8U);
    mask(cv::Rect(0, 0, 80, 60)).setTo(255);
    mask.at<unsigned char>(30, 70) = 0; // a hole outside the window stays
    mask.at<unsigned char>(30, 20) = 0; // a one-pixel hole inside is closed
    tlImage view = tlImageView(mask);
    const tlWindow window{5, 5, 40, 40};
    ASSERT_EQ(tlMorph(&view, &window, 0, 3), TL_SUCCESS);
    EXPECT_EQ(mask.at<unsigned char>(30, 70), 0);
    EXPECT_EQ(mask.at<unsigned char>(30, 20), 255);
    EXPECT_EQ(tlMorph(&view, &window, -1, 3), TL_EINVAL);
}
