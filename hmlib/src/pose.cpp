/// @file pose.cpp - the 9-parameter pose, the heading, and their damped rates.
#include <hmlib/hlPose.h>

#include <cmath>

namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

double damp(double previous, double measured, double weight)
{
    return weight * previous + (1.0 - weight) * measured;
}

// Damping of an angle along the short way round [deg].
double dampAngle(double previous, double measured, double weight)
{
    return hlWrapDeg(previous + (1.0 - weight) * hlWrapDeg(measured - previous));
}

} // namespace

hlPose::hlPose(const hlPoseParams &params) : params_(params)
{
    init();
}

void hlPose::init()
{
    valid_ = headingValid_ = rightValid_ = leftValid_ = false;
    timeMs_ = heading_ = headingRate_ = 0.0;
    position_ = positionRate_ = Eigen::Vector3d::Zero();
    right_ = left_ = rightRate_ = leftRate_ = hlArmPose{};
}

hlArmPose hlPose::armPose(const Eigen::Vector3d &head, const Eigen::Vector3d &hand, int side)
{
    const Eigen::Vector3d d = hand - head;
    hlArmPose arm;
    arm.radius = d.norm();
    arm.vertAngle = std::atan2(d.y(), side * d.x()) * kDegPerRad;
    arm.horAngle = std::atan2(side * d.x(), -d.z()) * kDegPerRad;
    return arm;
}

bool hlPose::update(double tMs, const hlObject &head, const hlObject &rightHand,
                    const hlObject &leftHand)
{
    if (!head.present())
        return valid_;
    const double dtS = valid_ ? (tMs - timeMs_) / 1000.0 : 0.0;
    const Eigen::Vector3d previous = position_;
    position_ = valid_ ? Eigen::Vector3d(params_.coordDamp * position_ +
                                         (1.0 - params_.coordDamp) * head.location())
                       : head.location();
    if (dtS > 0.0)
        positionRate_ = (position_ - previous) / dtS;
    valid_ = true;
    timeMs_ = tMs;

    updateArm(dtS, position_, rightHand, -1, right_, rightRate_, rightValid_);
    updateArm(dtS, position_, leftHand, +1, left_, leftRate_, leftValid_);

    if (rightHand.present() && leftHand.present()) {
        const Eigen::Vector3d span = leftHand.location() - rightHand.location();
        if (std::hypot(span.x(), span.z()) >= params_.minHandSpanCm) {
            const double measured = std::atan2(span.z(), span.x()) * kDegPerRad;
            const double last = heading_;
            heading_ = headingValid_ ? dampAngle(heading_, measured, params_.headingDamp) : measured;
            if (headingValid_ && dtS > 0.0)
                headingRate_ = hlWrapDeg(heading_ - last) / dtS;
            headingValid_ = true;
        }
    }
    return valid_;
}

void hlPose::updateArm(double dtS, const Eigen::Vector3d &head, const hlObject &hand, int side,
                       hlArmPose &arm, hlArmPose &rate, bool &armValid)
{
    if (!hand.present())
        return;
    const hlArmPose measured = armPose(head, hand.location(), side);
    if (!armValid) {
        arm = measured;
        rate = hlArmPose{};
        armValid = true;
        return;
    }
    const hlArmPose last = arm;
    arm.radius = damp(arm.radius, measured.radius, params_.radiusDamp);
    arm.vertAngle = dampAngle(arm.vertAngle, measured.vertAngle, params_.angleDamp);
    arm.horAngle = dampAngle(arm.horAngle, measured.horAngle, params_.angleDamp);
    if (dtS > 0.0) {
        rate.radius = (arm.radius - last.radius) / dtS;
        rate.vertAngle = hlWrapDeg(arm.vertAngle - last.vertAngle) / dtS;
        rate.horAngle = hlWrapDeg(arm.horAngle - last.horAngle) / dtS;
    }
}
