/// @file module.cpp - hmLib's trackLib module: object defaults and constrained locate/track (being written).
#include <hmlib/hlModule.h>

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
    }
}
