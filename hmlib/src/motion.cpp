/// @file motion.cpp - movement model: Kalman-filtered projection angles, linearity check, periodicity, segmentation.
#include <hmlib/hlMotion.h>
#include <hmlib/hlTypes.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// The three projections of CONTRACTS.md section 3, in degrees.
double angleXY(const Eigen::Vector3d &m) { return std::atan2(m.y(), m.x()) * kDegPerRad; }
double angleXZ(const Eigen::Vector3d &m) { return std::atan2(m.z(), m.x()) * kDegPerRad; }
double angleYZ(const Eigen::Vector3d &m) { return std::atan2(m.z(), m.y()) * kDegPerRad; }
double lengthXY(const Eigen::Vector3d &m) { return std::hypot(m.x(), m.y()); }
double lengthXZ(const Eigen::Vector3d &m) { return std::hypot(m.x(), m.z()); }
double lengthYZ(const Eigen::Vector3d &m) { return std::hypot(m.y(), m.z()); }

} // namespace

void hlAngleFilter::init(double initialP, double processQ, double measurementR)
{
    P0 = P = initialP;
    Q = processQ;
    R = measurementR;
    estimate = 0.0;
    valid = false;
    offCounter = 0;
}

void hlAngleFilter::update(double measurementDeg)
{
    if (!valid) {
        // The first measurement is the initial state, trusted as P0 says.
        estimate = hlWrapDeg(measurementDeg);
        P = P0;
        valid = true;
        return;
    }
    // Constant model: the prediction is the last estimate, with P grown by Q.
    const double predictedP = P + Q;
    const double gain = predictedP / (predictedP + R);
    estimate = hlWrapDeg(estimate + gain * hlWrapDeg(measurementDeg - estimate));
    P = (1.0 - gain) * predictedP;
}

hlMotion::hlMotion(const hlMotionParams &params) : params_(params)
{
    reset();
}

void hlMotion::reset()
{
    state_ = hlMotionState::Reset;
    linear_ = true;
    periodic_ = false;
    iteration_ = 0;
    startMs_ = lastMs_ = endMs_ = 0.0;
    startPoint_ = lastPoint_ = endPoint_ = Eigen::Vector3d::Zero();
    axy_ = axz_ = ayz_ = 0.0;
    kaxy_.init(params_.axyP, params_.axyQ, params_.axyR);
    kaxz_.init(params_.axzP, params_.axzQ, params_.axzR);
    kayz_.init(params_.ayzP, params_.ayzQ, params_.ayzR);
    history_.clear();
    legStart_ = legFar_ = Eigen::Vector3d::Zero();
    legStartMs_ = legFarMs_ = 0.0;
    axisSum_.setZero();
    pointCount_ = 0.0;
    pointSum_.setZero();
    pointScatter_.setZero();
    legCount_ = 0;
    legLengthSum_ = legMin_ = legMax_ = 0.0;
    firstTurnMs_ = lastTurnMs_ = 0.0;
    periodMs_ = extentCm_ = 0.0;
}

void hlMotion::init(double startMs, const Eigen::Vector3d &start, double tMs,
                    const Eigen::Vector3d &current)
{
    reset();
    state_ = hlMotionState::InProgress;
    startMs_ = lastMs_ = startMs;
    startPoint_ = lastPoint_ = start;
    history_.push_back(start);
    accumulate(start);
    legStart_ = legFar_ = start;
    legStartMs_ = legFarMs_ = startMs;
    update(tMs, current);
}

void hlMotion::update(double tMs, const Eigen::Vector3d &point)
{
    if (state_ != hlMotionState::InProgress)
        return;
    ++iteration_;
    checkLinearity(point); // against the estimate before this point
    filterAngles(point);
    trackLegs(tMs, point);
    history_.push_back(point);
    accumulate(point);
    while (static_cast<int>(history_.size()) > params_.historyLength)
        history_.pop_front();
    lastPoint_ = point;
    lastMs_ = tMs;
}

void hlMotion::finish(double endMs, const Eigen::Vector3d &end)
{
    if (state_ != hlMotionState::InProgress)
        return;
    state_ = hlMotionState::Finished;
    endMs_ = endMs;
    endPoint_ = end;
    if (linear_ && !periodic_ && bentInImagePlane())
        linear_ = false;
    if (periodic_)
        setAnglesFromChord(axisSum_); // the oscillation axis
    else if (linear_)
        setAnglesFromChord(fittedDirection(end - startPoint_));
    else
        setAnglesFromChord(end - startPoint_); // a curve has no better line
}

void hlMotion::accumulate(const Eigen::Vector3d &point)
{
    pointCount_ += 1.0;
    pointSum_ += point;
    pointScatter_ += point * point.transpose();
}

Eigen::Vector3d hlMotion::fittedDirection(const Eigen::Vector3d &sense) const
{
    if (pointCount_ < 3.0)
        return sense;
    const Eigen::Vector3d mean = pointSum_ / pointCount_;
    const Eigen::Matrix3d covariance = pointScatter_ / pointCount_ - mean * mean.transpose();
    // Eigen sorts the eigenvalues of a self-adjoint matrix in increasing order.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    Eigen::Vector3d direction = solver.eigenvectors().col(2);
    return direction.dot(sense) < 0.0 ? Eigen::Vector3d(-direction) : direction;
}

bool hlMotion::bentInImagePlane() const
{
    if (static_cast<int>(history_.size()) < std::max(params_.minBendPoints, 2))
        return false;
    // Distances from the chord, start to end, in the XY plane; a chord of
    // no length leaves the distances from the start.
    const Eigen::Vector2d start = startPoint_.head<2>();
    const Eigen::Vector2d chord = endPoint_.head<2>() - start;
    const double length = chord.norm();
    const Eigen::Vector2d normal = length > 0.0 ? Eigen::Vector2d(-chord.y() / length, chord.x() / length)
                                                : Eigen::Vector2d::Zero();
    double worst = 0.0, second = 0.0;
    for (const Eigen::Vector3d &point : history_) {
        const Eigen::Vector2d offset = point.head<2>() - start;
        const double distance = length > 0.0 ? std::abs(normal.dot(offset)) : offset.norm();
        if (distance > worst) {
            second = worst;
            worst = distance;
        } else if (distance > second) {
            second = distance;
        }
    }
    // The worst point is left out: one frame of a hand found on something
    // else must not bend a straight stroke.
    return second > params_.maxBendCm;
}

void hlMotion::setAnglesFromChord(const Eigen::Vector3d &chord)
{
    axy_ = hlWrapDeg(angleXY(chord));
    axz_ = hlWrapDeg(angleXZ(chord));
    ayz_ = hlWrapDeg(angleYZ(chord));
}

void hlMotion::filterAngles(const Eigen::Vector3d &point)
{
    // Measured direction: from the start point to the current one. Its noise
    // shrinks as the movement grows (1 cm noise over a 20 cm chord is about 4
    // degrees), which the frame-to-frame increment never does.
    const Eigen::Vector3d chord = point - startPoint_;
    if (lengthXY(chord) >= params_.minProjectedCm)
        kaxy_.update(angleXY(chord));
    if (lengthXZ(chord) >= params_.minProjectedCm)
        kaxz_.update(angleXZ(chord));
    if (lengthYZ(chord) >= params_.minProjectedCm)
        kayz_.update(angleYZ(chord));
    // An angle without a filtered value yet reads as the raw chord angle.
    axy_ = kaxy_.valid ? kaxy_.estimate : hlWrapDeg(angleXY(chord));
    axz_ = kaxz_.valid ? kaxz_.estimate : hlWrapDeg(angleXZ(chord));
    ayz_ = kayz_.valid ? kayz_.estimate : hlWrapDeg(angleYZ(chord));
}

void hlMotion::checkLinearity(const Eigen::Vector3d &point)
{
    if (!linear_ || iteration_ < params_.minIteration)
        return;
    // Local direction of travel over at least localBaselineCm of path, with
    // depth weighted by depthWeight: depth from disparity is the noisy axis,
    // and a depth step of a still hand must not read as a turn.
    const Eigen::Vector3d weight(1.0, 1.0, params_.depthWeight);
    const Eigen::Vector3d *from = nullptr;
    for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
        if ((point - *it).cwiseProduct(weight).norm() >= params_.localBaselineCm) {
            from = &*it;
            break;
        }
    }
    if (!from)
        return;
    const Eigen::Vector3d local = (point - *from).cwiseProduct(weight);
    // The filtered angles, seen in the same depth-weighted space.
    const auto weighted = [&](double angleDeg) {
        const double a = angleDeg / kDegPerRad;
        return std::atan2(params_.depthWeight * std::sin(a), std::cos(a)) * kDegPerRad;
    };
    struct Projection {
        hlAngleFilter &filter;
        double length;
        double angle;
        double estimate;
    };
    Projection projections[] = {{kaxy_, lengthXY(local), angleXY(local), kaxy_.estimate},
                                {kaxz_, lengthXZ(local), angleXZ(local), weighted(kaxz_.estimate)},
                                {kayz_, lengthYZ(local), angleYZ(local), weighted(kayz_.estimate)}};
    for (Projection &projection : projections) {
        // An ill-conditioned projection (little extent in its plane) says
        // nothing about linearity: skip it rather than count its noise.
        if (!projection.filter.valid || projection.length < params_.minCheckedProjectionCm)
            continue;
        const double off = std::abs(hlWrapDeg(projection.angle - projection.estimate));
        projection.filter.offCounter = off > params_.maxOffAngleDeg ? projection.filter.offCounter + 1 : 0;
        if (projection.filter.offCounter > params_.maxOffCount)
            linear_ = false;
    }
}

void hlMotion::trackLegs(double tMs, const Eigen::Vector3d &point)
{
    const Eigen::Vector3d leg = legFar_ - legStart_;
    if ((point - legStart_).norm() > leg.norm()) {
        legFar_ = point;
        legFarMs_ = tMs;
        return;
    }
    const Eigen::Vector3d back = point - legFar_;
    if (back.norm() < params_.reversalCm || leg.norm() < params_.reversalCm)
        return;
    if (back.dot(leg) / (back.norm() * leg.norm()) >= params_.reversalCos)
        return;
    // legFar_ was a turning point.
    ++legCount_;
    if (legCount_ == 1) {
        firstTurnMs_ = legFarMs_; // the leg from the start is partial: not measured
    } else {
        const double length = leg.norm();
        legLengthSum_ += length;
        // Legs alternate in sense; sum them along the first one's.
        axisSum_ += axisSum_.dot(leg) < 0.0 ? Eigen::Vector3d(-leg) : leg;
        legMin_ = legCount_ == 2 ? length : std::min(legMin_, length);
        legMax_ = legCount_ == 2 ? length : std::max(legMax_, length);
        lastTurnMs_ = legFarMs_;
        const int fullLegs = legCount_ - 1;
        periodMs_ = 2.0 * (lastTurnMs_ - firstTurnMs_) / fullLegs;
        extentCm_ = legLengthSum_ / fullLegs;
        if (legCount_ >= params_.minPeriodicLegs && legMax_ < params_.maxLegRatio * legMin_)
            periodic_ = true;
    }
    legStart_ = legFar_;
    legStartMs_ = legFarMs_;
    legFar_ = point;
    legFarMs_ = tMs;
}

double hlMotion::projectedLengthXY() const
{
    return lengthXY((state_ == hlMotionState::Finished ? endPoint_ : lastPoint_) - startPoint_);
}
double hlMotion::projectedLengthXZ() const
{
    return lengthXZ((state_ == hlMotionState::Finished ? endPoint_ : lastPoint_) - startPoint_);
}
double hlMotion::projectedLengthYZ() const
{
    return lengthYZ((state_ == hlMotionState::Finished ? endPoint_ : lastPoint_) - startPoint_);
}

hlMotionSegmenter::hlMotionSegmenter(const hlMotionParams &params)
    : params_(params), current_(params), last_(params)
{
}

void hlMotionSegmenter::reset()
{
    current_.reset();
    last_.reset();
    rising_ = false;
    recent_.clear();
    before_.clear();
    riseMs_ = startMs_ = lastMs_ = 0.0;
    hasLast_ = false;
}

std::optional<hlMotion> hlMotionSegmenter::update(double tMs, const Eigen::Vector3d &position,
                                                  double speedCmPerS)
{
    std::optional<hlMotion> ended;
    if (!current_.inProgress()) {
        if (speedCmPerS > params_.startSpeedCmPerS) {
            if (!rising_) {
                rising_ = true;
                riseMs_ = tMs;
                chooseStart(tMs, position);
            }
            if (tMs - riseMs_ >= params_.minStartMs) {
                // A damped speed over the threshold with the points held
                // still is the lag of the last movement, not a new one.
                if (!heldStill(startMs_, startPoint_, tMs, position)) {
                    current_.init(startMs_, startPoint_, tMs, position);
                    recent_.clear();
                }
                rising_ = false;
            }
        } else {
            rising_ = false;
        }
    } else {
        current_.update(tMs, position);
        recent_.push_back({tMs, position, speedCmPerS});
        while (recent_.front().tMs <= tMs - params_.minPauseMs ||
               static_cast<int>(recent_.size()) > params_.historyLength)
            recent_.pop_front();
        if (tMs - current_.startMs() >= params_.minPauseMs) {
            double meanSpeed = 0.0;
            for (const Recent &frame : recent_)
                meanSpeed += frame.speedCmPerS;
            meanSpeed /= static_cast<double>(recent_.size());
            if (meanSpeed < params_.endSpeedCmPerS || heldStill()) {
                const Recent *end = &recent_.back();
                for (const Recent &frame : recent_) {
                    if (frame.speedCmPerS < params_.endSpeedCmPerS) {
                        end = &frame;
                        break;
                    }
                }
                current_.finish(end->tMs, end->position);
                last_ = current_;
                ended = last_;
                current_.reset();
                recent_.clear();
            }
        }
    }
    rememberBefore(tMs, position, speedCmPerS);
    lastMs_ = tMs;
    lastPosition_ = position;
    hasLast_ = true;
    return ended;
}

void hlMotionSegmenter::rememberBefore(double tMs, const Eigen::Vector3d &position, double speedCmPerS)
{
    if (current_.inProgress()) {
        before_.clear();
        return;
    }
    before_.push_back({tMs, position, speedCmPerS});
    while (before_.front().tMs < tMs - params_.startLeadMs)
        before_.pop_front();
}

void hlMotionSegmenter::chooseStart(double riseMs, const Eigen::Vector3d &risePoint)
{
    startMs_ = riseMs;
    startPoint_ = risePoint;
    // before_ holds this track's frames before the rise, within startLeadMs.
    const auto within = [&](const Recent &frame) { return riseMs - frame.tMs <= params_.startLeadMs; };
    if (before_.empty() || !hasLast_ || !within(before_.back()))
        return;
    auto start = before_.rbegin(); // the frame before the rise
    if (params_.startAtSpeedMinimum) {
        // Back while the speed falls: a still hand's noise stops it at its
        // last dip, a stroke's onset at the rest before it; over equal
        // speeds (a hand at rest read 0) the latest frame is the start.
        for (auto earlier = std::next(start);
             earlier != before_.rend() && within(*earlier) && earlier->speedCmPerS < start->speedCmPerS; ++earlier)
            start = earlier;
    }
    startMs_ = start->tMs;
    startPoint_ = start->position;
}

bool hlMotionSegmenter::heldStill() const
{
    if (recent_.size() < 2 || recent_.back().tMs - recent_.front().tMs < params_.minPauseMs / 2.0)
        return false;
    const Eigen::Vector3d weight(1.0, 1.0, params_.depthWeight);
    Eigen::Vector3d low = recent_.front().position.cwiseProduct(weight), high = low;
    for (const Recent &frame : recent_) {
        const Eigen::Vector3d point = frame.position.cwiseProduct(weight);
        low = low.cwiseMin(point);
        high = high.cwiseMax(point);
    }
    return withinStillExtent((high - low).norm(), recent_.back().tMs - recent_.front().tMs);
}

bool hlMotionSegmenter::heldStill(double fromMs, const Eigen::Vector3d &from, double tMs,
                                  const Eigen::Vector3d &point) const
{
    const Eigen::Vector3d weight(1.0, 1.0, params_.depthWeight);
    return withinStillExtent((point - from).cwiseProduct(weight).norm(), tMs - fromMs);
}

bool hlMotionSegmenter::withinStillExtent(double extentCm, double spanMs) const
{
    // The bound is for the whole window: over a shorter span (the first
    // frames of a movement, a tracker missing every other frame) it shrinks
    // in proportion, or a stroke's slow start would read as still.
    return params_.stillExtentCm > 0.0 && spanMs > 0.0 &&
           extentCm <= params_.stillExtentCm * std::min(spanMs, params_.minPauseMs) / params_.minPauseMs;
}

std::optional<hlMotion> hlMotionSegmenter::interrupt()
{
    rising_ = false;
    recent_.clear();
    before_.clear();
    hasLast_ = false; // the next point starts a new track
    if (!current_.inProgress())
        return std::nullopt;
    current_.finish(lastMs_, lastPosition_);
    last_ = current_;
    current_.reset();
    return last_;
}
