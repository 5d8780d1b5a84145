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

/* Mean over the samples and channels of min(|left - right(x - d)|, cap),
 * the right view linearly interpolated between columns; samples whose
 * interpolation leaves the image are skipped. RETURN -1 when none is left. */
double regionCost(const cv::Mat &left, const cv::Mat &right, const std::vector<Sample> &samples, double d,
                  int cap)
{
    const int width = right.cols;
    const double shift = std::floor(d);
    const double frac = d - shift;
    const int whole = static_cast<int>(shift);
    double sum = 0.0;
    int counted = 0;
    for (const Sample &s : samples) {
        /* right(x - d) = (1 - t) right(x0) + t right(x0 + 1), x0 = floor(x - d). */
        const int x1 = s.x - whole;                    /* x - floor(d) */
        const int x0 = frac > 0.0 ? x1 - 1 : x1;       /* floor(x - d) */
        const double t = frac > 0.0 ? 1.0 - frac : 0.0;
        if (x0 < 0 || x0 + 1 >= width)
            continue;
        const unsigned char *l = left.ptr<unsigned char>(s.y) + 3 * s.x;
        const unsigned char *r0 = right.ptr<unsigned char>(s.y) + 3 * x0;
        const unsigned char *r1 = r0 + 3;
        for (int c = 0; c < 3; ++c) {
            const double r = (1.0 - t) * r0[c] + t * r1[c];
            sum += std::min(std::abs(l[c] - r), static_cast<double>(cap));
        }
        ++counted;
    }
    return counted > 0 ? sum / (3.0 * counted) : -1.0;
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
        const double c = regionCost(left, right, samples, d, costCap);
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
        costs[k + kSteps] = d < minDisp || d > maxDisp ? -1.0 : regionCost(left, right, samples, d, costCap);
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
