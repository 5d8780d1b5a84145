/// @file module_hand.cpp - hmLib module: a hand's depth from its own skin, its end along a bare forearm, and the hand size rule.
#include "module_internal.h"

#include "grown_fill.h"
#include "hand_end.h"

#include <tracklib/tlFilter.h>
#include <tracklib/tlStereo.h>
#include <tracklib/tlUtility.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace hlmodule {

namespace {

// The bounding box of the set pixels of `mask` inside `window` (empty when
// none): the matching around a hand only ever reads disparities at skin
// pixels, and a pixel's disparity does not depend on the window it is
// matched in, so the rest of the window need not be matched.
tlWindow skinBox(const tlImage &mask, const tlWindow &window)
{
    const cv::Mat roi(window.height, window.width, CV_8U,
                      mask.data + static_cast<std::size_t>(window.y) * mask.stride + window.x,
                      static_cast<std::size_t>(mask.stride));
    const cv::Rect box = cv::boundingRect(roi);
    return tlWindow{window.x + box.x, window.y + box.y, box.width, box.height};
}

// The hand's skin around `point` (a hand's size, or the blob's, plus 2 px
// each side) in `colour`, and its bounding box. RETURN false when the
// window is clipped under 3 px, trackLib refused the skin, or none is there.
bool handSkin(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &point,
              const tlRectified &geometry, tlImage &colour, tlWindow &box)
{
    const hlModuleParams &p = state.params;
    const double sidePx = tlScaleWorld2Image(&geometry, std::max(p.handWidthCm, p.handHeightCm), point.id);
    const double widthPx = std::max(sidePx, object.sizePx[0]) + 4.0, heightPx = std::max(sidePx, object.sizePx[1]) + 4.0;
    const tlWindow window = centredWindow(point.ix, point.iy, widthPx, heightPx, geometry.width, geometry.height);
    if (window.width < 3 || window.height < 3 || !skinInWindow(tracker, state, window, object.color, geometry, colour))
        return false;
    box = skinBox(colour, window);
    return box.width > 0;
}

// Replaces the block disparities `disps` of the arm's pixels (us, vs) by
// one disparity per square tile of handEndTilePx over `box`, the tile's arm
// pixels matched as one region in [minDisp, maxDisp] (tlTrackerMatchRegion),
// when it is nearer than the mean of the tile's block disparities: the
// tracker's 15 px block on a hand 8-10 px wide reads the shirt beside it.
// Tiles with fewer than handEndTileMinPx arm pixels, whose match fails or
// reads farther keep their blocks' values.
void tileDisparities(tlTracker *tracker, hlModule::State &state, const tlWindow &box, int minDisp, int maxDisp,
                     const tlRectified &geometry, const std::vector<float> &us, const std::vector<float> &vs,
                     std::vector<float> &disps)
{
    const hlModuleParams &p = state.params;
    const int side = p.handEndTilePx;
    const int columns = (box.width + side - 1) / side, rows = (box.height + side - 1) / side;
    std::vector<int> &count = state.handEndTileCount;
    std::vector<float> &tileDisp = state.handEndTileDisp;
    std::vector<double> &blockSum = state.handEndTileBlockSum;
    count.assign(static_cast<std::size_t>(columns) * rows, 0);
    tileDisp.assign(count.size(), 0.0f);
    blockSum.assign(count.size(), 0.0);
    auto tileOf = [&](std::size_t i) {
        return static_cast<std::size_t>((static_cast<int>(vs[i]) - box.y) / side) * columns +
               (static_cast<int>(us[i]) - box.x) / side;
    };
    for (std::size_t i = 0; i < us.size(); ++i) {
        ++count[tileOf(i)];
        blockSum[tileOf(i)] += disps[i];
    }
    // All zero between calls: the mask holds the arm's pixels only while
    // the tiles are matched.
    tlImage mask = maskView(state.handEndTileMask, geometry.width, geometry.height);
    for (std::size_t i = 0; i < us.size(); ++i)
        mask.data[static_cast<std::size_t>(vs[i]) * mask.stride + static_cast<std::size_t>(us[i])] = 255;
    for (int row = 0; row < rows; ++row)
        for (int column = 0; column < columns; ++column) {
            const std::size_t t = static_cast<std::size_t>(row) * columns + column;
            if (count[t] < p.handEndTileMinPx)
                continue;
            const tlWindow tileBox{box.x + column * side, box.y + row * side, std::min(side, box.width - column * side),
                                   std::min(side, box.height - row * side)};
            double d = 0.0;
            if (tlTrackerMatchRegion(tracker, &mask, &tileBox, minDisp, maxDisp, p.handRegionCostCap, &d, nullptr) ==
                    TL_SUCCESS &&
                d > blockSum[t] / count[t] && d - blockSum[t] / count[t] <= p.handEndTileMaxGapPx)
                tileDisp[t] = static_cast<float>(d);
        }
    for (std::size_t i = 0; i < us.size(); ++i) {
        mask.data[static_cast<std::size_t>(vs[i]) * mask.stride + static_cast<std::size_t>(us[i])] = 0;
        if (const float d = tileDisp[tileOf(i)]; d > 0.0f)
            disps[i] = d;
    }
}

// The hand's depth [px] on the skin of `colour` in `box` (refineHandDepth):
// the handNearPercentile of its handBlockPx block disparities over the
// blob's disparity -handDepthBehindPx..+handDepthFrontPx, replaced by the
// region's with `asRegion`.
std::optional<double> handDisparity(tlTracker *tracker, hlModule::State &state, const tlImage &colour,
                                    const tlWindow &box, double blobDisp, bool asRegion)
{
    const hlModuleParams &p = state.params;
    const int minDisp = std::max(0, static_cast<int>(std::floor(blobDisp - p.handDepthBehindPx)));
    const int maxDisp = static_cast<int>(std::ceil(blobDisp + p.handDepthFrontPx));
    const tlDispImage disp = narrowDisparity(tracker, state, box, minDisp, maxDisp, p.handBlockPx);
    if (!disp.data)
        return std::nullopt;
    double nearDisp = 0.0;
    if (!skinDisparityAt(disp, colour, box, p.handNearPercentile, state.handDepths, nearDisp))
        return std::nullopt;
    // A hand that findHandEnd judged (alone, or at its forearm's end) is
    // matched again as one region (tlTrackerMatchRegion): a block on its
    // edge takes the disparity of the textured shirt beside it, the region
    // needs no texture inside the hand. It is taken only nearer than the
    // blocks' percentile (what the blocks miss is the hand in front of the
    // shirt) and by at most handRegionMaxGapPx (a farther or far nearer
    // match is another surface).
    if (asRegion && p.handRegionCostCap > 0) {
        double regionDisp = 0.0;
        if (tlTrackerMatchRegion(tracker, &colour, &box, minDisp, maxDisp, p.handRegionCostCap, &regionDisp,
                                 nullptr) == TL_SUCCESS &&
            regionDisp > nearDisp && regionDisp - nearDisp <= p.handRegionMaxGapPx)
            nearDisp = regionDisp;
    }
    return nearDisp;
}

// A far hand (a blob under handFarRegionSidePx) is a few pixels wide:
// every 7 px block on it holds the shirt or the room beside it, and their
// percentile reads it 0.1-0.2 px too near at 3 m (2-5 cm). Its skin matched
// as one region gives its depth, either way, within handFarRegionMaxGapPx of
// the blocks (farther off it is noise on a region of 20-40 pixels). The
// region errs too (too far under blur, noise and a bare wrist in its
// window), apart from the blocks: its depth is the two's weighted mean
// (handFarRegionWeight). `blocks` returns the blocks' percentile, for the
// caller's window depth when the region is refused.
std::optional<double> farHandDisparity(tlTracker *tracker, hlModule::State &state, const tlImage &colour,
                                       const tlWindow &box, double blobDisp, std::optional<double> &blocks)
{
    const hlModuleParams &p = state.params;
    blocks = handDisparity(tracker, state, colour, box, blobDisp, false);
    if (!blocks)
        return std::nullopt;
    const int minDisp = std::max(0, static_cast<int>(std::floor(blobDisp - p.handDepthBehindPx)));
    const int maxDisp = static_cast<int>(std::ceil(blobDisp + p.handDepthFrontPx));
    double regionDisp = 0.0;
    if (tlTrackerMatchRegion(tracker, &colour, &box, minDisp, maxDisp, p.handRegionCostCap, &regionDisp, nullptr) !=
            TL_SUCCESS ||
        std::abs(regionDisp - *blocks) > p.handFarRegionMaxGapPx)
        return std::nullopt;
    traceLine(state, "far hand: depth from its region, %.2f px (blocks %.2f px)", regionDisp, *blocks);
    // A hand swung behind the body: its blocks take the body's disparity in
    // front of it, the region reads the hand far behind them.
    const bool behindBody = p.handFarRegionBehindPx > 0.0 && *blocks - regionDisp >= p.handFarRegionBehindPx;
    const double weight = behindBody ? 1.0 : std::clamp(p.handFarRegionWeight, 0.0, 1.0);
    return weight * regionDisp + (1.0 - weight) * *blocks;
}

} // namespace

std::optional<double> candidateSkinDisparity(tlTracker *tracker, hlModule::State &state, const tlObject &object,
                                             const tlPoint &found, const tlRectified &geometry, bool asRegion)
{
    if (state.params.handBlockPx <= 0 || found.id <= 0.0)
        return std::nullopt;
    tlImage colour;
    tlWindow box;
    if (!handSkin(tracker, state, object, found, geometry, colour, box))
        return std::nullopt;
    return handDisparity(tracker, state, colour, box, found.id, asRegion);
}

void refineHandDepth(tlTracker *tracker, hlModule::State &state, const tlObject &object, tlPoint &location,
                     const tlRectified &geometry, bool asRegion, bool atArmEnd)
{
    const hlModuleParams &p = state.params;
    if (p.handBlockPx <= 0 || location.id <= 0.0)
        return;
    tlImage colour;
    tlWindow box;
    if (!handSkin(tracker, state, object, location, geometry, colour, box))
        return;
    // The window's blocks' percentile, when the far hand's depth took it.
    bool blocksTaken = false;
    std::optional<double> farBlocks;
    if (p.handRegionCostCap > 0 && isFarHand(p, object, location.id, geometry)) {
        if (const std::optional<double> far = farHandDisparity(tracker, state, colour, box, location.id, farBlocks)) {
            moveToDisparity(geometry, *far, location);
            return;
        }
        blocksTaken = true;
    }
    std::optional<double> measured;
    const std::vector<float> &us = state.handPixelU, &vs = state.handPixelV;
    auto inBox = [&](std::size_t i) {
        return us[i] >= box.x && us[i] < box.x + box.width && vs[i] >= box.y && vs[i] < box.y + box.height;
    };
    int inside = 0;
    if (atArmEnd && p.handDepthBandCm > 0.0)
        for (std::size_t i = 0; i < us.size(); ++i)
            inside += inBox(i);
    if (inside >= std::max(1, p.handEndTileMinPx)) {
        // The hand's own pixels inside its window as the mask (all zero
        // between calls, as the tiles'), over their bounding box.
        tlImage mask = maskView(state.handEndTileMask, geometry.width, geometry.height);
        int x0 = box.x + box.width, y0 = box.y + box.height, x1 = box.x, y1 = box.y;
        auto at = [&](std::size_t i) -> unsigned char & {
            return mask.data[static_cast<std::size_t>(vs[i]) * mask.stride + static_cast<std::size_t>(us[i])];
        };
        for (std::size_t i = 0; i < us.size(); ++i)
            if (inBox(i)) {
                at(i) = 255;
                x0 = std::min(x0, static_cast<int>(us[i]));
                y0 = std::min(y0, static_cast<int>(vs[i]));
                x1 = std::max(x1, static_cast<int>(us[i]) + 1);
                y1 = std::max(y1, static_cast<int>(vs[i]) + 1);
            }
        // A band narrower than a block and 2 px each side (as handSkin's
        // window) is read by blocks straddling its edges everywhere.
        if (std::min(x1 - x0, y1 - y0) >= p.handDepthBandMinSidePx)
            measured = handDisparity(tracker, state, mask, tlWindow{x0, y0, x1 - x0, y1 - y0}, location.id, asRegion);
        for (std::size_t i = 0; i < us.size(); ++i)
            at(i) = 0;
    }
    // The hand's own pixels are taken only nearer than the window's skin
    // (the wrist and forearm they leave out lie behind the hand; typing
    // hard, taking them either way, lost its hands: 2.1 -> 19.0 cm), and
    // by at most handDepthBandMaxGapPx (crossing hard: bands 1.0-2.7 px
    // nearer, the other hand passing in front, made a 733 ms swap with the
    // band alone at 1.5 px; weighed with the window, 1.2 px holds it).
    const std::optional<double> window =
        blocksTaken && !asRegion ? farBlocks : handDisparity(tracker, state, colour, box, location.id, asRegion);
    const bool bandTaken =
        measured && window && *measured >= *window && *measured - *window <= p.handDepthBandMaxGapPx;
    traceLine(state, "hand depth %s: window %.2f px, band %.2f px: %s", object.type == TL_HL_R_HAND ? "right" : "left",
              window ? *window : -1.0, measured ? *measured : -1.0, bandTaken ? "band" : "window");
    // The band is the hand's far end (its fingers, nearer than its centre
    // when it rests tilted towards the camera), the window holds the wrist
    // behind it: the hand's surface lies between the two
    // (handDepthBandWeight).
    if (bandTaken)
        measured = std::clamp(p.handDepthBandWeight, 0.0, 1.0) * *measured +
                   (1.0 - std::clamp(p.handDepthBandWeight, 0.0, 1.0)) * *window;
    else if (window)
        measured = window;
    if (!measured)
        return;
    const double nearDisp = *measured;
    if (nearDisp <= location.id)
        return;
    moveToDisparity(geometry, nearDisp, location);
}

bool handBehindBlob(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
                    const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    if (p.handBlockPx <= 0 || p.handBehindBlobMaxPx <= 0.0 || found.id <= 0.0)
        return false;
    tlImage colour;
    tlWindow box;
    if (!handSkin(tracker, state, object, found, geometry, colour, box))
        return false;
    // From the full range's far end to handDepthFrontPx in front of the
    // blob, the same front bound as the hand's own depth (refineHandDepth).
    int minDisp, maxDisp;
    fullRange(tracker, minDisp, maxDisp);
    const tlDispImage disp = narrowDisparity(tracker, state, box, minDisp,
                                             static_cast<int>(std::ceil(found.id + p.handDepthFrontPx)), p.handBlockPx);
    if (!disp.data)
        return false;
    double median = 0.0;
    if (!skinDisparityAt(disp, colour, box, 0.5, state.handDepths, median))
        return false;
    return median < found.id - p.handBehindBlobMaxPx;
}

// Sets the raised end's bounds of `arm` (handEndOf): the shoulder's image
// row, handEndRaisedMaxOffCm each side of the tracked blob's column (a
// raised forearm rises nearly upright; a skin-coloured cabinet joined to a
// crossed arm beside the body has a top above the shoulder too: crossing
// skinFurniture, the right hand 23 cm off for 9 frames without it), and
// the other hand's image point with minSeparationCm around it.
void setRaisedBounds(const hlModuleParams &p, const tlRectified &geometry, const tlPoint &blob, const tlPoint &shoulder,
                     const tlPoint *otherHand, ArmSkin &arm)
{
    tlPoint at = shoulder;
    arm.raisedBelowV = tlWorld2ImageGeom(&geometry, &shoulder, &at) == TL_SUCCESS ? at.iy : -1.0;
    const double offPx = tlScaleWorld2Image(&geometry, p.handEndRaisedMaxOffCm, blob.id);
    arm.raisedMinU = blob.ix - offPx;
    arm.raisedMaxU = blob.ix + offPx;
    arm.otherHandPx = 0.0;
    if (otherHand && tlWorld2ImageGeom(&geometry, otherHand, &at) == TL_SUCCESS) {
        arm.otherHandU = at.ix;
        arm.otherHandV = at.iy;
        arm.otherHandPx = tlScaleWorld2Image(&geometry, p.minSeparationCm, blob.id);
    }
}

std::optional<ArmJoin> armJoinRetry(const hlModuleParams &p, const tlObject &object, const tlRectified &geometry,
                                    double disparityPx)
{
    if (disparityPx <= 0.0)
        return std::nullopt;
    const bool far = isFarHand(p, object, disparityPx, geometry);
    const double depthCm = far ? p.handEndArmDepthCm : p.handEndNearArmDepthCm;
    if (!(depthCm > 0.0))
        return std::nullopt;
    const double bandPx = disparityPx * disparityPx * depthCm / (geometry.focalPx * geometry.baselineCm);
    if (bandPx >= kArmJoinPx)
        return std::nullopt;
    return ArmJoin{bandPx, far ? bandPx : kArmJoinPx};
}

HandEnd findHandEnd(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &head,
                 const tlRectified &geometry, bool excludeFace, tlPoint &measured, const tlPoint *otherHand,
                 const ArmJoin &join)
{
    const hlModuleParams &p = state.params;
    state.handPixelU.clear();
    state.handPixelV.clear();
    state.armLead.reset();
    if (p.forearmMinExtentCm <= 0.0 || measured.id <= 0.0)
        return HandEnd::Unjudged;
    const tlPoint shoulder = shoulderOf(p, head, object.type);
    const double sidePx = tlScaleWorld2Image(&geometry, 2.0 * p.forearmMinExtentCm + 10.0, measured.id);
    const tlWindow window = centredWindow(measured.ix, measured.iy, sidePx, sidePx, geometry.width, geometry.height);
    if (window.width < 4 || window.height < 4)
        return HandEnd::Unjudged;
    tlImage colour;
    if (!skinInWindow(tracker, state, window, object.color, geometry, colour))
        return HandEnd::Unjudged;
    // Only skin pixels count, so the disparity is matched over the bounding
    // box of the skin joined in the image to the blob's centre pixel (often
    // the hand and its arm alone, not the furniture beside it): the skin
    // joined to the blob at its depth is part of that. When the centre
    // pixel itself is not at the blob's depth, the component nearest it may
    // lie anywhere in the window: all of the window's skin is matched.
    // Disparities are read at skin pixels only, so only they are matched
    // (tlTrackerMaskedDisparity: the box's strips over their own skin).
    const int centreX = static_cast<int>(std::lround(measured.ix)), centreY = static_cast<int>(std::lround(measured.iy));
    const bool centreInWindow = centreX >= window.x && centreX < window.x + window.width && centreY >= window.y &&
                                centreY < window.y + window.height;
    tlDispImage disp;
    const int nearDisp = static_cast<int>(std::ceil(measured.id + kArmJoinPx));
    const int farDisp = std::max(0, static_cast<int>(std::floor(measured.id - kArmJoinPx)));
    auto skinAt = [&](int x, int y) { return colour.data[static_cast<std::size_t>(y) * colour.stride + x] != 0; };
    auto dispAt = [&](int x, int y) {
        return reinterpret_cast<const float *>(reinterpret_cast<const unsigned char *>(disp.data) +
                                               static_cast<std::size_t>(y) * disp.stride)[x];
    };
    // The face is no part of the arm: a hand raised in front of it is 2-3 px
    // nearer, within the +-6 px that join the arm, and the face's skin
    // joined to it made the arm's end wider than a hand (crossing: the hand
    // before the face left at its forearm, 13-24 cm off). Inside the head's
    // box, skin less than handFaceGapPx nearer than the face is the face.
    const bool faceKnown = excludeFace && p.handFaceGapPx > 0.0 && head.id > 0.0;
    const double faceHalfW = faceKnown ? tlScaleWorld2Image(&geometry, p.headWidthCm / 2.0, head.id) : 0.0;
    const double faceHalfH = faceKnown ? tlScaleWorld2Image(&geometry, p.headHeightCm / 2.0, head.id) : 0.0;
    int facePixels = 0; // skin left out as the face
    auto onFace = [&](int x, int y, float d) {
        const bool face = faceKnown && std::abs(x - head.ix) <= faceHalfW && std::abs(y - head.iy) <= faceHalfH &&
                          d < head.id + p.handFaceGapPx;
        facePixels += face;
        return face;
    };
    auto atDepth = [&](int x, int y) {
        if (!skinAt(x, y))
            return false;
        const float d = dispAt(x, y);
        return d != TL_DISP_INVALID && d >= measured.id - join.behindPx && d <= measured.id + join.frontPx &&
               !onFace(x, y, d);
    };
    // The arm's pixels: where marks(y - markY + 1, x - markX + 1) is set
    // (fillFrom's frame) or labels(y - markY, x - markX) == label.
    cv::Mat &marks = state.handEndMarks;
    cv::Mat labels;
    int label = 0, markX = 0, markY = 0;
    tlWindow box{};
    bool filled = false;
    // The arm's pixels lie in armRect (the fill's bounding box when filled,
    // else `box`): a small part of `box` (the cabinet joined to the skin).
    cv::Rect armRect;
    if (centreInWindow && skinAt(centreX, centreY)) {
        const cv::Mat skin(window.height, window.width, CV_8U,
                           colour.data + static_cast<std::size_t>(window.y) * colour.stride + window.x,
                           static_cast<std::size_t>(colour.stride));
        const cv::Rect joined = fillFrom(skin, cv::Point(centreX - window.x, centreY - window.y), marks);
        box = tlWindow{window.x + joined.x, window.y + joined.y, joined.width, joined.height};
        // Everything reachable from the centre through skin at its depth is
        // in the skin joined to it, so inside `box`, but it is usually a
        // small part of it: the bench's hard 640x480 tracking frames fill a
        // box of 735 px on average, in a joined box of 8000 (6070 skin
        // pixels, most of them the cabinet the hand's skin touches at
        // another depth). So only the skin of a region around the centre,
        // a hand wide each side, is matched first, and grownFill matches
        // more only where the fill reaches the region's edge; a pixel's
        // disparity does not depend on the window it is matched in, so the
        // fill is the one matching all of `box` gave.
        const cv::Rect boxRect(box.x, box.y, box.width, box.height);
        auto match = [&](const cv::Rect &part) {
            const tlWindow partWindow{part.x, part.y, part.width, part.height};
            return part.empty() ||
                   tlTrackerMaskedDisparity(tracker, &colour, &partWindow, farDisp, nearDisp, &disp) == TL_SUCCESS;
        };
        const int startHalf = std::max(8, static_cast<int>(std::ceil(tlScaleWorld2Image(
                                              &geometry, std::max(p.handWidthCm, p.handHeightCm), measured.id))));
        const cv::Rect region =
            cv::Rect(centreX - startHalf, centreY - startHalf, 2 * startHalf + 1, 2 * startHalf + 1) & boxRect;
        if (!match(region))
            return HandEnd::Unjudged;
        if (atDepth(centreX, centreY)) {
            if (!grownFill(boxRect, cv::Point(centreX, centreY), region, atDepth, match, state.handEndMask, marks,
                           &armRect))
                return HandEnd::Unjudged;
            // The face's skin is counted over all of `box` (below, the end
            // may then be wider): its pixels near the head's box are matched
            // too (one pixel more each side than onFace's bounds).
            facePixels = 0;
            if (faceKnown) {
                const int x0 = static_cast<int>(std::floor(head.ix - faceHalfW)) - 1;
                const int y0 = static_cast<int>(std::floor(head.iy - faceHalfH)) - 1;
                const int x1 = static_cast<int>(std::ceil(head.ix + faceHalfW)) + 2;
                const int y1 = static_cast<int>(std::ceil(head.iy + faceHalfH)) + 2;
                const cv::Rect face = cv::Rect(x0, y0, x1 - x0, y1 - y0) & boxRect;
                if (!match(face))
                    return HandEnd::Unjudged;
                for (int y = face.y; y < face.y + face.height; ++y)
                    for (int x = face.x; x < face.x + face.width; ++x)
                        atDepth(x, y);
            }
            markX = box.x;
            markY = box.y;
            filled = true;
        }
    }
    if (!filled) {
        box = skinBox(colour, window);
        if (box.width == 0 || tlTrackerMaskedDisparity(tracker, &colour, &box, farDisp, nearDisp, &disp) != TL_SUCCESS)
            return HandEnd::Unjudged;
        cv::Mat mask(box.height, box.width, CV_8U, cv::Scalar(0));
        for (int y = 0; y < box.height; ++y) {
            unsigned char *out = mask.ptr<unsigned char>(y);
            for (int x = 0; x < box.width; ++x)
                if (atDepth(box.x + x, box.y + y))
                    out[x] = 255;
        }
        if (cv::connectedComponents(mask, labels, 8, CV_32S) < 2)
            return HandEnd::Unjudged;
        // The component nearest the blob's centre (the first in row order
        // among equally near ones).
        const int cx = centreX - box.x, cy = centreY - box.y;
        double nearest = 1e9;
        for (int y = 0; y < labels.rows; ++y) {
            const int *row = labels.ptr<int>(y);
            for (int x = 0; x < labels.cols; ++x)
                if (const int l = row[x]; l > 0) {
                    const double d2 = double(x - cx) * (x - cx) + double(y - cy) * (y - cy);
                    if (d2 < nearest) {
                        nearest = d2;
                        label = l;
                    }
                }
        }
        markX = box.x;
        markY = box.y;
        armRect = cv::Rect(box.x, box.y, box.width, box.height);
    }
    // The arm's pixels and their disparities, in row order.
    ArmSkin &arm = state.handEndArm;
    std::vector<float> &armDisp = state.handEndDisp;
    arm.u.clear();
    arm.v.clear();
    arm.shoulderCm.clear();
    armDisp.clear();
    for (int y = armRect.y; y < armRect.y + armRect.height; ++y) {
        const unsigned char *marked = filled ? marks.ptr<unsigned char>(y - markY + 1) + 1 - markX : nullptr;
        const int *labelled = filled ? nullptr : labels.ptr<int>(y - markY) - markX;
        for (int x = armRect.x; x < armRect.x + armRect.width; ++x) {
            if (filled ? !marked[x] : labelled[x] != label)
                continue;
            const float d = dispAt(x, y);
            if (!(d > 0.0f))
                continue;
            arm.u.push_back(static_cast<float>(x));
            arm.v.push_back(static_cast<float>(y));
            armDisp.push_back(d);
        }
    }
    if (p.handEndTilePx > 0 && p.handRegionCostCap > 0)
        tileDisparities(tracker, state, box, farDisp, nearDisp, geometry, arm.u, arm.v, armDisp);
    // Each pixel's distance from the shoulder, as tlImage2WorldGeom places
    // it (the same arithmetic, with the tilt's cosine and sine once, not
    // once a pixel).
    constexpr double kPi = 3.14159265358979323846;
    const double tilt = geometry.cameraTiltDeg * kPi / 180.0;
    const double c = std::cos(tilt), s = std::sin(tilt);
    arm.shoulderCm.reserve(arm.u.size());
    for (std::size_t i = 0; i < arm.u.size(); ++i) {
        const double u = arm.u[i], v = arm.v[i];
        const double z = geometry.focalPx * geometry.baselineCm / armDisp[i];
        const double camX = (u - geometry.cx) * z / geometry.focalPx;
        const double camY = (v - geometry.cy) * z / geometry.focalPx;
        const double dx = camX - shoulder.wx;
        const double dy = geometry.cameraHeightCm - (camY * c + z * s) - shoulder.wy;
        const double dz = z * c - camY * s - shoulder.wz;
        arm.shoulderCm.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    setRaisedBounds(p, geometry, measured, shoulder, otherHand, arm);
    double u = 0.0, v = 0.0;
    // An arm that reached the face is a hand raised before it, often seen
    // flat, its forearm along the line of sight: its end is wider than a
    // hand's edge, and no furniture joins it there (what lies behind the
    // face at its depth was left out with it).
    // (The parameters are copied only for these two, not on every frame's call.)
    std::optional<hlModuleParams> adjusted;
    if (facePixels > 0) {
        adjusted = p;
        adjusted->handEndMaxWidthCm = std::max(p.handEndMaxWidthCm, p.handEndBeforeFaceMaxWidthCm);
    }
    // A far hand's end is a narrower band (handEndFarBandCm): the pixels'
    // distances from the shoulder spread with their depth.
    if (p.handEndFarBandCm > 0.0 && isFarHand(p, object, measured.id, geometry)) {
        if (!adjusted)
            adjusted = p;
        adjusted->handEndBandCm = p.handEndFarBandCm;
    }
    const double pixelCm = tlScaleImage2World(&geometry, 1.0, measured.id);
    const HandEnd end = handEndOf(arm, pixelCm, adjusted ? *adjusted : p, state.handEndOrder, u, v);
    if (end != HandEnd::Unjudged) {
        // The lead from the hand: its end when found, else the measured point.
        const double handU = end == HandEnd::Found ? u : measured.ix, handV = end == HandEnd::Found ? v : measured.iy;
        state.armLead = armLeadOf(arm, handU, handV, pixelCm, state.handEndOrder);
        if (state.armLead)
            traceLine(state, "arm lead %s at (%.1f, %.1f) px: span %.1f cm, far end (%+.1f, %+.1f) cm from the hand, the hand %+.1f cm from the head",
                      object.type == TL_HL_R_HAND ? "right" : "left", handU, handV, state.armLead->spanCm,
                      state.armLead->dxCm, state.armLead->dyCm,
                      tlScaleImage2World(&geometry, handU - geometry.cx, measured.id) - head.wx);
    }
    if (end == HandEnd::Found) {
        measured.ix = u;
        measured.iy = v;
        handPixelsOf(arm, p.handDepthBandCm, state.handEndOrder, state.handPixelU, state.handPixelV);
    }
    return end;
}

bool handSized(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
               const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    if (p.handMaxExtentCm <= 0.0 || found.id <= 0.0)
        return true;
    // Twice the bound, so that a larger surface shows larger than it.
    const double sidePx = 2.0 * tlScaleWorld2Image(&geometry, p.handMaxExtentCm, found.id);
    double widthCm = 0.0, heightCm = 0.0;
    if (!skinExtentCm(tracker, state, object, found, sidePx, p.handExtentDispPx, p.handExtentDispPx, p.extentGapPx,
                      geometry, widthCm, heightCm))
        return true;
    return std::max(widthCm, heightCm) <= p.handMaxExtentCm;
}

bool faceColouredSkin(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &point,
                      const tlRectified &geometry, double radius, int &near, int &all)
{
    tlImage colour, left;
    tlWindow box;
    near = all = 0;
    if (!handSkin(tracker, state, object, point, geometry, colour, box) ||
        tlTrackerLeftImage(tracker, &left) != TL_SUCCESS)
        return false;
    for (int y = box.y; y < box.y + box.height; ++y) {
        const unsigned char *mask = colour.data + static_cast<std::size_t>(y) * colour.stride;
        const unsigned char *row = left.data + static_cast<std::size_t>(y) * left.stride;
        for (int x = box.x; x < box.x + box.width; ++x) {
            const unsigned char *bgr = row + 3 * x;
            const int sum = bgr[0] + bgr[1] + bgr[2];
            if (!mask[x] || sum == 0)
                continue;
            ++all;
            const double nr = 255.0 * bgr[2] / sum, ng = 255.0 * bgr[1] / sum;
            if (std::hypot(nr - state.faceNr, ng - state.faceNg) <= radius)
                ++near;
        }
    }
    return all > 0;
}

bool offFaceColour(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
                   const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    if (p.handFaceColourMinPct <= 0.0 || state.faceChromaMs != tlTrackerTime(tracker) || found.id <= 0.0)
        return false;
    int near = 0, all = 0;
    if (!faceColouredSkin(tracker, state, object, found, geometry, p.handFaceColourRadius, near, all))
        return false;
    const double widthPx = tlScaleWorld2Image(&geometry, p.handWidthCm, found.id);
    const double heightPx = tlScaleWorld2Image(&geometry, p.handHeightCm, found.id);
    const double needed = p.handFaceColourMinPct * widthPx * heightPx / 100.0;
    traceLine(state, "  %s: %d of its %d skin pixels in the face's colour, %.0f needed",
              object.type == TL_HL_R_HAND ? "right" : "left", near, all, needed);
    return near < needed;
}

bool onSkinFurniture(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
                     double dispHalfPx, const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    if (p.furnitureSkinGapPx < 0 || found.id <= 0.0)
        return false;
    // Twice the bound, so that a longer surface shows longer than it.
    const double sidePx = 2.0 * tlScaleWorld2Image(&geometry, p.furnitureMinSideCm, found.id);
    double widthCm = 0.0, heightCm = 0.0;
    if (!skinExtentCm(tracker, state, object, found, sidePx, dispHalfPx, dispHalfPx, p.furnitureSkinGapPx, geometry,
                      widthCm, heightCm))
        return false;
    return heightCm > p.furnitureMinSideCm;
}

void measureHandShape(tlTracker *tracker, hlModule::State &state, tlObject &object, const tlPoint &location,
                      const tlRectified &geometry)
{
    const hlModuleParams &p = state.params;
    const int index = object.type == TL_HL_R_HAND ? 1 : 0;
    const double now = tlTrackerTime(tracker);
    const double lastAreaCm2 = state.handShapeAreaCm2[index], lastMs = state.handShapeMs[index];
    state.handShapeMs[index] = -1.0;
    if (!p.handShapeFromSkin || location.id <= 0.0)
        return;
    // The skin in a window two hands wide and high: the hand whatever its
    // shape, and what of its forearm the window holds. The colour alone:
    // the far hands' disparities made a count at their depth swing from 2
    // to 33 px a frame.
    const double widthPx = 2.0 * tlScaleWorld2Image(&geometry, p.handWidthCm, location.id);
    const double heightPx = 2.0 * tlScaleWorld2Image(&geometry, p.handHeightCm, location.id);
    const tlWindow window = centredWindow(location.ix, location.iy, widthPx, heightPx, geometry.width, geometry.height);
    const int pixels =
        window.width < 2 || window.height < 2 ? -1 : skinPixelsIn(tracker, state, window, object.color, geometry);
    if (pixels <= 0)
        return;
    const double pixelCm = tlScaleImage2World(&geometry, 1.0, location.id);
    const double areaCm2 = pixels * pixelCm * pixelCm;
    state.handShapeAreaCm2[index] = areaCm2;
    state.handShapeMs[index] = now;
    // Measured against the hand's last tracked frame within
    // handShapeMaxGapMs (at 15 Hz, across one missed frame); with none,
    // there is nothing to compare with.
    if (lastMs < 0.0 || now - lastMs > p.handShapeMaxGapMs) {
        object.shapeChange = 0.0;
        return;
    }
    // A blob's outline moving handShapeOutlinePx all round changes a
    // square blob of n pixels by 4 * outline / sqrt(n) of its area: a far
    // hand of 36 px by a third with no change of shape.
    const double changePct = 100.0 * std::abs(areaCm2 - lastAreaCm2) / lastAreaCm2;
    const double outlinePct = 100.0 * 4.0 * p.handShapeOutlinePx / std::sqrt(static_cast<double>(pixels));
    object.shapeChange = std::max(0.0, changePct - outlinePct);
    traceLine(state, "hand shape %s: %d px, %.1f cm2, changed %.1f %% (outline %.1f %%)",
              object.type == TL_HL_R_HAND ? "right" : "left", pixels, areaCm2, changePct, outlinePct);
}

} // namespace hlmodule
