// activity_plot.cpp - draws the short/medium/long activity series as stacked graphs.
#include "activity_plot.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace hot::demo {
namespace {

const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kAxis(60, 60, 60);
const cv::Scalar kGrid(225, 225, 225);
// OpenCV is BGR: red, yellow (darkened so it reads on white), blue.
const cv::Scalar kScaleColour[] = {cv::Scalar(30, 30, 220), cv::Scalar(0, 190, 230),
                                   cv::Scalar(200, 80, 20)};
const char *kScaleName[] = {"short term", "medium term", "long term"};
const cv::Scalar kCurrentColour(150, 150, 255); // light red: the open short period as it builds up
const int kScaleThickness[] = {1, 2, 3};

// A "nice" tick step (1, 2 or 5 times a power of ten) for a span.
double tickStep(double span, int targetTicks)
{
    const double raw = span / std::max(targetTicks, 1);
    const double power = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-9))));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= raw)
            return m * power;
    return 10.0 * power;
}

// The legend, ending at x = `rightEdge` on the title's line: the open
// period's average (the only line until the first one closes) and the three
// scales, each a line sample and its name.
void drawLegend(cv::Mat &image, int rightEdge)
{
    const double fontScale = 0.45;
    const int sample = 24, pad = 6, spacing = 18;
    struct Entry {
        const char *name;
        cv::Scalar colour;
        int thickness;
    };
    std::vector<Entry> entries{{"open period", kCurrentColour, 1}};
    for (int s = 0; s < ActivityHistory::ScaleCount; ++s)
        entries.push_back({kScaleName[s], kScaleColour[s], kScaleThickness[s] + 1});
    int widthNeeded = 0;
    for (const Entry &e : entries) {
        int baseline = 0;
        widthNeeded += sample + pad +
                       cv::getTextSize(e.name, cv::FONT_HERSHEY_SIMPLEX, fontScale, 1, &baseline).width + spacing;
    }
    int x = rightEdge - widthNeeded + spacing;
    for (const Entry &e : entries) {
        int baseline = 0;
        cv::line(image, cv::Point(x, 17), cv::Point(x + sample, 17), e.colour, e.thickness, cv::LINE_AA);
        cv::putText(image, e.name, cv::Point(x + sample + pad, 22), cv::FONT_HERSHEY_SIMPLEX, fontScale, kAxis, 1,
                    cv::LINE_AA);
        x += sample + pad + cv::getTextSize(e.name, cv::FONT_HERSHEY_SIMPLEX, fontScale, 1, &baseline).width + spacing;
    }
}

} // namespace

void ActivityHistory::add(Parameter parameter, Scale scale, double startMs, double endMs,
                          double value)
{
    series_[parameter][scale].push_back({endMs, startMs, value});
    lastMs_ = std::max(lastMs_, endMs);
}

void ActivityHistory::addCurrent(Parameter parameter, double tMs, double value)
{
    // One point per frame would grow without bound on a long run: keep a
    // point when the value or a tenth of a second has changed.
    std::vector<Sample> &points = current_[parameter];
    if (!points.empty() && std::abs(points.back().value - value) < 0.5 &&
        tMs - points.back().endMs < 100.0)
        return;
    points.push_back({tMs, tMs, value});
    lastMs_ = std::max(lastMs_, tMs);
}

const std::vector<ActivityHistory::Sample> &ActivityHistory::series(Parameter parameter,
                                                                    Scale scale) const
{
    return series_[parameter][scale];
}

bool ActivityHistory::empty() const
{
    for (const auto &scales : series_)
        for (const auto &samples : scales)
            if (!samples.empty())
                return false;
    for (const auto &points : current_)
        if (!points.empty())
            return false;
    return true;
}

const char *ActivityHistory::name(Parameter parameter)
{
    switch (parameter) {
    case HandAgitation: return "hand agitation";
    case HandMotion: return "hand motion";
    case BodyMotion: return "body motion";
    case Activity: return "general activity";
    default: return "?";
    }
}

cv::Mat renderActivityPlot(const ActivityHistory &history, int width)
{
    const int panelHeight = 150, top = 36, left = 52, right = 16, gap = 34, bottom = 40;
    const int height = top + ActivityHistory::ParameterCount * (panelHeight + gap) + bottom - gap;
    cv::Mat image(height, width, CV_8UC3, kBackground);
    const double spanMs = std::max(history.lastMs(), 1000.0);
    const int plotWidth = width - left - right;
    auto xOf = [&](double ms) { return left + static_cast<int>(std::lround(ms / spanMs * plotWidth)); };

    cv::putText(image, "H.O.T. activity monitoring", cv::Point(left, 22), cv::FONT_HERSHEY_SIMPLEX,
                0.6, kAxis, 1, cv::LINE_AA);
    drawLegend(image, width - right);

    const double stepSeconds = tickStep(spanMs / 1000.0, 10);
    for (int p = 0; p < ActivityHistory::ParameterCount; ++p) {
        const int y0 = top + p * (panelHeight + gap);
        const int y1 = y0 + panelHeight;
        auto yOf = [&](double value) {
            return y1 - static_cast<int>(std::lround(std::clamp(value, 0.0, 100.0) / 100.0 * panelHeight));
        };
        for (int v = 0; v <= 100; v += 25) {
            cv::line(image, cv::Point(left, yOf(v)), cv::Point(left + plotWidth, yOf(v)), kGrid, 1);
            char label[8];
            std::snprintf(label, sizeof label, "%d", v);
            cv::putText(image, label, cv::Point(left - 30, yOf(v) + 4), cv::FONT_HERSHEY_SIMPLEX,
                        0.35, kAxis, 1, cv::LINE_AA);
        }
        for (double s = 0.0; s * 1000.0 <= spanMs + 1e-6; s += stepSeconds) {
            const int x = xOf(s * 1000.0);
            cv::line(image, cv::Point(x, y0), cv::Point(x, y1), kGrid, 1);
            char label[16];
            std::snprintf(label, sizeof label, "%g", s);
            cv::putText(image, label, cv::Point(x - 8, y1 + 14), cv::FONT_HERSHEY_SIMPLEX, 0.35,
                        kAxis, 1, cv::LINE_AA);
        }
        cv::rectangle(image, cv::Point(left, y0), cv::Point(left + plotWidth, y1), kAxis, 1);
        cv::putText(image, ActivityHistory::name(static_cast<ActivityHistory::Parameter>(p)),
                    cv::Point(left + 6, y0 + 16), cv::FONT_HERSHEY_SIMPLEX, 0.5, kAxis, 1,
                    cv::LINE_AA);
        // The open period's average so far, thin and light, under the steps.
        const auto &points = history.current(static_cast<ActivityHistory::Parameter>(p));
        for (size_t i = 1; i < points.size(); ++i)
            cv::line(image, cv::Point(xOf(points[i - 1].endMs), yOf(points[i - 1].value)),
                     cv::Point(xOf(points[i].endMs), yOf(points[i].value)), kCurrentColour, 1,
                     cv::LINE_AA);
        // Each closed period as a horizontal step over the time it covers,
        // joined to the next, longest scale first so the short term stays on top.
        for (int s = ActivityHistory::ScaleCount - 1; s >= 0; --s) {
            const auto &samples =
                history.series(static_cast<ActivityHistory::Parameter>(p),
                               static_cast<ActivityHistory::Scale>(s));
            for (size_t i = 0; i < samples.size(); ++i) {
                const cv::Point a(xOf(samples[i].startMs), yOf(samples[i].value));
                const cv::Point b(xOf(samples[i].endMs), yOf(samples[i].value));
                cv::line(image, a, b, kScaleColour[s], kScaleThickness[s], cv::LINE_AA);
                if (i + 1 < samples.size())
                    cv::line(image, b, cv::Point(b.x, yOf(samples[i + 1].value)), kScaleColour[s],
                             1, cv::LINE_AA);
            }
        }
    }
    cv::putText(image, "time [s]", cv::Point(left + plotWidth / 2 - 20, height - 8),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, kAxis, 1, cv::LINE_AA);
    return image;
}

} // namespace hot::demo
