// sequence.cpp - writeSequence: a rendered scene as a recorded-sequence directory (CONTRACTS.md section 4) plus its truth.
#include "scene/scene.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

namespace hot::scene {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d &v) { return json::array({v.x(), v.y(), v.z()}); }

json objectJson(const ObjectTruth &o)
{
    return {{"x", o.world.x()}, {"y", o.world.y()}, {"z", o.world.z()}, {"u", o.u},
            {"v", o.v},         {"d", o.d},         {"visibility", o.visibility},
            {"visible_skin", vec(o.visibleSkin)}, {"visible_skin_pixels", o.visibleSkinPixels}};
}

json truthJson(const Frame &frame)
{
    json j = {{"frame", frame.index},
              {"t_ms", frame.tMs},
              {"head", objectJson(frame.truth.head)},
              {"right_hand", objectJson(frame.truth.rightHand)},
              {"left_hand", objectJson(frame.truth.leftHand)},
              {"right_shoulder", vec(frame.truth.rightShoulder)},
              {"left_shoulder", vec(frame.truth.leftShoulder)},
              {"right_arm_direction", vec(frame.truth.rightArmDirection)}};
    if (frame.truth.pointingTarget) j["pointing_target"] = vec(*frame.truth.pointingTarget);
    return j;
}

/// The CONTRACTS.md section 3 projection angles of m = end - start [deg].
json motionJson(const MotionTruth &m)
{
    const Eigen::Vector3d d = m.end - m.start;
    const auto deg = [](double rad) { return rad * 180.0 / M_PI; };
    return {{"object", m.object},
            {"start_ms", m.startMs},
            {"end_ms", m.endMs},
            {"start", vec(m.start)},
            {"end", vec(m.end)},
            {"linear", m.linear},
            {"axy", deg(std::atan2(d.y(), d.x()))},
            {"axz", deg(std::atan2(d.z(), d.x()))},
            {"ayz", deg(std::atan2(d.z(), d.y()))}};
}

int fail(std::string *error, int code, const std::string &message)
{
    if (error) *error = message;
    return code;
}

}  // namespace

int writeSequence(const SceneOptions &options, const std::string &dir, const ProgressFn &progress,
                  std::string *error, bool truthMaps)
{
    std::optional<SceneRenderer> renderer;
    try {
        renderer.emplace(options);
    } catch (const std::invalid_argument &e) {
        return fail(error, -1, e.what());
    }
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(fs::path(dir) / "left", ec);
    if (!ec) fs::create_directories(fs::path(dir) / "right", ec);
    if (!ec && truthMaps) fs::create_directories(fs::path(dir) / "truth_disparity", ec);
    if (!ec && truthMaps) fs::create_directories(fs::path(dir) / "truth_ids", ec);
    if (ec) return fail(error, -2, "cannot create " + dir + ": " + ec.message());
    if (!renderer->calibration().save((fs::path(dir) / "calib.yml").string()))
        return fail(error, -2, "cannot write " + (fs::path(dir) / "calib.yml").string());

    std::ofstream framesCsv(fs::path(dir) / "frames.csv");
    std::ofstream truthJsonl(fs::path(dir) / "truth.jsonl");
    if (!framesCsv || !truthJsonl) return fail(error, -2, "cannot write frames.csv / truth.jsonl in " + dir);
    framesCsv << "index,t_ms\n";

    const bool jpeg = options.jpegQuality > 0;
    const std::vector<int> params =
        jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, options.jpegQuality} : std::vector<int>{};
    const int total = renderer->frameCount();
    for (int i = 0; i < total; ++i) {
        // renderUncompressed + imwrite at the quality = render()'s JPEG round trip
        const Frame frame = renderer->renderUncompressed(i);
        char name[32];
        std::snprintf(name, sizeof name, "%06d.%s", i, jpeg ? "jpg" : "png");
        const fs::path leftPath = fs::path(dir) / "left" / name, rightPath = fs::path(dir) / "right" / name;
        if (!cv::imwrite(leftPath.string(), frame.left, params) || !cv::imwrite(rightPath.string(), frame.right, params))
            return fail(error, -2, "cannot write " + leftPath.string());
        if (truthMaps) {
            char mapName[32];
            std::snprintf(mapName, sizeof mapName, "%06d.png", i);
            cv::Mat disparity16;
            frame.truthDisparity.convertTo(disparity16, CV_16U, 256.0);  // 1/256 px steps, up to 255 px
            if (!cv::imwrite((fs::path(dir) / "truth_disparity" / mapName).string(), disparity16) ||
                !cv::imwrite((fs::path(dir) / "truth_ids" / mapName).string(), frame.truthObjectId))
                return fail(error, -2, std::string("cannot write the truth maps of frame ") + mapName);
        }
        char tMs[32];
        std::snprintf(tMs, sizeof tMs, "%.3f", frame.tMs);
        framesCsv << i << ',' << tMs << '\n';
        truthJsonl << truthJson(frame).dump() << '\n';
        if (progress) progress(i + 1, total);
    }
    json segments = json::array();
    for (const MotionTruth &m : renderer->motions()) segments.push_back(motionJson(m));
    std::ofstream segmentsFile(fs::path(dir) / "segments.json");
    segmentsFile << segments.dump(2) << '\n';
    framesCsv.flush();
    truthJsonl.flush();
    if (!framesCsv || !truthJsonl || !segmentsFile) return fail(error, -2, "write error in " + dir);
    return 0;
}

}  // namespace hot::scene
