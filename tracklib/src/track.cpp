/* track.cpp - standard tracking (the seed's figure 5.4): predict, process a small window in a narrow disparity range, keep the best blob. */
#include "tracker_internal.h"
#include "fusion_internal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

/* Histogram resolution in the tracking window [px of disparity]. */
static const double kTrackBinPx = 1.0;

/* Smallest side [px] of a blob's central patch whose stereo correlation is
 * trusted on its own (locate.cpp's smallest searchable blob). */
static const int kCoreMinSidePx = 8;

void tlTrackPredict(const tlObject *object, double tMs, double predicted[3])
{
    const double dtSeconds = std::max(0.0, (tMs - object->timeMs) / 1000.0);
    predicted[0] = object->location.ix + object->velocity[0] * dtSeconds;
    predicted[1] = object->location.iy + object->velocity[1] * dtSeconds;
    predicted[2] = object->location.id + object->velocity[2] * dtSeconds;
}

/* Keeps the predicted disparity inside the searchable range. */
static double _tlClampDisparity(const tlParams &params, double disparity)
{
    const double fullMin = std::max(1, params.stereo.minDisparity);
    const double fullMax = params.stereo.minDisparity + params.stereo.numDisparities - 1;
    return std::clamp(disparity, fullMin, fullMax);
}

int tlTrackWindow(const tlTracker *tracker, const tlObject *object, double tMs, tlWindow *window)
{
    if (!tracker || !object || !window)
        return TL_EINVAL;
    if (!tracker->hasCalib)
        return TL_ENOCALIB;
    if (object->status != TL_OK && object->status != TL_OCCLUDED)
        return TL_EINVAL;
    double predicted[3];
    tlTrackPredict(object, tMs, predicted);
    const double disparity = _tlClampDisparity(tracker->params, predicted[2]);
    const tlRectified &geometry = tracker->geometry;
    /* the margin lies on each side of the object */
    double width = tlScaleWorld2Image(&geometry, object->widthCm + 2.0 * object->trackWinExtraCm, disparity);
    double height = tlScaleWorld2Image(&geometry, object->heightCm + 2.0 * object->trackWinExtraCm, disparity);
    if (object->status == TL_OCCLUDED) {
        width *= tracker->params.occludedWinScale;
        height *= tracker->params.occludedWinScale;
    }
    const int x0 = static_cast<int>(std::floor(predicted[0] - width / 2.0));
    const int y0 = static_cast<int>(std::floor(predicted[1] - height / 2.0));
    const int x1 = static_cast<int>(std::ceil(predicted[0] + width / 2.0));
    const int y1 = static_cast<int>(std::ceil(predicted[1] + height / 2.0));
    const tlWindow unclipped{x0, y0, x1 - x0, y1 - y0};
    *window = _tlClipWindow(&unclipped, geometry.width, geometry.height);
    return TL_SUCCESS;
}

/* The trace's line of one search's histogram: the prediction, the range
 * searched, each whole-pixel bin's count in it and the plane's centre. */
static void _tlTraceHistogram(const tlTracker *tracker, const tlObject &object, const double predicted[3], int minDisp,
                              int maxDisp, const int *histogram, int bins, double planeDisp)
{
    std::string counts;
    char bin[32];
    for (int k = std::max(0, minDisp); k <= maxDisp && k < bins; ++k) {
        std::snprintf(bin, sizeof bin, " %d:%d", k, histogram[k]);
        counts += bin;
    }
    _tlTrace(tracker, "track type %d: predicted (%.1f, %.1f) d %.2f px, range [%d, %d], histogram%s, plane %.2f px",
             object.type, predicted[0], predicted[1], predicted[2], minDisp, maxDisp, counts.c_str(), planeDisp);
}

/* Records a failed search: first occluded, then lost. */
static int _tlTrackMiss(tlObject *object, const tlWindow &window)
{
    object->window = window;
    object->missCount += 1;
    object->status = object->missCount >= 2 ? TL_LOST : TL_OCCLUDED;
    object->confidence = 0.0;
    object->shapeChange = 100.0; /* the apparent area vanished */
    return object->status;
}

int tlTrackStdObject(tlTracker *tracker, tlPoint *location, tlObject *object)
{
    if (!tracker)
        return TL_EINVAL;
    if (!location || !object)
        return _tlFail(tracker, TL_EINVAL, "tlTrackStdObject: NULL location or object");
    if (object->status == TL_LOST)
        return _tlFail(tracker, TL_LOST, "tlTrackStdObject: object is lost, locate it again");
    if (object->status != TL_OK && object->status != TL_OCCLUDED)
        return _tlFail(tracker, TL_EINVAL, "tlTrackStdObject: object was never located");
    if (!tracker->hasCalib)
        return _tlFail(tracker, TL_ENOCALIB, "tlTrackStdObject: no calibration");
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");

    const tlParams &params = tracker->params;
    const tlRectified &geometry = tracker->geometry;
    const double now = tlTrackerTime(tracker);
    double predicted[3];
    tlTrackPredict(object, now, predicted);
    const double predictedDisp = _tlClampDisparity(params, predicted[2]);
    tlWindow window;
    tlTrackWindow(tracker, object, now, &window);
    if (window.width == 0 || window.height == 0)
        return _tlTrackMiss(object, window);

    /* a narrow range around the prediction, rounded out to whole pixels */
    const int fullMin = params.stereo.minDisparity;
    const int fullMax = params.stereo.minDisparity + params.stereo.numDisparities - 1;
    const int minDisp = std::max(fullMin, static_cast<int>(std::floor(predictedDisp - object->trackDispRange)));
    const int maxDisp = std::min(fullMax, static_cast<int>(std::ceil(predictedDisp + object->trackDispRange)));

    tracker->scratchColor.create(geometry.height, geometry.width, CV_8U);
    tracker->scratchBinary.create(geometry.height, geometry.width, CV_8U);
    tlImage left = _tlLeftView(tracker, &window);
    tlImage colorMask = _tlView(tracker->scratchColor);
    tlImage binaryMask = _tlView(tracker->scratchBinary);
    tlFilterColor(&left, &window, &object->color, &colorMask);
    const cv::Rect rect(window.x, window.y, window.width, window.height);
    tracker->scratchColor(rect).copyTo(tracker->scratchBinary(rect));
    tlMorph(&binaryMask, &window, object->erodeCoeff, object->dilateCoeff);

    /* Stereo only where the filtered colour is: the mask's bounding box is
     * usually a fraction of the window, and no other pixel is ever read
     * (on the hard scene the box takes in skin-coloured furniture beside the
     * hand: tlTrackerMaskedDisparity skips the parts of the box's rows that
     * hold no mask pixel). */
    const cv::Rect colourBox = cv::boundingRect(tracker->scratchBinary(rect)) + rect.tl();
    if (colourBox.empty()) {
        _tlTrace(tracker, "track type %d: no pixel of its colour in the window", object->type);
        return _tlTrackMiss(object, window);
    }
    const tlWindow stereoWindow{colourBox.x, colourBox.y, colourBox.width, colourBox.height};
    tlDispImage disp;
    const int status = tlTrackerMaskedDisparity(tracker, &binaryMask, &stereoWindow, minDisp, maxDisp, &disp);
    if (status != TL_SUCCESS)
        return status;

    /* The histogram's fullest bin in the range gives the plane's centre,
     * refined with its neighbours; the prediction alone would drift when the
     * object moves in depth faster than the velocity says. */
    int histogram[256];
    const int bins = std::min(256, static_cast<int>(std::ceil((maxDisp + 1) / kTrackBinPx)) + 1);
    const int peak = tlBuildHistogram(&binaryMask, &disp, &stereoWindow, kTrackBinPx, histogram, bins);
    if (peak < 0) {
        _tlTrace(tracker, "track type %d: no disparity in [%d, %d] on its colour", object->type, minDisp, maxDisp);
        return _tlTrackMiss(object, window);
    }
    double weighted = 0.0, weight = 0.0;
    for (int k = std::max(0, peak - 1); k <= std::min(bins - 1, peak + 1); ++k) {
        weighted += histogram[k] * (k + 0.5) * kTrackBinPx;
        weight += histogram[k];
    }
    const double planeDisp = weighted / weight;
    if (tracker->trace)
        _tlTraceHistogram(tracker, *object, predicted, minDisp, maxDisp, histogram, bins, planeDisp);

    const int blobWidth = std::max(1, static_cast<int>(std::lround(
                                          tlScaleWorld2Image(&geometry, object->widthCm, planeDisp))));
    const int blobHeight = std::max(1, static_cast<int>(std::lround(
                                           tlScaleWorld2Image(&geometry, object->heightCm, planeDisp))));
    tlPoint found = object->location;
    double confidence = 0.0;
    if (tlFindBlob(&disp, &binaryMask, blobWidth, blobHeight, planeDisp, object->trackDispRange,
                   object->trackThreshold, &window, &found, &confidence) != TL_SUCCESS ||
        tlImage2World(tracker, &found, &found) != TL_SUCCESS) {
        _tlTrace(tracker, "track type %d: no %d x %d px blob filled to %.0f %% at d %.2f +- %.1f px", object->type,
                 blobWidth, blobHeight, object->trackThreshold, planeDisp, object->trackDispRange);
        return _tlTrackMiss(object, window);
    }
    const int searchedWidth = std::min(blobWidth, window.width);
    const int searchedHeight = std::min(blobHeight, window.height);
    /* The blob's box holds the background around the object's outline, a
     * larger share of it the farther the object: on the walking head at
     * 3 m (15x20 px) a textured background at another disparity pulled the
     * box's correlation to 0.1-0.4 while its central two thirds, the face,
     * read 0.6-0.95. The better of the two judges the surface, the core
     * only when it is no smaller than kCoreMinSidePx (a smaller patch is
     * mostly one flat colour and correlates by chance). */
    const int coreWidth = searchedWidth * 2 / 3, coreHeight = searchedHeight * 2 / 3;
    const bool coreJudged = std::min(coreWidth, coreHeight) >= kCoreMinSidePx;
    const double correlation = _tlPairCorrelation(tracker, &found, searchedWidth, searchedHeight);
    const bool correlates = correlation >= _TL_MIN_PAIR_CORRELATION ||
                            (coreJudged &&
                             _tlPairCorrelation(tracker, &found, coreWidth, coreHeight) >= _TL_MIN_PAIR_CORRELATION);
    _tlTrace(tracker, "track type %d: blob (%.1f, %.1f) d %.2f px, %d x %d px filled %.0f %%, pair correlation %.2f: %s",
             object->type, found.ix, found.iy, found.id, searchedWidth, searchedHeight, confidence, correlation,
             correlates ? "kept" : "not a surface there");
    if (!correlates)
        return _tlTrackMiss(object, window);
    const double area = confidence / 100.0 * searchedWidth * searchedHeight;
    const double dtSeconds = (now - object->timeMs) / 1000.0;
    if (dtSeconds > 0.0) {
        const double measured[3] = {(found.ix - object->location.ix) / dtSeconds,
                                    (found.iy - object->location.iy) / dtSeconds,
                                    (found.id - object->location.id) / dtSeconds};
        for (int axis = 0; axis < 3; ++axis)
            object->velocity[axis] = TL_TRACK_VELOCITY_NEW_WEIGHT * measured[axis] +
                                     (1.0 - TL_TRACK_VELOCITY_NEW_WEIGHT) * object->velocity[axis];
    }
    object->shapeChange = object->areaPx > 0.0 ? 100.0 * std::abs(area - object->areaPx) / object->areaPx : 0.0;
    object->lastLocation = object->location;
    object->location = found;
    object->timeMs = now;
    object->confidence = confidence;
    object->areaPx = area;
    object->sizePx[0] = searchedWidth;
    object->sizePx[1] = searchedHeight;
    object->window = window;
    object->missCount = 0;
    object->status = TL_OK;
    *location = found;
    return TL_OK;
}
