#include "module_rules.h"

#include <hmlib/hlHuman.h>

#include <tracklib/tlCalib.h>
#include <tracklib/tlUtility.h>

#include <cmath>

namespace hlmodule {

bool onFace(const hlModuleParams &p, const tlPoint &point, const tlPoint &head)
{
    return std::abs(point.wx - head.wx) < p.headWidthCm / 2.0 && std::abs(point.wy - head.wy) < p.headHeightCm / 2.0;
}

const tlPoint *measuredHand(const hlObject &hand)
{
    return hand.present() && hand.trackerObject().status == TL_OK ? &hand.trackerObject().location : nullptr;
}

void correctLocation(hlModule::State &state, tlTracker *tracker, tlObject *object, tlPoint *location,
                     const tlPoint *head, const tlPoint *otherHand)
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

const char *partName(const tlObject &object)
{
    return object.type == TL_HL_HEAD ? "head" : object.type == TL_HL_R_HAND ? "right" : "left";
}

void rememberWholeHead(hlModule::State &state, const tlObject &head)
{
    if (head.confidence < state.params.locateHeadFillPct || head.location.id <= 0.0)
        return;
    state.headWholeAreaPx = head.areaPx;
    state.headWholeDispPx = head.location.id;
}

double imageSeparationCm(const tlRectified &geometry, const tlPoint &a, const tlPoint &b)
{
    return tlScaleImage2World(&geometry, std::hypot(a.ix - b.ix, a.iy - b.iy), a.id);
}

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

int rejectTrack(const hlModule::State &state, tlObject *object, const tlObject &before, const char *rule)
{
    traceLine(state, "track %s: (%.1f, %.1f) d %.2f px refused: %s", partName(*object),
              object->location.ix, object->location.iy, object->location.id, rule);
    return rejectTrack(object, before);
}

} // namespace hlmodule
