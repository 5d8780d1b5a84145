/* filter.cpp - normalised-colour filtering, morphology, and the per-object processing step (colour + disparity). */
#include "tracker_internal.h"

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>

/* Below this R+G+B the chromaticity of an 8-bit pixel is dominated by
 * quantisation and sensor noise (tlFilter.h). */
static const int kDarkSumLimit = 30;

#if CV_SIMD128
/* The pairs (255, -bound) repeated: v_dotprod against the pairs (R, S)
 * gives 255 R - bound S per pixel. */
static inline cv::v_int16x8 _tlBoundPairs(int bound)
{
    const short b = static_cast<short>(-bound);
    return cv::v_int16x8(255, b, 255, b, 255, b, 255, b);
}

/* tlFilterColor's test on the first `width` pixels of a row (BGR) into
 * `out`, 16 at a time, for bounds in [0, 256]; a row of 16 pixels or more
 * ends with the last 16, overlapping the step before (each output byte
 * depends on its pixel alone). RETURN the pixels done: `width`, or 0 under
 * 16 pixels (the caller's). */
static int _tlFilterColorRow(const unsigned char *pixel, unsigned char *out, int width, int nrLow, int nrHigh,
                             int ngLow, int ngHigh)
{
    const cv::v_int16x8 nrLowPairs = _tlBoundPairs(nrLow), nrHighPairs = _tlBoundPairs(nrHigh);
    const cv::v_int16x8 ngLowPairs = _tlBoundPairs(ngLow), ngHighPairs = _tlBoundPairs(ngHigh);
    const cv::v_uint16x8 vDark = cv::v_setall_u16(static_cast<unsigned short>(kDarkSumLimit));
    auto step = [&](int col) {
        cv::v_uint8x16 blue, green, red;
        cv::v_load_deinterleave(pixel + 3 * col, blue, green, red);
        cv::v_uint16x8 blueHalf[2], greenHalf[2], redHalf[2];
        cv::v_expand(blue, blueHalf[0], blueHalf[1]);
        cv::v_expand(green, greenHalf[0], greenHalf[1]);
        cv::v_expand(red, redHalf[0], redHalf[1]);
        cv::v_int16x8 passHalf[2];
        for (int half = 0; half < 2; ++half) {
            const cv::v_uint16x8 sum = blueHalf[half] + greenHalf[half] + redHalf[half];
            const cv::v_int16x8 sum16 = cv::v_reinterpret_as_s16(sum);
            cv::v_int16x8 redSum[2], greenSum[2];
            cv::v_zip(cv::v_reinterpret_as_s16(redHalf[half]), sum16, redSum[0], redSum[1]);
            cv::v_zip(cv::v_reinterpret_as_s16(greenHalf[half]), sum16, greenSum[0], greenSum[1]);
            cv::v_int32x4 pass[2];
            for (int q = 0; q < 2; ++q) {
                /* 255 R - bound S: the pixel passes where the low bounds'
                 * sign bits are clear and the high bounds' set */
                const cv::v_int32x4 overNrLow = cv::v_dotprod(redSum[q], nrLowPairs);
                const cv::v_int32x4 overNrHigh = cv::v_dotprod(redSum[q], nrHighPairs);
                const cv::v_int32x4 overNgLow = cv::v_dotprod(greenSum[q], ngLowPairs);
                const cv::v_int32x4 overNgHigh = cv::v_dotprod(greenSum[q], ngHighPairs);
                pass[q] = (overNrHigh & overNgHigh & ~(overNrLow | overNgLow)) >> 31;
            }
            passHalf[half] = cv::v_pack(pass[0], pass[1]) & cv::v_reinterpret_as_s16(sum >= vDark);
        }
        cv::v_store(out + col, cv::v_reinterpret_as_u8(cv::v_pack(passHalf[0], passHalf[1])));
    };
    if (width < 16)
        return 0;
    for (int col = 0; col + 16 <= width; col += 16)
        step(col);
    if (width % 16 != 0)
        step(width - 16);
    return width;
}
#endif

#if defined(__GNUC__) && defined(__x86_64__)
#define _TL_FILTER_AVX2 1
/* One channel of 16 pixels from their 48 bytes x, y, z: the shuffles mx,
 * my, mz pick its bytes of each (-1: none). */
__attribute__((target("avx2"))) static inline __m128i _tlGather(__m128i x, __m128i y, __m128i z, __m128i mx,
                                                                __m128i my, __m128i mz)
{
    return _mm_or_si128(_mm_or_si128(_mm_shuffle_epi8(x, mx), _mm_shuffle_epi8(y, my)), _mm_shuffle_epi8(z, mz));
}

/* (255, -bound) as one 32-bit lane: the first 16-bit element is the low half. */
__attribute__((target("avx2"))) static inline __m256i _tlBoundPairsAvx2(int bound)
{
    return _mm256_set1_epi32(
        static_cast<int>((static_cast<unsigned>(static_cast<unsigned short>(-bound)) << 16) | 255u));
}

/* The same test as _tlFilterColorRow with AVX2 (picked at run time where
 * the processor has it): the 16 pixels' channels gathered with byte
 * shuffles, their (R, S) and (G, S) pairs in 256-bit registers, 16 pixels
 * a multiply-add pair. The in-lane unpacks and packs put the pixels back in
 * order. */
__attribute__((target("avx2"))) static inline void _tlFilterColor16Avx2(const unsigned char *pixel,
                                                                        unsigned char *out, const __m256i pairs[4])
{
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i *>(pixel));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i *>(pixel + 16));
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i *>(pixel + 32));
    const __m128i blue = _tlGather(a, b, c, _mm_setr_epi8(0, 3, 6, 9, 12, 15, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1),
                                _mm_setr_epi8(-1, -1, -1, -1, -1, -1, 2, 5, 8, 11, 14, -1, -1, -1, -1, -1),
                                _mm_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 1, 4, 7, 10, 13));
    const __m128i green = _tlGather(a, b, c, _mm_setr_epi8(1, 4, 7, 10, 13, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1),
                                 _mm_setr_epi8(-1, -1, -1, -1, -1, 0, 3, 6, 9, 12, 15, -1, -1, -1, -1, -1),
                                 _mm_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 2, 5, 8, 11, 14));
    const __m128i red = _tlGather(a, b, c, _mm_setr_epi8(2, 5, 8, 11, 14, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1),
                               _mm_setr_epi8(-1, -1, -1, -1, -1, 1, 4, 7, 10, 13, -1, -1, -1, -1, -1, -1),
                               _mm_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 0, 3, 6, 9, 12, 15));
    const __m256i blue16 = _mm256_cvtepu8_epi16(blue), green16 = _mm256_cvtepu8_epi16(green);
    const __m256i red16 = _mm256_cvtepu8_epi16(red);
    const __m256i sum = _mm256_add_epi16(_mm256_add_epi16(blue16, green16), red16);
    __m256i pass[2];
    for (int part = 0; part < 2; ++part) {
        const __m256i redSum = part == 0 ? _mm256_unpacklo_epi16(red16, sum) : _mm256_unpackhi_epi16(red16, sum);
        const __m256i greenSum = part == 0 ? _mm256_unpacklo_epi16(green16, sum) : _mm256_unpackhi_epi16(green16, sum);
        const __m256i overLow = _mm256_or_si256(_mm256_madd_epi16(redSum, pairs[0]), _mm256_madd_epi16(greenSum, pairs[2]));
        const __m256i overHigh =
            _mm256_and_si256(_mm256_madd_epi16(redSum, pairs[1]), _mm256_madd_epi16(greenSum, pairs[3]));
        pass[part] = _mm256_srai_epi32(_mm256_andnot_si256(overLow, overHigh), 31);
    }
    const __m256i bright = _mm256_cmpgt_epi16(sum, _mm256_set1_epi16(static_cast<short>(kDarkSumLimit - 1)));
    const __m256i pass16 = _mm256_and_si256(_mm256_packs_epi32(pass[0], pass[1]), bright);
    _mm_storeu_si128(reinterpret_cast<__m128i *>(out),
                     _mm_packs_epi16(_mm256_castsi256_si128(pass16), _mm256_extracti128_si256(pass16, 1)));
}

/* _tlFilterColorRow with _tlFilterColor16Avx2. */
__attribute__((target("avx2"))) static int _tlFilterColorRowAvx2(const unsigned char *pixel, unsigned char *out,
                                                                 int width, int nrLow, int nrHigh, int ngLow,
                                                                 int ngHigh)
{
    if (width < 16)
        return 0;
    const __m256i pairs[4] = {_tlBoundPairsAvx2(nrLow), _tlBoundPairsAvx2(nrHigh), _tlBoundPairsAvx2(ngLow),
                              _tlBoundPairsAvx2(ngHigh)};
    for (int col = 0; col + 16 <= width; col += 16)
        _tlFilterColor16Avx2(pixel + 3 * col, out + col, pairs);
    if (width % 16 != 0)
        _tlFilterColor16Avx2(pixel + 3 * (width - 16), out + width - 16, pairs);
    return width;
}
#endif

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
#if defined(_TL_FILTER_AVX2)
    static const bool haveAvx2 = __builtin_cpu_supports("avx2");
#endif
    for (int row = roi.y; row < roi.y + roi.height; ++row) {
        const unsigned char *__restrict pixel = bgrData + row * bgrStride + roi.x * 3;
        unsigned char *__restrict out = maskData + row * maskStride + roi.x;
        int col = 0;
#if CV_SIMD128
        /* 16 pixels at a time with OpenCV's universal intrinsics: the
         * compiler cannot vectorise the 3-channel byte loads by itself.
         * Each bound is the sign of one 32-bit difference, 255 R - nrLow S
         * (>= 0 passes) or 255 R - nrHigh S (< 0 passes), which one
         * multiply-add of the 16-bit pairs (R, S) and (255, -bound) gives
         * exactly (pmaddwd: |255 R| + |256 S| < 2^31). */
        if (boundsFit16)
#if defined(_TL_FILTER_AVX2)
            col = haveAvx2 ? _tlFilterColorRowAvx2(pixel, out, width, nrLow, nrHigh, ngLow, ngHigh)
                           : _tlFilterColorRow(pixel, out, width, nrLow, nrHigh, ngLow, ngHigh);
#else
            col = _tlFilterColorRow(pixel, out, width, nrLow, nrHigh, ngLow, ngHigh);
#endif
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
