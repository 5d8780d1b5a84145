/* filter.cpp - normalised-colour filtering, morphology, and the per-object processing step (colour + disparity). */
#include "tracker_internal.h"

#include <opencv2/core/hal/intrin.hpp>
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
     * pixel (OpenCV has no normalised-rg filter). */
    const int nrLow = bounds->nrMin, nrHigh = bounds->nrMax + 1;
    const int ngLow = bounds->ngMin, ngHigh = bounds->ngMax + 1;
    /* Everything in locals: a store through unsigned char may alias any
     * object, and re-reading the views each pixel would stop vectorisation. */
    const unsigned char *const bgrData = bgr->data;
    unsigned char *const maskData = mask->data;
    const size_t bgrStride = static_cast<size_t>(bgr->stride);
    const size_t maskStride = static_cast<size_t>(mask->stride);
    const int width = roi.width;
    /* the vector path holds the bounds in 16-bit lanes */
    const bool boundsFit16 = std::min({nrLow, ngLow}) >= 0 && std::max({nrHigh, ngHigh}) <= 256;
    for (int row = roi.y; row < roi.y + roi.height; ++row) {
        const unsigned char *__restrict pixel = bgrData + row * bgrStride + roi.x * 3;
        unsigned char *__restrict out = maskData + row * maskStride + roi.x;
        int col = 0;
#if CV_SIMD128
        /* 16 pixels at a time with OpenCV's universal intrinsics: the
         * compiler cannot vectorise the 3-channel byte loads by itself. The
         * products reach 255 * 765, so compares are done in 32-bit lanes. */
        const cv::v_uint16x8 v255 = cv::v_setall_u16(255);
        const cv::v_uint16x8 vNrLow = cv::v_setall_u16(static_cast<unsigned short>(nrLow));
        const cv::v_uint16x8 vNrHigh = cv::v_setall_u16(static_cast<unsigned short>(nrHigh));
        const cv::v_uint16x8 vNgLow = cv::v_setall_u16(static_cast<unsigned short>(ngLow));
        const cv::v_uint16x8 vNgHigh = cv::v_setall_u16(static_cast<unsigned short>(ngHigh));
        const cv::v_uint16x8 vDark = cv::v_setall_u16(static_cast<unsigned short>(kDarkSumLimit));
        for (; boundsFit16 && col + 16 <= width; col += 16) {
            cv::v_uint8x16 blue, green, red;
            cv::v_load_deinterleave(pixel + 3 * col, blue, green, red);
            cv::v_uint16x8 blueHalf[2], greenHalf[2], redHalf[2];
            cv::v_expand(blue, blueHalf[0], blueHalf[1]);
            cv::v_expand(green, greenHalf[0], greenHalf[1]);
            cv::v_expand(red, redHalf[0], redHalf[1]);
            cv::v_uint16x8 passHalf[2];
            for (int half = 0; half < 2; ++half) {
                const cv::v_uint16x8 sum = blueHalf[half] + greenHalf[half] + redHalf[half];
                cv::v_uint32x4 red255[2], green255[2], nrLowS[2], nrHighS[2], ngLowS[2], ngHighS[2];
                cv::v_mul_expand(redHalf[half], v255, red255[0], red255[1]);
                cv::v_mul_expand(greenHalf[half], v255, green255[0], green255[1]);
                cv::v_mul_expand(sum, vNrLow, nrLowS[0], nrLowS[1]);
                cv::v_mul_expand(sum, vNrHigh, nrHighS[0], nrHighS[1]);
                cv::v_mul_expand(sum, vNgLow, ngLowS[0], ngLowS[1]);
                cv::v_mul_expand(sum, vNgHigh, ngHighS[0], ngHighS[1]);
                cv::v_uint32x4 pass[2];
                for (int q = 0; q < 2; ++q)
                    pass[q] = (nrLowS[q] <= red255[q]) & (red255[q] < nrHighS[q]) &
                              (ngLowS[q] <= green255[q]) & (green255[q] < ngHighS[q]);
                passHalf[half] = cv::v_pack(pass[0], pass[1]) & (sum >= vDark);
            }
            cv::v_store(out + col, cv::v_pack(passHalf[0], passHalf[1]));
        }
#endif
        for (; col < width; ++col) {
            const int blue = pixel[3 * col], green = pixel[3 * col + 1], red = pixel[3 * col + 2];
            const int sum = blue + green + red;
            const int red255 = 255 * red, green255 = 255 * green;
            /* bitwise & rather than &&: no branches */
            const int pass = (sum >= kDarkSumLimit) & (nrLow * sum <= red255) &
                             (red255 < nrHigh * sum) & (ngLow * sum <= green255) &
                             (green255 < ngHigh * sum);
            out[col] = static_cast<unsigned char>(-pass); /* 0 or 255 */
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
    tlImage left = _tlLeftView(tracker, &object->window);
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
