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

#include <optional>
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
    /// Labels of hands found afresh follow continuity when it is clear: a
    /// hand last seen less than handMemoryMs ago [ms] predicts where it is
    /// now (its last position moved by its last velocity over at most
    /// handPredictMs [ms]); with both hands remembered, a hand found within
    /// handContinuityCm [cm] of the other hand's prediction and at least
    /// that much farther from its own takes the other's label (crossed
    /// hands are searched for on the wrong sides), and two hands found
    /// together take the labels that fit the predictions better by that
    /// margin. Otherwise the side of the head decides. handMemoryMs 0: sides only.
    /// handPredictMs 0 (the default): the last position alone. A hand's
    /// last velocity before it was lost is what it was lost for (hidden
    /// behind the body, read 12-23 cm off): walking realLens at seed 4
    /// extrapolated it over 200 ms, both hands found together took each
    /// other's labels by it, a 1400 ms swap; 300 ms and 0 give the same
    /// cells in every other row at seeds 1-5 (docs/CHANGES.md "What
    /// changed" 69).
    double handMemoryMs = 300.0;
    double handPredictMs = 0.0;
    double handContinuityCm = 15.0;
    /// A hand found alone is relabelled by its side only when it lies more
    /// than this [cm] on the other hand's side of the head's centre (one
    /// found at the midline, e.g. beside the chin, keeps its label).
    double handSideMarginCm = 5.0;
    /// A hand found alone while the other is lost, both last seen before the
    /// head was lost, which clear continuity did not name, takes the
    /// other's label when both were seen less than handLoneMemoryMs [ms]
    /// ago and the other's last place is nearer it, across the image (x, y),
    /// than its own by at least handContinuityCm. The head lost while a
    /// hand rises before the face drops both hands (no hands without a
    /// head) for longer than handMemoryMs; found again, the crossed hand
    /// lies on the other hand's side, where its own search box does not
    /// reach (crossing jpeg at seed 2, realLens at seed 3). Across the
    /// image: a hand measured before the face reads the face's depth.
    /// handLoneMemoryMs 0: off, the default since the covered head is held
    /// (hlModuleParams::headCoverSkinPct): those rows keep their labels
    /// without it, and the hands dropped with the head may pass each other
    /// before the face meanwhile (crossing realLens at seed 4: the head's
    /// track slid onto the crossed left hand and was lost, the right hand
    /// came down from the face to where the left one had been seen 667 ms
    /// before, 10 cm from it, and took its label: a 3533 ms swap).
    double handLoneMemoryMs = 0.0;
    /// A hand missed while its tracked place lay within handHiddenBehindCm
    /// [cm] of the other hand's measurement, across the image (x, y), and
    /// within handHiddenBeforeFaceCm [cm] of the head's centre, hid behind
    /// that hand before the face: from there on the other track holds both
    /// hands, and either may come out under its label. Found afresh beside
    /// it (before it is measured otherwise), the hidden hand is named by the
    /// sides of the head when it lies more than handSideMarginCm on the
    /// other hand's side and the tracked one not as far on its own
    /// (crossing weakTexture at seed 2: the right hand's track slid onto
    /// the left hand hidden behind it before the face, the left one was
    /// found at the right hand's rest, a 3933 ms swap). Only before the
    /// face: hands crossed at the chest pass on to the other side (hidden
    /// there 35-47 cm from the head's centre in crossing, whose hands meet
    /// before the face 8-12 cm from it). handHiddenBehindCm 0: off (the
    /// found hand takes the label the tracked one leaves).
    double handHiddenBehindCm = 10.0;
    double handHiddenBeforeFaceCm = 20.0;
    /// The hidden hand found afresh beside the tracked one takes the other
    /// label when it lies at least handHiddenContinuityCm [cm] nearer the
    /// tracked hand's prediction (its last measurement moved on by its
    /// velocity) than the tracked hand's own measurement does: the track
    /// that holds both hands may jump onto the hidden one as they part,
    /// against its velocity, and the hand it left is where it was heading
    /// (crossing tilt at seed 5: the right hand's track jumped 15 px up onto
    /// the left hand while the right one moved down, found by the left
    /// label's search 7 cm from the right track's prediction, 4.6 cm on the
    /// right of the head; a 3933 ms swap). Otherwise the head's sides
    /// decide as above. handHiddenContinuityCm 0: the sides alone.
    double handHiddenContinuityCm = 15.0;
    /// A hand missed this frame whose track reached the blob the other
    /// label measured (its refused place within handHiddenBehindCm [cm] of
    /// that measurement, across the image), away from the face (farther
    /// than handHiddenBeforeFaceCm from the head's centre: before it the
    /// hidden hand's rules name them), takes that measurement, and the
    /// other label the miss, when the blob lies within handContinuityCm of
    /// where the missed hand was heading (its last measurement moved on by
    /// its velocity) and at least handReclaimCm [cm] nearer it than where
    /// the other label's hand was heading, across the image; a label with
    /// no memory within handMemoryMs is nowhere.
    /// Both labels' tracks or searches may reach one blob: the first
    /// decided keeps it, and continuity then keeps the wrong labels
    /// (crossing motionBlur at seeds 4, 8 and 9: the left hand's track,
    /// refused twice by motion blur's depth, lost the crossing left hand to
    /// the right label's search or its track jumping 40 px off its
    /// prediction, and the right hand was then found as the left; swaps of
    /// 1267-1333 ms). handReclaimCm 0: off (the first decided keeps it).
    double handReclaimCm = 15.0;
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
    /// tl_HL_InvertHands), with what each remembers of its hand; RETURN 0.
    /// update() relabels hands found afresh by continuity or by their sides
    /// of the head (hlParams::handMemoryMs); all exchanges are counted by
    /// handSwaps().
    int invertHands();
    int handSwaps() const { return handSwaps_; }

private:
    /// Where a hand was last seen (Ok) and how it moved then.
    struct HandMemory {
        bool valid = false;
        double tMs = 0.0;
        Eigen::Vector3d at = Eigen::Vector3d::Zero(), velocity = Eigen::Vector3d::Zero();
        // The undamped measurement, and its move since the measurement
        // before when that was the frame before [cm/s] (zero otherwise).
        Eigen::Vector3d seen = Eigen::Vector3d::Zero(), seenVelocity = Eigen::Vector3d::Zero();
    };
    void assignSides(double tMs);
    void rememberHands();
    /// Marks the hands missed this frame on the other's place; `wasPresent`
    /// before the frame's update (right, left).
    void noteHiddenHands(const bool wasPresent[2]);
    /// Gives the measurement of one label to the other when the other's
    /// track reached it and it continues that hand (hlParams::handReclaimCm);
    /// `foundBlob`: whose track found a blob this frame (right, left).
    /// RETURN whether the labels were exchanged.
    bool reclaimTakenHand(const bool wasPresent[2], const bool foundBlob[2], double tMs);
    /// Where the remembered hand was heading at tMs (its last measurement
    /// moved on by its velocity), if remembered within handMemoryMs.
    std::optional<Eigen::Vector3d> heading(const HandMemory &memory, double tMs) const;
    /// Whether the hand found afresh beside the tracked `other` lies on
    /// the sides of the head of swapped labels (the right one if `right`).
    bool onSwappedSides(const hlObject &found, const hlObject &other, bool right) const;
    /// A hidden hand `found` afresh lies at the prediction of the tracked
    /// `other` (whose memory `others` is from the frame before), which its
    /// own measurement left (hlParams::handHiddenContinuityCm).
    bool atOthersPrediction(const hlObject &found, const hlObject &other, const HandMemory &others, bool right,
                            double tMs) const;
    /// The memory's predicted position at tMs, if recent enough.
    std::optional<Eigen::Vector3d> predicted(const HandMemory &memory, double tMs) const;
    /// Whether a hand found alone (the right one if `right`), both hands
    /// dropped with the head, lies clearly nearer the other hand's last
    /// place than its own (hlParams::handLoneMemoryMs).
    bool nearerOthersLastPlace(const Eigen::Vector3d &found, bool right, double tMs) const;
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
    HandMemory rightMemory_, leftMemory_;
    /// Whether the right (0) and left (1) hands were last missed hidden
    /// behind the other one (hlParams::handHiddenBehindCm).
    bool hiddenBehind_[2] = {false, false};
    /// The last frame's time [ms] without a head (no hands are searched for then).
    double headLostMs_ = -1e300;
};

#endif // HMLIB_HLHUMAN_H
