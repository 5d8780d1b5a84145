// hot_scene.cpp - command line: renders a synthetic stereo scenario into a recorded-sequence directory.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "scene/scene.h"

int main(int argc, char **argv)
{
    hot::scene::SceneOptions options;
    std::string output;
    bool hard = false, quiet = false, truthMaps = false;

    CLI::App app{"hot_scene - render a synthetic stereo scene (person in a room) with its ground truth"};
    std::string known;
    for (const auto &name : hot::scene::scenarioNames()) known += (known.empty() ? "" : ", ") + name;
    app.add_option("--scenario", options.scenario, "scenario: " + known)->required();
    app.add_option("--output", output, "directory to write (calib.yml, frames.csv, left/, right/, truth)")->required();
    app.add_option("--width", options.width, "image width [px]");
    app.add_option("--height", options.height, "image height [px]");
    app.add_option("--seconds", options.seconds, "length [s] (default: the scenario's own length)");
    app.add_option("--fps", options.fps, "frame rate");
    app.add_option("--seed", options.seed, "seed of textures, noise and jitter");
    app.add_option("--skin-tone", options.skinTone, "skin tone 0 (dark) .. " + std::to_string(hot::scene::skinToneCount() - 1));
    app.add_option("--focal", options.focalPx, "focal length [px] (default 300 * width / 320)");
    app.add_option("--baseline", options.baselineCm, "baseline [cm]");
    app.add_option("--camera-height", options.cameraHeightCm, "rig height above the floor [cm]");
    app.add_option("--tilt", options.tiltDeg, "rig pitched down [deg]");
    app.add_flag("--hard", hard, "a realistic mix of the hard cases below");
    app.add_flag("--bare-forearms", options.bareForearms, "short sleeves: skin-coloured forearms");
    app.add_flag("--skin-furniture", options.skinFurniture, "skin-coloured cabinet and door near the person");
    app.add_flag("--beige-shirt", options.beigeShirt, "a shirt just outside the skin colour box");
    app.add_flag("--lighting-changes", options.lightingChanges, "slow and sudden lighting changes");
    app.add_option("--jpeg", options.jpegQuality, "write JPEG at this quality (0 = PNG)");
    app.add_flag("--motion-blur", options.motionBlur, "motion blur on moving parts");
    app.add_option("--noise", options.noiseSigma, "Gaussian sensor noise [grey levels]");
    app.add_flag("--real-lens", options.realLens, "distortion, unequal intrinsics, small rotation");
    app.add_flag("--second-person", options.secondPerson, "a second person walking in the background");
    app.add_flag("--weak-texture", options.weakTexture, "weakly textured walls");
    app.add_flag("--truth-maps", truthMaps, "also write truth_disparity/ and truth_ids/ PNGs");
    app.add_flag("--quiet", quiet, "no progress line");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        const int code = app.exit(e);
        return e.get_exit_code() == 0 ? code : 2;
    }
    if (hard) options.setHard();
    const auto &names = hot::scene::scenarioNames();
    if (std::find(names.begin(), names.end(), options.scenario) == names.end()) {
        std::cerr << "hot_scene: unknown scenario '" << options.scenario << "' (known: " << known << ")\n";
        return 2;
    }

    const auto start = std::chrono::steady_clock::now();
    const auto progress = [&](int done, int total) {
        if (quiet) return;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double rate = done / std::max(elapsed, 1e-6);
        std::fprintf(stderr, "\rhot_scene: %d/%d frames, %.1f frames/s, %.0f s left   ", done, total, rate,
                     (total - done) / rate);
        if (done == total) std::fputc('\n', stderr);
    };
    std::string error;
    const int rc = hot::scene::writeSequence(options, output, progress, &error, truthMaps);
    if (rc != 0) {
        std::cerr << "hot_scene: " << error << '\n';
        return 2;
    }
    return 0;
}
