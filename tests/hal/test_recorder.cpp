// test_recorder.cpp - hot_record's writer and loop: a recording replays with the same frames and timestamps, and a failing or stopped source leaves it intact.
#include "fake_v4l2.h"
#include "sequence_fixture.h"

#include "recorder.h"
#include "v4l2/v4l2_backends.h"

#include <hal/hal.h>

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

struct Frame {
    double tMs;
    cv::Mat left, right;
};

cv::Mat matOf(const halImage &image)
{
    return cv::Mat(image.height, image.width, CV_8UC3, image.data, static_cast<size_t>(image.stride));
}

std::vector<Frame> replayAll(const std::string &dir)
{
    std::vector<Frame> frames;
    char err[512] = "";
    halGrabber *grabber = halOpen("replay", dir.c_str(), nullptr, err, sizeof err);
    EXPECT_NE(grabber, nullptr) << err;
    if (!grabber)
        return frames;
    halStart(grabber);
    halPair pair;
    int code;
    while ((code = halGrab(grabber, &pair)) == HAL_SUCCESS)
        frames.push_back(Frame{pair.tMs, matOf(pair.left).clone(), matOf(pair.right).clone()});
    EXPECT_EQ(code, HAL_EOF) << halError(grabber);
    halClose(grabber);
    return frames;
}

/* Grabs through the C API, keeping a copy of every pair it hands out. */
struct CopyingGrab {
    halGrabber *grabber;
    std::vector<Frame> *seen;
    int operator()(halPair &pair, std::string &message) const
    {
        int code = halGrab(grabber, &pair);
        if (code == HAL_SUCCESS)
            seen->push_back(Frame{pair.tMs, matOf(pair.left).clone(), matOf(pair.right).clone()});
        else if (code < 0)
            message = halError(grabber);
        return code;
    }
};

void expectSameFrames(const std::vector<Frame> &recorded, const std::vector<Frame> &replayed)
{
    ASSERT_EQ(replayed.size(), recorded.size());
    for (size_t i = 0; i < recorded.size(); ++i) {
        EXPECT_EQ(replayed[i].tMs, recorded[i].tMs); // frames.csv keeps the shortest exact text
        EXPECT_EQ(cv::norm(replayed[i].left, recorded[i].left, cv::NORM_INF), 0.0);  // PNG: lossless
        EXPECT_EQ(cv::norm(replayed[i].right, recorded[i].right, cv::NORM_INF), 0.0);
    }
}

} // namespace

TEST(Recorder, TemplateSourceReplaysIdentically)
{
    hot_test::TempDir dir;
    const std::string out = (dir.path() / "rec").string();
    const std::string calib = (dir.path() / "calib_in.yml").string();
    hot_test::writeText(calib, "%YAML:1.0\n---\nimage_width: 160\n");
    halOptions options{};
    options.width = 160;
    options.height = 120;
    options.fps = 15.0;
    char err[256] = "";
    halGrabber *grabber = halOpen("template", "", &options, err, sizeof err);
    ASSERT_NE(grabber, nullptr) << err;
    ASSERT_EQ(halStart(grabber), HAL_SUCCESS);
    hot::SequenceWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(out, calib, error)) << error;
    std::vector<Frame> seen;
    hot::RecordResult result = hot::record(CopyingGrab{grabber, &seen}, writer, nullptr, 1.0);
    halClose(grabber);
    EXPECT_EQ(result.code, HAL_SUCCESS) << result.message;
    // 1 s at 15 fps: frames at 0, 66.7, ..., 933.3 ms; the 16th (1000 ms) ends it.
    EXPECT_EQ(result.written, 15);
    seen.resize(static_cast<size_t>(result.written)); // the stopping frame is not written
    expectSameFrames(seen, replayAll(out));
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / "calib.yml"));
    // A second recording into the same place is refused, not mixed in.
    hot::SequenceWriter again;
    EXPECT_FALSE(again.open(out, "", error));
    EXPECT_NE(error.find("already holds a recording"), std::string::npos) << error;
}

TEST(Recorder, UnpluggedCameraKeepsEveryFrameSoFarPlayable)
{
    auto system = std::make_shared<hot_test::FakeV4l2System>();
    auto &left = system->cameras["/dev/videoL"];
    auto &right = system->cameras["/dev/videoR"];
    for (int k = 0; k < 20; ++k) {
        for (int side = 0; side < 2; ++side) {
            hot_test::FakeFrame frame;
            frame.tMs = 700000.0 + k * 66.667 + side * 4.0; // real monotonic stamps are large
            frame.arrivalMs = frame.tMs + 3.0;
            frame.sequence = static_cast<uint32_t>(k);
            frame.bytes = hot_test::encodeYuyv(hot_test::frameImage(k, side == 1));
            (side ? right : left).frames.push_back(frame);
        }
    }
    right.frames[12].dequeueErrno = ENODEV;
    right.frames[3].damaged = true;
    auto backend = hal::makeDualV4l2Backend(system);
    ASSERT_EQ(backend->open("/dev/videoL,/dev/videoR", halOptions{}), HAL_SUCCESS) << backend->message();
    ASSERT_EQ(backend->start(), HAL_SUCCESS);

    hot_test::TempDir dir;
    const std::string out = (dir.path() / "rec").string();
    hot::SequenceWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(out, "", error)) << error;
    std::vector<Frame> seen;
    auto grab = [&](halPair &pair, std::string &message) {
        int code = backend->grab(pair);
        if (code == HAL_SUCCESS)
            seen.push_back(Frame{pair.tMs, matOf(pair.left).clone(), matOf(pair.right).clone()});
        else
            message = backend->message();
        return code;
    };
    hot::RecordResult result = hot::record(grab, writer, nullptr, 0.0);
    EXPECT_EQ(result.code, HAL_ENODEV);
    EXPECT_NE(result.message.find("/dev/videoR was unplugged"), std::string::npos) << result.message;
    EXPECT_EQ(result.corrupt, 1);
    EXPECT_EQ(result.written, 11); // frames 0..11 less the damaged 3
    expectSameFrames(seen, replayAll(out));
}

TEST(Recorder, StopRequestEndsCleanly)
{
    halGrabber *grabber = halOpen("template", "", nullptr, nullptr, 0);
    ASSERT_NE(grabber, nullptr);
    ASSERT_EQ(halStart(grabber), HAL_SUCCESS);
    hot_test::TempDir dir;
    hot::SequenceWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(dir.str(), "", error)) << error;
    volatile std::sig_atomic_t stop = 0;
    long grabs = 0;
    auto grab = [&](halPair &pair, std::string &) {
        if (++grabs == 7)
            stop = 1; // what the SIGINT handler does, mid-run
        return halGrab(grabber, &pair);
    };
    hot::RecordResult result = hot::record(grab, writer, &stop, 0.0);
    halClose(grabber);
    EXPECT_EQ(result.code, HAL_SUCCESS);
    EXPECT_EQ(result.written, 7);
    EXPECT_EQ(replayAll(dir.str()).size(), 7u);
}

TEST(Recorder, CommandLineExitCodes)
{
    hot_test::TempDir dir;
    const std::string out = (dir.path() / "rec").string();
    const std::string exe = HOT_RECORD_EXE;
    const std::string log = (dir.path() / "log.txt").string();
    auto run = [&](const std::string &arguments) {
        int status = std::system((exe + " " + arguments + " 2>" + log).c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    };
    auto logText = [&]() {
        std::ifstream in(log);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(run("--device /dev/hot-missing-L,/dev/hot-missing-R --output " + out), 2);
    EXPECT_EQ(logText(), "hot_record: no such device /dev/hot-missing-L\n");
    EXPECT_EQ(run("--output " + out), 2); // --device is required
    EXPECT_EQ(run("--backend template --device 100 --width 96 --height 72 --seconds 2 --output " + out), 0)
        << logText();
    // 2 s at the default 15 fps: 30 frames.
    EXPECT_EQ(replayAll(out).size(), 30u) << logText();
}
