/// @file hlTypes.h - hmLib's small shared vocabulary: statuses, three-level ratings, and their JSON spellings.
#ifndef HMLIB_HLTYPES_H
#define HMLIB_HLTYPES_H

#include <tracklib/tlTypes.h>

#include <Eigen/Core>

#include <string_view>

/// Status of the person or of one tracked part (CONTRACTS.md section 5 `status`).
/// The values match trackLib's tlStatus, so a tracker result converts directly.
enum class hlStatus { Init = TL_INIT, Ok = TL_OK, Occluded = TL_OCCLUDED, Lost = TL_LOST };

/// A three-step rating: concentration, physical activity, priorities.
/// Ordered, so `priority >= threshold` reads as it should.
enum class hlLevel { Low = 0, Medium = 1, High = 2 };

/// The JSON spellings: "init", "ok", "occluded", "lost".
std::string_view to_string(hlStatus status);
/// The JSON spellings: "low", "medium", "high".
std::string_view to_string(hlLevel level);

/// Status of a tracker result (an unknown value reads as Lost).
hlStatus hlStatusFromTracker(int trackerStatus);

/// World position of a tracker point [cm] (CONTRACTS.md section 1).
inline Eigen::Vector3d hlWorld(const tlPoint &point)
{
    return Eigen::Vector3d(point.wx, point.wy, point.wz);
}

/// Angle wrapped into (-180, 180] [deg].
double hlWrapDeg(double angleDeg);

#endif // HMLIB_HLTYPES_H
