/* tlLocate.h - object localisation: search a volume for an object of a colour. */
#ifndef TRACKLIB_TLLOCATE_H
#define TRACKLIB_TLLOCATE_H

#include "tlCommon.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Main localisation entry: calls the routine registered for `type`
 * (tlRegisterModule), TL_STD's being tlLocateStdObject.
 * `box`: the volume to search, by its image members (ix, iy, iwidth,
 * iheight; id +- idisp/2 for disparity; use tlBox2Image for a world box);
 * NULL searches the whole frame over the full stereo range.
 * `objectParam` is passed to the module untouched (hmLib passes its hlHuman).
 * On success `location` and `object` (status, location, window, confidence,
 * size) are updated. RETURN the object status (TL_OK or TL_LOST), or a
 * negative tlError (message in tlTrackerError). */
int tlLocate(tlTracker *tracker, tlPoint *location, tlObjectType type,
             const tlBox *box, tlObject *object, void *objectParam);

/* Standard localisation (the seed's figure 5.2): colour-filter the box,
 * compute disparity over it, build the colour/disparity histogram and, for
 * every peak from the nearest (largest disparity) back, look for a blob of
 * the object's size in that disparity plane; the nearest qualifying blob
 * (fill >= object->locateThreshold) wins.
 * RETURN TL_OK, TL_LOST or a negative tlError. */
int tlLocateStdObject(tlTracker *tracker, tlPoint *location, const tlBox *box,
                      tlObject *object);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLLOCATE_H */
