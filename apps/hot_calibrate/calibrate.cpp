// calibrate.cpp - chessboard detection, stereo calibration and the rectified row check (see calibrate.h).
#include "calibrate.h"

#include <tracklib/trackLib.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <regex>

namespace hotcal {

std::optional<cv::Size> parseBoardSize(const std::string &text)
{
    static const std::regex pattern("([0-9]{1,3})[xX]([0-9]{1,3})");
    std::smatch match;
    if (!std::regex_match(text, match, pattern))
        return std::nullopt;
    const int cols = std::stoi(match[1].str()), rows = std::stoi(match[2].str());
    if (cols < 2 || rows < 2)
        return std::nullopt;
    return cv::Size(cols, rows);
}

std::vector<PairFiles> findPairs(const std::string &directory)
{
    namespace fs = std::filesystem;
    static const std::regex pattern("(left|right)(.+)\\.(png|jpg|jpeg)", std::regex::icase);
    std::map<std::string, PairFiles> byName;
    std::error_code code;
    for (const fs::directory_entry &entry : fs::directory_iterator(directory, code)) {
        if (!entry.is_regular_file(code))
            continue;
        const std::string file = entry.path().filename().string();
        std::smatch match;
        if (!std::regex_match(file, match, pattern))
            continue;
        PairFiles &pair = byName[match[2].str()];
        pair.name = match[2].str();
        std::string side = match[1].str();
        std::transform(side.begin(), side.end(), side.begin(), ::tolower);
        (side == "left" ? pair.left : pair.right) = entry.path().string();
    }
    std::vector<PairFiles> pairs;
    for (const auto &[name, pair] : byName)
        if (!pair.left.empty() && !pair.right.empty())
            pairs.push_back(pair);
    return pairs;
}

std::optional<std::vector<cv::Point2f>> detectCorners(const cv::Mat &gray, cv::Size innerCorners)
{
    // As OpenCV's stereo_calib.cpp: small boards far away are found more
    // reliably in the image upscaled by 2.
    constexpr int kMaxScale = 2;
    std::vector<cv::Point2f> corners;
    bool found = false;
    for (int scale = 1; scale <= kMaxScale && !found; ++scale) {
        cv::Mat scaled = gray;
        if (scale > 1)
            cv::resize(gray, scaled, cv::Size(), scale, scale, cv::INTER_LINEAR_EXACT);
        found = cv::findChessboardCorners(scaled, innerCorners, corners,
                                          cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
        if (found && scale > 1)
            for (cv::Point2f &corner : corners)
                corner *= 1.0f / static_cast<float>(scale);
    }
    if (!found)
        return std::nullopt;
    cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01));
    return corners;
}

Detections detectBoards(const std::vector<PairFiles> &pairs, cv::Size innerCorners,
                        const std::function<void(const std::string &, bool)> &progress,
                        std::string *error)
{
    Detections detections;
    for (const PairFiles &pair : pairs) {
        const cv::Mat left = cv::imread(pair.left, cv::IMREAD_GRAYSCALE);
        const cv::Mat right = cv::imread(pair.right, cv::IMREAD_GRAYSCALE);
        bool found = false;
        if (left.empty() || right.empty()) {
            if (error && error->empty())
                *error = "cannot read " + (left.empty() ? pair.left : pair.right);
        } else if (left.size() != right.size() ||
                   (!detections.imageSize.empty() && left.size() != detections.imageSize)) {
            if (error && error->empty())
                *error = "pair " + pair.name + " differs in size from the others";
        } else {
            auto leftCorners = detectCorners(left, innerCorners);
            auto rightCorners = leftCorners ? detectCorners(right, innerCorners) : std::nullopt;
            if (leftCorners && rightCorners) {
                found = true;
                detections.imageSize = left.size();
                detections.names.push_back(pair.name);
                detections.left.push_back(std::move(*leftCorners));
                detections.right.push_back(std::move(*rightCorners));
            }
        }
        if (progress)
            progress(pair.name, found);
    }
    return detections;
}

std::vector<cv::Point3f> boardPoints(const Board &board)
{
    std::vector<cv::Point3f> points;
    for (int row = 0; row < board.innerCorners.height; ++row)
        for (int col = 0; col < board.innerCorners.width; ++col)
            points.emplace_back(static_cast<float>(col * board.squareCm),
                                static_cast<float>(row * board.squareCm), 0.0f);
    return points;
}

std::optional<StereoResult> calibrateStereo(const Detections &detections, const Board &board,
                                            std::string *error)
{
    constexpr size_t kMinPairs = 3; // fewer views leave the intrinsics unconstrained
    if (detections.left.size() < kMinPairs) {
        if (error)
            *error = "the board was found in " + std::to_string(detections.left.size()) +
                     " pairs, at least " + std::to_string(kMinPairs) + " are needed";
        return std::nullopt;
    }
    const std::vector<std::vector<cv::Point3f>> objectPoints(detections.left.size(),
                                                             boardPoints(board));
    const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5);
    cv::Mat M1, D1, M2, D2, R, T, E, F;
    double rms = 0;
    try {
        std::vector<cv::Mat> rvecs, tvecs;
        cv::calibrateCamera(objectPoints, detections.left, detections.imageSize, M1, D1, rvecs,
                            tvecs, cv::CALIB_FIX_K3, criteria);
        cv::calibrateCamera(objectPoints, detections.right, detections.imageSize, M2, D2, rvecs,
                            tvecs, cv::CALIB_FIX_K3, criteria);
        rms = cv::stereoCalibrate(objectPoints, detections.left, detections.right, M1, D1, M2, D2,
                                  detections.imageSize, R, T, E, F,
                                  cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_K3, criteria);
    } catch (const cv::Exception &e) {
        if (error)
            *error = "calibration failed: " + e.err;
        return std::nullopt;
    }
    StereoResult result;
    tlCalib &calib = result.calib;
    std::memset(&calib, 0, sizeof calib);
    calib.imageWidth = detections.imageSize.width;
    calib.imageHeight = detections.imageSize.height;
    for (int i = 0; i < 9; ++i) {
        calib.M1[i] = M1.at<double>(i / 3, i % 3);
        calib.M2[i] = M2.at<double>(i / 3, i % 3);
        calib.R[i] = R.at<double>(i / 3, i % 3);
    }
    for (int i = 0; i < static_cast<int>(D1.total()) && i < 14; ++i) {
        calib.D1[i] = D1.at<double>(i);
        calib.D2[i] = D2.at<double>(i);
    }
    for (int i = 0; i < 3; ++i)
        calib.T[i] = T.at<double>(i);
    calib.cameraHeightCm = 120.0; // CONTRACTS.md defaults: the board says nothing of the rig's placement
    calib.cameraTiltDeg = 0.0;
    result.rmsPx = rms;
    return result;
}

namespace {

struct TrackerDeleter {
    void operator()(tlTracker *tracker) const { tlTrackerDestroy(tracker); }
};

// Mean |row difference| of matching corners; the detector may number a
// board from either end, so the reversed order is tried as well (the wrong
// numbering is off by tens of pixels, never the smaller of the two).
double meanRowDifference(const std::vector<cv::Point2f> &left, const std::vector<cv::Point2f> &right)
{
    double direct = 0, reversed = 0;
    const size_t n = left.size();
    for (size_t i = 0; i < n; ++i) {
        direct += std::fabs(left[i].y - right[i].y);
        reversed += std::fabs(left[i].y - right[n - 1 - i].y);
    }
    return std::min(direct, reversed) / static_cast<double>(n);
}

} // namespace

std::optional<double> rectifiedRowError(const tlCalib &calib, const std::vector<PairFiles> &pairs,
                                        cv::Size innerCorners)
{
    std::unique_ptr<tlTracker, TrackerDeleter> tracker(tlTrackerCreate(nullptr));
    if (!tracker || tlTrackerSetCalib(tracker.get(), &calib) != TL_SUCCESS)
        return std::nullopt;
    double sum = 0;
    int measured = 0;
    for (const PairFiles &pair : pairs) {
        cv::Mat left = cv::imread(pair.left, cv::IMREAD_COLOR);
        cv::Mat right = cv::imread(pair.right, cv::IMREAD_COLOR);
        if (left.empty() || right.empty())
            continue;
        const tlImage leftView{left.cols, left.rows, static_cast<int>(left.step[0]), 3, left.data};
        const tlImage rightView{right.cols, right.rows, static_cast<int>(right.step[0]), 3, right.data};
        if (tlTrackerSetImages(tracker.get(), &leftView, &rightView, 0.0) != TL_SUCCESS)
            continue;
        tlImage rectifiedLeft, rectifiedRight;
        tlTrackerLeftImage(tracker.get(), &rectifiedLeft);
        tlTrackerRightImage(tracker.get(), &rectifiedRight);
        cv::Mat leftGray, rightGray;
        cv::cvtColor(cv::Mat(rectifiedLeft.height, rectifiedLeft.width, CV_8UC3, rectifiedLeft.data,
                             static_cast<size_t>(rectifiedLeft.stride)),
                     leftGray, cv::COLOR_BGR2GRAY);
        cv::cvtColor(cv::Mat(rectifiedRight.height, rectifiedRight.width, CV_8UC3,
                             rectifiedRight.data, static_cast<size_t>(rectifiedRight.stride)),
                     rightGray, cv::COLOR_BGR2GRAY);
        auto leftCorners = detectCorners(leftGray, innerCorners);
        auto rightCorners = leftCorners ? detectCorners(rightGray, innerCorners) : std::nullopt;
        if (!leftCorners || !rightCorners)
            continue;
        sum += meanRowDifference(*leftCorners, *rightCorners);
        ++measured;
    }
    if (measured == 0)
        return std::nullopt;
    return sum / measured;
}

} // namespace hotcal
