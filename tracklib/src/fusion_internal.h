/* fusion_internal.h - checks shared by the standard locate and track routines (never installed). */
#ifndef TRACKLIB_FUSION_INTERNAL_H
#define TRACKLIB_FUSION_INTERNAL_H

#include "tracker_internal.h"

/* Below this normalised cross-correlation between a blob in the left image
 * and the right image shifted by the blob's disparity, the blob is not a
 * surface at that disparity. A surface whose true disparity lies outside a
 * narrow searched range still gets matches inside it (the best of wrong
 * shifts) that pass the disparity gate; its correlation at the claimed
 * shift is near 0, a real surface's above 0.8 even with noise and JPEG. */
#define _TL_MIN_PAIR_CORRELATION 0.5

/* The normalised cross-correlation (cv::TM_CCOEFF_NORMED) of the grey patch
 * of `width` x `height` px centred on (location->ix, iy) in the tracker's
 * rectified left image with the right image at the two whole disparities
 * around location->id, the better of the two. RETURN a value in [-1, 1]:
 * 1 when the patch is under 4x4 px inside the images or flat (too small or
 * too uniform to judge),
 * -1 when location->id <= 0. Produces the grey patches it reads (the
 * tracker's images are lazy), hence the non-const tracker. */
double _tlPairCorrelation(tlTracker *tracker, const tlPoint *location, int width, int height);

/* tlFindBlob, also giving the found object's `extent` (may be NULL): the
 * image window of the placements nearly as full as the best one along its
 * row and column, over which the centroid is measured (an object larger
 * than the blob, such as a door, is covered whole). */
int _tlFindBlobExtent(const tlDispImage *disp, const tlImage *mask, int blobWidth, int blobHeight,
                      double dispCenter, double tolerance, double threshold, const tlWindow *window,
                      tlPoint *location, double *confidence, tlWindow *extent);

/* The fewest pixels of a histogram peak's own surface located by
 * _tlSurfaceLocation: a 2x2 clump, the smallest that survives the mask's
 * opening. */
#define _TL_MIN_SURFACE_PIXELS 4

/* The centroid (ix, iy) and median disparity (id) of the mask pixels of
 * `window` within `band` of `disparity`: where one surface's pixels lie in
 * a blob whose plane (the locate tolerance) also took in another's.
 * RETURN TL_SUCCESS, TL_ENOTFOUND under _TL_MIN_SURFACE_PIXELS pixels, or
 * TL_EINVAL. */
int _tlSurfaceLocation(const tlDispImage *disp, const tlImage *mask, const tlWindow *window, double disparity,
                       double band, tlPoint *location);

#endif /* TRACKLIB_FUSION_INTERNAL_H */
