/* region_match.cpp - one disparity for a masked region of the left image, matched as a whole (a small surface in front of another). */
#include "tracker_internal.h"

#include <tracklib/tlStereo.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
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

/* The cost at d = whole + eighths / 8 (0 <= eighths < 8) is the mean over
 * the region's samples and channels of min(|left - right(x - d)|, cap),
 * the right view linearly interpolated between columns: right(x - d) =
 * (f R(x1 - 1) + (8 - f) R(x1)) / 8, x1 = x - whole, f = eighths. Samples
 * whose interpolation leaves the image are skipped (whole disparities read
 * R(x1) and need x1 + 1 in view). In integers scaled by 8: every
 * disparity the search asks for is a multiple of an eighth, so the
 * interpolated colour, its difference and their sum are exact eighths and
 * the mean is the one double arithmetic gives. With a = 8 (L - R(x1)) and
 * b = R(x1) - R(x1 - 1), the scaled difference is |a + f b|: the seven
 * eighths above one whole disparity share a and b, computed once.
 *
 * The region is held as row runs and its samples' left colours in one
 * contiguous row (3 bytes a sample, in run order); each disparity copies
 * the right view's matching bytes into a row of the same layout, so the
 * sums run over contiguous memory (vectorised; the runs of a 6 px arm tile
 * are 18 bytes, too short to vectorise one by one). Integer sums in any
 * order are the same sums: the costs are those of a loop over the samples
 * one by one, to the bit. */

/* Bytes summed in an int before they are added to the 64-bit total: 2040
 * (the largest scaled difference) times this stays below 2^31. */
constexpr int kChunk = 1 << 16;

/* Sum over i < n of min(|l[i] - r[i]|, cap), cap <= 255. Compiled for SSE2
 * and AVX2 (target_clones picks at load time), integer arithmetic either
 * way. */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target_clones("avx2", "default")))
#endif
long long sumCapped(const uint8_t *l, const uint8_t *r, int n, int cap)
{
    long long total = 0;
    for (int start = 0; start < n; start += kChunk) {
        const int end = std::min(n, start + kChunk);
        int sum = 0;
        for (int i = start; i < end; ++i) {
            const int diff = l[i] > r[i] ? l[i] - r[i] : r[i] - l[i];
            sum += std::min(diff, cap);
        }
        total += sum;
    }
    return total;
}

/* sums[f - 1] = sum over i < n of min(|a[i] + f b[i]|, cap8) for f = 1..7,
 * cap8 <= 2040 (|a + f b| <= 2040 never needs more). */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target_clones("avx2", "default")))
#endif
void sumEighths(const int16_t *a, const int16_t *b, int n, int cap8, long long sums[7])
{
    for (int f = 1; f < 8; ++f) {
        long long total = 0;
        for (int start = 0; start < n; start += kChunk) {
            const int end = std::min(n, start + kChunk);
            int sum = 0;
            for (int i = start; i < end; ++i) {
                const int16_t v = static_cast<int16_t>(a[i] + f * b[i]);
                const int16_t mag = v < 0 ? static_cast<int16_t>(-v) : v;
                sum += std::min<int>(mag, cap8);
            }
            total += sum;
        }
        sums[f - 1] = total;
    }
}

/* a = 8 (l - r1), b = r1 - r1[-3] (the pixel's left neighbour, same channel) over n bytes. */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
__attribute__((target_clones("avx2", "default")))
#endif
void eighthTerms(const uint8_t *l, const uint8_t *r1, int n, int16_t *a, int16_t *b)
{
    for (int i = 0; i < n; ++i) {
        a[i] = static_cast<int16_t>(8 * (l[i] - r1[i]));
        b[i] = static_cast<int16_t>(r1[i] - r1[i - 3]);
    }
}

class RegionCost {
public:
    RegionCost(const cv::Mat &left, const cv::Mat &right, _tlRegionScratch &scratch, int cap)
        : left_(left), right_(right), s_(scratch), cap_(cap)
    {
    }

    /* The mask's set pixels inside `window` as runs. RETURN the number of
     * samples. */
    int findRuns(const tlImage &mask, const tlWindow &window)
    {
        s_.runs.clear();
        s_.left.clear();
        count_ = 0;
        for (int y = window.y; y < window.y + window.height; ++y) {
            const unsigned char *row = mask.data + static_cast<std::size_t>(y) * mask.stride;
            const int end = window.x + window.width;
            for (int x = window.x; x < end;) {
                if (!row[x]) {
                    ++x;
                    continue;
                }
                const int x0 = x;
                while (x < end && row[x])
                    ++x;
                s_.runs.push_back({y, x0, x});
                count_ += x - x0;
                minX_ = s_.runs.size() == 1 ? x0 : std::min(minX_, x0);
                maxX_ = s_.runs.size() == 1 ? x - 1 : std::max(maxX_, x - 1);
            }
        }
        return count_;
    }

    /* The runs' left colours gathered in one row (the left view must be
     * rectified there). */
    void readLeft()
    {
        s_.left.resize(3 * static_cast<std::size_t>(count_));
        uint8_t *out = s_.left.data();
        for (const _tlRegionScratch::Run &run : s_.runs) {
            const std::size_t bytes = 3 * static_cast<std::size_t>(run.x1 - run.x0);
            std::memcpy(out, left_.ptr<uint8_t>(run.y) + 3 * run.x0, bytes);
            out += bytes;
        }
    }

    /* The cost at the whole disparity d; -1 when no sample is left. */
    double whole(int d)
    {
        const int counted = prepare(d, 0);
        if (counted == 0)
            return -1.0;
        const long long sum = 8 * sumCapped(leftRow(), s_.right.data(), 3 * counted, std::min(cap_, 255));
        return mean(sum, counted);
    }

    /* costs[f - 1] = the cost at d + f / 8, f = 1..7 (-1 when no sample is left). */
    void eighthsAbove(int d, double costs[7])
    {
        const int counted = prepare(d, 1);
        if (counted == 0) {
            std::fill(costs, costs + 7, -1.0);
            return;
        }
        const int n = 3 * counted;
        s_.a.resize(n);
        s_.b.resize(n);
        /* the right row holds each run's bytes from one pixel left of x1 */
        const uint8_t *l = leftRow(), *r = s_.right.data();
        int16_t *a = s_.a.data(), *b = s_.b.data();
        for (const _tlRegionScratch::Run &run : s_.clippedRuns) {
            const int bytes = 3 * (run.x1 - run.x0);
            eighthTerms(l, r + 3, bytes, a, b);
            l += bytes;
            r += bytes + 3;
            a += bytes;
            b += bytes;
        }
        long long sums[7];
        sumEighths(s_.a.data(), s_.b.data(), n, std::min(8 * cap_, 2040), sums);
        for (int f = 0; f < 7; ++f)
            costs[f] = mean(sums[f], counted);
    }

private:
    static double mean(long long sum, int counted)
    {
        return (static_cast<double>(sum) / 8.0) / (3.0 * counted);
    }

    const uint8_t *leftRow() const { return clipped_ ? s_.clippedLeft.data() : s_.left.data(); }

    /* Copies the right view's bytes at x - d (and, for `step` 1, the pixel
     * before each run) into the right row, the runs clipped to the samples
     * whose match stays in the image. RETURN the samples counted. */
    int prepare(int d, int step)
    {
        const int width = right_.cols;
        /* a sample x is counted when 0 <= x - d - step and x - d - step + 1 < width */
        const int lo = d + step, hi = width - 1 + d + step;
        clipped_ = minX_ < lo || maxX_ >= hi;
        s_.clippedRuns.clear();
        if (clipped_)
            s_.clippedLeft.clear();
        int counted = 0;
        for (const _tlRegionScratch::Run &run : s_.runs) {
            const int x0 = std::max(run.x0, lo), x1 = std::min(run.x1, hi);
            if (x0 < x1) {
                s_.clippedRuns.push_back({run.y, x0, x1});
                counted += x1 - x0;
            }
        }
        s_.right.resize(3 * (static_cast<std::size_t>(counted) + step * s_.clippedRuns.size()));
        uint8_t *out = s_.right.data();
        const uint8_t *leftFrom = s_.left.data();
        for (const _tlRegionScratch::Run &run : s_.runs) {
            const int x0 = std::max(run.x0, lo), x1 = std::min(run.x1, hi);
            if (x0 < x1) {
                const std::size_t bytes = 3 * static_cast<std::size_t>(x1 - x0 + step);
                std::memcpy(out, right_.ptr<uint8_t>(run.y) + 3 * (x0 - d - step), bytes);
                out += bytes;
                if (clipped_)
                    s_.clippedLeft.insert(s_.clippedLeft.end(), leftFrom + 3 * (x0 - run.x0),
                                          leftFrom + 3 * (x1 - run.x0));
            }
            leftFrom += 3 * (run.x1 - run.x0);
        }
        return counted;
    }

    const cv::Mat &left_, &right_;
    _tlRegionScratch &s_;
    const int cap_;
    int count_ = 0, minX_ = 0, maxX_ = 0;
    bool clipped_ = false;
};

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
    RegionCost region(tracker->left, tracker->right, tracker->regionScratch, costCap);
    if (region.findRuns(*mask, clipped) == 0)
        return TL_ENOTFOUND;
    /* Only the region's rows are rectified: its columns on the left, those
     * minus the range (and the interpolation's neighbour) on the right. */
    _tlEnsureBgr(tracker, false, cv::Rect(clipped.x, clipped.y, clipped.width, clipped.height));
    region.readLeft();
    _tlEnsureBgr(tracker, true,
                 cv::Rect(clipped.x - maxDisp - 1, clipped.y, clipped.width + maxDisp - minDisp + 2, clipped.height));

    /* Whole disparities first, then eighths of a pixel around the best one,
     * then the parabola through the best eighth and its two neighbours. */
    std::vector<double> &wholeCosts = tracker->regionScratch.wholeCosts;
    wholeCosts.assign(static_cast<std::size_t>(maxDisp - minDisp + 1), -1.0);
    int best = -1;
    for (int d = minDisp; d <= maxDisp; ++d) {
        const double c = wholeCosts[d - minDisp] = region.whole(d);
        if (c >= 0.0 && (best < 0 || c < wholeCosts[best - minDisp]))
            best = d;
    }
    if (best < 0)
        return TL_ENOTFOUND;
    /* costs[k + 8] is the cost at best + k / 8, -1 outside the range; the
     * whole ones (k = -8, 0, 8) are those just computed. */
    constexpr int kSteps = 8;
    double costs[2 * kSteps + 1];
    std::fill(costs, costs + 2 * kSteps + 1, -1.0);
    costs[kSteps] = wholeCosts[best - minDisp];
    if (best > minDisp) {
        costs[0] = wholeCosts[best - 1 - minDisp];
        region.eighthsAbove(best - 1, costs + 1);
    }
    if (best < maxDisp) {
        region.eighthsAbove(best, costs + kSteps + 1);
        costs[2 * kSteps] = wholeCosts[best + 1 - minDisp];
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
    *disparity = best + (bestStep - kSteps + offset) / kSteps;
    if (cost)
        *cost = costs[bestStep];
    return TL_SUCCESS;
}
