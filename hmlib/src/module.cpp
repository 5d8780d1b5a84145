/// @file module.cpp - hmLib's trackLib module: the seed's constrained localisation and tracking of head and hands.
//
// Built on trackLib's standard routines: tlLocateStdObject finds the nearest
// qualifying blob, and the model's rules (sections 5.5.2, 5.5.3) accept or
// reject it; a rejected candidate is searched past by narrowing the
// disparity range to what lies behind it. Tracking runs tlTrackStdObject
// and turns a result that breaks a rule into a miss (occluded, then lost).
#include "module_internal.h"

#include "candidate_choice.h"

#include <hmlib/hlHuman.h>

#include <tracklib/tlCalib.h>
#include <tracklib/tlFilter.h>
#include <tracklib/tlLocate.h>
#include <tracklib/tlModule.h>
#include <tracklib/tlTrack.h>
#include <tracklib/tlUtility.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace hlmodule;

namespace {

// Searches per localisation before giving up: the head is searched for
// rarely and may hide among skin-coloured furniture; a hand is searched for
// often, in a box that holds little else than the face.
constexpr int kMaxHeadSearches = 12;
constexpr int kMaxHandSearches = 6;

// Half the disparity range [px] of a found candidate's pixels left out of
// the search past it: a flat door or cabinet front measures within about
// 1 px of its median; a hand 4 px nearer (40 cm in front at 2 m) keeps its
// pixels.
constexpr double kExcludedDispPx = 2.0;

// A tracked head farther in disparity [px] from its last place than this
// jumped (15 cm at 2 m).
constexpr double kHeadMaxJumpDispPx = 1.0;

// What tlLocateStdObjectExcluding searches for a box: its image window and
// disparity range as that function rounds them, and the volumes left out.
struct SearchKey {
    int x0, y0, x1, y1, minDisp, maxDisp;
    std::vector<tlBox> excluded;
    bool operator==(const SearchKey &other) const
    {
        return x0 == other.x0 && y0 == other.y0 && x1 == other.x1 && y1 == other.y1 && minDisp == other.minDisp &&
               maxDisp == other.maxDisp && excluded.size() == other.excluded.size() &&
               std::equal(excluded.begin(), excluded.end(), other.excluded.begin(), [](const tlBox &a, const tlBox &b) {
                   return a.ix == b.ix && a.iy == b.iy && a.iwidth == b.iwidth && a.iheight == b.iheight &&
                          a.id == b.id && a.idisp == b.idisp;
               });
    }
};

SearchKey searchKey(const tlBox &box, int fullMin, int fullMax, const std::vector<tlBox> &excluded)
{
    SearchKey key{static_cast<int>(std::floor(box.ix - box.iwidth / 2.0)),
                  static_cast<int>(std::floor(box.iy - box.iheight / 2.0)),
                  static_cast<int>(std::ceil(box.ix + box.iwidth / 2.0)),
                  static_cast<int>(std::ceil(box.iy + box.iheight / 2.0)),
                  fullMin,
                  fullMax,
                  excluded};
    if (box.idisp > 0.0) {
        key.minDisp = std::max(fullMin, static_cast<int>(std::floor(box.id - box.idisp / 2.0)));
        key.maxDisp = std::min(fullMax, static_cast<int>(std::ceil(box.id + box.idisp / 2.0)));
    }
    return key;
}

// Whether a point (world, cm) lies before the face: inside the head's
// width and height around its centre, at any depth.
bool onFace(const hlModuleParams &p, const tlPoint &point, const tlPoint &head)
{
    return std::abs(point.wx - head.wx) < p.headWidthCm / 2.0 && std::abs(point.wy - head.wy) < p.headHeightCm / 2.0;
}

// Whether a hand candidate (world, cm; its blob's disparity and size) is
// the neck (hlModuleParams::handNeckCm): a blob under handNeckMaxSidePx,
// under the face rule's box, within its width, less than handNeckFrontPx
// nearer than the head's blob.
bool onNeck(const hlModuleParams &p, const tlObject &object, const tlPoint &point, const tlPoint &head)
{
    if (p.handNeckCm <= 0.0 || std::min(object.sizePx[0], object.sizePx[1]) >= p.handNeckMaxSidePx)
        return false;
    const double faceBottomCm = p.headHeightCm / 2.0 + p.handHeightCm / 2.0;
    const double belowCm = head.wy - point.wy;
    return std::abs(point.wx - head.wx) < p.headWidthCm / 2.0 + p.handWidthCm / 2.0 && belowCm >= faceBottomCm &&
           belowCm < faceBottomCm + p.handNeckCm && point.id - head.id < p.handNeckFrontPx;
}

// Whether a hand candidate (world, cm; its blob's disparity) is a far
// person's shoulders or neck (hlModuleParams::handFarMinBelowHeadCm): the
// head beyond handFarBeyondCm, the candidate below the head's centre by
// less than handFarMinBelowHeadCm, less than handNeckFrontPx nearer than
// the head's blob.
bool onFarShoulders(const hlModuleParams &p, const tlPoint &point, const tlPoint &head,
                    const tlRectified &geometry)
{
    if (p.handFarMinBelowHeadCm <= 0.0 || head.id <= 0.0)
        return false;
    if (p.handFarBeyondCm > 0.0 && !beyondCm(geometry, head.id, p.handFarBeyondCm))
        return false;
    const double belowCm = head.wy - point.wy;
    return belowCm > 0.0 && belowCm < p.handFarMinBelowHeadCm && point.id - head.id < p.handNeckFrontPx;
}

// A hand's measured location (world members) while it is tracked, else NULL.
const tlPoint *measuredHand(const hlObject &hand)
{
    return hand.present() && hand.trackerObject().status == TL_OK ? &hand.trackerObject().location : nullptr;
}

void correctLocation(hlModule::State &state, tlTracker *tracker, tlObject *object, tlPoint *location,
                     const tlPoint *head = nullptr, const tlPoint *otherHand = nullptr)
{
    const hlModuleParams &p = state.params;
    tlRectified geometry;
    if (tlTrackerGeometry(tracker, &geometry) != TL_SUCCESS)
        return;
    const bool isHead = object->type == TL_HL_HEAD;
    if (isHead) {
        measureFaceColour(tracker, state, *object, *location);
        refineFarFaceDepth(tracker, state, *object, geometry, *location);
        farHeadSkinRow(tracker, state, *object, geometry, *location);
    }
    if (!isHead) {
        // The measurement moves (image point to the hand's end, depth to
        // its skin); the tracker's image members stay where trackLib put them.
        tlPoint measured = *location;
        HandEnd end = HandEnd::Unjudged;
        bool atArmEnd = false; // the point is the end findHandEnd found
        if (head) {
            // A hand's end is never on the face: skin joining a hand before
            // the chin to the face reads as a forearm whose far end is the
            // face (crossing under noise: moved 20 cm up onto it).
            // A blob off the face (on a bare forearm below the face) whose
            // hand is raised before the face: the face is left out of the
            // arm (handFaceGapPx), and the end found before it is the hand.
            // A blob already before the face is the hand itself.
            const bool excludeFace = p.handFaceGapPx > 0.0 && !onFace(p, *location, *head);
            end = findHandEnd(tracker, state, *object, *head, geometry, excludeFace, measured, otherHand);
            // Furniture joined to an arm within the +-6 px (2 m behind a far
            // hand at 2.6 m; the cabinet 40 cm behind a resting hand at 1.8
            // m): the arm is judged again on the skin nearer its depth
            // (hlModuleParams::handEndArmDepthCm, handEndNearArmDepthCm).
            if (end == HandEnd::Wide) {
                if (const std::optional<ArmJoin> join = armJoinRetry(p, *object, geometry, measured.id)) {
                    // Where the arm leads is read on all the skin joined to
                    // the hand: the narrower join keeps the hand alone when
                    // the blob's depth is off (crossing hard, seed 4: a
                    // candidate 6 px behind the crossed left hand).
                    const std::optional<ArmLead> lead = state.armLead;
                    measured = *location;
                    end = findHandEnd(tracker, state, *object, *head, geometry, excludeFace, measured, otherHand,
                                      *join);
                    state.armLead = lead;
                }
            }
            tlImage2WorldGeom(&geometry, &measured, &measured);
            atArmEnd = end == HandEnd::Found;
            static const char *const verdicts[] = {"unjudged", "alone", "wide", "found"};
            traceLine(state, "hand end %s: %s, (%.1f, %.1f) px, the blob at (%.1f, %.1f)",
                      object->type == TL_HL_R_HAND ? "right" : "left", verdicts[static_cast<int>(end)], measured.ix,
                      measured.iy, location->ix, location->iy);
            if (!excludeFace && onFace(p, measured, *head)) {
                measured = *location;
                atArmEnd = false;
            }
        }
        // The skin's region match needs skin judged a hand (alone or at an
        // arm's end): not furniture joined to it (Wide), not unmatched.
        refineHandDepth(tracker, state, *object, measured, geometry, end == HandEnd::Alone || end == HandEnd::Found,
                        atArmEnd);
        location->wx = measured.wx;
        location->wy = measured.wy;
        location->wz = measured.wz;
    }
    const double above = isHead ? p.headCentreAboveFaceCm : 0.0;
    const double behind = isHead ? p.headCentreBehindFaceCm : p.handCentreBehindSurfaceCm;
    surfaceToCentre(geometry, above, behind, *location);
    object->location.wx = location->wx;
    object->location.wy = location->wy;
    object->location.wz = location->wz;
}

// The traced name of a tracked part.
const char *partName(const tlObject &object)
{
    return object.type == TL_HL_HEAD ? "head" : object.type == TL_HL_R_HAND ? "right" : "left";
}

// The face rule's box: a hand blob inside the head's box is the head.
bool inFaceBox(const hlModuleParams &p, const tlPoint &found, const tlPoint &head)
{
    return std::abs(found.wx - head.wx) < p.headWidthCm / 2.0 + p.handWidthCm / 2.0 &&
           std::abs(found.wy - head.wy) < p.headHeightCm / 2.0 + p.handHeightCm / 2.0;
}

// Whether a candidate found in front of the rejected face lies at or in
// front of `minDisp` (the face's disparity plus handPastFaceMinGapPx). The
// blob's disparity is the tracker's 15 px block's, which on a hand 8-10 px
// wide holds the shirt beside it too: a resting hand 1.4 px in front of the
// face reads 0.68 px (strokes and waving jpeg, seed 3). Its own skin
// (refineHandDepth's measure: the 7 px blocks' near percentile, the
// region's when nearer) reads it 1.8 px in front, and judges instead when
// it lies at most handPastFaceSkinMaxGapPx in front of the blob. Farther in
// front, the blob lies on the shirt's plane and not on the hand, and would
// be tracked there (strokes jpeg, seed 1: the blob 0.8 px in front of the
// face, its skin 3.7 px nearer than it, tracked on the sleeve and lost).
// Not inside the face rule's box around `head` (when given): that is the
// face's own skin (walking skinFurniture, seed 2: the far face found in
// front of the far person's shoulders refused as the face, then taken for
// furniture and left out of the next searches, the right hand located 32
// cm off).
bool nearerThanFace(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
                    double minDisp, const tlRectified &geometry, const tlPoint *head = nullptr)
{
    if (found.id >= minDisp)
        return true;
    const double maxGapPx = state.params.handPastFaceSkinMaxGapPx;
    std::optional<double> skin;
    if (maxGapPx > 0.0 && !(head && inFaceBox(state.params, found, *head)))
        skin = candidateSkinDisparity(tracker, state, object, found, geometry, true);
    if (skin && *skin >= minDisp && *skin - found.id <= maxGapPx) {
        traceLine(state, "locate %s: blob (%.1f, %.1f) d %.2f px in front of the face, its skin at %.2f px: a candidate",
                  partName(object), found.ix, found.iy, found.id, *skin);
        return true;
    }
    // Said in the trace: a hand this close in front of the face is never a
    // candidate.
    traceLine(state,
              "locate %s: blob (%.1f, %.1f) d %.2f px (skin %.2f px) in front of the face, under %.2f px: not a candidate",
              partName(object), found.ix, found.iy, found.id, skin ? *skin : -1.0, minDisp);
    return false;
}

// Repeats tlLocateStdObject until `accept` takes a candidate. A rejected
// candidate (a skin-coloured door beside the person, the face when looking
// for a hand) is searched past in two ways: the rest of the window around
// it, at the same depths (strips left, right, above and below its blob),
// and the same window behind it (the disparity range narrowed to what lies
// farther); the strips only when `searchAround` (for the head: a hand's box
// holds the face, whose surroundings are the person's own skin, where the
// strips measured worse: 10 cm instead of 4 under lighting changes). With
// `excludeFound` (hands), a furniture-sized candidate is also searched past
// in the same window and depths without its extent's pixels at its depth:
// a door within the locate tolerance of a hand's depth otherwise shadows
// the hand (its blob is fuller), and nothing nearer than the door's layer
// is searched again. A candidate `accept` rejects as the face (hands) is
// searched past in front of it (hlModuleParams::handPastFaceMinGapPx): a
// hand within the locate tolerance of the face's depth has its plane taken
// by the face, the fuller blob. `accept` gets the candidate, whether it
// is furniture (hlModuleParams::furnitureMinAreaCm2, ...SideCm) and
// whether it was found in front of a rejected face, and returns a Verdict
// (Furniture: rejected, and searched past as furniture is, as when
// `accept` found it furniture by measures of its own).
// Searches are breadth first, at most `maxSearches`, and all of them are
// made. With `reference` NULL the accepted candidate nearest to the camera
// (largest disparity) wins: the first accepted one in breadth-first order
// may be a poster on the far wall found in a strip beside a rejected hand
// before the layer behind the hand, where the head is (jpeg scenes: the
// head locked 4.5 m away). Otherwise the accepted candidate nearest to
// *reference (world, cm) wins. With `shoulder` (hands), a candidate whose
// blob overlaps another accepted one's in the image while lying nearer the
// shoulder is that one's bare forearm and does not win (chooseCandidate:
// the layer behind a located hand holds its forearm, nearer the first-time
// reference, where a hand rests beside the body, than the typing hand on
// the desk in front of it). With `reuseRepeats` (only when `accept`
// leaves the tracker's disparities alone), a search repeating an earlier
// one's window, rounded range and exclusions takes that one's result.
// The first search leaves out `initialExcluded`; the furniture volumes left
// out of later searches are appended to *furnitureFound (when not NULL).
// With `head` (hands), a candidate in front of a rejected face inside the
// face rule's box is judged on its blob alone (nearerThanFace).
// RETURN TL_OK, TL_LOST or a tlError.
enum class Verdict { Accepted, Rejected, Face, Furniture };

template <typename Accept>
int locateConstrained(tlTracker *tracker, hlModule::State &state, tlPoint *location, const tlBox &box, tlObject *object,
                      int maxSearches, bool searchAround, bool excludeFound, bool reuseRepeats,
                      const tlPoint *reference, Accept accept, const std::vector<tlBox> &initialExcluded = {},
                      std::vector<tlBox> *furnitureFound = nullptr, const tlPoint *shoulder = nullptr,
                      const tlPoint *head = nullptr)
{
    std::vector<AcceptedCandidate> accepted;
    std::vector<tlObject> acceptedObjects; // what each accepted search wrote
    struct Search {
        double x0, y0, x1, y1;       // image window [px]
        double nearDisp, farDisp;    // disparity range [px]
        std::vector<tlBox> excluded; // candidates already found in it
        // Candidates at or behind this disparity are not taken [px]: the
        // range above is a matching request, and the tracker's cache
        // answers it with values outside it.
        double minFoundDisp = -1.0;
        bool pastFace = false; // searched in front of a rejected face
    };
    int minDisp, maxDisp;
    fullRange(tracker, minDisp, maxDisp);
    std::vector<Search> queue;
    queue.push_back({box.ix - box.iwidth / 2.0, box.iy - box.iheight / 2.0, box.ix + box.iwidth / 2.0,
                     box.iy + box.iheight / 2.0,
                     box.idisp > 0.0 ? std::min<double>(maxDisp, box.id + box.idisp / 2.0) : maxDisp,
                     box.idisp > 0.0 ? std::max<double>(minDisp, box.id - box.idisp / 2.0) : minDisp, initialExcluded});
    tlRectified geometry;
    if (int status = tlTrackerGeometry(tracker, &geometry); status != TL_SUCCESS)
        return status;
    struct Done {
        SearchKey key;
        int status;
        tlPoint found;
        tlWindow extent;
        tlObject object;
    };
    std::vector<Done> done; // the searches made, with their results
    for (std::size_t next = 0; next < queue.size() && static_cast<int>(next) < maxSearches; ++next) {
        const Search search = queue[next]; // a copy: the queue grows below
        if (search.x1 - search.x0 < 2.0 || search.y1 - search.y0 < 2.0 || search.nearDisp <= search.farDisp)
            continue;
        tlBox window{};
        window.ix = (search.x0 + search.x1) / 2.0;
        window.iy = (search.y0 + search.y1) / 2.0;
        window.iwidth = search.x1 - search.x0;
        window.iheight = search.y1 - search.y0;
        window.id = (search.nearDisp + search.farDisp) / 2.0;
        window.idisp = search.nearDisp - search.farDisp;
        tlPoint found = *location;
        tlWindow extent{};
        // A search that repeats an earlier one (the layer behind a
        // candidate found through the locate tolerance in front of the
        // range asked for is the same range again) gets its result again
        // rather than searching: the same input gives the same output while
        // nothing rewrites the tracker's disparities in between (`accept`
        // may: the head's rules match their own windows).
        const SearchKey key = searchKey(window, minDisp, maxDisp, search.excluded);
        const auto repeat = std::find_if(done.begin(), done.end(), [&](const Done &d) { return d.key == key; });
        int status;
        if (reuseRepeats && repeat != done.end()) {
            status = repeat->status;
            found = repeat->found;
            extent = repeat->extent;
            // What the search writes: everything it measures when it finds,
            // only the window and the status when it does not.
            if (status == TL_OK) {
                *object = repeat->object;
            } else {
                object->window = repeat->object.window;
                object->status = repeat->object.status;
            }
        } else {
            status = tlLocateStdObjectExcluding(tracker, &found, &window, object, search.excluded.data(),
                                                static_cast<int>(search.excluded.size()), &extent);
            if (status < 0)
                return status;
            if (reuseRepeats)
                done.push_back({key, status, found, extent, *object});
        }
        if (status != TL_OK)
            continue;
        if (search.pastFace && !nearerThanFace(tracker, state, *object, found, search.minFoundDisp, geometry, head))
            continue;
        // The candidate's extent in the world: furniture is far larger than a hand or a face.
        const double extentWidthCm = tlScaleImage2World(&geometry, extent.width, found.id);
        const double extentHeightCm = tlScaleImage2World(&geometry, extent.height, found.id);
        const double extentCm2 = extentWidthCm * extentHeightCm;
        const bool furniture = extentCm2 > state.params.furnitureMinAreaCm2 ||
                               std::max(extentWidthCm, extentHeightCm) > state.params.furnitureMinSideCm;
        const Verdict verdict = accept(found, furniture, search.pastFace);
        if (verdict == Verdict::Accepted) {
            accepted.push_back({found, extent});
            acceptedObjects.push_back(*object);
        }
        const double halfW = tlScaleWorld2Image(&geometry, object->widthCm, found.id) / 2.0;
        const double halfH = tlScaleWorld2Image(&geometry, object->heightCm, found.id) / 2.0;
        const double bx0 = found.ix - halfW, bx1 = found.ix + halfW;
        const double by0 = found.iy - halfH, by1 = found.iy + halfH;
        // This candidate's pixels: its whole extent, at its own depth only
        // (a hand held in front of the door keeps its pixels).
        tlBox volume{};
        volume.ix = extent.x + extent.width / 2.0;
        volume.iy = extent.y + extent.height / 2.0;
        volume.iwidth = extent.width;
        volume.iheight = extent.height;
        volume.id = found.id;
        volume.idisp = 2.0 * kExcludedDispPx;
        if (excludeFound && (furniture || verdict == Verdict::Furniture)) {
            // The same window and depths without them.
            Search past = search;
            past.excluded.push_back(volume);
            queue.push_back(std::move(past));
            if (furnitureFound)
                furnitureFound->push_back(volume);
        }
        if (verdict == Verdict::Face && state.params.handPastFaceMinGapPx >= 0.0) {
            // In front of the face without them: a hand's peak nearer than
            // the face by more than the locate tolerance was searched
            // already (its plane does not reach the face).
            Search past = search;
            past.excluded.push_back(volume);
            past.farDisp = std::max(search.farDisp, found.id + kExcludedDispPx);
            past.nearDisp = std::min(search.nearDisp, found.id + object->locateDispTolerance);
            past.minFoundDisp = found.id + state.params.handPastFaceMinGapPx;
            past.pastFace = true;
            queue.push_back(std::move(past));
        }
        if (searchAround) {
            queue.push_back({search.x0, search.y0, bx0, search.y1, search.nearDisp, search.farDisp, search.excluded});
            queue.push_back({bx1, search.y0, search.x1, search.y1, search.nearDisp, search.farDisp, search.excluded});
            queue.push_back({bx0, search.y0, bx1, by0, search.nearDisp, search.farDisp, search.excluded});
            queue.push_back({bx0, by1, bx1, search.y1, search.nearDisp, search.farDisp, search.excluded});
        }
        queue.push_back({search.x0, search.y0, search.x1, search.y1,
                         found.id - object->locateDispTolerance - 1.0, search.farDisp, search.excluded});
    }
    if (const int best = chooseCandidate(accepted, reference, shoulder, state.params.handArmEndMaxApartCm); best >= 0) {
        *object = acceptedObjects[static_cast<std::size_t>(best)];
        *location = accepted[static_cast<std::size_t>(best)].found;
        return TL_OK;
    }
    object->status = TL_LOST;
    return TL_LOST;
}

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

// Records the head's blob as whole when it fills as much as a located head must.
void rememberWholeHead(hlModule::State &state, const tlObject &head)
{
    if (head.confidence < state.params.locateHeadFillPct || head.location.id <= 0.0)
        return;
    state.headWholeAreaPx = head.areaPx;
    state.headWholeDispPx = head.location.id;
}

int locateHead(tlTracker *tracker, tlPoint *location, const tlBox *box, tlObject *object,
               void *, void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    tlRectified geometry;
    if (int status = tlTrackerGeometry(tracker, &geometry); status != TL_SUCCESS)
        return status;
    tlBox searched{};
    if (box) {
        searched = *box;
    } else {
        searched.ix = geometry.width / 2.0;
        searched.iy = geometry.height / 2.0;
        searched.iwidth = geometry.width;
        searched.iheight = geometry.height;
    }
    const int status = locateConstrained(tracker, state, location, searched, object, kMaxHeadSearches, true, false, false, nullptr, [&](const tlPoint &found, bool, bool) {
        const char *rule = found.wy < state.params.headMinHeightCm       ? "too low"
                           : found.wz > state.params.headMaxDistanceCm   ? "beyond the room"
                           : !headShapeOk(tracker, state, *object, found, geometry) ? "no head's shape"
                           : !torsoBelow(tracker, state, found, geometry)           ? "no torso below"
                                                                                    : nullptr;
        traceLine(state, "locate head: candidate (%.1f, %.1f) d %.2f px, %.0f x %.0f px: %s", found.ix, found.iy,
                  found.id, object->sizePx[0], object->sizePx[1], rule ? rule : "accepted");
        return rule ? Verdict::Rejected : Verdict::Accepted;
    });
    if (status != TL_OK)
        traceLine(state, "locate head: no candidate accepted");
    if (status == TL_OK) {
        state.lastHeadCheckMs = tlTrackerTime(tracker);
        rememberWholeHead(state, *object);
        correctLocation(state, tracker, object, location);
    }
    return status;
}

// The distance [cm] between two image points at a's depth.
double imageSeparationCm(const tlRectified &geometry, const tlPoint &a, const tlPoint &b)
{
    return tlScaleImage2World(&geometry, std::hypot(a.ix - b.ix, a.iy - b.iy), a.id);
}

// Whether the other hand holds its place against a hand being located
// (hlModuleParams::handLocateBesideMeasuredOnly): it is present, and
// measured in its latest frame; an occluded hand's place is where it was
// last seen, which this hand may have taken since.
bool otherPlaceTaken(const hlModuleParams &p, const hlObject &other)
{
    return other.present() && (!p.handLocateBesideMeasuredOnly || other.trackerObject().status == TL_OK);
}

// Whether a located hand's end, `location` (its measured point), lies on
// the other hand's measured point (hlModuleParams::handLocateEndOffOther):
// the blob was the other hand's forearm (pointing hard at seed 2: the left
// hand's blob on the right forearm raised before the face, its end 2 cm
// from the right hand; a 3267 ms swap). The candidate was judged on its
// blob, before its end was found. Not beside a hand located afresh itself:
// which of the two owns the end is not known then (typing hard: the desk
// joined both hands' blobs at the first frame, and both ends were found
// between them).
bool endsOnOtherHand(const hlModule::State &state, const hlObject &other, const tlPoint &location)
{
    const tlPoint *otherAt = other.justLocated() ? nullptr : measuredHand(other);
    if (!state.params.handLocateEndOffOther || !otherAt || distanceCm(location, *otherAt) >= state.params.minSeparationCm)
        return false;
    traceLine(state, "locate %s: its end (%.1f, %.1f, %.1f) cm lies on the other hand's: refused",
              other.type() == TL_HL_R_HAND ? "left" : "right", location.wx, location.wy, location.wz);
    return true;
}

// How far beyond either shoulder [cm] a hand is still judged by its arm
// (armLeadsToOtherShoulder): the other hand crossed over passes it
// (crossing hard, seed 4: the left hand 20 cm on the right of the head,
// its arm leading 20 cm back towards the left shoulder).
constexpr double kArmLeadBeyondShoulderCm = 5.0;

// Whether a located hand's arm (State::armLead, as findHandEnd measured it)
// leads to the other hand's shoulder (hlModuleParams::handArmLeadCm): the
// hand lies between the shoulders (or up to kArmLeadBeyondShoulderCm
// beyond either), where each hand's forearm runs back towards its own
// shoulder, and its skin's far end lies at least handArmLeadCm across the
// image towards the other one, no steeper upwards than across. Farther
// out a hand's forearm may run either way (an arm stretched sideways
// inwards to its elbow, a resting one outwards and up); skin rising from
// the point to its far end is a hanging forearm seen from its blob, not its
// hand (strokes bareForearms, seed 1: the right forearm's blob below the
// hand, its far end the hand itself 11 cm inwards and 16 cm up).
bool armLeadsToOtherShoulder(const hlModule::State &state, const tlObject &object, const hlObject &other,
                             const tlPoint &head, const tlPoint &location)
{
    const hlModuleParams &p = state.params;
    // Not beside a hand located afresh itself, as endsOnOtherHand: the skin
    // may join both hands then (typing hard at seed 3: the lit desk joined
    // them in the first frame, the left hand's skin leading 20 cm to the
    // right one; left hand 3.4 -> 19.0 cm).
    if (!(p.handArmLeadCm > 0.0) || !state.armLead || other.justLocated())
        return false;
    const double ownSide = object.type == TL_HL_R_HAND ? -1.0 : 1.0; // the right hand's shoulder towards -X
    const double outwards = ownSide * (location.wx - head.wx);      // towards its own shoulder [cm]
    const ArmLead &lead = *state.armLead;
    if (outwards <= -p.shoulderOffsetXCm - kArmLeadBeyondShoulderCm ||
        outwards >= p.shoulderOffsetXCm + kArmLeadBeyondShoulderCm || -ownSide * lead.dxCm < p.handArmLeadCm ||
        lead.dyCm > std::abs(lead.dxCm))
        return false;
    traceLine(state, "locate %s: its arm leads %.1f cm towards the other shoulder: refused",
              object.type == TL_HL_R_HAND ? "right" : "left", std::abs(lead.dxCm));
    return true;
}

int locateHand(tlTracker *tracker, tlPoint *location, const tlBox *, tlObject *object,
               void *objectParam, void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    const hlModuleParams &p = state.params;
    const auto *human = static_cast<const hlHuman *>(objectParam);
    const tlObject unlocated = *object;
    // No hands without a head.
    if (!human || human->head().status() != hlStatus::Ok) {
        traceLine(state, "locate %s: no head", object->type == TL_HL_R_HAND ? "right" : "left");
        object->status = TL_LOST;
        return TL_LOST;
    }
    const tlPoint &head = human->head().trackerObject().location;
    tlRectified geometry;
    if (int status = tlTrackerGeometry(tracker, &geometry); status != TL_SUCCESS)
        return status;
    const bool right = object->type == TL_HL_R_HAND;
    if (p.handSkinFromFace && state.haveFaceColour)
        object->color = state.handColour;
    const hlObject &other = right ? human->leftHand() : human->rightHand();
    // Within arm's reach, on the hand's side of the head (the person faces
    // the camera: the right hand towards -X), from behind the head's plane
    // to an arm's length in front of it. While the other hand is tracked
    // more than handCrossedCm on this hand's side, the hands are crossed and
    // this one is searched for on the other side (crossing: the right hand,
    // lost at +X, was searched for only where the left hand was).
    const double side = right ? -1.0 : 1.0;
    const bool crossed = p.handCrossedCm > 0.0 && other.status() == hlStatus::Ok &&
                         side * (other.trackerObject().location.wx - head.wx) > p.handCrossedCm;
    const double searchSide = crossed ? -side : side;
    const double behindCm = 20.0;
    tlBox box = tlBoxMake(head.wx + searchSide * p.armLengthCm / 2.0, head.wy - p.armLengthCm / 4.0,
                          head.wz - p.armLengthCm / 2.0 + behindCm / 2.0, p.armLengthCm,
                          1.5 * p.armLengthCm, p.armLengthCm + behindCm);
    if (tlBox2Image(tracker, &box) != TL_SUCCESS) {
        // The near face is behind the camera: search the whole depth range.
        box.wdepth = 0.0;
        tlBox2Image(tracker, &box);
        box.idisp = 0.0;
    }
    // Among the candidates, the one nearest where this hand was last seen,
    // or, the first time, where a hand rests beside the body: a
    // skin-coloured door within arm's reach is farther from either.
    tlPoint reference = tlPointMake(head.wx + side * 15.0, head.wy - 50.0, head.wz - 20.0);
    // Of the candidates on one arm, the hand is the end farthest from the
    // shoulder (as findHandEnd places it; hlModuleParams::handLocateArmEnd).
    const tlPoint shoulder = shoulderOf(p, head, object->type);
    if (object->location.id > 0.0 && distanceCm(object->location, head) <= p.armLengthCm)
        reference = object->location;
    // The furniture this hand's recent searches found is left out from the
    // start (hlModuleParams::furnitureMemoryMs); forgotten when older, or
    // when time went backwards (a replay restarted).
    std::vector<tlBox> remembered, furnitureFound;
    const double now = tlTrackerTime(tracker);
    auto &memory = state.furniture[right ? 1 : 0];
    memory.erase(std::remove_if(memory.begin(), memory.end(),
                                [&](const std::pair<tlBox, double> &f) {
                                    return now - f.second > p.furnitureMemoryMs || now < f.second;
                                }),
                 memory.end());
    for (const std::pair<tlBox, double> &f : memory)
        remembered.push_back(f.first);
    const char *name = right ? "right" : "left";
    const int status = locateConstrained(tracker, state, location, box, object, kMaxHandSearches, false, true, true, &reference, [&](const tlPoint &found, bool furniture, bool pastFace) {
        auto judged = [&](Verdict verdict, const char *rule) {
            traceLine(state, "locate %s: candidate (%.1f, %.1f) d %.2f px, %.0f x %.0f px, %.1f cm from the head: %s",
                      name, found.ix, found.iy, found.id, object->sizePx[0], object->sizePx[1],
                      distanceCm(found, head), rule);
            return verdict;
        };
        if (furniture)
            return judged(Verdict::Rejected, "refused: furniture-sized extent");
        if (distanceCm(found, head) > p.armLengthCm)
            return judged(Verdict::Rejected, "refused: beyond arm's reach");
        if (pastFace && !handSized(tracker, state, *object, found, geometry))
            return judged(Verdict::Rejected, "refused: past the face, larger than a hand");
        if (handBehindBlob(tracker, state, *object, found, geometry))
            return judged(Verdict::Rejected, "refused: its skin lies behind the blob");
        if (offFaceColour(tracker, state, *object, found, geometry))
            return judged(Verdict::Rejected, "refused: off the face's skin colour");
        // Not the face: a hand blob inside the head's box is the head.
        if (inFaceBox(p, found, head))
            return judged(Verdict::Face, "refused: the face");
        if (onNeck(p, *object, found, head))
            return judged(Verdict::Face, "refused: the neck");
        if (onFarShoulders(p, found, head, geometry))
            return judged(Verdict::Face, "refused: a far person's shoulders");
        // Two objects cannot occupy one place. Compared in the image (at the
        // candidate's depth): the candidate's depth is the blob's, not yet
        // refined on the hand's skin as the other hand's was, and reads up
        // to 9 cm farther (crossing: the right hand located on the tracked
        // left one 10.3 cm from it in 3D, 6.5 cm in the image).
        if (otherPlaceTaken(p, other) && imageSeparationCm(geometry, found, other.trackerObject().location) < p.minSeparationCm) {
            traceLine(state, "locate %s: the other hand at (%.1f, %.1f) d %.2f px", name, other.trackerObject().location.ix,
                      other.trackerObject().location.iy, other.trackerObject().location.id);
            state.seenOnOther[right ? 1 : 0] = found;
            state.seenOnOtherMs[right ? 1 : 0] = tlTrackerTime(tracker);
            return judged(Verdict::Rejected, "refused: on the other hand");
        }
        // Furniture by its own skin at its depth, where the blob's extent
        // saw only a hand-sized part of it (the door's matched strip at the
        // image's edge, narrower than the blob, broken up in the hard room).
        if (onSkinFurniture(tracker, state, *object, found, kExcludedDispPx, geometry))
            return judged(Verdict::Furniture, "refused: on skin-coloured furniture");
        return judged(Verdict::Accepted, "accepted");
    }, remembered, &furnitureFound, p.handLocateArmEnd ? &shoulder : nullptr, &head);
    if (status != TL_OK)
        traceLine(state, "locate %s: no candidate accepted (window %.0f x %.0f px at (%.0f, %.0f), d %.1f +- %.1f px)",
                  name, box.iwidth, box.iheight, box.ix, box.iy, box.id, box.idisp / 2.0);
    if (p.furnitureMemoryMs > 0.0)
        for (const tlBox &volume : furnitureFound)
            memory.push_back({volume, now});
    if (status == TL_OK) {
        correctLocation(state, tracker, object, location, &head, measuredHand(other));
        if (endsOnOtherHand(state, other, *location) || armLeadsToOtherShoulder(state, *object, other, head, *location)) {
            *object = unlocated;
            object->status = TL_LOST;
            return TL_LOST;
        }
        traceLine(state, "locate %s: located at (%.1f, %.1f) d %.2f px", name, location->ix, location->iy, location->id);
    }
    return status;
}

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

// A tracking result that breaks a rule becomes a miss, as tlTrackStdObject
// records one: the last location kept, first occluded, then lost.
int rejectTrack(tlObject *object, const tlObject &before)
{
    const int missCount = before.missCount + 1;
    *object = before;
    object->missCount = missCount;
    object->status = missCount >= 2 ? TL_LOST : TL_OCCLUDED;
    object->confidence = 0.0;
    object->shapeChange = 100.0;
    return object->status;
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

// rejectTrack with the refusing `rule` traced (hlModule::setTrace).
int rejectTrack(const hlModule::State &state, tlObject *object, const tlObject &before, const char *rule)
{
    traceLine(state, "track %s: (%.1f, %.1f) d %.2f px refused: %s", partName(*object),
              object->location.ix, object->location.iy, object->location.id, rule);
    return rejectTrack(object, before);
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

// Tracks `retry` (the object as it was before this frame's track, with
// what the caller changed) again with the window margin `marginCm`, from
// `start`, through `track(tlPoint *, tlObject *)`, which tracks and says
// whether the result is kept; a kept result, its own margin back, replaces
// *object and *location. RETURN whether it was kept. The covered head, the
// hand before the face and the hand refused as another surface are all
// tracked again this way in a window narrower than their own.
template <typename Track>
bool trackAgainInWindow(tlObject retry, double marginCm, tlPoint start, Track &&track, tlObject *object,
                        tlPoint *location)
{
    const double ownMarginCm = retry.trackWinExtraCm;
    retry.trackWinExtraCm = marginCm;
    if (!track(&start, &retry))
        return false;
    retry.trackWinExtraCm = ownMarginCm;
    *object = retry;
    *location = start;
    return true;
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
        !regrowsWhole(state, *object, before) && !hiding)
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

int trackHead(tlTracker *tracker, tlPoint *location, tlObject *object, void *objectParam, void *moduleData)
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
    if (status == TL_OK || !hidden)
        return status;
    return holdMissedHead(tracker, state, covered, object, before, status, location, lastReported);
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
    if (other.present() && other.trackerObject().status == TL_OK &&
        imageSeparationCm(geometry, *location, other.trackerObject().location) < p.minSeparationCm)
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
    if (fasterThanAHand(state, before, *object, geometry)) {
        elsewhere = true;
        return rejectTrack(state, object, before, "faster than a hand");
    }
    return TL_OK;
}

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
int trackHand(tlTracker *tracker, tlPoint *location, tlObject *object, void *objectParam,
              void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    const hlModuleParams &p = state.params;
    const auto *human = static_cast<const hlHuman *>(objectParam);
    if (p.handSkinFromFace && state.haveFaceColour)
        object->color = state.handColour;
    const tlObject before = *object;
    bool elsewhere = false;
    const int status = trackHandRules(tracker, location, object, state, human, elsewhere);
    if (!elsewhere || p.handRetrackWinCm <= 0.0 || before.trackWinExtraCm <= p.handRetrackWinCm)
        return status;
    if (human && human->head().present() && onFace(p, before.location, human->head().trackerObject().location))
        return status;
    bool elsewhereAgain = false;
    auto track = [&](tlPoint *at, tlObject *again) {
        return trackHandRules(tracker, at, again, state, human, elsewhereAgain) == TL_OK;
    };
    return trackAgainInWindow(before, p.handRetrackWinCm, before.location, track, object, location) ? TL_OK : status;
}

} // namespace

void hlModuleObjectDefaults(const hlModuleParams *params, tlObjectType type, tlObject *object)
{
    const hlModuleParams defaults;
    const hlModuleParams &p = params ? *params : defaults;
    if (!object)
        return;
    if (type == TL_HL_HEAD) {
        object->widthCm = p.headWidthCm;
        object->heightCm = p.headHeightCm;
        object->erodeCoeff = p.headErodeCoeff;
        object->dilateCoeff = p.headDilateCoeff;
        object->locateThreshold = p.locateHeadFillPct;
        object->locateDispTolerance = p.locateHeadDispPx;
        object->locateSurfaceBandPx = p.headLocateSurfaceBandPx;
        object->trackThreshold = p.trackHeadFillPct;
        object->trackDispRange = p.trackHeadDispPx;
        object->trackWinExtraCm = p.headTrackWinXCm;
    } else if (type == TL_HL_R_HAND || type == TL_HL_L_HAND) {
        object->widthCm = p.handWidthCm;
        object->heightCm = p.handHeightCm;
        object->erodeCoeff = p.handErodeCoeff;
        object->dilateCoeff = p.handDilateCoeff;
        object->locateThreshold = p.locateHandFillPct;
        object->locateDispTolerance = p.locateHandDispPx;
        object->trackThreshold = p.trackHandFillPct;
        object->trackDispRange = p.trackHandDispPx;
        object->trackWinExtraCm = p.handTrackWinXCm;
        object->locateMinSidePx = p.handLocateMinSidePx;
    }
}

hlModule::hlModule(tlTracker *tracker, const hlModuleParams &params)
    : tracker_(tracker), state_(std::make_unique<State>())
{
    state_->params = params;
    status_ = tlRegisterModule(tracker, TL_HL_HEAD, locateHead, trackHead, state_.get());
    if (status_ == TL_SUCCESS)
        status_ = tlRegisterModule(tracker, TL_HL_R_HAND, locateHand, trackHand, state_.get());
    if (status_ == TL_SUCCESS)
        status_ = tlRegisterModule(tracker, TL_HL_L_HAND, locateHand, trackHand, state_.get());
}

hlModule::~hlModule()
{
    if (!tracker_)
        return;
    tlUnregisterModule(tracker_, TL_HL_HEAD);
    tlUnregisterModule(tracker_, TL_HL_R_HAND);
    tlUnregisterModule(tracker_, TL_HL_L_HAND);
}

const hlModuleParams &hlModule::params() const
{
    return state_->params;
}

void hlModule::setTrace(Trace trace)
{
    state_->trace = std::move(trace);
}
