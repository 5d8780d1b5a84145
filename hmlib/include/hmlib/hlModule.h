/// @file hlModule.h - hmLib's module for trackLib: constrained locate/track of the head and hands.
#ifndef HMLIB_HLMODULE_H
#define HMLIB_HLMODULE_H

#include <tracklib/tlCommon.h>

#include <functional>
#include <memory>
#include <string>

/// The seed's tlModule_hmLib.h constants (sections 5.5.2 and 5.5.3) as
/// defaults; sizes in cm, disparities in px, fills in %.
struct hlModuleParams {
    // human model dimensions
    double headWidthCm = 15.0;  ///< TL_HEAD_WIDTH
    double headHeightCm = 20.0; ///< TL_HEAD_HEIGHT
    double torsoWidthCm = 30.0; ///< TL_TORSO_WIDTH
    double torsoHeightCm = 60.0;///< TL_TORSO_HEIGHT
    /// Head-to-hand reach. The seed's TL_ARM_LENGTH was 180, a full arm
    /// span; a hand is at most an arm (about 90 cm from the head centre
    /// counting the neck and shoulder) away.
    double armLengthCm = 90.0;
    /// The seed's TL_HAND_WIDTH/HEIGHT were 3 cm; a hand is 8-10 cm, but
    /// one resting beside the body shows the camera its edge: the blob
    /// searched for is a 5 cm core (8 px at 1.8 m at 320x240, trackLib's
    /// smallest searchable blob).
    double handWidthCm = 5.0;
    double handHeightCm = 5.0;
    /// A hand blob (handWidthCm x handHeightCm at the candidate's
    /// disparity) smaller than this [px] is not located
    /// (tlObject::locateMinSidePx; 8 is trackLib's bound for any object).
    /// 6 locates the walking person's far hands (5-7 px at 2.1-3.1 m; 8
    /// found motionBlur's and weakTexture's right hand in no frame); their
    /// depth is their skin's region match (handFarRegionSidePx) and their
    /// speed bound holds after a miss (handMaxSpeedAfterMiss): without
    /// those the arm angles and swaps broke (docs/CHANGES.md, "What
    /// changed" 32 and 38). 5 let lightingChanges swap.
    int handLocateMinSidePx = 6;
    /// The skin blob of a head is the face: below the head's centroid (hair
    /// covers the top) and in front of it (a surface, not a centre). The
    /// centroid is this far above the face's centre [cm] and this far
    /// beyond it along the viewing ray [cm] (measured on the rendered person
    /// of tests/hmlib/test_module.cpp StillPerson with both at 0: -3.3 cm in
    /// Y, -3.5 cm in depth; -3.1 and -3.0 while trackLib's sub-pixel step
    /// was a parabola, which locked the face's disparities towards whole
    /// pixels). The depth offset is 4.0, not StillPerson's 3.5: the face's
    /// median disparity depends on its texture, and over the scene seeds
    /// 1-3 the standing person's face at 2 m reads 0.25-0.50 px in front of
    /// the centroid (mean 0.38 px, 4.3 cm; StillPerson's seed 1 is the low
    /// end, 0.31 px), so 3.5 left every other seed's head too near
    /// (strokes, waving, crossing, pointing jpeg and tilt at seed 3: 2.0 cm;
    /// HeadDepthOverSceneSeeds). 3.75-4.25 keeps the near heads of seeds
    /// 1-3 under 2 cm; 4.0 has the smallest worst case (1.6 cm).
    double headCentreAboveFaceCm = 3.0;
    double headCentreBehindFaceCm = 4.0;
    /// A far part's reported distance along its viewing ray is filtered
    /// over its tracked frames, as its stereo noise demands: the depth's
    /// scatter from a disparity noise of farDepthNoisePx [px] grows as the
    /// distance squared (z^2 / (f B) per px: 2.5 cm at 3 m for 0.1 px,
    /// ten times its sideways scatter), so an alpha-beta filter on the
    /// range (a constant-velocity prediction) weighs the measurement by
    /// alpha = m^2 / (m^2 + sigma^2), m the part's own depth movement off
    /// that prediction in a frame [cm] (farDepthHeadMoveCm for the head,
    /// which walks smoothly; farDepthMoveCm for a hand, which swings) and sigma the
    /// stereo scatter at its distance; the rate's gain is alpha^2 / (2 -
    /// alpha). Only for a part beyond farDepthFromCm [cm] from the rig
    /// along its ray (the near scenes' standing person's head is 203-208 cm
    /// away along it, 234 at most in pointing hard: untouched, cell for
    /// cell; at 200 their p95s moved); a measurement farDepthGateCm [cm] off
    /// the prediction, or after farDepthMaxGapMs [ms] untracked, restarts
    /// it. Walking hard: the far hands' depth scatters 3-4 cm frame to
    /// frame, the head's 2-3 cm (CHANGES 90). farDepthNoisePx 0: off.
    double farDepthNoisePx = 0.1;
    double farDepthMoveCm = 4.0;
    double farDepthHeadMoveCm = 8.0;
    double farDepthFromCm = 215.0;
    double farDepthGateCm = 15.0;
    double farDepthMaxGapMs = 100.0;
    /// A far face's depth is re-measured on its own skin pixels (the
    /// tracked blob's box) with a block of headFarBlockPx [px] over its
    /// disparity +- (headFarMaxShiftPx + 0.5) px, the median taken, when
    /// the face lies beyond headFarBeyondCm from the rig: at 2.6-3.1 m the
    /// face is 15 px wide, as wide as the tracker's 15 px block, so every
    /// block on it holds the background at its edge, and the face read
    /// 0.3-0.8 px (8-20 cm) off for 5-15 frames at a time (walking
    /// realLens, jpeg). The re-measure is taken when it differs from the
    /// tracker's by at least headFarMinShiftPx [px] and by less than
    /// headFarMaxShiftPx (more is another surface). 0 (beyond): off.
    /// docs/CHANGES.md "What changed" 40 has the sweep. The min shift is 0:
    /// the face's own blocks are the less noisy measure of its depth
    /// (walking at seeds 2-4, against the truth's skin: sd 0.085-0.089 px
    /// clean, 0.11-0.15 under JPEG, 0.12-0.14 with the real lens; the
    /// tracker's 15 px blocks 0.13, 0.20 and 0.17-0.19), and a min shift
    /// of 0.15 px kept the tracker's depth in 80-100 of 120 frames
    /// ("What changed" 84).
    double headFarBeyondCm = 250.0;
    /// A face between this distance [cm] and headFarBeyondCm is matched
    /// on its skin as a far one is, and its skin's depth is taken only when
    /// nearer than the tracker's (the face is the nearest part of what the
    /// tracker's blocks mix): at 2.1 m under JPEG and noise the tracker
    /// read the face 3-7 cm too deep for 8 frames (walking hard). 0: off.
    double headFarNearerBeyondCm = 200.0;
    int headFarBlockPx = 7;
    double headFarMinShiftPx = 0.0;
    double headFarMaxShiftPx = 1.0;
    /// A far face (beyond headFarBeyondCm) tracked is placed again on its
    /// own depth: the tracked window's skin matched with headFarBlockPx
    /// blocks, and the blob (the tracked blob's size, trackHeadFillPct)
    /// taken in a plane +- this [px] around the face's last 7 px
    /// disparity (State::headFarDispPx). At 3 m the tracker's 15 px blocks
    /// merge the face with a skin-coloured cabinet 0.7-1 px behind it,
    /// whose plane fills its blob better than the face does, and the track
    /// slid onto the cabinet (walking skinFurniture and hard). 0: off.
    double headFarPlaceBandPx = 0.5;
    /// A far head placed on its face's depth that the jump rule refuses
    /// (it moved more than half a head, and its shape took what lies
    /// beside the face) keeps the tracker's own blob when that one passes
    /// the rule (walking hard: the placement lagged the face by 5 px near
    /// the cabinet, the head was refused, located on the cabinet and lost
    /// in frames 13-32). false: the head is refused.
    bool headFarPlaceFallback = true;
    /// ... unless the tracker's blob lies behind the face: the median of
    /// its skin's disparity, matched with headFarBlockPx blocks, more than
    /// this [px] behind the placed blob's; the placed blob is then kept
    /// (walking hard at seed 2: the tracker's blob slid 12-16 px onto the
    /// cabinet, its skin 0.9-1 px behind the face, for 28 frames). 0: off.
    double headFarFallbackBehindPx = 0.5;
    /// A far head's placed blob the jump rule refuses keeps the tracker's
    /// blob, though that one jumped too, when the two agree (the tracker's
    /// skin within headFarFallbackBehindPx of the placed blob's disparity,
    /// within half a head of it): both caught up with the face the last
    /// frame lagged (walking hard at seed 2, frame 28: both 8 px from the
    /// last frame's placement in the jump band). false: off.
    bool headFarFallbackAgreed = true;
    /// A far head trackLib finds no blob for (its pair correlation at 3 m:
    /// the box 0.1-0.2, the face's core 0.41-0.50 under JPEG, noise, the
    /// real lens and motion blur at seeds 2 and 3) is placed at its
    /// prediction on its face's depth (headFarPlaceBandPx, the placed
    /// blob's disparity taken) for at most this many frames in a row after
    /// a tracked frame. 0: off.
    int headFarMissPlaceFrames = 1;
    /// A far head trackLib missed whose face fills no blob within
    /// headFarPlaceBandPx is placed within this wider band [px] instead:
    /// the 7 px blocks spread the 15 px face at 3 m over +-0.6 px, and the
    /// 0.5 px band held 32-46 % of its box where the missed frames came
    /// (walking realLens at seed 2, frames 17 and 24), +-1 px 58-70 %.
    /// 0 (or no wider than headFarPlaceBandPx): off.
    double headFarMissBandPx = 1.0;
    /// A far head placed more than headFarMaxShiftPx in front of the
    /// tracker's plane takes the placed blob's disparity (the tracker's
    /// slid back onto the cabinet beside the face: walking hard, 0.8 px,
    /// 52 cm off). false: the tracker's disparity stays.
    bool headFarPlaceDepth = true;
    /// The fill [%] of its box a far head's placed blob needs when the
    /// tracker's plane lies more than headFarPlaceBandPx behind the face's
    /// disparity (it slid onto the cabinet; the face's blob left in the
    /// band filled 47 %: walking hard frame 26, then 8 frames on the
    /// cabinet). Otherwise trackHeadFillPct. 0: trackHeadFillPct always.
    double headFarPlaceFillPct = 40.0;
    /// A placed far head's image row is the mean row of the skin in its
    /// blob's columns (the run of skin rows through the blob), not the
    /// blob's centroid, which counts only the skin within the disparity
    /// band: JPEG loses the band at the face's top and the blob sits low
    /// (walking jpeg seed 2: head |y| 1.0 cm, clean 0.5). The run counts
    /// as the face and neck when no longer than this many times the head
    /// box's height (face and neck at 3 m: 1.1; 1.25 loses walking hard
    /// and skinFurniture's gains, 2-100 the same) and not reaching the
    /// window's edge (walking hard: the skin-coloured cabinet behind the
    /// head fills the window). 0: the blob's centroid always.
    double headFarSkinRowsRatio = 2.0;
    /// The skin's mean row lies this far [cm] below the head's (the neck
    /// lowers it): walking clean at seeds 1-3, the far head's y -0.8 to
    /// -0.9 cm median with the skin's rows, -0.6 to -0.7 cm with the
    /// face's depth (headFarMinShiftPx 0) at seeds 2-4 under JPEG and the
    /// real lens too. With the tracker's depth kept (min shift 0.15) 0.5
    /// broke walking skinFurniture seed 2's right arm; with the face's
    /// depth it holds ("What changed" 84: 0.3-0.8 the same window).
    double headFarSkinRowsAboveCm = 0.5;
    /// A far head whose track jumped (by half a head or a pixel of
    /// disparity) and was not placed within headFarPlaceBandPx is placed
    /// again within this band [px] around the face's last disparity before
    /// the jump is judged; a far head placed after its track jumped takes
    /// the placed blob's disparity too (the tracker's is the cabinet's).
    /// Walking skinFurniture frame 25: the face read 0.5 px short the
    /// frame before, the track jumped onto the cabinet 1.2 px behind, and
    /// the face filled the 0.5 px band 23 %, 1 px 73 % (head 117 -> 120 of
    /// 120). 0: off.
    double headFarJumpBandPx = 1.0;
    /// Likewise a hand's centroid lies behind its visible surface (about
    /// half a hand's 4 cm thickness; measured -2.1 cm in depth).
    double handCentreBehindSurfaceCm = 2.0;
    /// A hand's depth is re-measured on its own skin pixels with a block of
    /// this side [px] (0: keep the tracker's; its 15 px block gives a small
    /// hand the disparity of the shirt behind it), taking this percentile
    /// (0-1) of their disparities: the hand is the nearest skin there.
    int handBlockPx = 7;
    /// That matching (and the region's below) spans the blob's disparity
    /// minus handDepthBehindPx to plus handDepthFrontPx [px]: the hand lies
    /// in front of the shirt the big block saw (still bareForearms: the
    /// blob 18.8 px, the hand's skin 20.0-20.8), a little behind in case
    /// the block read the hand itself. The literals the module had, made
    /// settings unchanged (not re-tuned). handDepthFrontPx also bounds the
    /// full-range match of handBehindBlobMaxPx in front.
    double handDepthBehindPx = 2.0;
    double handDepthFrontPx = 6.0;
    /// A located hand is refused when its skin, matched again with
    /// handBlockPx over the full range, lies more than this [px] behind the
    /// blob in the median: background skin the 15 px block gave a nearer
    /// surface's disparity (walking skinFurniture: the cabinet's edge beside
    /// the shoulder, 5.7-5.9 px behind; a true 3 m hand, smaller than the
    /// block, 3.3 px). 0: off.
    double handBehindBlobMaxPx = 4.5;
    /// The same rule on a tracked hand found again after a miss (the
    /// occluded window, twice as large): the second person 4 m behind the
    /// stroking hand, matched about 15 px off its true disparity, was tracked as
    /// the right hand 35 cm off (strokes hard). Off: located hands only.
    bool handBehindBlobAfterMiss = true;
    double handNearPercentile = 0.75;
    /// A hand findHandEnd judged (a hand alone, or the end of a forearm;
    /// not furniture joined to it) also has its skin matched as one region
    /// (tlTrackerMatchRegion, colour differences capped at
    /// handRegionCostCap grey levels so that a few pixels of something else
    /// do not decide; 0: off, also the tiles below), and that disparity
    /// replaces the blocks' percentile when nearer than it by at most
    /// handRegionMaxGapPx [px]. The still scene's resting right hand read
    /// 0.6 px behind its skin with the 7 px blocks (the striped shirt is the
    /// textured side of every block on the hand's edge): still tilt's right
    /// arm hor 5.1 -> 1 deg (hot_eval --scenarios still --variants tilt). A
    /// region farther than the blocks took strokes jpeg's moving hand 3.8 cm
    /// too deep (arm hor 3 -> 5 deg), so only nearer.
    int handRegionCostCap = 40;
    double handRegionMaxGapPx = 1.5;
    /// A hand whose blob is smaller than handFarRegionSidePx [px] each way
    /// (a far hand: handWidthCm at its disparity) takes its depth from its
    /// skin matched as one region (tlTrackerMatchRegion) instead of the
    /// blocks' percentile, when the two differ by at most
    /// handFarRegionMaxGapPx [px] either way. The walking person's hands at
    /// 2.6-3.3 m read their skin 2-5 cm too near on 7 px blocks (0.1-0.2 px
    /// too much disparity) and the arm's horizontal angle moves 2.3 deg a
    /// cm; the region reads them within 1.5 cm. The gap: 2 px let the
    /// noise variant's far hands jump 20 cm in depth from frame to frame,
    /// 0.5 px left the blocks' bias in (walking sweep, docs/CHANGES.md
    /// "What changed" 43). 0: off.
    int handFarRegionSidePx = 8;
    double handFarRegionMaxGapPx = 1.0;
    /// The far hand's disparity is handFarRegionWeight of its region's and
    /// the rest of its blocks' percentile (0-1; 1: the region's alone). The
    /// two err apart: under walking hard's mix the region read the far
    /// hands' skin 3.0 cm too far (median; 4.0 cm off), the blocks 0.3 cm
    /// (2.9 cm off); in the walking variants alone the mean of the two was
    /// as close as the region or closer but realLens. A narrow window
    /// (walking sweep, docs/CHANGES.md "What changed" 45): 0.5 and 0.6
    /// broke realLens' right arm (5.2 deg), 0.7 left hard's right hand at
    /// 4.0 cm.
    double handFarRegionWeight = 0.65;
    /// A far hand whose region reads it at least this [px] behind its
    /// blocks takes the region's alone: the hand swung behind the body is
    /// partly hidden and its blocks read the body in front of it (walking
    /// skinFurniture frames 25-26: region 12.0 px, blocks 12.9-13.0 px,
    /// truth 11.8-11.9 px). 0.4 left walking hard's right hand at 4.6 cm.
    /// 0: off.
    double handFarRegionBehindPx = 0.6;
    /// A hand is far (the three rules of handFarRegionSidePx) only beyond
    /// handFarBeyondCm [cm] as well: the still person's hands at 2 m are
    /// 7-8 px blobs too, and still hard's right arm read 5.0 deg with them
    /// far; 200 left it so, 220 broke walking hard's left hand (docs/
    /// CHANGES.md "What changed" 44). 0: the blob's size alone.
    double handFarBeyondCm = 210.0;
    /// The arm's pixels' distances from the shoulder (findHandEnd) are
    /// taken at one disparity per square tile of handEndTilePx [px] holding
    /// at least handEndTileMinPx of them, the tile's skin matched as one
    /// region (handRegionCostCap), when that is nearer than the mean of its
    /// pixels' block disparities by at most handEndTileMaxGapPx [px]: the
    /// tracker's 15 px block reads a hand 8-10 px wide at the shirt's depth
    /// (still bareForearms: 20.7 px read 19.1), and the hand was no farther
    /// from the shoulder than its wrist (the point 2-5 cm out along the
    /// forearm). 6 px and 12 of 36 pixels as the still branch measured
    /// them; nearer only, as a tenth of the tiles read farther under noise
    /// and JPEG; at most 2.5 px: with no bound walking hard's right hand was
    /// lost for 35 frames (4.2 -> 6.0 cm), with 1.5 still bareForearms kept
    /// its point on the wrist (4.1 cm), 2.0 held it at 3.7 cm, 2.5 and 3.5
    /// at 3.5 cm. handEndTilePx 0: off.
    int handEndTilePx = 6;
    int handEndTileMinPx = 12;
    double handEndTileMaxGapPx = 2.5;
    /// A hand found at its forearm's end has its depth (refineHandDepth:
    /// the blocks' percentile and the region) measured also on the arm's
    /// pixels within handDepthBandCm [cm] of the farthest from the
    /// shoulder that lie in its window (at least handEndTileMinPx, their
    /// box at least handDepthBandMinSidePx [px] each side: a block and 2 px
    /// each side), and that is taken when nearer than the window's skin by
    /// at most handDepthBandMaxGapPx [px]: the window also holds the wrist
    /// and forearm behind the hand (still bareForearms: the window 20.0 px,
    /// the hand's pixels 20.8, its centroid 20.2 at the surface's 20.5).
    /// 7 cm: 6, 7 and 8 held still hard and bareForearms' arms with the
    /// gap at 1.0 (5 and 9 broke one); 11 px: 10 moved walking bareForearms' right hand
    /// 4.0 -> 4.1 cm, 12 lost still hard's arm (hor 5.3 deg); 0.65 px:
    /// with 1.0 crossing hard's left hand read 0.67 px nearer on its band
    /// in one frame (6.2 cm too near) and its median went 4.0 -> 4.4 cm,
    /// with 0.5 both still rows broke again (still bareForearms' arm at
    /// 0.65: hor 5.0 deg, at the bound). 1.2 px since handDepthBandWeight
    /// (0.8-2.0 held the same rows at seeds 1-3; 0.65 took the band in 8
    /// of 90 frames of seed 3's still bareForearms). handDepthBandCm 0: off.
    double handDepthBandCm = 7.0;
    int handDepthBandMinSidePx = 11;
    double handDepthBandMaxGapPx = 1.2;
    /// The band's depth, when taken, is weighed handDepthBandWeight
    /// against the window's skin (1: the band alone): the band is the
    /// hand's far end, its fingers (2-3.7 cm too near on a resting hand
    /// tilted towards the camera), the window holds the wrist behind it
    /// (2-3.6 cm too far), and a still hand's depth flipped between the two
    /// (still bareForearms at seed 3, arm hor 7.1 deg). 0.5-0.7 held still
    /// hard and bareForearms at seeds 1-3, 0.3 and 0.4 broke one.
    double handDepthBandWeight = 0.6;
    /// Bare forearms: skin joined to the hand and reaching more than this
    /// far [cm] (farthest minus nearest from the shoulder) is a forearm, and
    /// the hand is its last handEndBandCm [cm] away from the shoulder, which
    /// is shoulderOffsetXCm to the hand's side of the head's centre and
    /// shoulderBelowHeadCm below it. forearmMinExtentCm 0: off.
    double forearmMinExtentCm = 16.0;
    /// Skin joined to the hand that spans less than forearmMinExtentCm from
    /// the shoulder is a forearm still when it is at least this long [cm]
    /// in the image (its principal axis, 2nd to 98th percentile, at the
    /// hand's depth): a forearm lying across the body from a bent elbow
    /// (the still scene's resting right arm: 13-16 cm from the shoulder,
    /// 12-14 cm long in the image; a hand alone 2-10 cm), and its hand is
    /// its last handEndShortBandCm, as a foreshortened arm's (below; the
    /// 8 cm band took in the wrist). Only skin wholly below the shoulder's
    /// image row: a hand raised before the face or pointing is no arm
    /// across the body (with it, crossing motionBlur and realLens at seed 3
    /// lost their heads in 2-6 frames more, pointing hard's p95 went 18 ->
    /// 221 cm). 10-11 hold still hard at seeds 1-3, 13 does not. 0: off.
    double forearmMinSpanCm = 11.0;
    /// The long skin (forearmMinSpanCm) must cover at least this [cm2]
    /// too: without it typing skinFurniture's left hand (seed 1) was lost
    /// in 12 of 90 frames; 60 and 70 hold still hard at seeds 1-3.
    double forearmSpanMinAreaCm2 = 60.0;
    double handEndBandCm = 8.0;
    /// A far hand's (handFarRegionSidePx) end band [cm]: at 2.3-3.3 m a
    /// bare forearm's pixels spread in distance from the shoulder (their
    /// tiles' depth), and the last 8 cm took in the wrist: walking
    /// bareForearms' far hands read 3.4-4.2 cm too high (4.2/4.1 cm
    /// medians); 6 cm: 3.5/3.6, 4 cm: 3.3/3.2 but walking hard's left hand
    /// 4.1 (6: 3.7). 0: handEndBandCm for every hand.
    double handEndFarBandCm = 6.0;
    /// A far hand's (handFarRegionSidePx) arm whose end is too wide for a
    /// hand (handEndMaxWidthCm) is judged again on the skin within this
    /// depth [cm] of the blob (d^2 x cm / (f B), when narrower than the
    /// +-6 px that join an arm): at 2.6 m the +-6 px reach 2 m behind the
    /// hand, and a skin-coloured cabinet 3 px behind joined the hanging
    /// arm, whose end then read as furniture (walking hard's left hand
    /// left on its bare forearm, 10-15 cm too high). 0: off.
    double handEndArmDepthCm = 40.0;
    /// A nearer hand's arm (not far, as handEndArmDepthCm) whose end is too
    /// wide for a hand is judged again on the skin within this depth [cm]
    /// behind the blob (d^2 x cm / (f B); in front the +-6 px stay): the
    /// skin-coloured cabinet 40 cm behind the resting left hand of the
    /// standing scenes (3.6-4 px behind its blob at 1.8 m) joined its bare
    /// forearm, the end read as furniture and the hand stayed at its blob,
    /// 1.2-2.7 cm too deep (strokes, waving, pointing hard at seeds 2 and
    /// 3: left arm hor 5.2-6.6 deg). 15-20 cm hold, 25 cm lets the cabinet
    /// in again, 30 cm puts the hand on its edge. The front stays: a desk
    /// under the lighting drift in front of a typing hand took its end
    /// (typing hard) when the front band narrowed too. 0: off.
    double handEndNearArmDepthCm = 20.0;
    /// A forearm bent towards the camera spans less than forearmMinExtentCm
    /// from the shoulder (the resting left arm of the rendered scenes: 12-13
    /// cm); skin joined to the hand covering more than this [cm2] is still
    /// a forearm (a hand alone measured 29-69 cm2, a hand with its forearm
    /// 86-240), and the hand is then its last handEndShortBandCm [cm] from
    /// the shoulder (the foreshortened arm packs its distances into a shorter
    /// range). forearmMinAreaCm2 0: off.
    double forearmMinAreaCm2 = 100.0;
    double handEndShortBandCm = 3.0;
    /// A hand's end wider on average than this [cm] is furniture joined to the arm.
    double handEndMaxWidthCm = 12.0;
    /// The face is no part of an arm: skin inside the head's box less than
    /// this much nearer than the face [px] is left out of the arm whose end
    /// is the hand (a hand raised before the face is 2.5-3 px nearer at 2 m,
    /// within the arm's +-6 px). 0: off.
    double handFaceGapPx = 1.5;
    /// The end of an arm that reached the face (skin left out as the face)
    /// may be this wide [cm] instead of handEndMaxWidthCm: a palm raised
    /// before the face, seen flat, measured 12.9 cm (crossing
    /// bareForearms), where the desk joined to a typing hand under the
    /// lighting drift measures just over 12.
    double handEndBeforeFaceMaxWidthCm = 15.0;
    /// A forearm raised from its elbow (crossing: the hand rising before
    /// the face) has its elbow and its hand equally far from the shoulder,
    /// both in the end band (handEndBandCm), which is then wider than a
    /// hand: such a band spanning at least handEndRaisedMinSpanCm [cm] in
    /// height, its top above the shoulder, has its hand in its top
    /// handEndRaisedBandCm [cm] (crossing hard: read 15-25 cm down the
    /// forearm before), when that is no wider than a hand, within
    /// handEndRaisedMaxOffCm [cm] across of the tracked blob (a
    /// skin-coloured cabinet joined to a crossed arm has a top above the
    /// shoulder too: crossing skinFurniture, 23 cm off for 9 frames at 30)
    /// and not within minSeparationCm of the other hand (the crossed arms'
    /// skin joined). handEndRaisedBandCm 0: off.
    double handEndRaisedBandCm = 8.0;
    double handEndRaisedMinSpanCm = 20.0;
    double handEndRaisedMaxOffCm = 12.0;
    /// A tracked hand whose measured location moved faster than this
    /// [cm/s] since the last frame is rejected (occluded, then lost and
    /// located again): the tracking window holds another surface. The
    /// rendered scenes' hands move at most 230 cm/s (pointing, walking).
    /// 0: off.
    double handMaxSpeedCmS = 300.0;
    /// handMaxSpeedCmS also on a hand found again after a miss, over the
    /// distance and time since its last measurement: the occluded window
    /// is twice as large and held the other hand (walking realLens with
    /// 6 px hands: the left hand, hidden behind the hip, was tracked onto
    /// the right one 50 cm away two frames after its last measurement).
    bool handMaxSpeedAfterMiss = true;
    /// For a far hand (handFarRegionSidePx; for every hand it broke
    /// crossing and strokes hard) handMaxSpeedCmS measures the move in depth less the depth that
    /// handSpeedDepthSlackPx [px] of disparity spans at the hand (a far
    /// hand's depth scatters from frame to frame, its image position does
    /// not): walking noise's left hand at 3 m moved 14 cm in a frame and
    /// was measured to move 21 cm, 20 in depth, over the 20 cm bound; the
    /// miss let the occluded window take the right hand's arm (hands
    /// swapped for 3200 ms). 0.3 px is 0.8 cm at 1.5 m, 7.5 cm at 3 m.
    double handSpeedDepthSlackPx = 0.3;
    /// A track refused as another surface (by the large-surface rule or
    /// handMaxSpeedCmS) is tracked again with this window margin [cm]
    /// around the prediction (instead of handTrackWinXCm), and kept when it
    /// passes every rule: the large window's fullest disparity bin was that
    /// surface (a skin-coloured cabinet's alias), the hand may still be
    /// where it was predicted. 0: off.
    double handRetrackWinCm = 3.0;
    /// The hands' skin bounds follow the face: the seed's box moved by the
    /// located face's mean chromaticity's offset from the seed's centre, at
    /// most handSkinMaxShift in nr and handSkinMaxShiftNg in ng (0-255
    /// units). A change of the light's colour temperature moves skin along
    /// nr (red against blue) and barely in ng: under lightingChanges the
    /// face's mean nr swings 93-105 and its ng 76.1-76.8, and the grey desk
    /// (nr = ng = 83.3, just below the fixed box's nr 85) is carried into
    /// the box's nr range while the light is warm: typing's hands were
    /// located on it and kept (seeds 2 and 3: hands 31-43 cm off); with the
    /// option typing lightingChanges holds every promise at seeds 1-5. JPEG's
    /// chroma blur moves the face's ng by +0.8 (nr by -0.1), and a box moved
    /// 1 in ng lost the resting left hand (waving jpeg 100 % -> 0 %), hence
    /// handSkinMaxShiftNg 0. It was off (docs/CHANGES.md "What changed" 58
    /// and 89): the hard room's hands under JPEG and motion blur lose their
    /// blended edge pixels that the warm light lifted into the fixed box.
    /// On, the warm desk, its noise half inside the fixed box, stays out of
    /// the typing hands in the hard room (seeds 5, 7 and 9 hold, hands
    /// 13-31 cm off without); with the moved box for every hand crossing
    /// hard broke at seeds 4, 5 and 7 and strokes hard at 5 and 6 (the box
    /// cut those hands' own edges), so a tracked hand keeps it only beside
    /// a surface it cuts (handSkinCutPct), and it is on (change 91). The box moves
    /// down (a cool light) at most handSkinMaxShiftDown: moved down it takes
    /// in the grey the light cooled (walking hard's far right hand 3.8 ->
    /// 5.6 cm at seed 3, strokes hard's right hand 3.6 -> 4.1 cm).
    bool handSkinFromFace = true;
    double handSkinMaxShift = 8.0;
    double handSkinMaxShiftNg = 0.0;
    double handSkinMaxShiftDown = 0.0;
    /// A face beyond this distance [cm] leaves its hands the seed's box
    /// (its few-pixel hands are mostly edge blended with the shirt, which a
    /// moved box loses; no desk lies under them). 0: any face moves it.
    double handSkinFaceMaxCm = 210.0;
    /// A tracked hand keeps the moved box only while it cuts a surface at
    /// the hand's depth beside it: in a handSkinCutWindowCm square around
    /// the hand, of the pixels within handSkinCutDepthCm [cm] of its
    /// depth, those the seed's box takes and the moved box does not are at
    /// least handSkinCutPct % of those the moved box takes (typing's warm
    /// desk: 30-60 %); otherwise the hand is tracked with the seed's box
    /// (what the moved box cut there was the hand's own edge, blended with
    /// the shirt: crossing's and strokes' hands, 5-15 %). A lost hand is
    /// searched for with the moved box. 0: every hand takes the moved box.
    double handSkinCutPct = 15.0;
    double handSkinCutWindowCm = 20.0;
    double handSkinCutDepthCm = 10.0;
    /// A hand keeps the face's skin colour: a hand candidate (located, or
    /// tracked) with fewer than handFaceColourMinPct % of a hand's area
    /// [px, at its depth] of skin pixels within handFaceColourRadius (nr,
    /// ng, 0-255 units) of the face's mean chromaticity measured in the
    /// same frame is refused: it is a surface the light carried into the
    /// fixed skin box, not skin. Under lightingChanges' warm phase the grey
    /// desk (nr = ng = 83.3 under white light, nr 86-88 and ng 83 warm,
    /// 14-16 from the face's 99-102 / 76-77) enters the box, and typing's
    /// hands were located on a desk piece and tracked there (seeds 2 and
    /// 3: 31-43 cm off). The box itself stays fixed (handSkinFromFace
    /// off): the hard room's hands keep their blended edge pixels, and
    /// only a candidate without any face-coloured core is refused. 0: off.
    double handFaceColourMinPct = 10.0;
    double handFaceColourRadius = 7.0;
    /// A located hand is the arm's end: of the candidates a hand's
    /// localisation accepted, one whose blob overlaps another's in the
    /// image while lying nearer the shoulder is that one's bare forearm
    /// (the layer searched behind a hand holds it) and does not win, though
    /// nearer the first-time reference beside the body (typing hard: the
    /// left hand located on its forearm 20 cm behind it, where findHandEnd
    /// could not move it: the lit desk joined the arm's end; left hand
    /// 18.1 -> 3.5 cm).
    bool handLocateArmEnd = true;
    /// ... only for two candidates at most this far apart in 3D [cm]: a
    /// forearm and its hand (26 + 19 cm) are one arm, a skin-coloured
    /// surface 64 cm behind the hand, the same blob in the image, is not
    /// (waving jpeg, scene seed 4: the raised right hand located on it, d
    /// 14.2 px against the hand's 19.0, and tracked at that depth onto the
    /// background below: right hand 29.5 cm median). 0: any distance.
    double handArmEndMaxApartCm = 45.0;
    double shoulderOffsetXCm = 18.0;
    double shoulderBelowHeadCm = 28.0;

    // tracking window margins around the object (TL_*_TRACKWIN_X/Y)
    double headTrackWinXCm = 15.0, headTrackWinYCm = 10.0;
    double handTrackWinXCm = 20.0, handTrackWinYCm = 20.0;

    // morphology (TL_*_ER_COEFF, TL_*_DIL_COEFF) [px]
    int headErodeCoeff = 2, headDilateCoeff = 6;
    int handErodeCoeff = 2, handDilateCoeff = 4;

    // localisation (TL_HL_LOCATE_*). The seed's TL_HL_LOCATE_HEAD_HEIGHT was
    // 150 image rows from the top; in the world frame: a head is at least
    // this high above the floor (a seated adult's head is at 115-130 cm).
    double headMinHeightCm = 100.0;
    /// A head is at most this far from the camera (depth Z) [cm]: beyond it
    /// a skin-coloured blob is on the far wall (a JPEG poster at 450 cm
    /// passed every other rule); the walking person's head reaches 310 cm.
    double headMaxDistanceCm = 400.0;
    /// A tracked head is checked for a torso below it this often [ms]
    /// (0: never); failing, it is a miss (occluded, then located again).
    double headRecheckMs = 1000.0;
    /// A tracked head (tracked last frame) failing the torso recheck within
    /// this disparity [px] of last frame is rechecked once more the next
    /// frame before it is refused: walking jpeg's head at 2.6 m, placed
    /// 3 cm off its truth, moved 0.53 px nearer and failed it once. 0: off.
    double headRecheckGraceDispPx = 0.6;
    double locateHeadDispPx = 4.0, locateHeadFillPct = 80.0;
    /// The head's tlObject::locateSurfaceBandPx (trackLib's locate judges a
    /// blob measured off its histogram peak again on the peak's own pixels;
    /// the hands take trackLib's locate.surface_band). 0: off, the default:
    /// the far face 0.8 px before the skin-coloured cabinet was located on
    /// its own pixels where trackLib refused it, and then lost in 6 more of
    /// test_module's FarHeadBeforeSkinColouredCabinet frames (47 -> 41).
    double headLocateSurfaceBandPx = 0.0;
    double locateTorsoDispPx = 4.0;
    /// The torso's fill: the share of the chest's (upper half of the torso
    /// window) valid-disparity pixels within locateTorsoDispPx of the head's.
    /// The seed's 70 % counted every pixel; a true chest measures 67-92 %
    /// of its valid pixels on the rendered scenes (realLens, tilt included),
    /// where the whole window's share of all pixels was 27-43 % (docs/HMLIB.md).
    double locateTorsoFillPct = 50.0;
    /// The torso's disparity is matched over the head's +- this [px] only.
    double torsoSearchDispPx = 8.0;
    /// A chest with fewer valid-disparity pixels than this share [%] is not judged a torso.
    double torsoMinValidPct = 25.0;
    /// A chest more than this share [%] skin-coloured is no torso (0: off):
    /// a clothed chest is 0-41 % skin (bare forearms crossed before it), the
    /// skin-coloured cabinet below a candidate on it 42-92 %.
    double torsoMaxSkinPct = 50.0;
    double locateHandDispPx = 4.0, locateHandFillPct = 60.0;
    /// Head size ratio bounds: blob height / width in the image.
    double headMinRatio = 0.8, headMaxRatio = 2.0;
    /// The head's shape (size and ratio) is measured on its skin from
    /// this depth [cm] behind the candidate, converted to disparity at the
    /// candidate's own (d^2 * cm / (focal * baseline) [px]; at least
    /// headShapeMinDispPx, at most locateHeadDispPx), to locateHeadDispPx
    /// in front of it. At 3 m the +- 4 px plane spans 225-450 cm and took in
    /// a skin-coloured cabinet 25 cm behind the face (walking
    /// skinFurniture: the face 29-41 cm wide, refused); 20 cm is 0.8 px
    /// there and 2 px at 2 m (10 cm let a bare forearm's piece pass as the
    /// covered head in pointing bareForearms). In front the plane stays
    /// wide: a hand covering the face lends the face's pixels beside it
    /// its disparity (crossing realLens). 0: locateHeadDispPx both ways.
    double headShapeDepthCm = 20.0;
    /// The far side's least width [px], so that it never narrows to nothing
    /// (not reached in the rendered rooms: 20 cm is 0.75 px at 310 cm, the
    /// walking person's farthest).
    double headShapeMinDispPx = 0.5;
    /// The head's size and ratio (and the hand size rule below) are
    /// measured on the candidate's own skin: its connected part of the
    /// disparity plane, gaps up to this [px] closed (the eyes, speckle).
    /// Skin-coloured furniture beside the face at its depth is left out
    /// (typing skinFurniture: head 68 -> 90 of 90 frames). 0: only touching
    /// pixels join; negative: all skin of the plane in the window counts.
    int extentGapPx = 4;
    /// The seed's hand size rule, on a hand found in front of a rejected
    /// face: its skin at its depth (+- handExtentDispPx [px], full-range
    /// disparity), the part joined to it, is at most handMaxExtentCm [cm]
    /// each way (strokes: the hand before the face measures 4-9 cm; the desk's slice
    /// under the lighting drift 38-61 cm wide). 0: off.
    double handMaxExtentCm = 30.0;
    double handExtentDispPx = 2.0;
    /// A skin-coloured region at one depth whose extent is larger than
    /// furnitureMinAreaCm2 [cm^2] or longer than furnitureMinSideCm [cm] is
    /// furniture (a door, a cabinet): three heads' 15 x 20 cm, more than a
    /// face with the neck or a bare forearm's bounding box (25 x 25 cm);
    /// longer than a forearm with its hand (36 cm) or a face with its neck,
    /// shorter than the door seen at the image's edge under shading (11 x
    /// 71 cm measured). It is never a hand, and hands are searched past it.
    double furnitureMinAreaCm2 = 900.0;
    double furnitureMinSideCm = 60.0;
    /// A hand candidate is furniture too when its own skin at its depth
    /// (+- 2 px, full-range disparity; the part joined to it, gaps up to
    /// this [px] closed) stands taller than furnitureMinSideCm: the located
    /// blob's extent misses an upright surface whose matched strip is
    /// narrower than the blob (the door at the image's edge in strokes hard:
    /// 5 x 93 cm of skin at its depth, a 10 x 19 cm blob). Height only: a
    /// desk's skin at one depth is a wide band the hands rest on (typing
    /// under the lighting drift, 68-109 cm wide). 0: touching pixels only
    /// (1 and 2 judge the same candidates of the rendered scenes; 4, the
    /// extentGapPx, joins sparse skin around a true hand under noise into
    /// regions up to 66 cm tall); negative: off.
    int furnitureSkinGapPx = 0;
    /// How long a hand's search remembers the furniture it found [ms]; 0:
    /// never. A lost hand is searched for every frame, and each search found
    /// the same cabinet again before searching past it (a fifth of the
    /// search's time); remembered, its extent at its depth is left out of
    /// the first search already (a hand in front of it keeps its pixels).
    /// Forgotten after this long, so moved furniture is found afresh.
    double furnitureMemoryMs = 1000.0;
    /// A hand candidate rejected as the face is searched past in front of
    /// it: the same window, the face's extent at its depth (+- 2 px) left
    /// out, peaks between 2 px and locateHandDispPx nearer than the face; a
    /// candidate found there must be at least this much nearer than the
    /// face [px] (negative: no such search). A hand held in front of the
    /// torso, whose stereo is half the shirt's, has too few pixels at its
    /// own disparity to be a blob; within locateHandDispPx of the face its
    /// plane takes the face, the fuller blob, and the hand is never found
    /// (strokes: the right hand, 32 cm in front of the face, found only once
    /// the first stroke had begun). What the search found at the face's
    /// depth was skin beside the face (walking: the neck, the door); within
    /// 1 px of it, the shirt's plane the hand's blob straddles (strokes
    /// jpeg: the hand located 0.8 px in front of the face at the striped
    /// sleeve's disparity, 19.2 px for 21.8, tracked there and lost
    /// mid-stroke; refused, it is located two frames later at 21.4 px).
    double handPastFaceMinGapPx = 1.0;
    /// A hand candidate rejected as the face is also searched past at the
    /// same depths, the face's extent at its depth (+- 2 px) left out: a
    /// far person's hands hang at the face's depth, where the face, the
    /// fuller blob, takes their plane (walking beigeShirt at seed 9: both
    /// hands 49-51 cm off, a 2533 ms swap; 1.9 and 2.4 cm with it). Off by
    /// default: it also finds skin-coloured furniture beside the body
    /// (walking skinFurniture at seed 1: the right arm 5.1 deg), and over
    /// seeds 1-5 it holds 427 rows to 426 but breaks 53 promises to 51.
    bool handBesideFace = false;
    /// A tracked hand's shape change (tlObject::shapeChange, the agitation
    /// hlObject integrates) is the change of its skin's area (the colour
    /// mask; the far hands' disparities swing) in a window two hands wide
    /// and high, in cm2,
    /// less what its outline moving handShapeOutlinePx [px] all round gives
    /// a blob of that many pixels, against its last tracked frame within
    /// handShapeMaxGapMs [ms]. trackLib's own measure is the fill of the
    /// hand's box, which a near hand fills whole whatever its shape (typing:
    /// 100 % every frame, no agitation), and a far hand's 6 x 6 px blob
    /// changes by a third when its outline moves half a pixel (walking:
    /// agitation 12-24 of 100 with no change of shape).
    bool handShapeFromSkin = true;
    double handShapeOutlinePx = 0.35;
    double handShapeMaxGapMs = 150.0;
    /// The gap above judged on the candidate's own skin (refineHandDepth's
    /// depth: the 7 px blocks' near percentile, the region's when nearer)
    /// when that lies at most this much [px] in front of its blob (0: the
    /// blob's alone). The blob's 15 px block on a hand 8-10 px wide holds
    /// the shirt beside it: strokes and waving jpeg at seed 3, the resting
    /// left hand 1.4 px in front of the face, its blob 0.68 px, its skin
    /// 1.8 px (never found). A skin far nearer than its blob says the blob
    /// lies on the shirt's plane, not the hand's (strokes jpeg at seed 1:
    /// 3.7 px; the blob taken, the hand was tracked on the sleeve and lost).
    /// A blob inside the face rule's box keeps the blob's gate: it is the
    /// face's own skin (walking skinFurniture, seed 2: the far face in front
    /// of the far person's shoulders, judged on its skin, was taken for
    /// furniture and left out; the right hand was then located 32 cm off).
    double handPastFaceSkinMaxGapPx = 2.0;
    /// The neck is the face's: a hand candidate whose blob is under
    /// handNeckMaxSidePx [px] each way, under the face rule's box (within
    /// its width, down to handNeckCm [cm] below it) and less than
    /// handNeckFrontPx [px] nearer than the head's blob is refused as the
    /// face (and searched past in front of it). Under motion blur the
    /// walking person's neck, 13-16 cm below the head's centre, is a 6-7 px
    /// skin blob of its own at the face's disparity (-0.6 to +0.7 px),
    /// admitted since hands are located down to 6 px, and was located as
    /// the far right hand in 7 of 120 frames (69 cm off, the arm's
    /// horizontal angle 13-150 degrees off). The hands crossing in front of
    /// the neck are 1.2-2.9 px nearer than the face. Blobs of 8 px and more
    /// under the head are the crossed hands when the head was taken on them
    /// (crossing bareForearms: the right hand 85 -> 78 % of the frames with
    /// the rule on every size). 0: off.
    double handNeckCm = 10.0;
    double handNeckFrontPx = 1.0;
    double handNeckMaxSidePx = 8.0;
    /// A far person's shoulders and neck are not a hand: with the head
    /// beyond handFarBeyondCm, a hand candidate less than
    /// handFarMinBelowHeadCm [cm] below the head's centre and less than
    /// handNeckFrontPx nearer than the head's blob is refused as the face
    /// (and searched past in front of it). At 2.2-3.3 m the shoulders, the
    /// neck and skin-coloured pieces beside the face separate into
    /// hand-sized blobs at the head's disparity (-1.2 to +0.2 px): in the 13
    /// walking runs 9 hands were located 9-28 cm below the head's centre,
    /// each 57-88 cm off (walking hard: the right hand on its shoulder in
    /// frames 33-35 and 86-88); every correct first location lay 55-80 cm
    /// below it. The hands crossing before the face (crossing, 2 m) are
    /// nearer than handFarBeyondCm. 0: off.
    double handFarMinBelowHeadCm = 40.0;

    // tracking (TL_HL_TRACK_*)
    double trackHeadDispPx = 2.0, trackHeadFillPct = 50.0;
    double trackHandDispPx = 2.0, trackHandFillPct = 30.0;
    /// The head's apparent area cannot change by more than this between frames [%].
    double headMaxShapeChangePct = 50.0;
    /// A tracked head's blob may grow back to its whole size (last seen with
    /// a fill of locateHeadFillPct) plus headMaxShapeChangePct however
    /// much it grew since the last frame: a face reappearing from behind a
    /// hand (false: every change is compared with the last frame's area).
    bool headRegrowWhole = true;
    /// A tracked head's blob may also grow by more than
    /// headMaxShapeChangePct while its area stays within this share of the
    /// head's box (headWidthCm x headHeightCm at its disparity): a head
    /// located on a blob smaller than its face grows back in its first
    /// tracked frames (walking noise at seed 4: refused twice as its size
    /// changed; 0: off).
    double headRegrowBoxShare = 1.0;
    /// A head missed while a tracked hand covers it stays occluded (tracked
    /// at its last place) for up to this long since it was last seen [ms]
    /// instead of being lost (0: off). A hand crossing the face hides it for
    /// about 0.5 s in the crossing scenario.
    double headOcclusionHoldMs = 1500.0;
    /// While a tracked hand covers the head, its tracked blob needs this
    /// fill [%] instead of trackHeadFillPct (0: no change): the face's part
    /// beside the hand, 59-70 % of the head in view, filled 42-50 % of the
    /// head's box (crossing noise, realLens, tilt: the block matcher gives
    /// the face's pixels along the hand's edge the hand's disparity).
    double trackCoveredHeadFillPct = 40.0;
    /// A covered head missed in its window (or jumped onto the covering
    /// arm) is tracked again with this window margin [cm] around its last
    /// place instead of headTrackWinXCm (negative: off).
    double headCoveredWinCm = 0.0;
    /// A covered head's track that moved farther than this [cm, at the
    /// head's depth] in the image in one frame is a miss (held covered),
    /// whatever its shape: the covering arm (0: off).
    double headCoveredMaxJumpCm = 20.0;
    /// The same bound [cm] for a head missed in the last frame (occluded),
    /// covered or not: its track searches the doubled window, which reaches
    /// the resting forearms below the face (0: off).
    double headMissedMaxJumpCm = 20.0;
    /// A hand measured up to this much [cm] below the head's box grown by
    /// half a hand still covers the head (0: the box alone).
    double headCoverBelowCm = 3.0;
    /// A head missed with no tracked hand before it is covered all the same
    /// when its box at its last place holds at least this share [%] of skin
    /// headCoverNearerPx nearer than the head (what is before the face): the
    /// hand before the face is often lost there. A held covered head is
    /// reported found (headCoveredReportOk) while its box holds this share
    /// of skin at the head's depth (+- its tracked range: the face beside
    /// the hand). 0: off, both.
    double headCoverSkinPct = 10.0;
    /// How much nearer than the head [px] skin in its box must lie to cover
    /// it (headCoverSkinPct).
    double headCoverNearerPx = 1.5;
    /// The skin in a missed head's box covers it (headCoverSkinPct) only
    /// while the head lies within this distance [cm] of the rig; beyond it
    /// the far head's own rules (headFarBeyondCm) keep or lose it. A far
    /// track that slid onto the skin-coloured cabinet behind the face sees
    /// the true face as skin nearer than itself (walking hard at seed 4,
    /// frames 91-102: the track at 12.2 px, the face at 13.9, 43-67 % of the
    /// box nearer) and was held there instead of lost and located again
    /// (head found 117 -> 106 of 120). 0: any distance.
    double headCoverSkinMaxCm = 250.0;
    /// A head held covered (headOcclusionHoldMs) is reported at its last
    /// place, as found, while its box there still holds headCoverSkinPct of
    /// skin at its depth: the head barely moves while a hand passes before
    /// it (false: reported occluded).
    bool headCoveredReportOk = true;
    /// A hand tracked onto the face it passes in front of is tracked again
    /// with a window margin of handOverFaceWinCm [cm] (instead of
    /// handTrackWinXCm) around its prediction when its last disparity is at
    /// least handOverFaceMinGapPx [px] nearer than the head's (0: off).
    double handOverFaceWinCm = 3.0;
    double handOverFaceMinGapPx = 2.5;
    /// A lost hand is searched for on the other side of the head while the
    /// other hand is tracked more than this far [cm] on its own side (the
    /// hands are crossed); 0: always on its own side.
    double handCrossedCm = 5.0;
    /// Two objects closer than this are one: the later one is occluded [cm].
    double minSeparationCm = 10.0;
    /// A hand's track that lands where the other hand's search found a
    /// candidate the frame before (refused then as on this hand), within
    /// minSeparationCm in the image, farther than handJumpOntoOtherCm [cm]
    /// from its own prediction, jumped onto the other hand: a miss, not
    /// tracked again near its last place (0: off). Where the crossing hands
    /// meet before the face the tracking window holds both, and the other
    /// hand's blob wins it (crossing tilt, seed 2: the left hand seen 9.9 cm
    /// from the right hand's track, the right hand's track 14.5 cm off its
    /// prediction onto it next frame, 3 cm from where it was seen; the left
    /// hand's search then took the right hand: a 3933 ms swap). A tracked
    /// hand's result lies up to 44 cm off its prediction on seed 1's rows
    /// (strokes: a stroke's start), so the jump alone says nothing.
    double handJumpOntoOtherCm = 10.0;
    /// A hand being located is refused as on the other hand only where the
    /// other hand was measured in its latest frame (false: wherever it is
    /// present, occluded too). An occluded hand's place is where it was
    /// last seen, which this hand may have taken since (crossing
    /// skinFurniture, seed 2: the right hand's jump onto the left one
    /// refused, the left hand found there 7 cm from the right one's last
    /// place and refused as on it; the right hand's occluded track took it
    /// next frame: a 3933 ms swap). The tracking rule already compares only
    /// with a measured hand.
    bool handLocateBesideMeasuredOnly = true;
    /// A located hand whose end (its measured point) lies within
    /// minSeparationCm of the other hand's measured point is refused: its
    /// blob was the other hand's forearm (false: judged on the blob alone).
    bool handLocateEndOffOther = true;
    /// A tracked hand whose blob lies within minSeparationCm of the other
    /// hand's blob (across the image) is refused as on the other hand,
    /// except when its end (its measured point) and the other hand's lie
    /// crossed, each more than this [cm] on the other hand's side of the
    /// head's centre (0: refused on the blobs alone). Crossed before the
    /// body the forearms pass each other, and with bare forearms the
    /// tracked blobs may lie there while the ends found are the hands
    /// (crossing hard, seed 5: the right hand's blob 30 px from its end,
    /// the left hand's track refused on it and lost: a 600 ms swap).
    double handOnOtherCrossedCm = 5.0;
    /// A located hand whose blob lies within this [cm] of its skin's far
    /// end (the arm lead's, findHandEnd reading the skin from the label's
    /// own shoulder), its end moved more than handArmLeadCm from it, is
    /// judged by the lead from the blob: refused when that leads
    /// handArmLeadCm across towards the other hand's shoulder, as
    /// handArmLeadCm's rule (crossing hard, seed 3: the right label's
    /// search took the crossed left hand, ended where its forearm crosses
    /// the right one, its lead from there running back to the blob). 0: off.
    double handBlobAtFarEndCm = 5.0;
    /// A located hand lying between the shoulders (or up to 5 cm beyond
    /// either) whose arm's skin leads at least handArmLeadCm [cm] across
    /// the image (along the world's X) towards the other hand's shoulder
    /// is refused: a forearm comes from its own shoulder, and the hands
    /// crossed before the body are told apart by where their forearms lead
    /// (crossing hard, seed 2: the right hand's search took the crossed
    /// left hand, its arm leading 20 cm towards the left shoulder). 0: off.
    double handArmLeadCm = 10.0;
};

/// Fills `object` with the module's size, filters and thresholds for `type`
/// (TL_HL_HEAD, TL_HL_R_HAND, TL_HL_L_HAND; other types are left alone).
/// `params` NULL: the defaults.
void hlModuleObjectDefaults(const hlModuleParams *params, tlObjectType type, tlObject *object);

/// The module registered with one tracker for TL_HL_HEAD, TL_HL_R_HAND and
/// TL_HL_L_HAND while it lives (RAII: the destructor restores the standard
/// routines). Its locate/track expect the hlHuman as objectParam (what
/// hlTrackLibBackend passes). `tracker` is not owned and must outlive it.
class hlModule {
public:
    explicit hlModule(tlTracker *tracker, const hlModuleParams &params = {});
    ~hlModule();
    hlModule(const hlModule &) = delete;
    hlModule &operator=(const hlModule &) = delete;

    /// 0 when registered, else the negative tlError of tlRegisterModule.
    int status() const { return status_; }
    const hlModuleParams &params() const;

    /// Receives one line per hand decision (docs/HMLIB.md, "Tracing the
    /// hands"): each candidate a locate search found and the rule that
    /// refused it, each tracked frame a rule turned into a miss. Empty (the
    /// default): nothing is formatted.
    using Trace = std::function<void(const std::string &line)>;
    void setTrace(Trace trace);

    struct State; ///< scratch masks and counters (src/module_internal.h)

private:
    tlTracker *tracker_;
    std::unique_ptr<State> state_;
    int status_ = 0;
};

#endif // HMLIB_HLMODULE_H
