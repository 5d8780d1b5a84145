/// @file hand_end.h - hmLib module: which end of an arm's skin is the hand (no images: the arm's pixels only).
#ifndef HMLIB_HAND_END_H
#define HMLIB_HAND_END_H

#include <hmlib/hlModule.h>

#include <optional>
#include <vector>

namespace hlmodule {

/// The skin pixels of one arm (the skin joined to a hand at its depth): image
/// point [px] and distance from the shoulder [cm], one entry a pixel.
struct ArmSkin {
    std::vector<float> u, v;
    std::vector<double> shoulderCm;
    /// A raised end (handEndOf) must have its top above this image row
    /// [px], the shoulder's (-1: no raised end is looked for), and lie
    /// between the columns raisedMinU and raisedMaxU [px]
    /// (handEndRaisedMaxOffCm each side of the tracked blob).
    double raisedBelowV = -1.0;
    double raisedMinU = 0.0, raisedMaxU = 0.0;
    /// A raised end within otherHandPx [px] of (otherHandU, otherHandV) is
    /// the other hand, the crossed arms' skin joined (otherHandPx 0: none).
    double otherHandU = 0.0, otherHandV = 0.0, otherHandPx = 0.0;
};

/// What handEndOf found the arm's skin to be.
enum class HandEnd {
    Unjudged, ///< fewer than 6 pixels, or no pixel size
    Alone,    ///< a hand alone: neither long nor large enough for a forearm
    Wide,     ///< a forearm whose far end is too wide for a hand (furniture)
    Found,    ///< a forearm with its hand at (u, v)
};

/// The hand's image point on `arm` (set only when Found; `pixelCm`: a
/// pixel's side at the arm's depth [cm]; `order`: scratch). The skin is a
/// forearm with its hand when it reaches forearmMinExtentCm from the
/// shoulder (farthest minus nearest, 98th and 2nd percentiles) or,
/// foreshortened (an arm bent towards the camera spans little distance from
/// the shoulder), when it covers forearmMinAreaCm2; the hand is the mean of
/// the pixels within handEndBandCm (handEndShortBandCm when only the area
/// said so) of the farthest, unless they are on average wider than
/// handEndMaxWidthCm. Such a wide end spanning handEndRaisedMinSpanCm up
/// and down with its top above the shoulder (raisedBelowV) is a forearm
/// raised from its elbow (the elbow and the raised hand equally far from
/// the shoulder, both in the band): its hand is the mean of the band's
/// pixels within handEndRaisedBandCm of its top row, when they are not
/// wider than a hand, lie above the blob (raisedMinU..MaxU) and not on
/// the other hand.
HandEnd handEndOf(const ArmSkin &arm, double pixelCm, const hlModuleParams &params, std::vector<double> &order,
                  double &u, double &v);

/// Where the arm's skin leads from its hand: the end of its principal
/// axis in the image farther from the hand (2nd or 98th percentile of the
/// pixels' projections), as an offset from the hand [cm] (dxCm towards
/// the world's +X, dyCm up), and the skin's length along the axis [cm].
struct ArmLead {
    double spanCm = 0.0, dxCm = 0.0, dyCm = 0.0;
};

/// The lead of `arm` from its hand at image point (handU, handV) [px], at
/// `pixelCm` a pixel (`order`: scratch); none under 6 pixels.
std::optional<ArmLead> armLeadOf(const ArmSkin &arm, double handU, double handV, double pixelCm,
                                 std::vector<double> &order);

/// The image points [px] of the arm's pixels within `withinCm` [cm] of its
/// farthest from the shoulder (the 98th percentile, as handEndOf; up to
/// 2 cm beyond it, as its band): the hand itself, without the wrist and
/// forearm skin beside it. Empty when the arm has no pixels or withinCm is
/// not positive (`order`: scratch).
void handPixelsOf(const ArmSkin &arm, double withinCm, std::vector<double> &order, std::vector<float> &u,
                  std::vector<float> &v);

} // namespace hlmodule

#endif // HMLIB_HAND_END_H
