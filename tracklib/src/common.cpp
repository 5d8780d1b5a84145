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

int tlTrackerSetImages(tlTracker *tracker, const tlImage *left, const tlImage *right, double tMs)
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
    cv::Mat leftIn = _tlMat(*left), rightIn = _tlMat(*right);
    if (tracker->needsRemap) {
        cv::remap(leftIn, tracker->left, tracker->map1x, tracker->map1y, cv::INTER_LINEAR);
        cv::remap(rightIn, tracker->right, tracker->map2x, tracker->map2y, cv::INTER_LINEAR);
    } else {
        leftIn.copyTo(tracker->left);
        rightIn.copyTo(tracker->right);
    }
    cv::cvtColor(tracker->left, tracker->leftGray, cv::COLOR_BGR2GRAY);
    cv::cvtColor(tracker->right, tracker->rightGray, cv::COLOR_BGR2GRAY);
    tracker->disparity.create(geom.height, geom.width, CV_32F);
    tracker->disparity.setTo(TL_DISP_INVALID);
    tracker->dispRegions.clear();
    tracker->timeMs = tMs;
    tracker->hasImages = true;
    return TL_SUCCESS;
}

static int _tlImageView(tlTracker *tracker, cv::Mat &mat, tlImage *view)
{
    if (!tracker || !view)
        return TL_EINVAL;
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    *view = _tlView(mat);
    return TL_SUCCESS;
}

int tlTrackerLeftImage(tlTracker *tracker, tlImage *view)
{
    return tracker ? _tlImageView(tracker, tracker->left, view) : TL_EINVAL;
}

int tlTrackerRightImage(tlTracker *tracker, tlImage *view)
{
    return tracker ? _tlImageView(tracker, tracker->right, view) : TL_EINVAL;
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
