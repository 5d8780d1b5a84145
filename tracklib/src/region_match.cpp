/* region_match.cpp - one disparity for a masked region of the left image, matched as a whole (a small surface in front of another). */
#include "tracker_internal.h"

#include <tracklib/tlStereo.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

/* Why a region and not blocks: a hand 8-10 px wide resting on a striped
 * shirt is narrower than any block that has texture enough to match, and a
 * block straddling its edge takes the disparity of whichever side is more
 * textured (the shirt's: the right hand of the still scene read 0.5 px
 * behind its skin). Every pixel of a surface that is the nearest thing in
 * its part of the image is seen by both cameras, so at the surface's
 * disparity each masked left pixel finds its own colour in the right view;
 * at any other disparity the region's edge pixels land on what lies beside
 * it. The colour (not the x-Sobel the block matcher reads) is compared
 * because the gradient at an edge pixel involves its neighbour outside the
 * region, which lies at another depth. */

namespace {

struct Sample {
    int x, y;
};

/* Mean over the samples and channels of min(|left - right(x - d)|, cap) at
 * d = whole + eighths / 8 (0 <= eighths < 8), the right view linearly
 * interpolated between columns; samples whose interpolation leaves the
 * image are skipped. RETURN -1 when none is left. In integers scaled by 8:
 * every disparity the search asks for is a multiple of an eighth, so the
 * interpolated colour, its difference and their sum are exact eighths and
 * the mean is the one double arithmetic gives (the hot_eval table is
 * identical), 8 % fewer instructions than in doubles (callgrind,
 * profile_pipeline 640 1 90: the region match is still a fifth of the hard
 * 640x480 tracking frame, 36 calls a frame, mostly the arms' tiles). */
double regionCost(const cv::Mat &left, const cv::Mat &right, const std::vector<Sample> &samples, int whole,
                  int eighths, int cap)
{
    const int width = right.cols;
    /* right(x - d) = (f R(x1 - 1) + (8 - f) R(x1)) / 8, x1 = x - whole,
     * f = eighths; whole disparities read R(x1) and need x1 + 1 in view. */
    const int step = eighths > 0 ? 1 : 0;
    const int atWeight = 8 - eighths;
    const long long cap8 = 8LL * cap;
    long long sum = 0;
    int counted = 0;
    for (const Sample &s : samples) {
        const int x1 = s.x - whole;
        const int x0 = x1 - step;
        if (x0 < 0 || x0 + 1 >= width)
            continue;
        const unsigned char *l = left.ptr<unsigned char>(s.y) + 3 * s.x;
        const unsigned char *rAt = right.ptr<unsigned char>(s.y) + 3 * x1;
        for (int c = 0; c < 3; ++c) {
            const int far = eighths > 0 ? eighths * rAt[c - 3] : 0;
            const long long diff = std::llabs(8LL * l[c] - far - atWeight * rAt[c]);
            sum += std::min(diff, cap8);
        }
        ++counted;
    }
    return counted > 0 ? (static_cast<double>(sum) / 8.0) / (3.0 * counted) : -1.0;
}

} // namespace

extern "C" int tlTrackerMatchRegion(tlTracker *tracker, const tlImage *mask, const tlWindow *window, int minDisp,
                                    int maxDisp, int costCap, double *disparity, double *cost)
{
    if (!tracker || !mask || !disparity)
        return TL_EINVAL;
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    const int width = tracker->geometry.width, height = tracker->geometry.height;
    if (!_tlValidImage(mask, 1) || mask->width != width || mask->height != height)
        return _tlFail(tracker, TL_EINVAL, "tlTrackerMatchRegion: the mask must be a full-frame 1-channel image");
    if (minDisp < 0 || maxDisp < minDisp || costCap <= 0)
        return _tlFail(tracker, TL_EINVAL, "tlTrackerMatchRegion: range [%d, %d] or cap %d invalid", minDisp,
                       maxDisp, costCap);
    if (window && (window->width < 0 || window->height < 0))
        return _tlFail(tracker, TL_EINVAL, "window has a negative size");
    const tlWindow clipped = _tlClipWindow(window, width, height);
    std::vector<Sample> samples;
    for (int y = clipped.y; y < clipped.y + clipped.height; ++y) {
        const unsigned char *row = mask->data + static_cast<std::size_t>(y) * mask->stride;
        for (int x = clipped.x; x < clipped.x + clipped.width; ++x)
            if (row[x])
                samples.push_back({x, y});
    }
    if (samples.empty())
        return TL_ENOTFOUND;
    /* Only the region's rows are rectified: its columns on the left, those
     * minus the range (and the interpolation's neighbour) on the right. */
    _tlEnsureBgr(tracker, false, cv::Rect(clipped.x, clipped.y, clipped.width, clipped.height));
    _tlEnsureBgr(tracker, true,
                 cv::Rect(clipped.x - maxDisp - 1, clipped.y, clipped.width + maxDisp - minDisp + 2, clipped.height));
    const cv::Mat &left = tracker->left, &right = tracker->right;

    /* Whole disparities first, then eighths of a pixel around the best one,
     * then the parabola through the best eighth and its two neighbours. */
    double bestD = -1.0, bestCost = 0.0;
    for (int d = minDisp; d <= maxDisp; ++d) {
        const double c = regionCost(left, right, samples, d, 0, costCap);
        if (c >= 0.0 && (bestD < 0.0 || c < bestCost)) {
            bestD = d;
            bestCost = c;
        }
    }
    if (bestD < 0.0)
        return TL_ENOTFOUND;
    constexpr int kSteps = 8;
    const double centre = bestD;
    double costs[2 * kSteps + 1];
    for (int k = -kSteps; k <= kSteps; ++k) {
        const double d = centre + static_cast<double>(k) / kSteps;
        const int inEighths = static_cast<int>(centre) * kSteps + k;
        const int whole = inEighths >= 0 ? inEighths / kSteps : -((-inEighths + kSteps - 1) / kSteps);
        costs[k + kSteps] = d < minDisp || d > maxDisp
                                ? -1.0
                                : regionCost(left, right, samples, whole, inEighths - whole * kSteps, costCap);
    }
    int bestStep = kSteps; /* the whole disparity's cost, >= 0 */
    for (int i = 0; i <= 2 * kSteps; ++i)
        if (costs[i] >= 0.0 && costs[i] < costs[bestStep])
            bestStep = i;
    double offset = 0.0;
    if (bestStep > 0 && bestStep < 2 * kSteps && costs[bestStep - 1] >= 0.0 && costs[bestStep + 1] >= 0.0) {
        const double below = costs[bestStep - 1], at = costs[bestStep], above = costs[bestStep + 1];
        const double curvature = below + above - 2.0 * at;
        if (curvature > 0.0)
            offset = 0.5 * (below - above) / curvature;
    }
    *disparity = centre + (bestStep - kSteps + offset) / kSteps;
    if (cost)
        *cost = costs[bestStep];
    return TL_SUCCESS;
}
