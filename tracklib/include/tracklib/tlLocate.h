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

/* tlLocateStdObject searching past objects already found: the colour
 * pixels inside any of the `excludedCount` volumes `excluded` are ignored
 * (image members only: window ix +- iwidth/2, iy +- iheight/2 [px];
 * disparity id +- idisp/2 [px], idisp <= 0 meaning every disparity), so a
 * small object at about the depth of a large one of its colour (a hand
 * beside a skin-coloured door) is found once the large one is excluded.
 * On TL_OK, `extent` (may be NULL) receives the found object's image window:
 * the blob placements nearly as full as the best along its row and column,
 * so a door larger than the blob is covered whole.
 * RETURN TL_OK, TL_LOST or a negative tlError. */
int tlLocateStdObjectExcluding(tlTracker *tracker, tlPoint *location, const tlBox *box,
                               tlObject *object, const tlBox *excluded, int excludedCount,
                               tlWindow *extent);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLLOCATE_H */
