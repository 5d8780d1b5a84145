// bench_calib.cpp - rectifying a stereo pair with trackLib's fixed-point maps beside OpenCV's float-map remap, single-threaded.
#include "../tests/tracklib/distorted_rig.h"
#include <tracklib/tlOpenCV.h>
#include <tracklib/trackLib.h>

#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

struct Pair {
    cv::Mat left, right;
};

const Pair &realPair()
{
    static const Pair pair = [] {
        Pair loaded{cv::imread(std::string(HOT_DATA_DIR) + "/real/calib/left01.jpg", cv::IMREAD_COLOR),
                    cv::imread(std::string(HOT_DATA_DIR) + "/real/calib/right01.jpg", cv::IMREAD_COLOR)};
        if (loaded.left.empty() || loaded.right.empty()) {
            std::fprintf(stderr, "bench_calib: cannot read data/real/calib/left01.jpg, right01.jpg\n");
            std::exit(2);
        }
        return loaded;
    }();
    return pair;
}

/* Ours: tlTrackerSetImages with the CV_16SC2 maps of tlTrackerSetCalib:
 * since rectification is lazy this is the copy of the pair and the cache
 * reset; then the full-frame views (tlTrackerLeftImage/RightImage, which
 * remap whatever is not done yet), so it does the peer's work. */
void BM_SetImages_TrackLib16SC2(benchmark::State &state)
{
    cv::setNumThreads(1);
    const tlCalib calib = distortedRig();
    tlTracker *tracker = tlTrackerCreate(nullptr);
    if (tlTrackerSetCalib(tracker, &calib) != TL_SUCCESS) {
        state.SkipWithError(tlTrackerError(tracker));
        tlTrackerDestroy(tracker);
        return;
    }
    const tlImage left = tlImageView(realPair().left), right = tlImageView(realPair().right);
    tlImage leftView, rightView;
    for (auto _ : state) {
        int status = tlTrackerSetImages(tracker, &left, &right, 0.0);
        status |= tlTrackerLeftImage(tracker, &leftView) | tlTrackerRightImage(tracker, &rightView);
        benchmark::DoNotOptimize(status);
    }
    tlTrackerDestroy(tracker);
}
BENCHMARK(BM_SetImages_TrackLib16SC2)->Unit(benchmark::kMillisecond);

/* A tracking frame with the real lens: tlTrackerSetImages, then what the
 * pipeline reads of it (head and both hands: three 120x115 disparity
 * windows of 6 disparities, which rectify and grey-convert only their
 * regions of both views, and the colour filter's window). Arg 1: the same
 * calibration without distortion (an already rectified pair, no remap), so
 * the difference is what rectification costs a tracking frame. */
void BM_TrackingFrame_TrackLib(benchmark::State &state)
{
    cv::setNumThreads(1);
    tlCalib calib = distortedRig();
    if (state.range(0) == 1)
        tlCalibRectifiedPair(&calib, calib.imageWidth, calib.imageHeight, calib.M1[0], 8.34, 120.0, 0.0);
    tlTracker *tracker = tlTrackerCreate(nullptr);
    if (tlTrackerSetCalib(tracker, &calib) != TL_SUCCESS) {
        state.SkipWithError(tlTrackerError(tracker));
        tlTrackerDestroy(tracker);
        return;
    }
    const tlImage left = tlImageView(realPair().left), right = tlImageView(realPair().right);
    const tlWindow windows[3] = {{260, 80, 120, 115}, {120, 220, 120, 115}, {420, 220, 120, 115}};
    cv::Mat mask(calib.imageHeight, calib.imageWidth, CV_8U);
    tlImage maskView{mask.cols, mask.rows, static_cast<int>(mask.step[0]), 1, mask.data};
    tlObject *object = tlObjectCreate(tracker, TL_STD);
    object->status = TL_OK;
    object->location.id = 30.0;
    for (auto _ : state) {
        tlTrackerSetImages(tracker, &left, &right, 0.0);
        for (const tlWindow &window : windows) {
            object->window = window; /* colour filter + disparity 28..33 in the window */
            benchmark::DoNotOptimize(tlProcessImages(tracker, object, &maskView));
        }
    }
    tlObjectDestroy(object);
    tlTrackerDestroy(tracker);
}
BENCHMARK(BM_TrackingFrame_TrackLib)->ArgName("rectified")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/* Peer: the same work with the float maps of OpenCV's stereo_calib sample
 * (initUndistortRectifyMap CV_32FC1, cv::remap INTER_LINEAR). */
void BM_SetImages_OpenCvFloatMaps(benchmark::State &state)
{
    cv::setNumThreads(1);
    const tlCalib calib = distortedRig();
    const cv::Size size(calib.imageWidth, calib.imageHeight);
    cv::Mat M1(3, 3, CV_64F, const_cast<double *>(calib.M1)), M2(3, 3, CV_64F, const_cast<double *>(calib.M2));
    cv::Mat D1(1, 14, CV_64F, const_cast<double *>(calib.D1)), D2(1, 14, CV_64F, const_cast<double *>(calib.D2));
    cv::Mat R(3, 3, CV_64F, const_cast<double *>(calib.R)), T(3, 1, CV_64F, const_cast<double *>(calib.T));
    cv::Mat R1, R2, P1, P2, Q, map1x, map1y, map2x, map2y;
    cv::stereoRectify(M1, D1, M2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0.0);
    cv::initUndistortRectifyMap(M1, D1, R1, P1, size, CV_32FC1, map1x, map1y);
    cv::initUndistortRectifyMap(M2, D2, R2, P2, size, CV_32FC1, map2x, map2y);
    cv::Mat left, right, leftGray, rightGray, disparity(size, CV_32F);
    for (auto _ : state) {
        cv::remap(realPair().left, left, map1x, map1y, cv::INTER_LINEAR);
        cv::remap(realPair().right, right, map2x, map2y, cv::INTER_LINEAR);
        cv::cvtColor(left, leftGray, cv::COLOR_BGR2GRAY);
        cv::cvtColor(right, rightGray, cv::COLOR_BGR2GRAY);
        disparity.setTo(TL_DISP_INVALID);
        benchmark::DoNotOptimize(disparity.data);
    }
}
BENCHMARK(BM_SetImages_OpenCvFloatMaps)->Unit(benchmark::kMillisecond);

/* The remap alone, both map types from the same rectification: what the
 * choice of CV_16SC2 in tlTrackerSetCalib is about. */
void remapOnly(benchmark::State &state, int mapType)
{
    cv::setNumThreads(1);
    const tlCalib calib = distortedRig();
    const cv::Size size(calib.imageWidth, calib.imageHeight);
    cv::Mat M1(3, 3, CV_64F, const_cast<double *>(calib.M1)), M2(3, 3, CV_64F, const_cast<double *>(calib.M2));
    cv::Mat D1(1, 14, CV_64F, const_cast<double *>(calib.D1)), D2(1, 14, CV_64F, const_cast<double *>(calib.D2));
    cv::Mat R(3, 3, CV_64F, const_cast<double *>(calib.R)), T(3, 1, CV_64F, const_cast<double *>(calib.T));
    cv::Mat R1, R2, P1, P2, Q, mapA, mapB, out;
    cv::stereoRectify(M1, D1, M2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0.0);
    cv::initUndistortRectifyMap(M1, D1, R1, P1, size, mapType, mapA, mapB);
    for (auto _ : state) {
        cv::remap(realPair().left, out, mapA, mapB, cv::INTER_LINEAR);
        benchmark::DoNotOptimize(out.data);
    }
}
void BM_Remap_16SC2(benchmark::State &state) { remapOnly(state, CV_16SC2); }
void BM_Remap_32FC1(benchmark::State &state) { remapOnly(state, CV_32FC1); }
BENCHMARK(BM_Remap_16SC2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Remap_32FC1)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
