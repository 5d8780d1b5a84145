/// @file module_rules.h - what hmLib's localisation and tracking files share, and the module's four callbacks.
#ifndef HMLIB_MODULE_RULES_H
#define HMLIB_MODULE_RULES_H

#include "module_internal.h"

#include <hmlib/hlObject.h>

#include <tracklib/tlCommon.h>

namespace hlmodule {

// Half the disparity range [px] of a found candidate's pixels left out of
// the search past it: a flat door or cabinet front measures within about
// 1 px of its median; a hand 4 px nearer (40 cm in front at 2 m) keeps its
// pixels.
constexpr double kExcludedDispPx = 2.0;

// Whether a point (world, cm) lies before the face: inside the head's
// width and height around its centre, at any depth.
bool onFace(const hlModuleParams &p, const tlPoint &point, const tlPoint &head);

// A hand's measured location (world members) while it is tracked, else NULL.
const tlPoint *measuredHand(const hlObject &hand);

// Corrects a found or tracked part's world location: the head's colour,
// far face depth and row measured (module_head.cpp); a hand's point moved
// to the end of its arm (findHandEnd, given `head`) and its depth to its
// skin (refineHandDepth); then either moved from its visible surface to
// the part's centre. The tracker's image members stay where trackLib put
// them.
void correctLocation(hlModule::State &state, tlTracker *tracker, tlObject *object, tlPoint *location,
                     const tlPoint *head = nullptr, const tlPoint *otherHand = nullptr);

// Filters a tracked part's reported distance along its viewing ray beyond
// farDepthFromCm (hlModuleParams::farDepthNoisePx): `location`'s world
// members only; the tracker's object keeps its measurement.
void filterFarDepth(hlModule::State &state, tlTracker *tracker, const tlObject &object, tlPoint &location);

// The traced name of a tracked part.
const char *partName(const tlObject &object);

// Records the head's blob as whole when it fills as much as a located head must.
void rememberWholeHead(hlModule::State &state, const tlObject &head);

// The distance [cm] between two image points at a's depth.
double imageSeparationCm(const tlRectified &geometry, const tlPoint &a, const tlPoint &b);

// A tracking result that breaks a rule becomes a miss, as tlTrackStdObject
// records one: the last location kept, first occluded, then lost.
int rejectTrack(tlObject *object, const tlObject &before);

// rejectTrack with the refusing `rule` traced (hlModule::setTrace).
int rejectTrack(const hlModule::State &state, tlObject *object, const tlObject &before, const char *rule);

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

// The callbacks registered with trackLib (tlRegisterModule) for the head
// and for either hand (module_locate.cpp, module_track_head.cpp,
// module_track_hand.cpp).
int locateHead(tlTracker *tracker, tlPoint *location, const tlBox *box, tlObject *object, void *objectParam,
               void *moduleData);
int locateHand(tlTracker *tracker, tlPoint *location, const tlBox *box, tlObject *object, void *objectParam,
               void *moduleData);
int trackHead(tlTracker *tracker, tlPoint *location, tlObject *object, void *objectParam, void *moduleData);
int trackHand(tlTracker *tracker, tlPoint *location, tlObject *object, void *objectParam, void *moduleData);

} // namespace hlmodule

#endif // HMLIB_MODULE_RULES_H
