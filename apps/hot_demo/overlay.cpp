// overlay.cpp - drawing the model over the image, and writing it as video or PNGs.
#include "overlay.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace hot::demo {
namespace {

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kRed(0, 0, 255);
const cv::Scalar kGreen(0, 200, 0);
const cv::Scalar kOrange(0, 140, 255);
const cv::Scalar kHeadLine(255, 255, 0);
constexpr int kStatusBarHeight = 22;

cv::Point toPixel(const Eigen::Vector2d &p)
{
    return cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

cv::Scalar motionColour(const MotionReport &motion)
{
    if (!motion.linear)
        return kOrange;
    if (motion.object == "right_hand")
        return kRed;
    if (motion.object == "left_hand")
        return kGreen;
    return kHeadLine;
}

void drawObject(cv::Mat &image, const ObjectReport &object, const cv::Scalar &colour,
                bool alwaysSquare)
{
    if (!object.hasPosition())
        return;
    const cv::Point centre(static_cast<int>(std::lround(object.image.x())),
                           static_cast<int>(std::lround(object.image.y())));
    const int half = std::max(4, static_cast<int>(std::lround(object.sizePx / 2.0)));
    if (alwaysSquare || object.status == "occluded") {
        cv::rectangle(image, centre - cv::Point(half, half), centre + cv::Point(half, half), colour,
                      1, cv::LINE_AA);
    } else {
        cv::line(image, centre - cv::Point(half, 0), centre + cv::Point(half, 0), colour, 2);
        cv::line(image, centre - cv::Point(0, half), centre + cv::Point(0, half), colour, 2);
    }
}

std::string armText(const char *label, const std::optional<ArmReport> &arm)
{
    if (!arm)
        return std::string(label) + " --";
    char text[96];
    std::snprintf(text, sizeof text, "%s %.0f cm (%.0f, %.0f) deg", label, arm->radius,
                  arm->vertAngle, arm->horAngle);
    return text;
}

void drawBoardInset(cv::Mat &image, const BoardConfig &board,
                    const std::optional<PointingReport> &pointing)
{
    // A small picture of the board in the top-right corner, with the same
    // aspect ratio as the board.
    const int insetWidth = std::max(40, image.cols / 5);
    const int insetHeight =
        std::max(30, static_cast<int>(std::lround(insetWidth * board.heightCm / board.widthCm)));
    const cv::Rect inset(image.cols - insetWidth - 4, 4, insetWidth, insetHeight);
    if (inset.x < 0 || inset.y + inset.height > image.rows)
        return;
    cv::Mat roi = image(inset);
    roi = roi * 0.35 + cv::Scalar(60, 60, 60);
    cv::rectangle(image, inset, kWhite, 1);
    if (pointing && pointing->onBoard) {
        const cv::Point spot(inset.x + static_cast<int>(pointing->boardUv.x() * inset.width),
                             inset.y + static_cast<int>(pointing->boardUv.y() * inset.height));
        cv::rectangle(image, spot - cv::Point(3, 3), spot + cv::Point(3, 3), kRed, cv::FILLED);
    }
}

} // namespace

OverlayRenderer::OverlayRenderer(BoardConfig board, double motionKeepMs)
    : board_(std::move(board)), motionKeepMs_(motionKeepMs)
{
}

std::string OverlayRenderer::statusText(const FrameReport &report)
{
    return armText("R", report.pose.right) + "  " + armText("L", report.pose.left);
}

cv::Mat OverlayRenderer::render(const cv::Mat &left, const FrameReport &report)
{
    cv::Mat canvas(left.rows + kStatusBarHeight, left.cols, CV_8UC3, cv::Scalar(0, 0, 0));
    cv::Mat image = canvas(cv::Rect(0, 0, left.cols, left.rows));
    left.copyTo(image);

    for (const MotionReport &ended : report.events)
        trails_.push_back({ended, report.tMs});
    while (!trails_.empty() && report.tMs - trails_.front().endedMs > motionKeepMs_)
        trails_.pop_front();
    for (const Trail &trail : trails_)
        cv::line(image, toPixel(trail.motion.startImage), toPixel(trail.motion.endImage),
                 motionColour(trail.motion), 2, cv::LINE_AA);
    for (const MotionReport &motion : report.motions)
        cv::line(image, toPixel(motion.startImage), toPixel(motion.endImage),
                 motionColour(motion), 1, cv::LINE_AA);

    drawObject(image, report.head, kWhite, true);
    drawObject(image, report.rightHand, kRed, false);
    drawObject(image, report.leftHand, kGreen, false);
    drawBoardInset(image, board_, report.pointing);

    const double scale = left.cols >= 600 ? 0.5 : 0.38;
    cv::putText(canvas, statusText(report), cv::Point(4, left.rows + kStatusBarHeight - 7),
                cv::FONT_HERSHEY_SIMPLEX, scale, kWhite, 1, cv::LINE_AA);
    if (!report.skipped.empty())
        cv::putText(image, "skipped", cv::Point(4, 16), cv::FONT_HERSHEY_SIMPLEX, 0.5, kRed, 1);
    return canvas;
}

bool OverlayWriter::open(const std::string &path, double fps, std::string &error)
{
    path_ = path;
    fps_ = fps > 0 ? fps : 15.0;
    count_ = 0;
    const std::filesystem::path p(path);
    toDirectory_ = p.extension() != ".avi";
    if (toDirectory_) {
        std::error_code ec;
        std::filesystem::create_directories(p, ec);
        if (ec) {
            error = "cannot create overlay directory " + path + ": " + ec.message();
            return false;
        }
    }
    return true;
}

bool OverlayWriter::write(const cv::Mat &frame, std::string &error)
{
    if (toDirectory_) {
        char name[32];
        std::snprintf(name, sizeof name, "%06ld.png", count_++);
        const std::string file = (std::filesystem::path(path_) / name).string();
        if (!cv::imwrite(file, frame)) {
            error = "cannot write overlay frame " + file;
            return false;
        }
        return true;
    }
    if (!video_.isOpened()) {
        // The size is known only with the first frame.
        video_.open(path_, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps_, frame.size());
        if (!video_.isOpened()) {
            error = "cannot open overlay video " + path_ + " (MJPG AVI)";
            return false;
        }
    }
    video_.write(frame);
    ++count_;
    return true;
}

void OverlayWriter::close()
{
    if (video_.isOpened())
        video_.release();
}

} // namespace hot::demo
