// test_evaluate.cpp - the harness itself: segment matching, percentiles and the rig-to-tlCalib conversion.
#include <evaluate.h>

#include <tracklib/tlCalib.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using hot::eval::Segment;

// Four truth strokes; detections: one exact, one late by 40 % of its length
// (overlap 60 % of each: a match), one short piece inside a stroke (all of
// itself but 20 % of the stroke: no match), one with the wrong linear flag.
// Matched 3 of 4 each way: precision = recall = F1 = 0.75, 2 classified right.
TEST(hotEval, MatchSegmentsByOverlap)
{
    const std::vector<Segment> truth = {{0, 1000, true}, {2000, 3000, true}, {4000, 5000, true}, {6000, 7000, false}};
    const std::vector<Segment> detected = {{0, 1000, true}, {2400, 3400, true}, {4400, 4600, true}, {6000, 7000, true}};
    const hot::eval::MotionMetrics m = hot::eval::matchSegments(truth, detected, 0.5);
    EXPECT_EQ(m.truthSegments, 4);
    EXPECT_EQ(m.detectedSegments, 4);
    EXPECT_EQ(m.matched, 3);
    EXPECT_EQ(m.correctlyClassified, 2);
    EXPECT_DOUBLE_EQ(m.f1, 0.75);
}

// One detection spanning two strokes matches at most one of them (one-to-one).
TEST(hotEval, MatchSegmentsOneToOne)
{
    const std::vector<Segment> truth = {{0, 1000, true}, {1100, 2100, true}};
    const std::vector<Segment> detected = {{0, 1900, true}};
    const hot::eval::MotionMetrics m = hot::eval::matchSegments(truth, detected, 0.5);
    EXPECT_EQ(m.matched, 1);
    EXPECT_DOUBLE_EQ(m.precision, 1.0);
    EXPECT_DOUBLE_EQ(m.recall, 0.5);
}

// Nearest rank: of 1..20 the median is the 10th value, the 95th percentile the 19th.
TEST(hotEval, Percentiles)
{
    std::vector<double> values;
    for (int i = 20; i >= 1; --i)
        values.push_back(i);
    EXPECT_DOUBLE_EQ(hot::eval::median(values), 10.0);
    EXPECT_DOUBLE_EQ(hot::eval::percentile(values, 0.95), 19.0);
    EXPECT_DOUBLE_EQ(hot::eval::median({}), 0.0);
}

// A variant joined with '+' applies each part: a part of the hard mix is
// the mix's options without the rest; an unknown part is refused.
TEST(hotEval, VariantsJoinedWithPlus)
{
    hot::scene::SceneOptions joined, hard;
    ASSERT_TRUE(hot::eval::applyVariant("bareForearms+jpeg+noise", joined));
    EXPECT_TRUE(joined.bareForearms);
    EXPECT_EQ(joined.jpegQuality, 85);
    EXPECT_DOUBLE_EQ(joined.noiseSigma, 2.0);
    EXPECT_FALSE(joined.skinFurniture);
    EXPECT_FALSE(joined.motionBlur);
    ASSERT_TRUE(hot::eval::applyVariant("bareForearms+skinFurniture+lightingChanges+jpeg+motionBlur+noise+"
                                        "secondPerson",
                                        joined));
    ASSERT_TRUE(hot::eval::applyVariant("hard", hard));
    EXPECT_EQ(joined.skinFurniture, hard.skinFurniture);
    EXPECT_EQ(joined.lightingChanges, hard.lightingChanges);
    EXPECT_EQ(joined.motionBlur, hard.motionBlur);
    EXPECT_EQ(joined.secondPerson, hard.secondPerson);
    hot::scene::SceneOptions refused;
    EXPECT_FALSE(hot::eval::applyVariant("jpeg+sepia", refused));
    EXPECT_FALSE(hot::eval::applyVariant("jpeg+", refused));
}

// The calibration handed to the pipeline is the calib.yml the renderer
// writes, read back by trackLib: every entry equal (to the YAML's printing
// precision, 1e-9 relative), for the distorted, rotated real-lens rig.
TEST(hotEval, CalibOfMatchesSavedCalibYml)
{
    hot::scene::SceneOptions options;
    options.realLens = true;
    options.tiltDeg = 5;
    hot::scene::SceneRenderer renderer(options);
    const std::string path = testing::TempDir() + "hot_eval_calib.yml";
    ASSERT_TRUE(renderer.calibration().save(path));
    tlCalib loaded;
    char error[256] = "";
    ASSERT_EQ(tlCalibLoad(path.c_str(), &loaded, error, sizeof error), 0) << error;
    const tlCalib converted = hot::eval::calibOf(renderer.calibration());
    EXPECT_EQ(converted.imageWidth, loaded.imageWidth);
    EXPECT_EQ(converted.imageHeight, loaded.imageHeight);
    const auto expectNear = [](const double *a, const double *b, int n, const char *name) {
        for (int i = 0; i < n; ++i)
            EXPECT_NEAR(a[i], b[i], 1e-9 * (1 + std::abs(b[i]))) << name << "[" << i << "]";
    };
    expectNear(converted.M1, loaded.M1, 9, "M1");
    expectNear(converted.D1, loaded.D1, 14, "D1");
    expectNear(converted.M2, loaded.M2, 9, "M2");
    expectNear(converted.D2, loaded.D2, 14, "D2");
    expectNear(converted.R, loaded.R, 9, "R");
    expectNear(converted.T, loaded.T, 3, "T");
    EXPECT_NEAR(converted.cameraHeightCm, loaded.cameraHeightCm, 1e-9);
    EXPECT_NEAR(converted.cameraTiltDeg, loaded.cameraTiltDeg, 1e-9);
}

// The pipeline's rectified geometry is the renderer's truth geometry, so a
// truth (u, v, d) and a reported one mean the same point: focal length,
// principal point and baseline agree within 0.5 px / 0.01 cm (stereoRectify
// run twice on the same numbers), for the ideal and the real-lens rig.
TEST(hotEval, PipelineGeometryIsTheTruthGeometry)
{
    for (bool realLens : {false, true}) {
        hot::scene::SceneOptions options;
        options.realLens = realLens;
        hot::scene::SceneRenderer renderer(options);
        const auto &rig = renderer.calibration();
        hot::demo::Pipeline pipeline(hot::eval::calibOf(rig), hot::demo::DemoConfig{});
        ASSERT_TRUE(pipeline.ok()) << pipeline.error();
        tlRectified geometry;
        ASSERT_EQ(tlTrackerGeometry(pipeline.tracker(), &geometry), 0);
        EXPECT_NEAR(geometry.focalPx, rig.rectFocalPx, 0.5) << "realLens " << realLens;
        EXPECT_NEAR(geometry.cx, rig.rectCx, 0.5) << "realLens " << realLens;
        EXPECT_NEAR(geometry.cy, rig.rectCy, 0.5) << "realLens " << realLens;
        EXPECT_NEAR(geometry.baselineCm, rig.rectBaselineCm, 0.01) << "realLens " << realLens;
    }
}

// The config's module section reaches the objects the pipeline tracks: the
// head's and hands' sizes, disparity ranges and window margins are
// hlModuleObjectDefaults of the pipeline's module parameters, not of the
// compiled defaults (a 'module: trackHeadDispPx' override once changed
// nothing in hot_eval).
TEST(hotEval, PipelineObjectsTakeTheConfigsModuleParameters)
{
    hot::scene::SceneRenderer renderer(hot::scene::SceneOptions{});
    hot::demo::DemoConfig config;
    config.module.headWidthCm = 17.0;
    config.module.trackHeadDispPx = 0.7;
    config.module.handWidthCm = 6.5;
    config.module.handTrackWinXCm = 12.0;
    hot::demo::Pipeline pipeline(hot::eval::calibOf(renderer.calibration()), config);
    ASSERT_TRUE(pipeline.ok()) << pipeline.error();
    const tlObject &head = pipeline.human().head().trackerObject();
    EXPECT_DOUBLE_EQ(head.widthCm, 17.0);
    EXPECT_DOUBLE_EQ(head.trackDispRange, 0.7);
    for (const hlObject *hand : {&pipeline.human().rightHand(), &pipeline.human().leftHand()}) {
        EXPECT_DOUBLE_EQ(hand->trackerObject().widthCm, 6.5);
        EXPECT_DOUBLE_EQ(hand->trackerObject().trackWinExtraCm, 12.0);
    }
}
