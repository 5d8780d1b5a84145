/// @file module.cpp - hmLib's trackLib module: the seed's constrained localisation and tracking of head and hands, registered with trackLib.
//
// Built on trackLib's standard routines: tlLocateStdObject finds the nearest
// qualifying blob, and the model's rules (sections 5.5.2, 5.5.3) accept or
// reject it; a rejected candidate is searched past by narrowing the
// disparity range to what lies behind it (module_locate.cpp). Tracking runs
// tlTrackStdObject and turns a result that breaks a rule into a miss
// (occluded, then lost; module_track_head.cpp, module_track_hand.cpp).
#include "module_rules.h"

#include <tracklib/tlModule.h>
#include <tracklib/tlTrack.h>

#include <memory>
#include <utility>

using namespace hlmodule;

void hlModuleObjectDefaults(const hlModuleParams *params, tlObjectType type, tlObject *object)
{
    const hlModuleParams defaults;
    const hlModuleParams &p = params ? *params : defaults;
    if (!object)
        return;
    if (type == TL_HL_HEAD) {
        object->widthCm = p.headWidthCm;
        object->heightCm = p.headHeightCm;
        object->erodeCoeff = p.headErodeCoeff;
        object->dilateCoeff = p.headDilateCoeff;
        object->locateThreshold = p.locateHeadFillPct;
        object->locateDispTolerance = p.locateHeadDispPx;
        object->locateSurfaceBandPx = p.headLocateSurfaceBandPx;
        object->trackThreshold = p.trackHeadFillPct;
        object->trackDispRange = p.trackHeadDispPx;
        object->trackWinExtraCm = p.headTrackWinXCm;
    } else if (type == TL_HL_R_HAND || type == TL_HL_L_HAND) {
        object->widthCm = p.handWidthCm;
        object->heightCm = p.handHeightCm;
        object->erodeCoeff = p.handErodeCoeff;
        object->dilateCoeff = p.handDilateCoeff;
        object->locateThreshold = p.locateHandFillPct;
        object->locateDispTolerance = p.locateHandDispPx;
        object->trackThreshold = p.trackHandFillPct;
        object->trackDispRange = p.trackHandDispPx;
        object->trackWinExtraCm = p.handTrackWinXCm;
        object->locateMinSidePx = p.handLocateMinSidePx;
    }
}

hlModule::hlModule(tlTracker *tracker, const hlModuleParams &params)
    : tracker_(tracker), state_(std::make_unique<State>())
{
    state_->params = params;
    status_ = tlRegisterModule(tracker, TL_HL_HEAD, locateHead, trackHead, state_.get());
    if (status_ == TL_SUCCESS)
        status_ = tlRegisterModule(tracker, TL_HL_R_HAND, locateHand, trackHand, state_.get());
    if (status_ == TL_SUCCESS)
        status_ = tlRegisterModule(tracker, TL_HL_L_HAND, locateHand, trackHand, state_.get());
}

hlModule::~hlModule()
{
    if (!tracker_)
        return;
    if (state_->trace)
        tlTrackerSetTrace(tracker_, nullptr, nullptr);
    tlUnregisterModule(tracker_, TL_HL_HEAD);
    tlUnregisterModule(tracker_, TL_HL_R_HAND);
    tlUnregisterModule(tracker_, TL_HL_L_HAND);
}

const hlModuleParams &hlModule::params() const
{
    return state_->params;
}

void hlModule::setTrace(Trace trace)
{
    state_->trace = std::move(trace);
    // trackLib's own tracking steps join the trace, indented under the
    // hand or head decision they precede.
    auto forward = [](void *user, const char *line) { traceLine(*static_cast<State *>(user), "    trackLib %s", line); };
    if (tracker_)
        tlTrackerSetTrace(tracker_, state_->trace ? +forward : nullptr, state_.get());
}
