// test_track.cpp - standard tracking (tlTrackStdObject, tlTrackWindow) over rendered sequences with known motion.
#include "layered_scene.h"

#include <tracklib/trackLib.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

using hot_test::colourFromChromaticity;
using hot_test::Layer;
using hot_test::LayeredScene;
using hot_test::ObjectPtr;
using hot_test::TrackerPtr;

namespace {

const double kFrameMs = 1000.0 / 15.0; // the seed's camera rate

// A skin square 12 cm wide moving with constant image velocity, in a room
// with a grey wall and a skin-coloured distractor at another depth (a second
// hand 40 cm behind, which the path crosses).
struct MovingBlob {
    double startU = 70.0, startV = 100.0, startDisp = 30.0;
    double stepU = 7.0, stepV = 2.0, stepDisp = -0.3; // per frame [px]

    double u(int frame) const { return startU + stepU * frame; }
    double v(int frame) const { return startV + stepV * frame; }
    double disp(int frame) const { return startDisp + stepDisp * frame; }

    LayeredScene scene(int frame, bool visible = true) const
    {
        LayeredScene scene;
        scene.layers.push_back(hot_test::wallLayer(scene, 6.0, cv::Vec3d(125, 130, 135), 11));
        Layer distractor;
        distractor.centreU = 170.0;
        distractor.centreV = 125.0;
        distractor.halfWidth = 14.0;
        distractor.halfHeight = 14.0;
        distractor.disparity = 15.0;
        distractor.colourBgr = colourFromChromaticity(95.0, 77.0, 380.0);
        distractor.textureSeed = 12;
        scene.layers.push_back(distractor);
        if (visible) {
            Layer blob;
            blob.centreU = u(frame);
            blob.centreV = v(frame);
            // 12 cm at disparity d with a 10 cm baseline is 1.2 d px wide
            blob.halfWidth = blob.halfHeight = 0.6 * disp(frame);
            blob.disparity = disp(frame);
            blob.colourBgr = colourFromChromaticity(97.0, 76.0, 450.0);
            blob.textureSeed = 13; // the texture moves with the object
            scene.layers.push_back(blob);
        }
        scene.noiseSigma = 2.0;
        scene.noiseSeed = 100 + static_cast<unsigned>(frame); // fresh sensor noise every frame
        scene.jpegQuality = 80;
        return scene;
    }
};

struct Fixture {
    MovingBlob motion;
    TrackerPtr tracker;
    ObjectPtr object;
    tlPoint location{};

    Fixture()
    {
        tracker.reset(hot_test::makeTracker(motion.scene(0)));
        object.reset(tlObjectCreate(tracker.get(), TL_STD));
        object->widthCm = object->heightCm = 12.0;
    }
    int show(int frame, bool visible = true)
    {
        return hot_test::setScene(tracker.get(), motion.scene(frame, visible), frame * kFrameMs);
    }
    int locate(int frame)
    {
        show(frame);
        return tlLocateStdObject(tracker.get(), &location, nullptr, object.get());
    }
    int track(int frame, bool visible = true)
    {
        show(frame, visible);
        return tlTrackStdObject(tracker.get(), &location, object.get());
    }
};

} // namespace

// 15 frames of known motion (7 px/frame across, 2 down, receding 0.3 px of
// disparity a frame), sensor noise and JPEG on: the track stays TL_OK and
// every frame is within tolerance of the truth.
TEST(TrackStdObject, FollowsABlobWithKnownMotion)
{
    Fixture fixture;
    ASSERT_TRUE(fixture.tracker);
    ASSERT_EQ(fixture.locate(0), TL_OK) << tlTrackerError(fixture.tracker.get());
    double worstImage = 0.0, worstDisp = 0.0;
    for (int frame = 1; frame < 15; ++frame) {
        ASSERT_EQ(fixture.track(frame), TL_OK) << "frame " << frame;
        const tlPoint &p = fixture.location;
        const double imageError = std::hypot(p.ix - fixture.motion.u(frame), p.iy - fixture.motion.v(frame));
        const double dispError = std::abs(p.id - fixture.motion.disp(frame));
        worstImage = std::max(worstImage, imageError);
        worstDisp = std::max(worstDisp, dispError);
        // 2 px: as for localisation, the JPEG outline and matcher fattening at
        // the occluding edges; the blob crosses the distractor's column.
        EXPECT_LE(imageError, 2.0) << "frame " << frame;
        // 0.5 px: sub-pixel matching on texture, as in test_locate.
        EXPECT_LE(dispError, 0.5) << "frame " << frame;
        EXPECT_EQ(fixture.object->missCount, 0);
        EXPECT_GE(fixture.object->confidence, fixture.object->trackThreshold);
        EXPECT_DOUBLE_EQ(fixture.object->timeMs, frame * kFrameMs);
    }
    RecordProperty("worst_image_error_px", std::to_string(worstImage));
    RecordProperty("worst_disparity_error_px", std::to_string(worstDisp));
    // The image velocity has converged on the true one (px/s); 15 % for the
    // light damping and per-frame measurement noise.
    const double trueSpeedU = fixture.motion.stepU * 1000.0 / kFrameMs;
    EXPECT_NEAR(fixture.object->velocity[0], trueSpeedU, 0.15 * trueSpeedU);
    // The window follows the prediction and is clipped to the image.
    const tlWindow &window = fixture.object->window;
    EXPECT_GE(window.x, 0);
    EXPECT_LE(window.x + window.width, 320);
    EXPECT_LE(window.width, 120); // (12 + 2 x 15) cm at d ~ 26: ~110 px, not the frame
}

// The window is the object's size plus the margin at the predicted position,
// scaled by occludedWinScale once occluded.
TEST(TrackWindow, PredictsAndGrowsWhenOccluded)
{
    Fixture fixture;
    ASSERT_TRUE(fixture.tracker);
    ASSERT_EQ(fixture.locate(0), TL_OK);
    tlObject object = *fixture.object;
    object.location.ix = 150.0;
    object.location.iy = 120.0;
    object.location.id = 20.0;
    object.velocity[0] = 30.0; // px/s
    object.velocity[1] = -15.0;
    object.velocity[2] = 0.0;
    object.timeMs = 1000.0;
    object.widthCm = 10.0;
    object.heightCm = 6.0;
    object.trackWinExtraCm = 5.0;
    tlWindow window;
    ASSERT_EQ(tlTrackWindow(fixture.tracker.get(), &object, 1500.0, &window), TL_SUCCESS);
    // predicted centre (165, 112.5); 20 x 16 cm at d = 20, b = 10: 40 x 32 px
    EXPECT_EQ(window.x, 145);
    EXPECT_EQ(window.width, 40);
    EXPECT_EQ(window.y, 96);
    EXPECT_EQ(window.height, 33); // [96.5, 128.5] rounded out
    object.status = TL_OCCLUDED;
    ASSERT_EQ(tlTrackWindow(fixture.tracker.get(), &object, 1500.0, &window), TL_SUCCESS);
    EXPECT_EQ(window.x, 125);
    EXPECT_EQ(window.width, 80);
    object.status = TL_LOST;
    EXPECT_EQ(tlTrackWindow(fixture.tracker.get(), &object, 1500.0, &window), TL_EINVAL);
}

// Gone for one frame: TL_OCCLUDED, and the next window is larger; back the
// frame after (where the motion carried it): TL_OK again, on the truth.
TEST(TrackStdObject, OneFrameOcclusionRecovers)
{
    Fixture fixture;
    ASSERT_TRUE(fixture.tracker);
    ASSERT_EQ(fixture.locate(0), TL_OK);
    for (int frame = 1; frame <= 3; ++frame)
        ASSERT_EQ(fixture.track(frame), TL_OK);
    const tlWindow seenWindow = fixture.object->window;
    EXPECT_EQ(fixture.track(4, false), TL_OCCLUDED);
    EXPECT_EQ(fixture.object->status, TL_OCCLUDED);
    EXPECT_EQ(fixture.object->missCount, 1);
    tlWindow nextWindow;
    ASSERT_EQ(tlTrackWindow(fixture.tracker.get(), fixture.object.get(), 5 * kFrameMs, &nextWindow),
              TL_SUCCESS);
    // occludedWinScale 2: about twice as wide (clipping at the image edge aside)
    EXPECT_GE(nextWindow.width, 1.7 * seenWindow.width);
    EXPECT_GE(nextWindow.height, 1.7 * seenWindow.height);
    ASSERT_EQ(fixture.track(5), TL_OK);
    EXPECT_EQ(fixture.object->missCount, 0);
    EXPECT_LE(std::hypot(fixture.location.ix - fixture.motion.u(5),
                         fixture.location.iy - fixture.motion.v(5)),
              2.0);
    EXPECT_NEAR(fixture.location.id, fixture.motion.disp(5), 0.5);
}

// Gone for two frames: TL_OCCLUDED, then TL_LOST; tracking a lost object
// does nothing and says so.
TEST(TrackStdObject, TwoMissesAreLost)
{
    Fixture fixture;
    ASSERT_TRUE(fixture.tracker);
    ASSERT_EQ(fixture.locate(0), TL_OK);
    ASSERT_EQ(fixture.track(1), TL_OK);
    EXPECT_EQ(fixture.track(2, false), TL_OCCLUDED);
    EXPECT_EQ(fixture.track(3, false), TL_LOST)
        << "found at " << fixture.location.ix << ", " << fixture.location.iy << " d "
        << fixture.location.id << " fill " << fixture.object->confidence << " size "
        << fixture.object->sizePx[0] << " window " << fixture.object->window.x << ","
        << fixture.object->window.y << " " << fixture.object->window.width << "x"
        << fixture.object->window.height;
    EXPECT_EQ(fixture.object->status, TL_LOST);
    EXPECT_EQ(fixture.object->missCount, 2);
    EXPECT_EQ(fixture.track(4), TL_LOST);
    // located again, it is tracked again
    ASSERT_EQ(fixture.locate(5), TL_OK);
    EXPECT_EQ(fixture.track(6), TL_OK);
}

TEST(TrackStdObject, RejectsAnObjectNeverLocated)
{
    Fixture fixture;
    ASSERT_TRUE(fixture.tracker);
    fixture.show(0);
    EXPECT_EQ(tlTrackStdObject(fixture.tracker.get(), &fixture.location, fixture.object.get()),
              TL_EINVAL);
    EXPECT_EQ(tlTrack(fixture.tracker.get(), &fixture.location, TL_STD, fixture.object.get(), nullptr),
              TL_EINVAL);
}

// The trace (tlTrackerSetTrace) says what each search measured: the
// locate's peak and its blob; then each track's prediction, range and
// histogram, then the blob kept (or why it missed);
// tracking with it set gives the same track as without, and cleared it
// receives nothing.
TEST(TrackStdObject, TraceSaysWhatEachSearchMeasured)
{
    std::vector<std::string> lines;
    auto collect = [](void *user, const char *line) { static_cast<std::vector<std::string> *>(user)->push_back(line); };
    Fixture traced, plain;
    ASSERT_TRUE(traced.tracker && plain.tracker);
    tlTrackerSetTrace(traced.tracker.get(), collect, &lines);
    ASSERT_EQ(traced.locate(0), TL_OK);
    ASSERT_EQ(plain.locate(0), TL_OK);
    EXPECT_EQ(traced.location.id, plain.location.id);
    // the locate's one peak: the blob it gave and what judged it a surface
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NE(lines[0].find("locate type "), std::string::npos) << lines[0];
    EXPECT_NE(lines[0].find(": found on its box"), std::string::npos) << lines[0];
    lines.clear();
    for (int frame = 1; frame <= 3; ++frame) {
        ASSERT_EQ(traced.track(frame), TL_OK);
        ASSERT_EQ(plain.track(frame), TL_OK);
        EXPECT_EQ(traced.location.ix, plain.location.ix);
        EXPECT_EQ(traced.location.iy, plain.location.iy);
        EXPECT_EQ(traced.location.id, plain.location.id);
    }
    // two lines a kept frame: the histogram's, then the blob's
    ASSERT_EQ(lines.size(), 6u);
    EXPECT_NE(lines[0].find("predicted ("), std::string::npos) << lines[0];
    EXPECT_NE(lines[0].find("histogram "), std::string::npos) << lines[0];
    EXPECT_NE(lines[1].find(": kept"), std::string::npos) << lines[1];
    // the object gone: the blob's miss is said
    EXPECT_EQ(traced.track(4, false), TL_OCCLUDED);
    ASSERT_GT(lines.size(), 6u);
    EXPECT_EQ(lines.back().find("blob (") == std::string::npos || lines.back().find(": kept") == std::string::npos,
              true)
        << lines.back();
    const std::size_t before = lines.size();
    tlTrackerSetTrace(traced.tracker.get(), nullptr, &lines);
    traced.track(5);
    EXPECT_EQ(lines.size(), before);
}
