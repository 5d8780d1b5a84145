/* recorder.cpp - the recorded-sequence writer and the grab-and-write loop of hot_record. */
#include "recorder.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string_view>
#include <system_error>

namespace hot {
namespace fs = std::filesystem;

namespace {

std::string sixDigits(long index)
{
    char name[16];
    std::snprintf(name, sizeof name, "%06ld", index);
    return name;
}

cv::Mat matOf(const halImage &image)
{
    return cv::Mat(image.height, image.width, CV_8UC3, image.data, static_cast<size_t>(image.stride));
}

} // namespace

bool SequenceWriter::open(const std::string &directory, const std::string &calibFile, std::string &error)
{
    directory_ = directory;
    std::error_code ec;
    if (fs::exists(fs::path(directory) / "frames.csv", ec)) {
        error = directory + " already holds a recording (frames.csv); choose another --output";
        return false;
    }
    for (const char *side : {"left", "right"})
        if (!fs::create_directories(fs::path(directory) / side, ec) && ec) {
            error = "cannot create " + (fs::path(directory) / side).string() + ": " + ec.message();
            return false;
        }
    if (!calibFile.empty()) {
        if (!fs::copy_file(calibFile, fs::path(directory) / "calib.yml", fs::copy_options::overwrite_existing, ec)) {
            error = "cannot copy calibration " + calibFile + ": " + ec.message();
            return false;
        }
    }
    csv_.open(fs::path(directory) / "frames.csv", std::ios::out | std::ios::trunc);
    csv_ << "index,t_ms\n" << std::flush;
    if (!csv_) {
        error = "cannot write " + (fs::path(directory) / "frames.csv").string();
        return false;
    }
    return true;
}

bool SequenceWriter::write(const halPair &pair, std::string &error)
{
    if (!pair.left.data || !pair.right.data || pair.left.channels != 3 || pair.right.channels != 3) {
        error = "frame " + std::to_string(pair.index) + " has no 8-bit BGR images";
        return false;
    }
    // PNG, lossless, at compression 1: fast enough for two 640x480 views at
    // 15 fps on one core, and the tracker sees exactly what the camera gave.
    const std::vector<int> png = {cv::IMWRITE_PNG_COMPRESSION, 1};
    const std::string name = sixDigits(written_) + ".png";
    for (const char *side : {"left", "right"}) {
        const halImage &image = std::string(side) == "left" ? pair.left : pair.right;
        const fs::path file = fs::path(directory_) / side / name;
        bool ok = false;
        try {
            ok = cv::imwrite(file.string(), matOf(image), png);
        } catch (const cv::Exception &) {
            ok = false;
        }
        if (!ok) {
            error = "cannot write " + file.string() + " (disk full?)";
            return false;
        }
    }
    // t_ms as the shortest text that reads back to the same double, so a
    // replay sees exactly the times the live run saw (a camera's microsecond
    // stamps stay short: 12345.678).
    char tMs[32];
    const auto written = std::to_chars(tMs, tMs + sizeof tMs, pair.tMs);
    csv_ << written_ << ',' << std::string_view(tMs, static_cast<size_t>(written.ptr - tMs)) << '\n'
         << std::flush;
    if (!csv_) {
        error = "cannot append to " + (fs::path(directory_) / "frames.csv").string();
        return false;
    }
    ++written_;
    return true;
}

RecordResult record(const std::function<int(halPair &, std::string &)> &grab, SequenceWriter &writer,
                    const volatile std::sig_atomic_t *stop, double maxSeconds)
{
    RecordResult result;
    bool haveFirst = false;
    double firstMs = 0.0;
    while (!(stop && *stop)) {
        halPair pair{};
        std::string message;
        const int code = grab(pair, message);
        if (code == HAL_EOF)
            break;
        if (code == HAL_ECORRUPT) {
            ++result.corrupt;
            continue;
        }
        if (code != HAL_SUCCESS) {
            result.code = code;
            result.message = message;
            break;
        }
        if (!haveFirst) {
            haveFirst = true;
            firstMs = pair.tMs;
        }
        // Source time, not the wall clock: a replayed or synthetic source
        // records the same length however fast it runs.
        if (maxSeconds > 0.0 && pair.tMs - firstMs >= maxSeconds * 1000.0)
            break;
        if (!writer.write(pair, message)) {
            result.code = HAL_EIO;
            result.message = message;
            break;
        }
    }
    result.written = writer.framesWritten();
    return result;
}

} // namespace hot
