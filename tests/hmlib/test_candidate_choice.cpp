// test_candidate_choice.cpp - which accepted localisation candidate wins (hlmodule::chooseCandidate), on scripted points and extents.
#include "candidate_choice.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

using hlmodule::AcceptedCandidate;

// A candidate at world (x, y, z) [cm], disparity d [px], its blob's extent (x0, y0, w, h) [px].
AcceptedCandidate candidate(double x, double y, double z, double d, int x0, int y0, int w, int h)
{
    AcceptedCandidate c{};
    c.found.wx = x;
    c.found.wy = y;
    c.found.wz = z;
    c.found.id = d;
    c.extent = tlWindow{x0, y0, w, h};
    return c;
}

// The typing left hand of the hard scene's first frame: the hand on the desk
// in front (z 147) and, found in the layer behind it, its bare forearm (z 177),
// whose blob overlaps the hand's in the image, above it. The first-time
// reference (head + (15, -50, -20)) lies at the forearm; the shoulder at
// head + (18, -28, 0).
const tlPoint kHead = [] {
    tlPoint p{};
    p.wx = 5.0;
    p.wy = 125.0;
    p.wz = 195.0;
    return p;
}();
const AcceptedCandidate kHand = candidate(16.0, 73.2, 147.3, 24.4, 165, 198, 55, 33);
const AcceptedCandidate kForearm = candidate(22.7, 76.4, 177.0, 20.3, 180, 176, 36, 34);

tlPoint at(double x, double y, double z)
{
    tlPoint p{};
    p.wx = x;
    p.wy = y;
    p.wz = z;
    return p;
}

const tlPoint kReference = at(kHead.wx + 15.0, kHead.wy - 50.0, kHead.wz - 20.0);
const tlPoint kShoulder = at(kHead.wx + 18.0, kHead.wy - 28.0, kHead.wz);

TEST(CandidateChoice, NoneAcceptedNoneWins)
{
    EXPECT_EQ(hlmodule::chooseCandidate({}, &kReference, &kShoulder), -1);
}

TEST(CandidateChoice, NearestTheReferenceWithoutShoulder)
{
    // The rule as before handLocateArmEnd: the forearm is 6 cm from the
    // reference, the hand 29 cm.
    EXPECT_EQ(hlmodule::chooseCandidate({kHand, kForearm}, &kReference, nullptr), 1);
}

TEST(CandidateChoice, ForearmOverlappingTheHandNeverWins)
{
    EXPECT_EQ(hlmodule::chooseCandidate({kHand, kForearm}, &kReference, &kShoulder), 0);
    EXPECT_EQ(hlmodule::chooseCandidate({kForearm, kHand}, &kReference, &kShoulder), 1);
}

TEST(CandidateChoice, SeparateBlobsStillByTheReference)
{
    // The same forearm's blob moved clear of the hand's in the image (one
    // pixel apart: extents are half-open) is another candidate, and the
    // reference decides.
    AcceptedCandidate apart = kForearm;
    apart.extent.y = kHand.extent.y - apart.extent.height;
    EXPECT_EQ(hlmodule::chooseCandidate({kHand, apart}, &kReference, &kShoulder), 1);
}

TEST(CandidateChoice, ArmEndAmongThreeOnOneArm)
{
    // Elbow, forearm and hand overlapping in a chain: only the hand, the
    // farthest from the shoulder, is no other's forearm.
    const AcceptedCandidate elbow = candidate(24.0, 85.0, 190.0, 19.0, 190, 160, 30, 30);
    EXPECT_EQ(hlmodule::chooseCandidate({elbow, kForearm, kHand}, &kReference, &kShoulder), 2);
}

TEST(CandidateChoice, SurfaceFarBehindTheHandIsNotItsArm)
{
    // Waving under JPEG (scene seed 4), as one frame placed them: the raised
    // right hand (d 19.0 px) and, the same blob in the image, a skin-coloured
    // wall patch 66 cm behind it (d 14.2 px), farther from the shoulder. As
    // one arm the patch is the arm's end and wins; 45 cm apart at most, the
    // hand is no forearm and wins by the reference.
    const tlPoint head = at(0.0, 150.0, 200.0);
    const tlPoint shoulder = at(head.wx - 18.0, head.wy - 28.0, head.wz);
    const tlPoint reference = at(head.wx - 15.0, head.wy - 50.0, head.wz - 20.0);
    const AcceptedCandidate hand = candidate(-35.0, 148.0, 188.0, 19.0, 92, 35, 8, 8);
    const AcceptedCandidate patch = candidate(-44.0, 160.0, 253.0, 14.2, 94, 31, 6, 6);
    EXPECT_EQ(hlmodule::chooseCandidate({hand, patch}, &reference, &shoulder), 1);
    EXPECT_EQ(hlmodule::chooseCandidate({hand, patch}, &reference, &shoulder, 45.0), 0);
    // The typing forearm, 31 cm behind its hand, is still one arm with it.
    EXPECT_EQ(hlmodule::chooseCandidate({kHand, kForearm}, &kReference, &kShoulder, 45.0), 0);
}

TEST(CandidateChoice, NearestTheCameraWithoutReference)
{
    const AcceptedCandidate poster = candidate(0.0, 150.0, 450.0, 10.0, 10, 10, 20, 20);
    const AcceptedCandidate face = candidate(5.0, 125.0, 195.0, 18.5, 150, 60, 20, 25);
    EXPECT_EQ(hlmodule::chooseCandidate({poster, face}, nullptr, nullptr), 1);
}

} // namespace
