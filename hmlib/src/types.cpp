/// @file types.cpp - spellings of hmLib's statuses and levels, and angle wrapping.
#include <hmlib/hlTypes.h>

#include <cmath>

std::string_view to_string(hlStatus status)
{
    switch (status) {
    case hlStatus::Init: return "init";
    case hlStatus::Ok: return "ok";
    case hlStatus::Occluded: return "occluded";
    case hlStatus::Lost: return "lost";
    }
    return "lost";
}

std::string_view to_string(hlLevel level)
{
    switch (level) {
    case hlLevel::Low: return "low";
    case hlLevel::Medium: return "medium";
    case hlLevel::High: return "high";
    }
    return "medium";
}

hlStatus hlStatusFromTracker(int trackerStatus)
{
    switch (trackerStatus) {
    case TL_INIT: return hlStatus::Init;
    case TL_OK: return hlStatus::Ok;
    case TL_OCCLUDED: return hlStatus::Occluded;
    default: return hlStatus::Lost;
    }
}

double hlWrapDeg(double angleDeg)
{
    double wrapped = std::fmod(angleDeg, 360.0);
    if (wrapped <= -180.0)
        wrapped += 360.0;
    else if (wrapped > 180.0)
        wrapped -= 360.0;
    return wrapped;
}
