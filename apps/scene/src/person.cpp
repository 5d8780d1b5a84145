// person.cpp - body proportions, two-bone arm inverse kinematics and the scenario scripts.
#include "person.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <random>
#include <stdexcept>

namespace hot::scene::detail {
namespace {

// Proportions of an adult [cm], relative to the head ellipsoid centre.
constexpr double kShoulderHalfWidth = 18;
constexpr double kShoulderBelowHead = 22;
constexpr double kHipBelowHead = 72;
constexpr double kHipHalfWidth = 9;
constexpr double kUpperArm = 29;        // shoulder -> elbow
constexpr double kForearmToHand = 31;   // elbow -> hand centre (26 forearm + 5 to the hand's centre)
constexpr double kWristToHandCentre = 5;
constexpr double kStandingHeadY = 162;  // head centre height of a 175 cm person
constexpr double kSeatedHeadY = 125;
constexpr double kFootY = 5;

// Strokes script (the seed's figure 4.13) [s].
constexpr double kStrokeHold = 0.5, kStrokeTime = 0.8, kStrokePause = 0.5, kSCurveTime = 1.2;

/// Smooth 0 -> 1 with zero velocity and acceleration at both ends (minimum jerk);
/// a point moved by it between two keys travels a straight line.
double minimumJerk(double s)
{
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10 - 15 * s + 6 * s * s);
}

struct Key {
    double t;
    Vec3 p;
};

/// Piecewise straight path through `keys` (times increasing), min-jerk timing.
Vec3 keyframes(const std::vector<Key> &keys, double t)
{
    if (t <= keys.front().t) return keys.front().p;
    for (size_t i = 1; i < keys.size(); ++i)
        if (t < keys[i].t) {
            const double s = minimumJerk((t - keys[i - 1].t) / (keys[i].t - keys[i - 1].t));
            return keys[i - 1].p + s * (keys[i].p - keys[i - 1].p);
        }
    return keys.back().p;
}

/// Where the body stands: head centre; the torso hangs below it.
struct Body {
    Vec3 head;
    bool seated = false;
    double legSwingRad = 0;  // walking: right leg forward for positive
};

Vec3 shoulderOf(const Vec3 &head, int side)  // side -1 right, +1 left
{
    return head + Vec3(side * kShoulderHalfWidth, -kShoulderBelowHead, 0);
}

/// Two-bone IK: elbow and hand from the shoulder and the wanted hand centre;
/// the elbow bends towards `pole`. An unreachable target is pulled in, so the
/// returned hand centre (the truth) is always where the hand is drawn.
ArmPose solveArm(const Vec3 &shoulder, const Vec3 &handTarget, const Vec3 &pole, const Vec3 &palmNormalHint,
                 const Vec3 &handScale)
{
    ArmPose arm;
    arm.shoulder = shoulder;
    Vec3 reach = handTarget - shoulder;
    const double maxReach = kUpperArm + kForearmToHand - 0.5;
    const double minReach = std::fabs(kUpperArm - kForearmToHand) + 5;
    double dist = reach.norm();
    const Vec3 dir = dist > 1e-9 ? Vec3(reach / dist) : Vec3(-Vec3::UnitY());
    dist = std::clamp(dist, minReach, maxReach);
    const Vec3 handCentre = shoulder + dist * dir;
    const double along = (kUpperArm * kUpperArm - kForearmToHand * kForearmToHand + dist * dist) / (2 * dist);
    const double out = std::sqrt(std::max(0.0, kUpperArm * kUpperArm - along * along));
    Vec3 bend = pole - pole.dot(dir) * dir;
    if (bend.norm() < 1e-6) bend = Vec3::UnitZ() - Vec3::UnitZ().dot(dir) * dir;
    arm.elbow = shoulder + along * dir + out * bend.normalized();
    const Vec3 forearm = (handCentre - arm.elbow).normalized();
    arm.wrist = handCentre - kWristToHandCentre * forearm;
    arm.hand.centre = handCentre;
    Vec3 thickness = palmNormalHint - palmNormalHint.dot(forearm) * forearm;
    if (thickness.norm() < 1e-6) thickness = Vec3::UnitX() - Vec3::UnitX().dot(forearm) * forearm;
    thickness.normalize();
    arm.hand.axes.col(0) = forearm.cross(thickness);
    arm.hand.axes.col(1) = forearm;
    arm.hand.axes.col(2) = thickness;
    arm.hand.radii = Vec3(4.5, 5.0, 2.0).cwiseProduct(handScale);
    return arm;
}

PersonPose assemble(const Body &body, const Vec3 &rightTarget, const Vec3 &leftTarget,
                    const Vec3 &rightPalm = Vec3(0, 0, -1), const Vec3 &leftPalm = Vec3(0, 0, -1),
                    const Vec3 &rightScale = Vec3::Ones(), const Vec3 &leftScale = Vec3::Ones())
{
    PersonPose pose;
    const Vec3 &h = body.head;
    pose.head = h;
    pose.neckTop = h + Vec3(0, -8, 1.5);
    pose.neckBottom = h + Vec3(0, -kShoulderBelowHead + 2, 1.5);
    pose.torsoCentre = h + Vec3(0, -kShoulderBelowHead - pose.torsoHalf.y(), 1);
    // elbows bend down, outwards a little and backwards
    pose.right = solveArm(shoulderOf(h, -1), rightTarget, Vec3(-0.4, -1, 0.5), rightPalm, rightScale);
    pose.left = solveArm(shoulderOf(h, +1), leftTarget, Vec3(0.4, -1, 0.5), leftPalm, leftScale);
    for (int leg = 0; leg < 2; ++leg) {
        const int side = leg == 0 ? -1 : 1;
        pose.hip[leg] = h + Vec3(side * kHipHalfWidth, -kHipBelowHead, 1);
        if (body.seated) {
            pose.knee[leg] = pose.hip[leg] + Vec3(side * 2, 0, -42);
            pose.foot[leg] = Vec3(pose.knee[leg].x(), kFootY, pose.knee[leg].z());
        } else {
            const double swing = (leg == 0 ? 1 : -1) * body.legSwingRad;
            const double legLength = pose.hip[leg].y() - kFootY;
            const Vec3 down(0, -std::cos(swing), -std::sin(swing));
            pose.knee[leg] = pose.hip[leg] + 0.5 * legLength * down;
            pose.foot[leg] = pose.hip[leg] + legLength * down;
        }
    }
    return pose;
}

/// Hands resting in front of the belly, relative to the head centre.
Vec3 restRight(const Vec3 &head) { return head + Vec3(-14, -50, -22); }
Vec3 restLeft(const Vec3 &head) { return head + Vec3(15, -52, -20); }

const Vec3 kStandHead(0, kStandingHeadY, 200);

// Triangle of the strokes scenario, right hand, frontal plane Z = 165 cm.
const Vec3 kStrokeA(-20, 115, 165), kStrokeB(-35, 143, 165), kStrokeC(-50, 115, 165);
// The S-curve ends in front of the left shoulder.
const Vec3 kStrokeEnd(13, 135, 180);

/// The S-shaped stroke: the chord, plus one full sine period of sideways
/// offset in the frontal plane (amplitude 7 cm), so it is far from a line.
Vec3 sCurve(double s)
{
    const Vec3 chord = kStrokeEnd - kStrokeA;
    const Vec3 side = Vec3(-chord.y(), chord.x(), 0).normalized();
    const double m = minimumJerk(s);
    return kStrokeA + m * chord + 7.0 * std::sin(2 * M_PI * m) * side;
}

// Board targets of the pointing scenario (X, Y on the plane Z = -50) [cm].
const double kTargets[][2] = {{-120, 220}, {110, 230}, {0, 150}, {-150, 90}, {140, 80}};
constexpr double kPointRest = 0.6, kPointMove = 0.5, kPointHold = 1.1;
constexpr double kArmLength = 57;  // shoulder -> hand centre of a straight pointing arm

Vec3 slerp(const Vec3 &a, const Vec3 &b, double s)
{
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(a, b);
    return Eigen::Quaterniond::Identity().slerp(s, q) * a;
}

}  // namespace

Scenario::Scenario(const std::string &name, std::uint64_t seed) : name_(name)
{
    const auto &names = scenarioNames();
    if (std::find(names.begin(), names.end(), name) == names.end())
        throw std::invalid_argument("unknown scenario '" + name + "'");
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 11);
    std::uniform_real_distribution<double> phase(0, 2 * M_PI);
    for (double &p : jitterPhase_) p = phase(rng);

    if (name == "still") layout_.naturalSeconds = 6;
    else if (name == "typing") {
        layout_.naturalSeconds = 6;
        layout_.deskCentre = Vec3(0, 70.5, 142);
        layout_.deskHalf = Vec3(65, 1.5, 32);
        layout_.personZ = 190;
        layout_.cabinetCentre = Vec3(55, 90, 235);
        layout_.doorCentre = Vec3(-105, 100, 190);
    } else if (name == "strokes")
        layout_.naturalSeconds = kStrokeHold + 3 * kStrokeTime + 3 * kStrokePause + kSCurveTime + 0.4;
    else if (name == "waving") layout_.naturalSeconds = 4;
    else if (name == "walking") {
        layout_.naturalSeconds = 8;
        layout_.personZ = 260;
        layout_.cabinetCentre = Vec3(60, 90, 350);  // out of the walking path
        layout_.doorCentre = Vec3(-170, 100, 260);
    }
    else if (name == "crossing") layout_.naturalSeconds = 8;
    else if (name == "pointing")
        layout_.naturalSeconds = kPointRest + std::size(kTargets) * (kPointMove + kPointHold);
}

PersonPose Scenario::poseAt(double t) const
{
    const auto wobble = [&](int k, double hz) { return std::sin(2 * M_PI * hz * t + jitterPhase_[k]); };
    Body body;
    body.head = kStandHead;
    if (name_ == "still") {
        body.head.y() += 0.4 * wobble(0, 0.25);  // breathing, 4 s period
        return assemble(body, restRight(kStandHead), restLeft(kStandHead));
    }
    if (name_ == "typing") {
        body.seated = true;
        body.head = Vec3(0, kSeatedHeadY + 0.3 * wobble(0, 0.25), 190);
        // hands flat on the desk (top Y = 72), palms down; shape agitation:
        // radii oscillate by 25% at 4-5.5 Hz, sub-cm jitter of the centres
        const Vec3 rightHand = Vec3(-15 + 0.4 * wobble(1, 4.7), 72 + 2.3 + 0.3 * wobble(2, 5.3), 150 + 0.4 * wobble(3, 4.1));
        const Vec3 leftHand = Vec3(16 + 0.4 * wobble(4, 5.1), 72 + 2.3 + 0.3 * wobble(5, 4.4), 151 + 0.4 * wobble(6, 5.7));
        const Vec3 rightScale(1 + 0.25 * wobble(7, 4.5), 1 + 0.2 * wobble(8, 5.5), 1);
        const Vec3 leftScale(1 + 0.25 * wobble(9, 4.0), 1 + 0.2 * wobble(10, 5.0), 1);
        return assemble(body, rightHand, leftHand, Vec3::UnitY(), Vec3::UnitY(), rightScale, leftScale);
    }
    if (name_ == "strokes") {
        const double t1 = kStrokeHold, t2 = t1 + kStrokeTime, t3 = t2 + kStrokePause, t4 = t3 + kStrokeTime,
                     t5 = t4 + kStrokePause, t6 = t5 + kStrokeTime, t7 = t6 + kStrokePause, t8 = t7 + kSCurveTime;
        Vec3 hand;
        if (t < t7)
            hand = keyframes({{t1, kStrokeA}, {t2, kStrokeB}, {t3, kStrokeB}, {t4, kStrokeC}, {t5, kStrokeC},
                              {t6, kStrokeA}, {t7, kStrokeA}}, t);
        else
            hand = sCurve((t - t7) / (t8 - t7));
        return assemble(body, hand, restLeft(kStandHead));
    }
    if (name_ == "waving") {
        // hand raised beside the head, swinging along X at 2 Hz, palm to the camera
        const Vec3 centre = shoulderOf(kStandHead, -1) + Vec3(-22, 32, -12);
        const Vec3 hand = centre + Vec3(12 * std::sin(2 * M_PI * 2.0 * t), 0, 0);
        return assemble(body, hand, restLeft(kStandHead));
    }
    if (name_ == "walking") {
        // a figure-of-eight path in the room, facing the camera; 1 step/s
        const double px = 80 * std::sin(2 * M_PI * t / 8.0), pz = 260 + 50 * std::sin(4 * M_PI * t / 8.0);
        const double step = 2 * M_PI * 1.0 * t;
        body.head = Vec3(px, kStandingHeadY + 1.5 * std::fabs(std::cos(step)), pz);
        body.legSwingRad = 0.35 * std::sin(step);
        const double armSwing = 0.4 * std::sin(step);  // arms opposite to the legs
        const auto hanging = [&](int side, double swing) -> Vec3 {
            return shoulderOf(body.head, side) + 56 * Vec3(side * 0.12, -std::cos(swing), -std::sin(swing));
        };
        return assemble(body, hanging(-1, -armSwing), hanging(+1, armSwing), Vec3::UnitX(), Vec3::UnitX());
    }
    if (name_ == "crossing") {
        // hands cross in front of the body and pass in front of the face (4 s cycle)
        const double c = std::fmod(t, 4.0);
        const Vec3 r0 = restRight(kStandHead), l0 = restLeft(kStandHead);
        const Vec3 right = keyframes({{0.0, r0}, {0.8, Vec3(0, 160, 168)}, {1.6, Vec3(22, 125, 172)},
                                      {2.4, Vec3(0, 160, 168)}, {3.2, r0}}, c);
        const Vec3 left = keyframes({{1.0, l0}, {1.8, Vec3(-22, 128, 176)}, {2.6, Vec3(2, 158, 178)}, {3.4, l0}}, c);
        return assemble(body, right, left);
    }
    // pointing: the straight right arm turns from target to target
    const Vec3 shoulder = shoulderOf(kStandHead, -1);
    const Vec3 restDir = (restRight(kStandHead) - shoulder).normalized();
    Vec3 dir = restDir;
    std::optional<Vec3> target;
    double t0 = kPointRest;
    for (size_t i = 0; i < std::size(kTargets); ++i) {
        const Vec3 from = i == 0 ? restDir : (Vec3(kTargets[i - 1][0], kTargets[i - 1][1], kBoardZ) - shoulder).normalized();
        const Vec3 goal(kTargets[i][0], kTargets[i][1], kBoardZ);
        const Vec3 to = (goal - shoulder).normalized();
        if (t < t0) break;
        if (t < t0 + kPointMove) {
            dir = slerp(from, to, minimumJerk((t - t0) / kPointMove));
            target.reset();
            break;
        }
        dir = to;
        target = goal;
        t0 += kPointMove + kPointHold;
    }
    // the arm straightens from the rest pose during the first move, then stays straight
    const double restLength = (restRight(kStandHead) - shoulder).norm();
    const double length = restLength + (kArmLength - restLength) * minimumJerk((t - kPointRest) / kPointMove);
    const Vec3 hand = shoulder + length * dir;
    PersonPose pose = assemble(body, hand, restLeft(kStandHead));
    pose.pointingTarget = target;
    return pose;
}

std::vector<MotionTruth> Scenario::motions() const
{
    std::vector<MotionTruth> list;
    if (name_ != "strokes") return list;
    const double t1 = kStrokeHold, t2 = t1 + kStrokeTime, t3 = t2 + kStrokePause, t4 = t3 + kStrokeTime,
                 t5 = t4 + kStrokePause, t6 = t5 + kStrokeTime, t7 = t6 + kStrokePause, t8 = t7 + kSCurveTime;
    const auto add = [&](double a, double b, const Vec3 &p, const Vec3 &q, bool linear) {
        list.push_back({"right_hand", 1000 * a, 1000 * b, p, q, linear});
    };
    add(t1, t2, kStrokeA, kStrokeB, true);
    add(t3, t4, kStrokeB, kStrokeC, true);
    add(t5, t6, kStrokeC, kStrokeA, true);
    add(t7, t8, kStrokeA, kStrokeEnd, false);
    return list;
}

PersonPose Scenario::passerByAt(double t)
{
    // walks along +X at 60 cm/s across the back of the room, wrapping at the walls
    const double x = std::fmod(-150 + 60 * t + 230, 460.0) - 230;
    const double step = 2 * M_PI * 0.9 * t;
    Body body;
    body.head = Vec3(x, 158 + 1.5 * std::fabs(std::cos(step)), 390);
    body.legSwingRad = 0.35 * std::sin(step);
    const double armSwing = 0.35 * std::sin(step);
    const auto hanging = [&](int side, double swing) -> Vec3 {
        return shoulderOf(body.head, side) + 56 * Vec3(side * 0.12, -std::cos(swing), -std::sin(swing));
    };
    return assemble(body, hanging(-1, -armSwing), hanging(+1, armSwing), Vec3::UnitX(), Vec3::UnitX());
}

}  // namespace hot::scene::detail
