/* filter.cpp - normalised-colour filtering, morphology, and the per-object processing step (colour + disparity). */
#include "tracker_internal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

/* Below this R+G+B the chromaticity of an 8-bit pixel is dominated by
 * quantisation and sensor noise (tlFilter.h). */
static const int kDarkSumLimit = 30;

int tlFilterColor(const tlImage *bgr, const tlWindow *window, const tlColorBounds *bounds,
                  tlImage *mask)
{
    if (!_tlValidImage(bgr, 3) || !_tlValidImage(mask, 1) || !bounds)
        return TL_EINVAL;
    if (mask->width != bgr->width || mask->height != bgr->height)
        return TL_EINVAL;
    const tlWindow roi = _tlClipWindow(window, bgr->width, bgr->height);

    /* nr = floor(255 R / S) lies in [nrMin, nrMax] exactly when
     * nrMin * S <= 255 R < (nrMax + 1) * S: integer compares, no division per
     * pixel, and the loop vectorises (OpenCV has no normalised-rg filter). */
    const int nrLow = bounds->nrMin, nrHigh = bounds->nrMax + 1;
    const int ngLow = bounds->ngMin, ngHigh = bounds->ngMax + 1;
    for (int row = roi.y; row < roi.y + roi.height; ++row) {
        const unsigned char *pixel = bgr->data + static_cast<size_t>(row) * bgr->stride + roi.x * 3;
        unsigned char *out = mask->data + static_cast<size_t>(row) * mask->stride + roi.x;
        for (int col = 0; col < roi.width; ++col, pixel += 3) {
            const int blue = pixel[0], green = pixel[1], red = pixel[2];
            const int sum = blue + green + red;
            const int red255 = 255 * red, green255 = 255 * green;
            const bool pass = sum >= kDarkSumLimit && nrLow * sum <= red255 &&
                              red255 < nrHigh * sum && ngLow * sum <= green255 &&
                              green255 < ngHigh * sum;
            out[col] = pass ? 255 : 0;
        }
    }
    return TL_SUCCESS;
}

int tlMorph(tlImage *mask, const tlWindow *window, int erodeCoeff, int dilateCoeff)
{
    if (!_tlValidImage(mask, 1) || erodeCoeff < 0 || dilateCoeff < 0)
        return TL_EINVAL;
    const tlWindow roi = _tlClipWindow(window, mask->width, mask->height);
    if (roi.width == 0 || roi.height == 0)
        return TL_SUCCESS;
    cv::Mat region = _tlMat(*mask)(cv::Rect(roi.x, roi.y, roi.width, roi.height));

    /* OpenCV puts an even kernel's anchor at side/2, so erode 2 + dilate 4
     * (the seed's pair) would grow a shape by 2 px on its right and bottom
     * only and shift every centroid by 1 px. The dilation anchor is chosen so
     * that the net growth is the same on both sides (exact when the two sides
     * have the same parity). BORDER_ISOLATED: pixels outside the window are
     * other objects' or stale data and must not leak in. */
    const int erodeAnchor = erodeCoeff / 2;
    if (erodeCoeff > 1) {
        cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(erodeCoeff, erodeCoeff));
        cv::erode(region, region, kernel, cv::Point(erodeAnchor, erodeAnchor), 1,
                  cv::BORDER_CONSTANT | cv::BORDER_ISOLATED, cv::morphologyDefaultBorderValue());
    }
    if (dilateCoeff > 1) {
        const int erodeSide = erodeCoeff > 1 ? erodeCoeff : 1;
        const int erodeOffset = erodeCoeff > 1 ? erodeAnchor : 0;
        int dilateAnchor = (dilateCoeff - 2 + erodeSide - 2 * erodeOffset) / 2;
        dilateAnchor = std::clamp(dilateAnchor, 0, dilateCoeff - 1);
        cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(dilateCoeff, dilateCoeff));
        cv::dilate(region, region, kernel, cv::Point(dilateAnchor, dilateAnchor), 1,
                   cv::BORDER_CONSTANT | cv::BORDER_ISOLATED, cv::morphologyDefaultBorderValue());
    }
    return TL_SUCCESS;
}

/* The disparity range searched for `object`: around its last disparity when it
 * is being tracked (rounded outwards to whole pixels), the tracker's full
 * range otherwise. */
static void _tlObjectDispRange(const tlTracker *tracker, const tlObject *object, int *minDisp,
                               int *maxDisp)
{
    const tlStereoParams &stereo = tracker->params.stereo;
    const int fullMin = stereo.minDisparity;
    const int fullMax = stereo.minDisparity + stereo.numDisparities - 1;
    if (object->status == TL_OK || object->status == TL_OCCLUDED) {
        *minDisp = std::max(fullMin, static_cast<int>(std::floor(object->location.id - object->trackDispRange)));
        *maxDisp = std::min(fullMax, static_cast<int>(std::ceil(object->location.id + object->trackDispRange)));
        if (*minDisp <= *maxDisp)
            return;
    }
    *minDisp = fullMin;
    *maxDisp = fullMax;
}

int tlProcessImages(tlTracker *tracker, tlObject *object, tlImage *nrgMask)
{
    if (!tracker || !object || !nrgMask)
        return tracker ? _tlFail(tracker, TL_EINVAL, "tlProcessImages: NULL object or mask")
                       : TL_EINVAL;
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    tlImage left = _tlView(tracker->left);
    if (tlFilterColor(&left, &object->window, &object->color, nrgMask) != TL_SUCCESS)
        return _tlFail(tracker, TL_EINVAL, "tlProcessImages: mask must be a 1-channel %dx%d image",
                       left.width, left.height);
    int minDisp = 0, maxDisp = 0;
    _tlObjectDispRange(tracker, object, &minDisp, &maxDisp);
    tlDispImage disp;
    return tlTrackerDisparity(tracker, &object->window, minDisp, maxDisp, &disp);
}

int tlProcessImagesMorph(tlTracker *tracker, tlObject *object, tlImage *nrgMask, tlImage *binMask,
                         int erodeCoeff, int dilateCoeff)
{
    const int status = tlProcessImages(tracker, object, nrgMask);
    if (status != TL_SUCCESS)
        return status;
    if (!_tlValidImage(binMask, 1) || binMask->width != nrgMask->width ||
        binMask->height != nrgMask->height)
        return _tlFail(tracker, TL_EINVAL, "tlProcessImagesMorph: binMask must match nrgMask");
    const tlWindow roi = _tlClipWindow(&object->window, nrgMask->width, nrgMask->height);
    if (roi.width > 0 && roi.height > 0) {
        const cv::Rect rect(roi.x, roi.y, roi.width, roi.height);
        _tlMat(*nrgMask)(rect).copyTo(_tlMat(*binMask)(rect));
    }
    if (tlMorph(binMask, &roi, erodeCoeff, dilateCoeff) != TL_SUCCESS)
        return _tlFail(tracker, TL_EINVAL, "tlProcessImagesMorph: negative morphology coefficient");
    return TL_SUCCESS;
}
