// scene.cpp - SceneRenderer: the rig, the room, the person's primitives, tile-culled ray casting and the truth.
#include "scene/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "person.h"
#include "raycast.h"

namespace hot::scene {
using namespace detail;

// ------------------------------------------------------------------ public helpers

void SceneOptions::setHard()
{
    bareForearms = true;
    skinFurniture = true;
    lightingChanges = true;
    if (jpegQuality == 0) jpegQuality = 85;
    motionBlur = true;
    noiseSigma = std::max(noiseSigma, 2.0);
    secondPerson = true;
}

const std::vector<std::string> &scenarioNames()
{
    static const std::vector<std::string> names = {"still", "typing", "strokes", "waving",
                                                    "walking", "crossing", "pointing"};
    return names;
}

namespace {
// Skin chromaticity: the centre of the seed's box (nr 85-110, ng 70-83, 0-255 scale).
const Vec3 kSkinChroma = Vec3(97.5, 76.5, 255 - 97.5 - 76.5) / 255.0;
// Albedo brightness (R+G+B) of the tones, dark to light.
const double kSkinBrightness[] = {0.9, 1.25, 1.6, 1.9, 2.2};
// Beige: ng 86 is just above the box's 83, nr 94 inside its range.
const Vec3 kBeigeChroma = Vec3(94, 86, 255 - 94 - 86) / 255.0;
}  // namespace

int skinToneCount() { return static_cast<int>(std::size(kSkinBrightness)); }

Eigen::Vector3d skinAlbedoRgb(int tone)
{
    tone = std::clamp(tone, 0, skinToneCount() - 1);
    return kSkinChroma * kSkinBrightness[tone];
}

Eigen::Vector3d beigeAlbedoRgb() { return kBeigeChroma * 2.0; }

// ------------------------------------------------------------------ rig

namespace {
/// Rectified left camera (x right, y down, z optical axis) -> world rotation
/// (CONTRACTS.md section 1). It is symmetric and its own inverse.
Mat3 cameraToWorld(double tiltDeg)
{
    const double t = tiltDeg * M_PI / 180.0, c = std::cos(t), s = std::sin(t);
    Mat3 m;
    m << 1, 0, 0, 0, -c, -s, 0, -s, c;
    return m;
}
}  // namespace

Eigen::Vector3d RigCalibration::project(const Eigen::Vector3d &world) const
{
    const Vec3 cam = cameraToWorld(cameraTiltDeg).transpose() * (world - Vec3(0, cameraHeightCm, 0));
    return Vec3(rectFocalPx * cam.x() / cam.z() + rectCx, rectFocalPx * cam.y() / cam.z() + rectCy,
                rectFocalPx * rectBaselineCm / cam.z());
}

Eigen::Vector3d RigCalibration::unproject(const Eigen::Vector3d &uvd) const
{
    const double z = rectFocalPx * rectBaselineCm / uvd.z();
    const Vec3 cam((uvd.x() - rectCx) * z / rectFocalPx, (uvd.y() - rectCy) * z / rectFocalPx, z);
    return cameraToWorld(cameraTiltDeg) * cam + Vec3(0, cameraHeightCm, 0);
}

bool RigCalibration::save(const std::string &path) const
{
    try {
        cv::FileStorage fs(path, cv::FileStorage::WRITE);
        if (!fs.isOpened()) return false;
        fs << "image_width" << width << "image_height" << height;
        fs << "M1" << M1 << "D1" << D1 << "M2" << M2 << "D2" << D2 << "R" << R << "T" << T;
        fs << "camera_height_cm" << cameraHeightCm << "camera_tilt_deg" << cameraTiltDeg;
        return true;
    } catch (const cv::Exception &) {
        return false;
    }
}

// ------------------------------------------------------------------ views and culling

namespace {

constexpr int kTile = 16;  // pixels per tile side for the bounding-sphere culling

/// A cone containing the rays of one tile.
struct TileCone {
    Vec3 axis;
    double halfAngle;
};

/// One camera: its centre and a unit world ray per pixel (row-major), and
/// the static room as this camera sees it, cast once: each frame then casts
/// only the moving primitives against it.
struct View {
    int width = 0, height = 0, tilesX = 0, tilesY = 0;
    Vec3 origin = Vec3::Zero();
    std::vector<Vec3> rays;
    std::vector<TileCone> tiles;
    std::vector<double> backgroundDistance;  // along the ray [cm]; kNoHit where nothing
    cv::Mat backgroundColour, backgroundDisparity, backgroundIds;
};

void buildTiles(View &view)
{
    view.tilesX = (view.width + kTile - 1) / kTile;
    view.tilesY = (view.height + kTile - 1) / kTile;
    view.tiles.resize(static_cast<size_t>(view.tilesX) * view.tilesY);
    for (int ty = 0; ty < view.tilesY; ++ty)
        for (int tx = 0; tx < view.tilesX; ++tx) {
            const int x0 = tx * kTile, y0 = ty * kTile;
            const int x1 = std::min(view.width, x0 + kTile), y1 = std::min(view.height, y0 + kTile);
            Vec3 sum = Vec3::Zero();
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) sum += view.rays[static_cast<size_t>(y) * view.width + x];
            const Vec3 axis = sum.normalized();
            double maxAngle = 0;
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x)
                    maxAngle = std::max(maxAngle, std::acos(std::clamp(
                        axis.dot(view.rays[static_cast<size_t>(y) * view.width + x]), -1.0, 1.0)));
            view.tiles[static_cast<size_t>(ty) * view.tilesX + tx] = {axis, maxAngle + 1e-4};
        }
}

/// A pinhole view (the rectified left camera, or any ideal camera).
View pinholeView(int width, int height, double f, double cx, double cy, const Mat3 &toWorld, const Vec3 &origin)
{
    View view;
    view.width = width;
    view.height = height;
    view.origin = origin;
    view.rays.resize(static_cast<size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            view.rays[static_cast<size_t>(y) * width + x] =
                (toWorld * Vec3((x - cx) / f, (y - cy) / f, 1.0)).normalized();
    buildTiles(view);
    return view;
}

/// A real camera: each raw pixel undistorted to a ray (iterated to 1e-12, so
/// the images follow the written model exactly), then turned into the world.
View lensView(int width, int height, const cv::Mat &M, const cv::Mat &D, const Mat3 &rawToWorld, const Vec3 &origin)
{
    View view;
    view.width = width;
    view.height = height;
    view.origin = origin;
    std::vector<cv::Point2d> pixels, normalised;
    pixels.reserve(static_cast<size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) pixels.emplace_back(x, y);
    cv::undistortPoints(pixels, normalised, M, D, cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-12));
    view.rays.resize(pixels.size());
    for (size_t i = 0; i < pixels.size(); ++i)
        view.rays[i] = (rawToWorld * Vec3(normalised[i].x, normalised[i].y, 1.0)).normalized();
    buildTiles(view);
    return view;
}

/// Per-tile lists of the primitives whose bounding sphere meets the tile's cone.
struct TileLists {
    std::vector<int> offsets;  // tiles + 1 entries
    std::vector<std::uint16_t> items;
};

bool sphereInCone(const Vec3 &origin, const TileCone &cone, const Vec3 &centre, double radius)
{
    const Vec3 w = centre - origin;
    const double dist = w.norm();
    if (dist <= radius) return true;
    const double angle = std::acos(std::clamp(w.dot(cone.axis) / dist, -1.0, 1.0));
    return angle <= cone.halfAngle + std::asin(radius / dist);
}

TileLists cullTiles(const View &view, const std::vector<Primitive> &prims)
{
    TileLists lists;
    lists.offsets.reserve(view.tiles.size() + 1);
    lists.offsets.push_back(0);
    for (const TileCone &cone : view.tiles) {
        for (size_t i = 0; i < prims.size(); ++i)
            if (sphereInCone(view.origin, cone, prims[i].boundCentre, prims[i].boundRadius))
                lists.items.push_back(static_cast<std::uint16_t>(i));
        lists.offsets.push_back(static_cast<int>(lists.items.size()));
    }
    return lists;
}

// ------------------------------------------------------------------ materials

enum MaterialId : int {
    kSkin, kHair, kShirt, kTrousers, kBackWall, kSideWall, kFloor, kCeiling, kPosterStripes,
    kPosterChecker, kPosterNoise, kDesk, kWood, kDoor, kOtherSkin, kOtherShirt, kOtherHair, kMaterialCount
};

std::vector<Material> makeMaterials(const SceneOptions &o)
{
    std::vector<Material> m(kMaterialCount);
    // brightness-only texture keeps the skin's chromaticity; contrast gives stereo something to match
    m[kSkin] = {skinAlbedoRgb(o.skinTone), Vec3::Zero(), TextureKind::Noise, 1.5, 0.12};
    m[kHair] = {Vec3(0.20, 0.13, 0.08), Vec3::Zero(), TextureKind::Noise, 0.8, 0.45};
    if (o.beigeShirt)
        m[kShirt] = {beigeAlbedoRgb(), Vec3::Zero(), TextureKind::Noise, 2.0, 0.15};
    else
        m[kShirt] = {Vec3(0.20, 0.30, 0.62), Vec3(0.78, 0.78, 0.80), TextureKind::Stripes, 3.0, 0.15};
    m[kTrousers] = {Vec3(0.16, 0.16, 0.24), Vec3::Zero(), TextureKind::Noise, 3.0, 0.35};
    const double wall = o.weakTexture ? 0.03 : 0.35;
    m[kBackWall] = {Vec3(0.70, 0.70, 0.64), Vec3::Zero(), TextureKind::Noise, 6.0, wall};
    m[kSideWall] = {Vec3(0.60, 0.65, 0.70), Vec3::Zero(), TextureKind::Noise, 8.0, wall};
    m[kFloor] = o.weakTexture ? Material{Vec3(0.42, 0.40, 0.38), Vec3::Zero(), TextureKind::Noise, 10.0, 0.03}
                              : Material{Vec3(0.46, 0.43, 0.40), Vec3(0.30, 0.29, 0.28), TextureKind::Checker, 30.0, 0.25};
    m[kCeiling] = {Vec3(0.85, 0.85, 0.85), Vec3::Zero(), TextureKind::Noise, 10.0, o.weakTexture ? 0.02 : 0.15};
    m[kPosterStripes] = {Vec3(0.75, 0.25, 0.20), Vec3(0.90, 0.90, 0.85), TextureKind::Stripes, 6.0, 0.2};
    m[kPosterChecker] = {Vec3(0.15, 0.35, 0.20), Vec3(0.85, 0.85, 0.70), TextureKind::Checker, 8.0, 0.2};
    m[kPosterNoise] = {Vec3(0.35, 0.40, 0.65), Vec3::Zero(), TextureKind::Noise, 2.0, 0.6};
    m[kDesk] = {Vec3(0.50, 0.50, 0.53), Vec3::Zero(), TextureKind::Noise, 2.0, 0.3};
    m[kWood] = {kSkinChroma * 1.45, Vec3::Zero(), TextureKind::Grain, 4.0, 0.1};  // skin-coloured cabinet
    m[kDoor] = {kSkinChroma * 1.2, Vec3::Zero(), TextureKind::Grain, 5.0, 0.1};
    m[kOtherSkin] = {skinAlbedoRgb(o.skinTone + 2 < skinToneCount() ? o.skinTone + 2 : 0), Vec3::Zero(), TextureKind::Noise, 1.5, 0.12};
    m[kOtherShirt] = {Vec3(0.60, 0.15, 0.15), Vec3(0.20, 0.20, 0.20), TextureKind::Stripes, 4.0, 0.2};
    m[kOtherHair] = {Vec3(0.08, 0.07, 0.07), Vec3::Zero(), TextureKind::Noise, 0.8, 0.4};
    return m;
}

Primitive rect(ObjectId id, int material, std::uint32_t seed, const Vec3 &centre, const Vec3 &xAxis,
               const Vec3 &yAxis, double halfX, double halfY)
{
    Primitive p;
    p.shape = Shape::Rect;
    p.id = id;
    p.material = material;
    p.textureSeed = seed;
    p.centre = centre;
    p.axes.col(0) = xAxis;
    p.axes.col(1) = yAxis;
    p.axes.col(2) = xAxis.cross(yAxis);
    p.half = Vec3(halfX, halfY, 0);
    finalize(p);
    return p;
}

Primitive box(ObjectId id, int material, std::uint32_t seed, const Vec3 &centre, const Vec3 &half)
{
    Primitive p;
    p.shape = Shape::Box;
    p.id = id;
    p.material = material;
    p.textureSeed = seed;
    p.centre = centre;
    p.half = half;
    finalize(p);
    return p;
}

Primitive ellipsoid(ObjectId id, int material, std::uint32_t seed, const Vec3 &centre, const Mat3 &axes,
                    const Vec3 &radii)
{
    Primitive p;
    p.shape = Shape::Ellipsoid;
    p.id = id;
    p.material = material;
    p.textureSeed = seed;
    p.centre = centre;
    p.axes = axes;
    p.half = radii;
    finalize(p);
    return p;
}

Primitive capsule(ObjectId id, int material, std::uint32_t seed, const Vec3 &a, const Vec3 &b, double radius)
{
    Primitive p;
    p.shape = Shape::Capsule;
    p.id = id;
    p.material = material;
    p.textureSeed = seed;
    p.a = a;
    p.b = b;
    p.radius = radius;
    finalize(p);
    return p;
}

/// The person's primitives. `other` draws the background walker (one id, own colours).
void addPerson(std::vector<Primitive> &out, const PersonPose &pose, bool other, bool bareForearms,
               std::uint32_t seed)
{
    const auto id = [&](ObjectId own) { return other ? ObjectId::OtherPerson : own; };
    const int skin = other ? kOtherSkin : kSkin, shirt = other ? kOtherShirt : kShirt,
              hair = other ? kOtherHair : kHair;
    std::uint32_t s = seed + (other ? 1000u : 0u);
    // head: 16 cm wide, 22 cm tall, 19 cm deep, with a hair cap
    Primitive head = ellipsoid(id(ObjectId::Head), skin, s++, pose.head, Mat3::Identity(), Vec3(8, 11, 9.5));
    head.capMaterial = hair;
    head.capId = id(ObjectId::Hair);
    out.push_back(head);
    out.push_back(capsule(id(ObjectId::Neck), skin, s++, pose.neckTop, pose.neckBottom, 5));
    out.push_back(box(id(ObjectId::Torso), shirt, s++, pose.torsoCentre, pose.torsoHalf));
    out.push_back(capsule(id(ObjectId::Torso), shirt, s++, pose.right.shoulder, pose.left.shoulder, 6.5));
    const ArmPose *arms[2] = {&pose.right, &pose.left};
    const ObjectId upper[2] = {ObjectId::RightUpperArm, ObjectId::LeftUpperArm};
    const ObjectId fore[2] = {ObjectId::RightForearm, ObjectId::LeftForearm};
    const ObjectId hand[2] = {ObjectId::RightHand, ObjectId::LeftHand};
    for (int k = 0; k < 2; ++k) {
        const ArmPose &arm = *arms[k];
        out.push_back(capsule(id(upper[k]), shirt, s++, arm.shoulder, arm.elbow, 4.5));
        // the forearm stops 2.5 cm short of the wrist, so its round end joins the hand without burying it
        const Vec3 forearmEnd = arm.wrist - 2.5 * (arm.wrist - arm.elbow).normalized();
        out.push_back(capsule(id(fore[k]), bareForearms ? skin : shirt, s++, arm.elbow, forearmEnd, 3.8));
        out.push_back(ellipsoid(id(hand[k]), skin, s++, arm.hand.centre, arm.hand.axes, arm.hand.radii));
    }
    for (int leg = 0; leg < 2; ++leg) {
        out.push_back(capsule(id(ObjectId::Legs), kTrousers, s++, pose.hip[leg], pose.knee[leg], 7));
        out.push_back(capsule(id(ObjectId::Legs), kTrousers, s++, pose.knee[leg], pose.foot[leg], 5.5));
    }
}

/// Per-channel (R, G, B) gain of the lighting at time t: a slow drift of
/// brightness and colour temperature, and a sudden dimming in the middle.
Vec3 lightingGain(double tSec, double lengthSec)
{
    const double brightness = 1.0 + 0.12 * std::sin(2 * M_PI * tSec / 6.0);
    double warmth = 0.05 * std::sin(2 * M_PI * tSec / 9.0 + 1.0);
    double step = 1.0;
    if (tSec >= 0.4 * lengthSec && tSec < 0.65 * lengthSec) {
        step = 0.7;      // a lamp switched off
        warmth += 0.04;  // the remaining light is warmer
    }
    return brightness * step * Vec3(1 + warmth, 1, 1 - warmth);
}

}  // namespace

// ------------------------------------------------------------------ the renderer

struct SceneRenderer::Impl {
    SceneOptions options;
    RigCalibration calib;
    Mat3 toWorld;                 // rectified left camera -> world
    Vec3 leftOrigin;
    View left, right;
    std::optional<View> truthView;  // rectified pinhole view, when the lens is real
    std::vector<Material> materials;
    Scenario scenario;
    std::vector<Primitive> staticPrims;
    double lengthSec = 0;
    int frames = 0;
    std::vector<MotionTruth> motionList;
    Vec3 lightDir = Vec3(0.3, 0.6, -0.75).normalized();  // towards the light: above, right, camera side
    static constexpr double kAmbient = 0.45, kDiffuse = 0.7;  // max 1.15: the lightest skin (0.84) stays below 255

    explicit Impl(const SceneOptions &o);
    void buildRig();
    void buildRoom();
    /// The moving primitives (person, passer-by) at tSec; same count and order at every time.
    std::vector<Primitive> primitivesAt(double tSec, PersonPose &pose) const;
    void renderView(const View &view, const std::vector<Primitive> &prims, const std::vector<char> *tileMask,
                    cv::Mat &colour, cv::Mat *disparity, cv::Mat *ids, std::vector<double> *distance = nullptr) const;
    void castBackground(View &view) const;
    double visibility(const std::vector<Primitive> &prims, const cv::Mat &ids, ObjectId a, ObjectId b,
                      const Vec3 &centre, double radius) const;
    Truth truthFromPose(const PersonPose &pose) const;
    Frame renderFrame(int index, bool jpeg) const;
};

SceneRenderer::Impl::Impl(const SceneOptions &o) : options(o), scenario(o.scenario, o.seed)
{
    if (o.width < 32 || o.height < 32 || o.width > 4096 || o.height > 4096)
        throw std::invalid_argument("image size must be between 32 and 4096 px");
    if (!(o.fps > 0)) throw std::invalid_argument("fps must be positive");
    if (!(o.baselineCm > 0)) throw std::invalid_argument("baseline must be positive");
    if (o.jpegQuality < 0 || o.jpegQuality > 100) throw std::invalid_argument("JPEG quality must be 0-100");
    if (std::fabs(o.tiltDeg) > 45) throw std::invalid_argument("tilt must be within +-45 degrees");
    lengthSec = o.seconds > 0 ? o.seconds : scenario.layout().naturalSeconds;
    frames = std::max(1, static_cast<int>(std::floor(lengthSec * o.fps + 1e-9)));
    materials = makeMaterials(o);
    motionList = scenario.motions();
    buildRig();
    buildRoom();
    castBackground(left);
    castBackground(right);
    if (truthView) castBackground(*truthView);
}

void SceneRenderer::Impl::buildRig()
{
    const SceneOptions &o = options;
    const int w = o.width, h = o.height;
    const double f = o.focalPx > 0 ? o.focalPx : 300.0 * w / 320.0;
    calib.width = w;
    calib.height = h;
    calib.cameraHeightCm = o.cameraHeightCm;
    calib.cameraTiltDeg = o.tiltDeg;
    toWorld = cameraToWorld(o.tiltDeg);
    leftOrigin = Vec3(0, o.cameraHeightCm, 0);
    // principal point at the centre in OpenCV's pixel-centre convention (as tlCalibRectifiedPair)
    const double cx = (w - 1) / 2.0, cy = (h - 1) / 2.0;
    if (!o.realLens) {
        calib.M1 = (cv::Mat_<double>(3, 3) << f, 0, cx, 0, f, cy, 0, 0, 1);
        calib.M2 = calib.M1.clone();
        calib.D1 = cv::Mat::zeros(1, 5, CV_64F);
        calib.D2 = cv::Mat::zeros(1, 5, CV_64F);
        calib.R = cv::Mat::eye(3, 3, CV_64F);
        calib.T = (cv::Mat_<double>(3, 1) << -o.baselineCm, 0, 0);
        calib.rectFocalPx = f;
        calib.rectCx = cx;
        calib.rectCy = cy;
        calib.rectBaselineCm = o.baselineCm;
        left = pinholeView(w, h, f, cx, cy, toWorld, leftOrigin);
        right = pinholeView(w, h, f, cx, cy, toWorld, leftOrigin + toWorld * Vec3(o.baselineCm, 0, 0));
        return;
    }
    // A "real lens" pair: barrel distortion, unequal intrinsics, a small
    // rotation and an imperfect translation; the world frame is whatever
    // stereoRectify makes of it (CONTRACTS.md section 1).
    calib.M1 = (cv::Mat_<double>(3, 3) << f * 1.004, 0, cx + 2.5, 0, f, cy - 1.5, 0, 0, 1);
    calib.M2 = (cv::Mat_<double>(3, 3) << f * 1.012, 0, cx - 3.0, 0, f * 1.01, cy + 2.0, 0, 0, 1);
    calib.D1 = (cv::Mat_<double>(1, 5) << -0.11, 0.04, 0.0008, -0.0006, 0);
    calib.D2 = (cv::Mat_<double>(1, 5) << -0.09, 0.025, -0.0005, 0.0007, 0);
    cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.003, -0.008, 0.004);
    cv::Rodrigues(rvec, calib.R);
    calib.T = (cv::Mat_<double>(3, 1) << -o.baselineCm, 0.2, -0.15);
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(calib.M1, calib.D1, calib.M2, calib.D2, cv::Size(w, h), calib.R, calib.T, R1, R2, P1, P2, Q,
                      cv::CALIB_ZERO_DISPARITY, 0.0);
    calib.rectFocalPx = P1.at<double>(0, 0);
    calib.rectCx = P1.at<double>(0, 2);
    calib.rectCy = P1.at<double>(1, 2);
    calib.rectBaselineCm = std::fabs(P2.at<double>(0, 3) / P2.at<double>(0, 0));
    Mat3 rect1, rot;
    Vec3 trans;
    cv::cv2eigen(R1, rect1);
    cv::cv2eigen(calib.R, rot);
    cv::cv2eigen(calib.T, trans);
    // raw left -> rectified left is R1; raw right -> raw left is R^T (x - T)
    left = lensView(w, h, calib.M1, calib.D1, toWorld * rect1, leftOrigin);
    const Vec3 rightCentre = leftOrigin + toWorld * (rect1 * (-rot.transpose() * trans));
    right = lensView(w, h, calib.M2, calib.D2, toWorld * rect1 * rot.transpose(), rightCentre);
    truthView = pinholeView(w, h, calib.rectFocalPx, calib.rectCx, calib.rectCy, toWorld, leftOrigin);
}

void SceneRenderer::Impl::buildRoom()
{
    // Room: X -250..250, Y 0..270, Z -50..450 [cm]; the camera wall (Z = -50,
    // the pointing board) is never in view.
    const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
    std::uint32_t s = static_cast<std::uint32_t>(options.seed * 2654435761u) + 101;
    auto &p = staticPrims;
    p.push_back(rect(ObjectId::Room, kBackWall, s++, Vec3(0, 135, 450), X, Y, 250, 135));
    p.push_back(rect(ObjectId::Room, kFloor, s++, Vec3(0, 0, 200), X, Z, 250, 250));
    p.push_back(rect(ObjectId::Room, kCeiling, s++, Vec3(0, 270, 200), X, Z, 250, 250));
    p.push_back(rect(ObjectId::Room, kSideWall, s++, Vec3(-250, 135, 200), Z, Y, 250, 135));
    p.push_back(rect(ObjectId::Room, kSideWall, s++, Vec3(250, 135, 200), Z, Y, 250, 135));
    if (!options.weakTexture) {  // posters give the back wall strong texture
        p.push_back(rect(ObjectId::Room, kPosterStripes, s++, Vec3(-130, 150, 449), X, Y, 35, 45));
        p.push_back(rect(ObjectId::Room, kPosterChecker, s++, Vec3(100, 170, 449), X, Y, 45, 32));
        p.push_back(rect(ObjectId::Room, kPosterNoise, s++, Vec3(-185, 225, 449), X, Y, 30, 20));
        p.push_back(rect(ObjectId::Room, kPosterChecker, s++, Vec3(-249, 140, 300), Z, Y, 40, 30));
    }
    const ScenarioLayout &layout = scenario.layout();
    const Vec3 top = layout.deskCentre, half = layout.deskHalf;
    p.push_back(box(ObjectId::Desk, kDesk, s++, top, half));
    for (int i = 0; i < 4; ++i) {
        const double lx = (i & 1 ? 1 : -1) * (half.x() - 3), lz = (i & 2 ? 1 : -1) * (half.z() - 3);
        const double legTop = top.y() - half.y();
        p.push_back(box(ObjectId::Desk, kDesk, s++, Vec3(top.x() + lx, legTop / 2, top.z() + lz),
                        Vec3(2, legTop / 2, 2)));
    }
    if (options.skinFurniture) {
        p.push_back(box(ObjectId::Furniture, kWood, s++, layout.cabinetCentre, Vec3(30, 90, 18)));
        p.push_back(box(ObjectId::Furniture, kDoor, s++, layout.doorCentre, Vec3(20, 100, 2)));
    }
}

std::vector<Primitive> SceneRenderer::Impl::primitivesAt(double tSec, PersonPose &pose) const
{
    std::vector<Primitive> prims;
    pose = scenario.poseAt(tSec);
    const std::uint32_t seed = static_cast<std::uint32_t>(options.seed * 40503u) + 7;
    addPerson(prims, pose, false, options.bareForearms, seed);
    if (options.secondPerson) addPerson(prims, Scenario::passerByAt(tSec), true, false, seed);
    return prims;
}

void SceneRenderer::Impl::castBackground(View &view) const
{
    const int w = view.width, h = view.height;
    view.backgroundColour.create(h, w, CV_32FC3);
    view.backgroundDisparity.create(h, w, CV_32F);
    view.backgroundIds.create(h, w, CV_8U);
    view.backgroundDistance.assign(static_cast<size_t>(w) * h, kNoHit);
    renderView(view, staticPrims, nullptr, view.backgroundColour, &view.backgroundDisparity, &view.backgroundIds,
               &view.backgroundDistance);
}

/// Casts `prims` for the pixels of `view` (all tiles, or those set in
/// `tileMask`), in front of the view's background unless `distance` is given
/// (then it is the background being cast, and receives the hit distances).
void SceneRenderer::Impl::renderView(const View &view, const std::vector<Primitive> &prims,
                                     const std::vector<char> *tileMask, cv::Mat &colour, cv::Mat *disparity,
                                     cv::Mat *ids, std::vector<double> *distance) const
{
    const bool overBackground = distance == nullptr;
    const TileLists lists = cullTiles(view, prims);
    const double dispScale = calib.rectFocalPx * calib.rectBaselineCm;
    const Vec3 opticalAxis = toWorld.col(2);  // world direction of the rectified z axis
    for (int ty = 0; ty < view.tilesY; ++ty)
        for (int tx = 0; tx < view.tilesX; ++tx) {
            const int tile = ty * view.tilesX + tx;
            if (tileMask && !(*tileMask)[tile]) continue;
            const std::uint16_t *first = lists.items.data() + lists.offsets[tile];
            const std::uint16_t *last = lists.items.data() + lists.offsets[tile + 1];
            const int x1 = std::min(view.width, (tx + 1) * kTile), y1 = std::min(view.height, (ty + 1) * kTile);
            for (int y = ty * kTile; y < y1; ++y) {
                cv::Vec3f *outColour = colour.ptr<cv::Vec3f>(y);
                for (int x = tx * kTile; x < x1; ++x) {
                    const size_t pixel = static_cast<size_t>(y) * view.width + x;
                    const Vec3 &dir = view.rays[pixel];
                    double best = overBackground ? view.backgroundDistance[pixel] : kNoHit;
                    int hit = -1;
                    for (const std::uint16_t *it = first; it != last; ++it) {
                        const double t = intersect(prims[*it], view.origin, dir);
                        if (t < best) { best = t; hit = *it; }
                    }
                    if (hit < 0) {
                        if (overBackground) {
                            outColour[x] = view.backgroundColour.at<cv::Vec3f>(y, x);
                            if (disparity) disparity->at<float>(y, x) = view.backgroundDisparity.at<float>(y, x);
                            if (ids) ids->at<std::uint8_t>(y, x) = view.backgroundIds.at<std::uint8_t>(y, x);
                        } else {
                            outColour[x] = cv::Vec3f(0, 0, 0);
                            if (disparity) disparity->at<float>(y, x) = 0;
                            if (ids) ids->at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(ObjectId::None);
                        }
                        continue;
                    }
                    if (distance) (*distance)[pixel] = best;
                    const Primitive &p = prims[hit];
                    const Vec3 point = view.origin + best * dir;
                    Vec3 normal = Vec3::UnitZ(), local = Vec3::Zero();
                    surfaceAt(p, point, normal, local);
                    if (normal.dot(dir) > 0) normal = -normal;  // two-sided: face the viewer
                    const double shade = kAmbient + kDiffuse * std::max(0.0, normal.dot(lightDir));
                    const bool hair = p.capMaterial >= 0 && inHairCap(local);
                    const Vec3 rgb = albedoAt(materials[hair ? p.capMaterial : p.material], local, p.textureSeed) *
                                     (255.0 * shade);
                    outColour[x] = cv::Vec3f(static_cast<float>(rgb.z()), static_cast<float>(rgb.y()),
                                             static_cast<float>(rgb.x()));
                    if (disparity) {
                        const double z = opticalAxis.dot(point - leftOrigin);
                        disparity->at<float>(y, x) = static_cast<float>(dispScale / z);
                    }
                    if (ids) ids->at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(hair ? p.capId : p.id);
                }
            }
        }
}

double SceneRenderer::Impl::visibility(const std::vector<Primitive> &prims, const cv::Mat &ids, ObjectId a,
                                       ObjectId b, const Vec3 &centre, double radius) const
{
    // visible: pixels of the id map showing the object; whole: pixels of the
    // rectified view (extended past the image borders) its rays would hit
    // with nothing else in the scene.
    const Vec3 cam = toWorld.transpose() * (centre - leftOrigin);
    if (cam.z() <= radius) return 0;
    const double f = calib.rectFocalPx, u = f * cam.x() / cam.z() + calib.rectCx,
                 v = f * cam.y() / cam.z() + calib.rectCy;
    const double r = 1.3 * f * radius / (cam.z() - radius) + 2;
    std::vector<const Primitive *> own;
    for (const Primitive &p : prims)
        if (p.id == a || p.id == b) own.push_back(&p);
    long whole = 0, visible = 0;
    for (int y = static_cast<int>(std::floor(v - r)); y <= static_cast<int>(std::ceil(v + r)); ++y)
        for (int x = static_cast<int>(std::floor(u - r)); x <= static_cast<int>(std::ceil(u + r)); ++x) {
            const Vec3 dir = (toWorld * Vec3((x - calib.rectCx) / f, (y - calib.rectCy) / f, 1.0)).normalized();
            bool hits = false;
            for (const Primitive *p : own)
                if (intersect(*p, leftOrigin, dir) < kNoHit) { hits = true; break; }
            if (!hits) continue;
            ++whole;
            if (x >= 0 && y >= 0 && x < ids.cols && y < ids.rows) {
                const auto id = static_cast<ObjectId>(ids.at<std::uint8_t>(y, x));
                if (id == a || id == b) ++visible;
            }
        }
    return whole > 0 ? static_cast<double>(visible) / whole : 0.0;
}

Frame SceneRenderer::Impl::renderFrame(int index, bool jpeg) const
{
    Frame frame;
    frame.index = index;
    frame.tMs = 1000.0 * index / options.fps;
    const double tSec = frame.tMs / 1000.0;
    const int w = options.width, h = options.height;

    PersonPose pose;
    const std::vector<Primitive> prims = primitivesAt(tSec, pose);
    cv::Mat leftColour(h, w, CV_32FC3), rightColour(h, w, CV_32FC3);
    frame.truthDisparity.create(h, w, CV_32F);
    frame.truthObjectId.create(h, w, CV_8U);
    if (truthView) {
        cv::Mat scratch(h, w, CV_32FC3);
        renderView(*truthView, prims, nullptr, scratch, &frame.truthDisparity, &frame.truthObjectId);
        renderView(left, prims, nullptr, leftColour, nullptr, nullptr);
    } else {
        renderView(left, prims, nullptr, leftColour, &frame.truthDisparity, &frame.truthObjectId);
    }
    renderView(right, prims, nullptr, rightColour, nullptr, nullptr);

    if (options.motionBlur) {
        // Exposure of half a frame: average 5 sub-frame renders, only in the
        // tiles that moving parts (> 0.5 cm during the exposure) sweep through.
        constexpr int kSub = 5;
        const double exposureSec = 0.5 / options.fps;
        std::vector<std::vector<Primitive>> sub(kSub);
        for (int k = 0; k < kSub; ++k) {
            PersonPose unused;
            sub[k] = primitivesAt(tSec + exposureSec * (k / (kSub - 1.0) - 0.5), unused);
        }
        std::vector<Vec3> sweptCentres;
        std::vector<double> sweptRadii;
        for (size_t i = 0; i < prims.size(); ++i) {
            const Vec3 c0 = sub.front()[i].boundCentre, c1 = sub.back()[i].boundCentre;
            const double r = std::max(sub.front()[i].boundRadius, sub.back()[i].boundRadius);
            const double moved = (sub.front()[i].shape == Shape::Capsule)
                                     ? std::max((sub.front()[i].a - sub.back()[i].a).norm(),
                                                (sub.front()[i].b - sub.back()[i].b).norm())
                                     : (c1 - c0).norm();
            if (moved > 0.5) {
                sweptCentres.push_back(0.5 * (c0 + c1));
                sweptRadii.push_back(r + 0.5 * (c1 - c0).norm() + 1.0);
            }
        }
        if (!sweptCentres.empty()) {
            for (int side = 0; side < 2; ++side) {
                const View &view = side == 0 ? left : right;
                cv::Mat &target = side == 0 ? leftColour : rightColour;
                std::vector<char> mask(view.tiles.size(), 0);
                bool any = false;
                for (size_t t = 0; t < view.tiles.size(); ++t)
                    for (size_t m = 0; m < sweptCentres.size() && !mask[t]; ++m)
                        if (sphereInCone(view.origin, view.tiles[t], sweptCentres[m], sweptRadii[m]))
                            mask[t] = any = true;
                if (!any) continue;
                cv::Mat sum = cv::Mat::zeros(h, w, CV_32FC3), one(h, w, CV_32FC3);
                for (int k = 0; k < kSub; ++k) {
                    renderView(view, sub[k], &mask, one, nullptr, nullptr);
                    sum += one;
                }
                for (int ty = 0; ty < view.tilesY; ++ty)
                    for (int tx = 0; tx < view.tilesX; ++tx)
                        if (mask[static_cast<size_t>(ty) * view.tilesX + tx]) {
                            const cv::Rect roi(tx * kTile, ty * kTile, std::min(kTile, w - tx * kTile),
                                               std::min(kTile, h - ty * kTile));
                            target(roi) = sum(roi) * (1.0 / kSub);
                        }
            }
        }
    }

    // Camera response: lighting gain per channel, sensor noise, 8 bits, JPEG.
    const Vec3 gain = options.lightingChanges ? lightingGain(tSec, lengthSec) : Vec3::Ones();
    for (int side = 0; side < 2; ++side) {
        cv::Mat &colour = side == 0 ? leftColour : rightColour;
        cv::multiply(colour, cv::Scalar(gain.z(), gain.y(), gain.x()), colour);
        if (options.noiseSigma > 0) {
            cv::Mat noise(h, w, CV_32FC3);
            cv::RNG rng(options.seed * 7919u + static_cast<std::uint64_t>(index) * 2 + side + 1);
            rng.fill(noise, cv::RNG::NORMAL, 0.0, options.noiseSigma);
            colour += noise;
        }
        cv::Mat bytes;
        colour.convertTo(bytes, CV_8UC3);  // rounds and saturates
        if (jpeg && options.jpegQuality > 0) {
            std::vector<uchar> buffer;
            cv::imencode(".jpg", bytes, buffer, {cv::IMWRITE_JPEG_QUALITY, options.jpegQuality});
            bytes = cv::imdecode(buffer, cv::IMREAD_COLOR);
        }
        (side == 0 ? frame.left : frame.right) = bytes;
    }

    // Truth.
    frame.truth = truthFromPose(pose);
    frame.truth.head.visibility = visibility(prims, frame.truthObjectId, ObjectId::Head, ObjectId::Hair,
                                             pose.head, 11.0);
    frame.truth.rightHand.visibility = visibility(prims, frame.truthObjectId, ObjectId::RightHand,
                                                  ObjectId::RightHand, pose.right.hand.centre,
                                                  pose.right.hand.radii.maxCoeff());
    frame.truth.leftHand.visibility = visibility(prims, frame.truthObjectId, ObjectId::LeftHand,
                                                 ObjectId::LeftHand, pose.left.hand.centre,
                                                 pose.left.hand.radii.maxCoeff());
    // the visible skin of each object, from the truth maps
    Vec3 skinSum[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    int skinCount[3] = {0, 0, 0};
    for (int y = 0; y < h; ++y) {
        const std::uint8_t *idRow = frame.truthObjectId.ptr<std::uint8_t>(y);
        const float *dispRow = frame.truthDisparity.ptr<float>(y);
        for (int x = 0; x < w; ++x) {
            const auto id = static_cast<ObjectId>(idRow[x]);
            const int k = id == ObjectId::Head ? 0 : id == ObjectId::RightHand ? 1 : id == ObjectId::LeftHand ? 2 : -1;
            if (k < 0 || !(dispRow[x] > 0)) continue;
            skinSum[k] += calib.unproject(Vec3(x, y, dispRow[x]));
            ++skinCount[k];
        }
    }
    ObjectTruth *objects[3] = {&frame.truth.head, &frame.truth.rightHand, &frame.truth.leftHand};
    for (int k = 0; k < 3; ++k)
        if (skinCount[k] > 0) {
            objects[k]->visibleSkin = skinSum[k] / skinCount[k];
            objects[k]->visibleSkinPixels = skinCount[k];
        }
    return frame;
}

Truth SceneRenderer::Impl::truthFromPose(const PersonPose &pose) const
{
    Truth truth;
    const auto fill = [&](ObjectTruth &object, const Vec3 &world) {
        object.world = world;
        const Vec3 uvd = calib.project(world);
        object.u = uvd.x();
        object.v = uvd.y();
        object.d = uvd.z();
        object.visibility = -1;  // known only once rendered
        object.visibleSkin = world;
    };
    fill(truth.head, pose.head);
    fill(truth.rightHand, pose.right.hand.centre);
    fill(truth.leftHand, pose.left.hand.centre);
    truth.rightShoulder = pose.right.shoulder;
    truth.leftShoulder = pose.left.shoulder;
    truth.rightArmDirection = (pose.right.hand.centre - pose.right.shoulder).normalized();
    truth.pointingTarget = pose.pointingTarget;
    return truth;
}

// ------------------------------------------------------------------ SceneRenderer

SceneRenderer::SceneRenderer(const SceneOptions &options) : impl_(std::make_unique<Impl>(options)) {}
SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer &&) noexcept = default;
SceneRenderer &SceneRenderer::operator=(SceneRenderer &&) noexcept = default;

const SceneOptions &SceneRenderer::options() const { return impl_->options; }
int SceneRenderer::frameCount() const { return impl_->frames; }
double SceneRenderer::frameTimeMs(int index) const { return 1000.0 * index / impl_->options.fps; }
const RigCalibration &SceneRenderer::calibration() const { return impl_->calib; }

const std::vector<MotionTruth> &SceneRenderer::motions() const
{
    return impl_->motionList;
}

Frame SceneRenderer::render(int index) const { return impl_->renderFrame(index, true); }
Frame SceneRenderer::renderUncompressed(int index) const { return impl_->renderFrame(index, false); }

Truth SceneRenderer::truthAt(double tMs) const
{
    return impl_->truthFromPose(impl_->scenario.poseAt(tMs / 1000.0));
}

}  // namespace hot::scene
