// pointing.h - the right arm's pointing ray against a whiteboard plane (seed section 6.3).
#pragma once

#include "report.h"

#include <Eigen/Core>

#include <optional>

namespace hot::demo {

// A rectangular board in the world (cm). The default is the seed's 4 m x 3 m
// wall behind the camera: plane Z = -50, centred at X = 0, Y = 150
// (CONTRACTS.md section 5), facing the person (+Z).
struct BoardConfig {
    Eigen::Vector3d centre{0.0, 150.0, -50.0};
    Eigen::Vector3d normal{0.0, 0.0, 1.0};
    double widthCm = 400.0;
    double heightCm = 300.0;
};

// Where the shoulder sits relative to the head centroid of a person facing
// the camera, and when an arm counts as pointing.
struct PointingConfig {
    double shoulderDropCm = 25.0;      // head centroid to shoulder joint, down
    double shoulderHalfWidthCm = 18.0; // body axis to shoulder joint, sideways
    double minReachCm = 35.0;          // shoulder-hand distance below which the arm rests
};

// The shoulder of the right arm (towards -X for a person facing the camera).
Eigen::Vector3d rightShoulder(const Eigen::Vector3d &head, const PointingConfig &config);

// Intersects the ray from `origin` through `hand` with the board's plane.
// RETURN the point and whether it lies on the board, or nothing when the
// ray runs parallel to the plane or away from it.
std::optional<PointingReport> intersectBoard(const Eigen::Vector3d &origin,
                                             const Eigen::Vector3d &hand,
                                             const BoardConfig &board);

// The pointing of the right arm (shoulder through hand) of a report whose
// head and right hand are tracked, or nothing when the arm is not extended
// or does not point at the board's plane.
std::optional<PointingReport> rightArmPointing(const FrameReport &report,
                                               const BoardConfig &board,
                                               const PointingConfig &config);

} // namespace hot::demo
