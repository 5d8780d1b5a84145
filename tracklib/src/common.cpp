/* common.cpp - the tracker context, its parameters and the object lifetime. */
#include "tracker_internal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <new>

static std::string _tlFormat(const char *format, va_list args)
{
    char buffer[1024];
    std::vsnprintf(buffer, sizeof buffer, format, args);
    return buffer;
}

int _tlFail(tlTracker *tracker, int code, const char *format, ...)
{
    if (tracker) {
        va_list args;
        va_start(args, format);
        tracker->error = _tlFormat(format, args);
        va_end(args);
    }
    return code;
}

void _tlWriteError(char *err, int errLen, const char *format, ...)
{
    if (!err || errLen <= 0)
        return;
    va_list args;
    va_start(args, format);
    std::vsnprintf(err, static_cast<size_t>(errLen), format, args);
    va_end(args);
}

void _tlTrace(const tlTracker *tracker, const char *format, ...)
{
    if (!tracker || !tracker->trace)
        return;
    char line[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(line, sizeof line, format, args);
    va_end(args);
    tracker->trace(tracker->traceUser, line);
}

void tlTrackerSetTrace(tlTracker *tracker, tlTraceFn trace, void *user)
{
    if (!tracker)
        return;
    tracker->trace = trace;
    tracker->traceUser = trace ? user : nullptr;
}

bool _tlValidImage(const tlImage *image, int channels)
{
    return image && image->data && image->width > 0 && image->height > 0 &&
           (channels == 0 || image->channels == channels) &&
           (image->channels == 1 || image->channels == 3) &&
           image->stride >= image->width * image->channels;
}

bool _tlValidDisp(const tlDispImage *image)
{
    return image && image->data && image->width > 0 && image->height > 0 &&
           image->stride >= image->width * static_cast<int>(sizeof(float));
}

tlWindow _tlClipWindow(const tlWindow *window, int width, int height)
{
    if (!window)
        return tlWindow{0, 0, width, height};
    int x0 = std::max(window->x, 0);
    int y0 = std::max(window->y, 0);
    int x1 = std::min(window->x + window->width, width);
    int y1 = std::min(window->y + window->height, height);
    return tlWindow{x0, y0, std::max(x1 - x0, 0), std::max(y1 - y0, 0)};
}

void tlParamsDefault(tlParams *params)
{
    if (!params)
        return;
    std::memset(params, 0, sizeof *params);
    tlStereoParamsDefault(&params->stereo);
    params->skin = tlColorBounds{TL_SKIN_NR_MIN, TL_SKIN_NR_MAX, TL_SKIN_NG_MIN, TL_SKIN_NG_MAX};
    params->locateWidthCm = 10.0;
    params->locateHeightCm = 10.0;
    params->locateErodeCoeff = 2;
    params->locateDilateCoeff = 4;
    params->locateDispTolerance = 4.0;
    params->locateThreshold = 80.0;
    params->locateSurfaceBandPx = 1.0;
    params->locateCoreSidePx = 8;
    params->locateShiftPx = 1;
    params->trackErodeCoeff = 2;
    params->trackDilateCoeff = 4;
    params->trackHistThreshold = 0.66;
    params->trackDispRange = 2.0;
    params->trackThreshold = 30.0;
    params->trackWinExtraCm = 15.0;
    params->occludedWinScale = 2.0;
    params->minDispDiff = 2.0;
    params->minDistCm = 15.0;
}

tlTracker *tlTrackerCreate(const tlParams *params)
{
    tlTracker *tracker = new (std::nothrow) tlTracker();
    if (!tracker)
        return nullptr;
    if (params)
        tracker->params = *params;
    else
        tlParamsDefault(&tracker->params);
    return tracker;
}

void tlTrackerDestroy(tlTracker *tracker)
{
    delete tracker;
}

tlParams *tlTrackerParams(tlTracker *tracker)
{
    return tracker ? &tracker->params : nullptr;
}

const char *tlTrackerError(const tlTracker *tracker)
{
    return tracker ? tracker->error.c_str() : "no tracker";
}

/* Produces the missing tiles of `tiles` that meet `rect` (clipped to
 * width x height) with `produce(region)`: one call for the whole tile span
 * when nothing of it exists yet (the usual case, a new window), otherwise one
 * per run of missing tiles along each tile row. */
template <typename Produce>
static void _tlProduceTiles(_tlTiles &tiles, const cv::Rect &rect, int width, int height,
                            Produce produce)
{
    const cv::Rect clipped = rect & cv::Rect(0, 0, width, height);
    if (clipped.empty())
        return;
    const int tx0 = clipped.x / _tlTiles::kWidth, tx1 = (clipped.x + clipped.width - 1) / _tlTiles::kWidth + 1;
    const int ty0 = clipped.y / _tlTiles::kHeight, ty1 = (clipped.y + clipped.height - 1) / _tlTiles::kHeight + 1;
    auto flag = [&](int tx, int ty) -> unsigned char & {
        return tiles.done[static_cast<size_t>(ty) * tiles.cols + tx];
    };
    auto region = [&](int x0, int y0, int x1, int y1) {
        const cv::Rect tilesRect(x0 * _tlTiles::kWidth, y0 * _tlTiles::kHeight,
                                 (x1 - x0) * _tlTiles::kWidth, (y1 - y0) * _tlTiles::kHeight);
        return tilesRect & cv::Rect(0, 0, width, height);
    };
    bool noneDone = true;
    for (int ty = ty0; ty < ty1 && noneDone; ++ty)
        for (int tx = tx0; tx < tx1; ++tx)
            if (flag(tx, ty)) {
                noneDone = false;
                break;
            }
    if (noneDone) {
        produce(region(tx0, ty0, tx1, ty1));
    } else {
        for (int ty = ty0; ty < ty1; ++ty)
            for (int tx = tx0; tx < tx1;) {
                if (flag(tx, ty)) {
                    ++tx;
                    continue;
                }
                int runEnd = tx + 1;
                while (runEnd < tx1 && !flag(runEnd, ty))
                    ++runEnd;
                produce(region(tx, ty, runEnd, ty + 1));
                tx = runEnd;
            }
    }
    for (int ty = ty0; ty < ty1; ++ty)
        std::fill_n(&flag(tx0, ty), tx1 - tx0, static_cast<unsigned char>(1));
}

void _tlEnsureBgr(tlTracker *tracker, bool rightView, const cv::Rect &rect)
{
    cv::Mat &out = rightView ? tracker->right : tracker->left;
    const cv::Mat &raw = rightView ? tracker->rawRight : tracker->rawLeft;
    const cv::Mat &mapA = rightView ? tracker->map2x : tracker->map1x;
    const cv::Mat &mapB = rightView ? tracker->map2y : tracker->map1y;
    _tlProduceTiles(rightView ? tracker->rightDone : tracker->leftDone, rect, out.cols, out.rows,
                    [&](const cv::Rect &region) {
                        /* Each output pixel depends only on its map entries
                         * and the whole source: a region of the maps gives
                         * exactly the full remap's pixels there. */
                        cv::Mat target = out(region);
                        cv::remap(raw, target, mapA(region), mapB(region), cv::INTER_LINEAR);
                    });
}

void _tlEnsureGray(tlTracker *tracker, bool rightView, const cv::Rect &rect)
{
    cv::Mat &bgr = rightView ? tracker->right : tracker->left;
    cv::Mat &gray = rightView ? tracker->rightGray : tracker->leftGray;
    _tlProduceTiles(rightView ? tracker->rightGrayDone : tracker->leftGrayDone, rect, gray.cols,
                    gray.rows, [&](const cv::Rect &region) {
                        _tlEnsureBgr(tracker, rightView, region);
                        cv::Mat target = gray(region);
                        cv::cvtColor(bgr(region), target, cv::COLOR_BGR2GRAY);
                    });
}

tlImage _tlLeftView(tlTracker *tracker, const tlWindow *window)
{
    const tlWindow clipped = _tlClipWindow(window, tracker->left.cols, tracker->left.rows);
    _tlEnsureBgr(tracker, false, cv::Rect(clipped.x, clipped.y, clipped.width, clipped.height));
    return _tlView(tracker->left);
}

namespace {

/* tlTrackerSetImages and tlTrackerShareImages: the checks, then the pair
 * copied (`share` false) or read in place, and the frame's caches reset. */
int setImages(tlTracker *tracker, const tlImage *left, const tlImage *right, double tMs, bool share)
{
    if (!tracker)
        return TL_EINVAL;
    if (!tracker->hasCalib)
        return _tlFail(tracker, TL_ENOCALIB, "no calibration: call tlTrackerSetCalib first");
    if (!_tlValidImage(left, 3) || !_tlValidImage(right, 3))
        return _tlFail(tracker, TL_EINVAL, "stereo pair must be two valid BGR views");
    const tlRectified &geom = tracker->geometry;
    if (left->width != right->width || left->height != right->height)
        return _tlFail(tracker, TL_ESIZE, "left image is %dx%d but right image is %dx%d",
                       left->width, left->height, right->width, right->height);
    if (left->width != tracker->calib.imageWidth || left->height != tracker->calib.imageHeight)
        return _tlFail(tracker, TL_ESIZE, "images are %dx%d but the calibration is for %dx%d",
                       left->width, left->height, tracker->calib.imageWidth,
                       tracker->calib.imageHeight);
    const int width = geom.width, height = geom.height;
    /* Copied, the caller may reuse its buffers at once (one memcpy per
     * view); shared, the views are the pair. Everything else waits until a
     * region is read. A shared pair's headers are let go of first: copying
     * into them would write the caller's old buffers. */
    if (tracker->imagesShared) {
        tracker->rawLeft.release();
        tracker->rawRight.release();
        tracker->left.release();
        tracker->right.release();
    }
    const cv::Mat leftIn = _tlMat(*left), rightIn = _tlMat(*right);
    const bool remap = tracker->needsRemap;
    cv::Mat &leftAsGiven = remap ? tracker->rawLeft : tracker->left;
    cv::Mat &rightAsGiven = remap ? tracker->rawRight : tracker->right;
    if (share) {
        leftAsGiven = leftIn;
        rightAsGiven = rightIn;
    } else {
        leftIn.copyTo(leftAsGiven);
        rightIn.copyTo(rightAsGiven);
    }
    tracker->imagesShared = share;
    tracker->left.create(height, width, CV_8UC3);
    tracker->right.create(height, width, CV_8UC3);
    tracker->leftGray.create(height, width, CV_8U);
    tracker->rightGray.create(height, width, CV_8U);
    tracker->leftDone.reset(width, height, !remap);
    tracker->rightDone.reset(width, height, !remap);
    tracker->leftGrayDone.reset(width, height, false);
    tracker->rightGrayDone.reset(width, height, false);

    /* Empty the disparity cache: only what the last frame wrote needs resetting. */
    cv::Mat &disparity = tracker->disparity;
    double writtenArea = 0.0;
    for (const tlWindow &window : tracker->dispWritten)
        writtenArea += static_cast<double>(window.width) * window.height;
    if (disparity.rows != height || disparity.cols != width || disparity.type() != CV_32F ||
        writtenArea >= static_cast<double>(width) * height) {
        disparity.create(height, width, CV_32F);
        disparity.setTo(TL_DISP_INVALID);
    } else {
        for (const tlWindow &window : tracker->dispWritten)
            disparity(cv::Rect(window.x, window.y, window.width, window.height)).setTo(TL_DISP_INVALID);
    }
    tracker->dispWritten.clear();
    tracker->dispRegions.clear();
    tracker->locateMaskValid = false;
    tracker->timeMs = tMs;
    tracker->hasImages = true;
    return TL_SUCCESS;
}

} // namespace

int tlTrackerSetImages(tlTracker *tracker, const tlImage *left, const tlImage *right, double tMs)
{
    return setImages(tracker, left, right, tMs, false);
}

int tlTrackerShareImages(tlTracker *tracker, const tlImage *left, const tlImage *right, double tMs)
{
    return setImages(tracker, left, right, tMs, true);
}

int tlTrackerLeftImage(tlTracker *tracker, tlImage *view)
{
    if (!tracker || !view)
        return TL_EINVAL;
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    *view = _tlLeftView(tracker, nullptr);
    return TL_SUCCESS;
}

int tlTrackerLeftWindow(tlTracker *tracker, const tlWindow *window, tlImage *view)
{
    if (!tracker || !view)
        return TL_EINVAL;
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    *view = _tlLeftView(tracker, window);
    return TL_SUCCESS;
}

int tlTrackerRightImage(tlTracker *tracker, tlImage *view)
{
    if (!tracker || !view)
        return TL_EINVAL;
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    _tlEnsureBgr(tracker, true, cv::Rect(0, 0, tracker->right.cols, tracker->right.rows));
    *view = _tlView(tracker->right);
    return TL_SUCCESS;
}

double tlTrackerTime(const tlTracker *tracker)
{
    return tracker ? tracker->timeMs : 0.0;
}

void tlObjectInit(const tlTracker *tracker, tlObject *object, tlObjectType type)
{
    if (!object)
        return;
    tlParams defaults;
    const tlParams *params = tracker ? &tracker->params : nullptr;
    if (!params) {
        tlParamsDefault(&defaults);
        params = &defaults;
    }
    std::memset(object, 0, sizeof *object);
    object->type = type;
    object->status = TL_INIT;
    object->color = params->skin;
    object->widthCm = params->locateWidthCm;
    object->heightCm = params->locateHeightCm;
    object->erodeCoeff = params->trackErodeCoeff;
    object->dilateCoeff = params->trackDilateCoeff;
    object->locateThreshold = params->locateThreshold;
    object->locateDispTolerance = params->locateDispTolerance;
    object->locateSurfaceBandPx = params->locateSurfaceBandPx;
    object->locateCoreSidePx = params->locateCoreSidePx;
    object->locateShiftPx = params->locateShiftPx;
    object->trackThreshold = params->trackThreshold;
    object->trackDispRange = params->trackDispRange;
    object->trackWinExtraCm = params->trackWinExtraCm;
}

tlObject *tlObjectCreate(const tlTracker *tracker, tlObjectType type)
{
    tlObject *object = new (std::nothrow) tlObject;
    if (object)
        tlObjectInit(tracker, object, type);
    return object;
}

void tlObjectDestroy(tlObject *object)
{
    delete object;
}

tlPoint tlPointMake(double wx, double wy, double wz)
{
    tlPoint point;
    std::memset(&point, 0, sizeof point);
    point.wx = wx;
    point.wy = wy;
    point.wz = wz;
    return point;
}

tlBox tlBoxMake(double wx, double wy, double wz, double wwidth, double wheight, double wdepth)
{
    tlBox box;
    std::memset(&box, 0, sizeof box);
    box.wx = wx;
    box.wy = wy;
    box.wz = wz;
    box.wwidth = wwidth;
    box.wheight = wheight;
    box.wdepth = wdepth;
    return box;
}
