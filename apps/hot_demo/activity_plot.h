// activity_plot.h - the activity graphs of the seed's figure 4.16, as a PNG a person can read.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <string>
#include <vector>

namespace hot::demo {

// The integrated activity over a run: for each parameter, the value of every
// closed period at each time scale, with the time the period ended.
class ActivityHistory {
public:
    enum Parameter { HandAgitation, HandMotion, BodyMotion, Activity, ParameterCount };
    enum Scale { Short, Medium, Long, ScaleCount };

    struct Sample {
        double endMs;
        double startMs;
        double value; // 0-100
    };

    // Records a closed period of `scale` for `parameter`.
    void add(Parameter parameter, Scale scale, double startMs, double endMs, double value);

    // Records the open short period's average so far at `tMs` (every frame):
    // how the next short step builds up, and all a replay shorter than one
    // 4-second period shows.
    void addCurrent(Parameter parameter, double tMs, double value);

    const std::vector<Sample> &series(Parameter parameter, Scale scale) const;
    const std::vector<Sample> &current(Parameter parameter) const { return current_[parameter]; }
    double lastMs() const { return lastMs_; }
    bool empty() const;

    static const char *name(Parameter parameter);

private:
    std::array<std::array<std::vector<Sample>, ScaleCount>, ParameterCount> series_;
    std::array<std::vector<Sample>, ParameterCount> current_;
    double lastMs_ = 0.0;
};

// Draws one graph per parameter (hand agitation, hand motion, body motion)
// and one of general activity: short term in red (closed periods as steps,
// the open period's average so far as a thin light line), medium in yellow,
// long in blue, on a time axis in seconds; the legend names all four lines.
cv::Mat renderActivityPlot(const ActivityHistory &history, int width = 960);

} // namespace hot::demo
