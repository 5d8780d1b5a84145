/// @file hlActivity.h - hand agitation, hand motion and body motion on 0-100, integrated at three time scales, and their classification.
#ifndef HMLIB_HLACTIVITY_H
#define HMLIB_HLACTIVITY_H

#include "hlObject.h"
#include "hlTimer.h"
#include "hlTypes.h"

#include <cstdint>
#include <vector>

/// Mapping of the measures to 0-100 (a linear ramp from a noise floor to a
/// full scale, clamped) and the "active" threshold of the classification.
struct hlActivityParams {
    /// Hand agitation: mean over the present hands of hlObject::agitation
    /// (damped |shape change| per frame, %). A still hand's blob flickers by
    /// a few percent; typing or writing changes it by 15-30 %.
    double agitationFloorPct = 5.0;
    double agitationFullPct = 30.0;
    /// Hand motion: mean world speed of the present hands [cm/s]. The floor
    /// is the speed noise of a still hand (about 10 cm/s at 1 cm noise);
    /// 60 cm/s is continuous gesturing.
    double handMotionFloorCmPerS = 10.0;
    double handMotionFullCmPerS = 60.0;
    /// Body motion: head speed [cm/s]; 60 cm/s is a slow walk.
    double bodyMotionFloorCmPerS = 10.0;
    double bodyMotionFullCmPerS = 60.0;
    /// A measure is "active" for table 4.6 from this value (0-100).
    double activeThreshold = 20.0;
};

/// One measure integrated as the seed's hlActivity arrays: `shortTerm`
/// holds the samples (one per timer sample period) of the current short
/// period, `mediumTerm` the averages of the short periods of the current
/// medium period, `longTerm` (circular) the averages of the last medium
/// periods. Sizes are fixed at construction: memory never grows.
class hlActivitySeries {
public:
    explicit hlActivitySeries(const hlTimerParams &params = {});
    void reset();
    /// Adds one frame's value (0-100) to the sample being accumulated.
    void add(double value);
    /// Closes sample number `sampleIndex`: its value is the mean of the
    /// frames added since the last close (a sample with no frame repeats the
    /// previous sample), then short and medium averages as the timer says.
    void closeSample(const hlTimer &timer, std::int64_t sampleIndex);

    double shortAt(int index) const { return shortTerm_.at(index); }
    double mediumAt(int index) const { return mediumTerm_.at(index); }
    double longAt(int index) const { return longTerm_.at(index); }
    int shortSize() const { return static_cast<int>(shortTerm_.size()); }
    int mediumSize() const { return static_cast<int>(mediumTerm_.size()); }
    int longSize() const { return static_cast<int>(longTerm_.size()); }
    /// The latest complete short-period average (before the first one ends:
    /// the mean so far), the latest medium-period average (or the mean of
    /// the short periods so far).
    double latestShort() const;
    /// The mean of the short period still open: its closed samples and the
    /// frames of the open sample (0 at its start); a plot of how the next
    /// short average builds up.
    double openShort() const;
    double latestMedium() const;

private:
    hlTimerParams params_;
    std::vector<double> shortTerm_, mediumTerm_, longTerm_;
    double frameSum_ = 0.0;
    int frameCount_ = 0;
    double lastSample_ = 0.0;
    std::int64_t samplesClosed_ = 0, shortsClosed_ = 0, mediumsClosed_ = 0;
    double latestShort_ = 0.0, latestMedium_ = 0.0;
};

/// Table 4.6 read from the three measures, including the cases the table
/// leaves out (docs/HMLIB.md says why each is what it is).
struct hlActivityClass {
    bool agitated = false, handsMoving = false, bodyMoving = false;
    hlLevel concentration = hlLevel::Medium;
    hlLevel physical = hlLevel::Low;
    /// The lowest message priority that should interrupt the person now.
    hlLevel priorityThreshold = hlLevel::Medium;
};

/// RETURN the classification of the three measures (0-100).
hlActivityClass hlClassifyActivity(double handAgitation, double handMotion, double bodyMotion,
                                   double activeThreshold = 20.0);

/// The activity model: per-frame measures mapped to 0-100, integrated by
/// hlActivitySeries, classified by hlClassifyActivity on the short term.
class hlActivity {
public:
    hlActivity(const hlActivityParams &params = {}, const hlTimerParams &timerParams = {});

    void init();

    /// Closes the `completedSamples` sample periods the timer's last
    /// update completed, then adds this frame's measures from the objects.
    void update(const hlTimer &timer, int completedSamples, const hlObject &head,
                const hlObject &rightHand, const hlObject &leftHand);
    /// The same with the raw measures: agitation [%], hand and head speeds [cm/s].
    void update(const hlTimer &timer, int completedSamples, double agitationPct,
                double handSpeedCmPerS, double headSpeedCmPerS);

    /// Latest short-term figures, 0-100 (CONTRACTS.md section 5 `activity`).
    double handAgitation() const { return agitation_.latestShort(); }
    double handMotion() const { return handMotion_.latestShort(); }
    double bodyMotion() const { return bodyMotion_.latestShort(); }
    /// The general estimate: mean of the three.
    double activity() const { return (handAgitation() + handMotion() + bodyMotion()) / 3.0; }
    hlActivityClass classification() const;

    const hlActivitySeries &agitationSeries() const { return agitation_; }
    const hlActivitySeries &handMotionSeries() const { return handMotion_; }
    const hlActivitySeries &bodyMotionSeries() const { return bodyMotion_; }

    /// The seed's getters (its "motion" is hand motion, "displacement" body
    /// motion); `index` is the slot of the array, 0-based.
    double getAgitationShort(int index) const { return agitation_.shortAt(index); }
    double getAgitationMedium(int index) const { return agitation_.mediumAt(index); }
    double getAgitationLong(int index) const { return agitation_.longAt(index); }
    double getMotionShort(int index) const { return handMotion_.shortAt(index); }
    double getMotionMedium(int index) const { return handMotion_.mediumAt(index); }
    double getMotionLong(int index) const { return handMotion_.longAt(index); }
    double getDisplacementShort(int index) const { return bodyMotion_.shortAt(index); }
    double getDisplacementMedium(int index) const { return bodyMotion_.mediumAt(index); }
    double getDisplacementLong(int index) const { return bodyMotion_.longAt(index); }
    double getActivityShort(int index) const;
    double getActivityMedium(int index) const;
    double getActivityLong(int index) const;

    const hlActivityParams &params() const { return params_; }
    /// The ramp of hlActivityParams: 0 at `floor`, 100 at `full`, clamped.
    static double scale(double value, double floor, double full);

private:
    hlActivityParams params_;
    hlActivitySeries agitation_, handMotion_, bodyMotion_;
};

#endif // HMLIB_HLACTIVITY_H
