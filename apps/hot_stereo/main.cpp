// main.cpp - hot_stereo: full-frame block-matching disparity of a rectified pair, written as a 16-bit PNG of disparity x 16.
#include <tracklib/trackLib.h>

#include <CLI/CLI.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

namespace {

// Exit status for bad arguments or unusable input (CONTRACTS.md section 6).
constexpr int kExitBadInput = 2;
// The PNG holds disparity in 1/16 px, as cv::StereoBM's output does.
constexpr double kDisparityScale = 16.0;

int fail(const std::string &message)
{
    std::cerr << "hot_stereo: " << message << "\n";
    return kExitBadInput;
}

} // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Full-frame block-matching disparity of a rectified stereo pair. Writes OUT as a "
                 "16-bit PNG holding disparity x 16 (0 = no match) and prints time_ms, the "
                 "matching time alone, as the last line."};
    std::string leftPath, rightPath, outPath;
    tlStereoParams params;
    tlStereoParamsDefault(&params);
    int numDisparities = params.numDisparities;
    int blockSize = params.blockSize;
    app.add_option("LEFT", leftPath, "rectified left image")->required();
    app.add_option("RIGHT", rightPath, "rectified right image")->required();
    app.add_option("OUT", outPath, "output disparity PNG (16-bit, disparity x 16)")->required();
    app.add_option("--num-disparities", numDisparities, "disparities searched, from 0 [px]")
        ->capture_default_str();
    app.add_option("--block-size", blockSize, "odd matching block side [px]")->capture_default_str();
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp &help) {
        return app.exit(help);
    } catch (const CLI::ParseError &error) {
        return fail(error.what());
    }

    if (numDisparities < 1 || numDisparities > 1024)
        return fail("--num-disparities must be in [1, 1024], got " + std::to_string(numDisparities));
    if (blockSize < 3 || blockSize > 21 || blockSize % 2 == 0)
        return fail("--block-size must be odd in [3, 21], got " + std::to_string(blockSize));
    for (const std::string &path : {leftPath, rightPath})
        if (!std::filesystem::is_regular_file(path))
            return fail("no such file: " + path);
    cv::Mat left = cv::imread(leftPath, cv::IMREAD_GRAYSCALE);
    if (left.empty())
        return fail("cannot read an image from " + leftPath);
    cv::Mat right = cv::imread(rightPath, cv::IMREAD_GRAYSCALE);
    if (right.empty())
        return fail("cannot read an image from " + rightPath);
    if (left.size() != right.size())
        return fail("left image is " + std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                    " but right image is " + std::to_string(right.cols) + "x" + std::to_string(right.rows));

    params.blockSize = blockSize;
    params.numDisparities = numDisparities;
    cv::Mat disparity(left.size(), CV_32F);
    tlImage leftView{left.cols, left.rows, static_cast<int>(left.step[0]), 1, left.data};
    tlImage rightView{right.cols, right.rows, static_cast<int>(right.step[0]), 1, right.data};
    tlDispImage out{disparity.cols, disparity.rows, static_cast<int>(disparity.step[0]), disparity.ptr<float>()};
    const auto start = std::chrono::steady_clock::now();
    const int status = tlStereoCompute(&leftView, &rightView, nullptr, params.minDisparity,
                                       params.minDisparity + numDisparities - 1, &params, &out);
    const auto end = std::chrono::steady_clock::now();
    if (status != TL_SUCCESS)
        return fail("matching failed (code " + std::to_string(status) + ")");

    /* 0 means no match, so a match at d = 0 is written as 1 (1/16 px). */
    cv::Mat png(disparity.size(), CV_16U);
    for (int y = 0; y < disparity.rows; ++y) {
        const float *in = disparity.ptr<float>(y);
        uint16_t *outRow = png.ptr<uint16_t>(y);
        for (int x = 0; x < disparity.cols; ++x)
            outRow[x] = in[x] == TL_DISP_INVALID
                            ? 0
                            : static_cast<uint16_t>(std::max(1.0, std::round(in[x] * kDisparityScale)));
    }
    try {
        if (!cv::imwrite(outPath, png))
            return fail("cannot write " + outPath);
    } catch (const cv::Exception &error) {
        return fail("cannot write " + outPath + ": " + error.what());
    }
    std::cout << "time_ms: " << std::chrono::duration<double, std::milli>(end - start).count() << "\n";
    return 0;
}
