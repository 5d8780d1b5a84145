// main.cpp - hot_eval: the end-to-end accuracy table of hot_demo's pipeline over scenarios x scene variants.
#include "evaluate.h"

#include <progress.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string joined(const std::vector<std::string> &names)
{
    std::string text;
    for (const auto &name : names)
        text += (text.empty() ? "" : ", ") + name;
    return text;
}

std::string format(const char *fmt, double a, double b = 0, double c = 0)
{
    char text[96];
    std::snprintf(text, sizeof text, fmt, a, b, c);
    return text;
}

// "97% 1.2/3.4 (skin 2.1)": detection rate, median/p95 error to the centroid, median to the visible skin.
std::string objectCell(const hot::eval::ObjectMetrics &o)
{
    if (o.visibleFrames == 0)
        return "-";
    if (o.detectedFrames == 0)
        return format("%.0f%% -", 0.0);
    return format("%.0f%% %.1f/%.1f", 100.0 * o.detectionRate, o.medianErrorCm, o.p95ErrorCm) +
           format(" (%.1f)", o.medianSkinErrorCm);
}

std::string armCell(const hot::eval::ArmErrors &a)
{
    return a.frames == 0 ? "-" : format("%.1f/%.0f/%.0f", a.radiusCm, a.vertDeg, a.horDeg);
}

} // namespace

int main(int argc, char **argv)
{
    std::vector<std::string> scenarios = hot::scene::scenarioNames();
    std::vector<std::string> variants = hot::eval::variantNames();
    hot::scene::SceneOptions base;
    bool quiet = false;
    std::string configPath;

    CLI::App app{"hot_eval - end-to-end accuracy of the tracking pipeline on rendered scenes with exact truth"};
    app.add_option("--scenarios", scenarios, "scenarios: " + joined(hot::scene::scenarioNames()))->delimiter(',');
    app.add_option("--variants", variants, "scene variants (a+b: both, e.g. bareForearms+jpeg): " + joined(hot::eval::variantNames()))->delimiter(',');
    app.add_option("--width", base.width, "image width [px]");
    app.add_option("--height", base.height, "image height [px]");
    app.add_option("--seconds", base.seconds, "length [s] (default: each scenario's own length)");
    app.add_option("--fps", base.fps, "frame rate");
    std::vector<std::uint64_t> seeds{base.seed};
    auto *seedOption = app.add_option("--seed", seeds, "seed of textures, noise and jitter")->expected(1);
    app.add_option("--seeds", seeds,
                   "several seeds, one row each (a seed column is added): a promise that holds at one seed "
                   "only is fitted to that scene, not kept")
        ->delimiter(',')
        ->excludes(seedOption);
    app.add_flag("--quiet", quiet, "no progress line");
    app.add_option("--config", configPath, "YAML overriding the pipeline's defaults (docs/CONFIG.md)");
    std::string tracePath;
    app.add_option("--trace", tracePath,
                   "file: each frame's hand truth, what was reported and the module's hand decisions "
                   "(docs/HMLIB.md, \"Tracing the hands\")");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        const int code = app.exit(e);
        return e.get_exit_code() == 0 ? code : 2;
    }
    hot::eval::EvalOptions evalOptions;
    std::string configError;
    if (!configPath.empty() && !hot::demo::loadDemoConfig(configPath, evalOptions.config, configError)) {
        std::cerr << "hot_eval: " << configError << "\n";
        return 2;
    }
    std::ofstream trace;
    if (!tracePath.empty()) {
        trace.open(tracePath);
        if (!trace) {
            std::cerr << "hot_eval: cannot write " << tracePath << "\n";
            return 2;
        }
        evalOptions.trace = &trace;
    }
    for (const auto &s : scenarios)
        if (std::find(hot::scene::scenarioNames().begin(), hot::scene::scenarioNames().end(), s) ==
            hot::scene::scenarioNames().end()) {
            std::cerr << "hot_eval: unknown scenario '" << s << "' (known: " << joined(hot::scene::scenarioNames())
                      << ")\n";
            return 2;
        }
    for (const auto &v : variants) {
        hot::scene::SceneOptions probe;
        if (!hot::eval::applyVariant(v, probe)) {
            std::cerr << "hot_eval: unknown variant '" << v << "' (known: " << joined(hot::eval::variantNames())
                      << ")\n";
            return 2;
        }
    }

    // With several seeds each row says its seed; with one the table keeps
    // the columns other scripts read.
    const bool seedColumn = seeds.size() > 1;
    std::cout << "| scenario | variant | " << (seedColumn ? "seed | " : "")
              << "frames | head det% med/p95 (skin) cm | right det% med/p95 (skin) cm | "
                 "left det% med/p95 (skin) cm | swap ms | R arm r/v/h | L arm r/v/h | strokes F1 (cls) | "
                 "threshold end (L/M/H %) | pointing med/p95 cm | broken promises |\n"
              << "|---|---|" << (seedColumn ? "---|" : "") << "---|---|---|---|---|---|---|---|---|---|---|\n";
    int broken = 0, brokenPromises = 0, runs = 0;
    const std::size_t total = scenarios.size() * variants.size() * seeds.size();
    for (const auto &scenario : scenarios)
        for (const auto &variant : variants)
            for (const std::uint64_t seed : seeds) {
                hot::scene::SceneOptions scene = base;
                scene.scenario = scenario;
                scene.seed = seed;
                hot::eval::applyVariant(variant, scene);
                const std::string rowKey =
                    "| " + scenario + " | " + variant + " | " + (seedColumn ? std::to_string(seed) + " | " : "");
                if (trace.is_open())
                    trace << "# " << scenario << " / " << variant << (seedColumn ? " / seed " + std::to_string(seed) : "")
                          << "\n";
                if (!quiet)
                    std::cerr << "hot_eval: " << scenario << " / " << variant
                              << (seedColumn ? " / seed " + std::to_string(seed) : "") << " (" << ++runs << "/" << total
                              << ")\n";
                std::optional<hot::demo::ProgressLine> line; // the frame count is known at the first frame
                const hot::eval::Metrics m = hot::eval::evaluate(scene, evalOptions, [&](int done, int total) {
                    if (!line)
                        line.emplace(total, !quiet);
                    line->update(done);
                });
                if (line)
                    line->finish(m.frames);
                if (!m.error.empty()) {
                    std::cout << rowKey << "error: " << m.error
                              << " |||||||||||\n";
                    ++broken;
                    continue;
                }
                std::ostringstream row;
                row << rowKey << m.frames << " | " << objectCell(m.head)
                    << " | " << objectCell(m.rightHand) << " | " << objectCell(m.leftHand) << " | "
                    << format("%.0f", m.swaps.longestMs) << " | " << armCell(m.pose.right) << " | "
                    << armCell(m.pose.left) << " | ";
                row << (m.motion.hasTruth()
                            ? format("%.2f (%.0f/", m.motion.f1, m.motion.correctlyClassified) +
                                  format("%.0f)", m.motion.matched)
                            : std::string("-"))
                    << " | " << m.activity.finalThreshold
                    << format(" (%.0f/%.0f/%.0f)", 100 * m.activity.shareLow, 100 * m.activity.shareMedium,
                              100 * m.activity.shareHigh)
                    << " | "
                    << (m.pointing.truthFrames == 0 ? std::string("-")
                        : m.pointing.reportedFrames == 0
                            ? std::string("never")
                            : format("%.1f/%.1f", m.pointing.medianErrorCm, m.pointing.p95ErrorCm))
                    << " | ";
                std::string failed;
                for (const auto &p : hot::eval::checkPromises(m))
                    if (!p.held) {
                        failed += (failed.empty() ? "" : "; ") + p.name + " (" + p.measured + ")";
                        ++brokenPromises;
                    }
                broken += !failed.empty();
                row << (failed.empty() ? "all hold" : failed) << " |";
                std::cout << row.str() << std::endl;
            }
    std::cerr << "hot_eval: " << total - static_cast<std::size_t>(broken) << " of " << total << " rows hold every promise, "
              << brokenPromises << " promises broken\n";
    return broken == 0 ? 0 : 1;
}
