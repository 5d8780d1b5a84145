/* stereo_internal.h - what the block matcher's files share: its limits, the x-Sobel prefilter, the geometry of a window's match and the guarded search (stereo.cpp). */
#pragma once

#include "tracker_internal.h"

#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>

namespace tl_stereo {

/* The prefilter clips the x-Sobel response to [-cap, cap] (StereoBM's
 * preFilterCap default), so one absolute difference is at most 2 * cap. */
constexpr int kPrefilterCap = 31;
/* Block sums live in int16 (SSE2 has signed 16-bit min/compare only):
 * blockSize^2 * 2 * cap must stay below 32767, so at most 21. */
constexpr int kMaxBlockSize = 21;
constexpr int kMinBlockSize = 3;
/* The widest range one search takes. */
constexpr int kMaxDisparities = 1024;

/* Whether a block size, thresholds and guard are ones the matcher takes. */
bool validParams(const tlStereoParams &params);

/* What the matcher computes and reads for a window (already clipped) of a
 * width x height pair: output pixels [firstX, outX1) x [outY0, outY1), left
 * columns [xa, xb) and right columns [rightX0, rightX1) over rows [ya, yb)
 * (the x-Sobel reads one pixel more around those). */
struct MatchGeometry {
    bool empty;
    int outX0, outX1, outY0, outY1, firstX;
    int numDisp, lanes;
    int xa, xb, columns, ya, yb;
    int rightX0, rightX1;
};

MatchGeometry matchGeometry(int width, int height, const tlWindow &window, int minDisp, int maxDisp,
                            int blockSize);

/* The x-Sobel of `gray` over `roi` (reflected at the image's border),
 * clipped to +-kPrefilterCap and offset by it, written row by row to `out`
 * (stride `outStride`); the second form returns it (stereo_prefilter.cpp). */
void prefilter(const cv::Mat &gray, const cv::Rect &roi, uint8_t *out, size_t outStride);
cv::Mat prefilter(const cv::Mat &gray, const cv::Rect &roi);

/* The span searched for [minDisp, maxDisp]: `guard` more on each side of a
 * tracking range (minDisp > 0), none for a full-frame one. */
void guardedRange(int minDisp, int maxDisp, int guard, int &searchMin, int &searchMax);

/* Disparities of the pair over `window` (already clipped) in [minDisp,
 * maxDisp] into `out` (CV_32F, full frame), invalid where a disparity past
 * the range matches much better (stereo.cpp says when). */
void computeDisparity(const cv::Mat &left, const cv::Mat &right, const tlWindow &window,
                      int minDisp, int maxDisp, const tlStereoParams &params, cv::Mat &out);

} // namespace tl_stereo
