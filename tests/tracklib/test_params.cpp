// test_params.cpp - the seed's constants as defaults, and YAML overrides (docs/CONFIG.md).
#include <tracklib/trackLib.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

std::string writeConfig(const std::string &name, const std::string &text)
{
    const std::string path =
        (std::filesystem::path(::testing::TempDir()) / ("hot_test_params_" + name)).string();
    std::ofstream(path) << text;
    return path;
}

tlParams defaults()
{
    tlParams params;
    tlParamsDefault(&params);
    return params;
}

} // namespace

TEST(Params, DefaultsAreTheSeedsConstants)
{
    const tlParams params = defaults();
    // Seed appendix B: tlFilter.h, tlLocate.h, tlTrack.h, tlUtility.h.
    EXPECT_EQ(params.skin.nrMin, 85);  // TL_SKIN_NR_MIN
    EXPECT_EQ(params.skin.nrMax, 110); // TL_SKIN_NR_MAX
    EXPECT_EQ(params.skin.ngMin, 70);  // TL_SKIN_NG_MIN
    EXPECT_EQ(params.skin.ngMax, 83);  // TL_SKIN_NG_MAX
    EXPECT_EQ(params.locateWidthCm, 10.0);
    EXPECT_EQ(params.locateHeightCm, 10.0);
    EXPECT_EQ(params.locateErodeCoeff, 2);
    EXPECT_EQ(params.locateDilateCoeff, 4);
    EXPECT_EQ(params.locateDispTolerance, 4.0);
    EXPECT_EQ(params.locateThreshold, 80.0);
    EXPECT_EQ(params.trackErodeCoeff, 2);
    EXPECT_EQ(params.trackDilateCoeff, 4);
    EXPECT_EQ(params.trackHistThreshold, 0.66);
    EXPECT_EQ(params.trackDispRange, 2.0);
    EXPECT_EQ(params.trackThreshold, 30.0);
    EXPECT_EQ(params.minDispDiff, 2.0); // TL_MIN_DISP_DIFF
    EXPECT_EQ(params.minDistCm, 15.0);  // TL_MIN_DIST
    EXPECT_EQ(params.stereo.numDisparities, 64); // TL_SVS_RANGE
    EXPECT_EQ(params.stereo.minDisparity, 0);
}

TEST(Params, OverrideChangesOnlyTheNamedKeys)
{
    const std::string path = writeConfig("override.yml",
                                         "%YAML:1.0\n"
                                         "stereo:\n"
                                         "  block_size: 11\n"
                                         "skin: { nr_min: 90, ng_max: 80 }\n"
                                         "locate:\n"
                                         "  width_cm: 12.5\n"
                                         "track:\n"
                                         "  hist_threshold: 0.5\n"
                                         "  disp_range: 3\n" // an integer where a real is expected is fine
                                         "objects:\n"
                                         "  min_dist_cm: 20\n");
    tlParams params = defaults();
    char err[512] = "";
    ASSERT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_SUCCESS) << err;

    tlParams expected = defaults();
    expected.stereo.blockSize = 11;
    expected.skin.nrMin = 90;
    expected.skin.ngMax = 80;
    expected.locateWidthCm = 12.5;
    expected.trackHistThreshold = 0.5;
    expected.trackDispRange = 3.0;
    expected.minDistCm = 20.0;
    // Byte-wise: every other member kept its value (both start memset to 0).
    EXPECT_EQ(std::memcmp(&params, &expected, sizeof params), 0);
    EXPECT_EQ(params.stereo.blockSize, 11);
    EXPECT_EQ(params.skin.nrMin, 90);
    EXPECT_EQ(params.skin.nrMax, 110);
    EXPECT_EQ(params.locateHeightCm, 10.0);
    EXPECT_EQ(params.trackDispRange, 3.0);
}

// Not one of the seed's constants: the peak's own surface a blob measured
// on another is judged on again (locate.cpp, _tlPeakSurfaceCorrelates).
TEST(Params, TheLocateSurfaceBandDefaultsToOnePixelAndCanBeSwitchedOff)
{
    EXPECT_EQ(defaults().locateSurfaceBandPx, 1.0);
    const std::string path = writeConfig("band.yml", "locate: { surface_band: 0 }\n");
    tlParams params = defaults();
    char err[512] = "";
    ASSERT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_SUCCESS) << err;
    EXPECT_EQ(params.locateSurfaceBandPx, 0.0);
}

// Not one of the seed's constants either: a blob failing its pair
// correlation is judged again on its core at a threshold scaled by the
// core's size (locate.cpp, _tlCoreCorrelates).
TEST(Params, TheLocateCoreSideDefaultsToEightPixelsAndCanBeSwitchedOff)
{
    EXPECT_EQ(defaults().locateCoreSidePx, 8);
    const std::string path = writeConfig("core.yml", "locate: { core_side: 0 }\n");
    tlParams params = defaults();
    char err[512] = "";
    ASSERT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_SUCCESS) << err;
    EXPECT_EQ(params.locateCoreSidePx, 0);
}

// Nor this: a blob failing its pair correlation is judged again with its
// box a whole pixel nearer and farther (locate.cpp, _tlShiftedCorrelates).
TEST(Params, TheLocateShiftDefaultsToOnePixelAndCanBeSwitchedOff)
{
    EXPECT_EQ(defaults().locateShiftPx, 1);
    const std::string path = writeConfig("shift.yml", "locate: { shift: 0 }\n");
    tlParams params = defaults();
    char err[512] = "";
    ASSERT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_SUCCESS) << err;
    EXPECT_EQ(params.locateShiftPx, 0);
}

TEST(Params, OtherLayersSectionsAreIgnored)
{
    const std::string path = writeConfig("shared.yml",
                                         "%YAML:1.0\n"
                                         "human: { velocity_threshold_cm_per_s: 20 }\n"
                                         "board: { z_cm: -50 }\n"
                                         "track: { erode: 3 }\n");
    tlParams params = defaults();
    char err[512] = "";
    ASSERT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_SUCCESS) << err;
    EXPECT_EQ(params.trackErodeCoeff, 3);
}

TEST(Params, UnknownKeyIsAnErrorNamingIt)
{
    const std::string path = writeConfig("typo.yml", "%YAML:1.0\nlocate:\n  widht_cm: 12\n");
    tlParams params = defaults();
    char err[512] = "";
    EXPECT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_EFORMAT);
    EXPECT_NE(std::string(err).find("locate.widht_cm"), std::string::npos) << err;
    EXPECT_EQ(params.locateWidthCm, 10.0); // a failed load leaves params untouched
}

TEST(Params, WrongTypeIsAnErrorNamingTheKey)
{
    tlParams params = defaults();
    char err[512] = "";
    const std::string text = writeConfig("text.yml", "%YAML:1.0\nskin:\n  nr_min: eighty\n");
    EXPECT_EQ(tlParamsLoad(text.c_str(), &params, err, sizeof err), TL_EFORMAT);
    EXPECT_NE(std::string(err).find("skin.nr_min"), std::string::npos) << err;

    const std::string real = writeConfig("real.yml", "%YAML:1.0\nstereo:\n  block_size: 7.5\n");
    EXPECT_EQ(tlParamsLoad(real.c_str(), &params, err, sizeof err), TL_EFORMAT);
    EXPECT_NE(std::string(err).find("stereo.block_size"), std::string::npos) << err;

    const std::string scalar = writeConfig("scalar.yml", "%YAML:1.0\ntrack: 5\n");
    EXPECT_EQ(tlParamsLoad(scalar.c_str(), &params, err, sizeof err), TL_EFORMAT);
    EXPECT_NE(std::string(err).find("track"), std::string::npos) << err;
    const tlParams untouched = defaults(); // failed loads leave params as they were
    EXPECT_EQ(std::memcmp(&params, &untouched, sizeof params), 0);
}

TEST(Params, MissingFileIsAnIoError)
{
    tlParams params = defaults();
    char err[512] = "";
    const std::string path =
        (std::filesystem::path(::testing::TempDir()) / "hot_test_params_absent.yml").string();
    EXPECT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_EIO);
    EXPECT_NE(std::string(err).find(path), std::string::npos) << err;
}

TEST(Params, HandWrittenFileWithoutTheYamlDirectiveLoads)
{
    // OpenCV's reader wants "%YAML:1.0"; people do not write it.
    const std::string path = writeConfig("plain.yml", "track:\n  dilate: 6\nlocate: { threshold: 75.5 }\n");
    tlParams params = defaults();
    char err[512] = "";
    ASSERT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_SUCCESS) << err;
    EXPECT_EQ(params.trackDilateCoeff, 6);
    EXPECT_EQ(params.locateThreshold, 75.5);
}

TEST(Params, BrokenYamlIsAFormatError)
{
    const std::string path = writeConfig("broken.yml", "track: [ oops\n");
    tlParams params = defaults();
    char err[512] = "";
    EXPECT_EQ(tlParamsLoad(path.c_str(), &params, err, sizeof err), TL_EFORMAT);
    EXPECT_NE(std::string(err).find(path), std::string::npos) << err;
}
