// e2e.h - shared helpers of the end-to-end tests: one evaluation per scene and variant, promise checks.
#pragma once

#include <algorithm>
#include <evaluate.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace hot::e2e {

// The metrics of `scenario` with scene `variant` (hot::eval::variantNames) at
// 320x240, the scenario's own length, the scene's `seed` (textures, noise and
// jitter), evaluated the first time it is asked for in this test program and
// kept: several tests read one render.
inline const hot::eval::Metrics &runOnce(const std::string &scenario, const std::string &variant,
                                         std::uint64_t seed = 1)
{
    static std::map<std::tuple<std::string, std::string, std::uint64_t>, hot::eval::Metrics> cache;
    const auto key = std::make_tuple(scenario, variant, seed);
    auto found = cache.find(key);
    if (found == cache.end()) {
        hot::scene::SceneOptions scene;
        scene.scenario = scenario;
        scene.seed = seed;
        EXPECT_TRUE(hot::eval::applyVariant(variant, scene)) << variant;
        found = cache.emplace(key, hot::eval::evaluate(scene)).first;
        const hot::eval::Metrics &m = found->second;
        std::printf("%s/%s/seed %llu: %d frames | head %d/%d %.2f cm | right %d/%d %.2f cm | left %d/%d %.2f cm | "
                    "swap %.0f ms | F1 %.2f | threshold %s | pointing %.1f cm\n",
                    scenario.c_str(), variant.c_str(), static_cast<unsigned long long>(seed), m.frames,
                    m.head.detectedFrames, m.head.visibleFrames, m.head.medianErrorCm, m.rightHand.detectedFrames,
                    m.rightHand.visibleFrames, m.rightHand.medianErrorCm, m.leftHand.detectedFrames, m.leftHand.visibleFrames,
                    m.leftHand.medianErrorCm, m.swaps.longestMs, m.motion.f1, m.activity.finalThreshold.c_str(),
                    m.pointing.medianErrorCm);
    }
    EXPECT_TRUE(found->second.error.empty()) << found->second.error;
    return found->second;
}

// Expects each promise named (hot::eval::checkPromises names) to apply to
// this run and to hold; the message gives the measured value.
inline void expectHolds(const hot::eval::Metrics &metrics, const std::vector<std::string> &names)
{
    const std::vector<hot::eval::Promise> promises = hot::eval::checkPromises(metrics);
    for (const std::string &name : names) {
        bool applies = false;
        for (const hot::eval::Promise &p : promises)
            if (p.name == name) {
                applies = true;
                EXPECT_TRUE(p.held) << metrics.scenario << ": " << name << ", measured " << p.measured;
            }
        EXPECT_TRUE(applies) << metrics.scenario << ": no promise named '" << name << "'";
    }
}

// Every promise that applies to the run holds.
inline void expectAllHold(const hot::eval::Metrics &metrics)
{
    for (const hot::eval::Promise &p : hot::eval::checkPromises(metrics))
        EXPECT_TRUE(p.held) << metrics.scenario << ": " << p.name << ", measured " << p.measured;
}

// Every promise that applies to the run holds but `known`, each named
// promise a measured regression that the test's comment gives; each of
// those must still apply (a renamed promise fails here).
inline void expectAllHoldBut(const hot::eval::Metrics &metrics, const std::vector<std::string> &known)
{
    const std::vector<hot::eval::Promise> promises = hot::eval::checkPromises(metrics);
    for (const std::string &name : known) {
        bool applies = false;
        for (const hot::eval::Promise &p : promises)
            applies = applies || p.name == name;
        EXPECT_TRUE(applies) << metrics.scenario << ": no promise named '" << name << "'";
    }
    for (const hot::eval::Promise &p : promises) {
        if (std::find(known.begin(), known.end(), p.name) == known.end()) {
            EXPECT_TRUE(p.held) << metrics.scenario << ": " << p.name << ", measured " << p.measured;
        }
    }
}

// The metrics of `scenario` with scene `variant` and a changed setting in
// `options` (a counterfactual: what a rule does), rendered afresh, not kept.
inline hot::eval::Metrics runWith(const std::string &scenario, const std::string &variant,
                                  const hot::eval::EvalOptions &options, std::uint64_t seed = 1)
{
    hot::scene::SceneOptions scene;
    scene.scenario = scenario;
    scene.seed = seed;
    EXPECT_TRUE(hot::eval::applyVariant(variant, scene)) << variant;
    hot::eval::Metrics metrics = hot::eval::evaluate(scene, options);
    EXPECT_TRUE(metrics.error.empty()) << metrics.error;
    return metrics;
}

// One measure of a run that a counterfactual prints: its name, its unit and
// how it is read from the metrics.
struct Measure {
    const char *name;
    const char *unit;
    double (*of)(const hot::eval::Metrics &);
};

namespace measure {
using hot::eval::Metrics;
inline const Measure longestSwap{"longest swap", "ms", [](const Metrics &m) { return m.swaps.longestMs; }};
inline const Measure headDetected{"head detected", "frames",
                                  [](const Metrics &m) { return 1.0 * m.head.detectedFrames; }};
inline const Measure headMedian{"head", "cm", [](const Metrics &m) { return m.head.medianErrorCm; }};
inline const Measure headP95{"head p95", "cm", [](const Metrics &m) { return m.head.p95ErrorCm; }};
inline const Measure rightHand{"right hand", "cm", [](const Metrics &m) { return m.rightHand.medianErrorCm; }};
inline const Measure rightHandFound{"right hand found", "frames",
                                    [](const Metrics &m) { return 1.0 * m.rightHand.detectedFrames; }};
inline const Measure rightHandP95{"right hand p95", "cm", [](const Metrics &m) { return m.rightHand.p95ErrorCm; }};
inline const Measure leftHand{"left hand", "cm", [](const Metrics &m) { return m.leftHand.medianErrorCm; }};
inline const Measure leftHandFound{"left hand found", "frames",
                                   [](const Metrics &m) { return 1.0 * m.leftHand.detectedFrames; }};
inline const Measure leftHandP95{"left hand p95", "cm", [](const Metrics &m) { return m.leftHand.p95ErrorCm; }};
inline const Measure strokesF1{"strokes F1", "", [](const Metrics &m) { return m.motion.f1; }};
inline const Measure rightArmHor{"right arm hor", "deg", [](const Metrics &m) { return m.pose.right.horDeg; }};
inline const Measure leftArmHor{"left arm hor", "deg", [](const Metrics &m) { return m.pose.left.horDeg; }};
} // namespace measure

// A counterfactual, what a rule does: the run as kept (runOnce) and the run
// with the rule's setting changed (runWith).
struct Counterfactual {
    const hot::eval::Metrics &with;
    hot::eval::Metrics without;
};

// Prints each of `measures` on a run with a rule and one without it.
inline void printMeasures(const std::string &scenario, const std::string &variant, std::uint64_t seed,
                          const hot::eval::Metrics &with, const hot::eval::Metrics &without,
                          const std::vector<Measure> &measures)
{
    std::printf("%s/%s", scenario.c_str(), variant.c_str());
    if (seed != 1)
        std::printf("/seed %llu", static_cast<unsigned long long>(seed));
    std::printf(":");
    for (const Measure &m : measures) {
        const std::string unit = *m.unit ? std::string(" ") + m.unit : "";
        std::printf(" %s %.4g%s, %.4g%s without the rule;", m.name, m.of(with), unit.c_str(), m.of(without),
                    unit.c_str());
    }
    std::printf("\n");
}

// The counterfactual of `scenario` with scene `variant` at scene `seed`:
// `change` sets the options of the run without the rule, from the defaults
// (e.g. [](hot::eval::EvalOptions &o) { o.config.human.handPredictMs = 0.0; }).
// Prints each of `measures` on both runs; the test asserts on them.
inline Counterfactual counterfactual(const std::string &scenario, const std::string &variant, std::uint64_t seed,
                                     const std::function<void(hot::eval::EvalOptions &)> &change,
                                     const std::vector<Measure> &measures)
{
    hot::eval::EvalOptions options;
    change(options);
    Counterfactual run{runOnce(scenario, variant, seed), runWith(scenario, variant, options, seed)};
    printMeasures(scenario, variant, seed, run.with, run.without, measures);
    return run;
}

// Two runs of a rule that is off by default (asked for what it does):
// `on` sets the options of both from the defaults, `off` those of the run
// without the rule on top of them. Prints each of `measures` on both.
struct Compared {
    hot::eval::Metrics with, without;
};
inline Compared compareOptions(const std::string &scenario, const std::string &variant, std::uint64_t seed,
                               const std::function<void(hot::eval::EvalOptions &)> &on,
                               const std::function<void(hot::eval::EvalOptions &)> &off,
                               const std::vector<Measure> &measures)
{
    hot::eval::EvalOptions withOptions;
    on(withOptions);
    hot::eval::EvalOptions withoutOptions = withOptions;
    off(withoutOptions);
    Compared run{runWith(scenario, variant, withOptions, seed), runWith(scenario, variant, withoutOptions, seed)};
    printMeasures(scenario, variant, seed, run.with, run.without, measures);
    return run;
}

// The counterfactual of a module rule at scene seed 1: `change` sets the
// module's settings of the run without the rule, from the defaults (e.g.
// [](hlModuleParams &m) { m.handMaxSpeedCmS = 0.0; }).
inline Counterfactual counterfactual(const std::string &scenario, const std::string &variant,
                                     const std::function<void(hlModuleParams &)> &change,
                                     const std::vector<Measure> &measures)
{
    return counterfactual(
        scenario, variant, 1, [&change](hot::eval::EvalOptions &o) { change(o.config.module); }, measures);
}

// Whether the promise `name` applies to the run and holds.
inline bool promiseHeld(const hot::eval::Metrics &metrics, const std::string &name)
{
    for (const hot::eval::Promise &p : hot::eval::checkPromises(metrics))
        if (p.name == name)
            return p.held;
    ADD_FAILURE() << metrics.scenario << ": no promise named '" << name << "'";
    return false;
}

// gtest parameter names: the variant itself.
inline std::string variantName(const testing::TestParamInfo<std::string> &info)
{
    return info.param;
}

} // namespace hot::e2e
