/// @file module_track_hand.cpp - hmLib's tracking of a hand: tlTrackStdObject, then the rules that turn a result into a miss (furniture, the face, the other hand, a hand's speed).
#include "module_rules.h"

#include <hmlib/hlHuman.h>

#include <tracklib/tlCalib.h>
#include <tracklib/tlFilter.h>
#include <tracklib/tlTrack.h>
#include <tracklib/tlUtility.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace hlmodule;

namespace {

// A hand tracked onto furniture: the skin pixels at the blob's depth (+-
// kExcludedDispPx) fill at least kSurfaceMinFillPct % of a window
// kSurfaceWindowHands hands wide around it. A hand with its bare forearm
// fills under 40 % of a 20 x 20 cm window; the inside of a cabinet front
// or a door fills it.
constexpr double kSurfaceWindowHands = 4.0;
constexpr double kSurfaceMinFillPct = 75.0;
// How often a tracked hand is checked for furniture [ms]: every third
// frame at 15 Hz; a hand that slid onto a cabinet is dropped within it.
constexpr double kSurfaceCheckMs = 200.0;

bool onLargeSurface(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
                    const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    const double widthPx = kSurfaceWindowHands * tlScaleWorld2Image(&geometry, p.handWidthCm, found.id);
    const double heightPx = kSurfaceWindowHands * tlScaleWorld2Image(&geometry, p.handHeightCm, found.id);
    const tlWindow window = centredWindow(found.ix, found.iy, widthPx, heightPx, geometry.width, geometry.height);
    // Clipped by the image's edge to under half: too little to judge.
    if (window.width * window.height < 0.5 * widthPx * heightPx)
        return false;
    tlImage colour;
    tlImage plane = maskView(state.plane, geometry.width, geometry.height);
    tlDispImage disp;
    if (!skinAndDisparity(tracker, state, window, object.color, geometry, colour, disp))
        return false;
    const double needed = kSurfaceMinFillPct * window.width * window.height / 100.0;
    if (tlExtractPlane(&disp, &colour, found.id - kExcludedDispPx, found.id + kExcludedDispPx, &window, &plane) >= needed)
        return true;
    // The blob's depth may be an alias of the surface's: inside a
    // skin-coloured cabinet's wood grain the tracked range (2 px around a
    // hand's) holds mismatches of the cabinet 6 px behind (typing
    // skinFurniture: the left hand tracked onto the cabinet at 22.2 px, the
    // cabinet at 16.6). The surface's own depth is the median full-range
    // disparity of the skin under the blob.
    const tlWindow core = centredWindow(found.ix, found.iy, std::max(2.0, object.sizePx[0]),
                                        std::max(2.0, object.sizePx[1]), geometry.width, geometry.height);
    double surfaceDisp = 0.0;
    if (!skinDisparityAt(disp, colour, core, 0.5, state.handDepths, surfaceDisp))
        return false;
    return std::abs(surfaceDisp - found.id) > kExcludedDispPx &&
           tlExtractPlane(&disp, &colour, surfaceDisp - kExcludedDispPx, surfaceDisp + kExcludedDispPx, &window,
                          &plane) >= needed;
}

// The distance [cm] from `from` to `to`, their depth difference less the
// depth `slackPx` of disparity spans at `to` (a far hand's depth scatters
// by that much from frame to frame; its image position does not).
double movedCm(const tlRectified &geometry, double slackPx, const tlPoint &from, const tlPoint &to)
{
    const double dx = to.wx - from.wx, dy = to.wy - from.wy;
    double dz = std::abs(to.wz - from.wz);
    if (slackPx > 0.0 && to.id > slackPx)
        dz = std::max(0.0, dz - (geometry.focalPx * geometry.baselineCm / (to.id - slackPx) -
                                 geometry.focalPx * geometry.baselineCm / to.id));
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// A hand passing in front of the face is tracked within +-trackDispRange of
// its predicted disparity, which reaches the face's when the hand is a few
// px in front of it; the face, the larger blob, then wins the histogram and
// the hand would be rejected as sitting on the face, and lost (crossing: the
// right hand lost in front of the chin, the left hand taking its place).
// Such a result is tracked again in a small window around the prediction
// (margin handOverFaceWinCm instead of handTrackWinXCm), without its depth
// velocity, when the hand's last disparity lies at least
// handOverFaceMinGapPx nearer than the head's; the new result is kept when
// it is still at least half that gap in front of the face.
void retrackBeforeFace(tlTracker *tracker, const hlModuleParams &p, const tlPoint &head, const tlObject &before,
                       tlObject *object, tlPoint *location)
{
    if (p.handOverFaceWinCm <= 0.0 || distanceCm(*location, head) >= p.minSeparationCm ||
        before.location.id - head.id < p.handOverFaceMinGapPx)
        return;
    tlObject retry = before;
    retry.velocity[2] = 0.0;
    // Kept only still in front of the face: a blob at the face's depth
    // beside it is the arm or the shirt (strokes: the S-curve's hand
    // replaced by a blob 0.8 px in front of the face, 20 cm behind the hand).
    auto track = [&](tlPoint *at, tlObject *again) {
        return tlTrackStdObject(tracker, at, again) == TL_OK && distanceCm(*at, head) >= p.minSeparationCm &&
               at->id - head.id >= p.handOverFaceMinGapPx / 2.0;
    };
    trackAgainInWindow(retry, std::min(before.trackWinExtraCm, p.handOverFaceWinCm), *location, track, object,
                       location);
}

// Whether a tracked hand jumped onto the other hand
// (hlModuleParams::handJumpOntoOtherCm): the other hand's search (index
// `otherIndex`) found it last frame beside this hand's track and it was
// refused as on this hand; this frame's result lies within minSeparationCm
// of that place, in the image, and farther than handJumpOntoOtherCm from
// this hand's own prediction. The tracking window holds both hands where
// they meet, and the other hand's blob won it (crossing tilt, seed 2: the
// left hand seen 9.9 cm from the right hand's track, then the right hand's
// track 14.5 cm off its prediction, against its velocity, onto the left
// hand, whose search then took the right one: a 3933 ms swap).
bool jumpedOntoOther(const hlModule::State &state, tlTracker *tracker, const tlObject &before, const tlPoint &location,
                     int otherIndex, const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    const double seenMs = state.seenOnOtherMs[otherIndex];
    if (p.handJumpOntoOtherCm <= 0.0 || before.status != TL_OK || seenMs < 0.0 || seenMs != before.timeMs)
        return false;
    const tlPoint &seen = state.seenOnOther[otherIndex];
    if (imageSeparationCm(geometry, location, seen) >= p.minSeparationCm)
        return false;
    double predicted[3];
    tlTrackPredict(&before, tlTrackerTime(tracker), predicted);
    const double offCm =
        tlScaleImage2World(&geometry, std::hypot(location.ix - predicted[0], location.iy - predicted[1]), location.id);
    traceLine(state, "track %s: %.1f cm from where the other hand was seen, %.1f cm off its prediction",
              partName(before), imageSeparationCm(geometry, location, seen), offCm);
    return offCm > p.handJumpOntoOtherCm;
}

// Whether a tracked hand whose blob lies on the other hand's blob is on
// that hand: not when its end (`location`, its measured point) and the
// other hand's lie crossed, each more than handOnOtherCrossedCm on the
// other hand's side of the head's centre. Crossed before the body, each
// forearm runs across it from its own shoulder, and with bare forearms
// trackLib's blobs may lie on the forearms where they pass each other
// while the ends found are the hands, far apart (crossing hard, seed 5:
// the right hand's blob on its forearm 30 px from its end, the ends 27-33
// cm apart; the left hand's track refused on the right one's blob and
// lost, and the left label's search took the right hand raised to the
// face: a 600 ms swap). Not crossed, two blobs that meet are one hand.
bool onOtherHand(const hlModule::State &state, const tlObject &object, const tlPoint &location, const tlPoint &other,
                 const tlPoint *headAt)
{
    const double marginCm = state.params.handOnOtherCrossedCm;
    if (marginCm <= 0.0 || !headAt)
        return true;
    // The right hand belongs towards -X (CONTRACTS.md): crossed, it lies
    // towards +X.
    const double crossedSide = object.type == TL_HL_R_HAND ? 1.0 : -1.0;
    const double crossedCm = crossedSide * (location.wx - headAt->wx);
    const double otherCrossedCm = -crossedSide * (other.wx - headAt->wx);
    traceLine(state, "track %s: on the other hand's blob, the ends crossed by %.1f and %.1f cm", partName(object),
              crossedCm, otherCrossedCm);
    return crossedCm <= marginCm || otherCrossedCm <= marginCm;
}

// A hand does not jump: a measured location farther from the last one
// than handMaxSpeedCmS allows in the frame's time is another surface the
// tracking window holds (crossing tilt: the right hand carried the left
// one's label for 1667 ms; pointing realLens before the range guard's
// tie rule: the hand, moving towards the camera out of its tracked
// disparity range, was replaced by the striped poster's alias 39 cm
// away one frame later). After a miss (handMaxSpeedAfterMiss) the bound
// is over the time since the last measurement, which the miss left in
// `before`. A far hand's (handFarRegionSidePx) move in depth counts less
// handSpeedDepthSlackPx. RETURN true when `object`, tracked from
// `before`, moved faster than that.
bool fasterThanAHand(hlModule::State &state, const tlObject &before, const tlObject &object,
                     const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    const bool measuredBefore = before.status == TL_OK || (p.handMaxSpeedAfterMiss && before.status == TL_OCCLUDED);
    const bool far = isFarHand(p, object, object.location.id, geometry);
    const double slackPx = far ? p.handSpeedDepthSlackPx : 0.0;
    if (p.handMaxSpeedCmS <= 0.0 || !measuredBefore || object.timeMs <= before.timeMs ||
        movedCm(geometry, slackPx, before.location, object.location) <=
            p.handMaxSpeedCmS * (object.timeMs - before.timeMs) / 1000.0)
        return false;
    traceLine(state, "track %s: moved %.1f cm (x %.1f, y %.1f, z %.1f) in %.0f ms",
              object.type == TL_HL_R_HAND ? "right" : "left", movedCm(geometry, slackPx, before.location, object.location),
              object.location.wx - before.location.wx, object.location.wy - before.location.wy,
              object.location.wz - before.location.wz, object.timeMs - before.timeMs);
    return true;
}

// The hand's tracking and its rules; RETURN TL_OK, a miss or a tlError.
// `elsewhere`: the miss is the surface rule's or the speed rule's (the
// tracking window held another surface, and its blob won).
int trackHandRules(tlTracker *tracker, tlPoint *location, tlObject *object, hlModule::State &state,
                   const hlHuman *human, bool &elsewhere)
{
    const hlModuleParams &p = state.params;
    elsewhere = false;
    const tlObject before = *object;
    const int status = tlTrackStdObject(tracker, location, object);
    if (status != TL_OK)
        traceLine(state, "track %s: trackLib found no blob in its window", object->type == TL_HL_R_HAND ? "right" : "left");
    if (status != TL_OK || !human)
        return status;
    const hlObject &head = human->head();
    if (head.present()) {
        const tlPoint &headAt = head.trackerObject().location;
        retrackBeforeFace(tracker, p, headAt, before, object, location);
        // A hand cannot leave arm's reach, nor sit on the face.
        if (distanceCm(*location, headAt) > p.armLengthCm ||
            distanceCm(*location, headAt) < p.minSeparationCm)
            return rejectTrack(state, object, before, "beyond arm's reach or on the face");
    }
    // A hand is small: a blob inside a large surface of its colour is
    // furniture. Checked once per kSurfaceCheckMs (the window's stereo
    // doubled the cost of a tracked frame when made every frame), and on
    // every frame found again after a miss: the occluded window is twice
    // as large and not bound by the hand's speed (typing skinFurniture: the
    // left hand, missed for a frame, was found again on the cabinet).
    const double now = tlTrackerTime(tracker);
    if (before.status != TL_OK || std::floor(now / kSurfaceCheckMs) != std::floor(before.timeMs / kSurfaceCheckMs)) {
        if (tlRectified geometry; tlTrackerGeometry(tracker, &geometry) == TL_SUCCESS &&
                                  onLargeSurface(tracker, state, *object, *location, geometry)) {
            elsewhere = true;
            return rejectTrack(state, object, before, "on a large surface of its colour");
        }
    }
    // Two objects cannot occupy one place: the other hand keeps it when it
    // was there first (it is tracked before this one, or is still there).
    // Compared in the image, as in locateHand: the tracked depth is the
    // blob's, the other hand's refined on its skin (motion blur, crossing:
    // the right hand tracked onto the left one 10.3 cm from it in 3D).
    const hlObject &other = object->type == TL_HL_R_HAND ? human->leftHand() : human->rightHand();
    tlRectified geometry;
    if (tlTrackerGeometry(tracker, &geometry) != TL_SUCCESS)
        return rejectTrack(state, object, before, "no geometry");
    // Found again after a miss, in the doubled window the hand's speed does
    // not bound, a blob may be background skin the 15 px block gave the
    // hand's depth, as when locating (strokes hard: the second person 4 m
    // behind, matched about 15 px off its true disparity, inside the hand's
    // range, taken as the right hand 35 cm off mid-stroke; the stroke was
    // not segmented). Checked only then: every frame would add a full-range
    // match of the hand's skin to each tracked frame.
    if (p.handBehindBlobAfterMiss && before.status != TL_OK && handBehindBlob(tracker, state, *object, *location, geometry))
        return rejectTrack(state, object, before, "found again, its skin behind the blob");
    const bool onOtherBlob = other.present() && other.trackerObject().status == TL_OK &&
                             imageSeparationCm(geometry, *location, other.trackerObject().location) < p.minSeparationCm;
    if (onOtherBlob && p.handOnOtherCrossedCm <= 0.0)
        return rejectTrack(state, object, before, "on the other hand");
    // A hand keeps the face's skin colour: a blob off it is a surface the
    // light carried into the box, which the track slid onto.
    if (offFaceColour(tracker, state, *object, *location, geometry)) {
        elsewhere = true;
        return rejectTrack(state, object, before, "off the face's skin colour");
    }
    // Not tracked again near its last place: the hand left it at speed.
    if (jumpedOntoOther(state, tracker, before, *location, object->type == TL_HL_R_HAND ? 0 : 1, geometry))
        return rejectTrack(state, object, before, "jumped onto where the other hand was seen");
    correctLocation(state, tracker, object, location, head.present() ? &head.trackerObject().location : nullptr,
                    measuredHand(other));
    // Judged on the ends, once this hand's is found.
    if (onOtherBlob && onOtherHand(state, *object, *location, other.trackerObject().location,
                                   head.present() ? &head.trackerObject().location : nullptr))
        return rejectTrack(state, object, before, "on the other hand");
    if (fasterThanAHand(state, before, *object, geometry)) {
        elsewhere = true;
        return rejectTrack(state, object, before, "faster than a hand");
    }
    return TL_OK;
}

} // namespace

// A hand track refused as another surface (the surface rule or the speed
// rule) is tracked again, with all its rules, in a small window around the
// prediction (margin handRetrackWinCm instead of handTrackWinXCm): the
// large window's fullest disparity bin was that surface, the hand may still
// be where it was predicted (the bench's hard waving scene at 640x480: the
// resting left hand's window took in the skin-coloured cabinet, whose wood
// grain matched 10 px in front of it, within the hand's depth +- 2 px; its
// blob won the histogram in a third of the frames and the hand was dropped,
// then located again). Not for a hand last measured before the face: its
// window there holds the face, the other hand and both arms, and the end
// found beyond the face's skin may have been the other hand raised before
// it (crossing jpeg: the right hand measured on the rising left one 12 cm
// up, its true blob next frame refused by the speed bound from there, and
// the 3 cm window around that point kept it on the crossed arms: the
// hands swapped for 5067 ms); refused, the hand is located again.
int hlmodule::trackHand(tlTracker *tracker, tlPoint *location, tlObject *object, void *objectParam,
                        void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    const hlModuleParams &p = state.params;
    const auto *human = static_cast<const hlHuman *>(objectParam);
    chooseHandColour(tracker, state, *object, false);
    const tlObject before = *object;
    bool elsewhere = false;
    int status = trackHandRules(tracker, location, object, state, human, elsewhere);
    if (elsewhere && p.handRetrackWinCm > 0.0 && before.trackWinExtraCm > p.handRetrackWinCm &&
        !(human && human->head().present() &&
          onFace(p, before.location, human->head().trackerObject().location))) {
        bool elsewhereAgain = false;
        auto track = [&](tlPoint *at, tlObject *again) {
            return trackHandRules(tracker, at, again, state, human, elsewhereAgain) == TL_OK;
        };
        if (trackAgainInWindow(before, p.handRetrackWinCm, before.location, track, object, location))
            status = TL_OK;
    }
    tlRectified geometry;
    if (status == TL_OK && tlTrackerGeometry(tracker, &geometry) == TL_SUCCESS) {
        measureHandShape(tracker, state, *object, object->location, geometry);
        judgeHandColour(tracker, state, *object, *location, geometry);
    }
    if (status == TL_OK)
        filterFarDepth(state, tracker, *object, *location);
    return status;
}
