// test_v4l2.cpp - the V4L2 backends through a scripted device: format conversions, negotiation, pairing, and every fault (missing, permission, format, unplug, stall, damaged frames).
#include "fake_v4l2.h"
#include "sequence_fixture.h"

#include "v4l2/v4l2_backends.h"
#include "v4l2/v4l2_camera.h"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>

using hot_test::FakeCamera;
using hot_test::FakeFrame;
using hot_test::FakeV4l2System;

namespace {

constexpr int kWidth = 64, kHeight = 48;
constexpr double kPeriodMs = 1000.0 / 15.0;

/* A smooth colour image that differs per frame and per side (see
 * frameImage), so a pair can be checked against what was sent. */
cv::Mat sent(long index, bool right, int width = kWidth)
{
    return hot_test::frameImage(index, right, width, kHeight);
}

cv::Mat matOf(const halImage &image)
{
    return cv::Mat(image.height, image.width, CV_8UC3, image.data, static_cast<size_t>(image.stride));
}

/* `count` frames from t0 at 15 fps, each encoded by `encode`. */
template <class Encode>
void script(FakeCamera &camera, int count, double t0Ms, double latencyMs, bool right, Encode encode)
{
    for (int k = 0; k < count; ++k) {
        FakeFrame frame;
        frame.tMs = t0Ms + k * kPeriodMs;
        frame.arrivalMs = frame.tMs + latencyMs;
        frame.sequence = static_cast<uint32_t>(k);
        frame.bytes = encode(sent(k, right, camera.width));
        camera.frames.push_back(frame);
    }
}

auto yuyv = [](const cv::Mat &image) { return hot_test::encodeYuyv(image); };

struct Rig {
    std::shared_ptr<FakeV4l2System> system = std::make_shared<FakeV4l2System>();
    std::unique_ptr<hal::Backend> backend;

    FakeCamera &left() { return system->cameras["/dev/videoL"]; }
    FakeCamera &right() { return system->cameras["/dev/videoR"]; }

    int openDual(const halOptions &options = halOptions{})
    {
        backend = hal::makeDualV4l2Backend(system);
        return backend->open("/dev/videoL,/dev/videoR", options);
    }
};

bool contains(const std::string &text, const std::string &part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

// --- conversions -----------------------------------------------------------

TEST(V4l2Convert, YuyvWithRowPaddingDecodesToTheSentColours)
{
    const cv::Mat image = sent(3, false);
    const int padding = 16; // drivers may align rows: bytesperline > 2 * width
    const auto bytes = hot_test::encodeYuyv(image, padding);
    cv::Mat bgr;
    ASSERT_EQ(hal::convertToBgr(V4L2_PIX_FMT_YUYV, bytes.data(), bytes.size(), kWidth, kHeight,
                                2 * kWidth + padding, bgr),
              HAL_SUCCESS);
    ASSERT_EQ(bgr.size(), image.size());
    // 8-bit YCbCr quantisation and 2:1 chroma sharing cost ~1 level on this
    // smooth image; 3 still tells apart two frames (7 levels apart).
    EXPECT_LT(hot_test::meanAbsDiff(bgr, image), 3.0);
}

TEST(V4l2Convert, YuyvPureColoursComeBackWithinTwoLevels)
{
    // Flat patches of the primaries and grey: the limited-range formula
    // round trip is exact but for rounding, which is at most ~2 levels.
    for (cv::Scalar colour : {cv::Scalar(0, 0, 255), cv::Scalar(0, 255, 0), cv::Scalar(255, 0, 0),
                              cv::Scalar(128, 128, 128), cv::Scalar(60, 120, 200)}) {
        cv::Mat image(8, 8, CV_8UC3, colour);
        const auto bytes = hot_test::encodeYuyv(image);
        cv::Mat bgr;
        ASSERT_EQ(hal::convertToBgr(V4L2_PIX_FMT_YUYV, bytes.data(), bytes.size(), 8, 8, 16, bgr), HAL_SUCCESS);
        EXPECT_LE(cv::norm(bgr, image, cv::NORM_INF), 2.0) << colour;
    }
}

TEST(V4l2Convert, MjpegDecodesAndDamagedFramesAreCorrupt)
{
    const cv::Mat image = sent(5, true);
    auto bytes = hot_test::encodeMjpeg(image);
    cv::Mat bgr;
    ASSERT_EQ(hal::convertToBgr(V4L2_PIX_FMT_MJPEG, bytes.data(), bytes.size(), kWidth, kHeight, 0, bgr),
              HAL_SUCCESS);
    EXPECT_LT(hot_test::meanAbsDiff(bgr, image), 3.0); // quality 95 on a smooth image: ~1 level
    // UVC padding after the end-of-image marker is fine.
    auto padded = bytes;
    padded.resize(bytes.size() + 100, 0);
    EXPECT_EQ(hal::convertToBgr(V4L2_PIX_FMT_MJPEG, padded.data(), padded.size(), kWidth, kHeight, 0, bgr),
              HAL_SUCCESS);
    // A frame cut short on the bus, garbage, the wrong size.
    EXPECT_EQ(hal::convertToBgr(V4L2_PIX_FMT_MJPEG, bytes.data(), bytes.size() / 2, kWidth, kHeight, 0, bgr),
              HAL_ECORRUPT);
    std::vector<unsigned char> garbage(500, 0x55);
    EXPECT_EQ(hal::convertToBgr(V4L2_PIX_FMT_MJPEG, garbage.data(), garbage.size(), kWidth, kHeight, 0, bgr),
              HAL_ECORRUPT);
    EXPECT_EQ(hal::convertToBgr(V4L2_PIX_FMT_MJPEG, bytes.data(), bytes.size(), 2 * kWidth, kHeight, 0, bgr),
              HAL_ECORRUPT);
}

TEST(V4l2Convert, ShortYuyvAndUnknownFormatAreRefused)
{
    const auto bytes = hot_test::encodeYuyv(sent(0, false));
    cv::Mat bgr;
    EXPECT_EQ(hal::convertToBgr(V4L2_PIX_FMT_YUYV, bytes.data(), bytes.size() - 10, kWidth, kHeight, 0, bgr),
              HAL_ECORRUPT);
    EXPECT_EQ(hal::convertToBgr(V4L2_PIX_FMT_H264, bytes.data(), bytes.size(), kWidth, kHeight, 0, bgr),
              HAL_EFORMAT);
}

// --- dual capture ----------------------------------------------------------

TEST(V4l2Dual, PairsTheSentFramesWithMeanTimestamps)
{
    Rig rig;
    script(rig.left(), 20, 5000.0, 4.0, false, yuyv);
    script(rig.right(), 20, 5007.0, 11.0, true, yuyv);
    halOptions options{};
    options.fps = 15.0;
    ASSERT_EQ(rig.openDual(options), HAL_SUCCESS) << rig.backend->message();
    EXPECT_NEAR(rig.left().askedFps.at(0), 15.0, 1e-6);
    ASSERT_EQ(rig.backend->start(), HAL_SUCCESS) << rig.backend->message();
    halPair pair;
    long grabbed = 0;
    int code;
    while ((code = rig.backend->grab(pair)) == HAL_SUCCESS) {
        EXPECT_EQ(pair.index, grabbed);
        // Kernel stamps are whole microseconds, so the mean is exact to 1 us.
        EXPECT_NEAR(pair.tMs, 5003.5 + grabbed * kPeriodMs, 1e-3);
        ASSERT_EQ(pair.left.width, kWidth);
        EXPECT_LT(hot_test::meanAbsDiff(matOf(pair.left), sent(grabbed, false)), 3.0);
        EXPECT_LT(hot_test::meanAbsDiff(matOf(pair.right), sent(grabbed, true)), 3.0);
        ++grabbed;
    }
    // The last pair may stay held (waiting for proof) when the script ends,
    // then the fake's silence is a timeout: never a hang.
    EXPECT_EQ(code, HAL_ETIMEOUT);
    EXPECT_GE(grabbed, 19);
    EXPECT_EQ(rig.backend->droppedFrames(), 0);
    EXPECT_EQ(rig.backend->stop(), HAL_SUCCESS);
}

TEST(V4l2Dual, MjpegCamerasAndADroppedFrameAreCounted)
{
    Rig rig;
    rig.left().formats = rig.right().formats = {V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG};
    auto mjpeg = [](const cv::Mat &image) { return hot_test::encodeMjpeg(image); };
    script(rig.left(), 12, 0.0, 3.0, false, mjpeg);
    script(rig.right(), 12, 2.0, 3.0, true, mjpeg);
    // The right driver lost its frame 6: its sequence jumps, and the left
    // frame 6 has no partner.
    rig.right().frames.erase(rig.right().frames.begin() + 6);
    ASSERT_EQ(rig.openDual(), HAL_SUCCESS) << rig.backend->message();
    ASSERT_EQ(rig.backend->start(), HAL_SUCCESS);
    halPair pair;
    std::vector<long> frames;
    while (rig.backend->grab(pair) == HAL_SUCCESS) {
        long index = std::lround((pair.tMs - 1.0) / kPeriodMs);
        EXPECT_LT(hot_test::meanAbsDiff(matOf(pair.left), sent(index, false)), 3.0);
        frames.push_back(index);
    }
    EXPECT_EQ(std::count(frames.begin(), frames.end(), 6), 0);
    EXPECT_GE(frames.size(), 10u);
    EXPECT_EQ(rig.backend->droppedFrames(), 2); // one unpaired left + one sequence gap right
}

TEST(V4l2Dual, OpenFailuresNameTheDevice)
{
    {
        Rig rig;
        rig.left();
        EXPECT_EQ(rig.openDual(), HAL_ENODEV); // no /dev/videoR in the fake
        EXPECT_EQ(rig.backend->message(), "no such device /dev/videoR");
    }
    {
        Rig rig;
        rig.left().openErrno = EACCES;
        rig.right();
        EXPECT_EQ(rig.openDual(), HAL_EACCES);
        EXPECT_TRUE(contains(rig.backend->message(), "permission denied on /dev/videoL"));
    }
    {
        Rig rig;
        rig.left();
        rig.right().captureNode = false;
        EXPECT_EQ(rig.openDual(), HAL_ENODEV);
        EXPECT_TRUE(contains(rig.backend->message(), "/dev/videoR is not a video capture node"));
    }
    {
        Rig rig;
        rig.left();
        rig.right();
        halOptions options{};
        options.pixelFormat = "MJPG";
        EXPECT_EQ(rig.openDual(options), HAL_EFORMAT);
        EXPECT_EQ(rig.backend->message(), "camera /dev/videoL cannot give MJPG (it offers YUYV)");
    }
    {
        Rig rig;
        rig.left();
        rig.right();
        halOptions options{};
        options.width = 1280;
        options.height = 720;
        EXPECT_EQ(rig.openDual(options), HAL_EFORMAT);
        EXPECT_TRUE(contains(rig.backend->message(), "cannot give 1280x720 in YUYV (nearest it offers: 64x48)"))
            << rig.backend->message();
    }
    {
        Rig rig;
        rig.left();
        rig.right().width = 32;
        EXPECT_EQ(rig.openDual(), HAL_EFORMAT);
        EXPECT_TRUE(contains(rig.backend->message(), "different sizes"));
    }
    {
        Rig rig;
        rig.backend = hal::makeDualV4l2Backend(rig.system);
        EXPECT_EQ(rig.backend->open("/dev/videoL", halOptions{}), HAL_EINVAL);
        EXPECT_TRUE(contains(rig.backend->message(), "sbs"));
    }
}

TEST(V4l2Dual, UnpluggedCameraMidRunIsENODEV)
{
    Rig rig;
    script(rig.left(), 30, 0.0, 2.0, false, yuyv);
    script(rig.right(), 30, 3.0, 2.0, true, yuyv);
    rig.right().frames[8].dequeueErrno = ENODEV;
    ASSERT_EQ(rig.openDual(), HAL_SUCCESS);
    ASSERT_EQ(rig.backend->start(), HAL_SUCCESS);
    halPair pair;
    long grabbed = 0;
    int code;
    while ((code = rig.backend->grab(pair)) == HAL_SUCCESS)
        ++grabbed;
    EXPECT_EQ(code, HAL_ENODEV);
    EXPECT_EQ(grabbed, 8); // every pair before the unplug
    EXPECT_TRUE(contains(rig.backend->message(), "camera /dev/videoR was unplugged"));
    EXPECT_EQ(rig.backend->grab(pair), HAL_ENODEV); // and it stays gone, no hang
}

TEST(V4l2Dual, ACameraThatStopsIsATimeoutNamingIt)
{
    Rig rig;
    script(rig.left(), 60, 0.0, 2.0, false, yuyv); // 4 s of frames
    script(rig.right(), 3, 1.0, 2.0, true, yuyv);  // then silence
    ASSERT_EQ(rig.openDual(), HAL_SUCCESS);
    ASSERT_EQ(rig.backend->start(), HAL_SUCCESS);
    halPair pair;
    int code, grabbed = 0;
    while ((code = rig.backend->grab(pair)) == HAL_SUCCESS)
        ++grabbed;
    EXPECT_EQ(code, HAL_ETIMEOUT);
    EXPECT_LE(grabbed, 3);
    EXPECT_TRUE(contains(rig.backend->message(), "camera /dev/videoR stopped delivering")) << rig.backend->message();
    // Detected 2 s (the stall timeout at 15 fps) after the right camera's
    // last frame, from the left camera's clock: 30 left frames later at most.
    EXPECT_LE(rig.left().next, 3u + 31u);
}

TEST(V4l2Dual, DamagedFrameIsCorruptAndCaptureGoesOn)
{
    Rig rig;
    script(rig.left(), 10, 0.0, 2.0, false, yuyv);
    script(rig.right(), 10, 3.0, 2.0, true, yuyv);
    rig.left().frames[4].damaged = true;
    rig.right().frames[6].bytes.resize(100); // a partial YUYV frame
    ASSERT_EQ(rig.openDual(), HAL_SUCCESS);
    ASSERT_EQ(rig.backend->start(), HAL_SUCCESS);
    halPair pair;
    int corrupt = 0, good = 0, code;
    std::vector<std::string> messages;
    while ((code = rig.backend->grab(pair)) != HAL_ETIMEOUT) {
        if (code == HAL_ECORRUPT) {
            ++corrupt;
            messages.push_back(rig.backend->message());
        } else {
            ASSERT_EQ(code, HAL_SUCCESS) << rig.backend->message();
            ++good;
        }
    }
    EXPECT_EQ(corrupt, 2);
    EXPECT_GE(good, 7); // 10 frames less the 2 whose partner was damaged, less the held last one
    ASSERT_EQ(messages.size(), 2u);
    EXPECT_TRUE(contains(messages[0], "/dev/videoL delivered a damaged frame (sequence 4)")) << messages[0];
    EXPECT_TRUE(contains(messages[1], "/dev/videoR: corrupt YUYV frame (sequence 6)")) << messages[1];
}

// --- side by side ----------------------------------------------------------

TEST(V4l2SideBySide, SplitsTheFrameIntoLeftAndRight)
{
    auto system = std::make_shared<FakeV4l2System>();
    FakeCamera &camera = system->cameras["/dev/video0"];
    camera.width = 2 * kWidth;
    for (int k = 0; k < 5; ++k) {
        cv::Mat whole(kHeight, 2 * kWidth, CV_8UC3);
        sent(k, false).copyTo(whole.colRange(0, kWidth));
        sent(k, true).copyTo(whole.colRange(kWidth, 2 * kWidth));
        FakeFrame frame;
        frame.tMs = 100.0 + k * kPeriodMs;
        frame.sequence = static_cast<uint32_t>(k);
        frame.bytes = hot_test::encodeYuyv(whole);
        camera.frames.push_back(frame);
    }
    auto backend = hal::makeSideBySideBackend(system);
    ASSERT_EQ(backend->open("/dev/video0", halOptions{}), HAL_SUCCESS) << backend->message();
    ASSERT_EQ(backend->start(), HAL_SUCCESS);
    halPair pair;
    for (long k = 0; k < 5; ++k) {
        ASSERT_EQ(backend->grab(pair), HAL_SUCCESS) << backend->message();
        EXPECT_EQ(pair.index, k);
        EXPECT_NEAR(pair.tMs, 100.0 + k * kPeriodMs, 1e-3); // microsecond stamps
        ASSERT_EQ(pair.left.width, kWidth);
        EXPECT_EQ(pair.left.stride, 2 * kWidth * 3); // a view into the whole frame
        EXPECT_LT(hot_test::meanAbsDiff(matOf(pair.left), sent(k, false)), 3.0);
        EXPECT_LT(hot_test::meanAbsDiff(matOf(pair.right), sent(k, true)), 3.0);
    }
    EXPECT_EQ(backend->grab(pair), HAL_ETIMEOUT);
    EXPECT_TRUE(contains(backend->message(), "camera /dev/video0 stopped delivering"));
}

TEST(V4l2SideBySide, RefusesOddWidthAndTwoDevices)
{
    auto system = std::make_shared<FakeV4l2System>();
    system->cameras["/dev/video0"].width = 65;
    auto backend = hal::makeSideBySideBackend(system);
    EXPECT_EQ(backend->open("/dev/video0", halOptions{}), HAL_EFORMAT);
    EXPECT_TRUE(contains(backend->message(), "odd width"));
    backend = hal::makeSideBySideBackend(system);
    EXPECT_EQ(backend->open("/dev/video0,/dev/video1", halOptions{}), HAL_EINVAL);
}

TEST(V4l2, UnstampedDriverFallsBackToTheMonotonicClock)
{
    auto system = std::make_shared<FakeV4l2System>();
    FakeCamera &camera = system->cameras["/dev/video0"];
    camera.width = 2 * kWidth;
    camera.monotonicStamps = false;
    FakeFrame frame;
    frame.tMs = 0.0;            // garbage the driver did not fill
    frame.arrivalMs = 1234.5;   // the fake's clock when select returns
    frame.bytes = hot_test::encodeYuyv(cv::Mat(kHeight, 2 * kWidth, CV_8UC3, cv::Scalar::all(90)));
    camera.frames.push_back(frame);
    auto backend = hal::makeSideBySideBackend(system);
    ASSERT_EQ(backend->open("/dev/video0", halOptions{}), HAL_SUCCESS);
    ASSERT_EQ(backend->start(), HAL_SUCCESS);
    halPair pair;
    ASSERT_EQ(backend->grab(pair), HAL_SUCCESS);
    EXPECT_DOUBLE_EQ(pair.tMs, 1234.5);
}

TEST(V4l2, RealSystemReportsAMissingDevice)
{
    // The one call into the kernel a camera-less machine can make.
    char err[256] = "";
    EXPECT_EQ(halOpen("sbs", "/dev/hot-no-such-video", nullptr, err, sizeof err), nullptr);
    EXPECT_STREQ(err, "no such device /dev/hot-no-such-video");
}
