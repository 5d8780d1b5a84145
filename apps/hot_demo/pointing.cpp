// pointing.cpp - ray/plane intersection for whiteboard pointing.
#include "pointing.h"

#include <Eigen/Geometry>

#include <cmath>

namespace hot::demo {

Eigen::Vector3d rightShoulder(const Eigen::Vector3d &head, const PointingConfig &config)
{
    // The person faces the camera, so their right is the world's -X.
    return head + Eigen::Vector3d(-config.shoulderHalfWidthCm, -config.shoulderDropCm, 0.0);
}

std::optional<PointingReport> intersectBoard(const Eigen::Vector3d &origin,
                                             const Eigen::Vector3d &hand,
                                             const BoardConfig &board)
{
    const Eigen::Vector3d normal = board.normal.normalized();
    const Eigen::Vector3d direction = hand - origin;
    const double along = direction.dot(normal);
    if (std::abs(along) < 1e-9)
        return std::nullopt; // parallel to the board
    const double s = (board.centre - origin).dot(normal) / along;
    if (s <= 0.0)
        return std::nullopt; // the board is behind the arm
    PointingReport result;
    result.point = origin + s * direction;
    // Board axes as the person facing the board sees them: right is
    // horizontal (normal x world up), up completes the frame.
    Eigen::Vector3d right = normal.cross(Eigen::Vector3d::UnitY());
    if (right.norm() < 1e-9)
        right = Eigen::Vector3d::UnitX(); // a board on the floor or ceiling
    right.normalize();
    const Eigen::Vector3d up = right.cross(normal);
    const Eigen::Vector3d local = result.point - board.centre;
    result.boardUv = Eigen::Vector2d(local.dot(right) / board.widthCm + 0.5,
                                     0.5 - local.dot(up) / board.heightCm);
    result.onBoard = result.boardUv.x() >= 0.0 && result.boardUv.x() <= 1.0 &&
                     result.boardUv.y() >= 0.0 && result.boardUv.y() <= 1.0;
    return result;
}

std::optional<PointingReport> rightArmPointing(const FrameReport &report,
                                               const BoardConfig &board,
                                               const PointingConfig &config)
{
    if (!report.head.hasPosition() || !report.rightHand.hasPosition())
        return std::nullopt;
    const Eigen::Vector3d shoulder = rightShoulder(report.head.world, config);
    if ((report.rightHand.world - shoulder).norm() < config.minReachCm)
        return std::nullopt;
    return intersectBoard(shoulder, report.rightHand.world, board);
}

} // namespace hot::demo
