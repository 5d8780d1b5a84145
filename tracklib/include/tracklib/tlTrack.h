/* tlTrack.h - object tracking: search a window around the predicted position. */
#ifndef TRACKLIB_TLTRACK_H
#define TRACKLIB_TLTRACK_H

#include "tlCommon.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Weight of a newly measured image velocity against the previous estimate
 * in standard tracking: a light damping that follows a change of motion
 * within two or three frames but does not amplify one noisy displacement.
 * A module that moves a tracked object's location corrects its velocity by
 * as much, as the tracker would have. */
#define TL_TRACK_VELOCITY_NEW_WEIGHT 0.7

/* Main tracking entry: calls the routine registered for `type`, TL_STD's
 * being tlTrackStdObject. `object` must have been located (status TL_OK or
 * TL_OCCLUDED). On return `object->status` says what happened and
 * `object->shapeChange` holds the change of apparent area [%] (the seed's
 * return value). RETURN the new status (TL_OK, TL_OCCLUDED or TL_LOST), or a
 * negative tlError. */
int tlTrack(tlTracker *tracker, tlPoint *location, tlObjectType type,
            tlObject *object, void *objectParam);

/* Standard tracking (the seed's figure 5.4): predict the position from the
 * last location and image velocity at the tracker's current time, process
 * only a window of the object's size plus object->trackWinExtraCm around it
 * with disparity within +- object->trackDispRange of the prediction, and
 * accept the best blob whose fill reaches object->trackThreshold. A miss
 * makes the object TL_OCCLUDED and the next window params->occludedWinScale
 * times larger; a second miss makes it TL_LOST (then tlLocate it again).
 * RETURN TL_OK, TL_OCCLUDED, TL_LOST or a negative tlError. */
int tlTrackStdObject(tlTracker *tracker, tlPoint *location, tlObject *object);

/* Receives one line per step of tlTrackStdObject's search (the prediction,
 * the disparity range, the histogram over it and the plane's centre; the
 * blob found, its fill and pair correlation, or why it missed), for tracing
 * what the tracker measured on a frame. `user` is passed back unchanged.
 * NULL (the default): off, nothing is formatted. */
typedef void (*tlTraceFn)(void *user, const char *line);
void tlTrackerSetTrace(tlTracker *tracker, tlTraceFn trace, void *user);

/* The image position (u, v, d) tlTrackStdObject predicts for `object` at
 * time `tMs` [ms]: its last location moved by its image velocity (no move
 * for a time before its last). */
void tlTrackPredict(const tlObject *object, double tMs, double predicted[3]);

/* The window tlTrackStdObject would process for `object` at time `tMs`
 * (prediction plus margin, clipped to the image). RETURN 0 or a tlError. */
int tlTrackWindow(const tlTracker *tracker, const tlObject *object, double tMs,
                  tlWindow *window);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLTRACK_H */
