/// @file hlMotion.h - one movement of a tracked part (linear model, Kalman-filtered angles, periodicity) and its segmenter.
#ifndef HMLIB_HLMOTION_H
#define HMLIB_HLMOTION_H

#include <Eigen/Core>

#include <deque>
#include <optional>

/// The seed's hlMotion constants as defaults, plus the segmentation and
/// periodicity settings the seed never had. Speeds in cm/s, lengths in cm,
/// durations in ms, angles in degrees.
struct hlMotionParams {
    /// Segmentation with hysteresis. The seed's HL_OBJECT_VELOCITY_THRESHOLD
    /// was 15 cm per iteration at about 12 Hz; now a speed. 20 cm/s to start
    /// sits above the speed noise of a 1 cm-noisy still hand (about 10 cm/s
    /// after hlObject's damping) and well below a deliberate stroke (40-80 cm/s);
    /// tuned on the scripted figure 4.13 trajectory (tests/hmlib/test_motion.cpp).
    double startSpeedCmPerS = 20.0;
    double endSpeedCmPerS = 15.0;
    /// The speed must stay over the start threshold this long to open a movement.
    double minStartMs = 100.0;
    /// A movement's start is the frame before the first one over the start
    /// threshold, if that frame is at most this much earlier (0: the first
    /// frame over it). The damped speed lags the hand by a frame or more:
    /// the frame before is nearer where the hand set off. 300, as
    /// hlObjectParams::lossHoldMs: over a brief loss the track holds, the
    /// first speed after it is measured from the last frame seen, and the
    /// hand set off from there (strokes secondPerson: lost for two frames
    /// as it set off, the first stroke started 200 ms late at 100 and was
    /// not matched). After a longer loss there is no frame before.
    double startLeadMs = 300.0;
    /// ... and from that frame back to the last minimum of the speed before
    /// it, within startLeadMs of the first frame over the threshold and on
    /// the same track (false: that frame alone). A stroke sets off from
    /// rest; the speed leaves its minimum where the hand does, and the
    /// damped speed crosses 20 cm/s one to three frames later (strokes
    /// clean, seed 5: the hand at rest from 3.00 s, the third stroke set
    /// off at 3.13 s, the speed 2.0, 2.1, 2.3, 2.7, 14.4 cm/s, over the
    /// threshold at 3.33 s: the start read 3.27 s, the movement lost at
    /// 3.53 s overlapped the stroke by 267 of its 800 ms, unmatched). A
    /// hand found afresh reads 0 cm/s at its first fix: the track's first
    /// frame is the start when the speed rises from it (the first stroke,
    /// the hand first found at 0.87 s already moving).
    bool startAtSpeedMinimum = true;
    /// ... and its mean over the last minPauseMs under the end threshold to
    /// close it: longer than the speed dip at the turn of a 2 Hz wave
    /// (< 100 ms), shorter than the half-second pauses of figure 4.13. The
    /// mean, not every frame: single noisy frames of a resting hand reach
    /// 20 cm/s, a 250 ms mean stays near 10.
    double minPauseMs = 250.0;
    /// ... or its measured points over the last minPauseMs (at least half
    /// of it) within this extent [cm] of each other, in the image plane with
    /// depth weighed by depthWeight, in proportion to their span (0: off);
    /// a rise of the damped speed with the points held so does not start
    /// one. The damped speed lags a hand that stops: with the tracker
    /// missing every other frame, the damping carried a stroke's speed into
    /// the pause (strokes jpeg, seed 2: the hand found at one point for
    /// 500 ms read 15-36 cm/s, two strokes merged), and a still hand's
    /// depth jitter of 2-5 cm a frame kept it over 15 cm/s (strokes hard,
    /// seed 3: the S never ended before the scene did). 3 cm per 250 ms is
    /// 12 cm/s, under the end threshold; a still hand's points span about
    /// 2 cm in 250 ms.
    double stillExtentCm = 3.0;

    /// Linearity check (HL_MOTION_MAX_OFF_ANGLE, _MAX_OFF_COUNT, _MIN_ITERATION).
    double maxOffAngleDeg = 15.0;
    int maxOffCount = 3;
    int minIteration = 10;
    /// The direction checked at each point is the local direction of travel,
    /// from the latest earlier point at least this far back to the current one:
    /// with 1 cm position noise its angle noise is about 5 degrees, against
    /// about 30 degrees for the frame-to-frame increment, and an S of 10 cm
    /// bend over 65 cm still turns it by 35 degrees.
    double localBaselineCm = 15.0;
    /// A projection (XY, XZ, YZ) whose in-plane length is under this is
    /// neither filtered nor checked: its angle is noise (a horizontal stroke
    /// has no ayz).
    double minProjectedCm = 4.0;
    /// The check needs more: a projection of the local direction shorter
    /// than this is skipped (1 cm noise over 10 cm is 8 degrees of angle
    /// noise; over the 4 cm of a steep stroke's minor plane it would be 20).
    double minCheckedProjectionCm = 10.0;
    /// The local check weighs depth by this (x and y by 1): depth from
    /// disparity is the noisy axis. Measured on the rendered strokes
    /// (hot_eval, 13 variants, the tracked hand against the truth): 90 % of
    /// the x, y errors within about 3 cm, of the depth errors within 12 cm
    /// (steps where the hand's disparity locks onto the chest): 0.25, taken
    /// a little under (at 0.25, 2 of the 20 draws of the depth-step test of
    /// tests/hmlib/test_motion.cpp call a straight stroke curved).
    double depthWeight = 0.2;
    /// Bend test when a movement ends (after the local check above, which
    /// needs minIteration points and misses a curve seen over fewer, such as
    /// an S whose start the tracker lost): the movement is non-linear if the
    /// second-largest distance of its kept points from the chord, start to
    /// end, in the image plane (XY) exceeds maxBendCm. XY only: depth from
    /// disparity is the noisy axis (steps of 12 cm on the rendered strokes).
    /// The second largest: one frame of a hand found on something else must
    /// not bend a straight stroke. Measured on the rendered strokes (hot_eval,
    /// 13 variants): straight strokes at most 4.0 cm (3.3 but one), S-curves
    /// at least 6.3 cm (the S bends 5 cm each side of its chord).
    double maxBendCm = 5.0;
    /// Fewer kept points than this are not bend-tested.
    int minBendPoints = 6;

    /// Constant scalar Kalman filter per angle (HL_MOTION_A**_P, _Q, _R).
    double axyP = 0.1, axzP = 0.1, ayzP = 0.1;
    double axyQ = 0.2, axzQ = 0.1, ayzQ = 0.1;
    double axyR = 0.3, axzR = 0.2, ayzR = 0.2;

    /// Periodic movements: a leg ends at a turning point once the object has
    /// come back `reversalCm` from the farthest point of the leg in a direction
    /// within 60 degrees of opposite (cosine under `reversalCos`); after
    /// `minPeriodicLegs` legs of comparable length (ratio under `maxLegRatio`)
    /// the movement is periodic.
    double reversalCm = 5.0;
    double reversalCos = -0.5;
    int minPeriodicLegs = 3;
    double maxLegRatio = 2.0;

    /// Points kept for the local direction (bounded memory whatever the
    /// length of a movement).
    int historyLength = 64;
};

/// Constant scalar Kalman filter of one projection angle [deg], wrap-aware.
struct hlAngleFilter {
    double estimate = 0.0;  ///< s: a posteriori estimate [deg]
    double P = 0.0;         ///< a posteriori error covariance
    double Q = 0.0, R = 0.0;///< process and measurement covariances
    double P0 = 0.0;        ///< initial covariance
    bool valid = false;     ///< false until the first measurement
    int offCounter = 0;     ///< consecutive checked points off the estimate

    void init(double initialP, double processQ, double measurementR);
    /// Filters one measurement [deg]; the innovation is wrapped into (-180, 180].
    void update(double measurementDeg);
};

enum class hlMotionState { Reset, InProgress, Finished };

/// One movement: start, last and end points and times, the three projection
/// angles (CONTRACTS.md section 3), linearity and periodicity.
///
/// Angles: while in progress, the Kalman estimates of the direction from the
/// start point to the current point. Once finished, those of the fitted line
/// (CONTRACTS.md section 3): for a linear movement, the least-squares line
/// through all its points, oriented from start to end (1 cm of noise on the
/// two end points alone would move a 30 cm stroke's angles by 3 degrees);
/// for a non-linear one, m = end - start; for a periodic one, the
/// oscillation axis. Each angle is in (-180, 180].
class hlMotion {
public:
    explicit hlMotion(const hlMotionParams &params = {});

    /// Starts a movement at `start` (time `startMs`), then feeds `current`.
    void init(double startMs, const Eigen::Vector3d &start, double tMs,
              const Eigen::Vector3d &current);
    /// Feeds the next point of the movement.
    void update(double tMs, const Eigen::Vector3d &point);
    /// Ends the movement at `end` (time `endMs`); angles become those of end - start.
    void finish(double endMs, const Eigen::Vector3d &end);
    /// Back to the Reset state (no data).
    void reset();
    /// The seed's verb: a copy of this movement's data into `dest`.
    void copyTo(hlMotion &dest) const { dest = *this; }

    hlMotionState state() const { return state_; }
    bool inProgress() const { return state_ == hlMotionState::InProgress; }
    bool linear() const { return linear_; }
    bool periodic() const { return periodic_; }
    int iteration() const { return iteration_; }

    double startMs() const { return startMs_; }
    double lastMs() const { return lastMs_; }
    double endMs() const { return endMs_; }
    const Eigen::Vector3d &startPoint() const { return startPoint_; }
    const Eigen::Vector3d &lastPoint() const { return lastPoint_; }
    const Eigen::Vector3d &endPoint() const { return endPoint_; }

    /// Projection angles [deg] (see the class comment).
    double axy() const { return axy_; }
    double axz() const { return axz_; }
    double ayz() const { return ayz_; }
    /// In-plane length of end - start (last - start while in progress) [cm]:
    /// an angle whose projection is under params.minProjectedCm is noise.
    double projectedLengthXY() const;
    double projectedLengthXZ() const;
    double projectedLengthYZ() const;

    /// Periodic movements: mean duration of one full cycle [ms], mean
    /// length of one leg (one way) [cm], completed legs.
    double periodMs() const { return periodMs_; }
    double extentCm() const { return extentCm_; }
    int legCount() const { return legCount_; }

private:
    void filterAngles(const Eigen::Vector3d &point);
    void checkLinearity(const Eigen::Vector3d &point);
    void trackLegs(double tMs, const Eigen::Vector3d &point);
    void setAnglesFromChord(const Eigen::Vector3d &chord);
    void accumulate(const Eigen::Vector3d &point);
    /// Direction of the least-squares line through the points, oriented along `sense`.
    Eigen::Vector3d fittedDirection(const Eigen::Vector3d &sense) const;
    /// The bend test of hlMotionParams::maxBendCm on the kept points.
    bool bentInImagePlane() const;

    hlMotionParams params_;
    hlMotionState state_ = hlMotionState::Reset;
    bool linear_ = true;
    bool periodic_ = false;
    int iteration_ = 0;
    double startMs_ = 0.0, lastMs_ = 0.0, endMs_ = 0.0;
    Eigen::Vector3d startPoint_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d lastPoint_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d endPoint_ = Eigen::Vector3d::Zero();
    double axy_ = 0.0, axz_ = 0.0, ayz_ = 0.0;
    hlAngleFilter kaxy_, kaxz_, kayz_;
    std::deque<Eigen::Vector3d> history_;
    Eigen::Vector3d axisSum_ = Eigen::Vector3d::Zero(); ///< legs summed along one sense
    // running sums of the points for the line fit (constant memory)
    double pointCount_ = 0.0;
    Eigen::Vector3d pointSum_ = Eigen::Vector3d::Zero();
    Eigen::Matrix3d pointScatter_ = Eigen::Matrix3d::Zero();

    // periodicity: the current leg and its farthest point
    Eigen::Vector3d legStart_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d legFar_ = Eigen::Vector3d::Zero();
    double legStartMs_ = 0.0, legFarMs_ = 0.0;
    int legCount_ = 0;          ///< legs closed by a turning point
    double legLengthSum_ = 0.0; ///< over the legs after the first (full legs)
    double legMin_ = 0.0, legMax_ = 0.0;
    double firstTurnMs_ = 0.0, lastTurnMs_ = 0.0;
    double periodMs_ = 0.0, extentCm_ = 0.0;
};

/// Velocity-based segmentation of one object's trajectory into movements
/// (CONTRACTS.md section 3): a movement starts when the speed has stayed over
/// startSpeedCmPerS for minStartMs (its start is the point before the first
/// one over the threshold, or the speed's last minimum before it, see
/// startLeadMs and startAtSpeedMinimum) and ends when its mean over the last minPauseMs has fallen
/// under endSpeedCmPerS or its points held within stillExtentCm (its end is
/// the first point of that window under the threshold).
class hlMotionSegmenter {
public:
    explicit hlMotionSegmenter(const hlMotionParams &params = {});

    /// Feeds the object's position [cm] and speed [cm/s] at `tMs`.
    /// RETURN the movement that ended at this frame, if any.
    std::optional<hlMotion> update(double tMs, const Eigen::Vector3d &position,
                                   double speedCmPerS);
    /// Ends a movement in progress at the last point (the object was lost).
    /// RETURN it, if there was one.
    std::optional<hlMotion> interrupt();
    void reset();

    bool inMotion() const { return current_.inProgress(); }
    /// The movement under way (state InProgress), or the Reset one.
    const hlMotion &current() const { return current_; }
    /// The last finished movement (state Reset before the first one ends).
    const hlMotion &last() const { return last_; }
    const hlMotionParams &params() const { return params_; }

private:
    /// True when the points of the last minPauseMs (at least half of it)
    /// lie within hlMotionParams::stillExtentCm of each other, in
    /// proportion to their span.
    bool heldStill() const;
    /// True when `point` at `tMs` lies within that extent of `from` at
    /// `fromMs`: a rise of the damped speed with the points held still.
    bool heldStill(double fromMs, const Eigen::Vector3d &from, double tMs, const Eigen::Vector3d &point) const;
    bool withinStillExtent(double extentCm, double spanMs) const;

    hlMotionParams params_;
    hlMotion current_;
    hlMotion last_;
    // candidate start (speed over the threshold, not yet long enough)
    bool rising_ = false;
    double riseMs_ = 0.0;
    double startMs_ = 0.0; // the movement's start: the rise, or the frame before
    Eigen::Vector3d startPoint_ = Eigen::Vector3d::Zero();
    // the frames of the last minPauseMs of a movement, for its end
    struct Recent {
        double tMs;
        Eigen::Vector3d position;
        double speedCmPerS;
    };
    std::deque<Recent> recent_;
    // the frames of the last startLeadMs before a movement, on this track
    std::deque<Recent> before_;
    /// The movement's start for a rise at `riseMs`: the frame before it
    /// or, with startAtSpeedMinimum, the last minimum of the speed.
    void chooseStart(double riseMs, const Eigen::Vector3d &risePoint);
    /// Keeps this frame in before_ while no movement is under way.
    void rememberBefore(double tMs, const Eigen::Vector3d &position, double speedCmPerS);
    bool hasLast_ = false; // lastMs_, lastPosition_ are of this track (none since a loss)
    double lastMs_ = 0.0;
    Eigen::Vector3d lastPosition_ = Eigen::Vector3d::Zero();
};

#endif // HMLIB_HLMOTION_H
