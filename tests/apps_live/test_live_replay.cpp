// test_live_replay.cpp - hot_demo on a live source, hot_record of the same source, and hot_demo's replay of that recording give the same model stream.
//
// The programs run from their build paths (HOT_DEMO_EXE, HOT_RECORD_EXE).
// Two deterministic live sources:
//   - the "template" backend: a synthetic camera generating each frame in
//     halGrab, timestamps from its frame period (no disk in between);
//   - a rendered scene (a person waving, with sensor noise)
//     served through the live path with --backend replay, so the tracker
//     has a head and hands to report.
// The stream of the live run and of the replay must be equal byte for byte,
// line by line: recording is lossless (PNG, times written exactly), so no
// field has a reason to differ.
#include "hal/sequence_fixture.h"

#include <scene/scene.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

struct ProgramRun {
    int exitCode = -1;
    std::string stderrText;
};

ProgramRun run(const std::string &exe, const std::string &arguments, const std::string &logPath)
{
    const int status = std::system((exe + " " + arguments + " 2>" + logPath).c_str());
    ProgramRun result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(logPath);
    result.stderrText.assign(std::istreambuf_iterator<char>(in), {});
    return result;
}

std::vector<std::string> readLines(const std::string &path)
{
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

// Frames in which `object` is located (status ok or occluded, so it has
// coordinates): the comparison is only worth something if the stream
// carries measurements.
int framesWith(const std::vector<std::string> &lines, const std::string &object)
{
    int count = 0;
    for (const std::string &line : lines) {
        const nlohmann::json frame = nlohmann::json::parse(line);
        if (frame.contains(object) && frame[object].contains("x"))
            ++count;
    }
    return count;
}

void expectSameStream(const std::vector<std::string> &live, const std::vector<std::string> &replayed)
{
    ASSERT_EQ(replayed.size(), live.size());
    for (size_t i = 0; i < live.size(); ++i)
        ASSERT_EQ(replayed[i], live[i]) << "first difference at line " << i;
}

class LiveReplay : public ::testing::Test {
protected:
    std::string path(const std::string &name) const { return (dir_.path() / name).string(); }
    ProgramRun demo(const std::string &arguments) { return run(HOT_DEMO_EXE, arguments, path("demo.log")); }
    ProgramRun record(const std::string &arguments) { return run(HOT_RECORD_EXE, arguments, path("record.log")); }

    hot_test::TempDir dir_;
};

TEST_F(LiveReplay, TemplateCameraLiveEqualsItsRecording)
{
    // The scene library's ideal 320x240 rig serves as the template's calibration.
    hot::scene::SceneOptions options;
    hot::scene::SceneRenderer renderer(options);
    const std::string calib = path("calib.yml");
    ASSERT_TRUE(renderer.calibration().save(calib));
    const int frames = 40;

    const ProgramRun live = demo("--backend template --device " + std::to_string(frames) + " --calib " + calib +
                          " --json " + path("live.jsonl") + " --quiet");
    ASSERT_EQ(live.exitCode, 0) << live.stderrText;
    const ProgramRun recorded = record("--backend template --device " + std::to_string(frames) + " --width 320 --height 240" +
                                " --calib " + calib + " --output " + path("rec"));
    ASSERT_EQ(recorded.exitCode, 0) << recorded.stderrText;
    const ProgramRun replayed = demo("--input " + path("rec") + " --json " + path("replay.jsonl") + " --quiet");
    ASSERT_EQ(replayed.exitCode, 0) << replayed.stderrText;

    const std::vector<std::string> liveLines = readLines(path("live.jsonl"));
    EXPECT_EQ(liveLines.size(), static_cast<size_t>(frames));
    expectSameStream(liveLines, readLines(path("replay.jsonl")));
}

TEST_F(LiveReplay, RenderedPersonLiveEqualsItsRecording)
{
    hot::scene::SceneOptions options; // 320x240, 15 fps
    options.scenario = "waving";
    options.seconds = 3.0;
    // The hard case that matters here is the one a recording must carry bit
    // for bit: sensor noise in every pixel. (JPEG 85 or skin-coloured
    // furniture at 320x240 currently cost the tracker the hands or the head,
    // which would leave nothing to compare; the tracking tests own those.)
    options.noiseSigma = 2.0; // grey levels, frozen by the seed
    const std::string source = path("scene");
    std::string error;
    ASSERT_EQ(hot::scene::writeSequence(options, source, {}, &error), 0) << error;
    const std::string calib = source + "/calib.yml";
    const int frames = hot::scene::SceneRenderer(options).frameCount();

    const ProgramRun live = demo("--backend replay --device " + source + " --calib " + calib + " --json " +
                          path("live.jsonl") + " --quiet");
    ASSERT_EQ(live.exitCode, 0) << live.stderrText;
    const ProgramRun recorded = record("--backend replay --device " + source + " --calib " + calib + " --output " +
                                path("rec"));
    ASSERT_EQ(recorded.exitCode, 0) << recorded.stderrText;
    const ProgramRun replayed = demo("--input " + path("rec") + " --json " + path("replay.jsonl") + " --quiet");
    ASSERT_EQ(replayed.exitCode, 0) << replayed.stderrText;

    const std::vector<std::string> liveLines = readLines(path("live.jsonl"));
    ASSERT_EQ(liveLines.size(), static_cast<size_t>(frames));
    // The person faces the camera for the whole scene with both hands in
    // view: head and hands must be located in at least half the frames
    // (margin for the first frames and a lost hand), or equal streams would
    // prove nothing.
    for (const char *object : {"head", "right_hand", "left_hand"})
        EXPECT_GE(framesWith(liveLines, object), frames / 2) << object;
    expectSameStream(liveLines, readLines(path("replay.jsonl")));
}

TEST_F(LiveReplay, AMissingCameraIsOneLineAndExitTwo)
{
    hot::scene::SceneRenderer renderer{hot::scene::SceneOptions{}};
    const std::string calib = path("calib.yml");
    ASSERT_TRUE(renderer.calibration().save(calib));
    const std::string json = path("none.jsonl");

    ProgramRun missing = demo("--device /dev/hot-missing-L,/dev/hot-missing-R --calib " + calib + " --json " + json);
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_EQ(missing.stderrText, "hot_demo: no such device /dev/hot-missing-L\n");
    missing = demo("--device /dev/hot-missing --calib " + calib);
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_EQ(missing.stderrText, "hot_demo: no such device /dev/hot-missing\n");
    const ProgramRun unknown = demo("--backend nosuch --device 10 --calib " + calib);
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.stderrText.find("no grabber backend 'nosuch'"), std::string::npos) << unknown.stderrText;
}

} // namespace
