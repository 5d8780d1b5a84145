// bench_track.cpp - colour filter, one tracking step and full-frame localisation at 640x480, beside cv::StereoBM, single-threaded.
#include "../tests/tracklib/layered_scene.h"

#include <tracklib/trackLib.h>

#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>

namespace {

using hot_test::colourFromChromaticity;
using hot_test::Layer;
using hot_test::LayeredScene;

// 640x480, f = 600 px, 10 cm baseline: a hand 2.4 m away is at d = 25, where
// its (10 + 2 x 15) cm tracking window is 100 px wide.
const hot_test::Rig kRig{600.0, 10.0, 120.0, 0.0};

// A room: grey wall, a skin-coloured face further back, the hand, a red
// distractor; noise and JPEG as from a webcam.
struct Frame {
    LayeredScene scene;
    cv::Mat left, right, leftGray, rightGray;
    Frame()
    {
        scene.width = 640;
        scene.height = 480;
        scene.layers.push_back(hot_test::wallLayer(scene, 10.0, cv::Vec3d(125, 130, 135), 1));
        scene.layers.push_back(hot_test::ellipse(420.0, 180.0, 60.0, 60.0, 20.0,
                                     colourFromChromaticity(97, 76, 450), 2));
        scene.layers.push_back(hot_test::rectangle(300.0, 260.0, 15.0, 15.0, 25.0,
                                     colourFromChromaticity(98, 75, 420), 3));
        scene.layers.push_back(hot_test::ellipse(150.0, 330.0, 40.0, 40.0, 30.0, cv::Vec3d(40, 40, 210), 4));
        scene.noiseSigma = 2.0;
        scene.jpegQuality = 85;
        hot_test::renderPair(scene, left, right);
        cv::cvtColor(left, leftGray, cv::COLOR_BGR2GRAY);
        cv::cvtColor(right, rightGray, cv::COLOR_BGR2GRAY);
    }
};

const Frame &frame()
{
    static const Frame instance;
    return instance;
}

// A tracker holding the frame; exits when the library refuses it (a broken
// build must not print numbers).
tlTracker *trackerWithFrame()
{
    tlTracker *tracker = hot_test::makeTracker(frame().scene, kRig);
    if (!tracker || hot_test::setScene(tracker, frame().scene, 0.0) != TL_SUCCESS) {
        std::fprintf(stderr, "bench_track: tracker setup failed\n");
        std::exit(2);
    }
    return tracker;
}

int setFrame(tlTracker *tracker, double tMs, bool share = false)
{
    cv::Mat left = frame().left, right = frame().right; // headers only
    tlImage leftView = tlImageView(left), rightView = tlImageView(right);
    return share ? tlTrackerShareImages(tracker, &leftView, &rightView, tMs)
                 : tlTrackerSetImages(tracker, &leftView, &rightView, tMs);
}

void BM_FilterColor_FullFrame(benchmark::State &state)
{
    cv::Mat bgr = frame().left.clone();
    cv::Mat mask(bgr.size(), CV_8U);
    tlImage bgrView = tlImageView(bgr), maskView = tlImageView(mask);
    const tlColorBounds skin{TL_SKIN_NR_MIN, TL_SKIN_NR_MAX, TL_SKIN_NG_MIN, TL_SKIN_NG_MAX};
    for (auto _ : state) {
        tlFilterColor(&bgrView, nullptr, &skin, &maskView);
        benchmark::DoNotOptimize(mask.data);
    }
}
BENCHMARK(BM_FilterColor_FullFrame)->Unit(benchmark::kMicrosecond);

void BM_FilterColor_Window100(benchmark::State &state)
{
    cv::Mat bgr = frame().left.clone();
    cv::Mat mask(bgr.size(), CV_8U);
    tlImage bgrView = tlImageView(bgr), maskView = tlImageView(mask);
    const tlColorBounds skin{TL_SKIN_NR_MIN, TL_SKIN_NR_MAX, TL_SKIN_NG_MIN, TL_SKIN_NG_MAX};
    const tlWindow window{250, 210, 100, 100};
    for (auto _ : state) {
        tlFilterColor(&bgrView, &window, &skin, &maskView);
        benchmark::DoNotOptimize(mask.data);
    }
}
BENCHMARK(BM_FilterColor_Window100)->Unit(benchmark::kMicrosecond);

// The per-frame cost every step pays once (an already rectified pair):
// copying the pair in and emptying the disparity cache; grey conversion
// (and remapping, with a real lens) happens later, per window read.
void BM_TrackerSetImages(benchmark::State &state)
{
    tlTracker *tracker = trackerWithFrame();
    double tMs = 0.0;
    for (auto _ : state)
        benchmark::DoNotOptimize(setFrame(tracker, tMs += 66.0));
    tlTrackerDestroy(tracker);
}
BENCHMARK(BM_TrackerSetImages)->Unit(benchmark::kMicrosecond);

// The same with the pair read in place (what hot::demo::Pipeline does):
// only the cache is emptied.
void BM_TrackerShareImages(benchmark::State &state)
{
    tlTracker *tracker = trackerWithFrame();
    double tMs = 0.0;
    for (auto _ : state)
        benchmark::DoNotOptimize(setFrame(tracker, tMs += 66.0, true));
    tlTrackerDestroy(tracker);
}
BENCHMARK(BM_TrackerShareImages)->Unit(benchmark::kMicrosecond);

// One tracking step of the hand (window ~100x100, +-8 px of disparity),
// including its windowed stereo: the disparity cache is emptied between
// iterations by giving the tracker the frame again, outside the timing.
void BM_TrackStdObject_Step(benchmark::State &state)
{
    tlTracker *tracker = trackerWithFrame();
    tlObject *object = tlObjectCreate(tracker, TL_STD);
    const tlWindow handBox{250, 200, 100, 120};
    tlBox box{};
    box.ix = handBox.x + handBox.width / 2.0;
    box.iy = handBox.y + handBox.height / 2.0;
    box.iwidth = handBox.width;
    box.iheight = handBox.height;
    tlPoint location{};
    if (tlLocateStdObject(tracker, &location, &box, object) != TL_OK) {
        std::fprintf(stderr, "bench_track: the hand was not located\n");
        std::exit(2);
    }
    object->trackDispRange = 8.0;
    const tlObject located = *object;
    const bool cachedDisparity = state.range(0) == 1;
    setFrame(tracker, located.timeMs + 66.0);
    int windowArea = 0, status = TL_OK;
    for (auto _ : state) {
        state.PauseTiming();
        *object = located;
        if (!cachedDisparity)
            setFrame(tracker, located.timeMs + 66.0);
        state.ResumeTiming();
        status = tlTrackStdObject(tracker, &location, object);
        windowArea = object->window.width * object->window.height;
    }
    if (status != TL_OK)
        state.SkipWithError("the hand was not tracked");
    state.counters["window_px"] = windowArea;
    tlObjectDestroy(object);
    tlTrackerDestroy(tracker);
}
// Arg 0: the real step. Arg 1: the window's disparity already cached (the
// same frame again), which leaves the colour, morphology and fusion part.
BENCHMARK(BM_TrackStdObject_Step)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Full-frame localisation (colour, full-range stereo over the frame,
// histogram, blob search) ...
void BM_LocateStdObject_FullFrame(benchmark::State &state)
{
    tlTracker *tracker = trackerWithFrame();
    tlObject *object = tlObjectCreate(tracker, TL_STD);
    tlPoint location{};
    int status = TL_OK;
    for (auto _ : state) {
        state.PauseTiming();
        setFrame(tracker, 0.0);
        state.ResumeTiming();
        status = tlLocateStdObject(tracker, &location, nullptr, object);
    }
    if (status != TL_OK)
        state.SkipWithError("nothing located");
    tlObjectDestroy(object);
    tlTrackerDestroy(tracker);
}
BENCHMARK(BM_LocateStdObject_FullFrame)->Unit(benchmark::kMillisecond);

// ... beside the peer it must not be slower than: cv::StereoBM alone
// (64 disparities, block 15) on the same grey pair.
void BM_StereoBM_FullFrame(benchmark::State &state)
{
    cv::Ptr<cv::StereoBM> matcher = cv::StereoBM::create(64, 15);
    cv::Mat disparity;
    for (auto _ : state) {
        matcher->compute(frame().leftGray, frame().rightGray, disparity);
        benchmark::DoNotOptimize(disparity.data);
    }
}
BENCHMARK(BM_StereoBM_FullFrame)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char **argv)
{
    cv::setNumThreads(1); // one core, as the targets are stated
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
