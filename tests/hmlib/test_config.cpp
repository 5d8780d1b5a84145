// test_config.cpp - hlParamsLoad: overrides by section and name, rejects unknown keys and leaves params untouched on error.
#include <hmlib/hlConfig.h>
#include <hmlib/hlModule.h>

#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <map>
#include <string>

namespace {
std::string writeYaml(const std::string &name, const std::string &body)
{
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << "%YAML:1.0\n---\n" << body;
    return path;
}
} // namespace

TEST(hlParamsLoad, OverridesNamedMembersOnly)
{
    const std::string path = writeYaml("hl_ok.yml",
                                       "motion:\n  startSpeedCmPerS: 25.5\n  minIteration: 8\n  stillExtentCm: 0\n"
                                       "  startAtSpeedMinimum: false\n"
                                       "human:\n  handMemoryMs: 0\n"
                                       "pose:\n  angleDamp: 0.5\n  maxArmGapMs: 300\n"
                                       "module:\n  armLengthCm: 80\n");
    hlParams params;
    hlModuleParams module;
    std::string error;
    ASSERT_TRUE(hlParamsLoad(path, &params, &module, &error)) << error;
    EXPECT_DOUBLE_EQ(params.motion.startSpeedCmPerS, 25.5);
    EXPECT_EQ(params.motion.minIteration, 8);
    EXPECT_DOUBLE_EQ(params.motion.stillExtentCm, 0.0); // the held-still end test off
    EXPECT_FALSE(params.motion.startAtSpeedMinimum);    // the start at the frame before the rise alone
    EXPECT_DOUBLE_EQ(module.armLengthCm, 80.0);
    EXPECT_DOUBLE_EQ(params.handMemoryMs, 0.0); // labels by side only
    EXPECT_DOUBLE_EQ(params.pose.angleDamp, 0.5);
    EXPECT_DOUBLE_EQ(params.pose.maxArmGapMs, 300.0);
    EXPECT_DOUBLE_EQ(params.motion.endSpeedCmPerS, hlMotionParams{}.endSpeedCmPerS); // untouched
}

// The region matching of a hand's skin and of an arm's tiles (docs/CONFIG.md) is read by name.
TEST(hlParamsLoad, ReadsTheRegionMatchKeys)
{
    const std::string path = writeYaml("hl_region.yml",
                                       "module:\n  handRegionCostCap: 0\n  handRegionMaxGapPx: 0.5\n  handEndTilePx: 8\n"
                                       "  handEndTileMinPx: 20\n  handEndTileMaxGapPx: 1.0\n");
    hlModuleParams module;
    EXPECT_EQ(module.handRegionCostCap, 40);
    EXPECT_DOUBLE_EQ(module.handRegionMaxGapPx, 1.5);
    EXPECT_EQ(module.handEndTilePx, 6);
    EXPECT_EQ(module.handEndTileMinPx, 12);
    EXPECT_DOUBLE_EQ(module.handEndTileMaxGapPx, 2.5);
    std::string error;
    ASSERT_TRUE(hlParamsLoad(path, nullptr, &module, &error)) << error;
    EXPECT_EQ(module.handRegionCostCap, 0);
    EXPECT_DOUBLE_EQ(module.handRegionMaxGapPx, 0.5);
    EXPECT_EQ(module.handEndTilePx, 8);
    EXPECT_EQ(module.handEndTileMinPx, 20);
    EXPECT_DOUBLE_EQ(module.handEndTileMaxGapPx, 1.0);
}

// The hand's depth on its own pixels at its forearm's end and the matching
// range around the blob (docs/CONFIG.md) are read by name.
TEST(hlParamsLoad, ReadsTheHandDepthKeys)
{
    const std::string path = writeYaml("hl_hand_depth.yml",
                                       "module:\n  handDepthBandCm: 0\n  handDepthBandMinSidePx: 9\n"
                                       "  handDepthBandMaxGapPx: 1.5\n  handDepthBandWeight: 1\n  handDepthBehindPx: 1\n"
                                       "  handDepthFrontPx: 4\n");
    hlModuleParams module;
    EXPECT_DOUBLE_EQ(module.handDepthBandCm, 7.0);
    EXPECT_EQ(module.handDepthBandMinSidePx, 11);
    EXPECT_DOUBLE_EQ(module.handDepthBandMaxGapPx, 1.2);
    EXPECT_DOUBLE_EQ(module.handDepthBandWeight, 0.6);
    EXPECT_DOUBLE_EQ(module.handDepthBehindPx, 2.0);
    EXPECT_DOUBLE_EQ(module.handDepthFrontPx, 6.0);
    std::string error;
    ASSERT_TRUE(hlParamsLoad(path, nullptr, &module, &error)) << error;
    EXPECT_DOUBLE_EQ(module.handDepthBandCm, 0.0);
    EXPECT_EQ(module.handDepthBandMinSidePx, 9);
    EXPECT_DOUBLE_EQ(module.handDepthBandMaxGapPx, 1.5);
    EXPECT_DOUBLE_EQ(module.handDepthBandWeight, 1.0);
    EXPECT_DOUBLE_EQ(module.handDepthBehindPx, 1.0);
    EXPECT_DOUBLE_EQ(module.handDepthFrontPx, 4.0);
}

// The raised forearm's hand at the top of its end band (docs/CONFIG.md) is read by name.
TEST(hlParamsLoad, ReadsTheRaisedForearmKeys)
{
    const std::string path =
        writeYaml("hl_raised.yml", "module:\n  handEndRaisedBandCm: 0\n  handEndRaisedMinSpanCm: 25\n"
                                   "  handEndRaisedMaxOffCm: 30\n");
    hlModuleParams module;
    EXPECT_DOUBLE_EQ(module.handEndRaisedBandCm, 8.0);
    EXPECT_DOUBLE_EQ(module.handEndRaisedMinSpanCm, 20.0);
    EXPECT_DOUBLE_EQ(module.handEndRaisedMaxOffCm, 12.0);
    std::string error;
    ASSERT_TRUE(hlParamsLoad(path, nullptr, &module, &error)) << error;
    EXPECT_DOUBLE_EQ(module.handEndRaisedBandCm, 0.0);
    EXPECT_DOUBLE_EQ(module.handEndRaisedMinSpanCm, 25.0);
    EXPECT_DOUBLE_EQ(module.handEndRaisedMaxOffCm, 30.0);
}

// The far person's shoulders refused as a hand (docs/CONFIG.md) are read by name.
TEST(hlParamsLoad, ReadsTheFarShouldersKey)
{
    const std::string path = writeYaml("hl_far_shoulders.yml", "module:\n  handFarMinBelowHeadCm: 0\n");
    hlModuleParams module;
    EXPECT_DOUBLE_EQ(module.handFarMinBelowHeadCm, 40.0);
    std::string error;
    ASSERT_TRUE(hlParamsLoad(path, nullptr, &module, &error)) << error;
    EXPECT_DOUBLE_EQ(module.handFarMinBelowHeadCm, 0.0);
}

// The far head's and far hand's keys of changes 53-55, 61 and 62 are read by name,
// and a switch takes YAML's true/false as well as 0/1 (a user copying
// HMLIB.md's defaults writes `headFarPlaceFallback: true`).
TEST(hlParamsLoad, ReadsTheCrossingHandsKeys)
{
    hlModuleParams module;
    std::string error;
    ASSERT_TRUE(hlParamsLoad(writeYaml("hl_crossing.yml", "module:\n  handJumpOntoOtherCm: 15\n"
                                                          "  handLocateBesideMeasuredOnly: false\n"),
                             nullptr, &module, &error))
        << error;
    EXPECT_DOUBLE_EQ(module.handJumpOntoOtherCm, 15.0); // default 10
    EXPECT_FALSE(module.handLocateBesideMeasuredOnly);  // default true
}

TEST(hlParamsLoad, ReadsTheHiddenHandKeys)
{
    hlParams params;
    std::string error;
    ASSERT_TRUE(hlParamsLoad(writeYaml("hl_hidden.yml", "human:\n  handHiddenBehindCm: 0\n"
                                                        "  handHiddenBeforeFaceCm: 30\n"
                                                        "  handHiddenContinuityCm: 0\n"
                                                        "  handReclaimCm: 25\n"),
                             &params, nullptr, &error))
        << error;
    EXPECT_DOUBLE_EQ(params.handHiddenBehindCm, 0.0);      // default 10
    EXPECT_DOUBLE_EQ(params.handHiddenBeforeFaceCm, 30.0); // default 20
    EXPECT_DOUBLE_EQ(params.handHiddenContinuityCm, 0.0);  // default 15
    EXPECT_DOUBLE_EQ(params.handReclaimCm, 25.0);          // default 15
}

TEST(hlParamsLoad, ReadsTheArmLeadKey)
{
    hlModuleParams module;
    std::string error;
    ASSERT_TRUE(hlParamsLoad(writeYaml("hl_arm_lead.yml", "module:\n  handArmLeadCm: 0\n"), nullptr, &module, &error))
        << error;
    EXPECT_DOUBLE_EQ(module.handArmLeadCm, 0.0); // default 10
}

TEST(hlParamsLoad, ReadsTheCrossedEndsKey)
{
    hlModuleParams module;
    std::string error;
    ASSERT_TRUE(hlParamsLoad(writeYaml("hl_crossed_ends.yml", "module:\n  handOnOtherCrossedCm: 0\n"), nullptr, &module,
                             &error))
        << error;
    EXPECT_DOUBLE_EQ(module.handOnOtherCrossedCm, 0.0); // default 5
    ASSERT_TRUE(hlParamsLoad(writeYaml("hl_blob_far_end.yml", "module:\n  handBlobAtFarEndCm: 0\n"), nullptr, &module,
                             &error))
        << error;
    EXPECT_DOUBLE_EQ(module.handBlobAtFarEndCm, 0.0); // default 5
}

TEST(hlParamsLoad, ReadsTheFarHeadKeysAndTrueFalseSwitches)
{
    hlModuleParams module;
    std::string error;
    ASSERT_TRUE(hlParamsLoad(writeYaml("hl_far_head.yml", "module:\n  headFarPlaceFallback: false\n"
                                                          "  headFarPlaceDepth: 0\n  headFarPlaceFillPct: 45\n"
                                                          "  headFarJumpBandPx: 0.75\n  handFarRegionBehindPx: 0.8\n"
                                                          "  headFarNearerBeyondCm: 180\n  handEndArmDepthCm: 30\n"
                                                          "  headFarFallbackBehindPx: 0.7\n"
                                                          "  headFarFallbackAgreed: false\n"
                                                          "  headFarMissPlaceFrames: 2\n"
                                                          "  headFarMissBandPx: 1.5\n"
                                                          "  handEndNearArmDepthCm: 15\n"),
                             nullptr, &module, &error))
        << error;
    EXPECT_FALSE(module.headFarPlaceFallback); // default true
    EXPECT_FALSE(module.headFarPlaceDepth);    // default true
    EXPECT_DOUBLE_EQ(module.headFarPlaceFillPct, 45.0);   // default 40
    EXPECT_DOUBLE_EQ(module.headFarJumpBandPx, 0.75);     // default 1
    EXPECT_DOUBLE_EQ(module.handFarRegionBehindPx, 0.8);  // default 0.6
    EXPECT_DOUBLE_EQ(module.headFarNearerBeyondCm, 180.0); // default 200
    EXPECT_DOUBLE_EQ(module.handEndArmDepthCm, 30.0);     // default 40
    EXPECT_DOUBLE_EQ(module.headFarFallbackBehindPx, 0.7); // default 0.5
    EXPECT_FALSE(module.headFarFallbackAgreed);            // default true
    EXPECT_EQ(module.headFarMissPlaceFrames, 2);           // default 1
    EXPECT_DOUBLE_EQ(module.headFarMissBandPx, 1.5);      // default 1
    EXPECT_DOUBLE_EQ(module.handEndNearArmDepthCm, 15.0); // default 20
    ASSERT_TRUE(hlParamsLoad(writeYaml("hl_true.yml", "module:\n  headFarPlaceFallback: true\n"), nullptr, &module,
                             &error))
        << error;
    EXPECT_TRUE(module.headFarPlaceFallback);
    EXPECT_FALSE(hlParamsLoad(writeYaml("hl_yes.yml", "module:\n  headFarPlaceFallback: yes\n"), nullptr, &module,
                              &error));
    EXPECT_NE(error.find("must be true, false, 0 or 1"), std::string::npos) << error;
    EXPECT_TRUE(module.headFarPlaceFallback); // unchanged on error
    EXPECT_FALSE(hlParamsLoad(writeYaml("hl_word.yml", "module:\n  headFarJumpBandPx: true\n"), nullptr, &module,
                              &error));
    EXPECT_NE(error.find("is not a number"), std::string::npos) << error;
}

TEST(hlParamsLoad, RejectsUnknownKeysAndChangesNothing)
{
    hlParams params;
    std::string error;
    const std::string typo = writeYaml("hl_typo.yml", "motion:\n  startSpeedCmPerS: 30\n  startSpeed: 3\n");
    EXPECT_FALSE(hlParamsLoad(typo, &params, nullptr, &error));
    EXPECT_NE(error.find("motion.startSpeed"), std::string::npos) << error;
    EXPECT_DOUBLE_EQ(params.motion.startSpeedCmPerS, 20.0);
    const std::string badInt = writeYaml("hl_int.yml", "motion:\n  minIteration: 2.5\n");
    EXPECT_FALSE(hlParamsLoad(badInt, &params, nullptr, &error));
    EXPECT_FALSE(hlParamsLoad(testing::TempDir() + "no_such_file.yml", &params, nullptr, &error));
    EXPECT_NE(error.find("cannot open"), std::string::npos);
}

TEST(hlParamsLoad, LeavesOtherLayersSectionsToThem)
{
    hlParams params;
    std::string error;
    // trackLib's and the app's sections share the file; hmLib reads only its own.
    const std::string shared = writeYaml(
        "hl_shared.yml", "stereo:\n  block_size: 9\nboard:\n  width_cm: 300\nmotion:\n  minPauseMs: 300\n");
    ASSERT_TRUE(hlParamsLoad(shared, &params, nullptr, &error)) << error;
    EXPECT_DOUBLE_EQ(params.motion.minPauseMs, 300.0);
    const auto &sections = hlSections();
    EXPECT_NE(std::find(sections.begin(), sections.end(), "module"), sections.end());
    EXPECT_EQ(std::find(sections.begin(), sections.end(), "stereo"), sections.end());
}

TEST(hlParamsLoad, ModuleSwitchesAreZeroOrOne)
{
    hlModuleParams module;
    std::string error;
    ASSERT_TRUE(hlParamsLoad(writeYaml("hl_on.yml", "module:\n  handSkinFromFace: 0\n  handBlockPx: 9\n"
                                                    "  handSkinMaxShiftNg: 2\n  handSkinMaxShiftDown: 8\n  handSkinFaceMaxCm: 0\n"
                                                    "  handFaceColourMinPct: 0\n  handFaceColourRadius: 5\n"
                                                    "  headCentreBehindFaceCm: 3\n  furnitureMinAreaCm2: 1200\n"
                                                    "  handPastFaceMinGapPx: -1\n  handPastFaceSkinMaxGapPx: 0\n  headRegrowWhole: 0\n"
                                                    "  trackCoveredHeadFillPct: 45\n  headShapeDepthCm: 0\n"
                                                    "  headShapeMinDispPx: 1\n  handBehindBlobMaxPx: 3\n"
                                                    "  handBehindBlobAfterMiss: 0\n"
                                                    "  handLocateMinSidePx: 7\n"
                                                    "  handFarRegionSidePx: 0\n  handFarRegionMaxGapPx: 0.5\n  handFarBeyondCm: 150\n"
                                                    "  handFarRegionWeight: 1\n"
                                                    "  handMaxSpeedAfterMiss: 0\n  handSpeedDepthSlackPx: 0.5\n"
                                                    "  headCoveredMaxJumpCm: 25\n"
                                                    "  headMissedMaxJumpCm: 30\n"
                                                    "  headCoverBelowCm: 0\n"),
                             nullptr, &module, &error)) << error;
    EXPECT_FALSE(module.handSkinFromFace); // default on
    EXPECT_DOUBLE_EQ(module.handSkinMaxShiftNg, 2.0); // default 0: nr only
    EXPECT_DOUBLE_EQ(module.handSkinMaxShiftDown, 8.0); // default 0: up only
    EXPECT_DOUBLE_EQ(module.handSkinFaceMaxCm, 0.0); // default 210
    EXPECT_DOUBLE_EQ(module.handFaceColourMinPct, 0.0); // default 10
    EXPECT_DOUBLE_EQ(module.handFaceColourRadius, 5.0); // default 7
    EXPECT_EQ(module.handBlockPx, 9);
    EXPECT_DOUBLE_EQ(module.headCentreBehindFaceCm, 3.0); // default 4.0
    EXPECT_DOUBLE_EQ(module.furnitureMinAreaCm2, 1200.0);
    EXPECT_DOUBLE_EQ(module.handPastFaceMinGapPx, -1.0); // no search in front of a rejected face
    EXPECT_DOUBLE_EQ(module.handPastFaceSkinMaxGapPx, 0.0); // default 2: the blob judged alone
    EXPECT_FALSE(module.headRegrowWhole); // default on
    EXPECT_DOUBLE_EQ(module.trackCoveredHeadFillPct, 45.0); // default 40
    EXPECT_DOUBLE_EQ(module.headShapeDepthCm, 0.0); // default 20: the shape plane's far side in cm
    EXPECT_DOUBLE_EQ(module.headShapeMinDispPx, 1.0); // default 0.5
    EXPECT_DOUBLE_EQ(module.handBehindBlobMaxPx, 3.0); // default 4.5
    EXPECT_FALSE(module.handBehindBlobAfterMiss); // default on
    EXPECT_EQ(module.handLocateMinSidePx, 7); // default 6
    EXPECT_EQ(module.handFarRegionSidePx, 0); // default 8
    EXPECT_DOUBLE_EQ(module.handFarRegionMaxGapPx, 0.5); // default 1
    EXPECT_DOUBLE_EQ(module.handFarBeyondCm, 150.0); // default 210
    EXPECT_DOUBLE_EQ(module.handFarRegionWeight, 1.0); // default 0.65
    EXPECT_FALSE(module.handMaxSpeedAfterMiss); // default on
    EXPECT_DOUBLE_EQ(module.handSpeedDepthSlackPx, 0.5); // default 0.3
    // It reaches the hands' tracker objects, not the head's (trackLib's own 8 px).
    tlObject hand{}, head{};
    hlModuleObjectDefaults(&module, TL_HL_R_HAND, &hand);
    hlModuleObjectDefaults(&module, TL_HL_HEAD, &head);
    EXPECT_EQ(hand.locateMinSidePx, 7);
    EXPECT_EQ(head.locateMinSidePx, 0);
    EXPECT_DOUBLE_EQ(module.headCoveredMaxJumpCm, 25.0); // default 20
    EXPECT_DOUBLE_EQ(module.headMissedMaxJumpCm, 30.0); // default 20
    EXPECT_DOUBLE_EQ(module.headCoverBelowCm, 0.0); // default 3
    /* The face's re-measures that made up for the block matcher's pixel
     * locking are gone with it: their keys are unknown. */
    EXPECT_FALSE(hlParamsLoad(writeYaml("hl_gone.yml", "module:\n  headMeanPlanePx: 1\n"), nullptr, &module, &error));
    EXPECT_FALSE(
        hlParamsLoad(writeYaml("hl_gone2.yml", "module:\n  headRefineRangePx: 0.5\n"), nullptr, &module, &error));
    EXPECT_FALSE(hlParamsLoad(writeYaml("hl_two.yml", "module:\n  handSkinFromFace: 2\n"), nullptr,
                              &module, &error));
    EXPECT_NE(error.find("handSkinFromFace"), std::string::npos) << error;
}

// docs/CONFIG.md "Every hmLib key": one row per key hlParamsLoad reads,
// `section.key` and its default; a key added, renamed or dropped, or a
// default changed, without the table is a user reading a wrong manual.
TEST(ConfigDocs, EveryKeyIsInTheTable)
{
    std::ifstream in(std::string(HOT_DATA_DIR) + "/../docs/CONFIG.md");
    ASSERT_TRUE(in) << "docs/CONFIG.md not found beside data/";
    std::map<std::string, std::string> table;
    bool inTable = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("## ", 0) == 0)
            inTable = line == "## Every hmLib key";
        if (!inTable || line.rfind("| `", 0) != 0)
            continue;
        const auto keyEnd = line.find('`', 3);
        const auto cellEnd = line.find('|', keyEnd + 3); // past "` | "
        ASSERT_NE(keyEnd, std::string::npos);
        ASSERT_NE(cellEnd, std::string::npos);
        std::string value = line.substr(keyEnd + 3, cellEnd - keyEnd - 3);
        value.erase(value.find_last_not_of(' ') + 1);
        value.erase(0, value.find_first_not_of(' '));
        EXPECT_TRUE(table.emplace(line.substr(3, keyEnd - 3), value).second) << "listed twice: " << line;
    }
    const std::vector<hlParamKey> keys = hlParamKeys();
    ASSERT_GT(keys.size(), 100u);
    for (const hlParamKey &key : keys) {
        const std::string name = key.section + "." + key.name;
        const auto row = table.find(name);
        if (row == table.end()) {
            ADD_FAILURE() << name << " is not in docs/CONFIG.md's key table";
            continue;
        }
        const double documented = row->second == "true" ? 1.0 : row->second == "false" ? 0.0 : std::stod(row->second);
        EXPECT_DOUBLE_EQ(documented, key.value) << name << ": the table says " << row->second;
        table.erase(row);
    }
    for (const auto &[name, value] : table)
        ADD_FAILURE() << name << " is in docs/CONFIG.md's key table but hlParamsLoad does not read it";
}

TEST(ConfigDocs, KeysCarryTheValuesTheyWereListedFrom)
{
    hlParams params;
    params.motion.minPauseMs = 321.0;
    hlModuleParams module;
    module.headRegrowWhole = false;
    const std::vector<hlParamKey> keys = hlParamKeys(params, module);
    const auto value = [&keys](const std::string &section, const std::string &name) {
        const auto it = std::find_if(keys.begin(), keys.end(), [&](const hlParamKey &k) {
            return k.section == section && k.name == name;
        });
        return it == keys.end() ? -1.0 : it->value;
    };
    EXPECT_EQ(value("motion", "minPauseMs"), 321.0);
    EXPECT_EQ(value("module", "headRegrowWhole"), 0.0);
    EXPECT_EQ(value("module", "armLengthCm"), hlModuleParams{}.armLengthCm);
}
