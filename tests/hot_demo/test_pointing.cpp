// test_pointing.cpp - the pointing ray meets the board where geometry says it must.
#include "pointing.h"

#include <gtest/gtest.h>

using namespace hot::demo;

TEST(Pointing, RayHitsTheDefaultBoardAtTheExpectedPoint)
{
    const BoardConfig board; // Z = -50, 400 x 300, centred at (0, 150)
    // Shoulder 250 cm in front of the board plane, aiming at (100, 200, -50).
    const Eigen::Vector3d shoulder(-18.0, 125.0, 200.0);
    const Eigen::Vector3d target(100.0, 200.0, -50.0);
    const Eigen::Vector3d hand = shoulder + 0.25 * (target - shoulder);
    const auto hit = intersectBoard(shoulder, hand, board);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR((hit->point - target).norm(), 0.0, 1e-9);
    EXPECT_TRUE(hit->onBoard);
    // Seen by the person facing the board, world +X is their left: u < 0.5.
    EXPECT_NEAR(hit->boardUv.x(), 0.5 - 100.0 / 400.0, 1e-9);
    EXPECT_NEAR(hit->boardUv.y(), 0.5 - 50.0 / 300.0, 1e-9);
}

TEST(Pointing, OffTheBoardParallelAndBackwards)
{
    const BoardConfig board;
    const Eigen::Vector3d shoulder(0.0, 125.0, 200.0);
    const auto off = intersectBoard(shoulder, shoulder + Eigen::Vector3d(-60.0, 0.0, -20.0), board);
    ASSERT_TRUE(off.has_value());
    EXPECT_FALSE(off->onBoard); // hits the plane 750 cm to the side
    EXPECT_FALSE(intersectBoard(shoulder, shoulder + Eigen::Vector3d(50.0, 0.0, 0.0), board));
    EXPECT_FALSE(intersectBoard(shoulder, shoulder + Eigen::Vector3d(0.0, 0.0, 40.0), board));
}

TEST(Pointing, RightArmNeedsTrackedHeadAndExtendedArm)
{
    FrameReport r;
    r.head.status = "ok";
    r.head.world = {0.0, 150.0, 200.0};
    r.rightHand.status = "ok";
    const PointingConfig config;
    const Eigen::Vector3d shoulder = rightShoulder(r.head.world, config);
    r.rightHand.world = shoulder + Eigen::Vector3d(0.0, -20.0, -5.0); // arm resting
    EXPECT_FALSE(rightArmPointing(r, BoardConfig{}, config));
    r.rightHand.world = shoulder + Eigen::Vector3d(0.0, 0.0, -55.0); // straight at the board
    const auto hit = rightArmPointing(r, BoardConfig{}, config);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->point.x(), shoulder.x(), 1e-9);
    EXPECT_NEAR(hit->point.y(), shoulder.y(), 1e-9);
    r.rightHand.status = "lost";
    EXPECT_FALSE(rightArmPointing(r, BoardConfig{}, config));
}
