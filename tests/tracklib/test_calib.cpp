// test_calib.cpp - calib.yml round trip and errors, rectification geometry, and the real chessboard pairs of data/real/calib.
#include <tracklib/trackLib.h>

#include "calibrate.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>

namespace {

struct TrackerDeleter {
    void operator()(tlTracker *tracker) const { tlTrackerDestroy(tracker); }
};
using TrackerPtr = std::unique_ptr<tlTracker, TrackerDeleter>;

std::string tempPath(const std::string &name)
{
    return (std::filesystem::path(::testing::TempDir()) / ("hot_test_calib_" + name)).string();
}

// A general (not yet rectified) rig, values of the order of the real pairs.
tlCalib makeGeneralCalib()
{
    tlCalib calib;
    std::memset(&calib, 0, sizeof calib);
    calib.imageWidth = 320;
    calib.imageHeight = 240;
    const double M1[9] = {268.1, 0, 171.2, 0, 267.9, 117.5, 0, 0, 1};
    const double M2[9] = {269.8, 0, 164.1, 0, 269.5, 124.4, 0, 0, 1};
    std::memcpy(calib.M1, M1, sizeof M1);
    std::memcpy(calib.M2, M2, sizeof M2);
    calib.D1[0] = -0.278, calib.D1[1] = 0.0624, calib.D1[2] = 0.0018, calib.D1[5] = 0.013;
    calib.D2[0] = -0.279, calib.D2[1] = 0.0905, calib.D2[3] = 0.0011;
    cv::Mat rotation;
    cv::Rodrigues(cv::Vec3d(0.0045, 0.0032, -0.0038), rotation);
    for (int i = 0; i < 9; ++i)
        calib.R[i] = rotation.at<double>(i / 3, i % 3);
    calib.T[0] = -8.34, calib.T[1] = 0.096, calib.T[2] = -0.0027;
    calib.cameraHeightCm = 135.5;
    calib.cameraTiltDeg = 12.25;
    return calib;
}

void writeText(const std::string &path, const std::string &text)
{
    std::ofstream(path) << text;
}

// A complete calib.yml as text, with `drop` removed and `D1` replaced.
std::string calibText(const std::string &drop = "", const std::string &d1 = "[ 0., 0., 0., 0., 0. ]")
{
    const std::string matrix3 = "!!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: ";
    std::string text = "%YAML:1.0\n---\n";
    auto add = [&](const std::string &key, const std::string &value) {
        if (key != drop)
            text += key + ": " + value + "\n";
    };
    add("image_width", "320");
    add("image_height", "240");
    add("M1", matrix3 + "[ 300., 0., 160., 0., 300., 120., 0., 0., 1. ]");
    add("D1", d1);
    add("M2", matrix3 + "[ 300., 0., 160., 0., 300., 120., 0., 0., 1. ]");
    add("D2", "[ 0., 0., 0., 0., 0. ]");
    add("R", matrix3 + "[ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]");
    add("T", "[ -10., 0., 0. ]");
    return text;
}

} // namespace

TEST(CalibFile, SaveThenLoadGivesTheSameCalibration)
{
    const tlCalib saved = makeGeneralCalib();
    const std::string path = tempPath("roundtrip.yml");
    char err[512] = "";
    ASSERT_EQ(tlCalibSave(path.c_str(), &saved, err, sizeof err), TL_SUCCESS) << err;
    tlCalib loaded;
    ASSERT_EQ(tlCalibLoad(path.c_str(), &loaded, err, sizeof err), TL_SUCCESS) << err;
    EXPECT_EQ(loaded.imageWidth, saved.imageWidth);
    EXPECT_EQ(loaded.imageHeight, saved.imageHeight);
    // FileStorage writes doubles with 17 significant digits: the text round
    // trip is exact to the last bit.
    for (int i = 0; i < 9; ++i) {
        EXPECT_EQ(loaded.M1[i], saved.M1[i]);
        EXPECT_EQ(loaded.M2[i], saved.M2[i]);
        EXPECT_EQ(loaded.R[i], saved.R[i]);
    }
    for (int i = 0; i < 14; ++i) {
        EXPECT_EQ(loaded.D1[i], saved.D1[i]) << "D1[" << i << "]";
        EXPECT_EQ(loaded.D2[i], saved.D2[i]) << "D2[" << i << "]";
    }
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(loaded.T[i], saved.T[i]);
    EXPECT_EQ(loaded.cameraHeightCm, 135.5);
    EXPECT_EQ(loaded.cameraTiltDeg, 12.25);
}

TEST(CalibFile, RigPlacementDefaultsWhenAbsent)
{
    const std::string path = tempPath("noplacement.yml");
    writeText(path, calibText());
    tlCalib calib;
    char err[512] = "";
    ASSERT_EQ(tlCalibLoad(path.c_str(), &calib, err, sizeof err), TL_SUCCESS) << err;
    EXPECT_EQ(calib.cameraHeightCm, 120.0);
    EXPECT_EQ(calib.cameraTiltDeg, 0.0);
    EXPECT_EQ(calib.T[0], -10.0);
}

TEST(CalibFile, AcceptsEveryOpenCvDistortionLength)
{
    for (int length : {4, 5, 8, 12, 14}) {
        std::string d1 = "[ 0.25";
        for (int i = 1; i < length; ++i)
            d1 += ", " + std::to_string(i + 1) + ".";
        d1 += " ]";
        const std::string path = tempPath("dist.yml");
        writeText(path, calibText("", d1));
        tlCalib calib;
        char err[512] = "";
        ASSERT_EQ(tlCalibLoad(path.c_str(), &calib, err, sizeof err), TL_SUCCESS)
            << length << ": " << err;
        EXPECT_EQ(calib.D1[0], 0.25);
        EXPECT_EQ(calib.D1[length - 1], static_cast<double>(length));
        for (int i = length; i < 14; ++i)
            EXPECT_EQ(calib.D1[i], 0.0);
    }
}

TEST(CalibFile, MissingFileIsAnIoErrorNamingIt)
{
    const std::string path = tempPath("does_not_exist.yml");
    tlCalib calib;
    char err[512] = "";
    EXPECT_EQ(tlCalibLoad(path.c_str(), &calib, err, sizeof err), TL_EIO);
    EXPECT_NE(std::string(err).find(path), std::string::npos) << err;

    TrackerPtr tracker(tlTrackerCreate(nullptr));
    EXPECT_EQ(tlTrackerLoadCalib(tracker.get(), path.c_str()), TL_EIO);
    EXPECT_NE(std::string(tlTrackerError(tracker.get())).find(path), std::string::npos);
}

TEST(CalibFile, MissingKeyIsAFormatErrorNamingFileAndKey)
{
    for (const char *key : {"image_width", "M1", "D2", "R", "T"}) {
        const std::string path = tempPath("missing.yml");
        writeText(path, calibText(key));
        tlCalib calib;
        char err[512] = "";
        EXPECT_EQ(tlCalibLoad(path.c_str(), &calib, err, sizeof err), TL_EFORMAT) << key;
        const std::string message = err;
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(std::string("'") + key + "'"), std::string::npos) << message;
    }
}

TEST(CalibFile, MalformedValuesAreFormatErrors)
{
    struct Case {
        std::string d1;
        std::string key;
    };
    const std::string path = tempPath("malformed.yml");
    char err[512] = "";
    tlCalib calib;
    writeText(path, calibText("", "[ 0., 0., 0., 0., 0., 0. ]")); // 6: no OpenCV model
    EXPECT_EQ(tlCalibLoad(path.c_str(), &calib, err, sizeof err), TL_EFORMAT);
    EXPECT_NE(std::string(err).find("'D1'"), std::string::npos) << err;
    writeText(path, calibText("", "hello"));
    EXPECT_EQ(tlCalibLoad(path.c_str(), &calib, err, sizeof err), TL_EFORMAT);
    EXPECT_NE(std::string(err).find("'D1'"), std::string::npos) << err;
    writeText(path, "%YAML:1.0\n---\nimage_width: [ oops\n");
    EXPECT_EQ(tlCalibLoad(path.c_str(), &calib, err, sizeof err), TL_EFORMAT) << err;
}

TEST(CalibInstall, RejectsInvalidCalibrations)
{
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    tlCalib calib;
    tlCalibRectifiedPair(&calib, 320, 240, 300, 0.0, 120, 0); // baseline 0
    EXPECT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_EINVAL);
    tlCalibRectifiedPair(&calib, 0, 240, 300, 10, 120, 0);
    EXPECT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_EINVAL);
    tlCalibRectifiedPair(&calib, 320, 240, 300, 10, 120, 0);
    calib.M1[2] = std::nan("");
    EXPECT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_EINVAL);
    EXPECT_STRNE(tlTrackerError(tracker.get()), "");
    tlRectified geometry;
    EXPECT_EQ(tlTrackerGeometry(tracker.get(), &geometry), TL_ENOCALIB);
    // Views swapped: disparities would be negative in front of the rig.
    tlCalibRectifiedPair(&calib, 320, 240, 300, 10, 120, 0);
    calib.T[0] = +10.0;
    EXPECT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_EINVAL);
    tlCalib general = makeGeneralCalib();
    general.T[0] = -general.T[0];
    EXPECT_EQ(tlTrackerSetCalib(tracker.get(), &general), TL_EINVAL);
    EXPECT_NE(std::string(tlTrackerError(tracker.get())).find("swap"), std::string::npos);
}

TEST(CalibInstall, ImagesOfAnotherSizeAreRejected)
{
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    tlCalib calib;
    tlCalibRectifiedPair(&calib, 320, 240, 300, 10, 120, 0);
    ASSERT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS);
    cv::Mat image(200, 300, CV_8UC3, cv::Scalar(10, 20, 30));
    const tlImage view{image.cols, image.rows, static_cast<int>(image.step[0]), 3, image.data};
    EXPECT_EQ(tlTrackerSetImages(tracker.get(), &view, &view, 0.0), TL_ESIZE);
}

TEST(CalibInstall, RectifiedPairKeepsItsGeometryAndPixels)
{
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    tlCalib calib;
    tlCalibRectifiedPair(&calib, 320, 240, 310.0, 9.5, 140, 8);
    ASSERT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS) << tlTrackerError(tracker.get());
    tlRectified geometry;
    ASSERT_EQ(tlTrackerGeometry(tracker.get(), &geometry), TL_SUCCESS);
    EXPECT_EQ(geometry.focalPx, 310.0);
    EXPECT_EQ(geometry.baselineCm, 9.5);
    EXPECT_EQ(geometry.cx, calib.M1[2]);
    EXPECT_EQ(geometry.cy, calib.M1[5]);
    EXPECT_EQ(geometry.cameraHeightCm, 140.0);
    EXPECT_EQ(geometry.cameraTiltDeg, 8.0);

    // No remap: the rectified views are the input pixels themselves.
    cv::Mat left(240, 320, CV_8UC3), right(240, 320, CV_8UC3);
    cv::randu(left, 0, 256);
    cv::randu(right, 0, 256);
    const tlImage leftView{320, 240, static_cast<int>(left.step[0]), 3, left.data};
    const tlImage rightView{320, 240, static_cast<int>(right.step[0]), 3, right.data};
    ASSERT_EQ(tlTrackerSetImages(tracker.get(), &leftView, &rightView, 0.0), TL_SUCCESS);
    tlImage out;
    ASSERT_EQ(tlTrackerLeftImage(tracker.get(), &out), TL_SUCCESS);
    const cv::Mat outLeft(out.height, out.width, CV_8UC3, out.data, static_cast<size_t>(out.stride));
    EXPECT_EQ(cv::norm(outLeft, left, cv::NORM_INF), 0.0);
}

TEST(CalibInstall, GeneralRigGetsTheRectifiedBaseline)
{
    // stereoRectify rotates both cameras so the baseline lies along x: the
    // rectified baseline is |T| (to rounding, 1e-9 cm) and the new focal and
    // principal point are those of P1 (compared with OpenCV's own call).
    const tlCalib calib = makeGeneralCalib();
    TrackerPtr tracker(tlTrackerCreate(nullptr));
    ASSERT_EQ(tlTrackerSetCalib(tracker.get(), &calib), TL_SUCCESS) << tlTrackerError(tracker.get());
    tlRectified geometry;
    ASSERT_EQ(tlTrackerGeometry(tracker.get(), &geometry), TL_SUCCESS);
    const double normT = std::sqrt(calib.T[0] * calib.T[0] + calib.T[1] * calib.T[1] +
                                   calib.T[2] * calib.T[2]);
    EXPECT_NEAR(geometry.baselineCm, normT, 1e-9);
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(cv::Mat(3, 3, CV_64F, const_cast<double *>(calib.M1)),
                      cv::Mat(1, 14, CV_64F, const_cast<double *>(calib.D1)),
                      cv::Mat(3, 3, CV_64F, const_cast<double *>(calib.M2)),
                      cv::Mat(1, 14, CV_64F, const_cast<double *>(calib.D2)), cv::Size(320, 240),
                      cv::Mat(3, 3, CV_64F, const_cast<double *>(calib.R)),
                      cv::Mat(3, 1, CV_64F, const_cast<double *>(calib.T)), R1, R2, P1, P2, Q,
                      cv::CALIB_ZERO_DISPARITY, 0.0);
    EXPECT_EQ(geometry.focalPx, P1.at<double>(0, 0));
    EXPECT_EQ(geometry.cx, P1.at<double>(0, 2));
    EXPECT_EQ(geometry.cy, P1.at<double>(1, 2));
}

namespace {

const std::string kCalibDir = std::string(HOT_DATA_DIR) + "/real/calib";

// OpenCV's samples/cpp/stereo_calib.cpp, its calibration step verbatim:
// initCameraMatrix2D guesses, then stereoCalibrate with the sample's flags.
double sampleStereoRms(const hotcal::Detections &detections, const hotcal::Board &board)
{
    const std::vector<std::vector<cv::Point3f>> objectPoints(detections.left.size(),
                                                             hotcal::boardPoints(board));
    cv::Mat M1 = cv::initCameraMatrix2D(objectPoints, detections.left, detections.imageSize, 0);
    cv::Mat M2 = cv::initCameraMatrix2D(objectPoints, detections.right, detections.imageSize, 0);
    cv::Mat D1, D2, R, T, E, F;
    return cv::stereoCalibrate(
        objectPoints, detections.left, detections.right, M1, D1, M2, D2, detections.imageSize, R,
        T, E, F,
        cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_USE_INTRINSIC_GUESS |
            cv::CALIB_SAME_FOCAL_LENGTH | cv::CALIB_RATIONAL_MODEL | cv::CALIB_FIX_K3 |
            cv::CALIB_FIX_K4 | cv::CALIB_FIX_K5,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
}

} // namespace

TEST(RealChessboard, CalibratesAsWellAsOpenCvsSampleAndRectifiesRows)
{
    const std::vector<hotcal::PairFiles> pairs = hotcal::findPairs(kCalibDir);
    ASSERT_EQ(pairs.size(), 13u); // left01..14 without 10
    hotcal::Board board; // 9x6 inner corners, 2.5 cm squares
    const hotcal::Detections detections = hotcal::detectBoards(pairs, board.innerCorners, nullptr);
    ASSERT_EQ(detections.names.size(), 13u);
    EXPECT_EQ(detections.imageSize, cv::Size(640, 480));

    std::string error;
    const std::optional<hotcal::StereoResult> ours = hotcal::calibrateStereo(detections, board, &error);
    ASSERT_TRUE(ours) << error;
    const double sampleRms = sampleStereoRms(detections, board);
    std::cout << "[ measured ] rms ours " << ours->rmsPx << " px, sample flags " << sampleRms
              << " px\n";
    // "As good as the reference": at most 10% above the sample's RMS (both
    // fit the same corners; a worse model or a wrong unit shows up as more).
    EXPECT_LE(ours->rmsPx, 1.10 * sampleRms);
    EXPECT_GT(ours->rmsPx, 0.0);

    // The board's squares are 2.5 cm, so T is in cm: this rig's cameras are
    // about 8.3 cm apart (the sample reports ~3.3 squares); 5% covers fit spread.
    const double baselineCm = std::sqrt(ours->calib.T[0] * ours->calib.T[0] +
                                        ours->calib.T[1] * ours->calib.T[1] +
                                        ours->calib.T[2] * ours->calib.T[2]);
    EXPECT_NEAR(baselineCm, 8.3, 0.05 * 8.3);

    // After trackLib's rectification the same corner lies on the same row in
    // both views. Corner detection itself is good to ~0.1 px on these JPEGs;
    // 0.5 px is the usual bound for a usable rectification (disparity search
    // is along one row).
    const std::optional<double> rowError =
        hotcal::rectifiedRowError(ours->calib, pairs, board.innerCorners);
    ASSERT_TRUE(rowError);
    std::cout << "[ measured ] mean |row difference| after rectification " << *rowError << " px\n";
    EXPECT_LT(*rowError, 0.5);

    // And the unrectified pairs are not already aligned (so the check can fail):
    double rawRowError = 0;
    for (size_t i = 0; i < detections.left.size(); ++i)
        for (size_t j = 0; j < detections.left[i].size(); ++j)
            rawRowError += std::fabs(detections.left[i][j].y - detections.right[i][j].y);
    rawRowError /= static_cast<double>(detections.left.size() * detections.left[0].size());
    std::cout << "[ measured ] mean |row difference| before rectification " << rawRowError << " px\n";
    EXPECT_GT(rawRowError, 2.0 * *rowError);
}

TEST(RealChessboard, NoisyPairsStillRectifyRows)
{
    // Sensor noise (sigma 12 grey levels) and a second JPEG pass at quality 70:
    // corners get noisier, the calibration must still align rows to 0.5 px.
    const std::vector<hotcal::PairFiles> pairs = hotcal::findPairs(kCalibDir);
    std::vector<hotcal::PairFiles> noisy;
    cv::RNG rng(7);
    for (const hotcal::PairFiles &pair : pairs) {
        hotcal::PairFiles copy{pair.name, tempPath("noisy_left" + pair.name + ".jpg"),
                               tempPath("noisy_right" + pair.name + ".jpg")};
        for (const auto &[from, to] : {std::make_pair(pair.left, copy.left),
                                       std::make_pair(pair.right, copy.right)}) {
            cv::Mat image = cv::imread(from, cv::IMREAD_COLOR), noise(image.size(), CV_16SC3);
            rng.fill(noise, cv::RNG::NORMAL, 0, 12);
            cv::Mat sum;
            cv::add(image, noise, sum, cv::noArray(), CV_8UC3);
            ASSERT_TRUE(cv::imwrite(to, sum, {cv::IMWRITE_JPEG_QUALITY, 70}));
        }
        noisy.push_back(copy);
    }
    hotcal::Board board;
    const hotcal::Detections detections = hotcal::detectBoards(noisy, board.innerCorners, nullptr);
    ASSERT_GE(detections.names.size(), 10u);
    std::string error;
    const std::optional<hotcal::StereoResult> result = hotcal::calibrateStereo(detections, board, &error);
    ASSERT_TRUE(result) << error;
    const std::optional<double> rowError =
        hotcal::rectifiedRowError(result->calib, noisy, board.innerCorners);
    ASSERT_TRUE(rowError);
    std::cout << "[ measured ] noisy: pairs " << detections.names.size() << ", rms " << result->rmsPx
              << " px, row error " << *rowError << " px\n";
    EXPECT_LT(*rowError, 0.5);
}

TEST(RealChessboard, TooFewPairsIsAnError)
{
    hotcal::Detections detections;
    std::string error;
    EXPECT_FALSE(hotcal::calibrateStereo(detections, hotcal::Board{}, &error));
    EXPECT_NE(error.find("found in 0 pairs"), std::string::npos) << error;
}
