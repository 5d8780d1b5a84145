/* tlCommon.h - trackLib's context (tlTracker), its parameters, and object lifetime. */
#ifndef TRACKLIB_TLCOMMON_H
#define TRACKLIB_TLCOMMON_H

#include "tlTypes.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ----- parameters -----------------------------------------------------------
 * The seed's constants, as defaults (tlParamsDefault) that a YAML file can
 * override (tlParamsLoad). Sizes in cm, disparities in px, fills in %. */
typedef struct tlStereoParams {
    int blockSize;          /* odd matching window side [px]               (seed SVS: 7..11) */
    int numDisparities;     /* full-frame search range [px]                (64)  */
    int minDisparity;       /* smallest disparity searched [px]            (0)   */
    int textureThreshold;   /* reject windows with less texture than this  */
    int uniquenessRatio;    /* reject matches whose runner-up is within this % */
    int subpixel;           /* 1: equiangular sub-pixel refinement         */
    int rangeGuard;         /* also match this many disparities past a
                               requested range (below it, not below 0; above
                               it when it does not start at 0); a pixel is
                               invalid where one there costs under a sixth of
                               the best inside the range, or no more than a
                               good match inside it (within uniquenessRatio,
                               the inside cost at most a quarter of the
                               block's texture: periodic texture); 0: off [px] (8) */
} tlStereoParams;

typedef struct tlParams {
    tlStereoParams stereo;

    tlColorBounds skin;     /* TL_SKIN_NR_MIN.. : 85-110, 70-83 */

    /* standard localisation (tlLocate.h) */
    double locateWidthCm;   /* TL_LOCATE_WIDTH  10 */
    double locateHeightCm;  /* TL_LOCATE_HEIGHT 10 */
    int locateErodeCoeff;   /* TL_LOCATE_ER_COEFF  2 */
    int locateDilateCoeff;  /* TL_LOCATE_DIL_COEFF 4 */
    double locateDispTolerance; /* TL_LOCATE_STD_DISP 4 */
    double locateThreshold;     /* TL_LOCATE_STD_THRES 80 */
    double locateSurfaceBandPx; /* a blob failing its pair correlation is
                                   judged again on its peak's own pixels
                                   within this of the peak; 0: off [px] (1.0) */
    int locateCoreSidePx;       /* a blob failing its pair correlation is
                                   judged again on its central two thirds,
                                   at the threshold times this side over the
                                   patch's (a smaller patch must correlate
                                   better); 0: off [px] (8) */
    int locateShiftPx;          /* a blob failing its pair correlation is
                                   judged again at up to this many whole
                                   pixels nearer and farther (its blocks read
                                   the surface beside it); 0: off [px] (1) */

    /* standard tracking (tlTrack.h) */
    int trackErodeCoeff;    /* TL_TRACK_ER_COEFF  2 */
    int trackDilateCoeff;   /* TL_TRACK_DIL_COEFF 4 */
    double trackHistThreshold;  /* TL_TRACK_HIST_THRESHOLD 0.66 */
    double trackDispRange;      /* TL_TRACK_DISP_RANGE 2 */
    double trackThreshold;      /* TL_TRACK_MIN_THRESHOLD 30 */
    double trackWinExtraCm;     /* margin around the object in its window (15) */
    double occludedWinScale;    /* window growth once occluded (2.0) */

    /* object differentiation (tlUtility.h) */
    double minDispDiff;     /* TL_MIN_DISP_DIFF 2 */
    double minDistCm;       /* TL_MIN_DIST 15 */
} tlParams;

/* Fills `params` with the seed's defaults. */
void tlParamsDefault(tlParams *params);

/* Overrides the members of `params` named in the YAML file at `path`
 * (OpenCV FileStorage YAML; unknown keys are an error, missing keys keep
 * their value). RETURN 0, TL_EIO or TL_EFORMAT; on failure a message is
 * written to `err` (at most errLen bytes, may be NULL). */
int tlParamsLoad(const char *path, tlParams *params, char *err, int errLen);

/* ----- the tracker context --------------------------------------------------
 * Holds the calibration, the current rectified pair, the disparity cache and
 * the registered modules. Not thread-safe; use one per thread. */
typedef struct tlTracker tlTracker;

/* RETURN a new tracker with a copy of `params` (NULL: defaults), or NULL when
 * out of memory. Free with tlTrackerDestroy. */
tlTracker *tlTrackerCreate(const tlParams *params);
void tlTrackerDestroy(tlTracker *tracker);

/* The parameters in use (owned by the tracker; may be modified in place). */
tlParams *tlTrackerParams(tlTracker *tracker);

/* The message for the last failure, "" if none; owned by the tracker. */
const char *tlTrackerError(const tlTracker *tracker);

/* Gives the tracker the next stereo pair, taken at `tMs`. Both views are
 * BGR (3 channels) of the calibration's size; they are rectified into the
 * tracker's own buffers (the caller may reuse its buffers at once) and the
 * disparity cache is emptied. RETURN 0, TL_EINVAL, TL_ESIZE or TL_ENOCALIB. */
int tlTrackerSetImages(tlTracker *tracker, const tlImage *left,
                       const tlImage *right, double tMs);

/* As tlTrackerSetImages, but the views are read in place, not copied (a
 * 640x480 pair is 1.8 MB a frame): the caller keeps both buffers valid and
 * unchanged until the next tlTrackerSetImages / tlTrackerShareImages or
 * tlTrackerDestroy; the tracker never writes them. When the calibration
 * needs no rectification, tlTrackerLeftImage's view is the caller's left
 * buffer. RETURN as tlTrackerSetImages. */
int tlTrackerShareImages(tlTracker *tracker, const tlImage *left,
                         const tlImage *right, double tMs);

/* Views of the current rectified left/right images (BGR) owned by the
 * tracker, valid until the next tlTrackerSetImages. RETURN 0 or TL_ENOIMAGES. */
int tlTrackerLeftImage(tlTracker *tracker, tlImage *view);
int tlTrackerRightImage(tlTracker *tracker, tlImage *view);

/* Like tlTrackerLeftImage, but only `window` (NULL: all) is rectified for
 * the call: the view spans the frame, and only that part may be read. What a
 * module's colour filter on one window needs, at the cost of that window. */
int tlTrackerLeftWindow(tlTracker *tracker, const tlWindow *window, tlImage *view);

/* Timestamp of the current pair [ms]. */
double tlTrackerTime(const tlTracker *tracker);

/* ----- objects ----------------------------------------------------------- */

/* RETURN a new object of `type` with the tracker's defaults (skin colour,
 * locate/track thresholds and coefficients, status TL_INIT), or NULL.
 * `tracker` may be NULL: then the seed's defaults are used.
 * Free with tlObjectDestroy. */
tlObject *tlObjectCreate(const tlTracker *tracker, tlObjectType type);
void tlObjectDestroy(tlObject *object);

/* Resets `object` in place to the defaults of tlObjectCreate. */
void tlObjectInit(const tlTracker *tracker, tlObject *object, tlObjectType type);

/* Point and box helpers: zero-filled values (C has no constructors). */
tlPoint tlPointMake(double wx, double wy, double wz);
tlBox tlBoxMake(double wx, double wy, double wz,
                double wwidth, double wheight, double wdepth);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLCOMMON_H */
