// test_common.cpp - tlTrackerSetImages / tlTrackerShareImages: the lazily rectified and grey-converted pair equals the full-frame conversion exactly, frames never leak into each other, and a shared pair is read in place, never written.
#include "distorted_rig.h"
#include <tracklib/tlOpenCV.h>
#include <tracklib/trackLib.h>

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <memory>

namespace {

struct TrackerDeleter {
    void operator()(tlTracker *tracker) const { tlTrackerDestroy(tracker); }
};
using TrackerPtr = std::unique_ptr<tlTracker, TrackerDeleter>;

// The full-frame rectification tlTrackerSetCalib documents: stereoRectify
// with CALIB_ZERO_DISPARITY, alpha 0, CV_16SC2 maps, bilinear remap.
void fullRemap(const tlCalib &calib, const cv::Mat &left, const cv::Mat &right, cv::Mat &leftOut,
               cv::Mat &rightOut)
{
    const cv::Size size(calib.imageWidth, calib.imageHeight);
    cv::Mat M1(3, 3, CV_64F, const_cast<double *>(calib.M1)), M2(3, 3, CV_64F, const_cast<double *>(calib.M2));
    cv::Mat D1(1, 14, CV_64F, const_cast<double *>(calib.D1)), D2(1, 14, CV_64F, const_cast<double *>(calib.D2));
    cv::Mat R(3, 3, CV_64F, const_cast<double *>(calib.R)), T(3, 1, CV_64F, const_cast<double *>(calib.T));
    cv::Mat R1, R2, P1, P2, Q, map1a, map1b, map2a, map2b;
    cv::stereoRectify(M1, D1, M2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0.0);
    cv::initUndistortRectifyMap(M1, D1, R1, P1, size, CV_16SC2, map1a, map1b);
    cv::initUndistortRectifyMap(M2, D2, R2, P2, size, CV_16SC2, map2a, map2b);
    cv::remap(left, leftOut, map1a, map1b, cv::INTER_LINEAR);
    cv::remap(right, rightOut, map2a, map2b, cv::INTER_LINEAR);
}

// Band-limited random colour texture (so the matcher finds matches and the
// bilinear interpolation has something to interpolate).
cv::Mat texture(cv::Size size, uint64_t seed)
{
    cv::RNG rng(seed);
    cv::Mat image(size, CV_8UC3);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(image, image, cv::Size(5, 5), 1.2);
    return image;
}

cv::Mat matOf(const tlImage &view)
{
    return cv::Mat(view.height, view.width, CV_8UC(view.channels), view.data, static_cast<size_t>(view.stride));
}

cv::Mat matOf(const tlDispImage &view)
{
    return cv::Mat(view.height, view.width, CV_32F, view.data, static_cast<size_t>(view.stride));
}

// The disparity the tracker returns in `window` against our matcher run on
// the grey full-frame rectification: the count of differing pixels.
int disparityMismatches(tlTracker *tracker, const tlWindow &window, int minDisp, int maxDisp,
                        const cv::Mat &leftRect, const cv::Mat &rightRect)
{
    tlDispImage view;
    EXPECT_EQ(tlTrackerDisparity(tracker, &window, minDisp, maxDisp, &view), TL_SUCCESS);
    cv::Mat leftGray, rightGray;
    cv::cvtColor(leftRect, leftGray, cv::COLOR_BGR2GRAY);
    cv::cvtColor(rightRect, rightGray, cv::COLOR_BGR2GRAY);
    cv::Mat expected(leftGray.size(), CV_32F, cv::Scalar(TL_DISP_INVALID));
    tlImage l = tlImageView(leftGray), r = tlImageView(rightGray);
    tlDispImage e{expected.cols, expected.rows, static_cast<int>(expected.step[0]), expected.ptr<float>()};
    EXPECT_EQ(tlStereoCompute(&l, &r, &window, minDisp, maxDisp, &tlTrackerParams(tracker)->stereo, &e),
              TL_SUCCESS);
    const cv::Rect rect = cv::Rect(window.x, window.y, window.width, window.height) & cv::Rect(0, 0, 320, 240);
    cv::Mat differ;
    cv::compare(matOf(view)(rect), expected(rect), differ, cv::CMP_NE);
    return cv::countNonZero(differ);
}

/* Regions are rectified only when read (tracking windows, the colour
 * filter's window, the full views), in pieces and in any order; every piece
 * must be the full-frame remap's pixels, bit for bit (tolerance 0: the maps
 * are the same and bilinear remapping is per pixel), and the matcher must
 * see the grey of exactly those pixels. */
TEST(TrackerImages, LazyRectificationEqualsFullFrameRemap)
{
    const tlCalib calib = distortedRig(0.5);
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    ASSERT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS) << tlTrackerError(tracker.get());
    cv::Mat left = texture(cv::Size(320, 240), 1), right = texture(cv::Size(320, 240), 2);
    // The right view: the left shifted by 12 px, so the windows find matches.
    cv::Mat shifted = texture(cv::Size(320, 240), 3);
    left(cv::Rect(12, 0, 308, 240)).copyTo(shifted(cv::Rect(0, 0, 308, 240)));
    right = shifted;
    cv::Mat leftRect, rightRect;
    fullRemap(calib, left, right, leftRect, rightRect);

    tlImage l = tlImageView(left), r = tlImageView(right);
    ASSERT_EQ(tlTrackerSetImages(tracker.get(), &l, &r, 0.0), TL_SUCCESS);
    // The caller may reuse its buffers at once.
    left.setTo(cv::Scalar(7, 7, 7));
    right.setTo(cv::Scalar(9, 9, 9));

    // First a window whose block columns and rows start on a tile corner of
    // the lazy images (x - 7 = 176, y - 7 = 144), so a prefilter that read
    // one pixel beyond what was produced would differ; then overlapping
    // windows, one at the border, one wide range, one narrow.
    EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{183, 151, 40, 30}, 3, 10, leftRect, rightRect), 0);
    EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{100, 60, 80, 70}, 8, 16, leftRect, rightRect), 0);
    EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{150, 100, 90, 90}, 0, 40, leftRect, rightRect), 0);
    EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{-20, 180, 100, 100}, 2, 30, leftRect, rightRect), 0);

    // The colour filter's window of an object, then the whole left and right views.
    tlObject *object = tlObjectCreate(tracker.get(), TL_STD);
    object->window = tlWindow{30, 20, 64, 48};
    cv::Mat mask(240, 320, CV_8U, cv::Scalar(0));
    tlImage maskView = tlImageView(mask);
    EXPECT_EQ(tlProcessImages(tracker.get(), object, &maskView), TL_SUCCESS);
    tlObjectDestroy(object);
    tlImage leftView, rightView;
    ASSERT_EQ(tlTrackerLeftImage(tracker.get(), &leftView), TL_SUCCESS);
    ASSERT_EQ(tlTrackerRightImage(tracker.get(), &rightView), TL_SUCCESS);
    EXPECT_EQ(cv::norm(matOf(leftView), leftRect, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(matOf(rightView), rightRect, cv::NORM_INF), 0.0);

    // The next pair: nothing of the first may survive in images or disparity.
    cv::Mat left2 = texture(cv::Size(320, 240), 4), right2 = left2.clone();
    left2(cv::Rect(9, 0, 311, 240)).copyTo(right2(cv::Rect(0, 0, 311, 240)));
    cv::Mat leftRect2, rightRect2;
    fullRemap(calib, left2, right2, leftRect2, rightRect2);
    l = tlImageView(left2), r = tlImageView(right2);
    ASSERT_EQ(tlTrackerSetImages(tracker.get(), &l, &r, 66.7), TL_SUCCESS);
    EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{120, 80, 60, 60}, 4, 14, leftRect2, rightRect2), 0);
    tlDispImage disp;
    ASSERT_EQ(tlTrackerDisparity(tracker.get(), nullptr, 0, 0, &disp), TL_SUCCESS);
    ASSERT_EQ(tlTrackerRightImage(tracker.get(), &rightView), TL_SUCCESS);
    ASSERT_EQ(tlTrackerLeftImage(tracker.get(), &leftView), TL_SUCCESS);
    EXPECT_EQ(cv::norm(matOf(leftView), leftRect2, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(matOf(rightView), rightRect2, cv::NORM_INF), 0.0);
}

/* An already rectified pair is copied, not remapped: the views are the
 * caller's pixels, and a disparity window of the second frame leaves the
 * rest of the map invalid (the first frame's windows were reset). */
TEST(TrackerImages, RectifiedPairIsCopiedAndCacheEmptied)
{
    tlCalib calib;
    tlCalibRectifiedPair(&calib, 320, 240, 300.0, 10.0, 120.0, 0.0);
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    ASSERT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS);
    cv::Mat left = texture(cv::Size(320, 240), 5), right = left.clone();
    left(cv::Rect(10, 0, 310, 240)).copyTo(right(cv::Rect(0, 0, 310, 240)));
    const cv::Mat leftCopy = left.clone(), rightCopy = right.clone();
    tlImage l = tlImageView(left), r = tlImageView(right);
    ASSERT_EQ(tlTrackerSetImages(tracker.get(), &l, &r, 0.0), TL_SUCCESS);
    EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{40, 40, 100, 100}, 5, 15, leftCopy, rightCopy), 0);
    EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{200, 120, 100, 100}, 0, 63, leftCopy, rightCopy), 0);
    left.setTo(cv::Scalar(1, 2, 3));
    tlImage leftView;
    ASSERT_EQ(tlTrackerLeftImage(tracker.get(), &leftView), TL_SUCCESS);
    EXPECT_EQ(cv::norm(matOf(leftView), leftCopy, cv::NORM_INF), 0.0);

    ASSERT_EQ(tlTrackerSetImages(tracker.get(), &l, &r, 66.7), TL_SUCCESS);
    const tlWindow window{60, 60, 50, 50};
    tlDispImage disp;
    ASSERT_EQ(tlTrackerDisparity(tracker.get(), &window, 5, 15, &disp), TL_SUCCESS);
    cv::Mat outside(240, 320, CV_8U, cv::Scalar(255));
    outside(cv::Rect(window.x, window.y, window.width, window.height)).setTo(0);
    EXPECT_EQ(cv::countNonZero((matOf(disp) != TL_DISP_INVALID) & outside), 0);
}

/* tlTrackerMaskedDisparity: every set pixel of the mask reads what matching
 * the whole window gives (to the bit), and a strip of the window without a
 * set pixel is not matched (left invalid, the frame's map being reset). */
TEST(TrackerImages, MaskedDisparityEqualsTheWholeWindowsAtTheMask)
{
    tlCalib calib;
    tlCalibRectifiedPair(&calib, 320, 240, 300.0, 10.0, 120.0, 0.0);
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    ASSERT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS);
    cv::Mat left = texture(cv::Size(320, 240), 6), right = left.clone();
    left(cv::Rect(8, 0, 312, 240)).copyTo(right(cv::Rect(0, 0, 312, 240)));
    tlImage l = tlImageView(left), r = tlImageView(right);
    ASSERT_EQ(tlTrackerSetImages(tracker.get(), &l, &r, 0.0), TL_SUCCESS);

    // An L (a hand and the furniture beside it) and a far speck, with
    // empty rows between them: strips of the window that hold no set pixel.
    const tlWindow window{40, 20, 240, 200};
    cv::Mat mask(240, 320, CV_8U, cv::Scalar(0));
    mask(cv::Rect(50, 25, 30, 110)).setTo(255);
    mask(cv::Rect(50, 110, 200, 25)).setTo(255);
    mask(cv::Rect(260, 205, 3, 3)).setTo(255);
    mask.at<unsigned char>(140, 30) = 255; // outside the window: not asked for
    mask.at<unsigned char>(10, 100) = 255;
    tlImage maskView = tlImageView(mask);
    tlDispImage disp;
    ASSERT_EQ(tlTrackerMaskedDisparity(tracker.get(), &maskView, &window, 4, 12, &disp), TL_SUCCESS);
    const cv::Mat masked = matOf(disp).clone();
    cv::Mat inWindow(240, 320, CV_8U, cv::Scalar(0));
    inWindow(cv::Rect(window.x, window.y, window.width, window.height)).setTo(255);
    const cv::Mat asked = mask & inWindow;
    EXPECT_GT(cv::countNonZero((masked != TL_DISP_INVALID) & asked), cv::countNonZero(asked) * 9 / 10);
    // rows 150-200 of the window hold no set pixel
    EXPECT_EQ(cv::countNonZero(masked(cv::Rect(window.x, 150, window.width, 50)) != TL_DISP_INVALID), 0);

    ASSERT_EQ(tlTrackerSetImages(tracker.get(), &l, &r, 66.7), TL_SUCCESS);
    ASSERT_EQ(tlTrackerDisparity(tracker.get(), &window, 4, 12, &disp), TL_SUCCESS);
    const cv::Mat whole = matOf(disp);
    cv::Mat differs;
    cv::compare(masked, whole, differs, cv::CMP_NE);
    EXPECT_EQ(cv::countNonZero(differs & asked), 0);

    cv::Mat small(120, 160, CV_8U, cv::Scalar(255));
    tlImage smallView = tlImageView(small);
    EXPECT_EQ(tlTrackerMaskedDisparity(tracker.get(), &smallView, &window, 4, 12, &disp), TL_EINVAL);
    EXPECT_EQ(tlTrackerMaskedDisparity(tracker.get(), &maskView, nullptr, 4, 12, &disp), TL_EINVAL);
    EXPECT_EQ(tlTrackerMaskedDisparity(tracker.get(), &maskView, &window, 12, 4, &disp), TL_EINVAL);
}

/* tlTrackerShareImages: the pair is read in place (the left view of an
 * already rectified pair is the caller's buffer), gives what the copied
 * pair gives to the bit, and is never written: neither by rectifying a
 * distorted pair nor by the copied pair that follows it. */
TEST(TrackerImages, SharedPairIsReadInPlaceAndNeverWritten)
{
    tlCalib rectified;
    tlCalibRectifiedPair(&rectified, 320, 240, 300.0, 10.0, 120.0, 0.0);
    const tlCalib distorted = distortedRig(0.5);
    for (const bool remapped : {false, true}) {
        const tlCalib &calib = remapped ? distorted : rectified;
        TrackerPtr tracker(tlTrackerCreate(nullptr));
        ASSERT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS);
        cv::Mat left = texture(cv::Size(320, 240), 7), right = left.clone();
        left(cv::Rect(11, 0, 309, 240)).copyTo(right(cv::Rect(0, 0, 309, 240)));
        const cv::Mat leftBefore = left.clone(), rightBefore = right.clone();
        cv::Mat leftRect, rightRect;
        if (remapped) {
            fullRemap(calib, leftBefore, rightBefore, leftRect, rightRect);
        } else {
            leftRect = leftBefore;
            rightRect = rightBefore;
        }
        tlImage l = tlImageView(left), r = tlImageView(right);
        ASSERT_EQ(tlTrackerShareImages(tracker.get(), &l, &r, 0.0), TL_SUCCESS);
        EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{40, 40, 100, 100}, 5, 15, leftRect, rightRect), 0);
        EXPECT_EQ(disparityMismatches(tracker.get(), tlWindow{180, 100, 100, 100}, 0, 63, leftRect, rightRect), 0);
        tlImage leftView, rightView;
        ASSERT_EQ(tlTrackerLeftImage(tracker.get(), &leftView), TL_SUCCESS);
        ASSERT_EQ(tlTrackerRightImage(tracker.get(), &rightView), TL_SUCCESS);
        EXPECT_EQ(cv::norm(matOf(leftView), leftRect, cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(matOf(rightView), rightRect, cv::NORM_INF), 0.0);
        if (!remapped) {
            EXPECT_EQ(leftView.data, left.data); // in place, not a copy
        }

        // The next pair copied: the shared buffers are let go of, not written.
        cv::Mat left2 = texture(cv::Size(320, 240), 8), right2 = texture(cv::Size(320, 240), 9);
        l = tlImageView(left2), r = tlImageView(right2);
        ASSERT_EQ(tlTrackerSetImages(tracker.get(), &l, &r, 66.7), TL_SUCCESS);
        ASSERT_EQ(tlTrackerLeftImage(tracker.get(), &leftView), TL_SUCCESS);
        ASSERT_EQ(tlTrackerRightImage(tracker.get(), &rightView), TL_SUCCESS);
        EXPECT_NE(leftView.data, left.data);
        EXPECT_EQ(cv::norm(left, leftBefore, cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(right, rightBefore, cv::NORM_INF), 0.0);
    }
}

} // namespace
