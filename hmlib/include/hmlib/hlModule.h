/// @file hlModule.h - hmLib's module for trackLib: constrained locate/track of the head and hands.
#ifndef HMLIB_HLMODULE_H
#define HMLIB_HLMODULE_H

#include <tracklib/tlCommon.h>

#include <memory>

/// The seed's tlModule_hmLib.h constants (sections 5.5.2 and 5.5.3) as
/// defaults; sizes in cm, disparities in px, fills in %.
struct hlModuleParams {
    // human model dimensions
    double headWidthCm = 15.0;  ///< TL_HEAD_WIDTH
    double headHeightCm = 20.0; ///< TL_HEAD_HEIGHT
    double torsoWidthCm = 30.0; ///< TL_TORSO_WIDTH
    double torsoHeightCm = 60.0;///< TL_TORSO_HEIGHT
    /// Head-to-hand reach. The seed's TL_ARM_LENGTH was 180, a full arm
    /// span; a hand is at most an arm (about 90 cm from the head centre
    /// counting the neck and shoulder) away.
    double armLengthCm = 90.0;
    /// The seed's TL_HAND_WIDTH/HEIGHT were 3, too small for an open hand
    /// at 1 m (8-10 cm): this is the blob searched for, a palm's core.
    double handWidthCm = 7.0;
    double handHeightCm = 7.0;

    // tracking window margins around the object (TL_*_TRACKWIN_X/Y)
    double headTrackWinXCm = 15.0, headTrackWinYCm = 10.0;
    double handTrackWinXCm = 20.0, handTrackWinYCm = 20.0;

    // morphology (TL_*_ER_COEFF, TL_*_DIL_COEFF) [px]
    int headErodeCoeff = 2, headDilateCoeff = 6;
    int handErodeCoeff = 2, handDilateCoeff = 4;

    // localisation (TL_HL_LOCATE_*). The seed's TL_HL_LOCATE_HEAD_HEIGHT was
    // 150 image rows from the top; in the world frame: a head is at least
    // this high above the floor (a seated adult's head is at 115-130 cm).
    double headMinHeightCm = 100.0;
    double locateHeadDispPx = 4.0, locateHeadFillPct = 90.0;
    double locateTorsoDispPx = 4.0, locateTorsoFillPct = 70.0;
    double locateHandDispPx = 4.0, locateHandFillPct = 95.0;
    /// Head size ratio bounds: blob height / width in the image.
    double headMinRatio = 0.8, headMaxRatio = 2.0;

    // tracking (TL_HL_TRACK_*)
    double trackHeadDispPx = 2.0, trackHeadFillPct = 50.0;
    double trackHandDispPx = 2.0, trackHandFillPct = 30.0;
    /// The head's apparent area cannot change by more than this between frames [%].
    double headMaxShapeChangePct = 50.0;
    /// Two objects closer than this are one: the later one is occluded [cm].
    double minSeparationCm = 10.0;
};

/// Fills `object` with the module's size, filters and thresholds for `type`
/// (TL_HL_HEAD, TL_HL_R_HAND, TL_HL_L_HAND; other types are left alone).
/// `params` NULL: the defaults.
void hlModuleObjectDefaults(const hlModuleParams *params, tlObjectType type, tlObject *object);

/// The module registered with one tracker for TL_HL_HEAD, TL_HL_R_HAND and
/// TL_HL_L_HAND while it lives (RAII: the destructor restores the standard
/// routines). Its locate/track expect the hlHuman as objectParam (what
/// hlTrackLibBackend passes). `tracker` is not owned and must outlive it.
class hlModule {
public:
    explicit hlModule(tlTracker *tracker, const hlModuleParams &params = {});
    ~hlModule();
    hlModule(const hlModule &) = delete;
    hlModule &operator=(const hlModule &) = delete;

    /// 0 when registered, else the negative tlError of tlRegisterModule.
    int status() const { return status_; }
    const hlModuleParams &params() const;

    struct State; ///< scratch masks and counters (module.cpp)

private:
    tlTracker *tracker_;
    std::unique_ptr<State> state_;
    int status_ = 0;
};

#endif // HMLIB_HLMODULE_H
