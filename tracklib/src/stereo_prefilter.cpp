/* stereo_prefilter.cpp - the block matcher's x-Sobel prefilter, clipped as StereoBM's, 16 pixels a step in the interior. */
#include "stereo_internal.h"

#include <algorithm>
#include <cstring>

namespace tl_stereo {
namespace {

/* GCC vector types for the prefilter's interior (the matchers' own are in
 * stereo.cpp). */
#pragma GCC diagnostic ignored "-Wpsabi"
typedef uint8_t PrefilterBytes __attribute__((vector_size(16)));
typedef uint8_t PrefilterWideBytes __attribute__((vector_size(32)));
typedef int16_t PrefilterWords __attribute__((vector_size(32)));
constexpr int kPrefilterStep = 16;

/* 16 bytes from `p` as int16 (zero-extended: one vpmovzxbw on AVX2) */
inline __attribute__((always_inline)) PrefilterWords widenBytes(const uint8_t *p)
{
    PrefilterBytes bytes;
    std::memcpy(&bytes, p, sizeof bytes);
    const PrefilterWideBytes wide = __builtin_shufflevector(bytes, PrefilterBytes{}, 0, 16, 1, 16, 2, 16, 3, 16, 4, 16,
                                                            5, 16, 6, 16, 7, 16, 8, 16, 9, 16, 10, 16, 11, 16, 12,
                                                            16, 13, 16, 14, 16, 15, 16);
    PrefilterWords words;
    std::memcpy(&words, &wide, sizeof words);
    return words;
}

/* The prefilter of the 16 interior pixels x .. x+15 of one row (`above`,
 * `row`, `below` its rows; x - 1 >= 0 and x + 16 < the image's width),
 * written to out[0 .. 15]: the scalar formula below, 16 at a time. */
inline __attribute__((always_inline)) void filtered16(const uint8_t *above, const uint8_t *row, const uint8_t *below,
                                                      int x, uint8_t *out)
{
    PrefilterWords v = (widenBytes(above + x + 1) - widenBytes(above + x - 1)) +
                       2 * (widenBytes(row + x + 1) - widenBytes(row + x - 1)) +
                       (widenBytes(below + x + 1) - widenBytes(below + x - 1));
    const PrefilterWords low = PrefilterWords{} - kPrefilterCap, high = PrefilterWords{} + kPrefilterCap;
    v = v < low ? low : v;
    v = v > high ? high : v;
    v += kPrefilterCap;
    PrefilterWideBytes bytes;
    std::memcpy(&bytes, &v, sizeof bytes);
    const PrefilterBytes narrow = __builtin_shufflevector(bytes, bytes, 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24,
                                                         26, 28, 30);
    std::memcpy(out, &narrow, sizeof narrow);
}

} // namespace

/* x-Sobel of `gray` over `roi` (3x3: [-1 0 1] across, [1 2 1] down),
 * clipped to [-cap, cap] and shifted by cap (so 0..2cap in a uint8),
 * written to `out` (roi.height rows of roi.width bytes, `outStride` apart).
 * Neighbours outside the ROI are the image's own pixels, and beyond the
 * image's edges reflected without repeating the edge (BORDER_REFLECT_101),
 * so a window gives exactly the full-frame values. Integer arithmetic,
 * identical to cv::Sobel(CV_16S) then clipping; written out because the
 * four OpenCV calls and their temporaries cost more than the filter itself
 * on a tracking window. */
/* Compiled for SSE2 and AVX2 (target_clones picks at load time): the
 * interior's 16 pixels a step are one AVX2 register of int16 (two SSE2
 * ones), integer arithmetic either way, so the same bytes. */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target_clones("avx2", "default")))
#endif
void prefilter(const cv::Mat &gray, const cv::Rect &roi, uint8_t *out, size_t outStride)
{
    const int cols = gray.cols, rows = gray.rows;
    auto reflect = [](int i, int n) { return n == 1 ? 0 : i < 0 ? -i : i >= n ? 2 * n - 2 - i : i; };
    for (int y = roi.y; y < roi.y + roi.height; ++y) {
        const uint8_t *above = gray.ptr<uint8_t>(reflect(y - 1, rows));
        const uint8_t *row = gray.ptr<uint8_t>(y);
        const uint8_t *below = gray.ptr<uint8_t>(reflect(y + 1, rows));
        uint8_t *dst = out + static_cast<size_t>(y - roi.y) * outStride - roi.x;
        auto filtered = [&](int left, int right) {
            int v = (above[right] - above[left]) + 2 * (row[right] - row[left]) + (below[right] - below[left]);
            v = std::min(std::max(v, -kPrefilterCap), kPrefilterCap);
            return static_cast<uint8_t>(v + kPrefilterCap);
        };
        const int x0 = roi.x, x1 = roi.x + roi.width;
        const int inner0 = std::max(x0, 1), inner1 = std::min(x1, cols - 1);
        for (int x = x0; x < std::min(inner0, x1); ++x)
            dst[x] = filtered(reflect(x - 1, cols), reflect(x + 1, cols));
        /* the interior 16 pixels a step, the last step overlapping the one
         * before (the same bytes again) rather than a scalar tail */
        int x = inner0;
        if (inner1 - inner0 >= kPrefilterStep) {
            for (; x + kPrefilterStep <= inner1; x += kPrefilterStep)
                filtered16(above, row, below, x, dst + x);
            if (x < inner1)
                filtered16(above, row, below, inner1 - kPrefilterStep, dst + inner1 - kPrefilterStep);
            x = inner1;
        }
        for (; x < inner1; ++x)
            dst[x] = filtered(x - 1, x + 1);
        for (int x = std::max(inner1, x0); x < x1; ++x)
            dst[x] = filtered(reflect(x - 1, cols), reflect(x + 1, cols));
    }
}

cv::Mat prefilter(const cv::Mat &gray, const cv::Rect &roi)
{
    cv::Mat clipped(roi.height, roi.width, CV_8U);
    prefilter(gray, roi, clipped.data, clipped.step);
    return clipped;
}

} // namespace tl_stereo
