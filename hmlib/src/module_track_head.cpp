/// @file module_track_head.cpp - hmLib's tracking of the head: tlTrackStdObject, then the rules that turn a result into a miss (a jump, a lost shape, a covered face held).
#include "module_rules.h"

#include <hmlib/hlHuman.h>

#include <tracklib/tlCalib.h>
#include <tracklib/tlTrack.h>
#include <tracklib/tlUtility.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace hlmodule;

namespace {

// A tracked head farther in disparity [px] from its last place than this
// jumped (15 cm at 2 m).
constexpr double kHeadMaxJumpDispPx = 1.0;

// True when the tracked head's blob grew, but to no more than
// headMaxShapeChangePct beyond its whole size (State::headWholeAreaPx, at
// the blob's disparity: the area grows with its square). The area the
// tracker compares with is the last frame's, which a hand covering the face
// shrank frame by frame within the rule; the face coming out from behind
// the leaving hand then grows 53-81 % in a frame (crossing noise, realLens:
// the face 390-460 px under the hand, 660-750 px whole again), and the head
// was lost with 70-96 % of it in view. A hand merging with the face cannot
// grow the blob past that either: the blob is the head's own box.
bool regrowsWhole(const hlModule::State &state, const tlObject &tracked, const tlObject &before)
{
    if (!state.params.headRegrowWhole || state.headWholeAreaPx <= 0.0 || tracked.areaPx <= before.areaPx)
        return false;
    const double scale = tracked.location.id / state.headWholeDispPx;
    return tracked.areaPx <= (1.0 + state.params.headMaxShapeChangePct / 100.0) * state.headWholeAreaPx * scale * scale;
}

// Whether the tracked head's blob grew (`tracked` against `before`) and
// stays within headRegrowBoxShare of the head's box (headWidthCm x
// headHeightCm at its disparity): a head located on a blob smaller than its
// face grows back towards it in the first frames it is tracked, whatever
// the whole size remembered from that small blob (walking noise at seed 4:
// located 14 x 18 px at 2.6 m, where the head's box is 18 x 23 px, and
// refused twice as its size changed, frames 1-2).
bool growsWithinBox(const hlModule::State &state, const tlTracker *tracker, const tlObject &tracked,
                    const tlObject &before)
{
    tlRectified geometry;
    if (state.params.headRegrowBoxShare <= 0.0 || tracked.areaPx <= before.areaPx || tracked.location.id <= 0.0 ||
        tlTrackerGeometry(tracker, &geometry) != TL_SUCCESS)
        return false;
    const double boxPx = tlScaleWorld2Image(&geometry, state.params.headWidthCm, tracked.location.id) *
                         tlScaleWorld2Image(&geometry, state.params.headHeightCm, tracked.location.id);
    return tracked.areaPx <= state.params.headRegrowBoxShare * boxPx;
}

// True when a tracked hand lies in front of the head's blob (in the image,
// within the head's box grown by half a hand, and headCoverBelowCm more
// below it, and nearer the camera): the face is then hidden, not gone. A
// hand rising before the face on a bare forearm in the hard room is
// measured down its forearm, 1 cm below the grown box (crossing hard).
bool handCoversHead(const tlTracker *tracker, const hlModuleParams &p, const hlHuman *human, const tlObject &head)
{
    tlRectified geometry;
    if (!human || head.location.id <= 0.0 || tlTrackerGeometry(tracker, &geometry) != TL_SUCCESS)
        return false;
    const double halfW = tlScaleWorld2Image(&geometry, (p.headWidthCm + p.handWidthCm) / 2.0, head.location.id);
    const double halfH = tlScaleWorld2Image(&geometry, (p.headHeightCm + p.handHeightCm) / 2.0, head.location.id);
    for (const hlObject *hand : {&human->rightHand(), &human->leftHand()}) {
        // Where the hand was measured (its end along a bare forearm), not
        // the tracked blob's image point: the blob may lie on the forearm
        // below the face while the hand covers it (crossing bareForearms).
        tlPoint at = hand->trackerObject().location;
        if (!hand->present() || tlWorld2ImageGeom(&geometry, &at, &at) != TL_SUCCESS)
            continue;
        const double belowPx = tlScaleWorld2Image(&geometry, std::max(0.0, p.headCoverBelowCm), head.location.id);
        const double dv = at.iy - head.location.iy; // image rows grow downwards
        if (at.id > head.location.id && std::abs(at.ix - head.location.ix) < halfW && dv > -halfH &&
            dv < halfH + belowPx)
            return true;
    }
    return false;
}

// Whether a head last seen as `before` may still be held covered: within
// headOcclusionHoldMs of when it was last seen.
bool withinCoverHold(const tlTracker *tracker, const hlModuleParams &p, const tlObject &before)
{
    return p.headOcclusionHoldMs > 0.0 && tlTrackerTime(tracker) - before.timeMs <= p.headOcclusionHoldMs;
}

// A head missed while a hand covers it (the tracker found too little of it,
// the shape rule refused it, or it jumped onto the covering arm) stays occluded (searched for at its last
// place with the occluded window) for up to headOcclusionHoldMs since
// it was last seen, instead of being lost and located afresh: a located
// face needs locateHeadFillPct of its blob, which a face two thirds
// visible behind the passing hand does not give, while tracking needs only
// trackHeadFillPct (crossing: the head came back 1-2 frames after the
// hand had left). Its velocity is dropped: the head is not extrapolated.
int holdCoveredHead(const tlTracker *tracker, const hlModuleParams &p, bool covered, tlObject *object,
                    const tlObject &before, int status)
{
    if (status == TL_OK || !covered || !withinCoverHold(tracker, p, before))
        return status;
    object->status = TL_OCCLUDED;
    object->missCount = 1;
    object->velocity[0] = object->velocity[1] = object->velocity[2] = 0.0;
    return TL_OCCLUDED;
}

// Whether the head tracked at `location` jumped from `last`: by more than
// half a head's width in the image or by more than a pixel of disparity.
bool headJumped(const hlModuleParams &p, const tlRectified &geometry, const tlPoint &location, const tlPoint &last)
{
    const double halfHeadPx = tlScaleWorld2Image(&geometry, p.headWidthCm / 2.0, location.id);
    return std::hypot(location.ix - last.ix, location.iy - last.iy) > halfHeadPx ||
           std::abs(location.id - last.id) > kHeadMaxJumpDispPx;
}

// jumpRefusal's refusal of a jumped blob whose shape is not a head's (the
// far head's placement rules judge it again: beside the cabinet the shape's
// window takes the cabinet too).
constexpr const char *kJumpedNoHeadShape = "jumped, no head's shape";

// The jump rule of a tracked head (trackHeadRules): RETURN why `object` at
// `location` is refused (it jumped too far, or jumped onto a blob without a
// head's shape), or nullptr when it holds. `hidden` says whether it jumped.
const char *jumpRefusal(tlTracker *tracker, hlModule::State &state, const tlObject &before, bool covered,
                        const tlRectified &geometry, const tlObject &object, const tlPoint &location, bool &hidden)
{
    const double movedPx = std::hypot(location.ix - before.location.ix, location.iy - before.location.iy);
    const bool jumped = headJumped(state.params, geometry, location, before.location);
    // A jumped blob without a head's shape is what a covering arm
    // leaves the track (crossing: the forearm below the hidden
    // face): a hidden head, as a miss of the tracker's is.
    hidden = jumped;
    // A covered head does not move farther than that in a frame
    // either: a blob that far away is the covering arm, however
    // head-like its shape (crossing hard: 66 px onto the forearm).
    const auto movedFarther = [&](double boundCm) {
        return boundCm > 0.0 && movedPx > tlScaleWorld2Image(&geometry, boundCm, location.id);
    };
    // Nor does a head missed last frame, covered or not: its
    // doubled window reaches the resting forearm below the face
    // (crossing hard: the hand rising before the face, measured
    // 15 cm below it, did not cover it; the track jumped 42 cm).
    const bool tooFar = (covered && movedFarther(state.params.headCoveredMaxJumpCm)) ||
                        (before.status == TL_OCCLUDED && movedFarther(state.params.headMissedMaxJumpCm));
    if (!jumped)
        return nullptr;
    if (tooFar)
        return "jumped too far";
    return headShapeOk(tracker, state, object, location, geometry) ? nullptr : kJumpedNoHeadShape;
}

// Where the tracker's own blob (`tracked` at `trackedAt`) of a far head
// placed on its face's depth (`placedAt`) lies against the placed blob
// (hlModuleParams::headFarFallbackBehindPx): its skin's median disparity
// from the small blocks more than that behind the placed blob's
// (State::headFarDispPx), or within that of it and within half a head of it
// in the image (the two found the face together).
enum class FarTracked { Unjudged, Behind, Agrees, Apart };
FarTracked farTrackedBlob(tlTracker *tracker, hlModule::State &state, const tlRectified &geometry,
                          const tlObject &tracked, const tlPoint &trackedAt, const tlPoint &placedAt)
{
    const double bandPx = state.params.headFarFallbackBehindPx;
    if (bandPx <= 0.0)
        return FarTracked::Unjudged;
    const double skinDisp = farSkinDisparity(tracker, state, tracked, geometry, trackedAt);
    traceLine(state, "far head: the tracker's blob's skin %.2f px, the placed blob's %.2f px", skinDisp,
              state.headFarDispPx);
    if (skinDisp <= 0.0)
        return FarTracked::Unjudged;
    if (state.headFarDispPx - skinDisp > bandPx)
        return FarTracked::Behind;
    const double halfHeadPx = tlScaleWorld2Image(&geometry, state.params.headWidthCm / 2.0, placedAt.id);
    const bool near = std::hypot(trackedAt.ix - placedAt.ix, trackedAt.iy - placedAt.iy) <= halfHeadPx;
    return near && std::abs(skinDisp - state.headFarDispPx) <= bandPx ? FarTracked::Agrees : FarTracked::Apart;
}

// The far head's fallback when the jump rule refused its blob placed on
// the face's depth with `refusal` (hlModuleParams::headFarPlaceFallback,
// trackHeadRules says when and why): RETURN the refusal that stands, or
// nullptr when a blob is kept, the placed one (the tracker's own blob lies
// behind the face) or the tracker's (`tracked` at `trackedAt`, copied into
// `object` and `location`: it passes the jump rule, or it agrees with the
// placed blob and only its shape was refused).
const char *farHeadFallback(tlTracker *tracker, hlModule::State &state, const tlObject &before, bool covered,
                            const tlRectified &geometry, const tlObject &tracked, const tlPoint &trackedAt,
                            const char *refusal, tlObject &object, tlPoint &location)
{
    const FarTracked verdict = refusal == kJumpedNoHeadShape
                                   ? farTrackedBlob(tracker, state, geometry, tracked, trackedAt, location)
                                   : FarTracked::Unjudged;
    if (verdict == FarTracked::Behind) {
        traceLine(state, "far head: placed blob kept (%s): the tracker's blob lies behind the face", refusal);
        return nullptr;
    }
    bool trackedJumped = false;
    const char *trackedRefusal =
        jumpRefusal(tracker, state, before, covered, geometry, tracked, trackedAt, trackedJumped);
    if (!trackedRefusal || (verdict == FarTracked::Agrees && state.params.headFarFallbackAgreed &&
                            trackedRefusal == kJumpedNoHeadShape)) {
        traceLine(state, "far head: placed blob refused (%s), the tracker's kept", refusal);
        object = tracked;
        location = trackedAt;
        return nullptr;
    }
    return refusal;
}

// The head's tracking rules; RETURN TL_OK, a miss or a tlError. `hidden`:
// the miss is the tracker's, the shape rule's or a jump onto a blob without
// a head's shape (what a covering hand and its arm cause), not a rule that
// found the track elsewhere. `covered`: a tracked hand covers the head
// (handCoversHead), so a shrinking blob is the face going behind it.
int trackHeadRules(tlTracker *tracker, tlPoint *location, tlObject *object, hlModule::State &state, bool covered,
                   bool &hidden)
{
    const tlObject before = *object;
    const int status = tlTrackStdObject(tracker, location, object);
    hidden = true;
    // A far head trackLib missed is placed on its face's depth instead
    // (headFarMissPlaceFrames; its 15 px face's pair correlation read just
    // under trackLib's bound under JPEG, noise and blur at 3 m).
    const bool missPlaced =
        status != TL_OK && status >= 0 && placeMissedFarHead(tracker, state, before, *object, *location);
    if (status != TL_OK && !missPlaced) {
        traceLine(state, "track head: trackLib found no blob in its window");
        return status;
    }
    if (!missPlaced)
        state.headFarMissPlaced = 0;
    // The tracker's own blob, before a far head is placed on its face's
    // depth: what the jump rule falls back to when the placed one fails it.
    const tlObject tracked = *object;
    const tlPoint trackedAt = *location;
    bool placed = false, trackJumped = false;
    {
        tlRectified geometry;
        if (tlTrackerGeometry(tracker, &geometry) == TL_SUCCESS) {
            // A far face placed again after its track jumped (onto the
            // cabinet behind it) takes the placed blob's depth too: the
            // tracker's is the cabinet's.
            trackJumped = headJumped(state.params, geometry, *location, before.location);
            placed = !missPlaced && placeFarHead(tracker, state, before, geometry, state.params.headFarPlaceBandPx,
                                  trackJumped && state.params.headFarJumpBandPx > 0.0, *object, *location);
        }
    }
    // The head's size cannot change suddenly (a hand passing in front of it
    // doubles the blob); a hand-sized blob is not the head either. A blob
    // growing back towards the head's whole size is the face reappearing
    // from behind a leaving hand (regrowsWhole); one shrinking while a hand
    // covers it is the face going behind the hand (its fill is still
    // judged: trackCoveredHeadFillPct).
    const bool hiding = covered && object->areaPx < before.areaPx;
    if (before.areaPx > 0.0 && object->shapeChange > state.params.headMaxShapeChangePct &&
        !regrowsWhole(state, *object, before) && !growsWithinBox(state, tracker, *object, before) && !hiding)
        return rejectTrack(state, object, before, "its size changed");
    hidden = false;
    // A head tracked onto something else (or located there when the person
    // was hidden) is dropped: never beyond the room's depth, and, every
    // headRecheckMs, still above a torso (a poster on the wall has none
    // standing out at its depth... it has a wall: the distance catches it).
    if (location->wz > state.params.headMaxDistanceCm)
        return rejectTrack(state, object, before, "beyond the room");
    // A head does not jump: a track that moved by more than half a head's
    // width in one frame, or by more than a pixel of disparity (15 cm at
    // 2 m), may have slid onto a skin-coloured cabinet beside the face (a
    // hand uncovering the face lets the track's blob regrow there); it must
    // still have a head's shape.
    {
        tlRectified geometry;
        if (tlTrackerGeometry(tracker, &geometry) == TL_SUCCESS) {
            // A far head's track that jumped onto the skin-coloured cabinet
            // behind it, its face not placed in the narrow band (the face
            // nearing at 2.9 m read 0.5 px short), is placed again in the
            // wider headFarJumpBandPx around the face's disparity, then
            // judged where it lands (walking skinFurniture frame 25).
            if (!placed && !missPlaced && state.params.headFarJumpBandPx > 0.0 &&
                headJumped(state.params, geometry, *location, before.location))
                placeFarHead(tracker, state, before, geometry, state.params.headFarJumpBandPx, true, *object, *location);
            const char *refusal = jumpRefusal(tracker, state, before, covered, geometry, *object, *location, hidden);
            // A far head placed on its face's depth that the rule refuses
            // keeps the tracker's own blob when that one passes
            // (headFarPlaceFallback; walking hard: the placement lagged the
            // face walking past the cabinet, moved the blob more than half
            // a head and its shape took the cabinet beside it).
            // Unless the tracker's blob lies behind the face: its own skin,
            // matched with the small blocks, farther than
            // headFarFallbackBehindPx behind the placed blob's disparity is
            // what lies behind the face (walking hard at seed 2: the
            // tracker's blob slid 12-16 px onto the cabinet, its skin 0.9-1
            // px behind, while the placed blob caught up with the face);
            // the placed blob is kept. A tracker's blob that found the face
            // with the placed one (within the band and half a head of it)
            // is kept though it jumped too (headFarFallbackAgreed): the
            // jump is last frame's lag behind the face, both measurements
            // caught up with it (seed 2 frame 28: 8 px after a placement
            // in the wider jump band).
            // Only a refusal of the shape is judged so: a blob that moved too
            // far after a miss or while covered stays refused (walking hard
            // at seed 4, frame 92: the track on the cabinet since frame 86,
            // missed in 91, is lost and the face located again).
            if (refusal && placed && state.params.headFarPlaceFallback)
                refusal = farHeadFallback(tracker, state, before, covered, geometry, tracked, trackedAt, refusal,
                                          *object, *location);
            if (refusal)
                return rejectTrack(state, object, before, refusal);
        }
    }
    hidden = false;
    const double now = tlTrackerTime(tracker);
    if (state.params.headRecheckMs > 0.0 && now - state.lastHeadCheckMs >= state.params.headRecheckMs) {
        state.lastHeadCheckMs = now;
        tlRectified geometry;
        if (tlTrackerGeometry(tracker, &geometry) == TL_SUCCESS && !torsoBelow(tracker, state, *location, geometry)) {
            // A head tracked last frame at the same depth gets one more
            // frame: the recheck runs again then (walking jpeg at 2.6 m).
            const bool sameDepth = std::abs(location->id - before.location.id) < state.params.headRecheckGraceDispPx;
            if (!(before.status == TL_OK && sameDepth && !state.headRecheckDeferred)) {
                state.headRecheckDeferred = false;
                return rejectTrack(state, object, before, "no torso below (recheck)");
            }
            state.headRecheckDeferred = true;
            state.lastHeadCheckMs = now - state.params.headRecheckMs;
            traceLine(state, "no torso below (recheck): deferred a frame");
        } else {
            state.headRecheckDeferred = false;
        }
    }
    rememberWholeHead(state, *object);
    correctLocation(state, tracker, object, location);
    return TL_OK;
}

// A head missed this frame with `status` (the tracker's miss, the shape
// rule's or a jump onto the covering arm) while covered, by a tracked hand
// (`covered`) or by skin nearer than the face in its box at its last place
// (headCoverSkinPct: the hand before the face is lost as often as it is
// tracked there, crossing jpeg at seed 2, and a head track pushed down to
// the chin leaves the hand above its box, realLens at seed 3), is held
// (holdCoveredHead) at `lastReported`, its last reported place, not where
// a refused track went. Held with the face's skin at its depth still in its
// box, it is reported there as found (headCoveredReportOk): the head barely
// moves while a hand passes before it. RETURN the head's status.
int holdMissedHead(tlTracker *tracker, hlModule::State &state, bool covered, tlObject *object,
                   const tlObject &before, int status, tlPoint *location, const tlPoint &lastReported)
{
    const hlModuleParams &p = state.params;
    if (!withinCoverHold(tracker, p, before))
        return status;
    HeadCoverSkin skin;
    tlRectified geometry;
    const bool measured = p.headCoverSkinPct > 0.0 && tlTrackerGeometry(tracker, &geometry) == TL_SUCCESS &&
                          (p.headCoverSkinMaxCm <= 0.0 ||
                           !beyondCm(geometry, before.location.id, p.headCoverSkinMaxCm)) &&
                          headCoverSkin(tracker, state, before, geometry, skin);
    if (measured)
        traceLine(state, "head missed: its box %.0f %% skin at its depth, %.0f %% skin nearer", skin.facePct,
                  skin.nearerPct);
    const bool skinCovered = measured && skin.nearerPct >= p.headCoverSkinPct;
    if (!(covered || skinCovered))
        return status;
    const int held = holdCoveredHead(tracker, p, true, object, before, status);
    *location = lastReported;
    if (!p.headCoveredReportOk || !measured || skin.facePct < p.headCoverSkinPct)
        return held;
    traceLine(state, "head covered: reported at its last place (%.1f, %.1f)", lastReported.ix, lastReported.iy);
    return TL_OK;
}

} // namespace

int hlmodule::trackHead(tlTracker *tracker, tlPoint *location, tlObject *object, void *objectParam, void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    const tlObject before = *object;
    const tlPoint lastReported = *location;
    const bool covered = handCoversHead(tracker, state.params, static_cast<const hlHuman *>(objectParam), before);
    bool hidden = false;
    // A covered face is tracked from its visible part: the blob needs only
    // trackCoveredHeadFillPct of the head's box.
    if (covered && state.params.trackCoveredHeadFillPct > 0.0)
        object->trackThreshold = std::min(object->trackThreshold, state.params.trackCoveredHeadFillPct);
    int status = trackHeadRules(tracker, location, object, state, covered, hidden);
    // The covering arm at nearly the face's depth fills the window around
    // the face (the occluded window is twice as large) and takes the track
    // (crossing bareForearms: the forearm below the face, 69 % of the face
    // in view): tracked again in a window headCoveredWinCm around the face.
    if (status >= 0 && status != TL_OK && covered && hidden && state.params.headCoveredWinCm >= 0.0 &&
        state.params.headCoveredWinCm < before.trackWinExtraCm) {
        tlObject retry = before;
        retry.trackThreshold = object->trackThreshold;
        retry.velocity[0] = retry.velocity[1] = retry.velocity[2] = 0.0;
        bool retryHidden = false;
        auto track = [&](tlPoint *at, tlObject *again) {
            return trackHeadRules(tracker, at, again, state, covered, retryHidden) == TL_OK;
        };
        if (trackAgainInWindow(retry, state.params.headCoveredWinCm, *location, track, object, location))
            status = TL_OK;
    }
    object->trackThreshold = before.trackThreshold;
    if (status < 0)
        return status;
    // While a hand covers the face, the shape rule keeps comparing with the
    // face's area before the cover: the face reappearing behind the leaving
    // hand grows 40-75 % in a frame from its hidden area (crossing), which is
    // no hand merging with it (the hand is nearer, outside the tracked
    // disparity range).
    if (status == TL_OK && covered)
        object->areaPx = std::max(object->areaPx, before.areaPx);
    if (status == TL_OK)
        filterFarDepth(state, tracker, *object, *location);
    if (status == TL_OK || !hidden)
        return status;
    return holdMissedHead(tracker, state, covered, object, before, status, location, lastReported);
}
