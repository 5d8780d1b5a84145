/// @file hlTimer.h - the activity clock: sample, short, medium and long periods counted from frame timestamps.
#ifndef HMLIB_HLTIMER_H
#define HMLIB_HLTIMER_H

#include <cstdint>

/// The seed's hlTimer constants as defaults. Activity is sampled once per
/// `sampleMs`; `samplesPerShort` samples make a short period (HL_TIMER_SHORT,
/// 4 x 1 s), `shortsPerMedium` short periods make a medium one
/// (HL_TIMER_MEDIUM, 20 x 4 s = 80 s), and the long array keeps the last
/// `mediumsKept` medium-period averages (HL_TIMER_LONG, 20 x 80 s, 26.7 min).
struct hlTimerParams {
    double sampleMs = 1000.0;
    int samplesPerShort = 4;
    int shortsPerMedium = 20;
    int mediumsKept = 20;
};

/// Counts completed sample periods since the first frame it was given.
/// Time enters only through update(tMs), the frame's timestamp, so a replay is
/// deterministic and an hour of frames can be run in milliseconds; the count
/// is 64-bit and measured from the first frame, so it never wraps (the seed's
/// GetTickCount-based timer wrapped after 49.7 days).
class hlTimer {
public:
    explicit hlTimer(const hlTimerParams &params = {});

    /// Forgets the reference time; the next update() starts counting again.
    void reset();

    /// Advances to the frame time `tMs` [ms]. The first call sets the
    /// reference. A time earlier than the last one is ignored (returns 0).
    /// RETURN the number of sample periods this step completed (0 for most
    /// frames, 1 once a second, more after a gap in the frames).
    int update(double tMs);

    bool started() const { return started_; }
    /// Time since the first frame [ms].
    double elapsedMs() const { return started_ ? lastMs_ - referenceMs_ : 0.0; }
    /// Sample periods completed since the first frame.
    std::int64_t samplesDone() const { return samplesDone_; }
    /// Short / medium periods completed since the first frame.
    std::int64_t shortsDone() const { return samplesDone_ / params_.samplesPerShort; }
    std::int64_t mediumsDone() const { return shortsDone() / params_.shortsPerMedium; }

    /// The seed's getters: slot of the current sample in the short array,
    /// of the current short period in the medium array, and of the current
    /// medium period in the (circular) long array.
    int getShort() const { return static_cast<int>(samplesDone_ % params_.samplesPerShort); }
    int getMedium() const { return static_cast<int>(shortsDone() % params_.shortsPerMedium); }
    int getLong() const { return static_cast<int>(mediumsDone() % params_.mediumsKept); }

    /// True when the last update() completed at least one short / medium period.
    bool doneShort() const { return doneShort_; }
    bool doneMedium() const { return doneMedium_; }

    /// True when completing sample number `sampleIndex` (0-based) also
    /// completes a short period, and that a medium period.
    bool closesShort(std::int64_t sampleIndex) const;
    bool closesMedium(std::int64_t sampleIndex) const;

    const hlTimerParams &params() const { return params_; }

private:
    hlTimerParams params_;
    bool started_ = false;
    double referenceMs_ = 0.0;
    double lastMs_ = 0.0;
    std::int64_t samplesDone_ = 0;
    bool doneShort_ = false;
    bool doneMedium_ = false;
};

#endif // HMLIB_HLTIMER_H
