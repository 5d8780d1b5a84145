// main.cpp - hot_demo: replays a recorded stereo sequence (or runs live cameras) through
// trackLib and hmLib, and writes the model stream, the overlay and the activity plot.
#include "activity_plot.h"
#include "overlay.h"
#include "pipeline.h"
#include "progress.h"
#include "stream.h"

#include <hal/hal.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hot::demo;

namespace {

constexpr int kExitBadInput = 2; // bad arguments, unreadable input, a camera that cannot be opened
constexpr int kExitRunFailed = 1; // failed mid-run (camera unplugged, output unwritable): outputs so far kept

// Set by SIGINT/SIGTERM so a live run ends cleanly (the one global: a signal
// handler can reach nothing else).
volatile std::sig_atomic_t gStop = 0;
void onSignal(int)
{
    gStop = 1;
}

int fail(const std::string &message, int code = kExitBadInput)
{
    std::cerr << "hot_demo: " << message << '\n';
    return code;
}

cv::Mat matOf(const halImage &image)
{
    return cv::Mat(image.height, image.width, CV_8UC3, image.data,
                   static_cast<size_t>(image.stride));
}

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

double percentile(std::vector<double> values, double q)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const size_t index = std::min(values.size() - 1,
                                  static_cast<size_t>(q * static_cast<double>(values.size() - 1) + 0.5));
    return values[index];
}

struct Options {
    std::string input, device, backend, calib, json, overlay, activityPlot, config;
    bool stats = false, window = false, quiet = false;
    double fps = 15.0;
    double seconds = 0.0;
};

} // namespace

int main(int argc, char **argv)
{
    Options opt;
    CLI::App app{"hot_demo - H.O.T. human tracking on a recorded stereo sequence or live cameras"};
    auto *inputOpt = app.add_option("--input", opt.input, "recorded sequence directory (CONTRACTS.md section 4)");
    auto *deviceOpt = app.add_option("--device", opt.device,
                                     "live cameras: /dev/videoL,/dev/videoR, or one side-by-side device");
    inputOpt->excludes(deviceOpt);
    app.add_option("--backend", opt.backend,
                   "live grabber backend (default: v4l2 for two devices, sbs for one; "
                   "\"template\" is a synthetic camera whose --device is a frame count)")
        ->needs(deviceOpt);
    app.add_option("--calib", opt.calib, "calibration (default: DIR/calib.yml)");
    app.add_option("--json", opt.json, "model stream, one JSON line per frame (- for stdout)");
    app.add_option("--overlay", opt.overlay, "overlay video (FILE.avi, MJPG) or directory of PNGs");
    app.add_option("--activity-plot", opt.activityPlot, "activity graphs as a PNG");
    app.add_option("--config", opt.config, "YAML overriding the defaults (docs/CONFIG.md)");
    app.add_flag("--stats", opt.stats, "print frame count and timings as one JSON line on stderr");
    app.add_option("--fps", opt.fps, "frame spacing for a recording without frames.csv (default 15)")
        ->check(CLI::PositiveNumber);
    app.add_flag("--window", opt.window, "live: show the overlay in a window");
    app.add_option("--seconds", opt.seconds, "live: stop after this many seconds")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--quiet", opt.quiet, "no progress line");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp &e) {
        return app.exit(e);
    } catch (const CLI::ParseError &e) {
        return fail(std::string(e.what()) + " (see --help)");
    }
    if (opt.input.empty() && opt.device.empty())
        return fail("give --input DIR (a recorded sequence) or --device /dev/videoL,/dev/videoR");
    const bool live = !opt.device.empty();

    // Input and calibration, checked before anything is written.
    if (!live) {
        if (!fs::is_directory(opt.input))
            return fail("no such directory: " + opt.input);
        if (opt.calib.empty())
            opt.calib = (fs::path(opt.input) / "calib.yml").string();
    }
    if (opt.calib.empty())
        return fail("live cameras need --calib FILE (make one with hot_calibrate)");
    tlCalib calib;
    char message[512] = "";
    if (tlCalibLoad(opt.calib.c_str(), &calib, message, sizeof message) != 0)
        return fail(message);
    DemoConfig config;
    std::string error;
    if (!opt.config.empty() && !loadDemoConfig(opt.config, config, error))
        return fail(error);

    halOptions halOpts{};
    halOpts.fps = opt.fps;
    std::string backend = "replay";
    if (live)
        backend = !opt.backend.empty() ? opt.backend
                  : opt.device.find(',') != std::string::npos ? "v4l2"
                                                              : "sbs";
    // Ask the cameras for the calibrated size; a side-by-side frame holds both views.
    halOpts.width = live ? calib.imageWidth * (backend == "sbs" ? 2 : 1) : 0;
    halOpts.height = live ? calib.imageHeight : 0;
    halGrabber *grabber =
        halOpen(backend.c_str(), live ? opt.device.c_str() : opt.input.c_str(), &halOpts, message,
                sizeof message);
    if (!grabber)
        return fail(message); // names the device: no such device, permission denied, no format
    std::unique_ptr<halGrabber, void (*)(halGrabber *)> grabberGuard(grabber, halClose);
    if (halStart(grabber) != 0)
        return fail(halError(grabber));

    Pipeline pipeline(calib, config);
    if (!pipeline.ok())
        return fail(opt.calib + ": " + pipeline.error());

    std::ofstream jsonFile;
    std::ostream *jsonOut = nullptr;
    if (opt.json == "-") {
        jsonOut = &std::cout;
    } else if (!opt.json.empty()) {
        jsonFile.open(opt.json);
        if (!jsonFile)
            return fail("cannot write " + opt.json);
        jsonOut = &jsonFile;
    }
    const bool wantOverlay = !opt.overlay.empty() || opt.window;
    OverlayRenderer overlay(config.board);
    OverlayWriter overlayWriter;
    if (!opt.overlay.empty() && !overlayWriter.open(opt.overlay, opt.fps, error))
        return fail(error);

    if (opt.window) {
        // Without a display OpenCV's Qt backend aborts the process (no
        // exception to catch), and an OpenCV built without a GUI throws:
        // find out before the first frame.
        if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") &&
            !std::getenv("QT_QPA_PLATFORM"))
            return fail("--window needs a display (DISPLAY is not set); use --overlay FILE.avi");
        try {
            cv::namedWindow("hot_demo", cv::WINDOW_AUTOSIZE);
        } catch (const cv::Exception &e) {
            return fail("--window: cannot open a window (no display?): " + e.msg);
        }
    }
    if (live) {
        std::signal(SIGINT, onSignal);
        std::signal(SIGTERM, onSignal);
    }
    ProgressLine progress(halFrameCount(grabber), !opt.quiet);
    std::vector<double> processMs;
    double decodeMs = 0.0;
    long frames = 0, skipped = 0;
    double firstMs = -1.0;
    bool sizeChecked = false;
    int status = 0;

    while (!gStop) {
        halPair pair{};
        const auto grabStart = std::chrono::steady_clock::now();
        const int code = halGrab(grabber, &pair);
        decodeMs += millisecondsSince(grabStart);
        if (code == HAL_EOF)
            break;
        if (code == HAL_ECORRUPT || code == HAL_EFORMAT) {
            // A bad frame mid-sequence: say so in the stream and go on.
            FrameReport report;
            report.frame = pair.index;
            report.tMs = pair.tMs;
            report.skipped = halError(grabber);
            std::cerr << "hot_demo: frame " << pair.index << " skipped: " << report.skipped << '\n';
            if (jsonOut)
                writeJsonLine(*jsonOut, report);
            ++skipped;
            continue;
        }
        if (code != 0) {
            // Unplugged or stalled camera: end here; the stream, overlay and
            // plot keep every frame processed so far.
            status = fail(std::string(halError(grabber)) +
                              (live ? " (stopped after " + std::to_string(frames + skipped) +
                                          " frames; the outputs so far are complete)"
                                    : ""),
                          live ? kExitRunFailed : kExitBadInput);
            break;
        }
        if (!sizeChecked) {
            if (pair.left.width != calib.imageWidth || pair.left.height != calib.imageHeight)
                return fail(opt.calib + " is for " + std::to_string(calib.imageWidth) + "x" +
                            std::to_string(calib.imageHeight) + " images but the frames are " +
                            std::to_string(pair.left.width) + "x" +
                            std::to_string(pair.left.height));
            sizeChecked = true;
        }
        if (firstMs < 0)
            firstMs = pair.tMs;
        if (live && opt.seconds > 0 && pair.tMs - firstMs >= opt.seconds * 1000.0) // as hot_record: 2 s at 15 fps = 30 frames
            break;

        FrameReport report;
        const auto processStart = std::chrono::steady_clock::now();
        const bool processed =
            pipeline.process(pair.index, pair.tMs, matOf(pair.left), matOf(pair.right), report);
        processMs.push_back(millisecondsSince(processStart));
        if (!processed) {
            report = FrameReport{};
            report.frame = pair.index;
            report.tMs = pair.tMs;
            report.skipped = pipeline.error();
            ++skipped;
        }
        if (jsonOut)
            writeJsonLine(*jsonOut, report);
        if (wantOverlay && processed) {
            const cv::Mat annotated = overlay.render(pipeline.rectifiedLeft(), report);
            if (!opt.overlay.empty() && !overlayWriter.write(annotated, error)) {
                status = fail(error, kExitRunFailed);
                break;
            }
            if (opt.window) {
                cv::imshow("hot_demo", annotated);
                if ((cv::waitKey(1) & 0xff) == 27)
                    break;
            }
        }
        ++frames;
        progress.update(frames + skipped);
    }
    progress.finish(frames + skipped);
    overlayWriter.close();

    if (!opt.activityPlot.empty()) {
        if (!cv::imwrite(opt.activityPlot, renderActivityPlot(pipeline.history())))
            status = fail("cannot write " + opt.activityPlot, kExitRunFailed);
    }
    if (opt.stats) {
        const double mean =
            processMs.empty() ? 0.0
                              : std::accumulate(processMs.begin(), processMs.end(), 0.0) /
                                    static_cast<double>(processMs.size());
        nlohmann::json stats = {{"frames", frames},
                                {"skipped", skipped},
                                {"process_ms_mean", mean},
                                {"process_ms_p95", percentile(processMs, 0.95)},
                                {"decode_ms_total", decodeMs},
                                {"decode_ms_mean", (frames + skipped) ? decodeMs / (frames + skipped) : 0.0},
                                {"hand_swaps", pipeline.human().handSwaps()}};
        std::cerr << stats.dump() << '\n';
    }
    if (frames == 0 && skipped == 0 && status == 0)
        return fail("no frames in " + (live ? opt.device : opt.input));
    return status;
}
