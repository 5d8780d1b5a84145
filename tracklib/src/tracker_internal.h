/* tracker_internal.h - the tlTracker context and helpers shared by trackLib's sources (never installed). */
#ifndef TRACKLIB_TRACKER_INTERNAL_H
#define TRACKLIB_TRACKER_INTERNAL_H

#include <tracklib/trackLib.h>
#include <tracklib/tlOpenCV.h>

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

/* One region of the current frame whose disparity has been computed. */
struct _tlDispRegion {
    tlWindow window;
    int minDisp;
    int maxDisp;
};

/* Which tiles of one lazily produced full-frame image exist this frame:
 * one flag per kWidth x kHeight px tile (small, so a window costs little
 * more than itself; the map is cleared once per frame). */
struct _tlTiles {
    static constexpr int kWidth = 16, kHeight = 8;
    int cols = 0, rows = 0;
    std::vector<unsigned char> done; /* rows x cols, 1 = produced */
    /* Sizes the map for a width x height image, every tile `produced` or not. */
    void reset(int width, int height, bool produced)
    {
        cols = (width + kWidth - 1) / kWidth;
        rows = (height + kHeight - 1) / kHeight;
        done.assign(static_cast<size_t>(cols) * rows, produced ? 1 : 0);
    }
};

/* tlTrackerMatchRegion's buffers, kept between calls (a frame makes some
 * 36 small calls): the region's row runs (x1 exclusive) and the rows its
 * costs are summed over (region_match.cpp). */
struct _tlRegionScratch {
    struct Run {
        int y, x0, x1;
    };
    std::vector<Run> runs, clippedRuns;
    std::vector<uint8_t> left, clippedLeft, right;
    std::vector<int16_t> a, b;
    std::vector<double> wholeCosts;
};

struct _tlModuleEntry {
    tlLocateFn locate = nullptr;
    tlTrackFn track = nullptr;
    void *data = nullptr;
};

struct tlTracker {
    tlParams params{};
    std::string error;

    /* calibration (tlTrackerSetCalib) */
    bool hasCalib = false;
    tlCalib calib{};
    tlRectified geometry{};
    bool needsRemap = false; /* false for a pair that is already rectified */
    cv::Mat map1x, map1y, map2x, map2y;

    /* current pair (tlTrackerSetImages). Rectification and grey conversion
     * are lazy: only the regions something reads are produced (a tracking
     * frame reads a few windows), each once per frame; the tile maps say
     * what is done. Read these images through _tlEnsure* only. */
    bool hasImages = false;
    double timeMs = 0.0;
    cv::Mat rawLeft, rawRight;   /* BGR as given, kept only when remapping */
    cv::Mat left, right;         /* BGR, rectified where leftDone/rightDone say */
    /* The pair as given is the caller's buffers (tlTrackerShareImages):
     * rawLeft/rawRight, or left/right when no remap is needed, are headers
     * over them, never written, and let go of before the next pair. */
    bool imagesShared = false;
    cv::Mat leftGray, rightGray; /* 8-bit grey, what the matcher reads */
    _tlTiles leftDone, rightDone, leftGrayDone, rightGrayDone;

    /* disparity cache: full-frame map and what of it this frame computed */
    cv::Mat disparity; /* CV_32F, TL_DISP_INVALID where not computed */
    std::vector<_tlDispRegion> dispRegions;
    /* every window written this frame: the next frame resets only these */
    std::vector<tlWindow> dispWritten;

    /* registered modules by object type */
    _tlModuleEntry modules[TL_MAX_TYPES];

    /* scratch masks reused by locate/track (full frame, CV_8U) */
    cv::Mat scratchColor, scratchBinary, scratchPlane;

    /* tlLocateStdObject's opened colour mask of this frame over
     * locateMaskWindow (CV_8U, full frame), for a later search of the same
     * window, bounds and opening: the search behind a rejected candidate
     * filters the same pixels again otherwise. tlTrackerSetImages and
     * tlTrackerSetCalib invalidate it. */
    cv::Mat locateMask;
    bool locateMaskValid = false;
    tlWindow locateMaskWindow{};
    tlColorBounds locateMaskColor{};
    int locateMaskErode = 0, locateMaskDilate = 0;

    _tlRegionScratch regionScratch;

    /* tlTrackerSetTrace's function and its argument (NULL: off) */
    tlTraceFn trace = nullptr;
    void *traceUser = nullptr;
};

/* Makes the current rectified images valid over `rect` (clipped to the
 * image): the BGR left or right view, or their grey versions (which need the
 * BGR first). Each pixel is produced at most once per frame, with exactly
 * the values a full-frame cv::remap / cv::cvtColor gives. Needs hasImages. */
void _tlEnsureBgr(tlTracker *tracker, bool rightView, const cv::Rect &rect);
void _tlEnsureGray(tlTracker *tracker, bool rightView, const cv::Rect &rect);

/* The rectified left BGR image, full frame, made valid inside `window`
 * (clipped; NULL: the whole frame); only that part may be read. For the
 * standard routines' colour filter. Needs hasImages. */
tlImage _tlLeftView(tlTracker *tracker, const tlWindow *window);

/* Records a message for tlTrackerError and returns `code` (printf format). */
int _tlFail(tlTracker *tracker, int code, const char *format, ...)
    __attribute__((format(printf, 3, 4)));

/* One printf-style line to the tracker's trace (tlTrackerSetTrace); nothing
 * is formatted while none is set. */
void _tlTrace(const tlTracker *tracker, const char *format, ...) __attribute__((format(printf, 2, 3)));

/* Writes a printf-style message into a caller buffer (may be NULL). */
void _tlWriteError(char *err, int errLen, const char *format, ...)
    __attribute__((format(printf, 3, 4)));

/* Views between cv::Mat and trackLib images, no copy (tlOpenCV.h, the
 * public C++ helpers; these are the spellings src/ uses). */
inline cv::Mat _tlMat(const tlImage &image) { return tlMatView(image); }
inline cv::Mat _tlMat(const tlDispImage &image) { return tlMatView(image); }
inline tlImage _tlView(cv::Mat &mat) { return tlImageView(mat); }
inline tlDispImage _tlDispView(cv::Mat &mat) { return tlDispView(mat); }

/* True when the view is non-NULL, has data, a positive size and a stride
 * that holds a row. */
bool _tlValidImage(const tlImage *image, int channels);
bool _tlValidDisp(const tlDispImage *image);

/* `window` clipped to a width x height image; NULL means the whole image.
 * The result may be empty (width or height 0). */
tlWindow _tlClipWindow(const tlWindow *window, int width, int height);

#endif /* TRACKLIB_TRACKER_INTERNAL_H */
