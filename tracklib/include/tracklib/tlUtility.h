/* tlUtility.h - conversions between the image (u, v, d) and world (cm) frames, and point helpers. */
#ifndef TRACKLIB_TLUTILITY_H
#define TRACKLIB_TLUTILITY_H

#include "tlCalib.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Pure conversions with an explicit geometry (no tracker needed).
 * Image -> world needs d > 0; RETURN 0 or TL_EINVAL. `src` and `dest` may be
 * the same point; only the target frame's members of `dest` are written. */
int tlImage2WorldGeom(const tlRectified *geometry, const tlPoint *src, tlPoint *dest);
/* World -> image needs the point in front of the camera; RETURN 0 or TL_EINVAL. */
int tlWorld2ImageGeom(const tlRectified *geometry, const tlPoint *src, tlPoint *dest);

/* The seed's names, using the tracker's calibration (CONTRACTS.md section 1).
 * RETURN 0, TL_ENOCALIB or TL_EINVAL. */
int tlImage2World(const tlTracker *tracker, const tlPoint *src, tlPoint *dest);
int tlWorld2Image(const tlTracker *tracker, const tlPoint *src, tlPoint *dest);

/* Updates the world members of `box` from its image members (centre and
 * extents at the centre's depth; wdepth from the disparity extent), and the
 * reverse. RETURN 0, TL_ENOCALIB or TL_EINVAL. */
int tlBox2World(const tlTracker *tracker, tlBox *box);
int tlBox2Image(const tlTracker *tracker, tlBox *box);

/* Size conversions at a given disparity: cm -> px and px -> cm (the seed's
 * empirical TL_SCALE_W2I / TL_SCALE_I2W, now from the calibration). */
double tlScaleWorld2Image(const tlRectified *geometry, double lengthCm, double disparityPx);
double tlScaleImage2World(const tlRectified *geometry, double lengthPx, double disparityPx);

/* RETURN 1 when the two locations are the same physical entity (closer than
 * params->minDistCm in the world, or, without world coordinates, image
 * positions overlapping within params->minDispDiff of disparity), else 0. */
int tlSameObject(const tlTracker *tracker, const tlPoint *location1, const tlPoint *location2);

/* RETURN the distance between the points in the image plane [px] (disparity
 * is ignored, as in the seed). */
double tlDistanceBetween(const tlPoint *location1, const tlPoint *location2);

/* Copies `src` to `dest`. */
void tlCopyPoint(const tlPoint *src, tlPoint *dest);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLUTILITY_H */
