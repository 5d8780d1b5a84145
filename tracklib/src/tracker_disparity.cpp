/* tracker_disparity.cpp - the tracker's disparity per frame: windows matched once and cached, masked requests in strips, one-off matches with other settings. */
#include "stereo_internal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

using namespace tl_stereo;

namespace {

bool contains(const tlWindow &outer, const tlWindow &inner)
{
    return inner.x >= outer.x && inner.y >= outer.y &&
           inner.x + inner.width <= outer.x + outer.width &&
           inner.y + inner.height <= outer.y + outer.height;
}

bool overlaps(const tlWindow &a, const tlWindow &b)
{
    return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

} // namespace

extern "C" int tlTrackerDisparity(tlTracker *tracker, const tlWindow *window, int minDisp,
                                  int maxDisp, tlDispImage *view)
{
    if (!tracker || !view)
        return TL_EINVAL;
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    if (minDisp < 0 || maxDisp < minDisp || maxDisp - minDisp + 1 > kMaxDisparities)
        return _tlFail(tracker, TL_EINVAL, "disparity range [%d, %d] is invalid (0 <= min <= max, at most %d values)",
                       minDisp, maxDisp, kMaxDisparities);
    if (window && (window->width < 0 || window->height < 0))
        return _tlFail(tracker, TL_EINVAL, "window has a negative size");
    if (!validParams(tracker->params.stereo))
        return _tlFail(tracker, TL_EINVAL, "stereo block size %d is not odd in [%d, %d]",
                       tracker->params.stereo.blockSize, kMinBlockSize, kMaxBlockSize);
    cv::Mat &disparity = tracker->disparity;
    const tlWindow clipped = _tlClipWindow(window, disparity.cols, disparity.rows);
    *view = _tlDispView(disparity);
    if (clipped.width == 0 || clipped.height == 0)
        return TL_SUCCESS;

    /* Covered: a region of this frame holds the window, searched over a
     * range that includes the one asked for. */
    for (const _tlDispRegion &region : tracker->dispRegions)
        if (contains(region.window, clipped) && region.minDisp <= minDisp && region.maxDisp >= maxDisp)
            return TL_SUCCESS;

    /* The grey pair exists only where something asked for it: make the
     * matcher's reads (plus the x-Sobel's one-pixel border) valid first. */
    int searchMin = minDisp, searchMax = maxDisp;
    guardedRange(minDisp, maxDisp, tracker->params.stereo.rangeGuard, searchMin, searchMax);
    const MatchGeometry g = matchGeometry(disparity.cols, disparity.rows, clipped, searchMin, searchMax,
                                          tracker->params.stereo.blockSize);
    if (!g.empty) {
        _tlEnsureGray(tracker, false, cv::Rect(g.xa - 1, g.ya - 1, g.columns + 2, g.yb - g.ya + 2));
        _tlEnsureGray(tracker, true, cv::Rect(g.rightX0 - 1, g.ya - 1, g.rightX1 - g.rightX0 + 2, g.yb - g.ya + 2));
    }
    computeDisparity(tracker->leftGray, tracker->rightGray, clipped, minDisp, maxDisp,
                     tracker->params.stereo, disparity);
    tracker->dispWritten.push_back(clipped);
    /* The new values overwrite part of any overlapping region, which then no
     * longer holds what its range promised: forget it. */
    auto &regions = tracker->dispRegions;
    regions.erase(std::remove_if(regions.begin(), regions.end(),
                                 [&](const _tlDispRegion &region) { return overlaps(region.window, clipped); }),
                  regions.end());
    regions.push_back(_tlDispRegion{clipped, minDisp, maxDisp});
    return TL_SUCCESS;
}

/* Rows of one strip of tlTrackerMaskedDisparity: each strip costs the
 * block's height (15 rows by default) of column sums beyond its own rows,
 * so short strips waste that and tall ones take in the gaps between the
 * mask's parts. */
constexpr int kMaskStripRows = 40;

extern "C" int tlTrackerMaskedDisparity(tlTracker *tracker, const tlImage *mask, const tlWindow *window,
                                        int minDisp, int maxDisp, tlDispImage *view)
{
    if (!tracker || !view)
        return TL_EINVAL;
    if (!window)
        return _tlFail(tracker, TL_EINVAL, "tlTrackerMaskedDisparity: NULL window");
    /* an empty request: the argument checks and the view, nothing matched */
    const tlWindow none{0, 0, 0, 0};
    if (const int status = tlTrackerDisparity(tracker, &none, minDisp, maxDisp, view); status != TL_SUCCESS)
        return status;
    if (!_tlValidImage(mask, 1) || mask->width != view->width || mask->height != view->height)
        return _tlFail(tracker, TL_EINVAL, "tlTrackerMaskedDisparity: mask must be a 1-channel full-frame image");
    if (window->width < 0 || window->height < 0)
        return _tlFail(tracker, TL_EINVAL, "window has a negative size");
    const tlWindow clipped = _tlClipWindow(window, mask->width, mask->height);
    const cv::Mat maskMat(mask->height, mask->width, CV_8U, mask->data, static_cast<size_t>(mask->stride));
    for (int y = clipped.y; y < clipped.y + clipped.height; y += kMaskStripRows) {
        const cv::Rect strip(clipped.x, y, clipped.width, std::min(kMaskStripRows, clipped.y + clipped.height - y));
        const cv::Rect part = cv::boundingRect(maskMat(strip)) + strip.tl();
        if (part.empty())
            continue;
        const tlWindow partWindow{part.x, part.y, part.width, part.height};
        if (const int status = tlTrackerDisparity(tracker, &partWindow, minDisp, maxDisp, view); status != TL_SUCCESS)
            return status;
    }
    return TL_SUCCESS;
}

extern "C" int tlTrackerMatchWindow(tlTracker *tracker, const tlWindow *window, int minDisp,
                                    int maxDisp, const tlStereoParams *params, tlDispImage *out)
{
    if (!tracker || !out)
        return TL_EINVAL;
    if (!tracker->hasImages)
        return _tlFail(tracker, TL_ENOIMAGES, "no stereo pair: call tlTrackerSetImages first");
    const tlStereoParams &stereo = params ? *params : tracker->params.stereo;
    if (!_tlValidDisp(out) || out->width != tracker->geometry.width ||
        out->height != tracker->geometry.height)
        return _tlFail(tracker, TL_EINVAL, "tlTrackerMatchWindow: output must be a full-frame map");
    if (!validParams(stereo) || minDisp < 0 || maxDisp < minDisp ||
        maxDisp - minDisp + 1 > kMaxDisparities)
        return _tlFail(tracker, TL_EINVAL, "tlTrackerMatchWindow: block %d, range [%d, %d] invalid",
                       stereo.blockSize, minDisp, maxDisp);
    if (window && (window->width < 0 || window->height < 0))
        return _tlFail(tracker, TL_EINVAL, "window has a negative size");
    const tlWindow clipped = _tlClipWindow(window, out->width, out->height);
    if (clipped.width == 0 || clipped.height == 0)
        return TL_SUCCESS;
    int searchMin = minDisp, searchMax = maxDisp;
    guardedRange(minDisp, maxDisp, stereo.rangeGuard, searchMin, searchMax);
    const MatchGeometry g = matchGeometry(out->width, out->height, clipped, searchMin, searchMax,
                                          stereo.blockSize);
    if (!g.empty) {
        _tlEnsureGray(tracker, false, cv::Rect(g.xa - 1, g.ya - 1, g.columns + 2, g.yb - g.ya + 2));
        _tlEnsureGray(tracker, true, cv::Rect(g.rightX0 - 1, g.ya - 1, g.rightX1 - g.rightX0 + 2, g.yb - g.ya + 2));
    }
    cv::Mat outMat = _tlMat(*out);
    computeDisparity(tracker->leftGray, tracker->rightGray, clipped, minDisp, maxDisp, stereo, outMat);
    return TL_SUCCESS;
}
