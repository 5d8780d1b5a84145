// test_utility.cpp - image <-> world conversions (CONTRACTS.md section 1), boxes, scales and point helpers.
#include <tracklib/trackLib.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace {

constexpr double kPi = 3.14159265358979323846;
// Conversions are closed-form double arithmetic on values of order 1e3, so a
// round trip loses only a few ulps: 1e-9 is far above rounding, far below any
// real error (a wrong sign or a missing cos t shows up as centimetres).
constexpr double kRoundTrip = 1e-9;

tlRectified makeGeometry(double tiltDeg, double heightCm)
{
    tlRectified geometry{};
    geometry.width = 320;
    geometry.height = 240;
    geometry.focalPx = 400.0;
    geometry.cx = 161.5;
    geometry.cy = 118.25;
    geometry.baselineCm = 12.0;
    geometry.cameraHeightCm = heightCm;
    geometry.cameraTiltDeg = tiltDeg;
    return geometry;
}

struct TrackerDeleter {
    void operator()(tlTracker *tracker) const { tlTrackerDestroy(tracker); }
};
using TrackerPtr = std::unique_ptr<tlTracker, TrackerDeleter>;

TrackerPtr makeTracker(double tiltDeg, double heightCm)
{
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    tlCalib calib;
    tlCalibRectifiedPair(&calib, 320, 240, 400.0, 12.0, heightCm, tiltDeg);
    EXPECT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS) << tlTrackerError(tracker.get());
    return tracker;
}

tlPoint imagePoint(double u, double v, double d)
{
    tlPoint point{};
    point.ix = u;
    point.iy = v;
    point.id = d;
    return point;
}

} // namespace

class TiltAndHeight : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(TiltAndHeight, ImageToWorldToImageRoundTrips)
{
    const tlRectified geometry = makeGeometry(GetParam().first, GetParam().second);
    for (double u : {0.0, 37.5, 160.0, 319.0})
        for (double v : {0.0, 100.25, 239.0})
            for (double d : {2.0, 17.3, 60.0}) {
                const tlPoint original = imagePoint(u, v, d);
                tlPoint world = original;
                ASSERT_EQ(tlImage2WorldGeom(&geometry, &original, &world), TL_SUCCESS);
                tlPoint back = tlPointMake(world.wx, world.wy, world.wz);
                ASSERT_EQ(tlWorld2ImageGeom(&geometry, &back, &back), TL_SUCCESS);
                EXPECT_NEAR(back.ix, u, kRoundTrip);
                EXPECT_NEAR(back.iy, v, kRoundTrip);
                EXPECT_NEAR(back.id, d, kRoundTrip);
            }
}

TEST_P(TiltAndHeight, WorldToImageToWorldRoundTrips)
{
    const tlRectified geometry = makeGeometry(GetParam().first, GetParam().second);
    for (double X : {-50.0, 0.0, 33.3})
        for (double Y : {20.0, 110.0, 180.0})
            for (double Z : {80.0, 150.0, 400.0}) {
                tlPoint point = tlPointMake(X, Y, Z);
                ASSERT_EQ(tlWorld2ImageGeom(&geometry, &point, &point), TL_SUCCESS);
                tlPoint back = imagePoint(point.ix, point.iy, point.id);
                ASSERT_EQ(tlImage2WorldGeom(&geometry, &back, &back), TL_SUCCESS);
                EXPECT_NEAR(back.wx, X, kRoundTrip);
                EXPECT_NEAR(back.wy, Y, kRoundTrip);
                EXPECT_NEAR(back.wz, Z, kRoundTrip);
            }
}

INSTANTIATE_TEST_SUITE_P(Rigs, TiltAndHeight,
                         ::testing::Values(std::make_pair(0.0, 120.0), std::make_pair(15.0, 120.0),
                                           std::make_pair(-10.0, 95.0), std::make_pair(30.0, 250.0)));

TEST(Utility, OpticalAxisAtTiltZeroIsAtCameraHeight)
{
    const tlRectified geometry = makeGeometry(0.0, 120.0);
    const double depthCm = 150.0;
    const double d = geometry.focalPx * geometry.baselineCm / depthCm;
    tlPoint point = imagePoint(geometry.cx, geometry.cy, d);
    ASSERT_EQ(tlImage2WorldGeom(&geometry, &point, &point), TL_SUCCESS);
    EXPECT_NEAR(point.wx, 0.0, kRoundTrip);
    EXPECT_NEAR(point.wy, 120.0, kRoundTrip);
    EXPECT_NEAR(point.wz, depthCm, kRoundTrip);
}

TEST(Utility, MatchesTheContractFormulaAtATilt)
{
    // An independent evaluation of CONTRACTS.md section 1 at tilt 15 deg.
    const tlRectified geometry = makeGeometry(15.0, 130.0);
    const double u = 250.0, v = 40.0, d = 20.0;
    const double z = 400.0 * 12.0 / d, x = (u - 161.5) * z / 400.0, y = (v - 118.25) * z / 400.0;
    const double t = 15.0 * kPi / 180.0;
    tlPoint point = imagePoint(u, v, d);
    ASSERT_EQ(tlImage2WorldGeom(&geometry, &point, &point), TL_SUCCESS);
    EXPECT_NEAR(point.wx, x, kRoundTrip);
    EXPECT_NEAR(point.wy, 130.0 - (y * std::cos(t) + z * std::sin(t)), kRoundTrip);
    EXPECT_NEAR(point.wz, z * std::cos(t) - y * std::sin(t), kRoundTrip);
}

TEST(Utility, LookingStraightDownSeesTheFloorBelow)
{
    // Tilt 90: the optical axis points at the floor; a point at depth h on it
    // is the floor point straight below the camera, and image "up" (v < cy)
    // is world +Z (away from the camera).
    const tlRectified geometry = makeGeometry(90.0, 120.0);
    const double d = geometry.focalPx * geometry.baselineCm / 120.0;
    tlPoint floor = imagePoint(geometry.cx, geometry.cy, d);
    ASSERT_EQ(tlImage2WorldGeom(&geometry, &floor, &floor), TL_SUCCESS);
    EXPECT_NEAR(floor.wx, 0.0, kRoundTrip);
    EXPECT_NEAR(floor.wy, 0.0, kRoundTrip);
    EXPECT_NEAR(floor.wz, 0.0, kRoundTrip);
    tlPoint ahead = imagePoint(geometry.cx, geometry.cy - 100.0, d);
    ASSERT_EQ(tlImage2WorldGeom(&geometry, &ahead, &ahead), TL_SUCCESS);
    EXPECT_NEAR(ahead.wy, 0.0, kRoundTrip);
    EXPECT_NEAR(ahead.wz, 100.0 * 120.0 / 400.0, kRoundTrip);
}

TEST(Utility, RejectsPointsWithoutDepthOrBehindTheCamera)
{
    const tlRectified geometry = makeGeometry(0.0, 120.0);
    tlPoint noDisparity = imagePoint(10, 10, 0.0);
    EXPECT_EQ(tlImage2WorldGeom(&geometry, &noDisparity, &noDisparity), TL_EINVAL);
    tlPoint invalid = imagePoint(10, 10, TL_DISP_INVALID);
    EXPECT_EQ(tlImage2WorldGeom(&geometry, &invalid, &invalid), TL_EINVAL);
    tlPoint behind = tlPointMake(0, 120, -30);
    EXPECT_EQ(tlWorld2ImageGeom(&geometry, &behind, &behind), TL_EINVAL);
    TrackerPtr uncalibrated(tlTrackerCreate(nullptr));
    tlPoint point = imagePoint(10, 10, 5);
    EXPECT_EQ(tlImage2World(uncalibrated.get(), &point, &point), TL_ENOCALIB);
    EXPECT_EQ(tlWorld2Image(uncalibrated.get(), &point, &point), TL_ENOCALIB);
}

TEST(Utility, TrackerConversionsUseItsCalibration)
{
    TrackerPtr tracker = makeTracker(12.0, 140.0);
    tlRectified geometry;
    ASSERT_EQ(tlTrackerGeometry(tracker.get(), &geometry), TL_SUCCESS);
    EXPECT_DOUBLE_EQ(geometry.focalPx, 400.0);
    EXPECT_DOUBLE_EQ(geometry.baselineCm, 12.0);
    EXPECT_DOUBLE_EQ(geometry.cx, 159.5); // image centre, pixel-centre convention
    EXPECT_DOUBLE_EQ(geometry.cy, 119.5);
    tlPoint viaTracker = imagePoint(200, 50, 30), viaGeometry = viaTracker;
    ASSERT_EQ(tlImage2World(tracker.get(), &viaTracker, &viaTracker), TL_SUCCESS);
    ASSERT_EQ(tlImage2WorldGeom(&geometry, &viaGeometry, &viaGeometry), TL_SUCCESS);
    EXPECT_DOUBLE_EQ(viaTracker.wx, viaGeometry.wx);
    EXPECT_DOUBLE_EQ(viaTracker.wy, viaGeometry.wy);
    EXPECT_DOUBLE_EQ(viaTracker.wz, viaGeometry.wz);
}

TEST(Utility, ScaleMatchesTwoProjectedPoints)
{
    // A horizontal segment of L cm at depth z projects to L f / z px; the
    // scale functions must give the same length from the disparity alone.
    const tlRectified geometry = makeGeometry(0.0, 120.0);
    const double lengthCm = 25.0;
    tlPoint a = tlPointMake(-5.0, 120.0, 180.0), b = tlPointMake(-5.0 + lengthCm, 120.0, 180.0);
    ASSERT_EQ(tlWorld2ImageGeom(&geometry, &a, &a), TL_SUCCESS);
    ASSERT_EQ(tlWorld2ImageGeom(&geometry, &b, &b), TL_SUCCESS);
    const double projectedPx = tlDistanceBetween(&a, &b);
    EXPECT_NEAR(tlScaleWorld2Image(&geometry, lengthCm, a.id), projectedPx, kRoundTrip);
    EXPECT_NEAR(tlScaleImage2World(&geometry, projectedPx, a.id), lengthCm, kRoundTrip);
}

TEST(Utility, BoxesAgreeWithPointConversions)
{
    TrackerPtr tracker = makeTracker(10.0, 120.0);
    tlRectified geometry;
    ASSERT_EQ(tlTrackerGeometry(tracker.get(), &geometry), TL_SUCCESS);
    tlBox box = tlBoxMake(12.0, 95.0, 160.0, 20.0, 30.0, 16.0);
    ASSERT_EQ(tlBox2Image(tracker.get(), &box), TL_SUCCESS);

    tlPoint centre = tlPointMake(12.0, 95.0, 160.0);
    ASSERT_EQ(tlWorld2ImageGeom(&geometry, &centre, &centre), TL_SUCCESS);
    EXPECT_NEAR(box.ix, centre.ix, kRoundTrip);
    EXPECT_NEAR(box.iy, centre.iy, kRoundTrip);
    EXPECT_NEAR(box.id, centre.id, kRoundTrip);
    EXPECT_NEAR(box.iwidth, 20.0 * centre.id / geometry.baselineCm, kRoundTrip);
    EXPECT_NEAR(box.iheight, 30.0 * centre.id / geometry.baselineCm, kRoundTrip);
    // Near and far faces along the optical axis, 8 cm either side of the centre depth.
    const double k = geometry.focalPx * geometry.baselineCm, zc = k / centre.id;
    EXPECT_NEAR(box.idisp, k / (zc - 8.0) - k / (zc + 8.0), kRoundTrip);

    tlBox back = box;
    back.wx = back.wy = back.wz = back.wwidth = back.wheight = back.wdepth = 0.0;
    ASSERT_EQ(tlBox2World(tracker.get(), &back), TL_SUCCESS);
    EXPECT_NEAR(back.wx, 12.0, kRoundTrip);
    EXPECT_NEAR(back.wy, 95.0, kRoundTrip);
    EXPECT_NEAR(back.wz, 160.0, kRoundTrip);
    EXPECT_NEAR(back.wwidth, 20.0, kRoundTrip);
    EXPECT_NEAR(back.wheight, 30.0, kRoundTrip);
    EXPECT_NEAR(back.wdepth, 16.0, kRoundTrip);

    tlBox flat = tlBoxMake(0, 120, 100, 10, 10, 0);
    ASSERT_EQ(tlBox2Image(tracker.get(), &flat), TL_SUCCESS);
    EXPECT_EQ(flat.idisp, 0.0);
    ASSERT_EQ(tlBox2World(tracker.get(), &flat), TL_SUCCESS);
    EXPECT_EQ(flat.wdepth, 0.0);
}

TEST(Utility, SameObjectUsesTheWorldDistance)
{
    TrackerPtr tracker = makeTracker(0.0, 120.0);
    const double minDist = tlTrackerParams(tracker.get())->minDistCm; // 15 cm
    tlRectified geometry;
    ASSERT_EQ(tlTrackerGeometry(tracker.get(), &geometry), TL_SUCCESS);
    tlPoint a = tlPointMake(0.0, 120.0, 150.0);
    tlPoint near = tlPointMake(minDist * 0.9, 120.0, 150.0);
    tlPoint far = tlPointMake(minDist * 1.1, 120.0, 150.0);
    EXPECT_EQ(tlSameObject(tracker.get(), &a, &near), 1);
    EXPECT_EQ(tlSameObject(tracker.get(), &a, &far), 0);
    // The same points known only by their image position.
    for (tlPoint *point : {&a, &near, &far}) {
        ASSERT_EQ(tlWorld2ImageGeom(&geometry, point, point), TL_SUCCESS);
        point->wx = point->wy = point->wz = 0.0;
    }
    EXPECT_EQ(tlSameObject(tracker.get(), &a, &near), 1);
    EXPECT_EQ(tlSameObject(tracker.get(), &a, &far), 0);
    // Same image position, but one 40 cm further away: different objects.
    tlPoint behind = a;
    behind.id = geometry.focalPx * geometry.baselineCm / 190.0;
    EXPECT_EQ(tlSameObject(tracker.get(), &a, &behind), 0);
}

TEST(Utility, SameObjectWithoutCalibrationComparesImagePositions)
{
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    // At d = 30, the seed's TL_SCALE_W2I(15 cm) is 6 + 30 * 15 / 30 = 21 px.
    tlPoint a = imagePoint(100, 100, 30), close = imagePoint(115, 110, 31);
    tlPoint apart = imagePoint(130, 100, 30), deeper = imagePoint(100, 100, 33);
    EXPECT_EQ(tlSameObject(tracker.get(), &a, &close), 1);
    EXPECT_EQ(tlSameObject(tracker.get(), &a, &apart), 0);
    EXPECT_EQ(tlSameObject(tracker.get(), &a, &deeper), 0);
}

TEST(Utility, DistanceAndCopy)
{
    tlPoint a = imagePoint(3, 4, 10), b = imagePoint(0, 0, 50);
    EXPECT_DOUBLE_EQ(tlDistanceBetween(&a, &b), 5.0); // disparity ignored
    tlPoint copy{};
    tlCopyPoint(&a, &copy);
    EXPECT_EQ(copy.ix, 3.0);
    EXPECT_EQ(copy.iy, 4.0);
    EXPECT_EQ(copy.id, 10.0);
}
