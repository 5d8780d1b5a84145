/// @file timer.cpp - the activity clock, counted from frame timestamps.
#include <hmlib/hlTimer.h>

#include <cassert>
#include <cmath>

hlTimer::hlTimer(const hlTimerParams &params) : params_(params)
{
    assert(params_.sampleMs > 0.0 && params_.samplesPerShort > 0 &&
           params_.shortsPerMedium > 0 && params_.mediumsKept > 0);
}

void hlTimer::reset()
{
    started_ = false;
    referenceMs_ = lastMs_ = 0.0;
    samplesDone_ = 0;
    doneShort_ = doneMedium_ = false;
}

int hlTimer::update(double tMs)
{
    doneShort_ = doneMedium_ = false;
    if (!started_) {
        started_ = true;
        referenceMs_ = lastMs_ = tMs;
        return 0;
    }
    if (tMs < lastMs_)
        return 0;
    lastMs_ = tMs;
    // Count from the reference rather than accumulate steps, so rounding
    // never drifts over a long run.
    const auto total = static_cast<std::int64_t>(std::floor((tMs - referenceMs_) / params_.sampleMs));
    const auto completed = total - samplesDone_;
    const std::int64_t shortsBefore = shortsDone(), mediumsBefore = mediumsDone();
    samplesDone_ = total;
    doneShort_ = shortsDone() > shortsBefore;
    doneMedium_ = mediumsDone() > mediumsBefore;
    return static_cast<int>(completed);
}

bool hlTimer::closesShort(std::int64_t sampleIndex) const
{
    return (sampleIndex + 1) % params_.samplesPerShort == 0;
}

bool hlTimer::closesMedium(std::int64_t sampleIndex) const
{
    const std::int64_t samplesPerMedium =
        static_cast<std::int64_t>(params_.samplesPerShort) * params_.shortsPerMedium;
    return (sampleIndex + 1) % samplesPerMedium == 0;
}
