/* tlModule.h - registration of model-specific locate/track routines by object type. */
#ifndef TRACKLIB_TLMODULE_H
#define TRACKLIB_TLMODULE_H

#include "tlCommon.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A module's routines. They receive the tracker (so they can call the
 * standard routines and tlFilter/tlStereo), the caller's `objectParam` and
 * the `moduleData` given at registration. Same returns as tlLocate/tlTrack. */
typedef int (*tlLocateFn)(tlTracker *tracker, tlPoint *location, const tlBox *box,
                          tlObject *object, void *objectParam, void *moduleData);
typedef int (*tlTrackFn)(tlTracker *tracker, tlPoint *location, tlObject *object,
                         void *objectParam, void *moduleData);

/* Routes tlLocate/tlTrack for `type` to `locate`/`track` (either may be NULL
 * to keep the standard routine). Registering again replaces the routines.
 * TL_STD can be overridden too. `moduleData` is not owned by the tracker.
 * RETURN 0 or TL_EINVAL (type out of range). */
int tlRegisterModule(tlTracker *tracker, tlObjectType type, tlLocateFn locate,
                     tlTrackFn track, void *moduleData);

/* Restores the standard routines for `type`. RETURN 0 or TL_EINVAL. */
int tlUnregisterModule(tlTracker *tracker, tlObjectType type);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLMODULE_H */
