// bench_scene.cpp - speed of the synthetic scene renderer, beside reading the same stereo pair from PNG files.
#include <filesystem>
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include "scene/scene.h"

namespace {

hot::scene::SceneOptions sceneOptions(int width, bool hard)
{
    hot::scene::SceneOptions o;
    o.scenario = "waving";
    o.width = width;
    o.height = width * 3 / 4;
    if (hard) o.setHard();
    return o;
}

// One stereo pair + truth maps + truth, rendered on the fly.
void BM_RenderStereoPair(benchmark::State &state)
{
    const hot::scene::SceneRenderer renderer(sceneOptions(static_cast<int>(state.range(0)), state.range(1) != 0));
    int index = 0;
    for (auto _ : state) {
        hot::scene::Frame frame = renderer.render(index++ % renderer.frameCount());
        benchmark::DoNotOptimize(frame.left.data);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderStereoPair)->Args({320, 0})->Args({320, 1})->Args({640, 0})->Unit(benchmark::kMillisecond);

// The peer: decoding the same pair from the PNG files of a recorded
// sequence (what a test would do with stored data instead of rendering).
void BM_ReadStereoPairPng(benchmark::State &state)
{
    namespace fs = std::filesystem;
    const int width = static_cast<int>(state.range(0));
    const fs::path dir = fs::temp_directory_path() / ("hot_bench_scene_" + std::to_string(std::random_device{}()));
    hot::scene::SceneOptions o = sceneOptions(width, false);
    o.seconds = 1;
    if (hot::scene::writeSequence(o, dir.string()) != 0) {
        state.SkipWithError("cannot write the sequence");
        return;
    }
    int index = 0;
    for (auto _ : state) {
        char name[16];
        std::snprintf(name, sizeof name, "%06d.png", index++ % 15);
        cv::Mat left = cv::imread((dir / "left" / name).string()), right = cv::imread((dir / "right" / name).string());
        benchmark::DoNotOptimize(left.data);
        benchmark::DoNotOptimize(right.data);
    }
    state.SetItemsProcessed(state.iterations());
    fs::remove_all(dir);
}
BENCHMARK(BM_ReadStereoPairPng)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
