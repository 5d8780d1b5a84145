/* main.cpp - hot_record: records a live stereo camera (or any grabber backend) into a recorded-sequence directory. */
#include "recorder.h"

#include <hal/hal.h>

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <string>

namespace {

/* Set by SIGINT/SIGTERM. A signal handler can only reach a global, and
 * sig_atomic_t is the one type it may write. */
volatile std::sig_atomic_t gStopRequested = 0;

void requestStop(int)
{
    gStopRequested = 1;
}

} // namespace

int main(int argc, char **argv)
{
    CLI::App app{"hot_record: record a stereo camera into a directory that hot_demo --input replays"};
    std::string device, output, calib, backend, pixelFormat;
    double seconds = 0.0, fps = 15.0;
    int width = 0, height = 0;
    app.add_option("--device", device,
                   "/dev/videoL,/dev/videoR (two cameras) or /dev/videoN (one side-by-side camera)")
        ->required();
    app.add_option("--output", output, "directory to write (left/, right/, frames.csv, calib.yml)")->required();
    app.add_option("--seconds", seconds, "stop after this many seconds of frames (default: until Ctrl-C)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--calib", calib, "calibration to copy into the recording as calib.yml")
        ->check(CLI::ExistingFile);
    app.add_option("--width", width, "frame width [px] (side-by-side: both views)")->check(CLI::NonNegativeNumber);
    app.add_option("--height", height, "frame height [px]")->check(CLI::NonNegativeNumber);
    app.add_option("--fps", fps, "frame rate")->check(CLI::PositiveNumber);
    app.add_option("--format", pixelFormat, "pixel format: YUYV or MJPG (default: MJPG, else YUYV)");
    app.add_option("--backend", backend, "grabber backend (default: v4l2 for two devices, sbs for one)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (backend.empty())
        backend = device.find(',') != std::string::npos ? "v4l2" : "sbs";

    halOptions options{};
    options.width = width;
    options.height = height;
    options.fps = fps;
    options.pixelFormat = pixelFormat.empty() ? nullptr : pixelFormat.c_str();
    char err[512] = "";
    halGrabber *grabber = halOpen(backend.c_str(), device.c_str(), &options, err, sizeof err);
    if (!grabber) {
        std::fprintf(stderr, "hot_record: %s\n", err);
        return 2;
    }
    hot::SequenceWriter writer;
    std::string error;
    if (!writer.open(output, calib, error)) {
        std::fprintf(stderr, "hot_record: %s\n", error.c_str());
        halClose(grabber);
        return 2;
    }
    if (halStart(grabber) != HAL_SUCCESS) {
        std::fprintf(stderr, "hot_record: %s\n", halError(grabber));
        halClose(grabber);
        return 2;
    }
    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);

    auto grab = [grabber](halPair &pair, std::string &message) {
        int code = halGrab(grabber, &pair);
        if (code < 0)
            message = halError(grabber);
        return code;
    };
    const hot::RecordResult result = hot::record(grab, writer, &gStopRequested, seconds);
    const long dropped = halDroppedFrames(grabber);
    halClose(grabber);

    std::fprintf(stderr, "hot_record: %ld frames in %s (%ld dropped unpaired, %ld corrupt)%s\n", result.written,
                 output.c_str(), dropped, result.corrupt, calib.empty() ? "; no --calib, so no calib.yml" : "");
    if (result.code != HAL_SUCCESS) {
        std::fprintf(stderr, "hot_record: %s (the %ld frames so far are kept and playable)\n",
                     result.message.c_str(), result.written);
        return 1;
    }
    return 0;
}
