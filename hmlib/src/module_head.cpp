/// @file module_head.cpp - hmLib module: the head's rules (torso below, size and ratio) and the face's colour.
#include "module_internal.h"

#include <tracklib/tlFilter.h>
#include <tracklib/tlTrack.h>
#include <tracklib/tlUtility.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hlmodule {

namespace {

// The share of `window`'s pixels in trackLib's skin box (0 when the
// window cannot be filtered).
double skinShare(tlTracker *tracker, hlModule::State &state, const tlWindow &window, const tlRectified &geometry)
{
    if (window.width <= 0 || window.height <= 0)
        return 0.0;
    const int skin = skinPixelsIn(tracker, state, window, tlTrackerParams(tracker)->skin, geometry);
    return skin < 0 ? 0.0 : static_cast<double>(skin) / (static_cast<double>(window.width) * window.height);
}

// Whether a face at `disparityPx` lies beyond headFarBeyondCm (f B / d).
bool isFarHead(const hlModuleParams &p, const tlRectified &geometry, double disparityPx)
{
    return p.headFarBeyondCm > 0.0 && p.headFarBlockPx > 0 && beyondCm(geometry, disparityPx, p.headFarBeyondCm);
}

// The fill [%] a far head's placed blob needs: trackHeadFillPct, or
// headFarPlaceFillPct when the tracker's plane lies more than
// headFarPlaceBandPx behind the face's disparity `faceDisp` (it slid onto
// what lies behind the face, and the face's blob is what is left).
double placeFillPct(const hlModuleParams &p, double faceDisp, double trackerDisp)
{
    const bool slid = faceDisp - trackerDisp > p.headFarPlaceBandPx;
    return slid && p.headFarPlaceFillPct > 0.0 ? p.headFarPlaceFillPct : p.trackHeadFillPct;
}

// Whether a face at `disparityPx` lies between headFarNearerBeyondCm and
// headFarBeyondCm, where its skin's depth is taken only when nearer.
bool isNearerOnlyHead(const hlModuleParams &p, const tlRectified &geometry, double disparityPx)
{
    return p.headFarNearerBeyondCm > 0.0 && p.headFarBlockPx > 0 &&
           beyondCm(geometry, disparityPx, p.headFarNearerBeyondCm);
}

} // namespace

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
    // A chest is clothed: a candidate on skin-coloured furniture has more
    // of it below (walking hard and skinFurniture: the cabinet 0.9-1.1 px
    // behind the far face, 42-92 % of its chest window skin, passed as a
    // head 28-40 cm in size with a torso of cabinet, tracked 50-160 cm off).
    if (p.torsoMaxSkinPct > 0.0 && 100.0 * skinShare(tracker, state, window, geometry) > p.torsoMaxSkinPct)
        return false;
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

double headShapeBandPx(const hlModuleParams &p, const tlRectified &geometry, double disparityPx)
{
    if (p.headShapeDepthCm <= 0.0 || disparityPx <= 0.0)
        return p.locateHeadDispPx;
    const double bandPx = disparityPx * disparityPx * p.headShapeDepthCm / (geometry.focalPx * geometry.baselineCm);
    return std::clamp(bandPx, std::min(p.headShapeMinDispPx, p.locateHeadDispPx), p.locateHeadDispPx);
}

bool headShapeOk(tlTracker *tracker, hlModule::State &state, const tlObject &object,
                 const tlPoint &head, const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    const double sidePx = 2.0 * tlScaleWorld2Image(&geometry, std::max(p.headWidthCm, p.headHeightCm), head.id);
    // Only the candidate's own skin counts: skin-coloured furniture beside
    // the face at its depth (+- locateHeadDispPx) is no part of the head
    // (typing skinFurniture: the cabinet 2.8 px behind the face and 15 px
    // beside it widened the face to 27 cm, under the ratio bound; head
    // found in 68 of 90 frames).
    double widthCm = 0.0, heightCm = 0.0;
    const double bandPx = headShapeBandPx(p, geometry, head.id);
    if (!skinExtentCm(tracker, state, object, head, sidePx, p.locateHeadDispPx, bandPx, p.extentGapPx, geometry, widthCm,
                      heightCm))
        return false;
    if (widthCm < 0.5 * p.headWidthCm || widthCm > 2.0 * p.headWidthCm)
        return false;
    const double ratio = heightCm / widthCm;
    return ratio >= p.headMinRatio && ratio <= p.headMaxRatio;
}

double farSkinDisparity(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                        const tlPoint &at)
{
    const hlModuleParams &p = state.params;
    const tlWindow box = centredWindow(at.ix, at.iy, head.sizePx[0], head.sizePx[1], geometry.width, geometry.height);
    tlImage colour;
    if (box.width <= 0 || box.height <= 0 || !skinInWindow(tracker, state, box, head.color, geometry, colour))
        return 0.0;
    const double reachPx = p.headFarMaxShiftPx + 0.5;
    const tlDispImage disp = narrowDisparity(tracker, state, box, static_cast<int>(std::floor(at.id - reachPx)),
                                             static_cast<int>(std::ceil(at.id + reachPx)), p.headFarBlockPx);
    double skinDisp = 0.0;
    if (!disp.data || !skinDisparityAt(disp, colour, box, 0.5, state.handDepths, skinDisp))
        return 0.0;
    return skinDisp;
}

bool refineFarFaceDepth(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                        tlPoint &face)
{
    const hlModuleParams &p = state.params;
    const bool far = isFarHead(p, geometry, face.id);
    const bool nearerOnly = !far && isNearerOnlyHead(p, geometry, face.id);
    if (!far)
        state.headFarDispPx = 0.0;
    if (!far && !nearerOnly)
        return false;
    const double faceDisp = farSkinDisparity(tracker, state, head, geometry, face);
    if (faceDisp <= 0.0)
        return false;
    const double shift = std::abs(faceDisp - face.id);
    if (far && shift < p.headFarMaxShiftPx && state.headFarPlacedMs != tlTrackerTime(tracker)) {
        state.headFarDispPx = faceDisp;
        state.headFarDispRatePx = 0.0;
    }
    const bool taken = shift >= p.headFarMinShiftPx && shift < p.headFarMaxShiftPx && (far || faceDisp > face.id);
    traceLine(state, "far face: d %.2f px, its skin's %.2f px from %d px blocks%s", face.id, faceDisp, p.headFarBlockPx,
              taken ? ", taken" : "");
    return taken && moveToDisparity(geometry, faceDisp, face);
}

namespace {

// The mean row of the skin in the columns of the far head's blob at
// (u, v): the run of rows with skin there that holds row v, whatever
// their disparity. The blob's own centroid counts only the skin within
// its disparity band, and JPEG loses the band at the face's top (the
// hair line and the eyes match off by more than half a pixel, the neck
// below keeps it): walking jpeg seed 2, the blob 0.4 px lower than in
// the clean frames, the head's |y| 1.0 cm against 0.5. A run longer
// than `maxRows` or reaching the window's edge is not a face and neck
// (walking hard: the skin-coloured cabinet behind the head fills the
// window): RETURN v then, and when no skin lies at row v.
double skinRowCentre(const tlImage &colour, const tlWindow &window, double u, double v, double widthPx,
                     double maxRows)
{
    const int x0 = std::max(window.x, static_cast<int>(std::lround(u - widthPx / 2.0)));
    const int x1 = std::min(window.x + window.width, static_cast<int>(std::lround(u + widthPx / 2.0)));
    auto skinIn = [&](int row) {
        int count = 0;
        for (int x = x0; x < x1; ++x)
            count += colour.data[static_cast<size_t>(row) * colour.stride + x] != 0;
        return count;
    };
    const int at = static_cast<int>(std::lround(v));
    if (x1 <= x0 || at < window.y || at >= window.y + window.height || skinIn(at) == 0)
        return v;
    double sum = 0.0, pixels = 0.0;
    int rows = 0;
    for (int step : {-1, 1}) {
        int row = step < 0 ? at : at + 1;
        for (; row >= window.y && row < window.y + window.height; row += step, ++rows) {
            const int count = skinIn(row);
            if (count == 0)
                break;
            sum += static_cast<double>(count) * row;
            pixels += count;
        }
        if (row < window.y || row >= window.y + window.height)
            return v;
    }
    return rows > maxRows ? v : sum / pixels;
}

} // namespace

void farHeadSkinRow(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                    tlPoint &location)
{
    const hlModuleParams &p = state.params;
    tlPoint image;
    tlImage colour;
    if (p.headFarSkinRowsRatio <= 0.0 || tlWorld2ImageGeom(&geometry, &location, &image) != TL_SUCCESS ||
        !isFarHead(p, geometry, image.id) || head.window.width <= 0 || head.window.height <= 0 ||
        !skinInWindow(tracker, state, head.window, head.color, geometry, colour))
        return;
    const double row =
        skinRowCentre(colour, head.window, image.ix, image.iy, head.sizePx[0], p.headFarSkinRowsRatio * head.sizePx[1]);
    traceLine(state, "far head: its skin's rows centre at %.1f px, the blob's at %.1f px", row, image.iy);
    image.iy = row - (row != image.iy ? tlScaleWorld2Image(&geometry, p.headFarSkinRowsAboveCm, image.id) : 0.0);
    if (tlImage2WorldGeom(&geometry, &image, &image) != TL_SUCCESS)
        return;
    location.wx = image.wx;
    location.wy = image.wy;
    location.wz = image.wz;
}

bool placeFarHead(tlTracker *tracker, hlModule::State &state, const tlObject &before, const tlRectified &geometry,
                  double bandPx, bool takeDepth, tlObject &object, tlPoint &location)
{
    const hlModuleParams &p = state.params;
    const double dtSeconds = (object.timeMs - before.timeMs) / 1000.0;
    if (bandPx <= 0.0 || state.headFarDispPx <= 0.0 || dtSeconds <= 0.0 ||
        !isFarHead(p, geometry, before.location.id))
        return false;
    // The face's disparity when last measured, moved on at its rate: the
    // face walking nearer at 3 m gains up to 0.2 px a frame.
    // Never behind the tracker's plane: its 15 px blocks mix the face with
    // what lies behind it, and the face is the nearer part.
    const double faceDisp = std::max(state.headFarDispPx + state.headFarDispRatePx * dtSeconds, location.id);
    const tlWindow &window = object.window;
    tlImage colour;
    if (window.width <= 0 || window.height <= 0 || !skinInWindow(tracker, state, window, object.color, geometry, colour))
        return false;
    const double reachPx = bandPx + 0.5;
    const tlDispImage disp = narrowDisparity(tracker, state, window, static_cast<int>(std::floor(faceDisp - reachPx)),
                                             static_cast<int>(std::ceil(faceDisp + reachPx)), p.headFarBlockPx);
    tlPoint found = location;
    double fill = 0.0;
    if (!disp.data || tlFindBlob(&disp, &colour, static_cast<int>(object.sizePx[0]), static_cast<int>(object.sizePx[1]),
                                 faceDisp, bandPx, placeFillPct(p, faceDisp, location.id), &window, &found, &fill) != TL_SUCCESS)
        return false;
    traceLine(state, "far head: placed (%.1f, %.1f) d %.2f px on its face's %.2f +- %.2f px, tracked at (%.1f, %.1f) d %.2f px",
              found.ix, found.iy, found.id, faceDisp, bandPx, location.ix, location.iy, location.id);
    const bool placedLast = state.headFarPlacedMs == before.timeMs;
    state.headFarDispRatePx = placedLast ? TL_TRACK_VELOCITY_NEW_WEIGHT * (found.id - state.headFarDispPx) / dtSeconds +
                                               (1.0 - TL_TRACK_VELOCITY_NEW_WEIGHT) * state.headFarDispRatePx
                                         : 0.0;
    state.headFarDispPx = found.id;
    state.headFarPlacedMs = object.timeMs;
    object.velocity[0] += TL_TRACK_VELOCITY_NEW_WEIGHT * (found.ix - location.ix) / dtSeconds;
    object.velocity[1] += TL_TRACK_VELOCITY_NEW_WEIGHT * (found.iy - location.iy) / dtSeconds;
    location.ix = found.ix;
    location.iy = found.iy;
    // The tracker's plane slid behind the face onto what lies beside it
    // (walking hard: 0.8 px back onto the cabinet while the face came
    // nearer), or the track jumped onto what lies behind the face: the
    // face's own disparity is taken (headFarPlaceDepth, headFarJumpBandPx).
    // The depth velocity is left as the tracker made it: corrected by the
    // jump, it carried the next prediction off the face (walking hard
    // frame 26: not placed, and the head 47-97 cm deep in frames 27-35).
    if (takeDepth || (p.headFarPlaceDepth && found.id - location.id > p.headFarMaxShiftPx))
        location.id = found.id;
    if (tlImage2WorldGeom(&geometry, &location, &location) != TL_SUCCESS)
        return false;
    object.location = location;
    return true;
}

bool placeMissedFarHead(tlTracker *tracker, hlModule::State &state, const tlObject &before, tlObject &object,
                        tlPoint &location)
{
    const hlModuleParams &p = state.params;
    if (before.status != TL_OK)
        state.headFarMissPlaced = 0;
    tlRectified geometry;
    if (p.headFarMissPlaceFrames <= 0 || before.status != TL_OK || state.headFarMissPlaced >= p.headFarMissPlaceFrames ||
        tlTrackerGeometry(tracker, &geometry) != TL_SUCCESS || !isFarHead(p, geometry, before.location.id))
        return false;
    // The prediction trackLib searched around (its window is object.window).
    const double now = tlTrackerTime(tracker);
    tlObject placed = before;
    placed.window = object.window;
    placed.timeMs = now;
    tlPoint at = before.location;
    double predicted[3];
    tlTrackPredict(&before, now, predicted);
    at.ix = predicted[0];
    at.iy = predicted[1];
    at.id = predicted[2];
    // The 7 px blocks spread the 15 px face over +-0.6 px (its centre
    // nearer than its edges): when the band's slice of it is too thin for
    // the blob, the wider headFarMissBandPx is tried (walking realLens at
    // seed 2, frames 17 and 24: 32-46 % in +-0.5 px, 58-70 % in +-1 px).
    tlObject first = placed;
    tlPoint firstAt = at;
    bool wide = false;
    if (!placeFarHead(tracker, state, before, geometry, p.headFarPlaceBandPx, true, placed, at)) {
        placed = first;
        at = firstAt;
        wide = p.headFarMissBandPx > p.headFarPlaceBandPx &&
               placeFarHead(tracker, state, before, geometry, p.headFarMissBandPx, true, placed, at);
        if (!wide)
            return false;
    }
    traceLine(state, "far head: trackLib found no blob, placed on its face's depth (%d in a row%s)",
              state.headFarMissPlaced + 1, wide ? ", the wider band" : "");
    placed.lastLocation = before.location;
    placed.status = TL_OK;
    placed.missCount = 0;
    placed.shapeChange = 0.0;
    object = placed;
    location = at;
    ++state.headFarMissPlaced;
    return true;
}

bool headCoverSkin(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                   HeadCoverSkin &skin)
{
    const hlModuleParams &p = state.params;
    const tlPoint &at = head.location;
    if (at.id <= 0.0)
        return false;
    const tlWindow box =
        centredWindow(at.ix, at.iy, tlScaleWorld2Image(&geometry, p.headWidthCm, at.id),
                      tlScaleWorld2Image(&geometry, p.headHeightCm, at.id), geometry.width, geometry.height);
    tlImage colour;
    tlDispImage disp;
    if (box.width <= 0 || box.height <= 0 || !skinAndDisparity(tracker, state, box, head.color, geometry, colour, disp))
        return false;
    int face = 0, nearer = 0;
    for (int y = box.y; y < box.y + box.height; ++y) {
        const float *row = reinterpret_cast<const float *>(reinterpret_cast<const unsigned char *>(disp.data) +
                                                           static_cast<std::size_t>(y) * disp.stride);
        const unsigned char *mask = colour.data + static_cast<std::size_t>(y) * colour.stride;
        for (int x = box.x; x < box.x + box.width; ++x) {
            if (!mask[x] || row[x] == TL_DISP_INVALID)
                continue;
            face += std::abs(row[x] - at.id) <= head.trackDispRange;
            nearer += row[x] - at.id >= p.headCoverNearerPx;
        }
    }
    const double area = static_cast<double>(box.width) * box.height;
    skin.facePct = 100.0 * face / area;
    skin.nearerPct = 100.0 * nearer / area;
    return true;
}

void measureFaceColour(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlPoint &location)
{
    const hlModuleParams &p = state.params;
    if (!p.handSkinFromFace && p.handFaceColourMinPct <= 0.0)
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
    state.faceNr = sumR / count;
    state.faceNg = sumG / count;
    state.faceChromaMs = tlTrackerTime(tracker);
    if (!p.handSkinFromFace)
        return;
    const tlColorBounds &seed = tlTrackerParams(tracker)->skin;
    const double seedR = (seed.nrMin + seed.nrMax) / 2.0, seedG = (seed.ngMin + seed.ngMax) / 2.0;
    // Up with a warm light, which carries the grey desk into the fixed box
    // from below; down only handSkinMaxShiftDown, which would bring the
    // grey in where a cool light left it (hlModuleParams::handSkinMaxShiftDown).
    // A far person's hands keep the seed's box (handSkinFaceMaxCm): their
    // few pixels are mostly edge blended with the shirt, which the warm
    // light lifted into the box and a moved box loses (walking hard's right
    // hand 3.8 -> 5.0 cm at seed 3), and no desk lies under them.
    tlRectified geometry;
    const bool far = p.handSkinFaceMaxCm > 0.0 && tlTrackerGeometry(tracker, &geometry) == TL_SUCCESS &&
                     beyondCm(geometry, location.id, p.handSkinFaceMaxCm);
    const double up = far ? 0.0 : p.handSkinMaxShift, down = far ? 0.0 : p.handSkinMaxShiftDown;
    const double ng = far ? 0.0 : p.handSkinMaxShiftNg;
    const double shiftR = std::clamp(sumR / count - seedR, -down, up);
    const double shiftG = std::clamp(sumG / count - seedG, -ng, ng);
    const int dr = static_cast<int>(std::lround(shiftR)), dg = static_cast<int>(std::lround(shiftG));
    state.handColour = tlColorBounds{seed.nrMin + dr, seed.nrMax + dr, seed.ngMin + dg, seed.ngMax + dg};
    state.haveFaceColour = true;
}

void chooseHandColour(tlTracker *tracker, hlModule::State &state, tlObject &object, bool locating)
{
    const hlModuleParams &p = state.params;
    if (!p.handSkinFromFace || !state.haveFaceColour)
        return;
    const int hand = object.type == TL_HL_R_HAND ? 1 : 0;
    if (locating)
        state.handShiftCuts[hand] = true;
    object.color = state.handShiftCuts[hand] ? state.handColour : tlTrackerParams(tracker)->skin;
}

namespace {

// Beside the hand (a handSkinCutWindowCm square around `at`), the pixels
// within handSkinCutDepthCm of its depth that the seed's box takes and the
// moved box does not (`cut`), and those the moved box takes (`kept`). Only
// the pixels either box takes are counted, so only they are matched
// (tlTrackerMaskedDisparity gives them what matching the whole window
// would: the window's full match cost 0.2 ms a frame at 640x480).
// RETURN false when the window cannot be matched.
bool cutBesideHand(tlTracker *tracker, hlModule::State &state, const tlPoint &at, const tlRectified &geometry,
                   int &cut, int &kept)
{
    const hlModuleParams &p = state.params;
    const double side = tlScaleWorld2Image(&geometry, p.handSkinCutWindowCm, at.id);
    const tlWindow window = centredWindow(at.ix, at.iy, side, side, geometry.width, geometry.height);
    tlImage colour;
    if (window.width <= 0 || window.height <= 0)
        return false;
    // The window's rows of a mask, one after the other.
    const auto copyWindow = [&window](const tlImage &mask, std::vector<unsigned char> &out) {
        out.clear();
        out.reserve(static_cast<std::size_t>(window.width) * window.height);
        for (int y = window.y; y < window.y + window.height; ++y) {
            const unsigned char *row = mask.data + static_cast<std::size_t>(y) * mask.stride;
            out.insert(out.end(), row + window.x, row + window.x + window.width);
        }
    };
    std::vector<unsigned char> seedMask, movedMask;
    if (!skinInWindow(tracker, state, window, tlTrackerParams(tracker)->skin, geometry, colour))
        return false;
    copyWindow(colour, seedMask);
    if (!skinInWindow(tracker, state, window, state.handColour, geometry, colour))
        return false;
    copyWindow(colour, movedMask);
    std::size_t i = 0;
    for (int y = window.y; y < window.y + window.height; ++y) {
        unsigned char *row = colour.data + static_cast<std::size_t>(y) * colour.stride;
        for (int x = window.x; x < window.x + window.width; ++x, ++i)
            row[x] = seedMask[i] || movedMask[i] ? 255 : 0;
    }
    int minDisp, maxDisp;
    fullRange(tracker, minDisp, maxDisp);
    tlDispImage disp;
    if (tlTrackerMaskedDisparity(tracker, &colour, &window, minDisp, maxDisp, &disp) != TL_SUCCESS)
        return false;
    // The disparity band of handSkinCutDepthCm at the hand's depth: d^2 dz / (f B).
    const double band = at.id * at.id * p.handSkinCutDepthCm / (geometry.focalPx * geometry.baselineCm);
    cut = kept = 0;
    i = 0;
    for (int y = window.y; y < window.y + window.height; ++y) {
        const float *row = reinterpret_cast<const float *>(reinterpret_cast<const unsigned char *>(disp.data) +
                                                           static_cast<std::size_t>(y) * disp.stride);
        for (int x = window.x; x < window.x + window.width; ++x, ++i) {
            if (!(seedMask[i] || movedMask[i]) || row[x] == TL_DISP_INVALID || std::abs(row[x] - at.id) > band)
                continue;
            kept += movedMask[i] != 0;
            cut += seedMask[i] != 0 && !movedMask[i];
        }
    }
    return true;
}

} // namespace

void judgeHandColour(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &at,
                     const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    if (!p.handSkinFromFace || !state.haveFaceColour || p.handSkinCutPct <= 0.0)
        return;
    const int hand = object.type == TL_HL_R_HAND ? 1 : 0;
    int cut = 0, kept = 0;
    if (!cutBesideHand(tracker, state, at, geometry, cut, kept))
        return;
    state.handShiftCuts[hand] = kept > 0 && 100.0 * cut >= p.handSkinCutPct * kept;
    traceLine(state, "hand colour %s: the face's box cuts %d of %d px beside it: %s", hand ? "right" : "left", cut,
              kept, state.handShiftCuts[hand] ? "moved box" : "seed's box");
}

} // namespace hlmodule
