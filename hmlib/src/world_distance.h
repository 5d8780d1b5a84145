/// @file world_distance.h - hmLib module: the distance of two world points (no images, no state).
#ifndef HMLIB_WORLD_DISTANCE_H
#define HMLIB_WORLD_DISTANCE_H

#include <tracklib/tlCommon.h>

#include <cmath>

namespace hlmodule {

/// Euclidean distance of two world points [cm].
inline double distanceCm(const tlPoint &a, const tlPoint &b)
{
    return std::sqrt((a.wx - b.wx) * (a.wx - b.wx) + (a.wy - b.wy) * (a.wy - b.wy) + (a.wz - b.wz) * (a.wz - b.wz));
}

} // namespace hlmodule

#endif // HMLIB_WORLD_DISTANCE_H
