/// @file module_internal.h - hmLib module internals shared by its files: the state and the window/disparity helpers.
#ifndef HMLIB_MODULE_INTERNAL_H
#define HMLIB_MODULE_INTERNAL_H

#include <hmlib/hlModule.h>

#include "hand_end.h"
#include "world_distance.h"

#include <tracklib/tlCalib.h>
#include <tracklib/tlCommon.h>
#include <tracklib/tlStereo.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <optional>
#include <vector>
#include <utility>

struct hlModule::State {
    hlModuleParams params;
    std::vector<unsigned char> colour, plane; // full-frame scratch masks, reused
    int width = 0, height = 0;
    // The module's own narrow-range matching (tlTrackerMatchWindow) writes here.
    cv::Mat localDisp;
    std::vector<float> handDepths; // skinDisparityAt's per-frame scratch, reused
    // findHandEnd's per-frame scratch, reused: the arm's pixels (image point,
    // distance from the shoulder [cm]) and the distances to select from.
    hlmodule::ArmSkin handEndArm;
    std::vector<double> handEndOrder;
    cv::Mat handEndMarks, handEndMask; // its flood fill's marks and the skin at the hand's depth
    std::vector<float> handEndDisp, handEndTileDisp; // the arm's pixels' disparities [px], its tiles'
    std::vector<int> handEndTileCount;                // arm pixels per tile
    std::vector<double> handEndTileBlockSum;          // the sum of its arm pixels' block disparities [px]
    std::vector<unsigned char> handEndTileMask;       // full frame, zero but while the tiles are matched
    // The image points [px] of the hand findHandEnd last found at its arm's
    // end (handPixelsOf, handDepthBandCm; empty when it found none), which
    // refineHandDepth matches instead of all skin around the point.
    std::vector<float> handPixelU, handPixelV;
    // Where the arm's skin findHandEnd last judged leads from its hand
    // (armLeadOf; none when it was not judged).
    std::optional<hlmodule::ArmLead> armLead;
    cv::Mat extentJoined, extentLabels; // planeExtentPx's scratch: the plane with gaps closed, its components
    // Where each hand's search (index 0 left, 1 right) last found a
    // candidate refused as on the other hand, and when [ms] (-1: never):
    // the other hand's track that jumps there next is on that hand
    // (hlModuleParams::handJumpOntoOtherCm).
    tlPoint seenOnOther[2] = {};
    double seenOnOtherMs[2] = {-1.0, -1.0};
    double lastHeadCheckMs = 0.0; // when the tracked head last passed the torso rule [ms]
    bool headRecheckDeferred = false; // the last torso recheck failed and was deferred a frame
    // The head's blob area [px] and disparity [px] when it was last seen
    // whole (located, or tracked with a fill of at least locateHeadFillPct):
    // the size the shape rule compares a regrowing face with (0: none yet).
    double headWholeAreaPx = 0.0, headWholeDispPx = 0.0;
    // The far face's disparity [px] last measured with headFarBlockPx
    // blocks on its skin (refineFarFaceDepth; 0: none since it was located
    // or came near), around which placeFarHead takes its plane.
    double headFarDispPx = 0.0;
    // Its rate [px/s] over successive placements (placeFarHead), and when
    // [ms] it was last placed there (the blob's plane then gives the face's
    // disparity, not refineFarFaceDepth's median over the blob's box).
    double headFarDispRatePx = 0.0, headFarPlacedMs = -1.0;
    // The frames in a row a far head missed by trackLib was placed on its
    // face's depth instead (placeMissedFarHead).
    int headFarMissPlaced = 0;
    // Each part's filtered distance along its viewing ray [cm], its rate
    // [cm/s] and when [ms] it was last filtered (filterFarDepth; timeMs < 0:
    // none), indexed by farDepthSlot.
    struct FarDepth {
        double rangeCm = 0.0, rateCmPerS = 0.0, timeMs = -1.0;
    };
    FarDepth farDepth[3];
    // The hands' colour bounds centred on the face's chromaticity
    // (hlModuleParams::handSkinFromFace), once a face has been measured.
    // The furniture volumes each hand's search found (index 0 left, 1
    // right) and when [ms] (hlModuleParams::furnitureMemoryMs).
    std::vector<std::pair<tlBox, double>> furniture[2];
    bool haveFaceColour = false;
    tlColorBounds handColour{};
    // Whether each hand (index 0 left, 1 right) takes handColour: while it
    // is tracked, only while the moved box cuts a surface at its depth
    // beside it (hlModuleParams::handSkinCutPct, judgeHandColour).
    bool handShiftCuts[2] = {true, true};
    // The face's mean chromaticity (nr, ng, 0-255) over its skin pixels,
    // measured when it was last located or tracked (measureFaceColour, for
    // hlModuleParams::handFaceColourMinPct), and when [ms] (-1: none yet).
    double faceNr = 0.0, faceNg = 0.0, faceChromaMs = -1.0;
    // Each hand's apparent skin area [cm2] when it was last tracked (index 0
    // left, 1 right), and when [ms] (-1: not since it was located), from
    // which its shape change is measured (hlModuleParams::handShapeFromSkin).
    double handShapeAreaCm2[2] = {0.0, 0.0}, handShapeMs[2] = {-1.0, -1.0};
    hlModule::Trace trace; // hlModule::setTrace; empty: no tracing
};

namespace hlmodule {

/// One printf-formatted line to the module's trace (hlModule::setTrace);
/// nothing is formatted while none is set.
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
inline void traceLine(const hlModule::State &state, const char *format, ...)
{
    if (!state.trace)
        return;
    char text[256];
    va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof text, format, args);
    va_end(args);
    state.trace(text);
}

/// A full-frame mask image over `buffer` (resized to width x height).
tlImage maskView(std::vector<unsigned char> &buffer, int width, int height);
/// The window of widthPx x heightPx centred on (u, v), clipped to the image.
tlWindow centredWindow(double u, double v, double widthPx, double heightPx, int width, int height);
// The object's colour filtered into the module's colour mask inside `window`
// (only that window is rectified). RETURN false when trackLib refused.
bool skinInWindow(tlTracker *tracker, hlModule::State &state, const tlWindow &window,
                  const tlColorBounds &bounds, const tlRectified &geometry, tlImage &colour);
/// How many pixels of `window` are skin (as skinInWindow): RETURN -1 when
/// trackLib refused.
int skinPixelsIn(tlTracker *tracker, hlModule::State &state, const tlWindow &window, const tlColorBounds &bounds,
                 const tlRectified &geometry);
/// The object's skin in `window` (as skinInWindow) and the tracker's
/// full-range disparity there (cached per frame by trackLib).
/// RETURN false when trackLib refused either.
bool skinAndDisparity(tlTracker *tracker, hlModule::State &state, const tlWindow &window,
                      const tlColorBounds &bounds, const tlRectified &geometry, tlImage &colour, tlDispImage &disp);
/// Moves `point`'s world members to where its image point lies at
/// `disparity` [px]; the image members stay (trackLib tracks on them).
/// RETURN false, `point` unchanged, when the geometry cannot place it.
bool moveToDisparity(const tlRectified &geometry, double disparity, tlPoint &point);
/// Where the arm of `type`'s hand joins the body, estimated from the head
/// (world, cm): shoulderOffsetXCm to the hand's side, shoulderBelowHeadCm
/// below, at the head's depth.
// Whether a point at `disparityPx` lies farther than `distanceCm` from the
// rig (its depth f B / d).
inline bool beyondCm(const tlRectified &geometry, double disparityPx, double distanceCm)
{
    return disparityPx > 0.0 && geometry.focalPx * geometry.baselineCm / disparityPx > distanceCm;
}

// A far hand (hlModuleParams::handFarRegionSidePx, handFarBeyondCm): its
// blob under the side bound and, with that bound, beyond the distance.
inline bool isFarHand(const hlModuleParams &p, const tlObject &object, double disparityPx,
                      const tlRectified &geometry)
{
    if (std::min(object.sizePx[0], object.sizePx[1]) >= p.handFarRegionSidePx)
        return false;
    return p.handFarBeyondCm <= 0.0 || beyondCm(geometry, disparityPx, p.handFarBeyondCm);
}

inline tlPoint shoulderOf(const hlModuleParams &p, const tlPoint &head, tlObjectType type)
{
    const double side = type == TL_HL_R_HAND ? -1.0 : 1.0;
    return tlPointMake(head.wx + side * p.shoulderOffsetXCm, head.wy - p.shoulderBelowHeadCm, head.wz);
}
/// The tracker's full disparity search range [px].
void fullRange(const tlTracker *tracker, int &minDisp, int &maxDisp);
// Disparity of the current pair inside `window` searched only over
// [minDisp, maxDisp], with the tracker's matcher settings (block size from
// `blockSize` when > 0). The tracker's cache cannot give this: a region it
// already matched over the full range answers a narrower request with the
// full-range values. RETURN a view of the module's map (valid until the next
// call), or a map with data NULL on failure.
tlDispImage narrowDisparity(tlTracker *tracker, hlModule::State &state, const tlWindow &window, int minDisp,
                            int maxDisp, int blockSize = 0);
// The extent [px] of one part's pixels in `plane` (a full-frame mask)
// inside `window`: the plane's 8-connected component (gaps up to `gapPx`
// closed) holding image point (u, v), or the one nearest it; rows and
// columns count only where they hold at least a fifth of the fullest one
// (speckle and a thin neck do not stretch it). Skin beside the part at its
// depth but not joined to it (a cabinet beside the face) is left out;
// with gapPx < 0 every pixel of the plane in `window` counts.
// RETURN false (extents 0) when the plane is empty in `window`.
bool planeExtentPx(hlModule::State &state, const tlImage &plane, const tlWindow &window, double u, double v, int gapPx,
                   int &widthPx, int &heightPx);
// The extent [cm] (planeExtentPx, gaps up to `gapPx`) of `object`'s
// skin from `farHalfPx` behind to `nearHalfPx` in front of `centre`'s
// disparity (the full-range map), in a window `sidePx` square around it.
// RETURN false (extents 0) when it cannot be judged: window clipped under
// 4 px, trackLib refused the skin or the disparity, or no skin in that
// plane.
bool skinExtentCm(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &centre,
                  double sidePx, double nearHalfPx, double farHalfPx, int gapPx, const tlRectified &geometry,
                  double &widthCm, double &heightCm);
// The disparity at `share` (0-1, 0.5 the median) of the valid disparities
// of `disp` at the skin pixels of `colour` inside `box`, with `scratch` as
// reusable storage. RETURN false when fewer than 6 pixels qualify.
bool skinDisparityAt(const tlDispImage &disp, const tlImage &colour, const tlWindow &box, double share,
                     std::vector<float> &scratch, double &disparity);
// A part's centroid from its measured surface point: `aboveCm` up, and
// `behindCm` away from the camera along the ray through the point (the
// camera's centre is at world (0, h, 0)). Only the world members move;
// trackLib's tracking works on the image members.
void surfaceToCentre(const tlRectified &geometry, double aboveCm, double behindCm, tlPoint &point);

// Head rules (module_head.cpp).
// The median disparity of the skin in `head`'s blob box centred on `at`,
// matched with headFarBlockPx blocks over at.id +- (headFarMaxShiftPx +
// 0.5) px (refineFarFaceDepth's measure); RETURN 0 when none.
double farSkinDisparity(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                        const tlPoint &at);
// A far face's depth re-measured with the module's small block
// (hlModuleParams::headFarBeyondCm and the three below it): `face`'s
// world members move to the median disparity of the skin in `head`'s
// blob box when that differs from the tracker's by at least
// headFarMinShiftPx and by less than headFarMaxShiftPx; the image members
// stay. RETURN true when it moved.
bool refineFarFaceDepth(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                        tlPoint &face);
// A far head's measured point (`location`'s world members) moved to the
// mean row of the skin in `head`'s blob columns, the run of skin rows
// through it (hlModuleParams::headFarSkinRowsRatio); the image members
// stay, so the track follows the blob as before.
void farHeadSkinRow(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                    tlPoint &location);
// A far tracked head placed again on its face's own depth
// (hlModuleParams::headFarPlaceBandPx, headFarJumpBandPx): in `object`'s
// tracking window, the blob of its size filling trackHeadFillPct (or
// headFarPlaceFillPct) of the skin matched with headFarBlockPx blocks
// within `bandPx` around State::headFarDispPx. `object` and `location`
// (image members, world recomputed at the tracker's disparity or, with
// `takeDepth` or headFarPlaceDepth, at the blob's; the image velocity
// corrected, the depth velocity not) move there. RETURN true when it moved.
bool placeFarHead(tlTracker *tracker, hlModule::State &state, const tlObject &before, const tlRectified &geometry,
                  double bandPx, bool takeDepth, tlObject &object, tlPoint &location);
// A far head trackLib found no blob for (`object` and `location` as
// tlTrackStdObject left them) placed at its prediction on its face's own
// depth (placeFarHead in headFarPlaceBandPx, the placed blob's disparity
// taken), for at most hlModuleParams::headFarMissPlaceFrames frames in a
// row after a tracked frame: `object` becomes tracked (TL_OK) there.
// RETURN true when placed.
bool placeMissedFarHead(tlTracker *tracker, hlModule::State &state, const tlObject &before, tlObject &object,
                        tlPoint &location);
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
bool torsoBelow(tlTracker *tracker, hlModule::State &state, const tlPoint &head, const tlRectified &geometry);
// How far behind a head candidate at `disparityPx` [px] its shape's skin
// is taken [px] (hlModuleParams::headShapeDepthCm).
double headShapeBandPx(const hlModuleParams &p, const tlRectified &geometry, double disparityPx);
// Head size and ratio: the extent (planeExtentPx) of the candidate's own
// skin pixels in the head's disparity plane around it (headShapeBandPx
// behind it, locateHeadDispPx in front).
bool headShapeOk(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &head,
                 const tlRectified &geometry);
// The face's mean normalised chromaticity (nr, ng on the 0-255 scale of
// tlColorBounds) over its blob's skin pixels gives the hands' bounds: the
// seed's box, moved to be centred there, at most handSkinMaxShift from
// the seed's centre. Under a gain drift the desk entered the fixed box
// (typing hands 22-35 cm off); skin stays where the face is
// (hlModuleParams::handSkinFromFace; a tracked hand takes it only beside a
// surface it cuts, chooseHandColour). The mean itself is
// kept for the face's colour rule (hlModuleParams::handFaceColourMinPct).
void measureFaceColour(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlPoint &location);
// The hand's colour bounds for this frame's search: the face's moved box
// (handSkinFromFace) while it cuts a surface beside the hand or the hand
// is searched for (`locating`), else the seed's box.
void chooseHandColour(tlTracker *tracker, hlModule::State &state, tlObject &object, bool locating);
// Whether the moved box cuts a surface at the hand's depth beside `at`
// (hlModuleParams::handSkinCutPct), kept for the hand's next track.
void judgeHandColour(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &at,
                     const tlRectified &geometry);
// The shares [%] of the head's box at its tracked place holding skin at
// the head's depth (within its tracked disparity range: the face) and skin
// at least headCoverNearerPx nearer (what is before the face), from the
// full-range disparity (hlModuleParams::headCoverSkinPct). RETURN false
// when the box cannot be matched.
struct HeadCoverSkin {
    double facePct = 0.0, nearerPct = 0.0;
};
bool headCoverSkin(tlTracker *tracker, hlModule::State &state, const tlObject &head, const tlRectified &geometry,
                   HeadCoverSkin &skin);

// Hand measurements (module_hand.cpp).
// The hand's shape change [%] since it was last tracked, beyond what its
// pixels' outline alone gives (hlModuleParams::handShapeFromSkin,
// handShapeOutlinePx): written to object.shapeChange, the agitation hlObject
// integrates. trackLib's own measure is the fill of the hand's box, which
// a near hand fills whole whatever its shape.
void measureHandShape(tlTracker *tracker, hlModule::State &state, tlObject &object, const tlPoint &location,
                      const tlRectified &geometry);
// The hand size rule (the seed's section 5.5.2): the extent
// (planeExtentPx) of the candidate's skin at its depth (+- handExtentDispPx,
// the full-range disparity) is at most handMaxExtentCm each way. RETURN
// true also when it cannot be judged (no skin matched, clipped away).
bool handSized(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
               const tlRectified &geometry);
// Of the skin pixels (object.color) in a hand-sized window around `point`
// (handSkin), `all`, and `near`: those within `radius` (nr, ng 0-255) of
// the face's mean chromaticity. RETURN false when none.
bool faceColouredSkin(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &point,
                      const tlRectified &geometry, double radius, int &near, int &all);
// True when fewer than handFaceColourMinPct % of a hand's area at the
// candidate's depth are skin pixels within handFaceColourRadius of the
// face's chromaticity measured this frame (faceColouredSkin): a surface the
// light carried into the box. False when the rule is off or the face was
// not measured this frame.
bool offFaceColour(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
                   const tlRectified &geometry);
// True when the candidate's own skin at its depth (+- dispHalfPx [px], the
// full-range disparity; planeExtentPx with gaps up to furnitureSkinGapPx
// closed, in a window twice furnitureMinSideCm wide) is taller than
// furnitureMinSideCm. False when it cannot be judged, or
// furnitureSkinGapPx < 0.
bool onSkinFurniture(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
                     double dispHalfPx, const tlRectified &geometry);
// A hand's disparity from its own skin pixels. At 320x240 a resting hand is
// 8-10 px, under the tracker's 15 px block, whose match is the shirt's
// behind it (measured 19.1 px against the hand's 20.1: 10-13 cm too deep).
// The hand's window is matched again with a handBlockPx block over the
// blob's disparity -handDepthBehindPx..+handDepthFrontPx (the hand is in
// front of what the big block saw), and the handNearPercentile of its skin
// pixels' disparities is the hand's. Only the world members move (trackLib
// tracks on the image ones), and only nearer: fewer than 6 skin pixels
// matched, or a percentile behind the blob's disparity, keep the blob's.
// With `asRegion` (findHandEnd found a hand alone or a forearm's hand end)
// the skin's region disparity replaces the percentile when nearer than it
// by at most handRegionMaxGapPx (handRegionCostCap). With `atArmEnd`
// (findHandEnd found this hand at its forearm's end, and the point is that
// end's) the same is measured on the hand's own pixels in the window
// (State::handPixelU/V, handDepthBand*), and taken when nearer than the
// window's by at most handDepthBandMaxGapPx: the window also holds the
// wrist's and forearm's skin, farther from the camera.
void refineHandDepth(tlTracker *tracker, hlModule::State &state, const tlObject &object, tlPoint &location,
                     const tlRectified &geometry, bool asRegion, bool atArmEnd);
// A hand candidate's disparity [px] from its own skin, as refineHandDepth
// measures a hand's (the handNearPercentile of its handBlockPx blocks over
// the blob's disparity -handDepthBehindPx..+handDepthFrontPx; with
// `asRegion`, the region's when nearer by at most handRegionMaxGapPx), with
// the world members left alone. RETURN nullopt when it cannot be measured.
std::optional<double> candidateSkinDisparity(tlTracker *tracker, hlModule::State &state, const tlObject &object,
                                             const tlPoint &found, const tlRectified &geometry, bool asRegion);
// A hand candidate whose own skin, matched again with a handBlockPx block
// over the full range up to the blob's disparity + 6 px, lies in the median
// more than handBehindBlobMaxPx behind the blob: background skin (a cabinet
// beside the torso) that the tracker's 15 px block gave the nearer
// person's disparity. RETURN false also when it cannot be judged.
bool handBehindBlob(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &found,
                    const tlRectified &geometry);
// A bare forearm is skin at the hand's depth, joined to the hand: the blob
// found may lie anywhere along it (bareForearms: hands 13-25 cm off). The
// hand is the end of that skin farthest from the shoulder (estimated from
// the head: shoulderOffsetXCm to the hand's side, shoulderBelowHeadCm
// down). Among the skin pixels at the blob's depth (+- 6 px) connected to
// the blob, when they reach over more than forearmMinExtentCm away from
// the shoulder or cover more than forearmMinAreaCm2 (handEndOf), the image
// point moves to the mean of those near the farthest (98th percentile, so a
// stray match does not decide), unless that end is too wide to be a hand.
// Only `measured`'s image members change, and only when Found is returned
// (Alone: the skin is a hand alone; Unjudged: no skin or match to judge).
// A forearm raised from its elbow has its hand at its end band's top
// (handEndRaisedBandCm), above the shoulder and not on `otherHand` (the
// other hand's measured location, world members; NULL: not tracked).
// `join` [px]: the skin from join.behindPx behind to join.frontPx in front
// of the blob's disparity is joined (kArmJoinPx each way; narrower bands
// for the retry of an arm whose end was too wide, armJoinRetry).
constexpr double kArmJoinPx = 6.0;
struct ArmJoin {
    double behindPx = kArmJoinPx;
    double frontPx = kArmJoinPx;
};
HandEnd findHandEnd(tlTracker *tracker, hlModule::State &state, const tlObject &object, const tlPoint &head,
                    const tlRectified &geometry, bool excludeFace, tlPoint &measured,
                    const tlPoint *otherHand = nullptr, const ArmJoin &join = ArmJoin{});
// The narrower join with which an arm whose end findHandEnd found too wide
// (furniture joined to it) is judged again, at `disparityPx`: a far hand's
// within handEndArmDepthCm each way, a nearer hand's within
// handEndNearArmDepthCm behind it and the +-6 px in front (narrowed in
// front too, a desk under the lighting drift took a typing hand's end); no retry
// (nullopt) when the key is off or the band is no narrower than kArmJoinPx.
std::optional<ArmJoin> armJoinRetry(const hlModuleParams &p, const tlObject &object, const tlRectified &geometry,
                                    double disparityPx);

} // namespace hlmodule

#endif // HMLIB_MODULE_INTERNAL_H
