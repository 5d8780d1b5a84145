/// @file module.cpp - hmLib's trackLib module: the seed's constrained localisation and tracking of head and hands.
//
// Built on trackLib's standard routines: tlLocateStdObject finds the nearest
// qualifying blob, and the model's rules (sections 5.5.2, 5.5.3) accept or
// reject it; a rejected candidate is searched past by narrowing the
// disparity range to what lies behind it. Tracking runs tlTrackStdObject
// and turns a result that breaks a rule into a miss (occluded, then lost).
#include <hmlib/hlHuman.h>
#include <hmlib/hlModule.h>

#include <tracklib/tlCalib.h>
#include <tracklib/tlFilter.h>
#include <tracklib/tlLocate.h>
#include <tracklib/tlModule.h>
#include <tracklib/tlStereo.h>
#include <tracklib/tlTrack.h>
#include <tracklib/tlUtility.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

struct hlModule::State {
    hlModuleParams params;
    std::vector<unsigned char> colour, plane; // full-frame scratch masks, reused
    int width = 0, height = 0;
    // The module's own narrow-range matching (tlTrackerMatchWindow) writes here.
    cv::Mat localDisp;
    std::vector<float> handDepths; // refineHandDepth's per-frame scratch, reused
    double lastHeadCheckMs = 0.0; // when the tracked head last passed the torso rule [ms]
    // The hands' colour bounds centred on the face's chromaticity
    // (hlModuleParams::handSkinFromFace), once a face has been measured.
    bool haveFaceColour = false;
    tlColorBounds handColour{};
};

namespace {

// Searches per localisation before giving up: the head is searched for
// rarely and may hide among skin-coloured furniture; a hand is searched for
// often, in a box that holds little else than the face.
constexpr int kMaxHeadSearches = 12;
constexpr int kMaxHandSearches = 6;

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

double distanceCm(const tlPoint &a, const tlPoint &b)
{
    return std::sqrt((a.wx - b.wx) * (a.wx - b.wx) + (a.wy - b.wy) * (a.wy - b.wy) +
                     (a.wz - b.wz) * (a.wz - b.wz));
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
                            int maxDisp, int blockSize = 0)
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
    minDisp = std::max(minDisp, stereo.minDisparity);
    // Uncached and window-only: trackLib rectifies and greys just this window.
    if (maxDisp < minDisp || tlTrackerMatchWindow(tracker, &window, minDisp, maxDisp, &stereo, &out) != 0)
        return none;
    return out;
}

// A torso below the head: in the chest (the upper half of the torso's
// window: the lower half holds a desk or the lap when seated, and more of
// the floor when the camera looks down), the share of the pixels with a
// valid disparity that lie within locateTorsoDispPx of the head's. The
// disparity is matched over the head's +- torsoSearchDispPx only: over the
// full range a quarter of the striped shirt's matches are periodic
// mismatches; narrowed, a background pixel either matches at its own (far)
// depth or is rejected. A chest with too few valid pixels (under
// torsoMinValidPct) is not a torso; one cut off by the image border cannot
// be judged and passes.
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

// Head size and ratio: the extent of the skin pixels in the head's
// disparity plane around the candidate, rows and columns counting only
// where they hold at least a fifth of the fullest one (speckle and a thin
// neck do not stretch it).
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
    int minDisp, maxDisp;
    fullRange(tracker, minDisp, maxDisp);
    tlDispImage disp;
    if (!skinInWindow(tracker, state, window, object.color, geometry, colour) ||
        tlTrackerDisparity(tracker, &window, minDisp, maxDisp, &disp) != TL_SUCCESS)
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

// A part's centroid from its measured surface point: `aboveCm` up, and
// `behindCm` away from the camera along the ray through the point (the
// camera's centre is at world (0, h, 0)). Only the world members move;
// trackLib's tracking works on the image members.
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

// A hand's disparity from its own skin pixels. At 320x240 a resting hand is
// 8-10 px, under the tracker's 15 px block, whose match is the shirt's
// behind it (measured 19.1 px against the hand's 20.1: 10-13 cm too deep).
// The hand's window is matched again with a handBlockPx block over the
// blob's disparity -2..+6 px (the hand is in front of what the big block
// saw), and the handNearPercentile of its skin pixels' disparities is the
// hand's. Only the world members move (trackLib tracks on the image ones),
// and only nearer: fewer than 6 skin pixels matched, or a percentile behind
// the blob's disparity, keep the blob's.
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

// A bare forearm is skin at the hand's depth, joined to the hand: the blob
// found may lie anywhere along it (bareForearms: hands 13-25 cm off). The
// hand is the end of that skin farthest from the shoulder (estimated from
// the head: shoulderOffsetXCm to the hand's side, shoulderBelowHeadCm
// down). Among the skin pixels at the blob's depth (+- 6 px) connected to
// the blob, when they reach over more than forearmMinExtentCm away from
// the shoulder, the image point moves to the mean of those within
// handEndBandCm of the farthest (98th percentile, so a stray match does
// not decide), unless that end is too wide to be a hand. Only `measured`'s
// image members change.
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

// The face's mean normalised chromaticity (nr, ng on the 0-255 scale of
// tlColorBounds) over its blob's skin pixels gives the hands' bounds: the
// seed's box, moved to be centred there, at most handSkinMaxShift from
// the seed's centre. Under a gain drift the desk entered the fixed box
// (typing hands 22-35 cm off); skin stays where the face is. Off by
// default (hlModuleParams::handSkinFromFace says why).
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

void correctLocation(hlModule::State &state, tlTracker *tracker, tlObject *object, tlPoint *location,
                     const tlPoint *head = nullptr)
{
    const hlModuleParams &p = state.params;
    tlRectified geometry;
    if (tlTrackerGeometry(tracker, &geometry) != TL_SUCCESS)
        return;
    const bool isHead = object->type == TL_HL_HEAD;
    if (isHead)
        measureFaceColour(tracker, state, *object, *location);
    if (!isHead) {
        // The measurement moves (image point to the hand's end, depth to
        // its skin); the tracker's image members stay where trackLib put them.
        tlPoint measured = *location;
        if (head) {
            findHandEnd(tracker, state, *object, *head, geometry, measured);
            tlImage2WorldGeom(&geometry, &measured, &measured);
        }
        refineHandDepth(tracker, state, *object, measured, geometry);
        location->wx = measured.wx;
        location->wy = measured.wy;
        location->wz = measured.wz;
    }
    const double above = isHead ? p.headCentreAboveFaceCm : 0.0;
    const double behind = isHead ? p.headCentreBehindFaceCm : p.handCentreBehindSurfaceCm;
    surfaceToCentre(geometry, above, behind, *location);
    object->location.wx = location->wx;
    object->location.wy = location->wy;
    object->location.wz = location->wz;
}

// Repeats tlLocateStdObject until `accept` takes a candidate. A rejected
// candidate (a skin-coloured door beside the person, the face when looking
// for a hand) is searched past in two ways: the rest of the window around
// it, at the same depths (strips left, right, above and below its blob),
// and the same window behind it (the disparity range narrowed to what lies
// farther); the strips only when `searchAround` (for the head: a hand's box
// holds the face, whose surroundings are the person's own skin, where the
// strips measured worse: 10 cm instead of 4 under lighting changes).
// Searches are breadth first, at most `maxSearches`, and all of them are
// made. With `reference` NULL the accepted candidate nearest to the camera
// (largest disparity) wins: the first accepted one in breadth-first order
// may be a poster on the far wall found in a strip beside a rejected hand
// before the layer behind the hand, where the head is (jpeg scenes: the
// head locked 4.5 m away). Otherwise the accepted candidate nearest to
// *reference (world, cm) wins.
// RETURN TL_OK, TL_LOST or a tlError.
template <typename Accept>
int locateConstrained(tlTracker *tracker, tlPoint *location, const tlBox &box, tlObject *object,
                      int maxSearches, bool searchAround, const tlPoint *reference, Accept accept)
{
    bool haveBest = false;
    double bestDistance = 0.0;
    tlPoint best{};
    tlObject bestObject{};
    struct Search {
        double x0, y0, x1, y1;    // image window [px]
        double nearDisp, farDisp; // disparity range [px]
    };
    int minDisp, maxDisp;
    fullRange(tracker, minDisp, maxDisp);
    std::vector<Search> queue;
    queue.push_back({box.ix - box.iwidth / 2.0, box.iy - box.iheight / 2.0, box.ix + box.iwidth / 2.0,
                     box.iy + box.iheight / 2.0,
                     box.idisp > 0.0 ? std::min<double>(maxDisp, box.id + box.idisp / 2.0) : maxDisp,
                     box.idisp > 0.0 ? std::max<double>(minDisp, box.id - box.idisp / 2.0) : minDisp});
    tlRectified geometry;
    if (int status = tlTrackerGeometry(tracker, &geometry); status != TL_SUCCESS)
        return status;
    for (std::size_t next = 0; next < queue.size() && static_cast<int>(next) < maxSearches; ++next) {
        const Search search = queue[next];
        if (search.x1 - search.x0 < 2.0 || search.y1 - search.y0 < 2.0 || search.nearDisp <= search.farDisp)
            continue;
        tlBox window{};
        window.ix = (search.x0 + search.x1) / 2.0;
        window.iy = (search.y0 + search.y1) / 2.0;
        window.iwidth = search.x1 - search.x0;
        window.iheight = search.y1 - search.y0;
        window.id = (search.nearDisp + search.farDisp) / 2.0;
        window.idisp = search.nearDisp - search.farDisp;
        tlPoint found = *location;
        const int status = tlLocateStdObject(tracker, &found, &window, object);
        if (status < 0)
            return status;
        if (status != TL_OK)
            continue;
        if (accept(found)) {
            // Smaller is better: the distance to the reference, or minus the disparity.
            const double distance = reference ? distanceCm(found, *reference) : -found.id;
            if (!haveBest || distance < bestDistance) {
                haveBest = true;
                bestDistance = distance;
                best = found;
                bestObject = *object;
            }
        }
        const double halfW = tlScaleWorld2Image(&geometry, object->widthCm, found.id) / 2.0;
        const double halfH = tlScaleWorld2Image(&geometry, object->heightCm, found.id) / 2.0;
        const double bx0 = found.ix - halfW, bx1 = found.ix + halfW;
        const double by0 = found.iy - halfH, by1 = found.iy + halfH;
        if (searchAround) {
            queue.push_back({search.x0, search.y0, bx0, search.y1, search.nearDisp, search.farDisp});
            queue.push_back({bx1, search.y0, search.x1, search.y1, search.nearDisp, search.farDisp});
            queue.push_back({bx0, search.y0, bx1, by0, search.nearDisp, search.farDisp});
            queue.push_back({bx0, by1, bx1, search.y1, search.nearDisp, search.farDisp});
        }
        queue.push_back({search.x0, search.y0, search.x1, search.y1,
                         found.id - object->locateDispTolerance - 1.0, search.farDisp});
    }
    if (haveBest) {
        *object = bestObject;
        *location = best;
        return TL_OK;
    }
    object->status = TL_LOST;
    return TL_LOST;
}

int locateHead(tlTracker *tracker, tlPoint *location, const tlBox *box, tlObject *object,
               void *, void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    tlRectified geometry;
    if (int status = tlTrackerGeometry(tracker, &geometry); status != TL_SUCCESS)
        return status;
    tlBox searched{};
    if (box) {
        searched = *box;
    } else {
        searched.ix = geometry.width / 2.0;
        searched.iy = geometry.height / 2.0;
        searched.iwidth = geometry.width;
        searched.iheight = geometry.height;
    }
    const int status = locateConstrained(tracker, location, searched, object, kMaxHeadSearches, true, nullptr, [&](const tlPoint &found) {
        return found.wy >= state.params.headMinHeightCm && found.wz <= state.params.headMaxDistanceCm &&
               headShapeOk(tracker, state, *object, found, geometry) && torsoBelow(tracker, state, found, geometry);
    });
    if (status == TL_OK) {
        state.lastHeadCheckMs = tlTrackerTime(tracker);
        correctLocation(state, tracker, object, location);
    }
    return status;
}

int locateHand(tlTracker *tracker, tlPoint *location, const tlBox *, tlObject *object,
               void *objectParam, void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    const hlModuleParams &p = state.params;
    const auto *human = static_cast<const hlHuman *>(objectParam);
    // No hands without a head.
    if (!human || human->head().status() != hlStatus::Ok) {
        object->status = TL_LOST;
        return TL_LOST;
    }
    const tlPoint &head = human->head().trackerObject().location;
    const bool right = object->type == TL_HL_R_HAND;
    if (p.handSkinFromFace && state.haveFaceColour)
        object->color = state.handColour;
    const hlObject &other = right ? human->leftHand() : human->rightHand();
    // Within arm's reach, on the hand's side of the head (the person faces
    // the camera: the right hand towards -X), from behind the head's plane
    // to an arm's length in front of it.
    const double side = right ? -1.0 : 1.0;
    const double behindCm = 20.0;
    tlBox box = tlBoxMake(head.wx + side * p.armLengthCm / 2.0, head.wy - p.armLengthCm / 4.0,
                          head.wz - p.armLengthCm / 2.0 + behindCm / 2.0, p.armLengthCm,
                          1.5 * p.armLengthCm, p.armLengthCm + behindCm);
    if (tlBox2Image(tracker, &box) != TL_SUCCESS) {
        // The near face is behind the camera: search the whole depth range.
        box.wdepth = 0.0;
        tlBox2Image(tracker, &box);
        box.idisp = 0.0;
    }
    // Among the candidates, the one nearest where this hand was last seen,
    // or, the first time, where a hand rests beside the body: a
    // skin-coloured door within arm's reach is farther from either.
    tlPoint reference = tlPointMake(head.wx + side * 15.0, head.wy - 50.0, head.wz - 20.0);
    if (object->location.id > 0.0 && distanceCm(object->location, head) <= p.armLengthCm)
        reference = object->location;
    const int status = locateConstrained(tracker, location, box, object, kMaxHandSearches, false, &reference, [&](const tlPoint &found) {
        if (distanceCm(found, head) > p.armLengthCm)
            return false;
        // Not the face: a hand blob inside the head's box is the head.
        if (std::abs(found.wx - head.wx) < p.headWidthCm / 2.0 + p.handWidthCm / 2.0 &&
            std::abs(found.wy - head.wy) < p.headHeightCm / 2.0 + p.handHeightCm / 2.0)
            return false;
        // Two objects cannot occupy one place.
        if (other.present() && distanceCm(found, other.trackerObject().location) < p.minSeparationCm)
            return false;
        return true;
    });
    if (status == TL_OK)
        correctLocation(state, tracker, object, location, &head);
    return status;
}

// A tracking result that breaks a rule becomes a miss, as tlTrackStdObject
// records one: the last location kept, first occluded, then lost.
int rejectTrack(tlObject *object, const tlObject &before)
{
    const int missCount = before.missCount + 1;
    *object = before;
    object->missCount = missCount;
    object->status = missCount >= 2 ? TL_LOST : TL_OCCLUDED;
    object->confidence = 0.0;
    object->shapeChange = 100.0;
    return object->status;
}

int trackHead(tlTracker *tracker, tlPoint *location, tlObject *object, void *, void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    const tlObject before = *object;
    const int status = tlTrackStdObject(tracker, location, object);
    if (status != TL_OK)
        return status;
    // The head's size cannot change suddenly (a hand passing in front of it
    // doubles the blob); a hand-sized blob is not the head either.
    if (before.areaPx > 0.0 && object->shapeChange > state.params.headMaxShapeChangePct)
        return rejectTrack(object, before);
    // A head tracked onto something else (or located there when the person
    // was hidden) is dropped: never beyond the room's depth, and, every
    // headRecheckMs, still above a torso (a poster on the wall has none
    // standing out at its depth... it has a wall: the distance catches it).
    if (location->wz > state.params.headMaxDistanceCm)
        return rejectTrack(object, before);
    const double now = tlTrackerTime(tracker);
    if (state.params.headRecheckMs > 0.0 && now - state.lastHeadCheckMs >= state.params.headRecheckMs) {
        state.lastHeadCheckMs = now;
        tlRectified geometry;
        if (tlTrackerGeometry(tracker, &geometry) == TL_SUCCESS && !torsoBelow(tracker, state, *location, geometry))
            return rejectTrack(object, before);
    }
    correctLocation(state, tracker, object, location);
    return TL_OK;
}

int trackHand(tlTracker *tracker, tlPoint *location, tlObject *object, void *objectParam,
              void *moduleData)
{
    auto &state = *static_cast<hlModule::State *>(moduleData);
    const hlModuleParams &p = state.params;
    const auto *human = static_cast<const hlHuman *>(objectParam);
    if (p.handSkinFromFace && state.haveFaceColour)
        object->color = state.handColour;
    const tlObject before = *object;
    const int status = tlTrackStdObject(tracker, location, object);
    if (status != TL_OK || !human)
        return status;
    const hlObject &head = human->head();
    if (head.present()) {
        const tlPoint &headAt = head.trackerObject().location;
        // A hand cannot leave arm's reach, nor sit on the face.
        if (distanceCm(*location, headAt) > p.armLengthCm ||
            distanceCm(*location, headAt) < p.minSeparationCm)
            return rejectTrack(object, before);
    }
    // Two objects cannot occupy one place: the other hand keeps it when it
    // was there first (it is tracked before this one, or is still there).
    const hlObject &other = object->type == TL_HL_R_HAND ? human->leftHand() : human->rightHand();
    if (other.present() && other.trackerObject().status == TL_OK &&
        distanceCm(*location, other.trackerObject().location) < p.minSeparationCm)
        return rejectTrack(object, before);
    correctLocation(state, tracker, object, location, head.present() ? &head.trackerObject().location : nullptr);
    return TL_OK;
}

} // namespace

void hlModuleObjectDefaults(const hlModuleParams *params, tlObjectType type, tlObject *object)
{
    const hlModuleParams defaults;
    const hlModuleParams &p = params ? *params : defaults;
    if (!object)
        return;
    if (type == TL_HL_HEAD) {
        object->widthCm = p.headWidthCm;
        object->heightCm = p.headHeightCm;
        object->erodeCoeff = p.headErodeCoeff;
        object->dilateCoeff = p.headDilateCoeff;
        object->locateThreshold = p.locateHeadFillPct;
        object->locateDispTolerance = p.locateHeadDispPx;
        object->trackThreshold = p.trackHeadFillPct;
        object->trackDispRange = p.trackHeadDispPx;
        object->trackWinExtraCm = p.headTrackWinXCm;
    } else if (type == TL_HL_R_HAND || type == TL_HL_L_HAND) {
        object->widthCm = p.handWidthCm;
        object->heightCm = p.handHeightCm;
        object->erodeCoeff = p.handErodeCoeff;
        object->dilateCoeff = p.handDilateCoeff;
        object->locateThreshold = p.locateHandFillPct;
        object->locateDispTolerance = p.locateHandDispPx;
        object->trackThreshold = p.trackHandFillPct;
        object->trackDispRange = p.trackHandDispPx;
        object->trackWinExtraCm = p.handTrackWinXCm;
    }
}

hlModule::hlModule(tlTracker *tracker, const hlModuleParams &params)
    : tracker_(tracker), state_(std::make_unique<State>())
{
    state_->params = params;
    status_ = tlRegisterModule(tracker, TL_HL_HEAD, locateHead, trackHead, state_.get());
    if (status_ == TL_SUCCESS)
        status_ = tlRegisterModule(tracker, TL_HL_R_HAND, locateHand, trackHand, state_.get());
    if (status_ == TL_SUCCESS)
        status_ = tlRegisterModule(tracker, TL_HL_L_HAND, locateHand, trackHand, state_.get());
}

hlModule::~hlModule()
{
    if (!tracker_)
        return;
    tlUnregisterModule(tracker_, TL_HL_HEAD);
    tlUnregisterModule(tracker_, TL_HL_R_HAND);
    tlUnregisterModule(tracker_, TL_HL_L_HAND);
}

const hlModuleParams &hlModule::params() const
{
    return state_->params;
}
