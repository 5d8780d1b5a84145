/// @file module_window.cpp - hmLib module helpers: windows, skin masks and narrow-range disparity in a window.
#include "module_internal.h"

#include <tracklib/tlFilter.h>
#include <tracklib/tlUtility.h>

#include <Eigen/Core>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hlmodule {

tlImage maskView(std::vector<unsigned char> &buffer, int width, int height)
{
    buffer.resize(static_cast<std::size_t>(width) * height);
    return tlImage{width, height, width, 1, buffer.data()};
}

tlWindow centredWindow(double u, double v, double widthPx, double heightPx, int width, int height)
{
    int x0 = static_cast<int>(std::floor(u - widthPx / 2.0));
    int y0 = static_cast<int>(std::floor(v - heightPx / 2.0));
    int x1 = static_cast<int>(std::ceil(u + widthPx / 2.0));
    int y1 = static_cast<int>(std::ceil(v + heightPx / 2.0));
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, width);
    y1 = std::min(y1, height);
    return tlWindow{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

// The object's colour filtered into the module's colour mask inside `window`
// (only that window is rectified). RETURN false when trackLib refused.
bool skinInWindow(tlTracker *tracker, hlModule::State &state, const tlWindow &window,
                  const tlColorBounds &bounds, const tlRectified &geometry, tlImage &colour)
{
    tlImage left;
    colour = maskView(state.colour, geometry.width, geometry.height);
    return tlTrackerLeftWindow(tracker, &window, &left) == TL_SUCCESS &&
           tlFilterColor(&left, &window, &bounds, &colour) == TL_SUCCESS;
}

int skinPixelsIn(tlTracker *tracker, hlModule::State &state, const tlWindow &window, const tlColorBounds &bounds,
                 const tlRectified &geometry)
{
    tlImage colour;
    if (!skinInWindow(tracker, state, window, bounds, geometry, colour))
        return -1;
    int skin = 0;
    for (int y = window.y; y < window.y + window.height; ++y) {
        const unsigned char *row = colour.data + static_cast<std::size_t>(y) * colour.stride;
        for (int x = window.x; x < window.x + window.width; ++x)
            skin += row[x] != 0;
    }
    return skin;
}

bool skinAndDisparity(tlTracker *tracker, hlModule::State &state, const tlWindow &window,
                      const tlColorBounds &bounds, const tlRectified &geometry, tlImage &colour, tlDispImage &disp)
{
    int minDisp, maxDisp;
    fullRange(tracker, minDisp, maxDisp);
    return skinInWindow(tracker, state, window, bounds, geometry, colour) &&
           tlTrackerDisparity(tracker, &window, minDisp, maxDisp, &disp) == TL_SUCCESS;
}

bool moveToDisparity(const tlRectified &geometry, double disparity, tlPoint &point)
{
    tlPoint moved = point;
    moved.id = disparity;
    if (tlImage2WorldGeom(&geometry, &moved, &moved) != TL_SUCCESS)
        return false;
    point.wx = moved.wx;
    point.wy = moved.wy;
    point.wz = moved.wz;
    return true;
}

void fullRange(const tlTracker *tracker, int &minDisp, int &maxDisp)
{
    const tlParams *params = tlTrackerParams(const_cast<tlTracker *>(tracker));
    minDisp = params->stereo.minDisparity;
    maxDisp = params->stereo.minDisparity + params->stereo.numDisparities - 1;
}

// Disparity of the current pair inside `window` searched only over
// [minDisp, maxDisp], with the tracker's matcher settings (block size from
// `blockSize` when > 0). The tracker's cache cannot give this: a region it
// already matched over the full range answers a narrower request with the
// full-range values. RETURN a view of the module's map (valid until the next
// call), or a map with data NULL on failure.
tlDispImage narrowDisparity(tlTracker *tracker, hlModule::State &state, const tlWindow &window, int minDisp,
                            int maxDisp, int blockSize)
{
    tlDispImage none{0, 0, 0, nullptr};
    tlRectified geometry;
    if (tlTrackerGeometry(tracker, &geometry) != TL_SUCCESS)
        return none;
    state.localDisp.create(geometry.height, geometry.width, CV_32F);
    tlDispImage out{state.localDisp.cols, state.localDisp.rows, static_cast<int>(state.localDisp.step),
                    reinterpret_cast<float *>(state.localDisp.data)};
    tlStereoParams stereo = tlTrackerParams(tracker)->stereo;
    if (blockSize > 0)
        stereo.blockSize = blockSize;
    // No range guard: these ranges are chosen around a part already located
    // and checked (the hand's skin over its blob's -2..+6 with a 7 px block,
    // the chest over the head's +-8), the guard is for locating and tracking.
    // Measured (hot_eval, full table, trackLib's guard 8): 94 broken with it
    // here too, 91 without (tilt left arms 4.9 -> 5.0 deg with it).
    stereo.rangeGuard = 0;
    minDisp = std::max(minDisp, stereo.minDisparity);
    // Uncached and window-only: trackLib rectifies and greys just this window.
    if (maxDisp < minDisp || tlTrackerMatchWindow(tracker, &window, minDisp, maxDisp, &stereo, &out) != 0)
        return none;
    return out;
}

void surfaceToCentre(const tlRectified &geometry, double aboveCm, double behindCm, tlPoint &point)
{
    Eigen::Vector3d ray(point.wx, point.wy - geometry.cameraHeightCm, point.wz);
    if (ray.norm() <= 0.0)
        return;
    ray *= behindCm / ray.norm();
    point.wx += ray.x();
    point.wy += ray.y() + aboveCm;
    point.wz += ray.z();
}

bool planeExtentPx(hlModule::State &state, const tlImage &plane, const tlWindow &window, double u, double v, int gapPx,
                   int &widthPx, int &heightPx)
{
    widthPx = heightPx = 0;
    if (window.width <= 0 || window.height <= 0)
        return false;
    const cv::Mat inPlane(window.height, window.width, CV_8U,
                          plane.data + static_cast<std::size_t>(window.y) * plane.stride + window.x,
                          static_cast<std::size_t>(plane.stride));
    cv::Mat &joined = state.extentJoined, &labels = state.extentLabels;
    if (gapPx > 0)
        cv::dilate(inPlane, joined, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(gapPx + 1, gapPx + 1)));
    else
        inPlane.copyTo(joined);
    if (gapPx < 0) {
        // Every pixel of the plane counts, as one component (label 1).
        if (cv::countNonZero(joined) == 0)
            return false;
        cv::threshold(joined, joined, 0, 1, cv::THRESH_BINARY);
        joined.convertTo(labels, CV_32S);
    } else if (cv::connectedComponents(joined, labels, 8, CV_32S) < 2) {
        return false;
    }
    // The component holding (u, v), or the one nearest it (the first in
    // row order among equally near ones).
    const int cx = static_cast<int>(std::lround(u)) - window.x, cy = static_cast<int>(std::lround(v)) - window.y;
    int label = 0;
    double nearest = 0.0;
    for (int y = 0; y < labels.rows; ++y) {
        const int *row = labels.ptr<int>(y);
        for (int x = 0; x < labels.cols; ++x)
            if (const int l = row[x]; l > 0) {
                const double d2 = double(x - cx) * (x - cx) + double(y - cy) * (y - cy);
                if (label == 0 || d2 < nearest) {
                    nearest = d2;
                    label = l;
                }
            }
    }
    std::vector<int> columns(static_cast<std::size_t>(window.width), 0), rows(static_cast<std::size_t>(window.height), 0);
    for (int y = 0; y < window.height; ++y) {
        const unsigned char *row = inPlane.ptr<unsigned char>(y);
        const int *labelled = labels.ptr<int>(y);
        for (int x = 0; x < window.width; ++x)
            if (row[x] && labelled[x] == label) {
                ++columns[static_cast<std::size_t>(x)];
                ++rows[static_cast<std::size_t>(y)];
            }
    }
    auto extent = [](const std::vector<int> &counts) {
        const int peak = *std::max_element(counts.begin(), counts.end());
        int first = -1, last = -1;
        for (int i = 0; i < static_cast<int>(counts.size()); ++i)
            if (peak > 0 && counts[static_cast<std::size_t>(i)] * 5 >= peak) {
                if (first < 0)
                    first = i;
                last = i;
            }
        return first < 0 ? 0 : last - first + 1;
    };
    widthPx = extent(columns);
    heightPx = extent(rows);
    return widthPx > 0;
}

bool skinDisparityAt(const tlDispImage &disp, const tlImage &colour, const tlWindow &box, double share,
                     std::vector<float> &scratch, double &disparity)
{
    scratch.clear();
    for (int y = box.y; y < box.y + box.height; ++y) {
        const float *row = reinterpret_cast<const float *>(reinterpret_cast<const unsigned char *>(disp.data) +
                                                           static_cast<std::size_t>(y) * disp.stride);
        const unsigned char *skin = colour.data + static_cast<std::size_t>(y) * colour.stride;
        for (int x = box.x; x < box.x + box.width; ++x)
            if (skin[x] && row[x] != TL_DISP_INVALID)
                scratch.push_back(row[x]);
    }
    if (scratch.size() < 6)
        return false;
    const std::size_t rank = std::min(scratch.size() - 1, static_cast<std::size_t>(share * scratch.size()));
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(rank), scratch.end());
    disparity = scratch[rank];
    return true;
}

bool skinExtentCm(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &centre,
                  double sidePx, double nearHalfPx, double farHalfPx, int gapPx, const tlRectified &geometry,
                  double &widthCm, double &heightCm)
{
    widthCm = heightCm = 0.0;
    const tlWindow window = centredWindow(centre.ix, centre.iy, sidePx, sidePx, geometry.width, geometry.height);
    if (window.width < 4 || window.height < 4)
        return false;
    tlImage colour;
    tlImage plane = maskView(state.plane, geometry.width, geometry.height);
    tlDispImage disp;
    if (!skinAndDisparity(tracker, state, window, object.color, geometry, colour, disp) ||
        tlExtractPlane(&disp, &colour, centre.id - farHalfPx, centre.id + nearHalfPx, &window, &plane) <= 0)
        return false;
    int widthPx = 0, heightPx = 0;
    if (!planeExtentPx(state, plane, window, centre.ix, centre.iy, gapPx, widthPx, heightPx))
        return false;
    widthCm = tlScaleImage2World(&geometry, widthPx, centre.id);
    heightCm = tlScaleImage2World(&geometry, heightPx, centre.id);
    return true;
}

} // namespace hlmodule
