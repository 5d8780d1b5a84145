// pipeline.cpp - wires trackLib, the hmLib module and hlHuman, and turns the model into reports.
#include "pipeline.h"

#include <hmlib/hlConfig.h>
#include <tracklib/tlOpenCV.h>

#include <opencv2/core/persistence.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <numeric>

namespace hot::demo {
namespace {

bool readVector3(const cv::FileNode &node, Eigen::Vector3d &out)
{
    if (node.empty())
        return true;
    std::vector<double> values;
    node >> values;
    if (values.size() != 3)
        return false;
    out = Eigen::Vector3d(values[0], values[1], values[2]);
    return true;
}

bool readNumber(const cv::FileNode &node, double &out)
{
    if (node.empty())
        return true;
    if (!node.isReal() && !node.isInt())
        return false;
    out = static_cast<double>(node);
    return true;
}

} // namespace

bool loadDemoConfig(const std::string &path, DemoConfig &config, std::string &error)
{
    char message[512] = "";
    if (tlParamsLoad(path.c_str(), &config.tracker, message, sizeof message) != 0) {
        error = message;
        return false;
    }
    try {
        // tlParamsLoad has read this file already; it may lack OpenCV's header line.
        std::ifstream file(path, std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        if (text.rfind("%YAML", 0) != 0)
            text = "%YAML:1.0\n" + text;
        cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY |
                                     cv::FileStorage::FORMAT_YAML);
        // Every top-level section must belong to a layer: a misspelt section
        // would otherwise be ignored by all of them.
        static const std::vector<std::string> ownSections = {
            "board", "pointing",                               // hot_demo
            "stereo", "skin", "locate", "track", "objects"};   // trackLib (docs/CONFIG.md)
        for (const cv::FileNode &section : fs.root()) {
            const std::string name = section.name();
            const auto &hm = hlSections();
            if (std::find(ownSections.begin(), ownSections.end(), name) == ownSections.end() &&
                std::find(hm.begin(), hm.end(), name) == hm.end())
                return error = path + ": unknown section '" + name + "'", false;
        }
        if (!hlParamsLoad(path, &config.human, &config.module, &error))
            return false;
        const cv::FileNode board = fs["board"];
        if (!board.empty()) {
            if (!readVector3(board["centre"], config.board.centre))
                return error = path + ": board.centre must be [x, y, z] in cm", false;
            if (!readVector3(board["normal"], config.board.normal) ||
                config.board.normal.norm() < 1e-9)
                return error = path + ": board.normal must be a non-zero [x, y, z]", false;
            if (!readNumber(board["width_cm"], config.board.widthCm) ||
                !readNumber(board["height_cm"], config.board.heightCm) ||
                config.board.widthCm <= 0 || config.board.heightCm <= 0)
                return error = path + ": board.width_cm and board.height_cm must be positive numbers",
                       false;
        }
        const cv::FileNode pointing = fs["pointing"];
        if (!pointing.empty()) {
            if (!readNumber(pointing["shoulder_drop_cm"], config.pointing.shoulderDropCm) ||
                !readNumber(pointing["shoulder_half_width_cm"],
                            config.pointing.shoulderHalfWidthCm) ||
                !readNumber(pointing["min_reach_cm"], config.pointing.minReachCm))
                return error = path + ": pointing.* must be numbers (cm)", false;
        }
    } catch (const cv::Exception &e) {
        error = path + ": " + e.what();
        return false;
    }
    return true;
}

Pipeline::Pipeline(const tlCalib &calib, const DemoConfig &config) : config_(config)
{
    tracker_ = tlTrackerCreate(&config_.tracker);
    if (!tracker_) {
        error_ = "out of memory";
        return;
    }
    if (tlTrackerSetCalib(tracker_, &calib) != 0) {
        error_ = tlTrackerError(tracker_);
        return;
    }
    module_ = std::make_unique<hlModule>(tracker_, config_.module);
    if (module_->status() != 0) {
        error_ = tlTrackerError(tracker_);
        return;
    }
    // The objects' sizes, fills and disparity ranges come from the module's
    // parameters, so a config's module section reaches them too.
    backend_ = std::make_unique<hlTrackLibBackend>(tracker_, &module_->params());
    human_ = std::make_unique<hlHuman>(*backend_, config_.human);
    human_->init();
}

Pipeline::~Pipeline()
{
    // The module and the human refer to the tracker: release them first.
    human_.reset();
    backend_.reset();
    module_.reset();
    tlTrackerDestroy(tracker_);
}

cv::Mat Pipeline::rectifiedLeft() const
{
    tlImage view;
    if (tlTrackerLeftImage(tracker_, &view) != 0)
        return {};
    return cv::Mat(view.height, view.width, CV_8UC3, view.data, static_cast<size_t>(view.stride));
}

Eigen::Vector2d Pipeline::imageOf(const Eigen::Vector3d &world) const
{
    tlPoint point = tlPointMake(world.x(), world.y(), world.z());
    if (tlWorld2Image(tracker_, &point, &point) != 0)
        return Eigen::Vector2d::Zero();
    return Eigen::Vector2d(point.ix, point.iy);
}

ObjectReport Pipeline::objectReport(const hlObject &object) const
{
    ObjectReport report;
    report.status = std::string(to_string(object.status()));
    if (object.present()) {
        // The tracker's own measurement of this frame: image and world agree,
        // and it does not lag behind a moving hand as the damped position does.
        const tlPoint &p = object.trackLocation();
        report.world = Eigen::Vector3d(p.wx, p.wy, p.wz);
        report.image = Eigen::Vector3d(p.ix, p.iy, p.id);
        report.sizePx = object.trackerObject().sizePx[0];
    }
    return report;
}

MotionReport Pipeline::motionReport(tlObjectType type, const hlMotion &motion, bool ended) const
{
    MotionReport report;
    report.object = std::string(hlObjectName(type));
    report.linear = motion.linear();
    report.periodic = motion.periodic();
    report.startMs = motion.startMs();
    report.endMs = ended ? motion.endMs() : motion.lastMs();
    report.start = motion.startPoint();
    report.end = ended ? motion.endPoint() : motion.lastPoint();
    report.startImage = imageOf(report.start);
    report.endImage = imageOf(report.end);
    report.axy = motion.axy();
    report.axz = motion.axz();
    report.ayz = motion.ayz();
    report.periodMs = motion.periodMs();
    report.extentCm = motion.extentCm();
    return report;
}

// Times in the history are from the first frame, as the timer counts them.
void Pipeline::recordActivity()
{
    const hlTimer &timer = human_->timer();
    const hlActivity &activity = human_->activity();
    const hlTimerParams &tp = timer.params();
    const double shortMs = tp.sampleMs * tp.samplesPerShort;
    const double mediumMs = shortMs * tp.shortsPerMedium;
    const double values[ActivityHistory::ParameterCount] = {
        activity.handAgitation(), activity.handMotion(), activity.bodyMotion(),
        activity.activity()};
    // The current line: how the open short period's average builds up.
    const double open[3] = {activity.agitationSeries().openShort(), activity.handMotionSeries().openShort(),
                            activity.bodyMotionSeries().openShort()};
    const double openValues[ActivityHistory::ParameterCount] = {open[0], open[1], open[2],
                                                                (open[0] + open[1] + open[2]) / 3.0};
    for (int p = 0; p < ActivityHistory::ParameterCount; ++p)
        history_.addCurrent(static_cast<ActivityHistory::Parameter>(p), timer.elapsedMs(), openValues[p]);
    if (timer.doneShort()) {
        const double end = static_cast<double>(timer.shortsDone()) * shortMs;
        for (int p = 0; p < ActivityHistory::ParameterCount; ++p)
            history_.add(static_cast<ActivityHistory::Parameter>(p), ActivityHistory::Short,
                         end - shortMs, end, values[p]);
    }
    if (timer.doneMedium()) {
        const double end = static_cast<double>(timer.mediumsDone()) * mediumMs;
        const double medium[ActivityHistory::ParameterCount] = {
            activity.agitationSeries().latestMedium(), activity.handMotionSeries().latestMedium(),
            activity.bodyMotionSeries().latestMedium(),
            (activity.agitationSeries().latestMedium() +
             activity.handMotionSeries().latestMedium() +
             activity.bodyMotionSeries().latestMedium()) / 3.0};
        for (int p = 0; p < ActivityHistory::ParameterCount; ++p) {
            const auto parameter = static_cast<ActivityHistory::Parameter>(p);
            history_.add(parameter, ActivityHistory::Medium, end - mediumMs, end, medium[p]);
            // Long term: the mean of the medium periods the long array keeps.
            const auto &mediums = history_.series(parameter, ActivityHistory::Medium);
            const size_t kept = std::min<size_t>(mediums.size(), tp.mediumsKept);
            double sum = 0.0;
            for (size_t i = mediums.size() - kept; i < mediums.size(); ++i)
                sum += mediums[i].value;
            history_.add(parameter, ActivityHistory::Long, mediums[mediums.size() - kept].startMs,
                         end, sum / kept);
        }
    }
}

bool Pipeline::process(long frame, double tMs, const cv::Mat &left, const cv::Mat &right,
                       FrameReport &report)
{
    const tlImage leftView = tlImageView(left), rightView = tlImageView(right);
    // Shared, not copied: every caller keeps the pair until its next frame,
    // and the copy was 8 % of a 640x480 hard tracking frame's instructions
    // (docs/CHANGES.md, "What changed" 29).
    if (tlTrackerShareImages(tracker_, &leftView, &rightView, tMs) != 0) {
        error_ = tlTrackerError(tracker_);
        return false;
    }
    if (human_->update(tMs) < 0) {
        error_ = tlTrackerError(tracker_);
        return false;
    }
    report = FrameReport{};
    report.frame = frame;
    report.tMs = tMs;
    report.human = std::string(to_string(human_->status()));
    report.head = objectReport(human_->head());
    report.rightHand = objectReport(human_->rightHand());
    report.leftHand = objectReport(human_->leftHand());

    const hlPose &pose = human_->pose();
    report.pose.valid = pose.valid();
    report.pose.head = pose.position();
    if (pose.rightValid())
        report.pose.right = ArmReport{pose.right().radius, pose.right().vertAngle,
                                      pose.right().horAngle};
    if (pose.leftValid())
        report.pose.left = ArmReport{pose.left().radius, pose.left().vertAngle,
                                     pose.left().horAngle};

    for (const hlObject *object : {&human_->head(), &human_->rightHand(), &human_->leftHand()})
        if (object->inMotion())
            report.motions.push_back(motionReport(object->type(), object->currentMotion(), false));
    for (const hlMotionEvent &event : human_->events())
        report.events.push_back(motionReport(event.object, event.motion, true));

    const hlActivity &activity = human_->activity();
    const hlActivityClass classification = activity.classification();
    report.activity.handAgitation = activity.handAgitation();
    report.activity.handMotion = activity.handMotion();
    report.activity.bodyMotion = activity.bodyMotion();
    report.activity.activity = activity.activity();
    report.activity.concentration = std::string(to_string(classification.concentration));
    report.activity.physical = std::string(to_string(classification.physical));
    report.activity.priorityThreshold = std::string(to_string(classification.priorityThreshold));

    report.pointing = rightArmPointing(report, config_.board, config_.pointing);
    recordActivity();
    return true;
}

} // namespace hot::demo
