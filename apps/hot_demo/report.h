// report.h - what hot_demo knows about one frame, independent of how it was computed.
//
// The JSON stream, the overlay and the activity plot read only this, so each
// can be tested with hand-made reports and none depends on hmLib's internals.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace hot::demo {

// One tracked object (head, right_hand, left_hand).
struct ObjectReport {
    std::string status = "init"; // init | ok | occluded | lost
    Eigen::Vector3d world = Eigen::Vector3d::Zero(); // cm, CONTRACTS.md section 1
    Eigen::Vector3d image = Eigen::Vector3d::Zero(); // u, v [px], d [px], rectified left
    double sizePx = 0.0; // apparent width, for the overlay's square/cross
    // Coordinates are meaningful (and written) only when ok or occluded.
    bool hasPosition() const { return status == "ok" || status == "occluded"; }
};

struct ArmReport {
    double radius = 0.0;    // cm
    double vertAngle = 0.0; // deg
    double horAngle = 0.0;  // deg
};

struct PoseReport {
    bool valid = false;
    Eigen::Vector3d head = Eigen::Vector3d::Zero();
    std::optional<ArmReport> right, left;
};

// A movement under way (in `motions`) or just ended (in `events`).
struct MotionReport {
    std::string object; // head | right_hand | left_hand
    bool linear = true;
    bool periodic = false;
    double startMs = 0.0, endMs = 0.0;
    Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();
    Eigen::Vector2d startImage = Eigen::Vector2d::Zero(), endImage = Eigen::Vector2d::Zero();
    double axy = 0.0, axz = 0.0, ayz = 0.0; // deg, CONTRACTS.md section 3
    double periodMs = 0.0, extentCm = 0.0;  // periodic movements only
};

struct ActivityReport {
    double handAgitation = 0.0, handMotion = 0.0, bodyMotion = 0.0, activity = 0.0; // 0-100
    std::string concentration = "low", physical = "low", priorityThreshold = "medium";
};

struct PointingReport {
    Eigen::Vector3d point = Eigen::Vector3d::Zero(); // world, on the board plane
    bool onBoard = false;
    Eigen::Vector2d boardUv = Eigen::Vector2d::Zero(); // position on the board, 0-1 each
};

struct FrameReport {
    long frame = 0;
    double tMs = 0.0;
    std::string skipped; // non-empty: the frame could not be processed, and why
    std::string human = "init";
    ObjectReport head, rightHand, leftHand;
    PoseReport pose;
    std::vector<MotionReport> motions;
    std::vector<MotionReport> events;
    ActivityReport activity;
    std::optional<PointingReport> pointing;
};

} // namespace hot::demo
