/// @file hlHuman.h - the person: head and two hands, pose, activity and timer, updated once per frame.
#ifndef HMLIB_HLHUMAN_H
#define HMLIB_HLHUMAN_H

#include "hlActivity.h"
#include "hlAdvisor.h"
#include "hlObject.h"
#include "hlPose.h"
#include "hlTimer.h"
#include "hlTrackerBackend.h"
#include "hlTypes.h"

#include <string_view>
#include <vector>

/// Every setting of hmLib, the seed's constants as defaults.
struct hlParams {
    hlTimerParams timer;
    hlMotionParams motion;
    hlObjectParams object;
    hlPoseParams pose;
    hlActivityParams activity;
    /// Waits between failed searches [ms] (override hlObjectParams::
    /// relocateDelayMs). 0: search every frame. The seed waited
    /// (TL_LOCATE_HEAD_DELAY 1000, TL_LOCATE_HAND_DELAY 2000) to save time,
    /// but that loses whole strokes: on the rendered strokes scene the right
    /// hand was found in 39 of 90 frames with them, 53 with a quarter of
    /// them, 72 searching every frame. bench_human measures both.
    double locateHeadDelayMs = 0.0;
    double locateHandDelayMs = 0.0;
};

/// A movement that ended in a frame, with the part that made it.
struct hlMotionEvent {
    tlObjectType object;
    hlMotion motion;
};

/// The JSON names of the parts: "head", "right_hand", "left_hand" ("object" otherwise).
std::string_view hlObjectName(tlObjectType type);

/// The human model (the seed's hlHuman): call init() once, then, for every
/// frame, give the tracker its images and call update(t).
class hlHuman {
public:
    /// `backend` is not owned and must outlive the human.
    explicit hlHuman(hlTrackerBackend &backend, const hlParams &params = {});

    /// Resets the timer, the objects (tracker objects from the backend), the
    /// pose and the activity. RETURN 0.
    int init();

    /// One frame at `tMs` (the frame's timestamp, non-decreasing): locate
    /// or track the head, then the hands (never without a head), integrate
    /// the objects' dynamics and movements, the pose and the activity.
    /// RETURN 0, or the backend's negative tlError (the frame is then
    /// abandoned where it failed).
    int update(double tMs);

    /// Init until the head is first found; Lost without a head; Ok with the
    /// head and both hands found in this frame; Occluded otherwise.
    hlStatus status() const { return status_; }
    const hlObject &head() const { return head_; }
    const hlObject &rightHand() const { return rightHand_; }
    const hlObject &leftHand() const { return leftHand_; }
    hlObject &head() { return head_; }
    hlObject &rightHand() { return rightHand_; }
    hlObject &leftHand() { return leftHand_; }
    /// The object of `type` (head for anything but the two hands).
    const hlObject &object(tlObjectType type) const;
    const hlPose &pose() const { return pose_; }
    const hlActivity &activity() const { return activity_; }
    const hlTimer &timer() const { return timer_; }
    const hlParams &params() const { return params_; }

    /// Movements that ended in the last update (CONTRACTS.md `events`).
    const std::vector<hlMotionEvent> &events() const { return events_; }

    /// What the output advisor needs, `talking` from outside the tracker.
    hlPersonState personState(bool talking = false) const;

    /// Exchanges the right and left hands' labels (the seed's
    /// tl_HL_InvertHands); RETURN 0. Done by update() when hands are found
    /// on the wrong sides of the head; counted by handSwaps().
    int invertHands();
    int handSwaps() const { return handSwaps_; }

private:
    void assignSides();
    void updateStatus();

    hlTrackerBackend &backend_;
    hlParams params_;
    hlStatus status_ = hlStatus::Init;
    hlTimer timer_;
    hlObject head_, rightHand_, leftHand_;
    hlPose pose_;
    hlActivity activity_;
    std::vector<hlMotionEvent> events_;
    int handSwaps_ = 0;
};

#endif // HMLIB_HLHUMAN_H
