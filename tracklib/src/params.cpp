/* params.cpp - tlParamsLoad: overrides of the seed's constants from a YAML config (docs/CONFIG.md). */
#include "tracker_internal.h"

#include <opencv2/core/persistence.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

/* One configurable member: its YAML key and where it lives in tlParams. */
struct ParamKey {
    const char *name;
    int *integer; /* exactly one of the two is set */
    double *real;
};

struct Section {
    const char *name;
    std::vector<ParamKey> keys;
};

/* The trackLib sections of the config; docs/CONFIG.md documents each key. */
std::vector<Section> sectionsOf(tlParams &p)
{
    return {
        {"stereo",
         {{"block_size", &p.stereo.blockSize, nullptr},
          {"num_disparities", &p.stereo.numDisparities, nullptr},
          {"min_disparity", &p.stereo.minDisparity, nullptr},
          {"texture_threshold", &p.stereo.textureThreshold, nullptr},
          {"uniqueness_ratio", &p.stereo.uniquenessRatio, nullptr},
          {"subpixel", &p.stereo.subpixel, nullptr},
          {"range_guard", &p.stereo.rangeGuard, nullptr}}},
        {"skin",
         {{"nr_min", &p.skin.nrMin, nullptr},
          {"nr_max", &p.skin.nrMax, nullptr},
          {"ng_min", &p.skin.ngMin, nullptr},
          {"ng_max", &p.skin.ngMax, nullptr}}},
        {"locate",
         {{"width_cm", nullptr, &p.locateWidthCm},
          {"height_cm", nullptr, &p.locateHeightCm},
          {"erode", &p.locateErodeCoeff, nullptr},
          {"dilate", &p.locateDilateCoeff, nullptr},
          {"disp_tolerance", nullptr, &p.locateDispTolerance},
          {"threshold", nullptr, &p.locateThreshold},
          {"surface_band", nullptr, &p.locateSurfaceBandPx},
          {"core_side", &p.locateCoreSidePx, nullptr},
          {"shift", &p.locateShiftPx, nullptr}}},
        {"track",
         {{"erode", &p.trackErodeCoeff, nullptr},
          {"dilate", &p.trackDilateCoeff, nullptr},
          {"hist_threshold", nullptr, &p.trackHistThreshold},
          {"disp_range", nullptr, &p.trackDispRange},
          {"threshold", nullptr, &p.trackThreshold},
          {"win_extra_cm", nullptr, &p.trackWinExtraCm},
          {"occluded_win_scale", nullptr, &p.occludedWinScale}}},
        {"objects",
         {{"min_disp_diff", nullptr, &p.minDispDiff},
          {"min_dist_cm", nullptr, &p.minDistCm}}},
    };
}

/* Reads one section's map into `params`; returns "" or what is wrong. */
std::string readSection(const cv::FileNode &node, const Section &section)
{
    if (!node.isMap())
        return std::string("'") + section.name + "' must be a map of keys";
    for (cv::FileNodeIterator it = node.begin(); it != node.end(); ++it) {
        const cv::FileNode value = *it;
        const std::string key = value.name();
        const std::string qualified = std::string(section.name) + "." + key;
        const ParamKey *match = nullptr;
        for (const ParamKey &candidate : section.keys)
            if (key == candidate.name)
                match = &candidate;
        if (!match)
            return "unknown key '" + qualified + "'";
        if (match->integer) {
            if (!value.isInt())
                return "key '" + qualified + "' must be an integer";
            *match->integer = static_cast<int>(value);
        } else {
            if (!value.isInt() && !value.isReal())
                return "key '" + qualified + "' must be a number";
            const double number = static_cast<double>(value);
            if (!std::isfinite(number))
                return "key '" + qualified + "' must be finite";
            *match->real = number;
        }
    }
    return "";
}

} // namespace

int tlParamsLoad(const char *path, tlParams *params, char *err, int errLen)
{
    if (!path || !params) {
        _tlWriteError(err, errLen, "tlParamsLoad: NULL argument");
        return TL_EINVAL;
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        _tlWriteError(err, errLen, "%s: cannot open config file", path);
        return TL_EIO;
    }
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    /* OpenCV's YAML reader insists on its "%YAML:1.0" directive, which a
     * hand-written config rarely has: supply it when it is missing. */
    if (text.compare(0, 5, "%YAML") != 0)
        text = "%YAML:1.0\n" + text;
    cv::FileStorage fs;
    try {
        if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY |
                               cv::FileStorage::FORMAT_YAML)) {
            _tlWriteError(err, errLen, "%s: not a YAML config", path);
            return TL_EFORMAT;
        }
    } catch (const cv::Exception &e) {
        _tlWriteError(err, errLen, "%s: not a YAML config (%s)", path, e.err.c_str());
        return TL_EFORMAT;
    }
    /* Work on a copy so a failing file leaves `params` untouched. */
    tlParams loaded = *params;
    const std::vector<Section> sections = sectionsOf(loaded);
    const cv::FileNode root = fs.root();
    for (cv::FileNodeIterator it = root.begin(); it != root.end(); ++it) {
        const cv::FileNode node = *it;
        const std::string name = node.name();
        /* Other top-level sections (human:, board:, activity: ...) belong to
         * hmLib and the apps, which read the same file; they are not ours. */
        for (const Section &section : sections) {
            if (name != section.name)
                continue;
            const std::string problem = readSection(node, section);
            if (!problem.empty()) {
                _tlWriteError(err, errLen, "%s: %s", path, problem.c_str());
                return TL_EFORMAT;
            }
        }
    }
    *params = loaded;
    return TL_SUCCESS;
}
