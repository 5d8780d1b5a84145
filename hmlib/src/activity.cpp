/// @file activity.cpp - activity measures, their three-scale integration and the table 4.6 classification.
#include <hmlib/hlActivity.h>

#include <algorithm>
#include <numeric>

namespace {

double mean(const std::vector<double> &values, std::size_t count)
{
    count = std::min(count, values.size());
    if (count == 0)
        return 0.0;
    return std::accumulate(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(count), 0.0) /
           static_cast<double>(count);
}

} // namespace

hlActivitySeries::hlActivitySeries(const hlTimerParams &params)
    : params_(params),
      shortTerm_(static_cast<std::size_t>(params.samplesPerShort), 0.0),
      mediumTerm_(static_cast<std::size_t>(params.shortsPerMedium), 0.0),
      longTerm_(static_cast<std::size_t>(params.mediumsKept), 0.0)
{
}

void hlActivitySeries::reset()
{
    std::fill(shortTerm_.begin(), shortTerm_.end(), 0.0);
    std::fill(mediumTerm_.begin(), mediumTerm_.end(), 0.0);
    std::fill(longTerm_.begin(), longTerm_.end(), 0.0);
    frameSum_ = lastSample_ = latestShort_ = latestMedium_ = 0.0;
    frameCount_ = 0;
    samplesClosed_ = shortsClosed_ = mediumsClosed_ = 0;
}

void hlActivitySeries::add(double value)
{
    frameSum_ += value;
    ++frameCount_;
}

void hlActivitySeries::closeSample(const hlTimer &timer, std::int64_t sampleIndex)
{
    const double sample = frameCount_ > 0 ? frameSum_ / frameCount_ : lastSample_;
    frameSum_ = 0.0;
    frameCount_ = 0;
    lastSample_ = sample;
    shortTerm_[static_cast<std::size_t>(sampleIndex % params_.samplesPerShort)] = sample;
    samplesClosed_ = sampleIndex + 1;
    if (!timer.closesShort(sampleIndex))
        return;
    const std::int64_t shortIndex = sampleIndex / params_.samplesPerShort;
    latestShort_ = mean(shortTerm_, shortTerm_.size());
    mediumTerm_[static_cast<std::size_t>(shortIndex % params_.shortsPerMedium)] = latestShort_;
    shortsClosed_ = shortIndex + 1;
    if (!timer.closesMedium(sampleIndex))
        return;
    const std::int64_t mediumIndex = shortIndex / params_.shortsPerMedium;
    latestMedium_ = mean(mediumTerm_, mediumTerm_.size());
    longTerm_[static_cast<std::size_t>(mediumIndex % params_.mediumsKept)] = latestMedium_;
    mediumsClosed_ = mediumIndex + 1;
}

double hlActivitySeries::latestShort() const
{
    // Before the first short period ends: the open one, so a stream reader
    // sees a value from the start.
    return shortsClosed_ > 0 ? latestShort_ : openShort();
}

double hlActivitySeries::openShort() const
{
    // A short period starts at a multiple of samplesPerShort, so its closed
    // samples are the first ones of the short array.
    const std::int64_t inPeriod = samplesClosed_ - shortsClosed_ * params_.samplesPerShort;
    const double closed = mean(shortTerm_, static_cast<std::size_t>(inPeriod)) * static_cast<double>(inPeriod);
    const double open = frameCount_ > 0 ? frameSum_ / frameCount_ : 0.0;
    const double count = static_cast<double>(inPeriod) + (frameCount_ > 0 ? 1.0 : 0.0);
    return count > 0.0 ? (closed + open) / count : 0.0;
}

double hlActivitySeries::latestMedium() const
{
    if (mediumsClosed_ > 0)
        return latestMedium_;
    return shortsClosed_ > 0 ? mean(mediumTerm_, static_cast<std::size_t>(shortsClosed_))
                             : latestShort();
}

hlActivityClass hlClassifyActivity(double handAgitation, double handMotion, double bodyMotion,
                                   double activeThreshold)
{
    hlActivityClass result;
    result.agitated = handAgitation >= activeThreshold;
    result.handsMoving = handMotion >= activeThreshold;
    result.bodyMoving = bodyMotion >= activeThreshold;
    auto set = [&result](hlLevel concentration, hlLevel physical, hlLevel threshold) {
        result.concentration = concentration;
        result.physical = physical;
        result.priorityThreshold = threshold;
    };
    using L = hlLevel;
    if (result.agitated && result.bodyMoving)
        set(L::Medium, L::High, L::Medium); // not in the table: everything active
    else if (result.agitated && result.handsMoving)
        set(L::High, L::Medium, L::High); // table 4.6 row 1: manipulating
    else if (result.agitated)
        set(L::Medium, L::Low, L::Medium); // table 4.6 row 2: typing, writing
    else if (result.handsMoving && result.bodyMoving)
        set(L::Low, L::High, L::Low); // table 4.6 row 3: walking about
    else if (result.handsMoving)
        set(L::Medium, L::Medium, L::Medium); // table 4.6 row 4: moving things in place
    else if (result.bodyMoving)
        set(L::Low, L::High, L::Low); // not in the table: displacing, hands unseen or still
    else
        set(L::Medium, L::Low, L::Medium); // not in the table: still (reading, thinking or idle)
    return result;
}

hlActivity::hlActivity(const hlActivityParams &params, const hlTimerParams &timerParams)
    : params_(params), agitation_(timerParams), handMotion_(timerParams), bodyMotion_(timerParams)
{
}

void hlActivity::init()
{
    agitation_.reset();
    handMotion_.reset();
    bodyMotion_.reset();
}

double hlActivity::scale(double value, double floor, double full)
{
    if (full <= floor)
        return value > floor ? 100.0 : 0.0;
    return std::clamp(100.0 * (value - floor) / (full - floor), 0.0, 100.0);
}

void hlActivity::update(const hlTimer &timer, int completedSamples, double agitationPct,
                        double handSpeedCmPerS, double headSpeedCmPerS)
{
    const std::int64_t first = timer.samplesDone() - completedSamples;
    for (std::int64_t sample = first; sample < timer.samplesDone(); ++sample) {
        agitation_.closeSample(timer, sample);
        handMotion_.closeSample(timer, sample);
        bodyMotion_.closeSample(timer, sample);
    }
    agitation_.add(scale(agitationPct, params_.agitationFloorPct, params_.agitationFullPct));
    handMotion_.add(scale(handSpeedCmPerS, params_.handMotionFloorCmPerS, params_.handMotionFullCmPerS));
    bodyMotion_.add(scale(headSpeedCmPerS, params_.bodyMotionFloorCmPerS, params_.bodyMotionFullCmPerS));
}

void hlActivity::update(const hlTimer &timer, int completedSamples, const hlObject &head,
                        const hlObject &rightHand, const hlObject &leftHand)
{
    double agitation = 0.0, handSpeed = 0.0;
    int hands = 0;
    for (const hlObject *hand : {&rightHand, &leftHand}) {
        if (hand->status() != hlStatus::Ok)
            continue;
        agitation += hand->agitation();
        handSpeed += hand->speed();
        ++hands;
    }
    if (hands > 0) {
        agitation /= hands;
        handSpeed /= hands;
    }
    const double headSpeed = head.status() == hlStatus::Ok ? head.speed() : 0.0;
    update(timer, completedSamples, agitation, handSpeed, headSpeed);
}

hlActivityClass hlActivity::classification() const
{
    return hlClassifyActivity(handAgitation(), handMotion(), bodyMotion(), params_.activeThreshold);
}

double hlActivity::getActivityShort(int index) const
{
    return (agitation_.shortAt(index) + handMotion_.shortAt(index) + bodyMotion_.shortAt(index)) / 3.0;
}
double hlActivity::getActivityMedium(int index) const
{
    return (agitation_.mediumAt(index) + handMotion_.mediumAt(index) + bodyMotion_.mediumAt(index)) / 3.0;
}
double hlActivity::getActivityLong(int index) const
{
    return (agitation_.longAt(index) + handMotion_.longAt(index) + bodyMotion_.longAt(index)) / 3.0;
}
