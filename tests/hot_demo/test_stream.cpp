// test_stream.cpp - the model stream follows CONTRACTS.md section 5 key for key.
#include "stream.h"

#include <gtest/gtest.h>

#include <sstream>

using hot::demo::FrameReport;
using hot::demo::MotionReport;

namespace {

FrameReport trackedFrame()
{
    FrameReport r;
    r.frame = 12;
    r.tMs = 800.0;
    r.human = "ok";
    r.head.status = "ok";
    r.head.world = {3.1, 118.9, 101.2};
    r.head.image = {310.2, 221.0, 36.3};
    r.rightHand.status = "occluded";
    r.rightHand.world = {-20.0, 90.0, 95.0};
    r.leftHand.status = "lost";
    r.pose.valid = true;
    r.pose.head = r.head.world;
    r.pose.right = hot::demo::ArmReport{39.0, -62.0, 12.0};
    MotionReport m;
    m.object = "right_hand";
    m.startMs = 600.0;
    m.endMs = 1400.0;
    m.start = {1, 2, 3};
    m.end = {4, 5, 6};
    m.axy = 10.0;
    r.motions.push_back(m);
    r.events.push_back(m);
    r.activity.handAgitation = 12.04;
    r.activity.priorityThreshold = "medium";
    return r;
}

} // namespace

TEST(Stream, TrackedFrameHasTheContractKeys)
{
    const nlohmann::ordered_json j = hot::demo::toJson(trackedFrame());
    EXPECT_EQ(j["frame"], 12);
    EXPECT_DOUBLE_EQ(j["t_ms"].get<double>(), 800.0);
    EXPECT_EQ(j["human"], "ok");
    for (const char *key : {"x", "y", "z", "u", "v", "d"})
        EXPECT_TRUE(j["head"].contains(key)) << key;
    EXPECT_DOUBLE_EQ(j["head"]["d"].get<double>(), 36.3);
    EXPECT_EQ(j["right_hand"]["status"], "occluded");
    EXPECT_TRUE(j["right_hand"].contains("x")); // occluded still carries coordinates
    // A lost object carries its status and nothing else.
    EXPECT_EQ(j["left_hand"].size(), 1u);
    EXPECT_EQ(j["left_hand"]["status"], "lost");
    EXPECT_DOUBLE_EQ(j["pose"]["right"]["vert_angle"].get<double>(), -62.0);
    EXPECT_FALSE(j["pose"].contains("left"));
    ASSERT_EQ(j["motions"].size(), 1u);
    EXPECT_EQ(j["motions"][0]["state"], "in_progress");
    EXPECT_FALSE(j["motions"][0].contains("end_ms"));
    ASSERT_EQ(j["events"].size(), 1u);
    EXPECT_EQ(j["events"][0]["type"], "motion_end");
    EXPECT_DOUBLE_EQ(j["events"][0]["end_ms"].get<double>(), 1400.0);
    EXPECT_EQ(j["events"][0]["end"].size(), 3u);
    for (const char *key : {"hand_agitation", "hand_motion", "body_motion", "activity",
                            "concentration", "physical", "priority_threshold"})
        EXPECT_TRUE(j["activity"].contains(key)) << key;
    EXPECT_DOUBLE_EQ(j["activity"]["hand_agitation"].get<double>(), 12.0); // rounded to 0.1
    EXPECT_FALSE(j.contains("pointing"));
}

TEST(Stream, SkippedFrameHasOnlyFrameTimeAndReason)
{
    FrameReport r;
    r.frame = 17;
    r.tMs = 1133.33;
    r.skipped = "corrupt image right/000017.png";
    const nlohmann::ordered_json j = hot::demo::toJson(r);
    EXPECT_EQ(j.size(), 3u);
    EXPECT_EQ(j["skipped"], "corrupt image right/000017.png");
    EXPECT_DOUBLE_EQ(j["t_ms"].get<double>(), 1133.3);
}

TEST(Stream, OneFlushedLinePerFrame)
{
    std::ostringstream out;
    hot::demo::writeJsonLine(out, trackedFrame());
    hot::demo::writeJsonLine(out, trackedFrame());
    const std::string text = out.str();
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line))
        EXPECT_TRUE(nlohmann::json::accept(line)) << line;
}

TEST(Stream, PointingWhenPresent)
{
    FrameReport r = trackedFrame();
    r.pointing = hot::demo::PointingReport{{10.0, 150.0, -50.0}, true, {0.5, 0.5}};
    const nlohmann::ordered_json j = hot::demo::toJson(r);
    EXPECT_EQ(j["pointing"]["on_board"], true);
    EXPECT_DOUBLE_EQ(j["pointing"]["z"].get<double>(), -50.0);
}
