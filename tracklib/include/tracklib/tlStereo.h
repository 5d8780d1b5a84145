/* tlStereo.h - block-matching disparity, windowed (tracking) or full-frame (localisation). */
#ifndef TRACKLIB_TLSTEREO_H
#define TRACKLIB_TLSTEREO_H

#include "tlCommon.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Fills `params` with the defaults (block 15, 64 disparities from 0,
 * texture and uniqueness rejection on, sub-pixel on, range guard 8). */
void tlStereoParamsDefault(tlStereoParams *params);

/* Computes disparity d = u_left - u_right for the pixels of `window` of the
 * rectified grey pair, searching d in [minDisp, maxDisp] (integers, inclusive).
 * `window` NULL means the whole frame. Pixels of `out` inside the window are
 * written (sub-pixel when params->subpixel), TL_DISP_INVALID where the block
 * has too little texture, the best match is not unique, the block leaves
 * the image, or a disparity up to params->rangeGuard past the range matches
 * at under a sixth of the cost of the best inside it, or at no more than a good
 * match inside it (a periodic texture's aliases; see tlStereoParams) (the
 * surface is not in the range); pixels outside the window are not touched.
 * `left`, `right`: 1 channel, same size; `out` the same size, caller-owned.
 * RETURN 0 or TL_EINVAL. */
int tlStereoCompute(const tlImage *left, const tlImage *right,
                    const tlWindow *window, int minDisp, int maxDisp,
                    const tlStereoParams *params, tlDispImage *out);

/* Disparity of the tracker's current pair inside `window` (NULL: full frame)
 * for d in [minDisp, maxDisp], computed once per frame and cached: a request
 * that the cache already covers costs nothing. `view` receives the tracker's
 * full-frame map (valid until the next tlTrackerSetImages); only the
 * requested window is meaningful. RETURN 0, TL_ENOIMAGES or TL_EINVAL. */
int tlTrackerDisparity(tlTracker *tracker, const tlWindow *window,
                       int minDisp, int maxDisp, tlDispImage *view);

/* tlTrackerDisparity for the set pixels of `mask` (1 channel, the frame's
 * size) inside `window`: the window is matched in strips of rows, each over
 * its own bounding box of the mask (strips without a set pixel are
 * skipped). A pixel's disparity does not depend on the window it is matched
 * in, so every set pixel reads what matching the whole window gives; the
 * window's other pixels are not meaningful. RETURN as tlTrackerDisparity. */
int tlTrackerMaskedDisparity(tlTracker *tracker, const tlImage *mask, const tlWindow *window,
                             int minDisp, int maxDisp, tlDispImage *view);

/* A module's own matching of the tracker's current pair: disparity inside
 * `window` for d in [minDisp, maxDisp] with `params` (NULL: the tracker's),
 * written into the caller's full-frame `out` and NOT cached (the cache keeps
 * the tracker's own block size and ranges). Only the window's pixels are
 * rectified and converted to grey. RETURN 0, TL_ENOIMAGES or TL_EINVAL. */
int tlTrackerMatchWindow(tlTracker *tracker, const tlWindow *window, int minDisp,
                         int maxDisp, const tlStereoParams *params, tlDispImage *out);

/* One disparity for the set pixels of `mask` (1 channel, the frame's size)
 * inside `window` (NULL: the frame), matched as one region: the d in
 * [minDisp, maxDisp] that minimises the mean over the region's pixels and
 * the three colour channels of min(|left - right(u - d)|, costCap) (the
 * right view interpolated linearly between columns), searched at whole
 * pixels, then at eighths of a pixel within one pixel of the best, then
 * refined by the parabola through the best eighth and its neighbours. For
 * a small surface that is the nearest thing around it (a hand in front of
 * the body): blocks narrower than it have too little texture, and blocks
 * wider take the disparity of what lies beside it. Pixels whose match
 * leaves the image are not counted. Writes *disparity [px] and, when `cost`
 * is not NULL, *cost (grey levels). RETURN 0, TL_ENOTFOUND (no set pixel),
 * TL_ENOIMAGES or TL_EINVAL. */
int tlTrackerMatchRegion(tlTracker *tracker, const tlImage *mask, const tlWindow *window, int minDisp,
                         int maxDisp, int costCap, double *disparity, double *cost);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLSTEREO_H */
