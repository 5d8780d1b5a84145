/// @file candidate_choice.h - hmLib module: which of the candidates a localisation accepted wins (no images: points and extents only).
#ifndef HMLIB_CANDIDATE_CHOICE_H
#define HMLIB_CANDIDATE_CHOICE_H

#include <tracklib/tlCommon.h>

#include <vector>

namespace hlmodule {

/// A candidate a localisation accepted: its point (image and world members)
/// and the extent of its blob in the image [px].
struct AcceptedCandidate {
    tlPoint found;
    tlWindow extent;
};

/// The index in `accepted` of the winner (-1 when empty): the candidate
/// nearest `reference` (world, cm), or with `reference` NULL the one nearest
/// the camera (largest disparity); the first among equals. With `shoulder`
/// (world, cm; hands), a candidate whose extent overlaps another's in the
/// image while lying nearer the shoulder than it is that one's bare forearm,
/// and does not win: the hand is the arm's end, farthest from the shoulder.
/// Only a pair at most `armEndMaxApartCm` apart in 3D (> 0) is one arm: a
/// surface far behind the hand, overlapping it in the image, is not.
int chooseCandidate(const std::vector<AcceptedCandidate> &accepted, const tlPoint *reference,
                    const tlPoint *shoulder, double armEndMaxApartCm = 0.0);

} // namespace hlmodule

#endif // HMLIB_CANDIDATE_CHOICE_H
