/// @file module_locate.cpp - hmLib's localisation of head and hands: trackLib's candidates searched past until the model's rules accept one.
//
// tlLocateStdObject finds the nearest qualifying blob, and the model's
// rules (sections 5.5.2, 5.5.3) accept or reject it; a rejected candidate
// is searched past by narrowing the disparity range to what lies behind it.
#include "module_rules.h"

#include "candidate_choice.h"

#include <hmlib/hlHuman.h>

#include <tracklib/tlCalib.h>
#include <tracklib/tlLocate.h>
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
        if (verdict == Verdict::Face && state.params.handBesideFace) {
            // At the face's own depths without the face's extent: a hand
            // hanging beside the body of a far person is at the face's
            // depth, and the face, the fuller blob, takes the plane.
            Search beside = search;
            beside.excluded.push_back(volume);
            queue.push_back(std::move(beside));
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

// Whether a point `outwards` [cm] from the head towards a hand's own
// shoulder lies between the shoulders, or up to kArmLeadBeyondShoulderCm
// beyond either.
bool betweenShoulders(const hlModuleParams &p, double outwards)
{
    return outwards > -p.shoulderOffsetXCm - kArmLeadBeyondShoulderCm &&
           outwards < p.shoulderOffsetXCm + kArmLeadBeyondShoulderCm;
}

// Whether a located hand's blob is the far end of its skin, and the skin
// leads from it towards the other hand's shoulder
// (hlModuleParams::handBlobAtFarEndCm): the arm's far end (State::armLead)
// lies within that of the blob, and the blob lies between the shoulders (or
// up to kArmLeadBeyondShoulderCm beyond either), its skin leading at least
// handArmLeadCm across the image towards the other one, no steeper upwards
// than across. findHandEnd reads the skin from the label's own shoulder:
// the crossed other hand taken by this label's search is then ended where
// its forearm passes this side, and the lead read from that end runs back
// to the blob, towards this label's shoulder (crossing hard, seed 3: the
// right label's search took the crossed left hand at (137.0, 113.6) px,
// ended at the forearms' crossing (158.6, 121.9), its lead 16.5 cm towards
// the right shoulder: a 533 ms swap). A hand located on its own forearm's
// blob is ended beyond the blob, not at its far end.
bool blobLeadsToOtherShoulder(const hlModule::State &state, const tlObject &object, const tlPoint &head,
                              const tlPoint &location, const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    if (!(p.handBlobAtFarEndCm > 0.0))
        return false;
    tlPoint blob = location; // the image members are the blob's
    tlImage2WorldGeom(&geometry, &location, &blob);
    const ArmLead &lead = *state.armLead;
    const double atBlobCm = std::hypot(location.wx + lead.dxCm - blob.wx, location.wy + lead.dyCm - blob.wy);
    const double movedCm = std::hypot(location.wx - blob.wx, location.wy - blob.wy);
    const double ownSide = object.type == TL_HL_R_HAND ? -1.0 : 1.0; // the right hand's shoulder towards -X
    const double outwards = ownSide * (blob.wx - head.wx);
    // From the blob the skin leads the other way: -lead.
    if (atBlobCm >= p.handBlobAtFarEndCm || movedCm <= p.handArmLeadCm || !betweenShoulders(p, outwards) ||
        ownSide * lead.dxCm < p.handArmLeadCm || -lead.dyCm > std::abs(lead.dxCm))
        return false;
    traceLine(state, "locate %s: its blob the skin's far end, %.1f cm from its end, leading %.1f cm towards the other shoulder: refused",
              partName(object), movedCm, std::abs(lead.dxCm));
    return true;
}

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
                             const tlPoint &head, const tlPoint &location, const tlRectified &geometry)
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
    if (blobLeadsToOtherShoulder(state, object, head, location, geometry))
        return true;
    if (!betweenShoulders(p, outwards) || -ownSide * lead.dxCm < p.handArmLeadCm || lead.dyCm > std::abs(lead.dxCm))
        return false;
    traceLine(state, "locate %s: its arm leads %.1f cm towards the other shoulder: refused",
              object.type == TL_HL_R_HAND ? "right" : "left", std::abs(lead.dxCm));
    return true;
}

} // namespace

int hlmodule::locateHead(tlTracker *tracker, tlPoint *location, const tlBox *box, tlObject *object,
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

int hlmodule::locateHand(tlTracker *tracker, tlPoint *location, const tlBox *, tlObject *object,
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
    chooseHandColour(tracker, state, *object, true);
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
        if (endsOnOtherHand(state, other, *location) || armLeadsToOtherShoulder(state, *object, other, head, *location, geometry)) {
            *object = unlocated;
            object->status = TL_LOST;
            return TL_LOST;
        }
        traceLine(state, "locate %s: located at (%.1f, %.1f) d %.2f px", name, location->ix, location->iy, location->id);
        judgeHandColour(tracker, state, *object, *location, geometry);
    }
    return status;
}
