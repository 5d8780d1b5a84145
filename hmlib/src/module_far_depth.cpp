/// @file module_far_depth.cpp - a far part's reported depth filtered by its stereo uncertainty (hlModuleParams::farDepthNoisePx).
//
// At 3 m one pixel of disparity is 25 cm of depth and a tenth of one is
// 2.5 cm, while a pixel sideways is 0.3 cm: a far part's measured depth
// scatters about ten times as much as its image point from frame to frame
// (walking hard: the hands' depth 3-4 cm, the head's 2-3 cm, and an arm's
// horizontal angle 2.3 deg for each cm). Its movement in depth is smooth
// against that, so the depth is filtered along the viewing ray with a
// constant-velocity prediction, the measurement weighed by how far the
// stereo scatter at that distance exceeds the part's own movement.
#include "module_rules.h"

#include <Eigen/Core>

#include <cmath>

namespace hlmodule {
namespace {

int farDepthSlot(const tlObject &object)
{
    return object.type == TL_HL_HEAD ? 0 : object.type == TL_HL_R_HAND ? 1 : 2;
}

// The measurement's weight: the part's own depth movement off the
// prediction (farDepthHeadMoveCm, farDepthMoveCm) against the stereo scatter at `rangeCm` of a
// disparity noise `noisePx`, which grows as the range squared.
double measurementGain(const hlModuleParams &p, const tlRectified &geometry, const tlObject &object, double rangeCm)
{
    const double stereoCm = rangeCm * rangeCm * p.farDepthNoisePx / (geometry.focalPx * geometry.baselineCm);
    const double moveCm = object.type == TL_HL_HEAD ? p.farDepthHeadMoveCm : p.farDepthMoveCm;
    const double move2 = moveCm * moveCm;
    return move2 / (move2 + stereoCm * stereoCm);
}

} // namespace

void filterFarDepth(hlModule::State &state, tlTracker *tracker, const tlObject &object, tlPoint &location)
{
    const hlModuleParams &p = state.params;
    hlModule::State::FarDepth &filter = state.farDepth[farDepthSlot(object)];
    tlRectified geometry;
    if (p.farDepthNoisePx <= 0.0 || tlTrackerGeometry(tracker, &geometry) != TL_SUCCESS ||
        geometry.focalPx <= 0.0 || geometry.baselineCm <= 0.0)
        return;
    const Eigen::Vector3d ray(location.wx, location.wy - geometry.cameraHeightCm, location.wz);
    const double measuredCm = ray.norm();
    const double nowMs = tlTrackerTime(tracker);
    const double dtS = (nowMs - filter.timeMs) / 1000.0;
    const bool restart = measuredCm < p.farDepthFromCm || filter.timeMs < 0.0 || dtS <= 0.0 ||
                         nowMs - filter.timeMs > p.farDepthMaxGapMs;
    const double predictedCm = filter.rangeCm + filter.rateCmPerS * dtS;
    const double innovationCm = measuredCm - predictedCm;
    filter.timeMs = nowMs;
    if (restart || std::abs(innovationCm) > p.farDepthGateCm) {
        // A fresh start (near, just found, after a gap) or another surface:
        // the measurement as it is, no rate yet.
        filter.rangeCm = measuredCm;
        filter.rateCmPerS = 0.0;
        return;
    }
    const double alpha = measurementGain(p, geometry, object, measuredCm);
    filter.rangeCm = predictedCm + alpha * innovationCm;
    filter.rateCmPerS += alpha * alpha / (2.0 - alpha) * innovationCm / dtS;
    traceLine(state, "far depth %s: %.1f cm measured, %.1f cm predicted, %.1f cm reported (gain %.2f)",
              partName(object), measuredCm, predictedCm, filter.rangeCm, alpha);
    const Eigen::Vector3d filtered = ray * (filter.rangeCm / measuredCm);
    location.wx = filtered.x();
    location.wy = filtered.y() + geometry.cameraHeightCm;
    location.wz = filtered.z();
}

} // namespace hlmodule
