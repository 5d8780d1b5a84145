/// @file module_hand.cpp - hmLib module: a hand's depth from its own skin and its end along a bare forearm.
#include "module_internal.h"

#include <tracklib/tlUtility.h>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace hlmodule {

void refineHandDepth(tlTracker *tracker, hlModule::State &state, const tlObject &object, tlPoint &location,
                     const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    if (p.handBlockPx <= 0 || location.id <= 0.0)
        return;
    const double sidePx = tlScaleWorld2Image(&geometry, std::max(p.handWidthCm, p.handHeightCm), location.id);
    const double widthPx = std::max(sidePx, object.sizePx[0]) + 4.0, heightPx = std::max(sidePx, object.sizePx[1]) + 4.0;
    const tlWindow window = centredWindow(location.ix, location.iy, widthPx, heightPx, geometry.width, geometry.height);
    if (window.width < 3 || window.height < 3)
        return;
    tlImage colour;
    if (!skinInWindow(tracker, state, window, object.color, geometry, colour))
        return;
    const tlDispImage disp = narrowDisparity(tracker, state, window, static_cast<int>(std::floor(location.id - 2.0)),
                                             static_cast<int>(std::ceil(location.id + 6.0)), p.handBlockPx);
    if (!disp.data)
        return;
    std::vector<float> &values = state.handDepths;
    values.clear();
    for (int y = window.y; y < window.y + window.height; ++y) {
        const float *row = reinterpret_cast<const float *>(
            reinterpret_cast<const unsigned char *>(disp.data) + static_cast<std::size_t>(y) * disp.stride);
        const unsigned char *skin = colour.data + static_cast<std::size_t>(y) * colour.stride;
        for (int x = window.x; x < window.x + window.width; ++x)
            if (skin[x] && row[x] != TL_DISP_INVALID)
                values.push_back(row[x]);
    }
    if (values.size() < 6)
        return;
    const std::size_t rank = std::min(values.size() - 1, static_cast<std::size_t>(p.handNearPercentile * values.size()));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank), values.end());
    const double nearDisp = values[rank];
    if (nearDisp <= location.id)
        return;
    tlPoint refined = location;
    refined.id = nearDisp;
    if (tlImage2WorldGeom(&geometry, &refined, &refined) != TL_SUCCESS)
        return;
    location.wx = refined.wx;
    location.wy = refined.wy;
    location.wz = refined.wz;
}

void findHandEnd(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &head,
                 const tlRectified &geometry, tlPoint &measured)
{
    const hlModuleParams &p = state.params;
    if (p.forearmMinExtentCm <= 0.0 || measured.id <= 0.0)
        return;
    const double side = object.type == TL_HL_R_HAND ? -1.0 : 1.0;
    const Eigen::Vector3d shoulder(head.wx + side * p.shoulderOffsetXCm, head.wy - p.shoulderBelowHeadCm, head.wz);
    const double sidePx = tlScaleWorld2Image(&geometry, 2.0 * p.forearmMinExtentCm + 10.0, measured.id);
    const tlWindow window = centredWindow(measured.ix, measured.iy, sidePx, sidePx, geometry.width, geometry.height);
    if (window.width < 4 || window.height < 4)
        return;
    tlImage colour;
    tlDispImage disp;
    const int nearDisp = static_cast<int>(std::ceil(measured.id + 6.0));
    const int farDisp = std::max(0, static_cast<int>(std::floor(measured.id - 6.0)));
    if (!skinInWindow(tracker, state, window, object.color, geometry, colour) ||
        tlTrackerDisparity(tracker, &window, farDisp, nearDisp, &disp) != TL_SUCCESS)
        return;
    cv::Mat mask(window.height, window.width, CV_8U, cv::Scalar(0));
    cv::Mat dispRoi(window.height, window.width, CV_32F);
    for (int y = 0; y < window.height; ++y) {
        const float *row = reinterpret_cast<const float *>(reinterpret_cast<const unsigned char *>(disp.data) +
                                                           static_cast<std::size_t>(window.y + y) * disp.stride) + window.x;
        const unsigned char *skin = colour.data + static_cast<std::size_t>(window.y + y) * colour.stride + window.x;
        for (int x = 0; x < window.width; ++x) {
            dispRoi.at<float>(y, x) = row[x];
            if (skin[x] && row[x] != TL_DISP_INVALID && std::abs(row[x] - measured.id) <= 6.0)
                mask.at<unsigned char>(y, x) = 255;
        }
    }
    cv::Mat labels;
    if (cv::connectedComponents(mask, labels, 8, CV_32S) < 2)
        return;
    // The component under the blob's centre, or the one nearest it.
    const int cx = static_cast<int>(std::lround(measured.ix)) - window.x, cy = static_cast<int>(std::lround(measured.iy)) - window.y;
    int label = 0;
    double nearest = 1e9;
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (const int l = labels.at<int>(y, x); l > 0) {
                const double d2 = double(x - cx) * (x - cx) + double(y - cy) * (y - cy);
                if (d2 < nearest) {
                    nearest = d2;
                    label = l;
                }
            }
    struct Pixel {
        double u, v, distanceCm;
    };
    std::vector<Pixel> pixels;
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (labels.at<int>(y, x) == label) {
                tlPoint point{};
                point.ix = window.x + x;
                point.iy = window.y + y;
                point.id = dispRoi.at<float>(y, x);
                if (tlImage2WorldGeom(&geometry, &point, &point) != TL_SUCCESS)
                    continue;
                pixels.push_back({point.ix, point.iy, (Eigen::Vector3d(point.wx, point.wy, point.wz) - shoulder).norm()});
            }
    if (pixels.size() < 6)
        return;
    std::vector<double> distances;
    for (const Pixel &pixel : pixels)
        distances.push_back(pixel.distanceCm);
    std::sort(distances.begin(), distances.end());
    const double farthest = distances[static_cast<std::size_t>(0.98 * (distances.size() - 1))];
    const double nearest2 = distances[static_cast<std::size_t>(0.02 * (distances.size() - 1))];
    if (farthest - nearest2 < p.forearmMinExtentCm)
        return;

    double sumU = 0.0, sumV = 0.0;
    int count = 0;
    for (const Pixel &pixel : pixels)
        if (pixel.distanceCm >= farthest - p.handEndBandCm && pixel.distanceCm <= farthest + 2.0) {
            sumU += pixel.u;
            sumV += pixel.v;
            ++count;
        }
    // A hand is narrow: an end wider on average than handEndMaxWidthCm is
    // skin-coloured furniture joined to the arm at its depth, whose far
    // edge is no hand (typing in the hard room: 2 -> 19 cm without this).
    const double pixelCm = tlScaleImage2World(&geometry, 1.0, measured.id);
    if (count == 0 || count * pixelCm * pixelCm > p.handEndMaxWidthCm * p.handEndBandCm)
        return;
    measured.ix = sumU / count;
    measured.iy = sumV / count;
}

} // namespace hlmodule
