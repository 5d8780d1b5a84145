// calibrate.h - stereo chessboard calibration into a tlCalib, shared by hot_calibrate and its tests.
#ifndef HOT_CALIBRATE_CALIBRATE_H
#define HOT_CALIBRATE_CALIBRATE_H

#include <tracklib/tlCalib.h>

#include <opencv2/core.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hotcal {

// A chessboard: inner corners per row x per column, and the square side [cm].
struct Board {
    cv::Size innerCorners{9, 6};
    double squareCm = 2.5;
};

// Parses "COLSxROWS" (e.g. "9x6", both >= 2); nullopt when malformed.
std::optional<cv::Size> parseBoardSize(const std::string &text);

// One stereo pair on disk: `name` is the shared suffix ("01" of left01.jpg).
struct PairFiles {
    std::string name;
    std::string left;
    std::string right;
};

// The pairs leftNN.{png,jpg,jpeg} / rightNN.{png,jpg,jpeg} of `directory`,
// sorted by name; a left image without its right partner is skipped.
std::vector<PairFiles> findPairs(const std::string &directory);

// The board's inner corners in a grey image, refined to sub-pixel
// (cornerSubPix 11x11), searched at scale 1 and then 2 as OpenCV's
// stereo_calib.cpp sample does; nullopt when the board is not found.
std::optional<std::vector<cv::Point2f>> detectCorners(const cv::Mat &gray, cv::Size innerCorners);

// Corners of the board in the pairs where both views show it.
struct Detections {
    cv::Size imageSize;
    std::vector<std::string> names;                      // pairs used
    std::vector<std::vector<cv::Point2f>> left, right;   // per used pair
};

// Detects the board in every pair; `progress(name, found)` is called once a
// pair (may be empty). Pairs whose images are unreadable or whose size differs
// from the first pair's count as not found; `error` explains the first such.
Detections detectBoards(const std::vector<PairFiles> &pairs, cv::Size innerCorners,
                        const std::function<void(const std::string &, bool)> &progress,
                        std::string *error = nullptr);

// The board's corners in its own frame [cm], z = 0, in detection order.
std::vector<cv::Point3f> boardPoints(const Board &board);

struct StereoResult {
    tlCalib calib{};   // T in cm (the board is measured in cm)
    double rmsPx = 0;  // stereo reprojection RMS over both views [px]
};

// Calibrates each camera alone (cv::calibrateCamera, k1 k2 p1 p2 k3 with k3
// fixed: a dozen views do not constrain it), then refines both cameras and
// their relative pose together (cv::stereoCalibrate with the intrinsics as a
// guess). Needs at least 3 pairs; nullopt and `error` otherwise.
std::optional<StereoResult> calibrateStereo(const Detections &detections, const Board &board,
                                            std::string *error = nullptr);

// Mean |v_left - v_right| [px] of the board corners after rectifying the
// pairs with trackLib (tlTrackerSetCalib + tlTrackerSetImages) and detecting
// the board again in the rectified views; pairs where either rectified view
// loses the board are skipped. nullopt when no pair could be measured.
std::optional<double> rectifiedRowError(const tlCalib &calib, const std::vector<PairFiles> &pairs,
                                        cv::Size innerCorners);

} // namespace hotcal

#endif // HOT_CALIBRATE_CALIBRATE_H
