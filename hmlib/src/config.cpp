/// @file config.cpp - hmLib parameters from YAML (cv::FileStorage), every member by its own name.
#include <hmlib/hlConfig.h>

#include <opencv2/core.hpp>

#include <fstream>
#include <iterator>
#include <map>
#include <variant>

namespace {

using Field = std::variant<double *, int *, bool *>; // bools are written 0, 1, true or false
using Section = std::map<std::string, Field>;

// The table of every overridable member; written out by hand because C++
// has no reflection, and kept beside the structs' order so a new member is
// easy to add.
std::map<std::string, Section> fields(hlParams &p, hlModuleParams &m)
{
    return {
        {"timer",
         {{"sampleMs", &p.timer.sampleMs},
          {"samplesPerShort", &p.timer.samplesPerShort},
          {"shortsPerMedium", &p.timer.shortsPerMedium},
          {"mediumsKept", &p.timer.mediumsKept}}},
        {"motion",
         {{"startSpeedCmPerS", &p.motion.startSpeedCmPerS},
          {"endSpeedCmPerS", &p.motion.endSpeedCmPerS},
          {"minStartMs", &p.motion.minStartMs},
          {"startLeadMs", &p.motion.startLeadMs},
          {"startAtSpeedMinimum", &p.motion.startAtSpeedMinimum},
          {"minPauseMs", &p.motion.minPauseMs},
          {"stillExtentCm", &p.motion.stillExtentCm},
          {"maxOffAngleDeg", &p.motion.maxOffAngleDeg},
          {"maxOffCount", &p.motion.maxOffCount},
          {"minIteration", &p.motion.minIteration},
          {"localBaselineCm", &p.motion.localBaselineCm},
          {"minProjectedCm", &p.motion.minProjectedCm},
          {"minCheckedProjectionCm", &p.motion.minCheckedProjectionCm},
          {"depthWeight", &p.motion.depthWeight},
          {"maxBendCm", &p.motion.maxBendCm},
          {"minBendPoints", &p.motion.minBendPoints},
          {"axyP", &p.motion.axyP}, {"axzP", &p.motion.axzP}, {"ayzP", &p.motion.ayzP},
          {"axyQ", &p.motion.axyQ}, {"axzQ", &p.motion.axzQ}, {"ayzQ", &p.motion.ayzQ},
          {"axyR", &p.motion.axyR}, {"axzR", &p.motion.axzR}, {"ayzR", &p.motion.ayzR},
          {"reversalCm", &p.motion.reversalCm},
          {"reversalCos", &p.motion.reversalCos},
          {"minPeriodicLegs", &p.motion.minPeriodicLegs},
          {"maxLegRatio", &p.motion.maxLegRatio},
          {"historyLength", &p.motion.historyLength}}},
        {"object",
         {{"positionDamp", &p.object.positionDamp},
          {"velocityDamp", &p.object.velocityDamp},
          {"agitationDamp", &p.object.agitationDamp},
          {"maxVelocityGapMs", &p.object.maxVelocityGapMs},
          {"lossHoldMs", &p.object.lossHoldMs},
          {"lossHoldCm", &p.object.lossHoldCm}}},
        {"pose",
         {{"coordDamp", &p.pose.coordDamp},
          {"headingDamp", &p.pose.headingDamp},
          {"angleDamp", &p.pose.angleDamp},
          {"radiusDamp", &p.pose.radiusDamp},
          {"minHandSpanCm", &p.pose.minHandSpanCm},
          {"maxArmGapMs", &p.pose.maxArmGapMs}}},
        {"activity",
         {{"agitationFloorPct", &p.activity.agitationFloorPct},
          {"agitationFullPct", &p.activity.agitationFullPct},
          {"handMotionFloorCmPerS", &p.activity.handMotionFloorCmPerS},
          {"handMotionFullCmPerS", &p.activity.handMotionFullCmPerS},
          {"bodyMotionFloorCmPerS", &p.activity.bodyMotionFloorCmPerS},
          {"bodyMotionFullCmPerS", &p.activity.bodyMotionFullCmPerS},
          {"activeThreshold", &p.activity.activeThreshold}}},
        {"human",
         {{"locateHeadDelayMs", &p.locateHeadDelayMs}, {"locateHandDelayMs", &p.locateHandDelayMs},
          {"handMemoryMs", &p.handMemoryMs}, {"handPredictMs", &p.handPredictMs},
          {"handContinuityCm", &p.handContinuityCm}, {"handSideMarginCm", &p.handSideMarginCm},
          {"handLoneMemoryMs", &p.handLoneMemoryMs}, {"handHiddenBehindCm", &p.handHiddenBehindCm},
          {"handHiddenBeforeFaceCm", &p.handHiddenBeforeFaceCm},
          {"handHiddenContinuityCm", &p.handHiddenContinuityCm}, {"handReclaimCm", &p.handReclaimCm}}},
        {"module",
         {{"headWidthCm", &m.headWidthCm}, {"headHeightCm", &m.headHeightCm},
          {"torsoWidthCm", &m.torsoWidthCm}, {"torsoHeightCm", &m.torsoHeightCm},
          {"armLengthCm", &m.armLengthCm}, {"handWidthCm", &m.handWidthCm},
          {"handHeightCm", &m.handHeightCm},
          {"headCentreAboveFaceCm", &m.headCentreAboveFaceCm},
          {"headCentreBehindFaceCm", &m.headCentreBehindFaceCm},
          {"farDepthNoisePx", &m.farDepthNoisePx}, {"farDepthMoveCm", &m.farDepthMoveCm},
          {"farDepthHeadMoveCm", &m.farDepthHeadMoveCm},
          {"farDepthFromCm", &m.farDepthFromCm}, {"farDepthGateCm", &m.farDepthGateCm},
          {"farDepthMaxGapMs", &m.farDepthMaxGapMs},
          {"handCentreBehindSurfaceCm", &m.handCentreBehindSurfaceCm},
          {"headFarBeyondCm", &m.headFarBeyondCm}, {"headFarNearerBeyondCm", &m.headFarNearerBeyondCm},
          {"headFarBlockPx", &m.headFarBlockPx},
          {"headFarMinShiftPx", &m.headFarMinShiftPx}, {"headFarMaxShiftPx", &m.headFarMaxShiftPx},
          {"headFarPlaceBandPx", &m.headFarPlaceBandPx}, {"headFarJumpBandPx", &m.headFarJumpBandPx},
          {"headFarPlaceFallback", &m.headFarPlaceFallback}, {"headCoveredReportOk", &m.headCoveredReportOk},
          {"headFarFallbackBehindPx", &m.headFarFallbackBehindPx},
          {"headFarFallbackAgreed", &m.headFarFallbackAgreed},
          {"headFarMissPlaceFrames", &m.headFarMissPlaceFrames}, {"headFarMissBandPx", &m.headFarMissBandPx},
          {"headFarPlaceDepth", &m.headFarPlaceDepth},
          {"headFarSkinRowsRatio", &m.headFarSkinRowsRatio}, {"headFarSkinRowsAboveCm", &m.headFarSkinRowsAboveCm},
          {"headFarPlaceFillPct", &m.headFarPlaceFillPct},
          {"headTrackWinXCm", &m.headTrackWinXCm}, {"headTrackWinYCm", &m.headTrackWinYCm},
          {"handTrackWinXCm", &m.handTrackWinXCm}, {"handTrackWinYCm", &m.handTrackWinYCm},
          {"headErodeCoeff", &m.headErodeCoeff}, {"headDilateCoeff", &m.headDilateCoeff},
          {"handErodeCoeff", &m.handErodeCoeff}, {"handDilateCoeff", &m.handDilateCoeff},
          {"headMinHeightCm", &m.headMinHeightCm},
          {"locateHeadDispPx", &m.locateHeadDispPx}, {"locateHeadFillPct", &m.locateHeadFillPct},
          {"headLocateSurfaceBandPx", &m.headLocateSurfaceBandPx},
          {"locateTorsoDispPx", &m.locateTorsoDispPx}, {"locateTorsoFillPct", &m.locateTorsoFillPct},
          {"locateHandDispPx", &m.locateHandDispPx}, {"handLocateMinSidePx", &m.handLocateMinSidePx}, {"locateHandFillPct", &m.locateHandFillPct},
          {"headMinRatio", &m.headMinRatio}, {"headMaxRatio", &m.headMaxRatio}, {"headShapeDepthCm", &m.headShapeDepthCm},
          {"headShapeMinDispPx", &m.headShapeMinDispPx}, {"extentGapPx", &m.extentGapPx},
          {"trackHeadDispPx", &m.trackHeadDispPx}, {"trackHeadFillPct", &m.trackHeadFillPct},
          {"trackHandDispPx", &m.trackHandDispPx}, {"trackHandFillPct", &m.trackHandFillPct},
          {"headMaxShapeChangePct", &m.headMaxShapeChangePct}, {"headRegrowWhole", &m.headRegrowWhole},
          {"headRegrowBoxShare", &m.headRegrowBoxShare},
          {"minSeparationCm", &m.minSeparationCm}, {"handJumpOntoOtherCm", &m.handJumpOntoOtherCm},
          {"handLocateBesideMeasuredOnly", &m.handLocateBesideMeasuredOnly}, {"handLocateEndOffOther", &m.handLocateEndOffOther},
          {"handOnOtherCrossedCm", &m.handOnOtherCrossedCm}, {"handBlobAtFarEndCm", &m.handBlobAtFarEndCm},
          {"handArmLeadCm", &m.handArmLeadCm},
          {"headMaxDistanceCm", &m.headMaxDistanceCm}, {"headRecheckMs", &m.headRecheckMs}, {"headRecheckGraceDispPx", &m.headRecheckGraceDispPx},
          {"torsoSearchDispPx", &m.torsoSearchDispPx}, {"torsoMinValidPct", &m.torsoMinValidPct},
          {"handBlockPx", &m.handBlockPx}, {"handBehindBlobMaxPx", &m.handBehindBlobMaxPx},
          {"handBehindBlobAfterMiss", &m.handBehindBlobAfterMiss}, {"handNearPercentile", &m.handNearPercentile},
          {"handRegionCostCap", &m.handRegionCostCap}, {"handRegionMaxGapPx", &m.handRegionMaxGapPx},
          {"handFarRegionSidePx", &m.handFarRegionSidePx}, {"handFarRegionMaxGapPx", &m.handFarRegionMaxGapPx},
          {"handFarRegionWeight", &m.handFarRegionWeight}, {"handFarRegionBehindPx", &m.handFarRegionBehindPx},
          {"handFarBeyondCm", &m.handFarBeyondCm},
          {"handEndTilePx", &m.handEndTilePx}, {"handEndTileMinPx", &m.handEndTileMinPx},
          {"handEndTileMaxGapPx", &m.handEndTileMaxGapPx},
          {"handDepthBandCm", &m.handDepthBandCm}, {"handDepthBandMinSidePx", &m.handDepthBandMinSidePx},
          {"handDepthBandMaxGapPx", &m.handDepthBandMaxGapPx}, {"handDepthBandWeight", &m.handDepthBandWeight},
          {"handDepthBehindPx", &m.handDepthBehindPx}, {"handDepthFrontPx", &m.handDepthFrontPx},
          {"torsoMaxSkinPct", &m.torsoMaxSkinPct},
          {"forearmMinExtentCm", &m.forearmMinExtentCm}, {"forearmMinSpanCm", &m.forearmMinSpanCm}, {"forearmSpanMinAreaCm2", &m.forearmSpanMinAreaCm2}, {"handEndBandCm", &m.handEndBandCm},
          {"handEndFarBandCm", &m.handEndFarBandCm}, {"handEndArmDepthCm", &m.handEndArmDepthCm},
          {"handEndNearArmDepthCm", &m.handEndNearArmDepthCm},
          {"forearmMinAreaCm2", &m.forearmMinAreaCm2}, {"handEndShortBandCm", &m.handEndShortBandCm},
          {"handEndMaxWidthCm", &m.handEndMaxWidthCm}, {"handFaceGapPx", &m.handFaceGapPx},
          {"handEndBeforeFaceMaxWidthCm", &m.handEndBeforeFaceMaxWidthCm},
          {"handEndRaisedBandCm", &m.handEndRaisedBandCm}, {"handEndRaisedMinSpanCm", &m.handEndRaisedMinSpanCm},
          {"handEndRaisedMaxOffCm", &m.handEndRaisedMaxOffCm},
          {"handMaxSpeedCmS", &m.handMaxSpeedCmS}, {"handMaxSpeedAfterMiss", &m.handMaxSpeedAfterMiss},
          {"handSpeedDepthSlackPx", &m.handSpeedDepthSlackPx},
          {"handRetrackWinCm", &m.handRetrackWinCm},
          {"shoulderOffsetXCm", &m.shoulderOffsetXCm},
          {"shoulderBelowHeadCm", &m.shoulderBelowHeadCm},
          {"handSkinFromFace", &m.handSkinFromFace}, {"handSkinMaxShift", &m.handSkinMaxShift},
          {"handSkinMaxShiftNg", &m.handSkinMaxShiftNg}, {"handSkinMaxShiftDown", &m.handSkinMaxShiftDown},
          {"handSkinFaceMaxCm", &m.handSkinFaceMaxCm}, {"handSkinCutPct", &m.handSkinCutPct},
          {"handSkinCutWindowCm", &m.handSkinCutWindowCm}, {"handSkinCutDepthCm", &m.handSkinCutDepthCm},
          {"handFaceColourMinPct", &m.handFaceColourMinPct},
          {"handFaceColourRadius", &m.handFaceColourRadius},
          {"handLocateArmEnd", &m.handLocateArmEnd},
          {"handArmEndMaxApartCm", &m.handArmEndMaxApartCm},
          {"furnitureMinAreaCm2", &m.furnitureMinAreaCm2}, {"furnitureMinSideCm", &m.furnitureMinSideCm},
          {"furnitureMemoryMs", &m.furnitureMemoryMs}, {"furnitureSkinGapPx", &m.furnitureSkinGapPx},
          {"handPastFaceMinGapPx", &m.handPastFaceMinGapPx}, {"handBesideFace", &m.handBesideFace},
          {"handShapeFromSkin", &m.handShapeFromSkin}, {"handShapeOutlinePx", &m.handShapeOutlinePx},
          {"handShapeMaxGapMs", &m.handShapeMaxGapMs},
          {"handPastFaceSkinMaxGapPx", &m.handPastFaceSkinMaxGapPx},
          {"handNeckCm", &m.handNeckCm}, {"handNeckFrontPx", &m.handNeckFrontPx},
          {"handNeckMaxSidePx", &m.handNeckMaxSidePx},
          {"handFarMinBelowHeadCm", &m.handFarMinBelowHeadCm},
          {"handMaxExtentCm", &m.handMaxExtentCm}, {"handExtentDispPx", &m.handExtentDispPx},
          {"headOcclusionHoldMs", &m.headOcclusionHoldMs}, {"trackCoveredHeadFillPct", &m.trackCoveredHeadFillPct},
          {"headCoveredWinCm", &m.headCoveredWinCm}, {"headCoveredMaxJumpCm", &m.headCoveredMaxJumpCm},
          {"headMissedMaxJumpCm", &m.headMissedMaxJumpCm}, {"headCoverBelowCm", &m.headCoverBelowCm},
          {"headCoverSkinPct", &m.headCoverSkinPct}, {"headCoverNearerPx", &m.headCoverNearerPx},
          {"headCoverSkinMaxCm", &m.headCoverSkinMaxCm},
          {"handOverFaceWinCm", &m.handOverFaceWinCm},
          {"handOverFaceMinGapPx", &m.handOverFaceMinGapPx}, {"handCrossedCm", &m.handCrossedCm}}},
    };
}

} // namespace

bool hlParamsLoad(const std::string &path, hlParams *params, hlModuleParams *moduleParams,
                  std::string *error)
{
    auto fail = [error](const std::string &message) {
        if (error)
            *error = message;
        return false;
    };
    // Work on copies: a file with an error changes nothing.
    hlParams newParams = params ? *params : hlParams{};
    hlModuleParams newModule = moduleParams ? *moduleParams : hlModuleParams{};
    const auto table = fields(newParams, newModule);
    try {
        // Read the text ourselves: OpenCV logs when it cannot open a file, and
        // hand-written files often lack its "%YAML:1.0" first line.
        std::ifstream in(path, std::ios::binary);
        if (!in)
            return fail(path + ": cannot open");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.rfind("%YAML", 0) != 0)
            text = "%YAML:1.0\n" + text;
        cv::FileStorage file(text, cv::FileStorage::READ | cv::FileStorage::MEMORY |
                                       cv::FileStorage::FORMAT_YAML);
        if (!file.isOpened())
            return fail(path + ": not a YAML file");
        const cv::FileNode root = file.root();
        for (auto sectionNode = root.begin(); sectionNode != root.end(); ++sectionNode) {
            const std::string sectionName = (*sectionNode).name();
            const auto section = table.find(sectionName);
            // One file configures every layer: trackLib's sections (stereo,
            // skin, ...) and the app's are theirs to check.
            if (section == table.end())
                continue;
            for (auto node = (*sectionNode).begin(); node != (*sectionNode).end(); ++node) {
                const std::string key = (*node).name();
                const auto field = section->second.find(key);
                if (field == section->second.end())
                    return fail(path + ": unknown key '" + sectionName + "." + key + "'");
                // A flag reads 0 or 1, or YAML's true or false (a string to
                // OpenCV's reader).
                if (bool *const *flag = std::get_if<bool *>(&field->second); flag && (*node).isString()) {
                    const std::string word = static_cast<std::string>(*node);
                    if (word != "true" && word != "false")
                        return fail(path + ": '" + sectionName + "." + key + "' must be true, false, 0 or 1");
                    **flag = word == "true";
                    continue;
                }
                if (!(*node).isReal() && !(*node).isInt())
                    return fail(path + ": '" + sectionName + "." + key + "' is not a number");
                if (double *const *target = std::get_if<double *>(&field->second))
                    **target = static_cast<double>(*node);
                else if (!(*node).isInt())
                    return fail(path + ": '" + sectionName + "." + key + "' must be an integer");
                else if (bool *const *flag = std::get_if<bool *>(&field->second)) {
                    const int value = static_cast<int>(*node);
                    if (value != 0 && value != 1)
                        return fail(path + ": '" + sectionName + "." + key + "' must be 0 or 1");
                    **flag = value == 1;
                } else
                    *std::get<int *>(field->second) = static_cast<int>(*node);
            }
        }
    } catch (const cv::Exception &exception) {
        return fail(path + ": " + exception.msg);
    }
    if (params)
        *params = newParams;
    if (moduleParams)
        *moduleParams = newModule;
    return true;
}

const std::vector<std::string> &hlSections()
{
    static const std::vector<std::string> names = [] {
        hlParams params;
        hlModuleParams module;
        std::vector<std::string> list;
        for (const auto &entry : fields(params, module))
            list.push_back(entry.first);
        return list;
    }();
    return names;
}

std::vector<hlParamKey> hlParamKeys(const hlParams &params, const hlModuleParams &moduleParams)
{
    hlParams p = params;
    hlModuleParams m = moduleParams;
    std::vector<hlParamKey> keys;
    for (const auto &[section, members] : fields(p, m))
        for (const auto &[name, field] : members)
            keys.push_back({section, name, std::visit([](auto *member) { return static_cast<double>(*member); }, field)});
    return keys;
}
