// person.h - the articulated person of the synthetic scenes and the scripted scenarios that move it.
#ifndef HOT_SCENE_PERSON_H
#define HOT_SCENE_PERSON_H

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "raycast.h"

namespace hot::scene::detail {

/// A hand: an ellipsoid, long axis (y) along the forearm, thickness along z.
struct HandPose {
    Vec3 centre = Vec3::Zero();
    Mat3 axes = Mat3::Identity();
    Vec3 radii = Vec3(4.5, 5.0, 2.0);  ///< half width, half length, half thickness [cm] (9 x 10 x 4 cm hand)
};

struct ArmPose {
    Vec3 shoulder = Vec3::Zero(), elbow = Vec3::Zero(), wrist = Vec3::Zero();
    HandPose hand;
};

/// Every joint of the person at one instant, world frame [cm].
struct PersonPose {
    Vec3 head = Vec3::Zero();          ///< head ellipsoid centre (the truth "head")
    Vec3 neckTop = Vec3::Zero(), neckBottom = Vec3::Zero();
    Vec3 torsoCentre = Vec3::Zero();
    Vec3 torsoHalf = Vec3(16, 25, 10);
    ArmPose right, left;
    Vec3 hip[2], knee[2], foot[2];     ///< [0] right leg, [1] left leg
    std::optional<Vec3> pointingTarget;
};

/// Where a scenario puts the desk and how long it runs by itself.
struct ScenarioLayout {
    double naturalSeconds = 6;
    Vec3 deskCentre = Vec3(150, 70.5, 330);  ///< top slab centre; the slab is 1.5 cm half thick
    Vec3 deskHalf = Vec3(60, 1.5, 30);
    double personZ = 200;                    ///< mean depth of the person
    Vec3 cabinetCentre = Vec3(55, 90, 245);  ///< skinFurniture: cabinet close behind the person
    Vec3 doorCentre = Vec3(-105, 100, 200);  ///< skinFurniture: door panel at the person's depth
};

/// The board the `pointing` person points at (CONTRACTS.md section 5): plane
/// Z = -50 cm, 400 x 300 cm, centred at X = 0, Y = 150 cm.
constexpr double kBoardZ = -50.0;

/// A named script: the person's pose as a function of time. Deterministic
/// for a given seed (jitter phases are drawn once, in the constructor).
class Scenario {
public:
    /// Throws std::invalid_argument for an unknown name.
    Scenario(const std::string &name, std::uint64_t seed);

    const std::string &name() const { return name_; }
    const ScenarioLayout &layout() const { return layout_; }
    PersonPose poseAt(double tSec) const;
    /// The scripted movements (strokes only), times in ms.
    std::vector<MotionTruth> motions() const;

    /// The background walker of `secondPerson` (walks along X at Z = 390).
    static PersonPose passerByAt(double tSec);

private:
    std::string name_;
    ScenarioLayout layout_;
    double jitterPhase_[12] = {};
};

}  // namespace hot::scene::detail

#endif  // HOT_SCENE_PERSON_H
