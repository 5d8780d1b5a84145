// test_scene.cpp - the synthetic scene renderer: geometry of the truth, image/truth agreement, scripts, files.
#include "scene/scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace hs = hot::scene;
using Eigen::Vector3d;

namespace {

// The seed's skin box (tlFilter.h), 0-255 normalised colour.
constexpr double kNrMin = 85, kNrMax = 110, kNgMin = 70, kNgMax = 83;

hs::SceneOptions options(const std::string &scenario)
{
    hs::SceneOptions o;
    o.scenario = scenario;
    return o;
}

/// CONTRACTS.md section 1, written out independently of the library: a
/// rectified (u, v, d) -> camera point -> world point.
Vector3d contractWorld(const hs::RigCalibration &rig, double u, double v, double d)
{
    const double z = rig.rectFocalPx * rig.rectBaselineCm / d;
    const double x = (u - rig.rectCx) * z / rig.rectFocalPx, y = (v - rig.rectCy) * z / rig.rectFocalPx;
    const double t = rig.cameraTiltDeg * M_PI / 180, h = rig.cameraHeightCm;
    return Vector3d(x, h - (y * std::cos(t) + z * std::sin(t)), z * std::cos(t) - y * std::sin(t));
}

/// Centroid (u, v) and count of the pixels of `ids` equal to a or b.
cv::Point3d idCentroid(const cv::Mat &ids, hs::ObjectId a, hs::ObjectId b)
{
    double su = 0, sv = 0, n = 0;
    for (int y = 0; y < ids.rows; ++y)
        for (int x = 0; x < ids.cols; ++x) {
            const auto id = static_cast<hs::ObjectId>(ids.at<uchar>(y, x));
            if (id == a || id == b) { su += x; sv += y; n += 1; }
        }
    return n > 0 ? cv::Point3d(su / n, sv / n, n) : cv::Point3d(0, 0, 0);
}

/// Sum of squared differences of the (2r+1)^2 patches at (x, y) in a and (x - d, y) in b.
double patchSsd(const cv::Mat &a, const cv::Mat &b, int x, int y, int d, int r)
{
    cv::Mat pa, pb;
    a(cv::Rect(x - r, y - r, 2 * r + 1, 2 * r + 1)).convertTo(pa, CV_32F);
    b(cv::Rect(x - d - r, y - r, 2 * r + 1, 2 * r + 1)).convertTo(pb, CV_32F);
    return cv::norm(pa, pb, cv::NORM_L2SQR);
}

/// Fraction of the pixels of `image` under `mask` whose normalised colour is in the seed's skin box.
double skinBoxFraction(const cv::Mat &image, const cv::Mat &mask)
{
    int inside = 0, total = 0;
    for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.cols; ++x) {
            if (!mask.at<uchar>(y, x)) continue;
            const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
            const double sum = bgr[0] + bgr[1] + bgr[2];
            if (sum <= 0) continue;
            const double nr = 255.0 * bgr[2] / sum, ng = 255.0 * bgr[1] / sum;
            ++total;
            if (nr >= kNrMin && nr <= kNrMax && ng >= kNgMin && ng <= kNgMax) ++inside;
        }
    return total > 0 ? static_cast<double>(inside) / total : -1.0;
}

}  // namespace

// The truth (u, v, d) of the head is the rig's projection of its world centroid:
// back through the CONTRACTS formula we get the world point again (1e-6 cm:
// double arithmetic only), for the ideal rig, a tilted higher rig and the real lens.
TEST(Scene, TruthImagePositionMatchesTheRigModel)
{
    for (int variant = 0; variant < 3; ++variant) {
        hs::SceneOptions o = options("walking");
        if (variant == 1) { o.tiltDeg = 15; o.cameraHeightCm = 160; }
        if (variant == 2) o.realLens = true;
        const hs::SceneRenderer renderer(o);
        const hs::RigCalibration &rig = renderer.calibration();
        for (double tMs : {0.0, 1300.0, 2700.0}) {
            const hs::Truth truth = renderer.truthAt(tMs);
            for (const hs::ObjectTruth *object : {&truth.head, &truth.rightHand, &truth.leftHand}) {
                const Vector3d back = contractWorld(rig, object->u, object->v, object->d);
                EXPECT_NEAR((back - object->world).norm(), 0.0, 1e-6) << "variant " << variant;
                EXPECT_NEAR((rig.unproject(rig.project(object->world)) - object->world).norm(), 0.0, 1e-6);
                EXPECT_GT(object->d, 0.0);
            }
        }
    }
}

// The head's pixels in the truth id map (skin and hair) are centred on the
// truth (u, v): within 1 px (the perspective image of an ellipsoid's centre is
// off its outline's centroid by well under a pixel at 2 m).
TEST(Scene, HeadPixelsSurroundTheTruthPosition)
{
    for (bool tilted : {false, true}) {
        hs::SceneOptions o = options("still");
        if (tilted) o.tiltDeg = 15, o.cameraHeightCm = 170;
        const hs::SceneRenderer renderer(o);
        const hs::Frame frame = renderer.render(3);
        const cv::Point3d c = idCentroid(frame.truthObjectId, hs::ObjectId::Head, hs::ObjectId::Hair);
        ASSERT_GT(c.z, 200) << "head covers too few pixels";
        EXPECT_NEAR(c.x, frame.truth.head.u, 1.0);
        EXPECT_NEAR(c.y, frame.truth.head.v, 1.0);
        // nothing in front of the face; the neck hides a little of the chin seen from below
        EXPECT_GT(frame.truth.head.visibility, 0.95);
        // the visible face lies on the front of the head: nearer than the
        // centre (by at most the 9.5 cm depth radius), below the hairline,
        // within the head's half width sideways
        const Vector3d toSkin = frame.truth.head.visibleSkin - frame.truth.head.world;
        EXPECT_GT(frame.truth.head.visibleSkinPixels, 100);
        EXPECT_LT(toSkin.z(), -4.0);
        EXPECT_GT(toSkin.z(), -9.5);
        EXPECT_LT(toSkin.y(), 0.0);
        EXPECT_LT(std::fabs(toSkin.x()), 1.0);
        // the person faces the camera: the right hand is on the image's left
        EXPECT_LT(frame.truth.rightHand.u, frame.truth.leftHand.u);
        EXPECT_LT(frame.truth.rightHand.world.x(), frame.truth.head.world.x());
        // and the hand pixels are around the hand truth (2 px: hands are small, partly under the sleeve)
        const cv::Point3d rh = idCentroid(frame.truthObjectId, hs::ObjectId::RightHand, hs::ObjectId::RightHand);
        EXPECT_NEAR(rh.x, frame.truth.rightHand.u, 2.0);
        EXPECT_NEAR(rh.y, frame.truth.rightHand.v, 2.0);
    }
}

// Planes at known depth: the back wall (Z = 450 cm, posters at 449) has
// disparity f b / Z; floor pixels at row v have d = b (v - cy) / h (tilt 0).
// Tolerance 1e-3 px: the map is float32 of an exact intersection.
TEST(Scene, TruthDisparityOfPlanes)
{
    const hs::SceneRenderer renderer(options("still"));
    const hs::Frame frame = renderer.render(0);
    const hs::RigCalibration &rig = renderer.calibration();
    const double fb = rig.rectFocalPx * rig.rectBaselineCm;
    int wall = 0, floor = 0;
    for (int y = 0; y < frame.truthDisparity.rows; ++y)
        for (int x = 0; x < frame.truthDisparity.cols; ++x) {
            if (static_cast<hs::ObjectId>(frame.truthObjectId.at<uchar>(y, x)) != hs::ObjectId::Room) continue;
            const double d = frame.truthDisparity.at<float>(y, x);
            if (y >= 25 && y <= 195) {  // rows that see the back wall between ceiling and floor
                EXPECT_LT(std::min(std::fabs(d - fb / 450), std::fabs(d - fb / 449)), 1e-3) << x << "," << y;
                ++wall;
            } else if (y >= 205) {
                EXPECT_NEAR(d, rig.rectBaselineCm * (y - rig.rectCy) / rig.cameraHeightCm, 1e-3) << x << "," << y;
                ++floor;
            }
        }
    EXPECT_GT(wall, 10000);
    EXPECT_GT(floor, 2000);
}

// Left and right agree: a patch on the head matches best at the truth
// disparity (SSD lower than at d +- 3), clean and with noise + JPEG.
TEST(Scene, StereoPairAgreesAtTruthDisparity)
{
    for (bool hard : {false, true}) {
        hs::SceneOptions o = options("still");
        if (hard) { o.noiseSigma = 3; o.jpegQuality = 80; }
        const hs::SceneRenderer renderer(o);
        const hs::Frame frame = renderer.render(0);
        cv::Mat left, right;
        cv::cvtColor(frame.left, left, cv::COLOR_BGR2GRAY);
        cv::cvtColor(frame.right, right, cv::COLOR_BGR2GRAY);
        const int u = static_cast<int>(std::lround(frame.truth.head.u));
        const int v = static_cast<int>(std::lround(frame.truth.head.v));
        const int d = static_cast<int>(std::lround(frame.truth.head.d));
        ASSERT_NEAR(frame.truth.head.d, d, 1e-9) << "the default rig puts the head at an integer disparity";
        const double atTruth = patchSsd(left, right, u, v, d, 4);
        EXPECT_LT(atTruth, patchSsd(left, right, u, v, d - 3, 4)) << "hard " << hard;
        EXPECT_LT(atTruth, patchSsd(left, right, u, v, d + 3, 4)) << "hard " << hard;
        // the whole truth disparity map: most textured pixels match within 1 grey level per pixel (clean)
        if (!hard) {
            cv::Mat diff;
            int good = 0, total = 0;
            for (int y = 8; y < left.rows - 8; y += 3)
                for (int x = 40; x < left.cols - 8; x += 3) {
                    const float dx = frame.truthDisparity.at<float>(y, x);
                    const int xr = static_cast<int>(std::lround(x - dx));
                    if (std::fabs(x - dx - xr) > 0.05 || xr < 0) continue;  // only integer disparities
                    ++total;
                    if (std::abs(left.at<uchar>(y, x) - right.at<uchar>(y, xr)) <= 1) ++good;
                }
            ASSERT_GT(total, 500);
            // occlusion borders and view-dependent shading are the rest: > 90% is demanded
            EXPECT_GT(static_cast<double>(good) / total, 0.9);
        }
    }
}

// The "real lens" is written exactly into calib.yml: rectifying the rendered
// pair with OpenCV's stereoRectify + remap of that calibration brings the
// head's patch to the truth disparity (best SSD within 1 px of the truth d).
TEST(Scene, RealLensRectifiesBackToTheTruth)
{
    hs::SceneOptions o = options("still");
    o.realLens = true;
    const hs::SceneRenderer renderer(o);
    const hs::RigCalibration &rig = renderer.calibration();
    ASSERT_NE(cv::norm(rig.D1), 0.0);
    const hs::Frame frame = renderer.render(0);
    const cv::Size size(o.width, o.height);
    cv::Mat R1, R2, P1, P2, Q, m1x, m1y, m2x, m2y, left, right;
    cv::stereoRectify(rig.M1, rig.D1, rig.M2, rig.D2, size, rig.R, rig.T, R1, R2, P1, P2, Q,
                      cv::CALIB_ZERO_DISPARITY, 0.0);
    EXPECT_NEAR(P1.at<double>(0, 0), rig.rectFocalPx, 1e-9);
    cv::initUndistortRectifyMap(rig.M1, rig.D1, R1, P1, size, CV_32FC1, m1x, m1y);
    cv::initUndistortRectifyMap(rig.M2, rig.D2, R2, P2, size, CV_32FC1, m2x, m2y);
    cv::Mat grayL, grayR;
    cv::cvtColor(frame.left, grayL, cv::COLOR_BGR2GRAY);
    cv::cvtColor(frame.right, grayR, cv::COLOR_BGR2GRAY);
    cv::remap(grayL, left, m1x, m1y, cv::INTER_LINEAR);
    cv::remap(grayR, right, m2x, m2y, cv::INTER_LINEAR);
    const int u = static_cast<int>(std::lround(frame.truth.head.u));
    const int v = static_cast<int>(std::lround(frame.truth.head.v));
    int bestD = -1;
    double best = 1e30;
    for (int d = 5; d < 40; ++d) {
        const double ssd = patchSsd(left, right, u, v, d, 5);
        if (ssd < best) { best = ssd; bestD = d; }
    }
    EXPECT_NEAR(bestD, frame.truth.head.d, 1.0);
    // the rectified left image's head pixels sit on the truth id map (which is in rectified coordinates)
    cv::Mat rawIds;
    const cv::Point3d c = idCentroid(frame.truthObjectId, hs::ObjectId::Head, hs::ObjectId::Hair);
    EXPECT_NEAR(c.x, frame.truth.head.u, 1.0);
    EXPECT_NEAR(c.y, frame.truth.head.v, 1.0);
}

// Skin tones of every brightness keep the seed's chromaticity box, the beige
// shirt stays out of it. Clean: >= 99% of head skin pixels inside (shading
// scales brightness only), <= 1% of shirt pixels. With noise sigma 2 and
// JPEG 85 the darkest tone keeps ~91% (noise is large against its few grey
// levels), so >= 85% is demanded there, and the shirt still <= 2%.
TEST(Scene, SkinTonesInsideTheSeedBoxBeigeOutside)
{
    for (bool degraded : {false, true})
        for (int tone = 0; tone < hs::skinToneCount(); ++tone) {
            hs::SceneOptions o = options("still");
            o.skinTone = tone;
            o.beigeShirt = true;
            if (degraded) { o.noiseSigma = 2; o.jpegQuality = 85; }
            const hs::Frame frame = hs::SceneRenderer(o).render(0);
            const cv::Mat skin = frame.truthObjectId == static_cast<int>(hs::ObjectId::Head);
            const cv::Mat shirt = frame.truthObjectId == static_cast<int>(hs::ObjectId::Torso);
            EXPECT_GE(skinBoxFraction(frame.left, skin), degraded ? 0.85 : 0.99) << "tone " << tone;
            EXPECT_LE(skinBoxFraction(frame.left, shirt), degraded ? 0.02 : 0.01) << "tone " << tone;
            const Vector3d albedo = hs::skinAlbedoRgb(tone);
            EXPECT_NEAR(255 * albedo.x() / albedo.sum(), 97.5, 1e-9);
        }
    // tones really differ in brightness: dark to light
    EXPECT_LT(hs::skinAlbedoRgb(0).sum() * 2, hs::skinAlbedoRgb(hs::skinToneCount() - 1).sum());
}

// strokes (the seed's figure 4.13): 3 linear strokes of a triangle, half-second
// pauses, then a non-linear S back to the left shoulder; measured on the truth
// hand positions the script produces.
TEST(Scene, StrokesScriptHasThreeLinesAndAnS)
{
    const hs::SceneRenderer renderer(options("strokes"));
    const std::vector<hs::MotionTruth> &motions = renderer.motions();
    ASSERT_EQ(motions.size(), 4u);
    // triangle A(-20, 115) B(-35, 143) C(-50, 115) in the plane Z = 165:
    // A->B up and outwards, B->C down and outwards, C->A back inwards
    const double expectedAxy[3] = {std::atan2(28, -15) * 180 / M_PI, std::atan2(-28, -15) * 180 / M_PI, 0.0};
    for (size_t i = 0; i < motions.size(); ++i) {
        const hs::MotionTruth &m = motions[i];
        EXPECT_EQ(m.object, "right_hand");
        const Vector3d start = renderer.truthAt(m.startMs).rightHand.world;
        const Vector3d end = renderer.truthAt(m.endMs).rightHand.world;
        EXPECT_NEAR((start - m.start).norm(), 0.0, 1e-6);
        EXPECT_NEAR((end - m.end).norm(), 0.0, 1e-6);
        const double duration = m.endMs - m.startMs;
        EXPECT_GE(duration, 600.0);
        EXPECT_LE(duration, 1300.0);
        // largest distance of the path from the chord
        const Vector3d chord = (end - start).normalized();
        double deviation = 0;
        for (double t = m.startMs; t <= m.endMs; t += 10) {
            const Vector3d p = renderer.truthAt(t).rightHand.world - start;
            deviation = std::max(deviation, (p - p.dot(chord) * chord).norm());
        }
        if (i < 3) {
            EXPECT_TRUE(m.linear);
            EXPECT_LT(deviation, 0.01);  // cm: a straight line up to rounding
            const Vector3d d = end - start;
            EXPECT_NEAR(std::atan2(d.y(), d.x()) * 180 / M_PI, expectedAxy[i], 0.01);
        } else {
            EXPECT_FALSE(m.linear);
            EXPECT_GT(deviation, 4.0);  // the S bulges 7 cm off its chord
        }
        // the hand rests between strokes: < 0.1 cm of motion over the pause
        if (i + 1 < motions.size()) {
            const double pause = motions[i + 1].startMs - m.endMs;
            EXPECT_NEAR(pause, 500.0, 1e-9);
            EXPECT_LT((renderer.truthAt(m.endMs + pause).rightHand.world - end).norm(), 0.1);
        }
    }
}

// waving: the right hand's X oscillates at 2 Hz. Measured from the
// interpolated zero crossings sampled at 100 Hz (0.01 Hz: interpolation error).
TEST(Scene, WavingHandOscillatesAtTwoHertz)
{
    const hs::SceneRenderer renderer(options("waving"));
    std::vector<double> ts, xs;
    for (double t = 3; t < 4000; t += 10) {  // off the scripted zero crossings
        ts.push_back(t);
        xs.push_back(renderer.truthAt(t).rightHand.world.x());
    }
    const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
    const double mid = 0.5 * (*lo + *hi);
    std::vector<double> crossings;
    for (size_t i = 1; i < xs.size(); ++i)
        if ((xs[i - 1] - mid) * (xs[i] - mid) < 0)
            crossings.push_back(ts[i - 1] + (ts[i] - ts[i - 1]) * (mid - xs[i - 1]) / (xs[i] - xs[i - 1]));
    ASSERT_GE(crossings.size(), 10u);
    const double hz = (crossings.size() - 1) / (2 * (crossings.back() - crossings.front()) / 1000.0);
    EXPECT_NEAR(hz, 2.0, 0.01);
    EXPECT_GT(*hi - *lo, 15.0);  // a wave, not a tremor: +-12 cm scripted
}

// typing: the hands stay put (< 1.5 cm from their mean) but change shape
// (their pixel area varies by more than 20% over 2 s).
TEST(Scene, TypingAgitatesHandShapeNotPosition)
{
    hs::SceneOptions o = options("typing");
    const hs::SceneRenderer renderer(o);
    Vector3d first = renderer.truthAt(0).rightHand.world;
    double maxMove = 0, minArea = 1e9, maxArea = 0;
    for (int i = 0; i < 30; i += 2) {
        const hs::Frame frame = renderer.render(i);
        maxMove = std::max(maxMove, (frame.truth.rightHand.world - first).norm());
        const double area = idCentroid(frame.truthObjectId, hs::ObjectId::RightHand, hs::ObjectId::RightHand).z;
        minArea = std::min(minArea, area);
        maxArea = std::max(maxArea, area);
    }
    EXPECT_LT(maxMove, 1.5);
    EXPECT_GT(minArea, 50);
    EXPECT_GT(maxArea / minArea, 1.2);
}

// crossing: when the right hand passes in front of the face the head is
// partly hidden (the hand or forearm covers the head's centre pixel) and the hand is
// mostly visible (its own forearm, seen from below, hides a little).
TEST(Scene, CrossingHandsOccludeTheFace)
{
    const hs::SceneRenderer renderer(options("crossing"));
    const hs::Frame frame = renderer.render(12);  // t = 800 ms: right hand in front of the face
    EXPECT_GT(frame.truth.rightHand.visibility, 0.8);
    EXPECT_LT(frame.truth.head.visibility, 0.85);
    EXPECT_GT(frame.truth.head.visibility, 0.2);
    const int u = static_cast<int>(std::lround(frame.truth.head.u)), v = static_cast<int>(std::lround(frame.truth.head.v));
    const auto atHeadCentre = static_cast<hs::ObjectId>(frame.truthObjectId.at<uchar>(v, u));
    EXPECT_TRUE(atHeadCentre == hs::ObjectId::RightHand || atHeadCentre == hs::ObjectId::RightForearm);
    EXPECT_GT(frame.truth.rightHand.d, frame.truth.head.d);  // nearer than the face
    // and visibility is 0 when a hand is hidden: the left hand behind the right one, somewhere in the cycle
    double minLeft = 1;
    for (int i = 0; i < 60; i += 2) minLeft = std::min(minLeft, renderer.render(i).truth.leftHand.visibility);
    EXPECT_LT(minLeft, 0.5);
}

// pointing: while a target is held, the straight arm's direction from the
// shoulder meets the board plane Z = -50 at the target (1e-6 cm).
TEST(Scene, PointingArmHitsTheBoardTarget)
{
    const hs::SceneRenderer renderer(options("pointing"));
    int held = 0;
    for (double t = 0; t < 9000; t += 100) {
        const hs::Truth truth = renderer.truthAt(t);
        if (!truth.pointingTarget) continue;
        ++held;
        const Vector3d target = *truth.pointingTarget;
        EXPECT_NEAR(target.z(), -50.0, 1e-9);
        EXPECT_LE(std::fabs(target.x()), 200.0);
        EXPECT_NEAR(target.y(), 150.0, 150.0);
        const double s = (-50.0 - truth.rightShoulder.z()) / truth.rightArmDirection.z();
        const Vector3d hit = truth.rightShoulder + s * truth.rightArmDirection;
        EXPECT_NEAR((hit - target).norm(), 0.0, 1e-6);
    }
    EXPECT_GT(held, 40);  // 5 targets held 1.1 s each
}

// Same seed, same images; another seed, other textures.
TEST(Scene, DeterministicForASeed)
{
    hs::SceneOptions o = options("waving");
    o.setHard();
    const hs::Frame a = hs::SceneRenderer(o).render(5);
    const hs::Frame b = hs::SceneRenderer(o).render(5);
    EXPECT_EQ(cv::norm(a.left, b.left, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(a.right, b.right, cv::NORM_INF), 0.0);
    o.seed = 2;
    const hs::Frame c = hs::SceneRenderer(o).render(5);
    EXPECT_GT(cv::norm(a.left, c.left, cv::NORM_L1) / a.left.total(), 1.0);
}

// Hard cases change the images where they should: lighting gain dims the
// sudden-step period (ratio of mean brightness about 0.7), motion blur only
// touches tiles around moving parts.
TEST(Scene, HardCasesActWhereExpected)
{
    hs::SceneOptions o = options("waving");
    o.lightingChanges = true;
    const hs::SceneRenderer lit(o);
    const double bright = cv::mean(lit.render(3).left)[1];  // t = 0.2 s
    const double dim = cv::mean(lit.render(30).left)[1];    // t = 2.0 s, inside 40%-65% of 4 s
    EXPECT_NEAR(dim / bright, 0.7, 0.1);

    hs::SceneOptions blurred = options("waving");
    blurred.motionBlur = true;
    const hs::Frame sharp = hs::SceneRenderer(options("waving")).render(4);
    const hs::Frame soft = hs::SceneRenderer(blurred).render(4);
    cv::Mat diff;
    cv::absdiff(sharp.left, soft.left, diff);
    cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(diff > 20), 20);  // the waving hand smears
    const cv::Rect farCorner(o.width - 48, o.height - 48, 48, 48);  // floor, far from the hand
    EXPECT_EQ(cv::countNonZero(diff(farCorner)), 0);
}

// writeSequence follows CONTRACTS.md section 4: frames.csv "index,t_ms" with
// non-decreasing times, six-digit file names in left/ and right/, calib.yml
// with the contract keys, and a truth line per frame.
TEST(Scene, WriteSequenceFollowsTheContract)
{
    namespace fs = std::filesystem;
    std::mt19937_64 rng(std::random_device{}());
    const fs::path dir = fs::temp_directory_path() / ("hot_scene_test_" + std::to_string(rng()));
    hs::SceneOptions o = options("strokes");
    o.width = 160;
    o.height = 120;
    o.seconds = 1.0;
    o.jpegQuality = 90;
    int lastDone = 0;
    std::string error;
    ASSERT_EQ(hs::writeSequence(o, dir.string(), [&](int done, int) { lastDone = done; }, &error, true), 0) << error;
    const int frames = 15;
    EXPECT_EQ(lastDone, frames);

    std::ifstream csv(dir / "frames.csv");
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "index,t_ms");
    int rows = 0;
    double lastT = -1;
    while (std::getline(csv, line)) {
        int index;
        double t;
        char comma;
        std::istringstream(line) >> index >> comma >> t;
        EXPECT_EQ(index, rows);
        EXPECT_GE(t, lastT);
        EXPECT_NEAR(t, 1000.0 * index / o.fps, 1e-3);
        lastT = t;
        char name[16];
        std::snprintf(name, sizeof name, "%06d.jpg", index);
        EXPECT_TRUE(fs::exists(dir / "left" / name)) << name;
        EXPECT_TRUE(fs::exists(dir / "right" / name)) << name;
        ++rows;
    }
    EXPECT_EQ(rows, frames);

    cv::FileStorage fsCalib((dir / "calib.yml").string(), cv::FileStorage::READ);
    ASSERT_TRUE(fsCalib.isOpened());
    EXPECT_EQ(static_cast<int>(fsCalib["image_width"]), 160);
    EXPECT_EQ(static_cast<int>(fsCalib["image_height"]), 120);
    for (const char *key : {"M1", "D1", "M2", "D2", "R", "T"}) {
        cv::Mat m;
        fsCalib[key] >> m;
        EXPECT_FALSE(m.empty()) << key;
    }
    cv::Mat T;
    fsCalib["T"] >> T;
    EXPECT_DOUBLE_EQ(T.at<double>(0), -12.0);
    EXPECT_DOUBLE_EQ(static_cast<double>(fsCalib["camera_height_cm"]), 120.0);
    EXPECT_DOUBLE_EQ(static_cast<double>(fsCalib["camera_tilt_deg"]), 0.0);

    std::ifstream truth(dir / "truth.jsonl");
    int truthLines = 0;
    while (std::getline(truth, line)) {
        const nlohmann::json j = nlohmann::json::parse(line);
        EXPECT_EQ(j["frame"].get<int>(), truthLines);
        EXPECT_TRUE(j["head"].contains("u"));
        ++truthLines;
    }
    EXPECT_EQ(truthLines, frames);
    std::ifstream segmentsFile(dir / "segments.json");
    const nlohmann::json segments = nlohmann::json::parse(segmentsFile);
    EXPECT_EQ(segments.size(), 4u);
    // the truth maps read back: disparity x 256 within the 16-bit rounding (1/512 px)
    const hs::Frame frame7 = hs::SceneRenderer(o).renderUncompressed(7);
    const cv::Mat disparity16 = cv::imread((dir / "truth_disparity" / "000007.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat ids = cv::imread((dir / "truth_ids" / "000007.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(disparity16.type(), CV_16U);
    cv::Mat disparity;
    disparity16.convertTo(disparity, CV_32F, 1 / 256.0);
    EXPECT_LE(cv::norm(disparity, frame7.truthDisparity, cv::NORM_INF), 1 / 512.0 + 1e-6);
    EXPECT_EQ(cv::norm(ids, frame7.truthObjectId, cv::NORM_INF), 0.0);

    fs::remove_all(dir);
    // bad options are an error, not an exception
    o.scenario = "juggling";
    EXPECT_EQ(hs::writeSequence(o, dir.string(), {}, &error), -1);
    EXPECT_NE(error.find("juggling"), std::string::npos);
}

// data/sample is what this renderer makes with the command in its README:
// frame 0 and 44 match a fresh render (mean difference < 1 grey level: JPEG
// decoders may differ in rounding) and the stored truth matches truthAt.
// A failure means the sample is stale: regenerate it.
TEST(Scene, SampleSequenceIsCurrent)
{
    const std::string dir = std::string(HOT_DATA_DIR) + "/sample";
    hs::SceneOptions o = options("waving");
    o.seconds = 3;
    o.setHard();
    o.jpegQuality = 90;
    const hs::SceneRenderer renderer(o);
    ASSERT_EQ(renderer.frameCount(), 45);
    std::ifstream truth(dir + "/truth.jsonl");
    ASSERT_TRUE(truth.good()) << dir;
    std::vector<nlohmann::json> lines;
    for (std::string line; std::getline(truth, line);) lines.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(lines.size(), 45u);
    for (int index : {0, 44}) {
        const hs::Frame frame = renderer.render(index);
        char name[16];
        std::snprintf(name, sizeof name, "%06d.jpg", index);
        const cv::Mat left = cv::imread(dir + "/left/" + name), right = cv::imread(dir + "/right/" + name);
        ASSERT_FALSE(left.empty()) << name;
        EXPECT_LT(cv::norm(left, frame.left, cv::NORM_L1) / left.total() / 3, 1.0) << name;
        EXPECT_LT(cv::norm(right, frame.right, cv::NORM_L1) / right.total() / 3, 1.0) << name;
        const nlohmann::json &j = lines[index];
        EXPECT_NEAR(j["right_hand"]["u"].get<double>(), frame.truth.rightHand.u, 1e-6);
        EXPECT_NEAR(j["head"]["z"].get<double>(), frame.truth.head.world.z(), 1e-6);
        EXPECT_NEAR(j["left_hand"]["visibility"].get<double>(), frame.truth.leftHand.visibility, 1e-9);
    }
}
