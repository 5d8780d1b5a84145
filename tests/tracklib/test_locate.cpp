// test_locate.cpp - standard localisation (tlLocateStdObject) on rendered stereo scenes with exact truth.
#include "layered_scene.h"

#include <tracklib/trackLib.h>

#include <gtest/gtest.h>

#include <memory>
#include <string>

using hot_test::colourFromChromaticity;
using hot_test::ellipse;
using hot_test::rectangle;
using hot_test::Layer;
using hot_test::LayeredScene;
using hot_test::ObjectPtr;
using hot_test::TrackerPtr;
using hot_test::Rig;

namespace {

// Orange, as the seed's juice bottle: normalised (nr, ng) = (150, 85).
const double kOrangeNr = 150.0, kOrangeNg = 85.0;
const double kSkinNr = 97.0, kSkinNg = 76.0;

// A grey textured back wall 5 m away (d = 6 px with the default rig).
LayeredScene roomScene()
{
    LayeredScene scene;
    scene.layers.push_back(hot_test::wallLayer(scene, 6.0, cv::Vec3d(125, 130, 135), 11));
    return scene;
}

// The seed's figure 5.3: an orange bottle (8 x 20 cm, 1 m away, d = 30 px)
// in front of a door of the same normalised colour (2 m, d = 15 px), both
// textured, the door far larger in the image. Camera tilted 10 degrees.
struct BottleScene {
    LayeredScene scene = roomScene();
    Rig rig;
    double bottleU = 150.0, bottleV = 140.0, bottleDisp = 30.0;
    BottleScene(bool withBottle = true)
    {
        rig.cameraTiltDeg = 10.0;
        scene.layers.push_back(rectangle(190.0, 120.0, 60.0, 130.0, 15.0,
                                         colourFromChromaticity(kOrangeNr, kOrangeNg, 330.0), 21));
        if (withBottle)
            scene.layers.push_back(rectangle(bottleU, bottleV, 12.0, 30.0, bottleDisp,
                                             colourFromChromaticity(kOrangeNr, kOrangeNg, 480.0), 22));
        // a real camera: sensor noise and JPEG compression (chroma subsampled)
        scene.noiseSigma = 2.0;
        scene.jpegQuality = 85;
    }
};

ObjectPtr bottleObject(tlTracker *tracker)
{
    ObjectPtr object(tlObjectCreate(tracker, TL_STD));
    object->color = tlColorBounds{140, 160, 78, 92};
    object->widthCm = 8.0;
    object->heightCm = 20.0;
    return object;
}

} // namespace

// Colour alone cannot tell the bottle from the door; stereo does.
TEST(LocateStdObject, FindsTheBottleInFrontOfADoorOfTheSameColour)
{
    BottleScene bottle;
    TrackerPtr tracker(hot_test::makeTracker(bottle.scene, bottle.rig));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), bottle.scene, 40.0), TL_SUCCESS);
    ObjectPtr object = bottleObject(tracker.get());
    tlPoint location{};
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &location, nullptr, object.get()), TL_OK)
        << tlTrackerError(tracker.get());
    // 2 px: the JPEG-blurred outline and block-matching fattening at the
    // bottle's edges move its measured centroid by about a pixel.
    EXPECT_NEAR(location.ix, bottle.bottleU, 2.0);
    EXPECT_NEAR(location.iy, bottle.bottleV, 2.0);
    // 0.5 px: sub-pixel block matching on a textured fronto-parallel surface.
    EXPECT_NEAR(location.id, bottle.bottleDisp, 0.5);
    // World truth straight from CONTRACTS.md: 0.5 px of disparity at d = 30
    // is 1.7 cm of depth at 1 m; 2 px of image is 0.7 cm there. Tilt mixes
    // depth into Y, so Y and Z get the depth tolerance.
    const cv::Vec3d truth = hot_test::worldTruth(bottle.scene, bottle.rig, bottle.bottleU,
                                                 bottle.bottleV, bottle.bottleDisp);
    RecordProperty("error_u_px", std::to_string(location.ix - bottle.bottleU));
    RecordProperty("error_v_px", std::to_string(location.iy - bottle.bottleV));
    RecordProperty("error_d_px", std::to_string(location.id - bottle.bottleDisp));
    RecordProperty("error_world_cm", std::to_string(location.wx - truth[0]) + " " +
                                         std::to_string(location.wy - truth[1]) + " " +
                                         std::to_string(location.wz - truth[2]));
    EXPECT_NEAR(location.wx, truth[0], 1.0);
    EXPECT_NEAR(location.wy, truth[1], 2.0);
    EXPECT_NEAR(location.wz, truth[2], 2.0);
    // the object records the same result
    EXPECT_EQ(object->status, TL_OK);
    EXPECT_DOUBLE_EQ(object->location.ix, location.ix);
    EXPECT_DOUBLE_EQ(object->timeMs, 40.0);
    EXPECT_EQ(object->missCount, 0);
    EXPECT_GE(object->confidence, object->locateThreshold);
    EXPECT_NEAR(object->sizePx[0], 24.0, 1.0); // 8 cm at d = 30 with a 10 cm baseline
    EXPECT_NEAR(object->sizePx[1], 60.0, 1.0);
}

// Without the bottle, the same search finds the door (d = 15): the bottle
// above was chosen for its depth, not because the door was invisible.
TEST(LocateStdObject, WithoutTheBottleTheDoorIsFound)
{
    BottleScene door(false);
    TrackerPtr tracker(hot_test::makeTracker(door.scene, door.rig));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), door.scene, 0.0), TL_SUCCESS);
    ObjectPtr object = bottleObject(tracker.get());
    tlPoint location{};
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &location, nullptr, object.get()), TL_OK);
    EXPECT_NEAR(location.id, 15.0, 0.5);
    EXPECT_GE(location.ix, 130.0); // on the door (u in [130, 250])
    EXPECT_LE(location.ix, 250.0);
}

// The opened colour mask is reused by a later search of the same window in
// the same frame (the search behind a rejected candidate), but only with the
// same colour bounds and only within the frame: other bounds, or a new pair
// of images, filter again.
TEST(LocateStdObject, ReusedColourMaskFollowsBoundsAndFrame)
{
    BottleScene bottle;
    TrackerPtr tracker(hot_test::makeTracker(bottle.scene, bottle.rig));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), bottle.scene, 0.0), TL_SUCCESS);
    ObjectPtr object = bottleObject(tracker.get());
    tlPoint first{};
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &first, nullptr, object.get()), TL_OK);
    // Same window and bounds: exactly the same result (the same pixels).
    tlPoint again{};
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &again, nullptr, object.get()), TL_OK);
    EXPECT_DOUBLE_EQ(again.ix, first.ix);
    EXPECT_DOUBLE_EQ(again.iy, first.iy);
    EXPECT_DOUBLE_EQ(again.id, first.id);
    // Skin bounds over the same window: no skin in this scene, so nothing.
    const tlColorBounds orange = object->color;
    object->color = tlColorBounds{90, 104, 70, 82};
    tlPoint skin{};
    EXPECT_EQ(tlLocateStdObject(tracker.get(), &skin, nullptr, object.get()), TL_LOST);
    object->color = orange;
    // A new frame without the bottle: the door (d = 15 px), as in
    // WithoutTheBottleTheDoorIsFound, not the bottle of the last frame.
    BottleScene door(false);
    ASSERT_EQ(hot_test::setScene(tracker.get(), door.scene, 67.0), TL_SUCCESS);
    tlPoint next{};
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &next, nullptr, object.get()), TL_OK);
    EXPECT_NEAR(next.id, 15.0, 0.5);
}

// Two skin blobs: a large far one (a face 1.5 m away filling more pixels) and
// a smaller near one (a hand at 75 cm, dark skin of the same chromaticity).
// The nearer wins although the far one dominates the colour histogram.
TEST(LocateStdObject, TheNearerOfTwoSkinBlobsWins)
{
    LayeredScene scene = roomScene();
    scene.layers.push_back(ellipse(90.0, 110.0, 42.0, 42.0, 20.0,
                                   colourFromChromaticity(kSkinNr, kSkinNg, 520.0), 31));
    scene.layers.push_back(ellipse(230.0, 150.0, 30.0, 30.0, 40.0,
                                   colourFromChromaticity(kSkinNr + 4, kSkinNg - 2, 200.0), 32));
    scene.noiseSigma = 2.0;
    scene.jpegQuality = 85;
    TrackerPtr tracker(hot_test::makeTracker(scene));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), scene, 0.0), TL_SUCCESS);
    ObjectPtr object(tlObjectCreate(tracker.get(), TL_STD)); // skin, 10 x 10 cm
    tlPoint location{};
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &location, nullptr, object.get()), TL_OK);
    RecordProperty("error_uvd_px", std::to_string(location.ix - 230.0) + " " +
                                       std::to_string(location.iy - 150.0) + " " +
                                       std::to_string(location.id - 40.0));
    EXPECT_NEAR(location.ix, 230.0, 2.0); // same tolerances as the bottle, same reasons
    EXPECT_NEAR(location.iy, 150.0, 2.0);
    EXPECT_NEAR(location.id, 40.0, 0.5);

    // A box around the far blob (its image members) finds the far one.
    tlBox box{};
    box.ix = 90.0;
    box.iy = 110.0;
    box.iwidth = 120.0;
    box.iheight = 120.0;
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &location, &box, object.get()), TL_OK);
    EXPECT_NEAR(location.ix, 90.0, 2.0);
    EXPECT_NEAR(location.id, 20.0, 0.5);
    EXPECT_EQ(object->window.x, 30);
    EXPECT_EQ(object->window.width, 120);
}

// A skin-coloured wall (the hard case of seed 4.2.1) behind a skin hand: the
// wall passes the colour filter everywhere; the hand is found by its depth.
TEST(LocateStdObject, HandInFrontOfASkinColouredWall)
{
    LayeredScene scene;
    scene.layers.push_back(hot_test::wallLayer(scene, 8.0, colourFromChromaticity(kSkinNr, kSkinNg, 420.0), 41));
    scene.layers.push_back(rectangle(120.0, 90.0, 20.0, 20.0, 36.0,
                                     colourFromChromaticity(kSkinNr - 3, kSkinNg + 2, 380.0), 42));
    scene.noiseSigma = 2.0;
    scene.jpegQuality = 85;
    TrackerPtr tracker(hot_test::makeTracker(scene));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), scene, 0.0), TL_SUCCESS);
    ObjectPtr object(tlObjectCreate(tracker.get(), TL_STD));
    tlPoint location{};
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &location, nullptr, object.get()), TL_OK);
    RecordProperty("error_uvd_px", std::to_string(location.ix - 120.0) + " " +
                                       std::to_string(location.iy - 90.0) + " " +
                                       std::to_string(location.id - 36.0));
    EXPECT_NEAR(location.ix, 120.0, 2.0);
    EXPECT_NEAR(location.iy, 90.0, 2.0);
    EXPECT_NEAR(location.id, 36.0, 0.5);
}

// Nothing of the object's colour and size: TL_LOST. A skin speck (2 cm) is
// too small to fill 80 % of a 10 cm blob; a red ball is not skin.
TEST(LocateStdObject, NothingThereIsLost)
{
    LayeredScene scene = roomScene();
    scene.layers.push_back(rectangle(100.0, 100.0, 3.0, 3.0, 30.0,
                                     colourFromChromaticity(kSkinNr, kSkinNg, 400.0), 51));
    scene.layers.push_back(ellipse(220.0, 120.0, 30.0, 30.0, 30.0, cv::Vec3d(40, 40, 220), 52));
    scene.noiseSigma = 2.0;
    scene.jpegQuality = 85;
    TrackerPtr tracker(hot_test::makeTracker(scene));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), scene, 0.0), TL_SUCCESS);
    ObjectPtr object(tlObjectCreate(tracker.get(), TL_STD));
    tlPoint location{};
    EXPECT_EQ(tlLocateStdObject(tracker.get(), &location, nullptr, object.get()), TL_LOST);
    EXPECT_EQ(object->status, TL_LOST) << "found at " << location.ix << ", " << location.iy
                                       << " d " << location.id << " fill " << object->confidence;
}

TEST(LocateStdObject, ReportsMissingInputs)
{
    LayeredScene scene = roomScene();
    TrackerPtr tracker(hot_test::makeTracker(scene));
    ASSERT_TRUE(tracker);
    ObjectPtr object(tlObjectCreate(tracker.get(), TL_STD));
    tlPoint location{};
    EXPECT_EQ(tlLocateStdObject(tracker.get(), &location, nullptr, object.get()), TL_ENOIMAGES);
    EXPECT_EQ(tlLocateStdObject(tracker.get(), nullptr, nullptr, object.get()), TL_EINVAL);
    // tlLocate routes TL_STD to the standard routine
    ASSERT_EQ(hot_test::setScene(tracker.get(), scene, 0.0), TL_SUCCESS);
    EXPECT_EQ(tlLocate(tracker.get(), &location, TL_STD, nullptr, object.get(), nullptr), TL_LOST);
}

// A box whose disparity range holds no surface (hmLib's constrained search
// asks for such ranges): the skin wall (d = 8) and the hand (d = 36) still
// get matches inside [17, 23], at wrong shifts; none may be located.
TEST(LocateStdObject, NoSurfaceInTheBoxRangeIsLost)
{
    LayeredScene scene;
    scene.layers.push_back(hot_test::wallLayer(scene, 8.0, colourFromChromaticity(kSkinNr, kSkinNg, 420.0), 61));
    scene.layers.push_back(rectangle(160.0, 120.0, 30.0, 30.0, 36.0,
                                     colourFromChromaticity(kSkinNr, kSkinNg, 380.0), 62));
    scene.noiseSigma = 2.0;
    scene.jpegQuality = 85;
    TrackerPtr tracker(hot_test::makeTracker(scene));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), scene, 0.0), TL_SUCCESS);
    ObjectPtr object(tlObjectCreate(tracker.get(), TL_STD));
    tlBox box{};
    box.ix = 160.0;
    box.iy = 120.0;
    box.iwidth = 160.0;
    box.iheight = 160.0;
    box.id = 20.0;
    box.idisp = 6.0;
    tlPoint location{};
    EXPECT_EQ(tlLocateStdObject(tracker.get(), &location, &box, object.get()), TL_LOST)
        << "found at " << location.ix << ", " << location.iy << " d " << location.id;
    // the same box over the hand's range finds it
    box.id = 36.0;
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &location, &box, object.get()), TL_OK);
    EXPECT_NEAR(location.id, 36.0, 0.5);
}

// A far small object (5 cm at d = 12 px: a 6 px blob, on a 12 px patch) is
// under trackLib's 8 px smallest blob and not searched; an object asking
// for a smaller minimum side (tlObject::locateMinSidePx) is found there.
TEST(LocateStdObject, SmallestBlobSideIsTheObjects)
{
    LayeredScene scene = roomScene();
    scene.layers.push_back(rectangle(150.0, 110.0, 6.0, 6.0, 12.0,
                                     colourFromChromaticity(kSkinNr, kSkinNg, 420.0), 61));
    scene.noiseSigma = 2.0;
    TrackerPtr tracker(hot_test::makeTracker(scene));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), scene, 0.0), TL_SUCCESS);
    ObjectPtr object(tlObjectCreate(tracker.get(), TL_STD));
    object->widthCm = object->heightCm = 5.0;
    ASSERT_EQ(object->locateMinSidePx, 0); // trackLib's default
    tlPoint location{};
    EXPECT_EQ(tlLocateStdObject(tracker.get(), &location, nullptr, object.get()), TL_LOST);
    object->locateMinSidePx = 5;
    ASSERT_EQ(tlLocateStdObject(tracker.get(), &location, nullptr, object.get()), TL_OK);
    EXPECT_NEAR(location.ix, 150.0, 2.0);
    EXPECT_NEAR(location.iy, 110.0, 2.0);
    EXPECT_NEAR(location.id, 12.0, 0.5);
    EXPECT_EQ(object->sizePx[0], 6.0); // the object's own blob, not the minimum
}
