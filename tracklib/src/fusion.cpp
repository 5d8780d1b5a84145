/* fusion.cpp - colour/disparity fusion: the histogram of filtered pixels against disparity, plane extraction and the blob search. */
#include "tracker_internal.h"
#include "fusion_internal.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

static bool _tlSameSize(const tlImage *mask, const tlDispImage *disp)
{
    return mask->width == disp->width && mask->height == disp->height;
}

static inline const float *_tlDispRow(const tlDispImage *disp, int row)
{
    return reinterpret_cast<const float *>(reinterpret_cast<const unsigned char *>(disp->data) +
                                           static_cast<size_t>(row) * disp->stride);
}

int tlBuildHistogram(const tlImage *mask, const tlDispImage *disp, const tlWindow *window,
                     double binWidthPx, int *histogram, int bins)
{
    if (!_tlValidImage(mask, 1) || !_tlValidDisp(disp) || !histogram || bins <= 0 ||
        !(binWidthPx > 0.0) || !_tlSameSize(mask, disp))
        return TL_EINVAL;
    std::fill(histogram, histogram + bins, 0);
    const tlWindow roi = _tlClipWindow(window, mask->width, mask->height);
    const float binScale = static_cast<float>(1.0 / binWidthPx);
    int counted = 0;
    for (int row = roi.y; row < roi.y + roi.height; ++row) {
        const unsigned char *maskRow = mask->data + static_cast<size_t>(row) * mask->stride;
        const float *dispRow = _tlDispRow(disp, row);
        for (int col = roi.x; col < roi.x + roi.width; ++col) {
            const float d = dispRow[col];
            /* invalid disparities are negative (TL_DISP_INVALID) */
            if (!maskRow[col] || !(d >= 0.0f))
                continue;
            const int bin = static_cast<int>(d * binScale);
            if (bin < bins) {
                ++histogram[bin];
                ++counted;
            }
        }
    }
    if (counted == 0)
        return TL_ENOTFOUND;
    return static_cast<int>(std::max_element(histogram, histogram + bins) - histogram);
}

int tlExtractPlane(const tlDispImage *disp, const tlImage *mask, double minDisp, double maxDisp,
                   const tlWindow *window, tlImage *plane)
{
    if (!_tlValidImage(mask, 1) || !_tlValidDisp(disp) || !_tlValidImage(plane, 1) ||
        !_tlSameSize(mask, disp) || plane->width != mask->width || plane->height != mask->height)
        return TL_EINVAL;
    const tlWindow roi = _tlClipWindow(window, mask->width, mask->height);
    const float low = static_cast<float>(minDisp), high = static_cast<float>(maxDisp);
    int count = 0;
    for (int row = roi.y; row < roi.y + roi.height; ++row) {
        const unsigned char *maskRow = mask->data + static_cast<size_t>(row) * mask->stride;
        unsigned char *planeRow = plane->data + static_cast<size_t>(row) * plane->stride;
        const float *dispRow = _tlDispRow(disp, row);
        for (int col = roi.x; col < roi.x + roi.width; ++col) {
            const float d = dispRow[col];
            const bool inside = maskRow[col] && d >= 0.0f && d >= low && d <= high;
            planeRow[col] = inside ? 255 : 0;
            count += inside;
        }
    }
    return count;
}

int tlFindBlob(const tlDispImage *disp, const tlImage *mask, int blobWidth, int blobHeight,
               double dispCenter, double tolerance, double threshold, const tlWindow *window,
               tlPoint *location, double *confidence)
{
    return _tlFindBlobExtent(disp, mask, blobWidth, blobHeight, dispCenter, tolerance, threshold, window,
                             location, confidence, nullptr);
}

/* The image window covered by the placements (of a blobW x blobH blob, in
 * the integral image `sums` of the plane over `roi`) filled at least
 * `threshold` % and 4-connected to (bestX, bestY): the whole of an object
 * larger than the blob, however shaped, and nothing beyond its plane. */
static tlWindow _tlQualifyingExtent(const cv::Mat &sums, int blobW, int blobH, int bestX, int bestY,
                                    double threshold, const tlWindow &roi)
{
    const int placementsX = sums.cols - blobW, placementsY = sums.rows - blobH;
    const double minCount = threshold / 100.0 * blobW * blobH;
    auto qualifies = [&](int x, int y) {
        const int *top = sums.ptr<int>(y);
        const int *bottom = sums.ptr<int>(y + blobH);
        return bottom[x + blobW] - bottom[x] - top[x + blobW] + top[x] >= minCount;
    };
    cv::Mat seen = cv::Mat::zeros(placementsY, placementsX, CV_8U);
    std::vector<cv::Point> stack{cv::Point(bestX, bestY)};
    seen.at<unsigned char>(bestY, bestX) = 1;
    int x0 = bestX, y0 = bestY, x1 = bestX, y1 = bestY;
    while (!stack.empty()) {
        const cv::Point at = stack.back();
        stack.pop_back();
        x0 = std::min(x0, at.x);
        y0 = std::min(y0, at.y);
        x1 = std::max(x1, at.x);
        y1 = std::max(y1, at.y);
        const cv::Point next[4] = {{at.x - 1, at.y}, {at.x + 1, at.y}, {at.x, at.y - 1}, {at.x, at.y + 1}};
        for (const cv::Point &n : next) {
            if (n.x < 0 || n.y < 0 || n.x >= placementsX || n.y >= placementsY || seen.at<unsigned char>(n.y, n.x))
                continue;
            seen.at<unsigned char>(n.y, n.x) = 1;
            if (qualifies(n.x, n.y))
                stack.push_back(n);
        }
    }
    return tlWindow{roi.x + x0, roi.y + y0, x1 + blobW - x0, y1 + blobH - y0};
}

/* Compiled for SSE2 and AVX2 (target_clones picks at load time), as the
 * matchers' vector loops are: two loops of the blob search, over every
 * pixel and every placement of its box. */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define _TL_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define _TL_VECTOR_CLONES
#endif

/* out[i] = 1 where mask[i] is set and low <= disp[i] <= high, else 0. */
_TL_VECTOR_CLONES
static void _tlPlaneRow(const unsigned char *mask, const float *disp, float low, float high, int n,
                        unsigned char *out)
{
    /* bitwise &: no branches, so the loop vectorises */
    for (int i = 0; i < n; ++i)
        out[i] = static_cast<unsigned char>((mask[i] != 0) & (disp[i] >= low) & (disp[i] <= high));
}

/* counts[x] = the plane pixels of the blobW-wide placement at x between
 * the integral image's rows `top` and `bottom`, for x < n. RETURN the
 * largest (-1 when n is 0). */
_TL_VECTOR_CLONES
static int _tlPlacementCounts(const int *top, const int *bottom, int blobW, int n, int *counts)
{
    int best = -1;
    for (int x = 0; x < n; ++x) {
        counts[x] = bottom[x + blobW] - bottom[x] - top[x + blobW] + top[x];
        best = std::max(best, counts[x]);
    }
    return best;
}

int _tlFindBlobExtent(const tlDispImage *disp, const tlImage *mask, int blobWidth, int blobHeight,
                      double dispCenter, double tolerance, double threshold, const tlWindow *window,
                      tlPoint *location, double *confidence, tlWindow *extent)
{
    if (!_tlValidImage(mask, 1) || !_tlValidDisp(disp) || !_tlSameSize(mask, disp) || !location ||
        blobWidth <= 0 || blobHeight <= 0 || tolerance < 0.0)
        return TL_EINVAL;
    const tlWindow roi = _tlClipWindow(window, mask->width, mask->height);
    if (roi.width == 0 || roi.height == 0)
        return TL_ENOTFOUND;
    /* An object partly outside the window (or the image) is still searched:
     * the blob shrinks to the window rather than failing outright. */
    const int blobW = std::min(blobWidth, roi.width);
    const int blobH = std::min(blobHeight, roi.height);

    /* Only placements that cover a mask pixel can count anything, and the
     * mask is usually a small part of the window (a hand's search box holds
     * one arm): the plane, its integral image and the placements are made
     * over the mask's bounding box widened by the blob (`sub`), not the
     * window. Placements outside `sub` count 0, so the best one, the ties
     * (broken by the distance to the window centre, as before) and the
     * plateau are exactly those of the whole window. */
    const cv::Mat maskMat(mask->height, mask->width, CV_8U, mask->data, static_cast<size_t>(mask->stride));
    const cv::Rect maskBox =
        cv::boundingRect(maskMat(cv::Rect(roi.x, roi.y, roi.width, roi.height))) + cv::Point(roi.x, roi.y);
    if (maskBox.empty())
        return TL_ENOTFOUND;
    const int subX0 = std::max(roi.x, maskBox.x - (blobW - 1));
    const int subY0 = std::max(roi.y, maskBox.y - (blobH - 1));
    const int subX1 = std::min(roi.x + roi.width, maskBox.x + maskBox.width + blobW - 1);
    const int subY1 = std::min(roi.y + roi.height, maskBox.y + maskBox.height + blobH - 1);
    tlWindow sub{subX0, subY0, subX1 - subX0, subY1 - subY0};
    if (sub.width < blobW || sub.height < blobH)
        return TL_ENOTFOUND; /* unreachable: the blob fits the window and sub reaches it */

    /* The plane: mask pixels at dispCenter +- tolerance, as 0/1 in `sub`. */
    const float low = static_cast<float>(dispCenter - tolerance);
    const float high = static_cast<float>(dispCenter + tolerance);
    cv::Mat plane(sub.height, sub.width, CV_8U);
    for (int row = 0; row < sub.height; ++row) {
        const unsigned char *maskRow =
            mask->data + static_cast<size_t>(sub.y + row) * mask->stride + sub.x;
        const float *dispRow = _tlDispRow(disp, sub.y + row) + sub.x;
        _tlPlaneRow(maskRow, dispRow, low, high, sub.width, plane.ptr<unsigned char>(row));
    }

    /* With a threshold above 2 % every placement that can win, extend the
     * plateau (counts within 2 % of the area of a winner that fills at
     * least `threshold`) or join the extent covers a plane pixel: the
     * placements may then be narrowed further to the plane's bounding box
     * widened by the blob, with exactly the same outcome (a cabinet's mask
     * holds a hand-sized plane at a hand's depth). */
    if (threshold > 2.0) {
        const cv::Rect planeBox = cv::boundingRect(plane);
        if (planeBox.empty())
            return TL_ENOTFOUND; /* no placement counts anything */
        const int tightX0 = std::max(sub.x, sub.x + planeBox.x - (blobW - 1));
        const int tightY0 = std::max(sub.y, sub.y + planeBox.y - (blobH - 1));
        const int tightX1 = std::min(sub.x + sub.width, sub.x + planeBox.x + planeBox.width + blobW - 1);
        const int tightY1 = std::min(sub.y + sub.height, sub.y + planeBox.y + planeBox.height + blobH - 1);
        if (tightX1 - tightX0 >= blobW && tightY1 - tightY0 >= blobH) {
            plane = plane(cv::Rect(tightX0 - sub.x, tightY0 - sub.y, tightX1 - tightX0, tightY1 - tightY0));
            sub = tlWindow{tightX0, tightY0, tightX1 - tightX0, tightY1 - tightY0};
        }
    }

    /* Every placement's count from the integral image (4 reads each): the
     * exhaustive search the seed skipped for speed costs O(area of sub). */
    cv::Mat sums;
    cv::integral(plane, sums, CV_32S);
    const int placementsX = sub.width - blobW + 1, placementsY = sub.height - blobH + 1;
    /* Ties go to the placement nearest the window centre, which is the
     * prediction when tracking (twice the offsets keeps it in integers;
     * offsetX/Y turn sub's placements into the window's). */
    const int centreX2 = roi.width - blobW, centreY2 = roi.height - blobH;
    const long offsetX = sub.x - roi.x, offsetY = sub.y - roi.y;
    int bestCount = -1, bestX = 0, bestY = 0;
    long bestDistance = 0;
    /* A row's counts first, in one loop that vectorises, and its maximum:
     * a row whose best is under the best so far changes nothing (most
     * rows once the object's row was passed). */
    std::vector<int> rowCounts(static_cast<size_t>(placementsX));
    for (int y = 0; y < placementsY; ++y) {
        const int *top = sums.ptr<int>(y);
        const int *bottom = sums.ptr<int>(y + blobH);
        int *counts = rowCounts.data();
        if (_tlPlacementCounts(top, bottom, blobW, placementsX, counts) < bestCount)
            continue;
        for (int x = 0; x < placementsX; ++x) {
            const int count = counts[x];
            if (count < bestCount)
                continue;
            const long dx = 2L * (x + offsetX) - centreX2, dy = 2L * (y + offsetY) - centreY2;
            const long distance = dx * dx + dy * dy;
            if (count > bestCount || distance < bestDistance) {
                bestCount = count;
                bestX = x;
                bestY = y;
                bestDistance = distance;
            }
        }
    }
    const double fill = 100.0 * bestCount / (static_cast<double>(blobW) * blobH);
    if (bestCount <= 0 || fill < threshold)
        return TL_ENOTFOUND;

    /* An object larger than the blob has a plateau of (nearly) equally full
     * placements, and the tie-break would bias the centroid towards the
     * window centre. The region measured is the union of the placements
     * along the best one's row and column within 2 % of the best count: the
     * whole object, not one corner of it. */
    auto countAt = [&](int x, int y) {
        const int *top = sums.ptr<int>(y);
        const int *bottom = sums.ptr<int>(y + blobH);
        return bottom[x + blobW] - bottom[x] - top[x + blobW] + top[x];
    };
    const double nearBest = bestCount - 0.02 * blobW * blobH;
    int firstX = bestX, lastX = bestX, firstY = bestY, lastY = bestY;
    while (firstX > 0 && countAt(firstX - 1, bestY) >= nearBest)
        --firstX;
    while (lastX + 1 < placementsX && countAt(lastX + 1, bestY) >= nearBest)
        ++lastX;
    while (firstY > 0 && countAt(bestX, firstY - 1) >= nearBest)
        --firstY;
    while (lastY + 1 < placementsY && countAt(bestX, lastY + 1) >= nearBest)
        ++lastY;

    /* Centroid and median disparity of the plane pixels in that region:
     * integer sums (exact, as the doubles were), and the median found in a
     * histogram of 1/16 px bins first, so only the values of the bin holding
     * it are partially sorted; the same element nth_element over all would
     * pick (binning is monotonic in d). */
    constexpr float kBinsPerPx = 16.0f;
    const int bins = static_cast<int>((high - low) * kBinsPerPx) + 2;
    const bool binned = bins > 0 && bins <= 4096;
    std::vector<int> histogram(binned ? static_cast<size_t>(bins) : 0, 0);
    auto binOf = [&](float d) { return std::min(static_cast<int>((d - low) * kBinsPerPx), bins - 1); };
    long long sumU = 0, sumV = 0, pixels = 0;
    std::vector<float> disparities;
    for (int row = firstY; row < lastY + blobH; ++row) {
        const unsigned char *planeRow = plane.ptr<unsigned char>(row);
        const float *dispRow = _tlDispRow(disp, sub.y + row) + sub.x;
        long long rowPixels = 0, rowU = 0;
        for (int col = firstX; col < lastX + blobW; ++col) {
            if (!planeRow[col])
                continue;
            ++rowPixels;
            rowU += col;
            if (binned)
                ++histogram[static_cast<size_t>(binOf(dispRow[col]))];
            else
                disparities.push_back(dispRow[col]);
        }
        pixels += rowPixels;
        sumU += rowU;
        sumV += rowPixels * row;
    }
    size_t middle = static_cast<size_t>(pixels / 2);
    if (binned) {
        int medianBin = 0;
        for (size_t below = 0;; ++medianBin) {
            const size_t count = static_cast<size_t>(histogram[static_cast<size_t>(medianBin)]);
            if (below + count > middle) {
                middle -= below;
                break;
            }
            below += count;
        }
        disparities.reserve(static_cast<size_t>(histogram[static_cast<size_t>(medianBin)]));
        for (int row = firstY; row < lastY + blobH; ++row) {
            const unsigned char *planeRow = plane.ptr<unsigned char>(row);
            const float *dispRow = _tlDispRow(disp, sub.y + row) + sub.x;
            for (int col = firstX; col < lastX + blobW; ++col)
                if (planeRow[col] && binOf(dispRow[col]) == medianBin)
                    disparities.push_back(dispRow[col]);
        }
    }
    const double regionCount = static_cast<double>(pixels);
    std::nth_element(disparities.begin(), disparities.begin() + static_cast<long>(middle),
                     disparities.end());
    location->ix = sub.x + static_cast<double>(sumU) / regionCount;
    location->iy = sub.y + static_cast<double>(sumV) / regionCount;
    location->id = disparities[middle];
    if (confidence)
        *confidence = fill;
    if (extent)
        *extent = _tlQualifyingExtent(sums, blobW, blobH, bestX, bestY, threshold, sub);
    return TL_SUCCESS;
}

int _tlSurfaceLocation(const tlDispImage *disp, const tlImage *mask, const tlWindow *window, double disparity,
                       double band, tlPoint *location)
{
    if (!_tlValidImage(mask, 1) || !_tlValidDisp(disp) || !_tlSameSize(mask, disp) || !location || !(band > 0.0))
        return TL_EINVAL;
    const tlWindow roi = _tlClipWindow(window, mask->width, mask->height);
    const float low = static_cast<float>(disparity - band), high = static_cast<float>(disparity + band);
    long long sumU = 0, sumV = 0;
    std::vector<float> disparities;
    for (int row = roi.y; row < roi.y + roi.height; ++row) {
        const unsigned char *maskRow = mask->data + static_cast<size_t>(row) * mask->stride;
        const float *dispRow = _tlDispRow(disp, row);
        for (int col = roi.x; col < roi.x + roi.width; ++col) {
            if (!maskRow[col] || !(dispRow[col] >= low && dispRow[col] <= high))
                continue;
            sumU += col;
            sumV += row;
            disparities.push_back(dispRow[col]);
        }
    }
    if (disparities.size() < static_cast<size_t>(_TL_MIN_SURFACE_PIXELS))
        return TL_ENOTFOUND;
    const size_t middle = disparities.size() / 2;
    std::nth_element(disparities.begin(), disparities.begin() + static_cast<long>(middle), disparities.end());
    const double count = static_cast<double>(disparities.size());
    location->ix = static_cast<double>(sumU) / count;
    location->iy = static_cast<double>(sumV) / count;
    location->id = disparities[middle];
    return TL_SUCCESS;
}

double _tlPairCorrelation(tlTracker *tracker, const tlPoint *location, int width, int height)
{
    if (!(location->id > 0.0))
        return -1.0;
    const int shiftLow = static_cast<int>(std::floor(location->id));
    const int shiftHigh = shiftLow + 1;
    const int cols = tracker->leftGray.cols, rows = tracker->leftGray.rows;
    int x0 = static_cast<int>(std::lround(location->ix - width / 2.0));
    int y0 = static_cast<int>(std::lround(location->iy - height / 2.0));
    int x1 = x0 + width, y1 = y0 + height;
    x0 = std::max(x0, shiftHigh); /* the shifted patch must stay in the right image */
    y0 = std::max(y0, 0);
    x1 = std::min(x1, cols);
    y1 = std::min(y1, rows);
    if (x1 - x0 < 4 || y1 - y0 < 4)
        return 1.0;
    const cv::Rect leftRect(x0, y0, x1 - x0, y1 - y0);
    const cv::Rect rightRect(x0 - shiftHigh, y0, x1 - x0 + 1, y1 - y0);
    _tlEnsureGray(tracker, false, leftRect);
    _tlEnsureGray(tracker, true, rightRect);
    /* cv::TM_CCOEFF_NORMED at the two placements, computed directly: for
     * a 1x2 result cv::matchTemplate's set-up (a DFT or a full correlation
     * pass, temporaries) cost more than the sums (4-5 % of a 640x480
     * tracking frame). Integer sums; a flat strip scores 0,
     * as in OpenCV. */
    const int patchW = leftRect.width, patchH = leftRect.height;
    const double n = static_cast<double>(patchW) * patchH;
    long long sumT = 0, sumT2 = 0, sumI[2] = {0, 0}, sumI2[2] = {0, 0}, sumTI[2] = {0, 0};
    for (int y = 0; y < patchH; ++y) {
        const unsigned char *t = tracker->leftGray.ptr<unsigned char>(y0 + y) + x0;
        const unsigned char *r = tracker->rightGray.ptr<unsigned char>(y0 + y) + rightRect.x;
        int rowT = 0, rowT2 = 0, rowI[2] = {0, 0}, rowI2[2] = {0, 0}, rowTI[2] = {0, 0};
        for (int x = 0; x < patchW; ++x) {
            const int tv = t[x], a = r[x], b = r[x + 1];
            rowT += tv;
            rowT2 += tv * tv;
            rowI[0] += a;
            rowI2[0] += a * a;
            rowTI[0] += tv * a;
            rowI[1] += b;
            rowI2[1] += b * b;
            rowTI[1] += tv * b;
        }
        sumT += rowT;
        sumT2 += rowT2;
        for (int k = 0; k < 2; ++k) {
            sumI[k] += rowI[k];
            sumI2[k] += rowI2[k];
            sumTI[k] += rowTI[k];
        }
    }
    /* A flat patch (every pixel the same grey: no texture to compare) is
     * not judged, as one under 4x4 px; OpenCV's own answer there is decided
     * by its float rounding. */
    if (sumT2 * static_cast<long long>(patchW) * patchH == sumT * sumT)
        return 1.0;
    const double templateVar = std::max(static_cast<double>(sumT2) - static_cast<double>(sumT) * sumT / n, 0.0);
    double best = -1.0;
    for (int k = 0; k < 2; ++k) {
        const double num = static_cast<double>(sumTI[k]) - static_cast<double>(sumT) * sumI[k] / n;
        const double windowVar = static_cast<double>(sumI2[k]) - static_cast<double>(sumI[k]) * sumI[k] / n;
        const double t = std::sqrt(std::max(windowVar, 0.0)) * std::sqrt(templateVar);
        double score;
        if (std::abs(num) < t)
            score = num / t;
        else if (std::abs(num) < t * 1.125)
            score = num > 0 ? 1.0 : -1.0;
        else
            score = 0.0;
        best = std::max(best, score);
    }
    return best;
}
