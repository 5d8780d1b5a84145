/// @file scene.h - synthetic stereo scenes with exact ground truth: a person in a room, rendered by ray casting.
//
// Everything is in the world frame of CONTRACTS.md section 1 (cm, X right,
// Y up, Z forward, origin on the floor below the left camera). The person
// faces the camera, so their right hand lies towards -X.
//
//   hot::scene::SceneOptions options;             // 320x240, 15 fps, "still"
//   options.scenario = "strokes";
//   hot::scene::SceneRenderer renderer(options);   // throws std::invalid_argument
//   for (int i = 0; i < renderer.frameCount(); ++i) {
//       hot::scene::Frame frame = renderer.render(i);   // BGR pair + truth
//       ... frame.truth.rightHand.world, frame.truth.rightHand.u ...
//   }
//   hot::scene::writeSequence(options, "out");     // CONTRACTS.md section 4 + truth
//
// This library does not depend on trackLib; the calibration it writes is
// what tlCalibLoad / tlTrackerSetCalib read.
#ifndef HOT_SCENE_SCENE_H
#define HOT_SCENE_SCENE_H

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace hot::scene {

/// What to render. Defaults give a clean scene; each hard case is a flag.
struct SceneOptions {
    int width = 320, height = 240;      ///< image size [px]
    double fps = 15;                    ///< frame rate; frame i is at t = 1000 i / fps [ms]
    double seconds = 0;                 ///< length [s]; <= 0: the scenario's natural length
    std::string scenario = "still";     ///< one of scenarioNames()
    double focalPx = 0;                 ///< 0: 300 px scaled with width / 320
    double baselineCm = 12;
    double cameraHeightCm = 120;
    double tiltDeg = 0;                 ///< rig pitched down [deg]; positive looks down
    int skinTone = 2;                   ///< 0 (dark) .. skinToneCount()-1 (light), same chromaticity
    std::uint64_t seed = 1;             ///< textures, noise, jitter; same seed -> same images

    // Hard cases (what breaks naive trackers).
    bool bareForearms = false;          ///< short sleeves: skin-coloured forearms joined to the hands
    bool skinFurniture = false;         ///< skin-coloured wooden cabinet behind the person, door at their depth
    bool beigeShirt = false;            ///< shirt just outside the skin box (instead of striped clothes)
    bool lightingChanges = false;       ///< slow drift and a sudden step of per-channel gain
    int jpegQuality = 0;                ///< 0: lossless; 1-100: images pass through JPEG at that quality
    bool motionBlur = false;            ///< average sub-frame renders where parts move (exposure 1/2 frame)
    double noiseSigma = 0;              ///< Gaussian sensor noise [grey levels]
    bool realLens = false;              ///< distortion, unequal intrinsics, small rotation (written to calib.yml)
    bool secondPerson = false;          ///< a second person walking across the background
    bool weakTexture = false;           ///< walls with very low texture contrast

    /// Turns on a realistic mix: bare forearms, skin furniture, lighting
    /// changes, JPEG 85 (unless set), motion blur, noise 2, second person.
    void setHard();
};

/// The scenario names hot_scene and SceneOptions::scenario accept:
/// still, typing, strokes, waving, walking, crossing, pointing.
const std::vector<std::string> &scenarioNames();

/// Number of skin tones; tone k has albedo brightness rising with k and the
/// normalised chromaticity nr 97.5, ng 76.5 (the seed's skin box centre).
int skinToneCount();

/// Linear RGB albedo (0..1 per channel) of skin tone `tone` and of the beige
/// shirt, for tests that check chromaticity.
Eigen::Vector3d skinAlbedoRgb(int tone);
Eigen::Vector3d beigeAlbedoRgb();

/// Object ids of the truth id map (one byte per pixel).
enum class ObjectId : std::uint8_t {
    None = 0, Room = 1, Desk = 2, Furniture = 3,
    Head = 10, Hair = 11, Neck = 12, Torso = 13, Legs = 14,
    RightUpperArm = 15, RightForearm = 16, RightHand = 17,
    LeftUpperArm = 18, LeftForearm = 19, LeftHand = 20,
    OtherPerson = 30,
};

/// Truth of one tracked object (head = head ellipsoid centre, hands = hand ellipsoid centres).
struct ObjectTruth {
    Eigen::Vector3d world = Eigen::Vector3d::Zero();  ///< centroid, world frame [cm]
    double u = 0, v = 0;    ///< projection into the rectified left image [px]
    double d = 0;           ///< disparity of the centroid [px]
    double visibility = 0;  ///< visible fraction of its pixels (head: skin and hair); 0 hidden or out of frame
    /// Mean world point [cm] of the object's visible skin pixels (the head's
    /// face without the hair): what a skin-and-disparity tracker can see, on
    /// the surface, so nearer and (for the head) lower than `world`. Equal to
    /// `world` when nothing is visible, and from truthAt().
    Eigen::Vector3d visibleSkin = Eigen::Vector3d::Zero();
    int visibleSkinPixels = 0;  ///< pixel count of that mean
};

/// Truth of one frame.
struct Truth {
    ObjectTruth head, rightHand, leftHand;
    Eigen::Vector3d rightShoulder = Eigen::Vector3d::Zero();  ///< shoulder joint [cm]
    Eigen::Vector3d leftShoulder = Eigen::Vector3d::Zero();
    Eigen::Vector3d rightArmDirection = Eigen::Vector3d::UnitZ();  ///< unit, right shoulder -> right hand
    std::optional<Eigen::Vector3d> pointingTarget;  ///< on the board (Z = -50), while pointing at it
};

/// A scripted movement (CONTRACTS.md section 3), e.g. the strokes of `strokes`.
struct MotionTruth {
    std::string object;     ///< "head", "right_hand", "left_hand"
    double startMs = 0, endMs = 0;
    Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();  ///< [cm]
    bool linear = true;     ///< straight-line path
};

/// One rendered stereo frame.
struct Frame {
    int index = 0;
    double tMs = 0;
    cv::Mat left, right;        ///< CV_8UC3 BGR, as the cameras see them (raw, distorted with realLens)
    Truth truth;
    cv::Mat truthDisparity;     ///< CV_32F, rectified left image: disparity of the nearest surface [px]
    cv::Mat truthObjectId;      ///< CV_8U, rectified left image: ObjectId of the nearest surface
};

/// The rig as calib.yml holds it (CONTRACTS.md section 4), and the rectified
/// geometry (stereoRectify with CALIB_ZERO_DISPARITY, alpha 0; for the ideal
/// rig, M1 itself) that defines the world frame and the truth (u, v, d).
struct RigCalibration {
    int width = 0, height = 0;
    cv::Mat M1, D1, M2, D2, R, T;   ///< CV_64F; T in cm
    double cameraHeightCm = 120, cameraTiltDeg = 0;
    double rectFocalPx = 0, rectCx = 0, rectCy = 0, rectBaselineCm = 0;

    /// World point [cm] -> rectified left (u, v, d) [px]. Precondition: in front of the rig.
    Eigen::Vector3d project(const Eigen::Vector3d &world) const;
    /// Rectified left (u, v, d) [px], d > 0 -> world point [cm].
    Eigen::Vector3d unproject(const Eigen::Vector3d &uvd) const;
    /// Writes calib.yml (cv::FileStorage YAML, the CONTRACTS keys). RETURN true on success.
    bool save(const std::string &path) const;
};

/// Renders the frames of one scene. Thread-safe for concurrent render() calls.
class SceneRenderer {
public:
    /// Throws std::invalid_argument on an unknown scenario or bad sizes.
    explicit SceneRenderer(const SceneOptions &options);
    ~SceneRenderer();
    SceneRenderer(SceneRenderer &&) noexcept;
    SceneRenderer &operator=(SceneRenderer &&) noexcept;

    const SceneOptions &options() const;
    int frameCount() const;
    double frameTimeMs(int index) const;
    const RigCalibration &calibration() const;
    /// The scripted movements of the whole scene (the four strokes of `strokes`; empty otherwise).
    const std::vector<MotionTruth> &motions() const;

    /// Renders frame `index` (0 <= index < frameCount(); any index works, time runs on).
    Frame render(int index) const;
    /// Truth only (no images), cheap: for checking scripts. Visibility is -1 (known only once rendered).
    Truth truthAt(double tMs) const;

    /// Render without the JPEG round trip (writeSequence encodes the files itself).
    Frame renderUncompressed(int index) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Progress of writeSequence: frames written so far, of total.
using ProgressFn = std::function<void(int framesDone, int framesTotal)>;

/// Writes the recorded-sequence directory of CONTRACTS.md section 4 (calib.yml,
/// frames.csv, left/NNNNNN.png|.jpg, right/...) plus truth.jsonl (one JSON object
/// a frame) and segments.json (MotionTruth list). Creates `dir` if needed.
/// With `truthMaps`, also truth_disparity/NNNNNN.png (16-bit, disparity x 256,
/// 0 where nothing) and truth_ids/NNNNNN.png (8-bit ObjectId), rectified left.
/// RETURN 0, or -1 (bad options) / -2 (I/O error) with a message in *error (may be NULL).
int writeSequence(const SceneOptions &options, const std::string &dir,
                  const ProgressFn &progress = {}, std::string *error = nullptr, bool truthMaps = false);

}  // namespace hot::scene

#endif  // HOT_SCENE_SCENE_H
