/* template.cpp - skeleton backend for a newcomer to copy: each step a real camera needs, filled here with a synthetic moving pattern. */
//
// To add a backend for a new camera:
//   1. copy this folder to hal/src/<name>/, rename the class and the factory;
//   2. declare the factory in backend.h and list it in hal.cpp's two tables;
//   3. add the source file to hal/CMakeLists.txt;
//   4. fill in the four methods below (each says what a camera does there).
//
// Registered as "template", it also serves as a camera-less source for the
// apps and tests: a textured background with a bright disc moving on a
// circle, the right view shifted by a fixed disparity, timestamps spaced by
// the frame period. It never reads a clock and never sleeps, so it is
// deterministic and runs as fast as the caller grabs.
#include "../backend.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace hal {
namespace {

constexpr int kDefaultWidth = 320;   // px
constexpr int kDefaultHeight = 240;  // px
constexpr double kDefaultFps = 15.0; // frames per second
constexpr int kDisparityPx = 8;      // right view = left view shifted left by this

class TemplateBackend final : public Backend {
public:
    /* Step 1, open: find the device named by `source` and negotiate size,
     * format and rate; report what cannot be given with HAL_ENODEV,
     * HAL_EACCES or HAL_EFORMAT and a message naming the device.
     * Here `source` is the number of frames to produce ("" or "0": endless). */
    int open(const std::string &source, const halOptions &options) override
    {
        char *end = nullptr;
        frameLimit_ = source.empty() ? 0 : std::strtol(source.c_str(), &end, 10);
        if (!source.empty() && (*end != '\0' || frameLimit_ < 0))
            return fail(HAL_EINVAL, "template source '" + source + "' is not a frame count");
        width_ = options.width > 0 ? options.width : kDefaultWidth;
        height_ = options.height > 0 ? options.height : kDefaultHeight;
        fps_ = options.fps > 0.0 ? options.fps : kDefaultFps;
        if (width_ < 4 * kDisparityPx || height_ < 16)
            return fail(HAL_EFORMAT, "template cannot give " + std::to_string(width_) + "x" +
                                         std::to_string(height_) + " (too small)");
        background_ = cv::Mat(height_, width_, CV_8UC3);
        // A texture stereo matching can lock onto: a smooth colour ramp plus
        // a deterministic checker pattern.
        for (int v = 0; v < height_; ++v)
            for (int u = 0; u < width_; ++u) {
                const int checker = ((u / 8) + (v / 8)) % 2 ? 40 : 0;
                background_.at<cv::Vec3b>(v, u) =
                    cv::Vec3b(static_cast<uchar>(60 + checker), static_cast<uchar>(u * 160 / width_),
                              static_cast<uchar>(v * 160 / height_));
            }
        return HAL_SUCCESS;
    }

    /* Step 2, start: queue buffers and start streaming. */
    int start() override { return HAL_SUCCESS; }

    /* Step 3, grab: wait (with a timeout: HAL_ETIMEOUT) for the next frame of
     * each view, convert to 8-bit BGR, pair them, stamp the pair with the
     * capture time [ms] and point `pair` at images this object owns. A frame
     * that cannot be decoded is HAL_ECORRUPT with the next grab going on; a
     * device that went away is HAL_ENODEV. */
    int grab(halPair &pair) override
    {
        pair = halPair{};
        if (frameLimit_ > 0 && produced_ >= frameLimit_)
            return HAL_EOF;
        const long index = produced_++;
        const double tMs = index * 1000.0 / fps_;
        const double phase = tMs / 1000.0; // one revolution per 2*pi seconds
        const cv::Point centre(static_cast<int>(width_ / 2 + width_ / 4 * std::cos(phase)),
                               static_cast<int>(height_ / 2 + height_ / 4 * std::sin(phase)));
        background_.copyTo(left_);
        cv::circle(left_, centre, height_ / 10, cv::Scalar(90, 140, 220), cv::FILLED);
        // The right camera sees everything kDisparityPx further left.
        right_ = cv::Mat(left_.size(), left_.type(), cv::Scalar::all(0));
        left_.colRange(kDisparityPx, width_).copyTo(right_.colRange(0, width_ - kDisparityPx));
        pair.left = view(left_);
        pair.right = view(right_);
        pair.tMs = tMs;
        pair.index = index;
        return HAL_SUCCESS;
    }

    /* Step 4, stop: stop streaming and release the buffers (halStart may
     * follow, so keep the device open until the destructor). */
    int stop() override { return HAL_SUCCESS; }

    long frameCount() const override { return frameLimit_ > 0 ? frameLimit_ : -1; }

private:
    static halImage view(cv::Mat &image)
    {
        return halImage{image.cols, image.rows, static_cast<int>(image.step[0]), image.channels(),
                        image.data};
    }

    int width_ = 0, height_ = 0;
    double fps_ = kDefaultFps;
    long frameLimit_ = 0;
    long produced_ = 0;
    cv::Mat background_, left_, right_;
};

} // namespace

std::unique_ptr<Backend> makeTemplateBackend()
{
    return std::make_unique<TemplateBackend>();
}

} // namespace hal
