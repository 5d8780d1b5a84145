// test_replay.cpp - the file-replay backend: timestamps, fps fallback, every error case, corrupt frames, PNG/JPEG, determinism.
#include "sequence_fixture.h"

#include "backend.h"
#include <hal/hal.h>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using hot_test::TempDir;
using hot_test::writeFrame;
using hot_test::writeText;

namespace {

cv::Mat matOf(const halImage &image)
{
    return cv::Mat(image.height, image.width, CV_8UC3, image.data, static_cast<size_t>(image.stride));
}

struct Opened {
    int code;
    std::string message;
};

/* Opens through the backend itself, to see the halCode that halOpen folds
 * into NULL. */
Opened openBackend(const std::string &dir, double fps = 0.0)
{
    auto backend = hal::makeReplayBackend();
    halOptions options{};
    options.fps = fps;
    int code = backend->open(dir, options);
    return Opened{code, backend->message()};
}

halGrabber *openReplay(const std::string &dir, double fps = 0.0)
{
    halOptions options{};
    options.fps = fps;
    char err[512] = "";
    halGrabber *grabber = halOpen("replay", dir.c_str(), &options, err, sizeof err);
    EXPECT_NE(grabber, nullptr) << err;
    if (grabber) {
        EXPECT_EQ(halStart(grabber), HAL_SUCCESS);
    }
    return grabber;
}

bool contains(const std::string &text, const std::string &part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

TEST(Replay, UsesRecordedTimestampsInOrder)
{
    TempDir dir;
    // Indexes skip 3 (a recorder dropped it) and two frames share a time:
    // both are legal, and replay must keep the file index and the time.
    const std::vector<long> indexes = {0, 1, 2, 4, 5};
    const std::vector<double> times = {1000.0, 1033.25, 1066.5, 1066.5, 1200.125};
    std::string csv = "index,t_ms\n";
    for (size_t i = 0; i < indexes.size(); ++i) {
        writeFrame(dir.path(), indexes[i]);
        csv += std::to_string(indexes[i]) + "," + std::to_string(times[i]) + "\n";
    }
    writeText(dir.path() / "frames.csv", csv);

    halGrabber *grabber = openReplay(dir.str());
    ASSERT_NE(grabber, nullptr);
    EXPECT_EQ(halFrameCount(grabber), 5);
    halPair pair;
    for (size_t i = 0; i < indexes.size(); ++i) {
        ASSERT_EQ(halGrab(grabber, &pair), HAL_SUCCESS) << halError(grabber);
        EXPECT_EQ(pair.index, indexes[i]);
        EXPECT_DOUBLE_EQ(pair.tMs, times[i]); // parsed from text exactly representable
        ASSERT_EQ(pair.left.channels, 3);
        ASSERT_GE(pair.left.stride, pair.left.width * 3);
        // PNG is lossless: the pixels are the written ones, exactly.
        EXPECT_EQ(hot_test::meanAbsDiff(matOf(pair.left), hot_test::frameImage(indexes[i], false)), 0.0);
        EXPECT_EQ(hot_test::meanAbsDiff(matOf(pair.right), hot_test::frameImage(indexes[i], true)), 0.0);
    }
    EXPECT_EQ(halGrab(grabber, &pair), HAL_EOF);
    EXPECT_EQ(halGrab(grabber, &pair), HAL_EOF);
    halClose(grabber);
}

TEST(Replay, WithoutFramesCsvSpacesFramesByFps)
{
    TempDir dir;
    for (long index : {0L, 1L, 2L, 6L})
        writeFrame(dir.path(), index);
    writeText(dir.path() / "left" / "notes.txt", "not a frame"); // ignored: not NNNNNN.png

    for (double fps : {0.0, 10.0}) {
        const double spacingMs = fps > 0.0 ? 1000.0 / fps : 1000.0 / 15.0; // default 15 fps
        halGrabber *grabber = openReplay(dir.str(), fps);
        ASSERT_NE(grabber, nullptr);
        EXPECT_EQ(halFrameCount(grabber), 4);
        halPair pair;
        for (long index : {0L, 1L, 2L, 6L}) {
            ASSERT_EQ(halGrab(grabber, &pair), HAL_SUCCESS) << halError(grabber);
            EXPECT_EQ(pair.index, index);
            EXPECT_NEAR(pair.tMs, index * spacingMs, 1e-9); // same formula, rounding only
        }
        EXPECT_EQ(halGrab(grabber, &pair), HAL_EOF);
        halClose(grabber);
    }
}

TEST(Replay, MissingDirectoryNamesIt)
{
    TempDir dir;
    const std::string missing = (dir.path() / "nowhere").string();
    char err[512] = "";
    EXPECT_EQ(halOpen("replay", missing.c_str(), nullptr, err, sizeof err), nullptr);
    EXPECT_TRUE(contains(err, missing)) << err;
    EXPECT_EQ(openBackend(missing).code, HAL_ENODEV);

    writeFrame(dir.path(), 0);
    std::filesystem::remove_all(dir.path() / "right");
    Opened opened = openBackend(dir.str());
    EXPECT_EQ(opened.code, HAL_ENODEV);
    EXPECT_TRUE(contains(opened.message, "right")) << opened.message;
}

TEST(Replay, NoFramesIsAnError)
{
    TempDir dir;
    std::filesystem::create_directories(dir.path() / "left");
    std::filesystem::create_directories(dir.path() / "right");
    Opened opened = openBackend(dir.str());
    EXPECT_EQ(opened.code, HAL_EFORMAT);
    EXPECT_TRUE(contains(opened.message, "no frames")) << opened.message;

    writeText(dir.path() / "frames.csv", "index,t_ms\n");
    opened = openBackend(dir.str());
    EXPECT_EQ(opened.code, HAL_EFORMAT);
    EXPECT_TRUE(contains(opened.message, "no frames")) << opened.message;
}

TEST(Replay, MalformedFramesCsvNamesTheLine)
{
    TempDir dir;
    for (long index = 0; index < 3; ++index)
        writeFrame(dir.path(), index);
    struct Case {
        const char *csv;
        const char *where;
    };
    const Case cases[] = {
        {"frame,time\n0,0\n", "line 1"},             // wrong header
        {"index,t_ms\n0,0\n1,33.x\n", "line 3"},     // trailing junk in a number
        {"index,t_ms\n0,0\n1\n", "line 3"},          // missing field
        {"index,t_ms\n0,0\n-1,5\n", "line 3"},       // negative index
        {"index,t_ms\n0,0\n0,5\n", "line 3"},        // index does not increase
        {"", "empty"},                               // no header at all
    };
    for (const Case &c : cases) {
        writeText(dir.path() / "frames.csv", c.csv);
        Opened opened = openBackend(dir.str());
        EXPECT_EQ(opened.code, HAL_EFORMAT) << c.csv;
        EXPECT_TRUE(contains(opened.message, "frames.csv")) << opened.message;
        EXPECT_TRUE(contains(opened.message, c.where)) << opened.message;
    }
}

TEST(Replay, DecreasingTimeIsAnError)
{
    TempDir dir;
    for (long index = 0; index < 3; ++index)
        writeFrame(dir.path(), index);
    writeText(dir.path() / "frames.csv", "index,t_ms\n0,0\n1,66.6\n2,33.3\n");
    Opened opened = openBackend(dir.str());
    EXPECT_EQ(opened.code, HAL_EFORMAT);
    EXPECT_TRUE(contains(opened.message, "frames.csv line 4")) << opened.message;
    EXPECT_TRUE(contains(opened.message, "decreasing")) << opened.message;
}

TEST(Replay, MissingImageNamesFrameAndSide)
{
    TempDir dir;
    for (long index = 0; index < 4; ++index)
        writeFrame(dir.path(), index);
    std::filesystem::remove(dir.path() / "right" / "000002.png");
    writeText(dir.path() / "frames.csv", "index,t_ms\n0,0\n1,10\n2,20\n3,30\n");
    Opened opened = openBackend(dir.str());
    EXPECT_EQ(opened.code, HAL_ENODEV);
    EXPECT_TRUE(contains(opened.message, "right/000002")) << opened.message;
    EXPECT_TRUE(contains(opened.message, "frame 2")) << opened.message;

    // Without frames.csv the listing comes from left/, so a left image
    // without its right partner is reported the same way.
    std::filesystem::remove(dir.path() / "frames.csv");
    opened = openBackend(dir.str());
    EXPECT_EQ(opened.code, HAL_ENODEV);
    EXPECT_TRUE(contains(opened.message, "right/000002")) << opened.message;
}

TEST(Replay, CorruptFrameIsReportedAndSkipped)
{
    TempDir dir;
    for (long index = 0; index < 6; ++index)
        writeFrame(dir.path(), index);
    // Frame 2: garbage bytes in a .png. Frame 4: a real PNG cut in half
    // (what a full disk or a killed recorder leaves behind).
    writeText(dir.path() / "right" / "000002.png", "this is not a PNG file");
    const auto truncated = dir.path() / "left" / "000004.png";
    std::filesystem::resize_file(truncated, std::filesystem::file_size(truncated) / 2);
    writeText(dir.path() / "frames.csv", "index,t_ms\n0,0\n1,10\n2,20\n3,30\n4,40\n5,50\n");

    halGrabber *grabber = openReplay(dir.str());
    ASSERT_NE(grabber, nullptr);
    halPair pair;
    std::vector<long> delivered;
    for (long index = 0; index < 6; ++index) {
        int code = halGrab(grabber, &pair);
        EXPECT_EQ(pair.index, index);
        EXPECT_DOUBLE_EQ(pair.tMs, index * 10.0);
        if (index == 2) {
            EXPECT_EQ(code, HAL_ECORRUPT);
            EXPECT_STREQ(halError(grabber), "corrupt image right/000002.png");
            EXPECT_EQ(pair.left.data, nullptr);
        } else if (index == 4) {
            EXPECT_EQ(code, HAL_ECORRUPT);
            EXPECT_STREQ(halError(grabber), "corrupt image left/000004.png");
        } else {
            ASSERT_EQ(code, HAL_SUCCESS) << halError(grabber);
            EXPECT_EQ(hot_test::meanAbsDiff(matOf(pair.right), hot_test::frameImage(index, true)), 0.0);
            delivered.push_back(index);
        }
    }
    EXPECT_EQ(delivered, (std::vector<long>{0, 1, 3, 5}));
    EXPECT_EQ(halGrab(grabber, &pair), HAL_EOF);
    halClose(grabber);
}

TEST(Replay, SizeMismatchIsAFormatErrorForThatFrame)
{
    TempDir dir;
    for (long index = 0; index < 3; ++index)
        writeFrame(dir.path(), index);
    cv::imwrite((dir.path() / "right" / "000001.png").string(), hot_test::frameImage(1, true, 32, 48));
    halGrabber *grabber = openReplay(dir.str());
    ASSERT_NE(grabber, nullptr);
    halPair pair;
    EXPECT_EQ(halGrab(grabber, &pair), HAL_SUCCESS);
    EXPECT_EQ(halGrab(grabber, &pair), HAL_EFORMAT);
    EXPECT_EQ(pair.index, 1);
    const std::string message = halError(grabber);
    EXPECT_TRUE(contains(message, "left/000001.png is 64x48")) << message;
    EXPECT_TRUE(contains(message, "right/000001.png is 32x48")) << message;
    EXPECT_EQ(halGrab(grabber, &pair), HAL_SUCCESS);
    EXPECT_EQ(pair.index, 2);
    halClose(grabber);
}

TEST(Replay, ReadsJpegAndGreyPng)
{
    TempDir dir;
    writeFrame(dir.path(), 0, ".jpg");
    writeFrame(dir.path(), 1, ".jpeg");
    // Frame 2: grey PNGs, which must come out as 3-channel BGR.
    cv::Mat grey(48, 64, CV_8UC1);
    for (int v = 0; v < grey.rows; ++v)
        for (int u = 0; u < grey.cols; ++u)
            grey.at<uchar>(v, u) = static_cast<uchar>(2 * u + v);
    cv::imwrite((dir.path() / "left" / "000002.png").string(), grey);
    cv::imwrite((dir.path() / "right" / "000002.png").string(), grey);

    halGrabber *grabber = openReplay(dir.str());
    ASSERT_NE(grabber, nullptr);
    halPair pair;
    for (long index = 0; index < 2; ++index) {
        ASSERT_EQ(halGrab(grabber, &pair), HAL_SUCCESS) << halError(grabber);
        // JPEG is lossy; OpenCV's default quality 95 on smooth ramps keeps
        // the mean error near 1 grey level, so 3 catches a wrong file (the
        // frames differ by 7 levels) without failing on codec rounding.
        EXPECT_LT(hot_test::meanAbsDiff(matOf(pair.left), hot_test::frameImage(index, false)), 3.0);
        EXPECT_LT(hot_test::meanAbsDiff(matOf(pair.right), hot_test::frameImage(index, true)), 3.0);
    }
    ASSERT_EQ(halGrab(grabber, &pair), HAL_SUCCESS) << halError(grabber);
    ASSERT_EQ(pair.left.channels, 3);
    cv::Mat expected;
    cv::cvtColor(grey, expected, cv::COLOR_GRAY2BGR);
    EXPECT_EQ(hot_test::meanAbsDiff(matOf(pair.left), expected), 0.0);
    halClose(grabber);
}

TEST(Replay, TwoReplaysAreIdentical)
{
    TempDir dir;
    for (long index = 0; index < 4; ++index)
        writeFrame(dir.path(), index, index % 2 ? ".jpg" : ".png");
    writeText(dir.path() / "frames.csv", "index,t_ms\n0,0.5\n1,40.25\n2,80\n3,120.75\n");

    struct Frame {
        double tMs;
        cv::Mat left, right;
    };
    auto play = [&]() {
        std::vector<Frame> frames;
        halGrabber *grabber = openReplay(dir.str());
        halPair pair;
        while (grabber && halGrab(grabber, &pair) == HAL_SUCCESS)
            frames.push_back(Frame{pair.tMs, matOf(pair.left).clone(), matOf(pair.right).clone()});
        halClose(grabber);
        return frames;
    };
    std::vector<Frame> first = play(), second = play();
    ASSERT_EQ(first.size(), 4u);
    ASSERT_EQ(second.size(), first.size());
    for (size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].tMs, second[i].tMs);
        EXPECT_EQ(cv::norm(first[i].left, second[i].left, cv::NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(first[i].right, second[i].right, cv::NORM_INF), 0.0);
    }
}

TEST(Replay, GrabBeforeStartAndUnknownBackendAreRefused)
{
    TempDir dir;
    writeFrame(dir.path(), 0);
    char err[512] = "";
    halGrabber *grabber = halOpen("replay", dir.str().c_str(), nullptr, err, sizeof err);
    ASSERT_NE(grabber, nullptr) << err;
    halPair pair;
    EXPECT_EQ(halGrab(grabber, &pair), HAL_EINVAL);
    halClose(grabber);
    EXPECT_EQ(halOpen("no-such-backend", dir.str().c_str(), nullptr, err, sizeof err), nullptr);
    EXPECT_TRUE(contains(err, "replay")) << err; // the message lists what exists
}
