// bench_stereo.cpp - our block matcher beside cv::StereoBM, single-threaded: full frame, tracking window, Aloe.
#include <tracklib/tlOpenCV.h>
#include <tracklib/trackLib.h>

#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

struct GrayPair {
    cv::Mat left, right;
};

/* The books pair (data/real/left.jpg, right.jpg) or Aloe at half size, grey,
 * resized to `size` (an empty size keeps the half-size Aloe). */
GrayPair loadPair(const std::string &leftName, const std::string &rightName, cv::Size size)
{
    GrayPair pair;
    pair.left = cv::imread(std::string(HOT_DATA_DIR) + "/real/" + leftName, cv::IMREAD_GRAYSCALE);
    pair.right = cv::imread(std::string(HOT_DATA_DIR) + "/real/" + rightName, cv::IMREAD_GRAYSCALE);
    if (pair.left.empty() || pair.right.empty()) {
        std::fprintf(stderr, "bench_stereo: cannot read %s / %s under data/real\n", leftName.c_str(),
                     rightName.c_str());
        std::exit(2);
    }
    if (size.empty())
        size = cv::Size(pair.left.cols / 2, pair.left.rows / 2);
    cv::resize(pair.left, pair.left, size, 0, 0, cv::INTER_AREA);
    cv::resize(pair.right, pair.right, size, 0, 0, cv::INTER_AREA);
    return pair;
}

const GrayPair &booksPair(int width, int height)
{
    static const GrayPair small = loadPair("left.jpg", "right.jpg", cv::Size(320, 240));
    static const GrayPair large = loadPair("left.jpg", "right.jpg", cv::Size(640, 480));
    return width == 320 ? small : large;
    (void)height;
}

const GrayPair &aloePair()
{
    static const GrayPair pair = loadPair("aloeL.jpg", "aloeR.jpg", cv::Size());
    return pair;
}

void runOurs(benchmark::State &state, const GrayPair &pair, const tlWindow *window, int minDisp, int maxDisp)
{
    cv::setNumThreads(1);
    tlStereoParams params;
    tlStereoParamsDefault(&params);
    cv::Mat disparity(pair.left.size(), CV_32F);
    tlImage left = tlImageView(pair.left), right = tlImageView(pair.right);
    tlDispImage out{disparity.cols, disparity.rows, static_cast<int>(disparity.step[0]), disparity.ptr<float>()};
    for (auto _ : state) {
        if (tlStereoCompute(&left, &right, window, minDisp, maxDisp, &params, &out) != TL_SUCCESS)
            state.SkipWithError("tlStereoCompute failed");
        benchmark::DoNotOptimize(disparity.data);
    }
}

void runStereoBM(benchmark::State &state, const GrayPair &pair, int numDisparities)
{
    cv::setNumThreads(1);
    cv::Ptr<cv::StereoBM> matcher = cv::StereoBM::create(numDisparities, 15);
    cv::Mat disparity;
    for (auto _ : state) {
        matcher->compute(pair.left, pair.right, disparity);
        benchmark::DoNotOptimize(disparity.data);
    }
}

void BM_OursFullFrame(benchmark::State &state)
{
    const GrayPair &pair = booksPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    runOurs(state, pair, nullptr, 0, 63);
}

void BM_StereoBMFullFrame(benchmark::State &state)
{
    const GrayPair &pair = booksPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    runStereoBM(state, pair, 64);
}

/* Tracking: a 100x100 window around the image centre, prediction +- 8 px. */
void BM_OursWindow100PlusMinus8(benchmark::State &state)
{
    const GrayPair &pair = booksPair(640, 480);
    const tlWindow window{270, 190, 100, 100};
    runOurs(state, pair, &window, 20 - 8, 20 + 8);
}

/* The pipeline's tracking request (bench_pipeline, 640x480): a ~120x115
 * colour box, the predicted disparity +- 2 rounded out (6 values). */
void BM_OursWindow120PlusMinus2(benchmark::State &state)
{
    const GrayPair &pair = booksPair(640, 480);
    const tlWindow window{260, 180, 120, 115};
    runOurs(state, pair, &window, 20 - 2, 20 + 3);
}

void BM_OursAloeHalf128(benchmark::State &state)
{
    runOurs(state, aloePair(), nullptr, 0, 127);
}

void BM_StereoBMAloeHalf128(benchmark::State &state)
{
    runStereoBM(state, aloePair(), 128);
}

} // namespace

BENCHMARK(BM_OursFullFrame)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StereoBMFullFrame)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OursWindow100PlusMinus8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OursWindow120PlusMinus2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OursAloeHalf128)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StereoBMAloeHalf128)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
