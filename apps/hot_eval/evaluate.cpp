// evaluate.cpp - renders a scene, runs hot_demo's pipeline on every frame and measures it against the truth.
#include "evaluate.h"

#include <hmlib/hlPose.h>
#include <hmlib/hlTypes.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <stdexcept>

namespace hot::eval {
namespace {

// Copies a CV_64F matrix into a row-major array of at most `capacity` entries (the rest 0).
void copyInto(const cv::Mat &mat, double *out, int capacity)
{
    std::fill(out, out + capacity, 0.0);
    if (mat.empty())
        return;
    cv::Mat m;
    mat.convertTo(m, CV_64F);
    m = m.reshape(1, 1).clone();
    const int n = std::min<int>(capacity, static_cast<int>(m.total()));
    for (int i = 0; i < n; ++i)
        out[i] = m.at<double>(0, i);
}

// One part's trace line (EvalOptions::trace): the truth's image point,
// disparity, distance along the optical axis and visibility, the side [px]
// of the module's blob there (`widthCm`, handWidthCm or headWidthCm, at its
// disparity), and what was reported with its error to the centroid.
void traceHand(std::ostream &out, const char *name, const hot::scene::ObjectTruth &truth,
               const hot::scene::RigCalibration &rig, double widthCm, const hot::demo::ObjectReport &report)
{
    char text[240];
    const double depthCm = truth.d > 0.0 ? rig.rectFocalPx * rig.rectBaselineCm / truth.d : 0.0;
    std::snprintf(text, sizeof text, "  %s truth (%.1f, %.1f) d %.2f px, z %.0f cm, visible %.2f, blob %.1f px; ",
                  name, truth.u, truth.v, truth.d, depthCm, truth.visibility, truth.d * widthCm / rig.rectBaselineCm);
    out << text << report.status;
    if (report.hasPosition()) {
        const Eigen::Vector3d off = report.world - truth.world;
        const Eigen::Vector3d skinOff = report.world - truth.visibleSkin;
        std::snprintf(text, sizeof text,
                      " (%.1f, %.1f) d %.2f px, %.1f cm off (x %.1f, y %.1f, z %.1f; skin z %.1f, skin d %.2f px)",
                      report.image.x(), report.image.y(), report.image.z(), off.norm(), off.x(), off.y(), off.z(),
                      skinOff.z(), rig.project(truth.visibleSkin).z());
        out << text;
    }
    out << "\n";
}

// The right hand's damped speed, what the segmenter reads, and each
// movement of the right hand that ended this frame (what the strokes F1
// matches against the script).
void traceMotion(std::ostream &out, double speedCmPerS, const std::vector<hot::demo::MotionReport> &events)
{
    char text[240];
    std::snprintf(text, sizeof text, "  right speed %.1f cm/s\n", speedCmPerS);
    out << text;
    for (const hot::demo::MotionReport &event : events) {
        if (event.object != "right_hand")
            continue;
        std::snprintf(text, sizeof text, "  right motion_end %.0f-%.0f ms, %s%s\n", event.startMs, event.endMs,
                      event.linear ? "linear" : "non-linear", event.periodic ? ", periodic" : "");
        out << text;
    }
}

// One arm's trace line: the reported arm's horizontal and vertical angles
// against the truth's, and the horizontal angle error with the truth's head
// and the reported hand, and with the reported head and the truth's hand
// (which of the two measurements carries the error) [deg].
void traceArm(std::ostream &out, const char *name, const hot::demo::ArmReport &arm, const hot::scene::Truth &truth,
              const hot::demo::ObjectReport &head, const hot::demo::ObjectReport &hand, int side)
{
    const hot::scene::ObjectTruth &handTruth = side < 0 ? truth.rightHand : truth.leftHand;
    const hlArmPose real = hlPose::armPose(truth.head.world, handTruth.world, side);
    const hlArmPose handOnly = hlPose::armPose(truth.head.world, hand.world, side);
    const hlArmPose headOnly = hlPose::armPose(head.world, handTruth.world, side);
    char text[200];
    std::snprintf(text, sizeof text,
                  "  %s arm hor %.1f (truth %.1f, err %.1f; hand alone %.1f, head alone %.1f) vert %.1f (truth %.1f)\n",
                  name, arm.horAngle, real.horAngle, hlWrapDeg(arm.horAngle - real.horAngle),
                  hlWrapDeg(handOnly.horAngle - real.horAngle), hlWrapDeg(headOnly.horAngle - real.horAngle),
                  arm.vertAngle, real.vertAngle);
    out << text;
}

bool visible(const hot::scene::ObjectTruth &truth, int width, int height, double minVisibility)
{
    return truth.visibility >= minVisibility && truth.u >= 0 && truth.u < width && truth.v >= 0 &&
           truth.v < height;
}

// Errors of one part, accumulated frame by frame.
struct ObjectAccumulator {
    ObjectMetrics metrics;
    std::vector<double> centroid, skin;

    void add(const hot::demo::ObjectReport &report, const hot::scene::ObjectTruth &truth, bool isVisible)
    {
        const bool ok = report.status == "ok";
        if (!isVisible) {
            metrics.falseFrames += ok;
            return;
        }
        ++metrics.visibleFrames;
        if (!ok)
            return;
        ++metrics.detectedFrames;
        centroid.push_back((report.world - truth.world).norm());
        skin.push_back((report.world - truth.visibleSkin).norm());
        metrics.meanBiasCm += report.world - truth.world;
    }

    ObjectMetrics finish()
    {
        ObjectMetrics m = metrics;
        m.detectionRate = m.visibleFrames > 0 ? double(m.detectedFrames) / m.visibleFrames : 1.0;
        m.medianErrorCm = median(centroid);
        m.p95ErrorCm = percentile(centroid, 0.95);
        m.medianSkinErrorCm = median(skin);
        m.p95SkinErrorCm = percentile(skin, 0.95);
        if (m.detectedFrames > 0)
            m.meanBiasCm /= m.detectedFrames;
        return m;
    }
};

struct ArmAccumulator {
    std::vector<double> radius, vert, hor;
    void add(const hlArmPose &measured, const hlArmPose &truth)
    {
        radius.push_back(std::abs(measured.radius - truth.radius));
        vert.push_back(std::abs(hlWrapDeg(measured.vertAngle - truth.vertAngle)));
        hor.push_back(std::abs(hlWrapDeg(measured.horAngle - truth.horAngle)));
    }
    ArmErrors finish() const
    {
        return ArmErrors{static_cast<int>(radius.size()), median(radius), median(vert), median(hor)};
    }
};

// True when `hand` (reported) carries the label of `other`.
bool swapped(const hot::demo::ObjectReport &hand, const hot::scene::ObjectTruth &own,
             const hot::scene::ObjectTruth &other, double gateCm)
{
    if (hand.status != "ok")
        return false;
    const double toOther = (hand.world - other.world).norm();
    return toOther < (hand.world - own.world).norm() && toOther < gateCm;
}

} // namespace

tlCalib calibOf(const hot::scene::RigCalibration &rig)
{
    tlCalib calib;
    std::memset(&calib, 0, sizeof calib);
    calib.imageWidth = rig.width;
    calib.imageHeight = rig.height;
    copyInto(rig.M1, calib.M1, 9);
    copyInto(rig.D1, calib.D1, 14);
    copyInto(rig.M2, calib.M2, 9);
    copyInto(rig.D2, calib.D2, 14);
    copyInto(rig.R, calib.R, 9);
    copyInto(rig.T, calib.T, 3);
    calib.cameraHeightCm = rig.cameraHeightCm;
    calib.cameraTiltDeg = rig.cameraTiltDeg;
    return calib;
}

const std::vector<std::string> &variantNames()
{
    static const std::vector<std::string> names = {
        "clean",       "hard",  "bareForearms", "skinFurniture", "beigeShirt", "lightingChanges", "jpeg",
        "noise",       "motionBlur", "realLens", "tilt",          "secondPerson", "weakTexture"};
    return names;
}

bool applyVariant(const std::string &name, hot::scene::SceneOptions &scene)
{
    // "a+b": each part in turn, to tell which hard case of a mix breaks a promise.
    if (const auto plus = name.find('+'); plus != std::string::npos)
        return applyVariant(name.substr(0, plus), scene) && applyVariant(name.substr(plus + 1), scene);
    if (name == "clean") return true;
    if (name == "hard") scene.setHard();
    else if (name == "bareForearms") scene.bareForearms = true;
    else if (name == "skinFurniture") scene.skinFurniture = true;
    else if (name == "beigeShirt") scene.beigeShirt = true;
    else if (name == "lightingChanges") scene.lightingChanges = true;
    else if (name == "jpeg") scene.jpegQuality = 85;   // setHard's quality
    else if (name == "noise") scene.noiseSigma = 2.0;  // setHard's sigma [grey levels]
    else if (name == "motionBlur") scene.motionBlur = true;
    else if (name == "realLens") scene.realLens = true;
    else if (name == "tilt") scene.tiltDeg = 5.0;
    else if (name == "secondPerson") scene.secondPerson = true;
    else if (name == "weakTexture") scene.weakTexture = true;
    else return false;
    return true;
}

std::vector<Promise> checkPromises(const Metrics &m)
{
    std::vector<Promise> promises;
    const auto cm = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f cm", v);
        return std::string(text);
    };
    const auto add = [&](std::string name, bool held, std::string measured) {
        promises.push_back({std::move(name), held, std::move(measured)});
    };
    add("head detected >= 98%", m.head.detectionRate >= 0.98,
        std::to_string(m.head.detectedFrames) + "/" + std::to_string(m.head.visibleFrames));
    add("head median <= 2 cm", m.head.detectedFrames > 0 && m.head.medianErrorCm <= 2.0,
        m.head.detectedFrames > 0 ? cm(m.head.medianErrorCm) : "never found");
    for (const auto &[name, hand] : {std::pair<const char *, const ObjectMetrics &>{"right hand", m.rightHand},
                                     std::pair<const char *, const ObjectMetrics &>{"left hand", m.leftHand}}) {
        if (hand.visibleFrames == 0)
            continue;
        add(std::string(name) + " median <= 4 cm", hand.detectedFrames > 0 && hand.medianErrorCm <= 4.0,
            hand.detectedFrames > 0 ? cm(hand.medianErrorCm) : "never found");
    }
    char text[64];
    std::snprintf(text, sizeof text, "%.0f ms", m.swaps.longestMs);
    add("no swap > 500 ms", m.swaps.longestMs <= 500.0, text);
    for (const auto &[name, arm] : {std::pair<const char *, const ArmErrors &>{"right", m.pose.right},
                                    std::pair<const char *, const ArmErrors &>{"left", m.pose.left}}) {
        if (arm.frames == 0)
            continue;
        std::snprintf(text, sizeof text, "vert %.1f, hor %.1f deg", arm.vertDeg, arm.horDeg);
        add(std::string(name) + " arm angles median <= 5 deg", arm.vertDeg <= 5.0 && arm.horDeg <= 5.0, text);
    }
    if (m.motion.hasTruth()) {
        std::snprintf(text, sizeof text, "%.2f (%d/%d matched of %d)", m.motion.f1, m.motion.matched,
                      m.motion.truthSegments, m.motion.detectedSegments);
        add("strokes F1 >= 0.9", m.motion.f1 >= 0.9, text);
        std::snprintf(text, sizeof text, "%d/%d", m.motion.correctlyClassified, m.motion.matched);
        add("strokes linear/non-linear correct",
            m.motion.matched > 0 && m.motion.correctlyClassified == m.motion.matched, text);
    }
    // Table 4.6 (docs/HMLIB.md): still -> medium (left out of the table, see
    // there), typing (agitation without motion) -> medium, walking (hand and
    // body motion without agitation) -> low.
    const std::string expected = m.scenario == "still" || m.scenario == "typing" ? "medium"
                                 : m.scenario == "walking"                       ? "low"
                                                                                 : "";
    if (!expected.empty())
        add("priority threshold " + expected, m.activity.finalThreshold == expected, m.activity.finalThreshold);
    if (m.pointing.truthFrames > 0)
        add("pointing median < 20 cm", m.pointing.reportedFrames > 0 && m.pointing.medianErrorCm < 20.0,
            m.pointing.reportedFrames > 0 ? cm(m.pointing.medianErrorCm) : "never reported");
    return promises;
}

double median(std::vector<double> values)
{
    return percentile(std::move(values), 0.5);
}

double percentile(std::vector<double> values, double fraction)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    // nearest rank: the smallest value with at least `fraction` of them at or below it
    const size_t rank = static_cast<size_t>(std::ceil(fraction * values.size()));
    return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

MotionMetrics matchSegments(const std::vector<Segment> &truth, const std::vector<Segment> &detected,
                            double minOverlap)
{
    MotionMetrics m;
    m.truthSegments = static_cast<int>(truth.size());
    m.detectedSegments = static_cast<int>(detected.size());
    // All qualifying pairs, best overlap first, taken one-to-one.
    struct Pair {
        double overlap;
        size_t t, d;
    };
    std::vector<Pair> pairs;
    for (size_t t = 0; t < truth.size(); ++t)
        for (size_t d = 0; d < detected.size(); ++d) {
            const double overlap = std::min(truth[t].endMs, detected[d].endMs) -
                                   std::max(truth[t].startMs, detected[d].startMs);
            const double truthLength = truth[t].endMs - truth[t].startMs;
            const double detectedLength = detected[d].endMs - detected[d].startMs;
            if (overlap > 0 && overlap >= minOverlap * truthLength && overlap >= minOverlap * detectedLength)
                pairs.push_back({overlap, t, d});
        }
    std::sort(pairs.begin(), pairs.end(), [](const Pair &a, const Pair &b) { return a.overlap > b.overlap; });
    std::vector<bool> truthUsed(truth.size()), detectedUsed(detected.size());
    for (const Pair &p : pairs) {
        if (truthUsed[p.t] || detectedUsed[p.d])
            continue;
        truthUsed[p.t] = detectedUsed[p.d] = true;
        ++m.matched;
        m.correctlyClassified += truth[p.t].linear == detected[p.d].linear;
    }
    m.precision = m.detectedSegments > 0 ? double(m.matched) / m.detectedSegments : 0.0;
    m.recall = m.truthSegments > 0 ? double(m.matched) / m.truthSegments : 0.0;
    m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0.0;
    return m;
}

Metrics evaluate(const hot::scene::SceneOptions &scene, const EvalOptions &options, const ProgressFn &progress)
{
    const hot::scene::SceneRenderer renderer(scene);
    Metrics metrics;
    metrics.scenario = scene.scenario;
    metrics.frames = renderer.frameCount();
    metrics.framePeriodMs = 1000.0 / scene.fps;

    hot::demo::Pipeline pipeline(calibOf(renderer.calibration()), options.config);
    if (!pipeline.ok()) {
        metrics.error = pipeline.error();
        return metrics;
    }
    const int width = renderer.calibration().width, height = renderer.calibration().height;
    if (options.trace)
        pipeline.setModuleTrace([out = options.trace](const std::string &line) { *out << "  " << line << "\n"; });
    const hlTimerParams &timer = pipeline.human().timer().params();
    const double warmupMs = timer.sampleMs * timer.samplesPerShort;

    ObjectAccumulator head, right, left;
    ArmAccumulator rightArm, leftArm, rightRaw, leftRaw;
    std::vector<Segment> detected;
    int thresholdCounts[3] = {0, 0, 0};
    std::vector<double> pointingErrors;
    int swapRun = 0;
    const double firstMs = renderer.frameTimeMs(0);

    for (int i = 0; i < metrics.frames; ++i) {
        const hot::scene::Frame frame = renderer.render(i);
        hot::demo::FrameReport report;
        if (options.trace)
            *options.trace << "frame " << i << " t " << frame.tMs << " ms\n";
        if (!pipeline.process(i, frame.tMs, frame.left, frame.right, report)) {
            metrics.error = "frame " + std::to_string(i) + ": " + pipeline.error();
            return metrics;
        }
        const hot::scene::Truth &truth = frame.truth;
        if (options.trace) {
            const double handWidthCm = options.config.module.handWidthCm;
            traceHand(*options.trace, "right", truth.rightHand, renderer.calibration(), handWidthCm, report.rightHand);
            traceHand(*options.trace, "left", truth.leftHand, renderer.calibration(), handWidthCm, report.leftHand);
            traceHand(*options.trace, "head", truth.head, renderer.calibration(), options.config.module.headWidthCm,
                      report.head);
            if (report.pose.valid && report.pose.right && report.rightHand.status == "ok")
                traceArm(*options.trace, "right", *report.pose.right, truth, report.head, report.rightHand, -1);
            if (report.pose.valid && report.pose.left && report.leftHand.status == "ok")
                traceArm(*options.trace, "left", *report.pose.left, truth, report.head, report.leftHand, +1);
            traceMotion(*options.trace, pipeline.human().rightHand().speed(), report.events);
        }
        head.add(report.head, truth.head, visible(truth.head, width, height, options.minVisibility));
        right.add(report.rightHand, truth.rightHand,
                  visible(truth.rightHand, width, height, options.minVisibility));
        left.add(report.leftHand, truth.leftHand, visible(truth.leftHand, width, height, options.minVisibility));
        metrics.humanOkFrames += report.human == "ok";

        // swaps: a run of frames where either hand carries the other's label
        const bool rightSwapped = swapped(report.rightHand, truth.rightHand, truth.leftHand, options.swapGateCm);
        const bool leftSwapped = swapped(report.leftHand, truth.leftHand, truth.rightHand, options.swapGateCm);
        const bool isSwapped = rightSwapped || leftSwapped;
        if (options.trace && isSwapped)
            *options.trace << "  swapped:" << (rightSwapped ? " right nearer the left truth" : "")
                           << (leftSwapped ? " left nearer the right truth" : "") << "\n";
        if (isSwapped) {
            ++metrics.swaps.swappedFrames;
            if (swapRun++ == 0)
                ++metrics.swaps.episodes;
            metrics.swaps.longestMs = std::max(metrics.swaps.longestMs, swapRun * metrics.framePeriodMs);
        } else {
            swapRun = 0;
        }

        // pose: the stream's damped arms, and the arms of this frame's measurements
        const hlArmPose rightTruth = hlPose::armPose(truth.head.world, truth.rightHand.world, -1);
        const hlArmPose leftTruth = hlPose::armPose(truth.head.world, truth.leftHand.world, +1);
        if (report.pose.valid && report.pose.right && report.rightHand.status == "ok")
            rightArm.add({report.pose.right->radius, report.pose.right->vertAngle, report.pose.right->horAngle},
                         rightTruth);
        if (report.pose.valid && report.pose.left && report.leftHand.status == "ok")
            leftArm.add({report.pose.left->radius, report.pose.left->vertAngle, report.pose.left->horAngle},
                        leftTruth);
        if (report.head.status == "ok" && report.rightHand.status == "ok")
            rightRaw.add(hlPose::armPose(report.head.world, report.rightHand.world, -1), rightTruth);
        if (report.head.status == "ok" && report.leftHand.status == "ok")
            leftRaw.add(hlPose::armPose(report.head.world, report.leftHand.world, +1), leftTruth);

        for (const hot::demo::MotionReport &event : report.events)
            if (event.object == "right_hand")
                detected.push_back({event.startMs, event.endMs, event.linear});

        if (frame.tMs - firstMs >= warmupMs) {
            ++metrics.activity.framesAfterWarmup;
            const std::string &t = report.activity.priorityThreshold;
            ++thresholdCounts[t == "low" ? 0 : t == "medium" ? 1 : 2];
        }
        metrics.activity.finalThreshold = report.activity.priorityThreshold;

        if (truth.pointingTarget &&
            (truth.rightHand.world - truth.rightShoulder).norm() >= options.config.pointing.minReachCm) {
            ++metrics.pointing.truthFrames;
            if (report.pointing) {
                ++metrics.pointing.reportedFrames;
                pointingErrors.push_back((report.pointing->point - *truth.pointingTarget).norm());
            }
        }
        if (progress)
            progress(i + 1, metrics.frames);
    }

    metrics.head = head.finish();
    metrics.rightHand = right.finish();
    metrics.leftHand = left.finish();
    metrics.pose = {rightArm.finish(), leftArm.finish(), rightRaw.finish(), leftRaw.finish()};

    std::vector<Segment> truthSegments;
    for (const hot::scene::MotionTruth &m : renderer.motions())
        if (m.object == "right_hand")
            truthSegments.push_back({m.startMs, m.endMs, m.linear});
    metrics.motion = matchSegments(truthSegments, detected, options.minOverlap);

    if (metrics.activity.framesAfterWarmup > 0) {
        const double n = metrics.activity.framesAfterWarmup;
        metrics.activity.shareLow = thresholdCounts[0] / n;
        metrics.activity.shareMedium = thresholdCounts[1] / n;
        metrics.activity.shareHigh = thresholdCounts[2] / n;
    }
    metrics.pointing.medianErrorCm = median(pointingErrors);
    metrics.pointing.p95ErrorCm = percentile(pointingErrors, 0.95);
    return metrics;
}

} // namespace hot::eval
