// test_cli.cpp - hot_demo as a user runs it: exit codes, one-line errors, skipped frames, stats.
#include "command_run.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

using DemoRun = hot::test::CommandRun;

// Runs hot_demo with `args`, capturing stdout and stderr.
DemoRun runDemo(const std::string &args, const fs::path &work) { return hot::test::runCommand(HOT_DEMO_EXE, args, work); }

int lineCount(const std::string &text)
{
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

class DemoCli : public ::testing::Test {
protected:
    void SetUp() override
    {
        work_ = fs::temp_directory_path() /
                ("hot_test_cli_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                 "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(work_);
        fs::create_directories(work_);
        // A 6-frame recording cut from the sample.
        seq_ = work_ / "seq";
        const fs::path sample = fs::path(HOT_DATA_DIR) / "sample";
        fs::create_directories(seq_ / "left");
        fs::create_directories(seq_ / "right");
        fs::copy_file(sample / "calib.yml", seq_ / "calib.yml");
        std::ifstream csv(sample / "frames.csv");
        std::ofstream cut(seq_ / "frames.csv");
        std::string line;
        for (int i = 0; i < 7 && std::getline(csv, line); ++i)
            cut << line << '\n';
        for (int i = 0; i < 6; ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "%06d.jpg", i);
            fs::copy_file(sample / "left" / name, seq_ / "left" / name);
            fs::copy_file(sample / "right" / name, seq_ / "right" / name);
        }
    }
    void TearDown() override { fs::remove_all(work_); }

    fs::path work_, seq_;
};

} // namespace

TEST_F(DemoCli, StreamHasOneLinePerFrameAndStatsLine)
{
    const DemoRun run = runDemo("--input '" + seq_.string() + "' --json - --stats --quiet", work_);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(lineCount(run.out), 6);
    std::istringstream lines(run.out);
    std::string line;
    int frame = 0;
    while (std::getline(lines, line)) {
        const auto j = nlohmann::json::parse(line);
        EXPECT_EQ(j["frame"], frame++);
        EXPECT_TRUE(j.contains("human") && j.contains("activity"));
    }
    // --stats: one JSON line on stderr with the timings.
    const auto stats = nlohmann::json::parse(run.err.substr(run.err.rfind('{')));
    EXPECT_EQ(stats["frames"], 6);
    EXPECT_GT(stats["process_ms_p95"].get<double>(), 0.0);
    EXPECT_TRUE(stats.contains("decode_ms_total"));
}

TEST_F(DemoCli, CorruptFrameIsSkippedAndTheRunGoesOn)
{
    std::ofstream(seq_ / "right" / "000003.jpg", std::ios::trunc) << "not a jpeg";
    const DemoRun run = runDemo("--input '" + seq_.string() + "' --json - --quiet", work_);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(lineCount(run.out), 6);
    std::istringstream lines(run.out);
    std::string line;
    std::vector<nlohmann::json> frames;
    while (std::getline(lines, line))
        frames.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(frames.size(), 6u);
    EXPECT_EQ(frames[3]["frame"], 3);
    EXPECT_EQ(frames[3]["skipped"], "corrupt image right/000003.jpg");
    EXPECT_EQ(frames[3].size(), 3u); // frame, t_ms, skipped: nothing else
    EXPECT_TRUE(frames[4].contains("human"));
    EXPECT_NE(run.err.find("right/000003.jpg"), std::string::npos);
}

TEST_F(DemoCli, BadInputExitsTwoWithOneLine)
{
    struct Case {
        std::string args, mustSay;
    };
    // A calibration for another image size.
    {
        std::ifstream in(seq_ / "calib.yml");
        std::stringstream s;
        s << in.rdbuf();
        std::string text = s.str();
        const auto at = text.find("image_width");
        ASSERT_NE(at, std::string::npos);
        const auto end = text.find('\n', at);
        text.replace(at, end - at, "image_width: 640");
        std::ofstream(work_ / "calib640.yml") << text;
    }
    std::ofstream(work_ / "typo.yml") << "locate:\n  widht_cm: 3\n";
    std::ofstream(work_ / "badboard.yml") << "board:\n  width_cm: -4\n";
    std::ofstream(work_ / "badsection.yml") << "bord:\n  width_cm: 300\n";
    std::ofstream(work_ / "badmotion.yml") << "motion:\n  startSpeed: 3\n";
    fs::create_directories(work_ / "empty");
    std::ofstream(work_ / "empty" / "calib.yml") << "%YAML:1.0\n";
    const std::vector<Case> cases = {
        {"--input '" + (work_ / "missing").string() + "'", "no such directory"},
        {"", "--input"},
        {"--input '" + seq_.string() + "' --calib '" + (work_ / "calib640.yml").string() + "'",
         "640"},
        {"--input '" + seq_.string() + "' --calib '" + (work_ / "nope.yml").string() + "'",
         "nope.yml"},
        {"--input '" + (work_ / "empty").string() + "'", "empty"},
        {"--input '" + seq_.string() + "' --no-such-flag", "no-such-flag"},
        {"--input '" + seq_.string() + "' --config '" + (work_ / "typo.yml").string() + "'",
         "widht_cm"},
        {"--input '" + seq_.string() + "' --config '" + (work_ / "badboard.yml").string() + "'",
         "board.width_cm"},
        {"--input '" + seq_.string() + "' --config '" + (work_ / "badsection.yml").string() + "'",
         "bord"},
        {"--input '" + seq_.string() + "' --config '" + (work_ / "badmotion.yml").string() + "'",
         "motion.startSpeed"},
    };
    for (const Case &c : cases) {
        const DemoRun run = runDemo(c.args + " --quiet", work_);
        EXPECT_EQ(run.status, 2) << c.args << "\n" << run.err;
        EXPECT_EQ(lineCount(run.err), 1) << c.args << "\n" << run.err;
        EXPECT_NE(run.err.find(c.mustSay), std::string::npos) << c.args << "\n" << run.err;
        EXPECT_TRUE(run.out.empty()) << c.args;
    }
}

TEST_F(DemoCli, OneConfigFileSetsEveryLayer)
{
    std::ofstream(work_ / "all.yml") << "stereo:\n  block_size: 11\nmotion:\n  minPauseMs: 300\n"
                                        "module:\n  armLengthCm: 85\nboard:\n  width_cm: 300\n";
    const DemoRun run = runDemo("--input '" + seq_.string() + "' --config '" +
                                    (work_ / "all.yml").string() + "' --json - --quiet",
                                work_);
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(lineCount(run.out), 6);
}

TEST_F(DemoCli, WritesOverlayAndActivityPlot)
{
    const fs::path overlay = work_ / "overlay", plot = work_ / "activity.png";
    const DemoRun run = runDemo("--input '" + seq_.string() + "' --overlay '" + overlay.string() +
                                "' --activity-plot '" + plot.string() + "' --quiet",
                            work_);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_TRUE(fs::exists(overlay / "000005.png"));
    EXPECT_GT(fs::file_size(plot), 1000u);
    const fs::path video = work_ / "overlay.avi";
    const DemoRun runVideo = runDemo("--input '" + seq_.string() + "' --overlay '" + video.string() + "' --quiet", work_);
    ASSERT_EQ(runVideo.status, 0) << runVideo.err;
    EXPECT_GT(fs::file_size(video), 10000u);
}
