// evaluate.h - end-to-end accuracy of hot_demo's pipeline on a rendered scene against its exact truth.
//
//   hot::scene::SceneOptions scene;  scene.scenario = "strokes";
//   hot::eval::Metrics m = hot::eval::evaluate(scene);
//   m.head.detectionRate, m.head.medianErrorCm, m.motion.f1, ...
//
// Every frame of the scene is rendered, run through hot::demo::Pipeline
// (trackLib + hmLib, exactly what hot_demo runs on a recording) and compared
// with the renderer's truth. All lengths are cm, angles degrees, times ms.
#pragma once

#include <pipeline.h>
#include <scene/scene.h>

#include <tracklib/tlCalib.h>

#include <Eigen/Core>

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace hot::eval {

// The tlCalib of a rendered rig (its calib.yml, without the file): the raw,
// possibly distorted cameras, so the tracker rectifies as on a recording.
tlCalib calibOf(const hot::scene::RigCalibration &rig);

// What "visible" means for the detection rate: the truth's visible fraction
// is at least minVisibility and its centroid projects inside the image.
struct EvalOptions {
    double minVisibility = 0.5;
    // A hand is swapped when it is reported closer to the other hand's truth
    // than to its own, and within this distance of the other's truth [cm]
    // (further away it sits on something else, which is an error, not a swap).
    double swapGateCm = 20.0;
    // A detected and a truth movement match when their overlap in time is at
    // least this share of each one's duration.
    double minOverlap = 0.5;
    hot::demo::DemoConfig config{};
    // When set, each frame's hand truth beside what was reported, and the
    // module's hand decisions (hlModule::setTrace), as text lines
    // (hot_eval --trace, docs/HMLIB.md "Tracing the hands").
    std::ostream *trace = nullptr;
};

// One tracked part over the run.
struct ObjectMetrics {
    int visibleFrames = 0;   // frames where the truth is visible (EvalOptions)
    int detectedFrames = 0;  // of those, frames reported with status "ok"
    int falseFrames = 0;     // "ok" while the truth is not visible
    double detectionRate = 0.0; // detectedFrames / visibleFrames (1 when nothing was visible)
    // 3D distance of the reported position (the tracker's measurement of the
    // frame, as the stream writes it) to the truth centroid, over detected
    // frames; and to the truth's visible-skin mean (the surface a skin and
    // disparity sensor sees), which tells a constant surface offset from noise.
    double medianErrorCm = 0.0, p95ErrorCm = 0.0;
    double medianSkinErrorCm = 0.0, p95SkinErrorCm = 0.0;
    Eigen::Vector3d meanBiasCm = Eigen::Vector3d::Zero(); // mean (reported - centroid)
};

// Frames where a hand carries the other hand's label (EvalOptions::swapGateCm).
struct SwapMetrics {
    int swappedFrames = 0;
    int episodes = 0;       // runs of consecutive swapped frames
    double longestMs = 0.0; // duration of the longest run (frames x frame period)
};

// Median absolute errors of the CONTRACTS section 2 parameters against those
// computed from the truth centroids, over frames with a valid arm.
struct ArmErrors {
    int frames = 0;
    double radiusCm = 0.0, vertDeg = 0.0, horDeg = 0.0;
};
struct PoseMetrics {
    ArmErrors right, left;             // the stream's (damped) pose
    ArmErrors rightRaw, leftRaw;       // from this frame's measured head and hand (undamped)
};

// Right-hand movements (motion_end events) against the scene's MotionTruth.
struct MotionMetrics {
    int truthSegments = 0, detectedSegments = 0, matched = 0, correctlyClassified = 0;
    double precision = 0.0, recall = 0.0, f1 = 0.0;
    bool hasTruth() const { return truthSegments > 0; }
};

// The priority threshold (table 4.6) the stream reports.
struct ActivityMetrics {
    std::string finalThreshold;   // at the last frame
    int framesAfterWarmup = 0;    // frames after the first short period (4 s by default)
    double shareLow = 0.0, shareMedium = 0.0, shareHigh = 0.0; // of those frames
};

// The right arm's pointing point on the board against the truth target, over
// frames where the truth points at the board and its arm is extended
// (truth shoulder-hand distance >= PointingConfig::minReachCm).
struct PointingMetrics {
    int truthFrames = 0, reportedFrames = 0;
    double medianErrorCm = 0.0, p95ErrorCm = 0.0;
};

struct Metrics {
    std::string scenario;
    int frames = 0;
    double framePeriodMs = 0.0;
    int humanOkFrames = 0; // frames with head and both hands found
    ObjectMetrics head, rightHand, leftHand;
    SwapMetrics swaps;
    PoseMetrics pose;
    MotionMetrics motion;
    ActivityMetrics activity;
    PointingMetrics pointing;
    std::string error; // non-empty: the pipeline refused the calibration or a frame
};

// Progress: frames done of total.
using ProgressFn = std::function<void(int done, int total)>;

// Renders every frame of `scene`, runs the pipeline on it and measures.
// Throws std::invalid_argument for a bad scene (as SceneRenderer does).
Metrics evaluate(const hot::scene::SceneOptions &scene, const EvalOptions &options = {},
                 const ProgressFn &progress = {});

// The scene variants of hot_eval: "clean", "hard" (SceneOptions::setHard),
// or one hard case alone: bareForearms, skinFurniture, beigeShirt,
// lightingChanges, jpeg (quality 85), noise (sigma 2), motionBlur, realLens,
// tilt (5 degrees down: the standing head stays in a 320x240 image),
// secondPerson, weakTexture.
const std::vector<std::string> &variantNames();
// Applies variant `name` to `scene`; "a+b" applies a and then b (e.g.
// "bareForearms+jpeg", a part of the hard mix). RETURN false when a name is unknown.
bool applyVariant(const std::string &name, hot::scene::SceneOptions &scene);

// One promise of the hot_demo and hmLib work items, checked on one run.
struct Promise {
    std::string name;     // e.g. "head median <= 2 cm"
    bool held = false;
    std::string measured; // e.g. "0.6 cm"
};
// The promises that apply to `metrics.scenario` (detection, 3D errors, swaps
// and pose everywhere; segmentation on strokes; the priority threshold on
// still, typing and walking; pointing on pointing).
std::vector<Promise> checkPromises(const Metrics &metrics);

// Median and 95th percentile (nearest rank) of `values`; 0 when empty.
double median(std::vector<double> values);
double percentile(std::vector<double> values, double fraction);

// Temporal overlap matching of MotionMetrics: detected [start, end] pairs
// against truth segments (one-to-one, greedy on overlap), `linear` flags
// compared for the matched pairs. Exposed for tests of the matching itself.
struct Segment {
    double startMs = 0.0, endMs = 0.0;
    bool linear = true;
};
MotionMetrics matchSegments(const std::vector<Segment> &truth, const std::vector<Segment> &detected,
                            double minOverlap = 0.5);

} // namespace hot::eval
