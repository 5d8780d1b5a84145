// test_module.cpp - hlModule with trackLib end to end on rendered scenes: head, hands and pose against exact truth.
#include <hmlib/hlHuman.h>
#include <hmlib/hlModule.h>
#include "module_internal.h"

#include <scene/scene.h>
#include <tracklib/tlOpenCV.h>
#include <tracklib/trackLib.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {

double median(std::vector<double> values)
{
    if (values.empty())
        return 1e9;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

// The largest of `errors` (1e9 when empty: nothing measured is no pass).
double worst(const std::vector<double> &errors)
{
    return errors.empty() ? 1e9 : *std::max_element(errors.begin(), errors.end());
}

// How many of `errors` are under `boundCm`.
long countWithin(const std::vector<double> &errors, double boundCm)
{
    return static_cast<long>(std::count_if(errors.begin(), errors.end(), [&](double e) { return e < boundCm; }));
}

// Errors of one run: 3D distance of each tracked part's measured location
// to the truth [cm], and of the pose parameters [deg].
struct RunErrors {
    std::vector<double> head, rightHand, leftHand, angles;
    int frames = 0, headOk = 0, rightOk = 0, leftOk = 0, swaps = 0, wrongLabels = 0;
    std::vector<hlMotionEvent> events;
    hlMotion rightInProgress;
    Eigen::Vector3d headBias = Eigen::Vector3d::Zero(), handBias = Eigen::Vector3d::Zero();
    double handAgitation = 0.0; // hlActivity's at the end, 0-100
};

RunErrors runScene(const hot::scene::SceneOptions &options, const hlModuleParams &params = {},
                   hlModule::Trace trace = {}, const tlParams *trackerParams = nullptr)
{
    hot::scene::SceneRenderer renderer(options);
    const auto &rig = renderer.calibration();
    tlCalib calib;
    tlCalibRectifiedPair(&calib, rig.width, rig.height, rig.rectFocalPx, rig.rectBaselineCm,
                         rig.cameraHeightCm, rig.cameraTiltDeg);
    std::unique_ptr<tlTracker, decltype(&tlTrackerDestroy)> tracker(tlTrackerCreate(trackerParams), tlTrackerDestroy);
    EXPECT_EQ(tlTrackerSetCalib(tracker.get(), &calib), 0);
    hlModule module(tracker.get(), params);
    EXPECT_EQ(module.status(), 0);
    module.setTrace(std::move(trace));
    hlTrackLibBackend backend(tracker.get(), &module.params());
    hlHuman human(backend);

    RunErrors errors;
    for (int i = 0; i < renderer.frameCount(); ++i) {
        hot::scene::Frame frame = renderer.render(i);
        tlImage left = tlImageView(frame.left), right = tlImageView(frame.right);
        EXPECT_EQ(tlTrackerSetImages(tracker.get(), &left, &right, frame.tMs), 0);
        EXPECT_EQ(human.update(frame.tMs), 0) << tlTrackerError(tracker.get());
        ++errors.frames;
        for (const auto &event : human.events())
            errors.events.push_back(event);
        const auto &truth = frame.truth;
        auto measure = [&](const hlObject &object, const hot::scene::ObjectTruth &part,
                           std::vector<double> &out, int &okCount) {
            if (object.status() != hlStatus::Ok)
                return;
            ++okCount;
            out.push_back((hlWorld(object.trackLocation()) - part.world).norm());
            (&part == &truth.head ? errors.headBias : errors.handBias) += hlWorld(object.trackLocation()) - part.world;
        };
        measure(human.head(), truth.head, errors.head, errors.headOk);
        measure(human.rightHand(), truth.rightHand, errors.rightHand, errors.rightOk);
        measure(human.leftHand(), truth.leftHand, errors.leftHand, errors.leftOk);
        // A label is wrong when the hand is nearer the other hand's truth.
        if (human.rightHand().status() == hlStatus::Ok) {
            const Eigen::Vector3d at = hlWorld(human.rightHand().trackLocation());
            if ((at - truth.leftHand.world).norm() < (at - truth.rightHand.world).norm())
                ++errors.wrongLabels;
        }
        if (human.status() == hlStatus::Ok) {
            const Eigen::Vector3d head = hlWorld(human.head().trackLocation());
            const hlArmPose r = hlPose::armPose(head, hlWorld(human.rightHand().trackLocation()), -1);
            const hlArmPose l = hlPose::armPose(head, hlWorld(human.leftHand().trackLocation()), +1);
            const hlArmPose rt = hlPose::armPose(truth.head.world, truth.rightHand.world, -1);
            const hlArmPose lt = hlPose::armPose(truth.head.world, truth.leftHand.world, +1);
            for (double e : {r.vertAngle - rt.vertAngle, r.horAngle - rt.horAngle,
                             l.vertAngle - lt.vertAngle, l.horAngle - lt.horAngle})
                errors.angles.push_back(std::abs(hlWrapDeg(e)));
        }
    }
    errors.swaps = human.handSwaps();
    errors.handAgitation = human.activity().handAgitation();
    errors.rightInProgress = human.rightHand().currentMotion();
    return errors;
}

void report(const char *name, const RunErrors &e)
{
    std::printf("%s: frames %d ok head %d right %d left %d | median head %.2f right %.2f left %.2f cm | "
                "angles %.2f deg | swaps %d wrong labels %d | events %zu\n",
                name, e.frames, e.headOk, e.rightOk, e.leftOk, median(e.head), median(e.rightHand),
                median(e.leftHand), median(e.angles), e.swaps, e.wrongLabels, e.events.size());
    const Eigen::Vector3d hb = e.headBias / std::max(1, e.headOk), nb = e.handBias / std::max(1, e.rightOk + e.leftOk);
    std::printf("  head bias %.1f %.1f %.1f  hand bias %.1f %.1f %.1f\n", hb.x(), hb.y(), hb.z(), nb.x(), nb.y(), nb.z());
}

} // namespace

// A person standing still, hands resting beside the belly (320x240, the
// scene's default, 3 s). The head is located in the first frame and
// tracked to within 3 cm of its centroid (the bound; the face's
// offset from the centroid is corrected by hlModuleParams). The resting
// hands lie against the shirt: at 320x240 a hand is 8-10 px, smaller than
// the 15 px stereo block, whose disparity is the shirt's behind it (10-13 cm
// too deep); the module re-measures them on their own skin pixels with a
// 7 px block (hlModuleParams::handBlockPx), and they are within the 4 cm
// of the end-to-end promise (measured 2.8 and 1.1 cm).
TEST(hlModule, StillPerson)
{
    hot::scene::SceneOptions options;
    options.scenario = "still";
    options.seconds = 3;
    const RunErrors e = runScene(options);
    report("still", e);
    EXPECT_EQ(e.headOk, e.frames);
    EXPECT_LT(median(e.head), 3.0);
    EXPECT_GT(e.rightOk, e.frames * 9 / 10);
    EXPECT_GT(e.leftOk, e.frames * 9 / 10);
    EXPECT_LT(median(e.rightHand), 4.0);
    EXPECT_LT(median(e.leftHand), 4.0);
    EXPECT_EQ(e.wrongLabels, 0);
}

// The same person seen by a rig pitched 5 degrees down: the face appears
// higher in the image, at 19 px of disparity (its centroid at 18.4). While
// the block matcher's sub-pixel step was a parabola on SAD costs, which
// crowds disparities towards whole pixels, the head read 2.4 cm too near
// here; with the equiangular fit the module's defaults hold the
// end-to-end promise's 2 cm median (measured 1.05 cm, 0.62 since the depth
// offset is fitted over three scene seeds, HeadDepthOverSceneSeeds), and
// the head is 1.0 cm too near on average (0.5 since; 2.3 cm with the
// parabola).
TEST(hlModule, StillPersonTiltedRig)
{
    hot::scene::SceneOptions options;
    options.scenario = "still";
    options.seconds = 3;
    options.tiltDeg = 5.0;
    const RunErrors e = runScene(options);
    report("still, tilt 5 deg", e);
    EXPECT_EQ(e.headOk, e.frames);
    EXPECT_LT(median(e.head), 2.0);
    EXPECT_LT(std::abs(e.headBias.z() / std::max(1, e.headOk)), 1.5);
}

// The face-to-centroid depth offset over the scene seeds. The seed changes
// the textures only, yet the face's median disparity depends on its
// texture: the standing person's face at 2 m reads 0.25-0.50 px in front of
// the centroid over seeds 1-3 (seed 1's still person, which set the offset
// at 3.5 cm, 0.31 px: the low end), and with 3.5 cm the heads of seed 3 were
// 2.0 cm too near (strokes jpeg and tilt). Standing still and standing
// with the hand raised, clean, JPEG and tilted, seeds 1-3 (18 runs of 0.6
// s, the head found in all frames but at most one): the head's depth bias
// averages within 0.6 cm of 0 (measured -0.37 cm; -0.86 with 3.5), and no
// run's median reaches 1.9 cm (measured at most 1.80, still JPEG seed 2,
// whose depth bias is +1.6; with 3.5 strokes JPEG and tilt seed 3 were
// 2.01 and 2.04 cm).
TEST(hlModule, HeadDepthOverSceneSeeds)
{
    auto measure = [](const hlModuleParams &params, double &meanBiasZ, double &worstMedian) {
        double biasZ = 0.0;
        int runs = 0;
        worstMedian = 0.0;
        for (std::uint64_t seed = 1; seed <= 3; ++seed)
            for (const char *scenario : {"still", "strokes"})
                for (int variant = 0; variant < 3; ++variant) {
                    hot::scene::SceneOptions options;
                    options.scenario = scenario;
                    options.seconds = 0.6;
                    options.seed = seed;
                    if (variant == 1)
                        options.jpegQuality = 85;
                    if (variant == 2)
                        options.tiltDeg = 5.0;
                    const RunErrors e = runScene(options, params);
                    EXPECT_GE(e.headOk, e.frames - 1) << scenario << " seed " << seed << " variant " << variant;
                    biasZ += e.headBias.z() / std::max(1, e.headOk);
                    worstMedian = std::max(worstMedian, median(e.head));
                    std::printf("  %s seed %d variant %d: head median %.2f cm, depth bias %.2f cm\n", scenario,
                                static_cast<int>(seed), variant, median(e.head), e.headBias.z() / std::max(1, e.headOk));
                    ++runs;
                }
        meanBiasZ = biasZ / runs;
    };
    double meanBiasZ = 0.0, worstMedian = 0.0;
    measure(hlModuleParams{}, meanBiasZ, worstMedian);
    std::printf("head over seeds 1-3: mean depth bias %.2f cm, worst median %.2f cm\n", meanBiasZ, worstMedian);
    EXPECT_LT(std::abs(meanBiasZ), 0.6);
    EXPECT_LT(worstMedian, 1.9);

    hlModuleParams seedOne; // the offset fitted on seed 1's still person
    seedOne.headCentreBehindFaceCm = 3.5;
    measure(seedOne, meanBiasZ, worstMedian);
    std::printf("  with 3.5 cm: mean depth bias %.2f cm, worst median %.2f cm\n", meanBiasZ, worstMedian);
    EXPECT_LT(meanBiasZ, -0.6);
    EXPECT_GT(worstMedian, 1.9);
}

// The figure 4.13 strokes of the scene (right hand raised in front of the
// body, clear of it in depth): head within 3 cm and the right hand within
// 5 cm median (the bounds), the pose angles within 5 degrees median.
TEST(hlModule, Strokes)
{
    hot::scene::SceneOptions options;
    options.scenario = "strokes";
    const RunErrors e = runScene(options);
    report("strokes", e);
    for (const auto &event : e.events)
        std::printf("  %s linear %d %.0f-%.0f axy %.1f\n", std::string(hlObjectName(event.object)).c_str(),
                    event.motion.linear(), event.motion.startMs(), event.motion.endMs(), event.motion.axy());
    EXPECT_EQ(e.headOk, e.frames);
    EXPECT_LT(median(e.head), 3.0);
    EXPECT_GT(e.rightOk, e.frames * 3 / 4);
    EXPECT_LT(median(e.rightHand), 5.0);
    EXPECT_LT(median(e.angles), 5.0);
    EXPECT_EQ(e.wrongLabels, 0);
    // Every scripted stroke gives one movement of the right hand.
    int rightHandMotions = 0;
    for (const auto &event : e.events)
        rightHandMotions += event.object == TL_HL_R_HAND;
    EXPECT_EQ(rightHandMotions, 4);
}

// The first stroke's right hand, in front of the torso 32 cm before the
// face. At 320x240 it is 9 px, under the 15 px stereo block: half its
// pixels carry the shirt's disparity, too few their own for a blob, and
// within the locate tolerance of the face its plane is taken by the face,
// the fuller blob, which is rejected (a hand is never the face). Searched
// past in front of the face (hlModuleParams::handPastFaceMinGapPx), the
// hand is found as it starts its stroke (its pixels leave the stripe that
// mismatched them; measured: from 667 ms, the stroke starting at 500 ms);
// without that search, only at 933 ms, when it has risen clear of the
// torso, and the first stroke was not segmented. Held still before it, the
// hand is not found either way.
TEST(hlModule, StrokingHandInFrontOfTheTorsoIsFoundPastTheFace)
{
    hot::scene::SceneOptions options;
    options.scenario = "strokes";
    options.seconds = 0.8; // 12 frames: the first stroke runs from 0.5 s
    const RunErrors e = runScene(options);
    report("strokes, first stroke", e);
    EXPECT_EQ(e.headOk, e.frames);
    EXPECT_GE(e.rightOk, 2);
    EXPECT_LT(median(e.rightHand), 5.0);

    hlModuleParams without;
    without.handPastFaceMinGapPx = -1.0;
    const RunErrors w = runScene(options, without);
    report("strokes, first stroke, no search past the face", w);
    EXPECT_EQ(w.rightOk, 0);
}

// Waving at 2 Hz beside the head for 4 s: the hand is tracked within 5 cm
// and its movement, still under way at the end, is periodic with the
// script's period (500 ms; 15 % for the 15 Hz sampling of the turns).
TEST(hlModule, Waving)
{
    hot::scene::SceneOptions options;
    options.scenario = "waving";
    const RunErrors e = runScene(options);
    report("waving", e);
    EXPECT_LT(median(e.head), 3.0);
    EXPECT_GT(e.rightOk, e.frames * 9 / 10);
    EXPECT_LT(median(e.rightHand), 5.0);
    EXPECT_TRUE(e.events.empty()); // one movement, not a string of them
    EXPECT_TRUE(e.rightInProgress.inProgress());
    EXPECT_TRUE(e.rightInProgress.periodic());
    EXPECT_NEAR(e.rightInProgress.periodMs(), 500.0, 75.0);
}

// Hands crossing in front of the body and of the face: the head must not
// be pulled off by a hand passing in front of it (the head-size rule).
TEST(hlModule, Crossing)
{
    hot::scene::SceneOptions options;
    options.scenario = "crossing";
    const RunErrors e = runScene(options);
    report("crossing", e);
    EXPECT_LT(median(e.head), 3.0);
}

// Real rooms, one hard case at a time and all together (SceneOptions::
// setHard: skin-coloured furniture and door at the person's depth, bare
// forearms, a second person behind, lighting changes, JPEG 85, noise,
// motion blur). The head must be found on the person, never on the
// furniture, and tracked within 3 cm median. The hands' medians are
// printed: a skin-coloured door within arm's reach, or bare forearms,
// still take a hand's label (see docs/HMLIB.md, what is missing).
TEST(hlModule, HeadInRealRooms)
{
    for (int k = 0; k < 6; ++k) {
        hot::scene::SceneOptions options;
        options.scenario = "strokes";
        const char *name = "";
        switch (k) {
        case 0: options.jpegQuality = 85; options.noiseSigma = 2; name = "jpeg 85 + noise 2"; break;
        case 1: options.skinFurniture = true; name = "skin furniture"; break;
        case 2: options.bareForearms = true; name = "bare forearms"; break;
        case 3: options.secondPerson = true; name = "second person"; break;
        case 4: options.lightingChanges = true; options.motionBlur = true; name = "lighting + blur"; break;
        case 5: options.setHard(); name = "all hard cases"; break;
        }
        SCOPED_TRACE(name);
        const RunErrors e = runScene(options);
        report(name, e);
        EXPECT_GT(e.headOk, e.frames / 2);
        EXPECT_LT(median(e.head), 3.0);
    }
}

// Strokes beside a skin-coloured cabinet and door: the raised right hand,
// once lost, is searched for every frame, and each search used to find the
// cabinet first. With the furniture remembered from the last searches
// (hlModuleParams::furnitureMemoryMs) the first search already leaves it
// out, and the hand is found where it is: right hand 1.8 cm median in
// hot_eval (strokes/skinFurniture), 93 cm (on the cabinet) without.
TEST(hlModule, RememberedFurnitureIsSearchedPast)
{
    hot::scene::SceneOptions options;
    options.scenario = "strokes";
    options.skinFurniture = true;
    const RunErrors remembered = runScene(options);
    report("strokes, skin furniture", remembered);
    hlModuleParams forgetful;
    forgetful.furnitureMemoryMs = 0.0;
    const RunErrors forgotten = runScene(options, forgetful);
    report("strokes, skin furniture, no furniture memory", forgotten);
    EXPECT_GT(remembered.rightOk, remembered.frames / 2);
    EXPECT_LT(median(remembered.rightHand), 4.0);
    EXPECT_EQ(remembered.headOk, remembered.frames);
}

// In the hard room the skin-coloured door at the image's edge is matched
// only along a strip at its edge, narrower than a hand's blob, and broken
// up (the second person passes beside it): the located blob's extent was a
// hand-sized 10 x 19 cm, and the right hand was found on the door (x -86 cm,
// 86 cm from the head) and kept there for 3 s (hot_eval strokes/hard: right
// hand 74.7 cm median). The candidate's own skin at its depth stands 93 cm
// tall: furniture (hlModuleParams::furnitureSkinGapPx).
TEST(hlModule, DoorStripAtTheImageEdgeIsNoHand)
{
    hot::scene::SceneOptions options;
    options.scenario = "strokes";
    options.setHard();
    options.seconds = 0.4;
    const RunErrors judged = runScene(options);
    report("strokes, hard", judged);
    for (double error : judged.rightHand) // never on the door
        EXPECT_LT(error, 50.0);

    hlModuleParams blobOnly;
    blobOnly.furnitureSkinGapPx = -1;
    const RunErrors onDoor = runScene(options, blobOnly);
    report("strokes, hard, the blob's extent only", onDoor);
    EXPECT_GT(onDoor.rightOk, onDoor.frames / 2);
    EXPECT_GT(median(onDoor.rightHand), 50.0);
}

// The seated person beside a skin-coloured cabinet 2.8 px behind the face
// and 15 px beside it in the image: within the head's disparity plane
// (+- 4 px), the cabinet's edge widened the face to 27 cm and its ratio
// fell under 0.8, and the head was refused until frame 22 (hot_eval
// typing/skinFurniture: 68 of 90 frames). Measured on the face's own
// connected skin (hlModuleParams::extentGapPx) it is 15 cm wide and found
// from the first frame.
TEST(hlModule, HeadBesideSkinColouredCabinetIsFound)
{
    hot::scene::SceneOptions options;
    options.scenario = "typing";
    options.skinFurniture = true;
    options.seconds = 0.4;
    const RunErrors own = runScene(options);
    report("typing, skin furniture", own);
    EXPECT_EQ(own.headOk, own.frames);
    EXPECT_LT(median(own.head), 2.0);

    // The shape plane's far side at 20 cm (headShapeDepthCm: 2 px at the
    // face's 190 cm) leaves the cabinet out as well: either rule finds the
    // head, neither refuses it.
    hlModuleParams wholePlane;
    wholePlane.extentGapPx = -1;
    const RunErrors wholeBanded = runScene(options, wholePlane);
    report("typing, skin furniture, the whole plane's extent, 20 cm behind", wholeBanded);
    EXPECT_EQ(wholeBanded.headOk, wholeBanded.frames);
    wholePlane.headShapeDepthCm = 0.0;
    const RunErrors whole = runScene(options, wholePlane);
    report("typing, skin furniture, the whole plane's extent, +- 4 px", whole);
    EXPECT_EQ(whole.headOk, 0);
}

// Under the lighting drift the desk is skin-coloured: the left hand, joined
// to it, is furniture, and the search in front of the rejected face found a
// slice of the desk 22 px deep, 15 cm from the hand, and kept it
// (hot_eval typing/lightingChanges: left hand 15.2 cm median). Its skin at
// its depth is 38-61 cm wide, over the hand size rule's 30 cm
// (hlModuleParams::handMaxExtentCm): refused (the hand, joined to the
// desk, is then not found in these 15 frames; found in 40 of 90 in
// hot_eval, 1.7 cm median). With the box fixed (handSkinFromFace off), as
// when the rule was made: the box that follows the face keeps the desk out
// of the skin, and the left hand is found on its own skin (1.3 cm).
TEST(hlModule, DeskSliceInFrontOfTheFaceIsNoHand)
{
    hot::scene::SceneOptions options;
    options.scenario = "typing";
    options.lightingChanges = true;
    options.seconds = 1.0;
    hlModuleParams fixedBox;
    fixedBox.handSkinFromFace = false;
    const RunErrors sized = runScene(options, fixedBox);
    report("typing, lighting changes", sized);
    for (double error : sized.leftHand) // never on the desk's slice
        EXPECT_LT(error, 10.0);

    // Neither rule: the slice is the left hand. The face's colour rule
    // (hlModuleParams::handFaceColourMinPct) refuses it as well: none of
    // the desk's pixels lies near the face's colour.
    hlModuleParams unsized = fixedBox;
    unsized.handMaxExtentCm = 0.0;
    hlModuleParams neither = unsized;
    neither.handFaceColourMinPct = 0.0;
    const RunErrors any = runScene(options, neither);
    report("typing, lighting changes, no hand size rule, no face colour rule", any);
    EXPECT_GT(any.leftOk, any.frames / 2);
    EXPECT_GT(median(any.leftHand), 10.0);
    const RunErrors coloured = runScene(options, unsized);
    report("typing, lighting changes, no hand size rule", coloured);
    for (double error : coloured.leftHand)
        EXPECT_LT(error, 10.0);
}

// The person walking in front of the skin-coloured cabinet at 3 m (walking
// skinFurniture, frames 0-53: the face at 280-310 cm, the cabinet's front at
// 332). Within the shape rule's +- 4 px plane (225-450 cm at 3 m) the face
// and the cabinet were one, 29-41 cm wide: the face was refused and the
// cabinet taken as the head (70-130 cm off). Measured on the skin at most
// headShapeDepthCm (20 cm, 0.8 px there) behind the candidate, the face is
// found again. With the head on the face, the right hand's search meets the
// cabinet's edge beside the shoulder, which the 15 px block gives the
// person's disparity; matched again with the hand's 7 px block it lies
// 5.7-5.9 px behind its blob and is refused (handBehindBlobMaxPx), where it
// was taken as the right hand, 30-117 cm off.
TEST(hlModule, FarHeadBeforeSkinColouredCabinet)
{
    hot::scene::SceneOptions options;
    options.scenario = "walking";
    options.skinFurniture = true;
    options.seconds = 3.6;
    // At trackLib's 8 px hands (the rules below were measured there): with
    // the default 6 px the right hand is taken on the cabinet's small pieces
    // in 4 of these 54 frames (31-62 cm off; the hot_eval row still holds,
    // right hand 2.5 cm median, p95 38 cm: docs/CHANGES.md "What
    // changed" 38).
    hlModuleParams eightPx;
    eightPx.handLocateMinSidePx = 8;
    // The shape rule's effect is measured without the far head's placement
    // on its face's depth (headFarPlaceBandPx), which since change 45 keeps
    // the head on the face with the +- 4 px shape plane too (median 2.3 cm).
    eightPx.headFarPlaceBandPx = 0.0;
    eightPx.headFarJumpBandPx = 0.0; // nor placed again after a jump
    const RunErrors banded = runScene(options, eightPx);
    report("walking, skin furniture", banded);
    // The shape rule's own effect: without the chest's skin rule
    // (torsoMaxSkinPct), which refuses the cabinet's pieces too.
    hlModuleParams wholePlane = eightPx;
    wholePlane.headShapeDepthCm = 0.0;
    wholePlane.torsoMaxSkinPct = 0.0;
    const RunErrors whole = runScene(options, wholePlane);
    report("walking, skin furniture, +- 4 px shape plane", whole);
    hlModuleParams noBehindRule = eightPx;
    noBehindRule.handBehindBlobMaxPx = 0.0;
    // Also without the small blob's core judged (locate.core_side) nor its
    // box a pixel off (locate.shift), the situation the rule was made in:
    // with them the right hand is found in 1 of these frames, 10 without
    // (not traced; docs/CHANGES.md, "What changed" 83 and 86).
    tlParams noCore;
    tlParamsDefault(&noCore);
    noCore.locateCoreSidePx = 0;
    noCore.locateShiftPx = 0;
    const RunErrors anyHand = runScene(options, noBehindRule, {}, &noCore);
    report("walking, skin furniture, no hand-behind-blob rule", anyHand);

    std::printf("head within 5 cm: %ld of %d (banded), %ld (whole plane)\n", countWithin(banded.head, 5.0),
                banded.frames, countWithin(whole.head, 5.0));
    EXPECT_GT(countWithin(banded.head, 5.0), countWithin(whole.head, 5.0) + 10);
    EXPECT_LT(median(banded.head), 3.0);
    EXPECT_GT(median(whole.head), 20.0);
    for (double error : banded.rightHand) // never on the cabinet
        EXPECT_LT(error, 10.0);
    // Without the rule the right hand is taken on the cabinet again and
    // again (5 of its 6 frames since the skin's region match, 0 with it).
    EXPECT_GE(std::count_if(anyHand.rightHand.begin(), anyHand.rightHand.end(), [](double e) { return e > 30.0; }), 5);
}

// The same walk: where the track slides off the face onto the cabinet
// (0.9-1.1 px behind it at 3 m) and the head is located again, a piece of
// the cabinet below its top edge passes the head's shape (28 x 40 cm on its
// own skin) and its torso rule (the cabinet below it is a plane at its
// depth): taken as the head, 44-62 cm off. Its chest window is 42-92 %
// skin-coloured, a clothed chest's 0-41 % (hlModuleParams::torsoMaxSkinPct,
// 50): refused. In these 24 frames the head is never 40 cm off (2 frames
// without the rule), its median 11.8 cm against 22.4 (the track still
// slides along the cabinet's edge: docs/CHANGES.md, "What changed" 35).
TEST(hlModule, SkinColouredCabinetIsNoTorso)
{
    hot::scene::SceneOptions options;
    options.scenario = "walking";
    options.skinFurniture = true;
    options.seconds = 1.6;
    // Without the far head's placement on its face's depth
    // (headFarPlaceBandPx), which since change 45 keeps the track off the
    // cabinet, so that no cabinet piece is located as the head either way.
    hlModuleParams tracked;
    tracked.headFarPlaceBandPx = 0.0;
    tracked.headFarJumpBandPx = 0.0; // nor placed again after a jump
    const RunErrors clothed = runScene(options, tracked);
    report("walking, skin furniture, 1.6 s", clothed);
    hlModuleParams anyChest = tracked;
    anyChest.torsoMaxSkinPct = 0.0;
    const RunErrors any = runScene(options, anyChest);
    report("walking, skin furniture, 1.6 s, any chest", any);
    auto far = [](const std::vector<double> &errors) {
        return std::count_if(errors.begin(), errors.end(), [](double e) { return e > 40.0; });
    };
    std::printf("head over 40 cm off: %ld (clothed chest), %ld (any chest)\n", long(far(clothed.head)), long(far(any.head)));
    EXPECT_LE(far(clothed.head) + 2, far(any.head));
    EXPECT_LT(median(clothed.head), median(any.head));
}

// The walk's far end (its first 2 s: Z 260-310 cm, a 15x20 px face, as
// wide as the tracker's 15 px block): the face's depth re-measured on its
// skin with a 7 px block (hlModuleParams::headFarBeyondCm and the three
// below it) brings the head's median error down, and its worst frames most
// (JPEG at quality 85: median 3.25 -> 2.93 cm, 90th percentile 8.08 -> 5.56
// cm; the same 28 of 30 frames tracked).
TEST(hlModule, FarFaceDepthFromSmallBlocks)
{
    hot::scene::SceneOptions options;
    options.scenario = "walking";
    options.jpegQuality = 85;
    options.seconds = 2.0;
    // The re-measure alone: placing the far head on its face's depth
    // (headFarPlaceBandPx, FarHeadPlacedOnItsFaceBesideTheCabinet) moves
    // its image point.
    hlModuleParams depthOnly;
    depthOnly.headFarPlaceBandPx = 0.0;
    depthOnly.headFarJumpBandPx = 0.0; // nor placed again after a jump
    depthOnly.headFarMissBandPx = 0.0; // nor a missed head in the wider band
    const RunErrors refined = runScene(options, depthOnly);
    report("walking far end, jpeg 85", refined);
    hlModuleParams off;
    off.headFarBeyondCm = 0.0;
    off.headFarNearerBeyondCm = 0.0; // nor taken when nearer (change 55)
    const RunErrors tracker = runScene(options, off);
    report("walking far end, jpeg 85, tracker's depth", tracker);
    auto p90 = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.empty() ? 1e9 : v[v.size() * 9 / 10];
    };
    std::printf("head p90 %.2f (refined) %.2f (tracker's) cm\n", p90(refined.head), p90(tracker.head));
    EXPECT_EQ(refined.headOk, tracker.headOk); // the tracker's image point and disparity stay
    EXPECT_LT(median(refined.head), median(tracker.head) - 0.2);
    EXPECT_LT(p90(refined.head), p90(tracker.head) - 1.5);
}

// The walk's far end in front of the skin-coloured cabinet (walking
// skinFurniture, its first second, 15 frames: the face at 275-305 cm, the
// cabinet 0.7-1 px behind it): the tracker's 15 px blocks merge the two,
// the cabinet fills the tracked blob better than the face, and the track
// slid onto it (12.9 cm off, then lost in 4 frames: 11 of 15 found).
// Placed each frame on its face's own depth (the tracking window's skin
// matched with 7 px blocks, the blob taken +- headFarPlaceBandPx around the
// face's last disparity, hlModuleParams::headFarPlaceBandPx), it stays on
// the face: 15 of 15, never 4 cm off.
TEST(hlModule, FarHeadPlacedOnItsFaceBesideTheCabinet)
{
    hot::scene::SceneOptions options;
    options.scenario = "walking";
    options.skinFurniture = true;
    options.seconds = 1.0;
    const RunErrors placed = runScene(options);
    report("walking far end, skin furniture", placed);
    hlModuleParams off;
    off.headFarPlaceBandPx = 0.0;
    off.headFarJumpBandPx = 0.0; // nor placed again after a jump
    const RunErrors tracked = runScene(options, off);
    report("walking far end, skin furniture, the tracker's blob", tracked);
    std::printf("head found %d / %d of %d frames, worst %.1f / %.1f cm (placed / tracker's blob)\n", placed.headOk,
                tracked.headOk, placed.frames, worst(placed.head), worst(tracked.head));
    EXPECT_EQ(placed.headOk, placed.frames);
    EXPECT_LE(tracked.headOk, tracked.frames - 3);
    EXPECT_LT(worst(placed.head), 5.0);
    EXPECT_GT(worst(tracked.head), 10.0);
}

// The same far end in the hard room (walking hard, its first 1.7 s: the
// face walks past the skin-coloured cabinet at 3.1 m under JPEG and
// noise). The placement lags the face by 5 px, so the next placed blob
// moves more than half a head, and its shape takes the cabinet beside
// it: refused, the head was located on the cabinet (30 cm off) and lost.
// (These 25 frames are rendered for this length, not hot_eval's 120.)
// The tracker's own blob, which did not jump, is kept instead
// (headFarPlaceFallback); where the tracker's plane slid 0.8 px back onto
// the cabinet, the placed blob's own disparity is taken
// (headFarPlaceDepth), and the face's blob left there needs only
// headFarPlaceFillPct of its box (47 % in hot_eval's frame 26).
TEST(hlModule, FarHeadPlacementFallsBackToTheTrackersBlob)
{
    hot::scene::SceneOptions options;
    options.scenario = "walking";
    options.setHard();
    options.seconds = 1.7;
    const RunErrors kept = runScene(options);
    report("walking far end, hard", kept);
    hlModuleParams refused;
    refused.headFarPlaceFallback = false;
    refused.headFarPlaceDepth = false;
    refused.headFarPlaceFillPct = 0.0;
    const RunErrors lost = runScene(options, refused);
    report("walking far end, hard, placed blob refused", lost);
    std::printf("head found %d / %d of %d frames, within 10 cm %ld / %ld (fallback / refused)\n", kept.headOk,
                lost.headOk, kept.frames, countWithin(kept.head, 10.0), countWithin(lost.head, 10.0));
    // Measured: 25 and 19 of 25 found, 16 and 15 within 10 cm (the frames
    // kept are found, not yet precise: the far face's depth under JPEG).
    EXPECT_EQ(kept.headOk, kept.frames);
    EXPECT_LE(lost.headOk, lost.frames - 5);
    EXPECT_GE(countWithin(kept.head, 10.0), countWithin(lost.head, 10.0));
}

// The shape plane's far side is headShapeDepthCm converted at the
// candidate's disparity (d^2 x cm / (f B)), between headShapeMinDispPx and
// locateHeadDispPx: with f B = 3600 px cm (the rendered rig at 320x240),
// 20 cm is 0.8 px at 3 m (d 12) and 1.8 px at 2 m (d 18); at 1 m (d 36,
// 7.2 px) it is the 4 px of before; 0 cm is the old +- 4 px.
TEST(hlModule, HeadShapeBandIsADepthAtTheCandidatesDisparity)
{
    tlRectified geometry{};
    geometry.focalPx = 300.0;
    geometry.baselineCm = 12.0;
    hlModuleParams p;
    EXPECT_NEAR(hlmodule::headShapeBandPx(p, geometry, 12.0), 0.8, 1e-9);
    EXPECT_NEAR(hlmodule::headShapeBandPx(p, geometry, 18.0), 1.8, 1e-9);
    EXPECT_DOUBLE_EQ(hlmodule::headShapeBandPx(p, geometry, 36.0), p.locateHeadDispPx);
    EXPECT_DOUBLE_EQ(hlmodule::headShapeBandPx(p, geometry, 3.0), p.headShapeMinDispPx);
    p.headShapeDepthCm = 0.0;
    EXPECT_DOUBLE_EQ(hlmodule::headShapeBandPx(p, geometry, 12.0), p.locateHeadDispPx);
}

// The resting left hand of the waving person at 640x480 beside the
// skin-coloured cabinet, under noise and JPEG (bench_pipeline's hard
// scene): its tracking window, 20 cm around it, takes in the cabinet, whose
// wood grain matches 10 px in front of the cabinet, within the hand's
// tracked depth +- 2 px; in about a third of the frames that blob won the
// window's histogram, was refused by the surface or the speed rule, and the
// hand was dropped and located again. Tracked again in a 3 cm margin around
// its prediction (hlModuleParams::handRetrackWinCm) it stays tracked (30 of
// 30 frames, 2.0 cm median; one frame's blob on the cabinet 19.6 cm away,
// just under the speed bound's 20 cm a frame, is kept: no rule here
// catches it), and 16 of 30 without.
TEST(hlModule, HandBesideCabinetAliasIsTrackedAgainNearItsPrediction)
{
    hot::scene::SceneOptions options;
    options.scenario = "waving";
    options.width = 640;
    options.height = 480;
    options.seconds = 2.0;
    options.skinFurniture = true;
    options.noiseSigma = 2.0;
    options.jpegQuality = 85;
    const RunErrors retracked = runScene(options);
    report("waving 640x480, skin furniture, noise, JPEG", retracked);
    hlModuleParams dropped;
    dropped.handRetrackWinCm = 0.0;
    const RunErrors without = runScene(options, dropped);
    report("waving 640x480, skin furniture, noise, JPEG, no retracking", without);
    EXPECT_GE(retracked.leftOk, retracked.frames - 2);
    EXPECT_LT(median(retracked.leftHand), 4.0);
    EXPECT_LE(std::count_if(retracked.leftHand.begin(), retracked.leftHand.end(), [](double e) { return e > 5.0; }), 1);
    EXPECT_LT(without.leftOk, without.frames * 4 / 5);
}

// The walking person's hands hang edge-on at 2.1-3.3 m: their 5 cm blob is
// 5-7 px, under trackLib's 8 px, and with the hands' minimum at 8 the
// motion-blurred right hand was never located (the trace: no candidate
// accepted, every frame). At 6 px (the default) it is located, its depth
// taken from its skin's region (the trace says so), and it is within the
// promise's 4 cm (measured here: 57 of 120 frames, median 3.3 cm, 3.7 since change 45; 93 and
// 2.0 cm on its branch before the merge with changes 40 and 42; hot_eval
// walking motionBlur 45 % of visible frames, 3.0 cm) with at most two frames
// nearer the other hand's truth (none before change 44's distance bound,
// one since, two since change 45's far depth and change 47's far head,
// each alone: single frames, not traced; no swap the promise counts:
// hot_eval walking motionBlur swap 0 ms).
TEST(hlModule, FarWalkingHandIsLocatedAndMeasuredOnItsRegion)
{
    hot::scene::SceneOptions options;
    options.scenario = "walking";
    options.motionBlur = true;
    std::vector<std::string> lines;
    const RunErrors e = runScene(options, {}, [&](const std::string &line) { lines.push_back(line); });
    report("walking motionBlur", e);
    EXPECT_GT(e.rightOk, e.frames * 2 / 5);
    EXPECT_LT(median(e.rightHand), 4.0);
    EXPECT_LE(e.wrongLabels, 2);
    auto count = [&](const std::string &start) {
        return std::count_if(lines.begin(), lines.end(),
                             [&](const std::string &line) { return line.rfind(start, 0) == 0; });
    };
    EXPECT_GT(count("far hand: depth from its region"), e.frames / 2);
    EXPECT_GT(count("locate right: located at"), 0);

    hlModuleParams eightPx;
    eightPx.handLocateMinSidePx = 8;
    lines.clear();
    const RunErrors at8 = runScene(options, eightPx, [&](const std::string &line) { lines.push_back(line); });
    report("walking motionBlur, 8 px hands", at8);
    EXPECT_EQ(at8.rightOk, 0);
    EXPECT_EQ(count("locate right: located at"), 0);
    EXPECT_GT(count("locate right: no candidate accepted"), at8.frames / 2);
}

// Hand agitation is the hands' change of shape (table 4.6: typing is
// agitation without motion). The typing scene's hands change their radii by
// 20-25 % at 4-5.5 Hz; trackLib's box fill reads 100 % on them every frame,
// so without hlModuleParams::handShapeFromSkin typing showed no agitation
// at all and was classified as still. The walking person's far hands change
// no shape, but their 20-40 px of skin change by 10-30 % a frame when their
// outline moves half a pixel: the outline's share is taken off.
TEST(hlModule, HandAgitationIsTheHandsChangeOfShape)
{
    hot::scene::SceneOptions typing;
    typing.scenario = "typing";
    typing.seconds = 4.5;
    hlModuleParams boxFill;
    boxFill.handShapeFromSkin = false;
    const RunErrors skin = runScene(typing), box = runScene(typing, boxFill);
    std::printf("typing: hand agitation %.1f (skin's area), %.1f (trackLib's box fill)\n", skin.handAgitation,
                box.handAgitation);
    EXPECT_GE(skin.handAgitation, 25.0);
    EXPECT_LE(box.handAgitation, 5.0);

    hot::scene::SceneOptions walking;
    walking.scenario = "walking";
    walking.seconds = 4.5;
    hlModuleParams noOutline;
    noOutline.handShapeOutlinePx = 0.0;
    const RunErrors walked = runScene(walking), outline = runScene(walking, noOutline);
    std::printf("walking: hand agitation %.1f, %.1f without the outline's share\n", walked.handAgitation,
                outline.handAgitation);
    EXPECT_LE(walked.handAgitation, 10.0);
    EXPECT_GE(outline.handAgitation, 12.0);
}
