// stream.cpp - builds the per-frame JSON object of the model stream (CONTRACTS.md section 5).
#include "stream.h"

#include <cmath>

namespace hot::demo {
namespace {

// Rounds to 0.1 (cm, deg, ms): the stream carries what the tracker can
// measure, not float noise, and stays short.
double round1(double value)
{
    return std::round(value * 10.0) / 10.0;
}

nlohmann::ordered_json vec3(const Eigen::Vector3d &v)
{
    return nlohmann::ordered_json::array({round1(v.x()), round1(v.y()), round1(v.z())});
}

nlohmann::ordered_json objectJson(const ObjectReport &object)
{
    nlohmann::ordered_json j;
    j["status"] = object.status;
    if (object.hasPosition()) {
        j["x"] = round1(object.world.x());
        j["y"] = round1(object.world.y());
        j["z"] = round1(object.world.z());
        j["u"] = round1(object.image.x());
        j["v"] = round1(object.image.y());
        j["d"] = round1(object.image.z());
    }
    return j;
}

nlohmann::ordered_json armJson(const ArmReport &arm)
{
    return {{"radius", round1(arm.radius)},
            {"vert_angle", round1(arm.vertAngle)},
            {"hor_angle", round1(arm.horAngle)}};
}

nlohmann::ordered_json motionJson(const MotionReport &motion, bool ended)
{
    nlohmann::ordered_json j;
    if (ended)
        j["type"] = "motion_end";
    j["object"] = motion.object;
    if (!ended)
        j["state"] = "in_progress";
    j["linear"] = motion.linear;
    j["start_ms"] = round1(motion.startMs);
    if (ended)
        j["end_ms"] = round1(motion.endMs);
    j["start"] = vec3(motion.start);
    if (ended)
        j["end"] = vec3(motion.end);
    j["axy"] = round1(motion.axy);
    j["axz"] = round1(motion.axz);
    j["ayz"] = round1(motion.ayz);
    if (motion.periodic) {
        j["periodic"] = true;
        j["period_ms"] = round1(motion.periodMs);
        j["extent_cm"] = round1(motion.extentCm);
    }
    return j;
}

} // namespace

nlohmann::ordered_json toJson(const FrameReport &report)
{
    nlohmann::ordered_json j;
    j["frame"] = report.frame;
    j["t_ms"] = round1(report.tMs);
    if (!report.skipped.empty()) {
        j["skipped"] = report.skipped;
        return j;
    }
    j["human"] = report.human;
    j["head"] = objectJson(report.head);
    j["right_hand"] = objectJson(report.rightHand);
    j["left_hand"] = objectJson(report.leftHand);
    if (report.pose.valid) {
        nlohmann::ordered_json pose = {{"x", round1(report.pose.head.x())},
                               {"y", round1(report.pose.head.y())},
                               {"z", round1(report.pose.head.z())}};
        if (report.pose.right)
            pose["right"] = armJson(*report.pose.right);
        if (report.pose.left)
            pose["left"] = armJson(*report.pose.left);
        j["pose"] = pose;
    }
    j["motions"] = nlohmann::ordered_json::array();
    for (const MotionReport &motion : report.motions)
        j["motions"].push_back(motionJson(motion, false));
    j["events"] = nlohmann::ordered_json::array();
    for (const MotionReport &motion : report.events)
        j["events"].push_back(motionJson(motion, true));
    const ActivityReport &a = report.activity;
    j["activity"] = {{"hand_agitation", round1(a.handAgitation)},
                     {"hand_motion", round1(a.handMotion)},
                     {"body_motion", round1(a.bodyMotion)},
                     {"activity", round1(a.activity)},
                     {"concentration", a.concentration},
                     {"physical", a.physical},
                     {"priority_threshold", a.priorityThreshold}};
    if (report.pointing) {
        j["pointing"] = {{"x", round1(report.pointing->point.x())},
                         {"y", round1(report.pointing->point.y())},
                         {"z", round1(report.pointing->point.z())},
                         {"on_board", report.pointing->onBoard}};
    }
    return j;
}

void writeJsonLine(std::ostream &out, const FrameReport &report)
{
    out << toJson(report).dump() << '\n';
    out.flush();
}

} // namespace hot::demo
