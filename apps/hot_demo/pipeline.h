// pipeline.h - one frame through trackLib and hmLib into a FrameReport, and the demo's config.
#pragma once

#include "activity_plot.h"
#include "pointing.h"
#include "report.h"

#include <hmlib/hlHuman.h>
#include <hmlib/hlModule.h>
#include <tracklib/trackLib.h>

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <utility>

namespace hot::demo {

// Everything --config can set: trackLib's sections (tlParamsLoad), and the
// demo's own `board:` and `pointing:` sections.
struct DemoConfig {
    tlParams tracker{};
    hlParams human{};
    hlModuleParams module{};
    BoardConfig board{};
    PointingConfig pointing{};
    DemoConfig() { tlParamsDefault(&tracker); }
};

// Reads `path` into `config` (missing keys keep their defaults).
// RETURN false with a one-line `error` naming the file and the key.
bool loadDemoConfig(const std::string &path, DemoConfig &config, std::string &error);

// The tracker, the hmLib module and the human, wired together; feed it
// rectifiable stereo pairs in time order.
class Pipeline {
public:
    Pipeline(const tlCalib &calib, const DemoConfig &config);
    ~Pipeline();
    Pipeline(const Pipeline &) = delete;
    Pipeline &operator=(const Pipeline &) = delete;

    // False (with error()) when the calibration was refused.
    bool ok() const { return error_.empty(); }
    const std::string &error() const { return error_; }

    // Processes the BGR pair taken at `tMs` and fills `report`. The pair is
    // read in place (tlTrackerShareImages, no copy): keep both unchanged
    // until the next process() and while using rectifiedLeft().
    // RETURN false with error() when trackLib refused the pair.
    bool process(long frame, double tMs, const cv::Mat &left, const cv::Mat &right,
                 FrameReport &report);

    // The rectified left image of the last frame (what the overlay draws on;
    // the caller's left buffer itself when the pair needs no rectification).
    cv::Mat rectifiedLeft() const;

    const ActivityHistory &history() const { return history_; }
    const hlHuman &human() const { return *human_; }
    tlTracker *tracker() const { return tracker_; }
    // The hmLib module's hand decisions, one line each (hlModule::setTrace).
    void setModuleTrace(hlModule::Trace trace)
    {
        if (module_)
            module_->setTrace(std::move(trace));
    }

private:
    ObjectReport objectReport(const hlObject &object) const;
    MotionReport motionReport(tlObjectType type, const hlMotion &motion, bool ended) const;
    Eigen::Vector2d imageOf(const Eigen::Vector3d &world) const;
    void recordActivity();

    DemoConfig config_;
    tlTracker *tracker_ = nullptr;
    std::unique_ptr<hlModule> module_;
    std::unique_ptr<hlTrackLibBackend> backend_;
    std::unique_ptr<hlHuman> human_;
    ActivityHistory history_;
    std::string error_;
};

} // namespace hot::demo
