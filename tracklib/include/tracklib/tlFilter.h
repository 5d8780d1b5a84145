/* tlFilter.h - normalised-colour filtering, morphology, and colour/disparity fusion. */
#ifndef TRACKLIB_TLFILTER_H
#define TRACKLIB_TLFILTER_H

#include "tlCommon.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The seed's skin bounds (normalised colour, 0-255 scale). */
#define TL_SKIN_NR_MIN 85
#define TL_SKIN_NR_MAX 110
#define TL_SKIN_NG_MIN 70
#define TL_SKIN_NG_MAX 83

/* Writes into `mask` (1 channel, size of `bgr`) 255 where the pixel of `bgr`
 * (3 channels) lies within `bounds`, 0 elsewhere, inside `window` only (NULL:
 * the whole image). Very dark pixels (R+G+B < 30), whose chromaticity is
 * noise, never pass. RETURN 0 or TL_EINVAL. */
int tlFilterColor(const tlImage *bgr, const tlWindow *window,
                  const tlColorBounds *bounds, tlImage *mask);

/* Opening of `mask` in place inside `window`: erosion by a square of side
 * `erodeCoeff`, then dilation by one of side `dilateCoeff` (0 skips a step).
 * RETURN 0 or TL_EINVAL. */
int tlMorph(tlImage *mask, const tlWindow *window, int erodeCoeff, int dilateCoeff);

/* The seed's processing step for one object: colour-filter the tracker's
 * rectified left image in `object->window` into `nrgMask`, and compute the
 * disparity there (d within object->location.id +- object->trackDispRange
 * when the object is tracked, the full stereo range otherwise).
 * tlProcessImagesMorph adds tlMorph into `binMask`. Masks are caller-owned
 * full-frame images. RETURN 0, TL_ENOIMAGES or TL_EINVAL. */
int tlProcessImages(tlTracker *tracker, tlObject *object, tlImage *nrgMask);
int tlProcessImagesMorph(tlTracker *tracker, tlObject *object, tlImage *nrgMask,
                         tlImage *binMask, int erodeCoeff, int dilateCoeff);

/* Histogram of mask pixels against disparity inside `window`: bin k counts
 * the set pixels of `mask` with a valid disparity in
 * [k * binWidthPx, (k + 1) * binWidthPx). `histogram` has `bins` entries,
 * caller-owned. RETURN the index of the fullest bin (the disparity where the
 * filtered colour shows its largest area), or TL_ENOTFOUND when no pixel
 * counted, or TL_EINVAL. */
int tlBuildHistogram(const tlImage *mask, const tlDispImage *disp,
                     const tlWindow *window, double binWidthPx,
                     int *histogram, int bins);

/* Writes into `plane` (1 channel) 255 where `mask` is set and the disparity
 * lies in [minDisp, maxDisp], 0 elsewhere, inside `window`.
 * RETURN the number of pixels set, or TL_EINVAL. */
int tlExtractPlane(const tlDispImage *disp, const tlImage *mask,
                   double minDisp, double maxDisp, const tlWindow *window,
                   tlImage *plane);

/* Searches `window` for the blob of `blobWidth` x `blobHeight` pixels whose
 * fill with mask pixels at disparity dispCenter +- tolerance is the highest
 * (the best-scoring placement, not the first hit as in the seed); the fill
 * must reach `threshold` percent. On success `location` receives the blob's
 * centroid (ix, iy) and the median disparity of its pixels (id), and
 * `confidence` (may be NULL) its fill [%].
 * RETURN 0, TL_ENOTFOUND or TL_EINVAL. */
int tlFindBlob(const tlDispImage *disp, const tlImage *mask,
               int blobWidth, int blobHeight, double dispCenter, double tolerance,
               double threshold, const tlWindow *window,
               tlPoint *location, double *confidence);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLFILTER_H */
