// test_overlay.cpp - the overlay marks objects where the report puts them, in the seed's colours.
#include "activity_plot.h"
#include "overlay.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace hot::demo;

namespace {

bool isColour(const cv::Mat &image, int u, int v, const cv::Vec3b &bgr, int tolerance = 40)
{
    const cv::Vec3b p = image.at<cv::Vec3b>(v, u);
    for (int c = 0; c < 3; ++c)
        if (std::abs(p[c] - bgr[c]) > tolerance)
            return false;
    return true;
}

} // namespace

TEST(Overlay, DrawsHeadHandsAndStatusBar)
{
    const cv::Mat left(240, 320, CV_8UC3, cv::Scalar(80, 80, 80));
    FrameReport r;
    r.head.status = "ok";
    r.head.image = {160, 60, 20};
    r.head.sizePx = 30;
    r.rightHand.status = "ok";
    r.rightHand.image = {100, 160, 22};
    r.rightHand.sizePx = 16;
    r.leftHand.status = "occluded";
    r.leftHand.image = {220, 160, 22};
    r.leftHand.sizePx = 16;
    r.pose.valid = true;
    r.pose.right = ArmReport{39.4, -62.0, 12.0};
    OverlayRenderer overlay;
    const cv::Mat out = overlay.render(left, r);
    EXPECT_EQ(out.cols, 320);
    EXPECT_GT(out.rows, 240); // status bar below the image
    EXPECT_TRUE(isColour(out, 145, 60, {255, 255, 255}));  // head square, left edge
    EXPECT_TRUE(isColour(out, 100, 160, {0, 0, 255}));     // right-hand cross centre, red
    EXPECT_TRUE(isColour(out, 212, 160, {0, 200, 0}));     // left-hand square edge, green
    EXPECT_FALSE(isColour(out, 220, 160, {0, 200, 0}));    // occluded: square, not cross
    EXPECT_EQ(OverlayRenderer::statusText(r), "R 39 cm (-62, 12) deg  L --");
}

TEST(Overlay, NonLinearMotionIsOrange)
{
    const cv::Mat left(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
    FrameReport r;
    r.tMs = 1000;
    MotionReport m;
    m.object = "right_hand";
    m.linear = false;
    m.startImage = {50, 200};
    m.endImage = {150, 200};
    r.events.push_back(m);
    OverlayRenderer overlay;
    const cv::Mat out = overlay.render(left, r);
    EXPECT_TRUE(isColour(out, 100, 200, {0, 140, 255}));
}

TEST(Overlay, WritesNumberedPngs)
{
    const auto dir = std::filesystem::temp_directory_path() / "hot_test_overlay_pngs";
    std::filesystem::remove_all(dir);
    OverlayWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(dir.string(), 15.0, error)) << error;
    const cv::Mat frame(50, 60, CV_8UC3, cv::Scalar(1, 2, 3));
    ASSERT_TRUE(writer.write(frame, error));
    ASSERT_TRUE(writer.write(frame, error));
    EXPECT_TRUE(std::filesystem::exists(dir / "000000.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "000001.png"));
    std::filesystem::remove_all(dir);
}

TEST(ActivityPlot, ShortTermDrawnInRedAtItsValue)
{
    ActivityHistory history;
    for (int i = 0; i < 10; ++i)
        history.add(ActivityHistory::HandMotion, ActivityHistory::Short, i * 4000.0,
                    (i + 1) * 4000.0, 80.0);
    const cv::Mat plot = renderActivityPlot(history, 800);
    ASSERT_FALSE(plot.empty());
    // Somewhere in the hand-motion panel (the second) there is the red step at 80.
    int red = 0;
    for (int v = 0; v < plot.rows; ++v)
        for (int u = 0; u < plot.cols; ++u)
            red += isColour(plot, u, v, {30, 30, 220}, 30);
    EXPECT_GT(red, 500); // a 700-px-long line, a few px thick
}

TEST(ActivityPlot, CurrentFigureShownBeforeTheFirstPeriodCloses)
{
    // A 3-second replay closes no 4-second period: the plot must still show something.
    ActivityHistory history;
    for (int i = 0; i <= 45; ++i)
        history.addCurrent(ActivityHistory::BodyMotion, i * 66.7, i < 20 ? 2.0 * i : 40.0);
    EXPECT_FALSE(history.empty());
    EXPECT_LT(history.current(ActivityHistory::BodyMotion).size(), 46u); // flat stretch thinned
    const cv::Mat plot = renderActivityPlot(history, 800);
    int light = 0;
    for (int v = 0; v < plot.rows; ++v)
        for (int u = 0; u < plot.cols; ++u)
            light += isColour(plot, u, v, {150, 150, 255}, 25);
    EXPECT_GT(light, 300);
}

TEST(ActivityPlot, LegendNamesTheCurrentFigure)
{
    // The light line is all a short replay shows: the legend says what it
    // is, beside the three scales, on the title's line (the top 36 rows).
    ActivityHistory history;
    history.addCurrent(ActivityHistory::HandMotion, 0.0, 10.0);
    const cv::Mat plot = renderActivityPlot(history, 800);
    int light = 0, red = 0;
    for (int v = 0; v < 36; ++v)
        for (int u = 0; u < plot.cols; ++u) {
            light += isColour(plot, u, v, {150, 150, 255}, 25);
            red += isColour(plot, u, v, {30, 30, 220}, 30);
        }
    EXPECT_GE(light, 20); // a 24-px sample line
    EXPECT_GE(red, 20);
}
