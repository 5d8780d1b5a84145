/// @file module_head.cpp - hmLib module: the head's rules (torso below, size and ratio) and the face's colour.
#include "module_internal.h"

#include <tracklib/tlFilter.h>
#include <tracklib/tlUtility.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hlmodule {

bool torsoBelow(tlTracker *tracker, hlModule::State &state, const tlPoint &head,
                const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    tlPoint centre = tlPointMake(head.wx, head.wy - p.headHeightCm / 2.0 - p.torsoHeightCm / 4.0, head.wz);
    if (tlWorld2Image(tracker, &centre, &centre) != TL_SUCCESS)
        return false;
    // The torso is no wider than the head's disparity plane says it is
    // (its depth is the head's within a few cm).
    const double widthPx = tlScaleWorld2Image(&geometry, p.torsoWidthCm, head.id);
    const double heightPx = tlScaleWorld2Image(&geometry, p.torsoHeightCm / 2.0, head.id);
    const tlWindow window = centredWindow(centre.ix, centre.iy, widthPx, heightPx,
                                          geometry.width, geometry.height);
    const double expected = widthPx * heightPx;
    if (window.width * window.height < 0.3 * expected)
        return true;
    const tlDispImage disp =
        narrowDisparity(tracker, state, window, static_cast<int>(std::floor(head.id - p.torsoSearchDispPx)),
                        static_cast<int>(std::ceil(head.id + p.torsoSearchDispPx)));
    if (!disp.data)
        return false;
    int inPlane = 0, valid = 0;
    for (int y = window.y; y < window.y + window.height; ++y) {
        const float *row = reinterpret_cast<const float *>(
            reinterpret_cast<const unsigned char *>(disp.data) + static_cast<std::size_t>(y) * disp.stride);
        for (int x = window.x; x < window.x + window.width; ++x) {
            if (row[x] == TL_DISP_INVALID)
                continue;
            ++valid;
            if (std::abs(row[x] - head.id) <= p.locateTorsoDispPx)
                ++inPlane;
        }
    }
    if (100.0 * valid < p.torsoMinValidPct * window.width * window.height)
        return false;
    return 100.0 * inPlane / valid >= p.locateTorsoFillPct;
}

bool headShapeOk(tlTracker *tracker, hlModule::State &state, const tlObject &object,
                 const tlPoint &head, const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    const double sidePx = 2.0 * tlScaleWorld2Image(&geometry, std::max(p.headWidthCm, p.headHeightCm), head.id);
    const tlWindow window = centredWindow(head.ix, head.iy, sidePx, sidePx, geometry.width, geometry.height);
    if (window.width < 4 || window.height < 4)
        return false;
    tlImage colour;
    tlImage plane = maskView(state.plane, geometry.width, geometry.height);
    tlDispImage disp;
    if (!skinAndDisparity(tracker, state, window, object.color, geometry, colour, disp))
        return false;
    if (tlExtractPlane(&disp, &colour, head.id - p.locateHeadDispPx, head.id + p.locateHeadDispPx,
                       &window, &plane) <= 0)
        return false;
    std::vector<int> columns(static_cast<std::size_t>(window.width), 0), rows(static_cast<std::size_t>(window.height), 0);
    for (int y = 0; y < window.height; ++y) {
        const unsigned char *row = plane.data + static_cast<std::size_t>(window.y + y) * plane.stride + window.x;
        for (int x = 0; x < window.width; ++x)
            if (row[x]) {
                ++columns[static_cast<std::size_t>(x)];
                ++rows[static_cast<std::size_t>(y)];
            }
    }
    auto extent = [](const std::vector<int> &counts) {
        const int peak = *std::max_element(counts.begin(), counts.end());
        int first = -1, last = -1;
        for (int i = 0; i < static_cast<int>(counts.size()); ++i)
            if (counts[static_cast<std::size_t>(i)] * 5 >= peak) {
                if (first < 0)
                    first = i;
                last = i;
            }
        return first < 0 ? 0 : last - first + 1;
    };
    const double widthCm = tlScaleImage2World(&geometry, extent(columns), head.id);
    const double heightCm = tlScaleImage2World(&geometry, extent(rows), head.id);
    if (widthCm < 0.5 * p.headWidthCm || widthCm > 2.0 * p.headWidthCm)
        return false;
    const double ratio = heightCm / widthCm;
    return ratio >= p.headMinRatio && ratio <= p.headMaxRatio;
}

void measureFaceColour(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlPoint &location)
{
    const hlModuleParams &p = state.params;
    if (!p.handSkinFromFace)
        return;
    tlImage left;
    if (tlTrackerLeftImage(tracker, &left) != TL_SUCCESS)
        return;
    const tlWindow window = centredWindow(location.ix, location.iy, std::max(4.0, head.sizePx[0]),
                                          std::max(4.0, head.sizePx[1]), left.width, left.height);
    const tlColorBounds &box = head.color;
    double sumR = 0.0, sumG = 0.0;
    int count = 0;
    for (int y = window.y; y < window.y + window.height; ++y) {
        const unsigned char *row = left.data + static_cast<std::size_t>(y) * left.stride;
        for (int x = window.x; x < window.x + window.width; ++x) {
            const unsigned char *bgr = row + 3 * x;
            const int sum = bgr[0] + bgr[1] + bgr[2];
            if (sum == 0)
                continue;
            const double nr = 255.0 * bgr[2] / sum, ng = 255.0 * bgr[1] / sum;
            if (nr >= box.nrMin && nr <= box.nrMax && ng >= box.ngMin && ng <= box.ngMax) {
                sumR += nr;
                sumG += ng;
                ++count;
            }
        }
    }
    if (count < 20)
        return;
    const tlColorBounds &seed = tlTrackerParams(tracker)->skin;
    const double seedR = (seed.nrMin + seed.nrMax) / 2.0, seedG = (seed.ngMin + seed.ngMax) / 2.0;
    const double shiftR = std::clamp(sumR / count - seedR, -p.handSkinMaxShift, p.handSkinMaxShift);
    const double shiftG = std::clamp(sumG / count - seedG, -p.handSkinMaxShift, p.handSkinMaxShift);
    const int dr = static_cast<int>(std::lround(shiftR)), dg = static_cast<int>(std::lround(shiftG));
    state.handColour = tlColorBounds{seed.nrMin + dr, seed.nrMax + dr, seed.ngMin + dg, seed.ngMax + dg};
    state.haveFaceColour = true;
}

namespace {

// Catmull-Rom interpolation of `row` (n samples) at x; false outside [1, n - 3].
bool sampleRow(const std::vector<float> &row, double x, double &value)
{
    const int i = static_cast<int>(std::floor(x));
    if (i < 1 || i + 2 >= static_cast<int>(row.size()))
        return false;
    const double t = x - i;
    const double p0 = row[i - 1], p1 = row[i], p2 = row[i + 1], p3 = row[i + 2];
    value = p1 + 0.5 * t * (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
    return true;
}

} // namespace

// The face's disparity as the mean of its skin pixels matched within
// headMeanPlanePx of the tracker's median: the block matcher's parabola
// locks each pixel towards whole disparities, and the median picks one of
// the crowded values where the mean lies between them. Moves `location`'s
// world coordinates only.
void meanHeadDepth(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                   tlPoint &location)
{
    const hlModuleParams &p = state.params;
    // Far faces only, by the head's box at its disparity (a near face that a
    // hand half covers is not small: crossing motionBlur lost the head in 2
    // frames when the count of face pixels decided).
    if (p.headMeanPlanePx <= 0.0 || location.id <= 0.0 ||
        tlScaleWorld2Image(&geometry, p.headWidthCm, location.id) *
                tlScaleWorld2Image(&geometry, p.headHeightCm, location.id) >= p.headMeanMaxPx)
        return;
    const tlWindow window = centredWindow(location.ix, location.iy, std::max(4.0, head.sizePx[0]),
                                          std::max(4.0, head.sizePx[1]), geometry.width, geometry.height);
    tlImage colour;
    tlDispImage disp;
    if (window.width < 4 || window.height < 4 ||
        !skinAndDisparity(tracker, state, window, head.color, geometry, colour, disp))
        return;
    double sum = 0.0;
    int count = 0;
    for (int y = window.y; y < window.y + window.height; ++y) {
        const unsigned char *mask = colour.data + static_cast<std::size_t>(y) * colour.stride;
        const float *d = reinterpret_cast<const float *>(reinterpret_cast<const unsigned char *>(disp.data) +
                                                         static_cast<std::size_t>(y) * disp.stride);
        for (int x = window.x; x < window.x + window.width; ++x)
            if (mask[x] && d[x] != TL_DISP_INVALID && std::abs(d[x] - location.id) <= p.headMeanPlanePx) {
                sum += d[x];
                ++count;
            }
    }
    if (count < 20)
        return;
    moveToDisparity(geometry, sum / count, location);
}

bool refineHeadDepth(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                     tlPoint &location)
{
    const hlModuleParams &p = state.params;
    if (p.headRefineRangePx <= 0.0 || location.id <= 0.0) {
        meanHeadDepth(tracker, state, head, geometry, location);
        return false;
    }
    const tlWindow window = centredWindow(location.ix, location.iy, std::max(4.0, head.sizePx[0]),
                                          std::max(4.0, head.sizePx[1]), geometry.width, geometry.height);
    tlImage colour, right, left;
    tlDispImage disp;
    if (window.width < 4 || window.height < 4 ||
        !skinAndDisparity(tracker, state, window, head.color, geometry, colour, disp) ||
        tlTrackerRightImage(tracker, &right) != TL_SUCCESS || tlTrackerLeftWindow(tracker, &window, &left) != TL_SUCCESS)
        return false;
    const auto grey = [](const unsigned char *bgr) { return 0.114f * bgr[0] + 0.587f * bgr[1] + 0.299f * bgr[2]; };
    // The face's pixels: skin, and matched within headRefinePlanePx of the
    // median (a pixel of the wall or hair that passes the skin filter, as
    // JPEG's chroma blur lets the face's edge do, pulls the shift towards
    // its own depth: the head 3.3 cm off). Their left grey values, and the
    // right image's rows, whole (the shifted face may reach any column).
    struct Sample {
        int row, x;
        float value;
    };
    std::vector<Sample> samples;
    std::vector<std::vector<float>> rightRows(static_cast<std::size_t>(window.height));
    for (int y = window.y; y < window.y + window.height; ++y) {
        const unsigned char *mask = colour.data + static_cast<std::size_t>(y) * colour.stride;
        const unsigned char *l = left.data + static_cast<std::size_t>(y) * left.stride;
        const float *d = reinterpret_cast<const float *>(reinterpret_cast<const unsigned char *>(disp.data) +
                                                         static_cast<std::size_t>(y) * disp.stride);
        for (int x = window.x; x < window.x + window.width; ++x)
            if (mask[x] && d[x] != TL_DISP_INVALID && std::abs(d[x] - location.id) <= p.headRefinePlanePx)
                samples.push_back({y - window.y, x, grey(l + 3 * x)});
        std::vector<float> &row = rightRows[static_cast<std::size_t>(y - window.y)];
        row.resize(static_cast<std::size_t>(right.width));
        const unsigned char *r = right.data + static_cast<std::size_t>(y) * right.stride;
        for (int x = 0; x < right.width; ++x)
            row[static_cast<std::size_t>(x)] = grey(r + 3 * x);
    }
    if (static_cast<int>(samples.size()) < p.headRefineMinPx)
        return false;
    // Zero-mean normalised correlation of the face with the right image
    // shifted by s (sub-pixel, interpolated), maximised: one cost over
    // hundreds of pixels, whose optimum does not lock to whole pixels as the
    // block matcher's per-pixel parabola does. The cost is its negative.
    const auto cost = [&](double s, double &value) {
        double sumL = 0.0, sumR = 0.0, sumLL = 0.0, sumRR = 0.0, sumLR = 0.0;
        int n = 0;
        for (const Sample &sample : samples) {
            double r;
            if (!sampleRow(rightRows[static_cast<std::size_t>(sample.row)], sample.x - s, r))
                return false;
            sumL += sample.value;
            sumR += r;
            sumLL += double(sample.value) * sample.value;
            sumRR += r * r;
            sumLR += sample.value * r;
            ++n;
        }
        const double varL = sumLL - sumL * sumL / n, varR = sumRR - sumR * sumR / n;
        value = varL > 0.0 && varR > 0.0 ? -(sumLR - sumL * sumR / n) / std::sqrt(varL * varR) : 0.0;
        return true;
    };
    const double step = 0.05; // [px], then a parabola through the best three
    const int steps = static_cast<int>(std::lround(p.headRefineRangePx / step));
    std::vector<double> costs(static_cast<std::size_t>(2 * steps + 1));
    for (int k = -steps; k <= steps; ++k)
        if (!cost(location.id + k * step, costs[static_cast<std::size_t>(k + steps)]))
            return false;
    const auto best = std::min_element(costs.begin(), costs.end());
    const int k = static_cast<int>(best - costs.begin());
    if (k == 0 || k == 2 * steps) // the minimum lies beyond the range: keep the matcher's
        return false;
    const double a = costs[static_cast<std::size_t>(k - 1)], b = costs[static_cast<std::size_t>(k)],
                 c = costs[static_cast<std::size_t>(k + 1)];
    const double offset = a + c - 2.0 * b > 0.0 ? 0.5 * (a - c) / (a + c - 2.0 * b) : 0.0;
    return moveToDisparity(geometry, location.id + (k - steps + offset) * step, location);
}

} // namespace hlmodule
