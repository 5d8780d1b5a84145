// main.cpp - hot_calibrate: stereo chessboard calibration of the pairs leftNN/rightNN of a directory into calib.yml.
#include "calibrate.h"

#include <tracklib/trackLib.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace {

// Exit status for bad arguments or unusable input (CONTRACTS.md section 6).
constexpr int kExitBadInput = 2;

int fail(const std::string &message)
{
    std::cerr << "hot_calibrate: " << message << "\n";
    return kExitBadInput;
}

} // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Stereo chessboard calibration: writes calib.yml (T in cm) from the pairs "
                 "leftNN/rightNN (.png/.jpg) of DIR."};
    std::string boardText = "9x6";
    double squareCm = 2.5;
    std::string output = "calib.yml";
    std::string directory;
    double cameraHeightCm = 120.0, cameraTiltDeg = 0.0;
    app.add_option("--board", boardText, "inner corners per row x per column, e.g. 9x6")
        ->capture_default_str();
    app.add_option("--square-cm", squareCm, "side of a board square [cm]")
        ->capture_default_str();
    app.add_option("--output", output, "calibration file to write")->capture_default_str();
    app.add_option("--camera-height-cm", cameraHeightCm, "rig height above the floor [cm]")
        ->capture_default_str();
    app.add_option("--camera-tilt-deg", cameraTiltDeg, "rig pitch, positive looking down [deg]")
        ->capture_default_str();
    app.add_option("DIR", directory, "directory of the stereo pairs")->required();
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp &e) {
        return app.exit(e);
    } catch (const CLI::ParseError &e) {
        // One line on stderr, exit 2, whatever CLI11 would have printed.
        return fail(e.what());
    }

    const std::optional<cv::Size> innerCorners = hotcal::parseBoardSize(boardText);
    if (!innerCorners)
        return fail("--board must be COLSxROWS of inner corners (e.g. 9x6), got '" + boardText + "'");
    if (!(squareCm > 0) || !std::isfinite(squareCm))
        return fail("--square-cm must be a positive length in cm");
    std::error_code code;
    if (!std::filesystem::is_directory(directory, code))
        return fail("no such directory: " + directory);
    const std::vector<hotcal::PairFiles> pairs = hotcal::findPairs(directory);
    if (pairs.empty())
        return fail("no leftNN/rightNN image pairs in " + directory);

    hotcal::Board board;
    board.innerCorners = *innerCorners;
    board.squareCm = squareCm;
    std::string detectionError;
    const hotcal::Detections detections = hotcal::detectBoards(
        pairs, board.innerCorners,
        [](const std::string &name, bool found) {
            std::cerr << "pair " << name << ": " << (found ? "found" : "not found") << "\n";
        },
        &detectionError);
    std::string calibrationError;
    std::optional<hotcal::StereoResult> result =
        hotcal::calibrateStereo(detections, board, &calibrationError);
    if (!result) {
        if (!detectionError.empty())
            calibrationError += " (" + detectionError + ")";
        return fail(calibrationError);
    }
    result->calib.cameraHeightCm = cameraHeightCm;
    result->calib.cameraTiltDeg = cameraTiltDeg;

    char error[512];
    if (tlCalibSave(output.c_str(), &result->calib, error, sizeof error) != TL_SUCCESS)
        return fail(error);
    const std::optional<double> rowError =
        hotcal::rectifiedRowError(result->calib, pairs, board.innerCorners);
    if (!rowError)
        return fail("the rectified views lost the board in every pair: the calibration is unusable");

    std::printf("pairs_used: %zu of %zu\n", detections.names.size(), pairs.size());
    std::printf("wrote: %s\n", output.c_str());
    std::printf("rms_px: %.4f\n", result->rmsPx);
    std::printf("row_error_px: %.4f\n", *rowError);
    return 0;
}
