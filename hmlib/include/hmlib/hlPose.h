/// @file hlPose.h - the 9-parameter pose of CONTRACTS.md section 2, the heading, and their rates.
#ifndef HMLIB_HLPOSE_H
#define HMLIB_HLPOSE_H

#include "hlObject.h"

#include <Eigen/Core>

/// The seed's HL_POSE_*_DAMP values as defaults (weight of the previous
/// value, as in hlObjectParams).
struct hlPoseParams {
    double coordDamp = 0.5;   ///< HL_POSE_COORD_DAMP, head position
    double headingDamp = 0.7; ///< HL_POSE_HEADING_DAMP
    double angleDamp = 0.5;   ///< HL_POSE_ANGLE_DAMP, arm angles
    double radiusDamp = 0.5;  ///< HL_POSE_RADIUS_DAMP
    /// The heading is read from the hands only when they are this far
    /// apart in the horizontal plane [cm]; closer, its angle is noise.
    double minHandSpanCm = 25.0;
};

/// One arm's stick: radius [cm], vert_angle and hor_angle [deg].
struct hlArmPose {
    double radius = 0.0;
    double vertAngle = 0.0;
    double horAngle = 0.0;
};

/// The pose model: head position, both arms, heading, and rates per second.
class hlPose {
public:
    explicit hlPose(const hlPoseParams &params = {});

    void init();

    /// Updates from the objects at `tMs`. Needs the head present; an arm is
    /// updated while its hand is present and keeps its last value otherwise.
    /// RETURN true when the pose is valid (the head has been seen).
    bool update(double tMs, const hlObject &head, const hlObject &rightHand,
                const hlObject &leftHand);

    /// CONTRACTS.md section 2 for one hand: `side` -1 right, +1 left.
    static hlArmPose armPose(const Eigen::Vector3d &head, const Eigen::Vector3d &hand, int side);

    bool valid() const { return valid_; }
    const Eigen::Vector3d &position() const { return position_; }
    /// Yaw about the vertical [deg]: 0 faces the camera; positive when the
    /// left hand is further from the camera than the right (the person has
    /// turned towards their right). atan2(dz, dx) of left - right hand.
    double heading() const { return heading_; }
    const hlArmPose &right() const { return right_; }
    const hlArmPose &left() const { return left_; }
    bool rightValid() const { return rightValid_; }
    bool leftValid() const { return leftValid_; }

    /// Rates: head velocity [cm/s], heading [deg/s], arms [cm/s, deg/s].
    const Eigen::Vector3d &positionRate() const { return positionRate_; }
    double headingRate() const { return headingRate_; }
    const hlArmPose &rightRate() const { return rightRate_; }
    const hlArmPose &leftRate() const { return leftRate_; }

private:
    void updateArm(double dtS, const Eigen::Vector3d &head, const hlObject &hand, int side,
                   hlArmPose &arm, hlArmPose &rate, bool &armValid);

    hlPoseParams params_;
    bool valid_ = false;
    double timeMs_ = 0.0;
    Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d positionRate_ = Eigen::Vector3d::Zero();
    double heading_ = 0.0, headingRate_ = 0.0;
    bool headingValid_ = false;
    hlArmPose right_, left_, rightRate_, leftRate_;
    bool rightValid_ = false, leftValid_ = false;
};

#endif // HMLIB_HLPOSE_H
