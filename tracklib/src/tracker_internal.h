/* tracker_internal.h - the tlTracker context and helpers shared by trackLib's sources (never installed). */
#ifndef TRACKLIB_TRACKER_INTERNAL_H
#define TRACKLIB_TRACKER_INTERNAL_H

#include <tracklib/trackLib.h>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

/* One region of the current frame whose disparity has been computed. */
struct _tlDispRegion {
    tlWindow window;
    int minDisp;
    int maxDisp;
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

    /* current pair (tlTrackerSetImages), rectified */
    bool hasImages = false;
    double timeMs = 0.0;
    cv::Mat left, right;         /* BGR */
    cv::Mat leftGray, rightGray; /* 8-bit grey, what the matcher reads */

    /* disparity cache: full-frame map and what of it this frame computed */
    cv::Mat disparity; /* CV_32F, TL_DISP_INVALID where not computed */
    std::vector<_tlDispRegion> dispRegions;

    /* registered modules by object type */
    _tlModuleEntry modules[TL_MAX_TYPES];

    /* scratch masks reused by locate/track (full frame, CV_8U) */
    cv::Mat scratchColor, scratchBinary, scratchPlane;
};

/* Records a message for tlTrackerError and returns `code` (printf format). */
int _tlFail(tlTracker *tracker, int code, const char *format, ...)
    __attribute__((format(printf, 3, 4)));

/* Writes a printf-style message into a caller buffer (may be NULL). */
void _tlWriteError(char *err, int errLen, const char *format, ...)
    __attribute__((format(printf, 3, 4)));

/* A cv::Mat header over a caller's view (no copy); built with the view's
 * stride, so windows and ROIs stay correct. */
inline cv::Mat _tlMat(const tlImage &image)
{
    return cv::Mat(image.height, image.width, CV_8UC(image.channels), image.data,
                   static_cast<size_t>(image.stride));
}
inline cv::Mat _tlMat(const tlDispImage &image)
{
    return cv::Mat(image.height, image.width, CV_32F, image.data,
                   static_cast<size_t>(image.stride));
}

/* A view of a cv::Mat (8-bit or float); the Mat keeps the ownership. */
inline tlImage _tlView(cv::Mat &mat)
{
    tlImage view;
    view.width = mat.cols;
    view.height = mat.rows;
    view.stride = static_cast<int>(mat.step[0]);
    view.channels = mat.channels();
    view.data = mat.data;
    return view;
}
inline tlDispImage _tlDispView(cv::Mat &mat)
{
    tlDispImage view;
    view.width = mat.cols;
    view.height = mat.rows;
    view.stride = static_cast<int>(mat.step[0]);
    view.data = reinterpret_cast<float *>(mat.data);
    return view;
}

/* True when the view is non-NULL, has data, a positive size and a stride
 * that holds a row. */
bool _tlValidImage(const tlImage *image, int channels);
bool _tlValidDisp(const tlDispImage *image);

/* `window` clipped to a width x height image; NULL means the whole image.
 * The result may be empty (width or height 0). */
tlWindow _tlClipWindow(const tlWindow *window, int width, int height);

#endif /* TRACKLIB_TRACKER_INTERNAL_H */
