// overlay.h - the tracking overlay of the seed's figures 4.11, 4.13 and 6.3, and its writer.
#pragma once

#include "pointing.h"
#include "report.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <deque>
#include <string>

namespace hot::demo {

// Draws what a frame report says on the rectified left image: the head as a
// white square, the right hand red and the left green (a cross when tracked,
// a square when occluded), movements as lines (red/green linear, orange
// non-linear), a status bar under the image, and a board inset with the
// pointed spot.
class OverlayRenderer {
public:
    explicit OverlayRenderer(BoardConfig board = {}, double motionKeepMs = 3000.0);

    // RETURN the annotated image: `left` (BGR) with the status bar appended below.
    cv::Mat render(const cv::Mat &left, const FrameReport &report);

    // The status bar text, e.g. "R 39 cm (-62, 12) deg  L 39 cm (-70, -8) deg".
    static std::string statusText(const FrameReport &report);

private:
    struct Trail {
        MotionReport motion;
        double endedMs;
    };
    BoardConfig board_;
    double motionKeepMs_;
    std::deque<Trail> trails_; // recently ended movements, drawn for a while
};

// Writes overlay frames as an MJPG AVI (path ending in .avi) or as numbered
// PNGs in a directory (any other path).
class OverlayWriter {
public:
    // RETURN false with `error` set when the output cannot be created.
    bool open(const std::string &path, double fps, std::string &error);
    bool write(const cv::Mat &frame, std::string &error);
    void close();
    bool isVideo() const { return video_.isOpened(); }

private:
    std::string path_;
    bool toDirectory_ = false;
    double fps_ = 15.0;
    long count_ = 0;
    cv::VideoWriter video_;
};

} // namespace hot::demo
