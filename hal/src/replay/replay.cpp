/* replay.cpp - the file-replay backend: plays a recorded-sequence directory (CONTRACTS.md section 4). */
#include "../backend.h"

#include <opencv2/imgcodecs.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <vector>

namespace hal {
namespace {

namespace fs = std::filesystem;

/* One frame of the sequence: its index, recorded time and the two image
 * files, as names relative to the sequence directory ("left/000003.png"). */
struct ReplayFrame {
    long index;
    double tMs;
    std::string leftName;
    std::string rightName;
};

/* The image extensions CONTRACTS.md allows, in the order they are looked for. */
const char *const kImageExtensions[] = {".png", ".jpg", ".jpeg"};

constexpr double kDefaultFps = 15.0;

std::string sixDigits(long index)
{
    char name[32];
    std::snprintf(name, sizeof name, "%06ld", index);
    return name;
}

/* Parses "000123" (six digits, nothing else) into 123; false otherwise. */
bool parseFrameStem(const std::string &stem, long &index)
{
    if (stem.size() != 6)
        return false;
    for (char c : stem)
        if (c < '0' || c > '9')
            return false;
    index = std::strtol(stem.c_str(), nullptr, 10);
    return true;
}

bool isImageExtension(const std::string &extension)
{
    for (const char *known : kImageExtensions)
        if (extension == known)
            return true;
    return false;
}

/* Strict number parsing: the whole field must be a number (std::stod would
 * accept "12abc", which would hide a malformed row). */
bool parseDouble(const std::string &text, double &value)
{
    if (text.empty())
        return false;
    char *end = nullptr;
    errno = 0;
    value = std::strtod(text.c_str(), &end);
    return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

bool parseLong(const std::string &text, long &value)
{
    if (text.empty())
        return false;
    char *end = nullptr;
    errno = 0;
    value = std::strtol(text.c_str(), &end, 10);
    return errno == 0 && end == text.c_str() + text.size();
}

std::string trimmed(std::string text)
{
    const char *space = " \t\r\n";
    size_t first = text.find_first_not_of(space);
    if (first == std::string::npos)
        return "";
    size_t last = text.find_last_not_of(space);
    return text.substr(first, last - first + 1);
}

class ReplayBackend final : public Backend {
public:
    int open(const std::string &source, const halOptions &options) override
    {
        directory_ = source;
        std::error_code ec;
        if (!fs::is_directory(directory_, ec))
            return fail(HAL_ENODEV, "no such sequence directory " + source);
        for (const char *side : {"left", "right"})
            if (!fs::is_directory(directory_ / side, ec))
                return fail(HAL_ENODEV, "missing directory " + (directory_ / side).string());

        const fs::path csvPath = directory_ / "frames.csv";
        int code = fs::exists(csvPath, ec) ? readFramesCsv(csvPath) : listLeftDirectory(options.fps);
        if (code != HAL_SUCCESS)
            return code;
        if (frames_.empty())
            return fail(HAL_EFORMAT, "no frames in " + source);
        return findImages();
    }

    int start() override { return HAL_SUCCESS; }

    int grab(halPair &pair) override
    {
        pair = halPair{};
        if (next_ >= frames_.size())
            return HAL_EOF;
        const ReplayFrame &frame = frames_[next_++];
        pair.index = frame.index;
        pair.tMs = frame.tMs;

        // IMREAD_COLOR turns grey and 16-bit files into 8-bit BGR, the one
        // layout halImage promises.
        left_ = cv::imread((directory_ / frame.leftName).string(), cv::IMREAD_COLOR);
        if (left_.empty())
            return fail(HAL_ECORRUPT, "corrupt image " + frame.leftName);
        right_ = cv::imread((directory_ / frame.rightName).string(), cv::IMREAD_COLOR);
        if (right_.empty())
            return fail(HAL_ECORRUPT, "corrupt image " + frame.rightName);
        if (left_.size() != right_.size()) {
            std::ostringstream message;
            message << "size mismatch in frame " << frame.index << ": " << frame.leftName << " is "
                    << left_.cols << "x" << left_.rows << ", " << frame.rightName << " is "
                    << right_.cols << "x" << right_.rows;
            return fail(HAL_EFORMAT, message.str());
        }
        pair.left = view(left_);
        pair.right = view(right_);
        return HAL_SUCCESS;
    }

    int stop() override { return HAL_SUCCESS; }

    long frameCount() const override { return static_cast<long>(frames_.size()); }

private:
    static halImage view(cv::Mat &image)
    {
        return halImage{image.cols, image.rows, static_cast<int>(image.step[0]), image.channels(),
                        image.data};
    }

    /* frames.csv: header "index,t_ms", then one "index,t_ms" row per frame,
     * indexes increasing, times non-decreasing. Blank lines are ignored. */
    int readFramesCsv(const fs::path &csvPath)
    {
        std::ifstream csv(csvPath);
        if (!csv)
            return fail(HAL_EFORMAT, "cannot read " + csvPath.string());
        std::string line;
        int lineNumber = 0;
        bool sawHeader = false;
        while (std::getline(csv, line)) {
            ++lineNumber;
            line = trimmed(line);
            if (line.empty())
                continue;
            const std::string where = csvPath.string() + " line " + std::to_string(lineNumber);
            if (!sawHeader) {
                if (line != "index,t_ms")
                    return fail(HAL_EFORMAT, where + ": expected header 'index,t_ms', got '" + line + "'");
                sawHeader = true;
                continue;
            }
            size_t comma = line.find(',');
            long index = 0;
            double tMs = 0.0;
            if (comma == std::string::npos || !parseLong(trimmed(line.substr(0, comma)), index) ||
                !parseDouble(trimmed(line.substr(comma + 1)), tMs) || index < 0 || index > 999999)
                return fail(HAL_EFORMAT, where + ": malformed row '" + line + "' (want index,t_ms)");
            if (!frames_.empty() && index <= frames_.back().index)
                return fail(HAL_EFORMAT, where + ": frame index " + std::to_string(index) +
                                             " does not increase");
            if (!frames_.empty() && tMs < frames_.back().tMs)
                return fail(HAL_EFORMAT, where + ": t_ms decreasing (" + std::to_string(tMs) +
                                             " after " + std::to_string(frames_.back().tMs) + ")");
            frames_.push_back(ReplayFrame{index, tMs, "", ""});
        }
        if (!sawHeader)
            return fail(HAL_EFORMAT, csvPath.string() + " is empty (no header 'index,t_ms')");
        return HAL_SUCCESS;
    }

    /* Without frames.csv: every NNNNNN.{png,jpg,jpeg} of left/, spaced by fps. */
    int listLeftDirectory(double fps)
    {
        const double spacingMs = 1000.0 / (fps > 0.0 ? fps : kDefaultFps);
        std::map<long, bool> indexes; // sorted and unique
        std::error_code ec;
        for (const fs::directory_entry &entry : fs::directory_iterator(directory_ / "left", ec)) {
            long index = 0;
            if (isImageExtension(entry.path().extension().string()) &&
                parseFrameStem(entry.path().stem().string(), index))
                indexes[index] = true;
        }
        if (ec)
            return fail(HAL_EIO, "cannot list " + (directory_ / "left").string() + ": " + ec.message());
        for (const auto &item : indexes)
            frames_.push_back(ReplayFrame{item.first, item.first * spacingMs, "", ""});
        return HAL_SUCCESS;
    }

    /* Resolves each frame's two files now, so a missing one is reported at
     * open rather than halfway through a run. */
    int findImages()
    {
        for (ReplayFrame &frame : frames_) {
            for (const char *side : {"left", "right"}) {
                std::string found;
                std::error_code ec;
                for (const char *extension : kImageExtensions) {
                    std::string name = std::string(side) + "/" + sixDigits(frame.index) + extension;
                    if (fs::is_regular_file(directory_ / name, ec)) {
                        found = name;
                        break;
                    }
                }
                if (found.empty())
                    return fail(HAL_ENODEV, "missing image " + std::string(side) + "/" +
                                                sixDigits(frame.index) + ".png|.jpg|.jpeg for frame " +
                                                std::to_string(frame.index) + " in " + directory_.string());
                (std::string(side) == "left" ? frame.leftName : frame.rightName) = found;
            }
        }
        return HAL_SUCCESS;
    }

    fs::path directory_;
    std::vector<ReplayFrame> frames_;
    size_t next_ = 0;
    cv::Mat left_, right_; // the images of the last grab, viewed by the halPair
};

} // namespace

std::unique_ptr<Backend> makeReplayBackend()
{
    return std::make_unique<ReplayBackend>();
}

} // namespace hal
