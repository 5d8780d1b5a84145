// test_locate_excluding.cpp - tlLocateStdObjectExcluding: a hand-sized blob found past a large same-colour door at about its depth.
#include "layered_scene.h"

#include <tracklib/trackLib.h>

#include <gtest/gtest.h>

#include <memory>

using hot_test::colourFromChromaticity;
using hot_test::Layer;
using hot_test::LayeredScene;
using hot_test::ObjectPtr;
using hot_test::TrackerPtr;

namespace {

const double kSkinNr = 97.0, kSkinNg = 76.0;

// The skinFurniture case: a skin-coloured door (80 x 200 px, d = 18) and a
// hand-sized skin ellipse (24 px across, d = 20: 2 px nearer, inside the
// locate tolerance of 4 px) beside it, on a grey wall 5 m away. The skin
// object is 10 x 10 cm: 20 px at d = 20 with the 10 cm baseline.
struct DoorAndHand {
    LayeredScene scene;
    double doorU = 80.0, doorV = 120.0, doorHalfW = 40.0, doorHalfH = 100.0, doorDisp = 18.0;
    double handU = 220.0, handV = 120.0, handDisp = 20.0;
    DoorAndHand()
    {
        scene.layers.push_back(hot_test::wallLayer(scene, 6.0, cv::Vec3d(125, 130, 135), 11));
        scene.layers.push_back(hot_test::rectangle(doorU, doorV, doorHalfW, doorHalfH, doorDisp,
                                     colourFromChromaticity(kSkinNr, kSkinNg, 420.0), 51));
        scene.layers.push_back(hot_test::ellipse(handU, handV, 12.0, 12.0, handDisp,
                                     colourFromChromaticity(kSkinNr + 2, kSkinNg - 1, 380.0), 52));
        scene.noiseSigma = 2.0;
    }
};

} // namespace

// The premise: the standard search takes the door, whose 100 % filled
// placements beat the round hand's (the hand is shadowed); the door's extent
// covers it whole; excluding that extent at the door's depth finds the hand.
TEST(LocateStdObjectExcluding, FindsTheHandPastTheDoor)
{
    DoorAndHand room;
    TrackerPtr tracker(hot_test::makeTracker(room.scene));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), room.scene, 0.0), TL_SUCCESS);
    ObjectPtr object(tlObjectCreate(tracker.get(), TL_STD)); // skin, 10 x 10 cm
    tlPoint door{};
    tlWindow extent{};
    ASSERT_EQ(tlLocateStdObjectExcluding(tracker.get(), &door, nullptr, object.get(), nullptr, 0, &extent), TL_OK)
        << tlTrackerError(tracker.get());
    // 1 px of disparity: the door is matched at 18, well away from the hand's 20.
    EXPECT_NEAR(door.id, room.doorDisp, 1.0);
    EXPECT_LT(door.ix, room.doorU + room.doorHalfW);
    // The extent covers the door whole (1 px: the noisy skin filter may drop
    // an edge pixel) and overshoots it by at most the share of the 20 px
    // blob that a placement filled at the threshold may hang over its edge,
    // plus 2 px of outline fattening (the mask's dilation, block matching).
    const double overhang = (100.0 - object->locateThreshold) / 100.0 * 20.0 + 2.0;
    EXPECT_LE(extent.x, room.doorU - room.doorHalfW + 1.0);
    EXPECT_GE(extent.x, room.doorU - room.doorHalfW - overhang);
    EXPECT_GE(extent.x + extent.width, room.doorU + room.doorHalfW - 1.0);
    EXPECT_LE(extent.x + extent.width, room.doorU + room.doorHalfW + overhang);
    EXPECT_LE(extent.y, room.doorV - room.doorHalfH + 1.0);
    EXPECT_GE(extent.y, room.doorV - room.doorHalfH - overhang);
    EXPECT_GE(extent.y + extent.height, room.doorV + room.doorHalfH - 1.0);
    EXPECT_LE(extent.y + extent.height, room.doorV + room.doorHalfH + overhang);

    tlBox excluded{};
    excluded.ix = extent.x + extent.width / 2.0;
    excluded.iy = extent.y + extent.height / 2.0;
    excluded.iwidth = extent.width;
    excluded.iheight = extent.height;
    excluded.id = door.id;
    excluded.idisp = 4.0; // the door's depth +- 2 px
    tlPoint hand{};
    ASSERT_EQ(tlLocateStdObjectExcluding(tracker.get(), &hand, nullptr, object.get(), &excluded, 1, &extent), TL_OK)
        << tlTrackerError(tracker.get());
    // 2 px and 0.5 px: tlLocateStdObject's own tolerances on a textured blob
    // (outline fattening; sub-pixel matching on a fronto-parallel surface).
    EXPECT_NEAR(hand.ix, room.handU, 2.0);
    EXPECT_NEAR(hand.iy, room.handV, 2.0);
    EXPECT_NEAR(hand.id, room.handDisp, 0.5);
    // The hand's extent is hand-sized: the 24 px ellipse with the overhang
    // of a threshold-filled placement on either side.
    EXPECT_LE(extent.width, 24.0 + 2.0 * overhang);
    EXPECT_LE(extent.height, 24.0 + 2.0 * overhang);
}

// The exclusion's disparity range is honoured: the door's window excluded
// at the hand's depth only leaves the door; every depth excluded over both
// leaves nothing. Bad arguments are refused.
TEST(LocateStdObjectExcluding, ExcludesOnlyTheGivenDepthsAndRefusesBadArguments)
{
    DoorAndHand room;
    TrackerPtr tracker(hot_test::makeTracker(room.scene));
    ASSERT_TRUE(tracker);
    ASSERT_EQ(hot_test::setScene(tracker.get(), room.scene, 0.0), TL_SUCCESS);
    ObjectPtr object(tlObjectCreate(tracker.get(), TL_STD));
    tlBox excluded{};
    excluded.ix = room.doorU;
    excluded.iy = room.doorV;
    excluded.iwidth = 2.0 * room.doorHalfW + 10.0;
    excluded.iheight = 2.0 * room.doorHalfH + 10.0;
    excluded.id = 24.0; // 22..26: nothing of the door's 18
    excluded.idisp = 4.0;
    tlPoint found{};
    ASSERT_EQ(tlLocateStdObjectExcluding(tracker.get(), &found, nullptr, object.get(), &excluded, 1, nullptr), TL_OK);
    EXPECT_NEAR(found.id, room.doorDisp, 1.0);

    tlBox everything{};
    everything.ix = 160.0;
    everything.iy = 120.0;
    everything.iwidth = 320.0;
    everything.iheight = 240.0; // idisp 0: every depth
    EXPECT_EQ(tlLocateStdObjectExcluding(tracker.get(), &found, nullptr, object.get(), &everything, 1, nullptr),
              TL_LOST);
    EXPECT_EQ(object->status, TL_LOST);

    EXPECT_EQ(tlLocateStdObjectExcluding(tracker.get(), &found, nullptr, object.get(), nullptr, 1, nullptr),
              TL_EINVAL);
    EXPECT_EQ(tlLocateStdObjectExcluding(tracker.get(), &found, nullptr, object.get(), &everything, -1, nullptr),
              TL_EINVAL);
}
