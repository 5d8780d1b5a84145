/// @file hand_end.cpp - hmLib module: which end of an arm's skin is the hand.
#include "hand_end.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace hlmodule {

namespace {

// The index of the 98th percentile of `count` distances (so a stray match
// does not decide), and that distance selected into `order` (not sorted).
std::size_t farthestOf(const ArmSkin &arm, std::vector<double> &order)
{
    const std::size_t count = arm.shoulderCm.size();
    order.assign(arm.shoulderCm.begin(), arm.shoulderCm.end());
    const std::size_t high = static_cast<std::size_t>(0.98 * (count - 1));
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(high), order.end());
    return high;
}

// The raised hand of a wide end: of the arm's pixels within handEndBandCm
// of `farthest` (the band, also when the arm's short extent made the end's
// band narrower: the raised hand and its elbow span little distance from
// the shoulder), the mean of those within handEndRaisedBandCm of the
// band's top row (its 2nd percentile), when the band spans at least handEndRaisedMinSpanCm in
// height (2nd to 98th percentile of its rows), that top lies above
// arm.raisedBelowV and is no wider than a hand, and its mean lies between
// arm.raisedMinU and raisedMaxU, not on the other hand. RETURN whether it
// was found.
bool raisedEndOf(const ArmSkin &arm, double farthest, double pixelCm, const hlModuleParams &p,
                 std::vector<double> &order, double &u, double &v)
{
    if (!(p.handEndRaisedBandCm > 0.0) || arm.raisedBelowV < 0.0)
        return false;
    order.clear();
    auto inBand = [&](std::size_t i) {
        return arm.shoulderCm[i] >= farthest - p.handEndBandCm && arm.shoulderCm[i] <= farthest + 2.0;
    };
    for (std::size_t i = 0; i < arm.v.size(); ++i)
        if (inBand(i))
            order.push_back(arm.v[i]);
    if (order.empty())
        return false;
    const std::size_t high = static_cast<std::size_t>(0.98 * (order.size() - 1));
    const std::size_t low = static_cast<std::size_t>(0.02 * (order.size() - 1));
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(high), order.end());
    const double bottom = order[high];
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(low), order.begin() + static_cast<std::ptrdiff_t>(high));
    const double top = low < high ? order[low] : bottom;
    if ((bottom - top) * pixelCm < p.handEndRaisedMinSpanCm || top >= arm.raisedBelowV)
        return false;
    const double topBandPx = p.handEndRaisedBandCm / pixelCm;
    double sumU = 0.0, sumV = 0.0;
    int inTop = 0;
    for (std::size_t i = 0; i < arm.v.size(); ++i)
        if (inBand(i) && arm.v[i] <= top + topBandPx) {
            sumU += arm.u[i];
            sumV += arm.v[i];
            ++inTop;
        }
    if (inTop == 0 || inTop * pixelCm * pixelCm > p.handEndMaxWidthCm * p.handEndRaisedBandCm)
        return false;
    const double meanU = sumU / inTop, meanV = sumV / inTop;
    if (meanU < arm.raisedMinU || meanU > arm.raisedMaxU ||
        (arm.otherHandPx > 0.0 && std::hypot(meanU - arm.otherHandU, meanV - arm.otherHandV) < arm.otherHandPx))
        return false;
    u = meanU;
    v = meanV;
    return true;
}

// The arm's skin's principal axis in the image: its pixels' mean (meanU,
// meanV) [px] and the axis's unit direction (cu, cv).
struct ImageAxis {
    double meanU = 0.0, meanV = 0.0, cu = 1.0, cv = 0.0;
};

ImageAxis principalAxisOf(const ArmSkin &arm)
{
    const std::size_t count = arm.u.size();
    ImageAxis axis;
    for (std::size_t i = 0; i < count; ++i) {
        axis.meanU += arm.u[i];
        axis.meanV += arm.v[i];
    }
    axis.meanU /= static_cast<double>(count);
    axis.meanV /= static_cast<double>(count);
    double uu = 0.0, vv = 0.0, uv = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const double du = arm.u[i] - axis.meanU, dv = arm.v[i] - axis.meanV;
        uu += du * du;
        vv += dv * dv;
        uv += du * dv;
    }
    const double angle = 0.5 * std::atan2(2.0 * uv, uu - vv);
    axis.cu = std::cos(angle);
    axis.cv = std::sin(angle);
    return axis;
}

// The 2nd and 98th percentiles [px] of the arm's pixels' projections on
// `axis` (`order`: scratch).
std::pair<double, double> axisSpanOf(const ArmSkin &arm, const ImageAxis &axis, std::vector<double> &order)
{
    const std::size_t count = arm.u.size();
    order.resize(count);
    for (std::size_t i = 0; i < count; ++i)
        order[i] = (arm.u[i] - axis.meanU) * axis.cu + (arm.v[i] - axis.meanV) * axis.cv;
    const std::size_t high = static_cast<std::size_t>(0.98 * (count - 1)), low = static_cast<std::size_t>(0.02 * (count - 1));
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(high), order.end());
    const double last = order[high];
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(low), order.begin() + static_cast<std::ptrdiff_t>(high));
    return {low < high ? order[low] : last, last};
}

// The skin's length [cm] in the image along its principal axis (2nd to
// 98th percentile of the pixels' projections on it, at `pixelCm` a
// pixel): the length of a forearm lying across the body, which its
// distances from the shoulder understate (`order`: scratch).
double imageSpanCm(const ArmSkin &arm, double pixelCm, std::vector<double> &order)
{
    const auto [first, last] = axisSpanOf(arm, principalAxisOf(arm), order);
    return (last - first) * pixelCm;
}

// Whether all of the arm's skin lies below the shoulder's image row
// (arm.raisedBelowV; unknown: no): a forearm lying across the body, not a
// hand raised before the face or pointing.
bool belowShoulder(const ArmSkin &arm)
{
    if (arm.raisedBelowV < 0.0)
        return false;
    for (float v : arm.v)
        if (v < arm.raisedBelowV)
            return false;
    return true;
}

// Whether skin spanning less than forearmMinExtentCm from the shoulder is a
// forearm still: bent towards the camera it covers twice a hand's skin or
// more (forearmMinAreaCm2); lying across the body from a bent elbow (the
// elbow about an upper arm's length from the shoulder, the hand 13-16 cm
// farther) it is longer in the image than a hand (forearmMinSpanCm) and
// covers at least forearmSpanMinAreaCm2 (a hand with its finger pointing,
// or a hand and a sleeve's skin-coloured edge, is long but small).
bool shortForearm(const ArmSkin &arm, double pixelCm, const hlModuleParams &p, std::vector<double> &order)
{
    const double areaCm2 = arm.u.size() * pixelCm * pixelCm;
    if (p.forearmMinAreaCm2 > 0.0 && areaCm2 >= p.forearmMinAreaCm2)
        return true;
    return p.forearmMinSpanCm > 0.0 && areaCm2 >= p.forearmSpanMinAreaCm2 && belowShoulder(arm) &&
           imageSpanCm(arm, pixelCm, order) >= p.forearmMinSpanCm;
}

} // namespace

HandEnd handEndOf(const ArmSkin &arm, double pixelCm, const hlModuleParams &p, std::vector<double> &order,
                  double &u, double &v)
{
    const std::size_t count = arm.shoulderCm.size();
    if (count < 6 || arm.u.size() != count || arm.v.size() != count || !(pixelCm > 0.0))
        return HandEnd::Unjudged;
    // The 98th and 2nd percentiles (so a stray match does not decide),
    // selected rather than sorted.
    const std::size_t high = farthestOf(arm, order), low = static_cast<std::size_t>(0.02 * (count - 1));
    const double farthest = order[high];
    std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(low), order.begin() + static_cast<std::ptrdiff_t>(high));
    const double nearest = low < high ? order[low] : farthest;
    const double pixelArea = pixelCm * pixelCm;
    double band = p.handEndBandCm;
    if (farthest - nearest < p.forearmMinExtentCm) {
        // A forearm short in distance from the shoulder packs its hand's
        // distances into a shorter range too.
        if (!shortForearm(arm, pixelCm, p, order))
            return HandEnd::Alone;
        band = p.handEndShortBandCm;
    }
    double sumU = 0.0, sumV = 0.0;
    int inBand = 0;
    for (std::size_t i = 0; i < count; ++i)
        if (arm.shoulderCm[i] >= farthest - band && arm.shoulderCm[i] <= farthest + 2.0) {
            sumU += arm.u[i];
            sumV += arm.v[i];
            ++inBand;
        }
    // A hand is narrow: an end wider on average than handEndMaxWidthCm is
    // skin-coloured furniture joined to the arm at its depth, whose far
    // edge is no hand (typing in the hard room: 2 -> 19 cm without this),
    // or a forearm raised from its elbow, both ends in the band.
    if (inBand == 0 || inBand * pixelArea > p.handEndMaxWidthCm * band)
        return raisedEndOf(arm, farthest, pixelCm, p, order, u, v) ? HandEnd::Found : HandEnd::Wide;
    u = sumU / inBand;
    v = sumV / inBand;
    return HandEnd::Found;
}

std::optional<ArmLead> armLeadOf(const ArmSkin &arm, double handU, double handV, double pixelCm,
                                 std::vector<double> &order)
{
    if (arm.u.size() < 6 || arm.v.size() != arm.u.size() || !(pixelCm > 0.0))
        return std::nullopt;
    const ImageAxis axis = principalAxisOf(arm);
    const auto [first, last] = axisSpanOf(arm, axis, order);
    const double atHand = (handU - axis.meanU) * axis.cu + (handV - axis.meanV) * axis.cv;
    const double farEnd = std::abs(first - atHand) > std::abs(last - atHand) ? first : last;
    ArmLead lead;
    lead.spanCm = (last - first) * pixelCm;
    // The image's u grows with the world's X, its v downwards.
    lead.dxCm = (axis.meanU + farEnd * axis.cu - handU) * pixelCm;
    lead.dyCm = -(axis.meanV + farEnd * axis.cv - handV) * pixelCm;
    return lead;
}

void handPixelsOf(const ArmSkin &arm, double withinCm, std::vector<double> &order, std::vector<float> &u,
                  std::vector<float> &v)
{
    u.clear();
    v.clear();
    const std::size_t count = arm.shoulderCm.size();
    if (count == 0 || arm.u.size() != count || arm.v.size() != count || !(withinCm > 0.0))
        return;
    const std::size_t high = farthestOf(arm, order);
    const double farthest = order[high];
    for (std::size_t i = 0; i < count; ++i)
        if (arm.shoulderCm[i] >= farthest - withinCm && arm.shoulderCm[i] <= farthest + 2.0) {
            u.push_back(arm.u[i]);
            v.push_back(arm.v[i]);
        }
}

} // namespace hlmodule
