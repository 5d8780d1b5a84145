/// @file hand_end.cpp - hmLib module: which end of an arm's skin is the hand.
#include "hand_end.h"

#include <algorithm>
#include <cstddef>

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
        // A forearm bent towards the camera spans little distance from the
        // shoulder but still twice a hand's skin or more.
        if (!(p.forearmMinAreaCm2 > 0.0) || count * pixelArea < p.forearmMinAreaCm2)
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
    // edge is no hand (typing in the hard room: 2 -> 19 cm without this).
    if (inBand == 0 || inBand * pixelArea > p.handEndMaxWidthCm * band)
        return HandEnd::Wide;
    u = sumU / inBand;
    v = sumV / inBand;
    return HandEnd::Found;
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
