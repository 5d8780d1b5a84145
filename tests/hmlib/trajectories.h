// trajectories.h - scripted hand and head trajectories with exact truth for hmLib's tests (no images).
#ifndef HOT_TESTS_HMLIB_TRAJECTORIES_H
#define HOT_TESTS_HMLIB_TRAJECTORIES_H

#include <Eigen/Core>

#include <cmath>
#include <random>
#include <vector>

namespace trajectories {

constexpr double kFrameMs = 1000.0 / 15.0; // 15 Hz, about the seed's rate

struct Sample {
    double tMs;
    Eigen::Vector3d position; // noisy [cm]
};

// One scripted stroke: a straight or curved path with a cosine speed profile
// (zero speed at both ends, peak twice the mean), or a pause.
struct Stroke {
    Eigen::Vector3d from, to;
    double durationMs;
    double bendCm = 0.0; // S-shaped deviation perpendicular to the chord, in the XY plane
    bool linear() const { return bendCm == 0.0; }
};

// Position along a stroke at normalised time tau in [0, 1].
inline Eigen::Vector3d strokeAt(const Stroke &stroke, double tau)
{
    const double s = tau - std::sin(2.0 * M_PI * tau) / (2.0 * M_PI);
    Eigen::Vector3d chord = stroke.to - stroke.from;
    Eigen::Vector3d p = stroke.from + s * chord;
    if (stroke.bendCm != 0.0) {
        Eigen::Vector3d normal(-chord.y(), chord.x(), 0.0);
        normal.normalize();
        p += stroke.bendCm * std::sin(2.0 * M_PI * s) * normal;
    }
    return p;
}

// Figure 4.13 of the seed: rest, a triangle of three straight strokes with
// half-second pauses, then an S-shaped stroke back towards the left
// shoulder, then rest. Returns the strokes (pauses are implicit: `pauseMs`
// of stillness before each stroke and `pauseMs` after the last).
inline std::vector<Stroke> figure413()
{
    const Eigen::Vector3d a(-35, 100, 75), b(-5, 150, 70), c(25, 100, 80);
    return {
        {a, b, 1000.0},
        {b, c, 1000.0},
        {c, a, 1000.0},
        {a, Eigen::Vector3d(25, 135, 85), 2000.0, 10.0},
    };
}

// Samples strokes separated by `pauseMs` of stillness at 15 Hz, with
// Gaussian noise of `noiseCm` per axis.
inline std::vector<Sample> sampleStrokes(const std::vector<Stroke> &strokes, double pauseMs,
                                         double noiseCm, unsigned seed, double t0Ms = 0.0)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseCm);
    std::vector<Sample> samples;
    double t = t0Ms;
    auto emit = [&](const Eigen::Vector3d &p) {
        samples.push_back({t, p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng))});
        t += kFrameMs;
    };
    for (const Stroke &stroke : strokes) {
        for (double end = t + pauseMs; t < end;)
            emit(stroke.from);
        const double start = t;
        while (t < start + stroke.durationMs)
            emit(strokeAt(stroke, (t - start) / stroke.durationMs));
    }
    for (double end = t + pauseMs; t < end;)
        emit(strokes.back().to);
    return samples;
}

// Waving: oscillation along X of `amplitudeCm` (half the extent) at
// `frequencyHz` around `centre` for `durationMs`, with rest before and after.
inline std::vector<Sample> sampleWave(const Eigen::Vector3d &centre, double amplitudeCm,
                                      double frequencyHz, double durationMs, double restMs,
                                      double noiseCm, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseCm);
    std::vector<Sample> samples;
    for (double t = 0.0; t < durationMs + 2.0 * restMs; t += kFrameMs) {
        double offset = 0.0;
        if (t >= restMs && t < restMs + durationMs)
            offset = amplitudeCm * std::sin(2.0 * M_PI * frequencyHz * (t - restMs) / 1000.0);
        samples.push_back({t, centre + Eigen::Vector3d(offset + noise(rng), noise(rng), noise(rng))});
    }
    return samples;
}

} // namespace trajectories

#endif
