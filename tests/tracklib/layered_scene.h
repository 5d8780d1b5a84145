// layered_scene.h - test support: renders rectified stereo pairs of fronto-parallel textured layers with exact truth.
//
// Each layer is a rectangle or an ellipse in the LEFT image at a constant
// disparity d, painted with a base colour modulated by a brightness texture
// (which keeps the normalised colour). The right image shows the same layer
// point at u - d: texture and outline live in the layer's own coordinates, so
// sub-pixel disparities are exact. Layers are painted far to near (small d
// first), so nearer layers occlude farther ones in both views. Optional
// Gaussian noise and JPEG re-encoding make the pair look like a real camera's.
#ifndef HOT_TESTS_TRACKLIB_LAYERED_SCENE_H
#define HOT_TESTS_TRACKLIB_LAYERED_SCENE_H

#include <tracklib/tlOpenCV.h>
#include <tracklib/trackLib.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace hot_test {

struct Layer {
    enum Shape { kRectangle, kEllipse };
    Shape shape = kRectangle;
    double centreU = 0.0, centreV = 0.0;     // centre in the left image [px]
    double halfWidth = 10.0, halfHeight = 10.0; // half extents [px]; a pixel centre is inside when |u - centreU| <= halfWidth (rectangle)
    double disparity = 10.0;                 // u_left - u_right [px]
    cv::Vec3d colourBgr{128, 128, 128};      // base colour (brightest texture value)
    double textureContrast = 0.5;            // brightness in [1 - contrast, 1]
    double textureCellPx = 2.5;              // size of a texture cell [px]
    unsigned textureSeed = 1;
};

// A textured rectangle or ellipse layer centred on (u, v) [px].
inline Layer rectangle(double u, double v, double halfWidth, double halfHeight, double disparity, cv::Vec3d colour,
                       unsigned seed)
{
    Layer layer;
    layer.centreU = u;
    layer.centreV = v;
    layer.halfWidth = halfWidth;
    layer.halfHeight = halfHeight;
    layer.disparity = disparity;
    layer.colourBgr = colour;
    layer.textureSeed = seed;
    return layer;
}
inline Layer ellipse(double u, double v, double halfWidth, double halfHeight, double disparity, cv::Vec3d colour,
                     unsigned seed)
{
    Layer layer = rectangle(u, v, halfWidth, halfHeight, disparity, colour, seed);
    layer.shape = Layer::kEllipse;
    return layer;
}

// Owners of trackLib's tracker and object handles in the tests.
struct TrackerDeleter {
    void operator()(tlTracker *tracker) const { tlTrackerDestroy(tracker); }
};
struct ObjectDeleter {
    void operator()(tlObject *object) const { tlObjectDestroy(object); }
};
using TrackerPtr = std::unique_ptr<tlTracker, TrackerDeleter>;
using ObjectPtr = std::unique_ptr<tlObject, ObjectDeleter>;

struct LayeredScene {
    int width = 320, height = 240;
    std::vector<Layer> layers;
    double noiseSigma = 0.0; // Gaussian noise per channel [grey levels]
    int jpegQuality = 0;     // > 0: both views re-encoded as JPEG at this quality
    unsigned noiseSeed = 7;
};

// A colour of normalised chromaticity (nr, ng) on the 0-255 scale whose
// R + G + B is `sum` (the same skin tone in dark and light skin differs only
// in `sum`).
inline cv::Vec3d colourFromChromaticity(double nr, double ng, double sum)
{
    const double red = nr * sum / 255.0, green = ng * sum / 255.0;
    return cv::Vec3d(sum - red - green, green, red);
}

// A layer covering the whole frame (a wall), at disparity `disparity`.
inline Layer wallLayer(const LayeredScene &scene, double disparity, cv::Vec3d colourBgr,
                       unsigned seed)
{
    Layer wall;
    wall.centreU = scene.width / 2.0;
    wall.centreV = scene.height / 2.0;
    wall.halfWidth = scene.width / 2.0 + disparity + 2.0;
    wall.halfHeight = scene.height / 2.0 + 2.0;
    wall.disparity = disparity;
    wall.colourBgr = colourBgr;
    wall.textureContrast = 0.6;
    wall.textureSeed = seed;
    return wall;
}

namespace detail {

// Paints `layer` into `view`, seen shifted left by `shift` pixels (0 for the
// left view, the layer's disparity for the right one).
inline void paintLayer(const Layer &layer, double shift, cv::Mat &view)
{
    const double left = layer.centreU - layer.halfWidth, top = layer.centreV - layer.halfHeight;
    // Texture grid in layer coordinates, sampled bilinearly (cv::remap).
    const int cellsX = static_cast<int>(std::ceil(2.0 * layer.halfWidth / layer.textureCellPx)) + 3;
    const int cellsY = static_cast<int>(std::ceil(2.0 * layer.halfHeight / layer.textureCellPx)) + 3;
    cv::Mat texture(cellsY, cellsX, CV_32F);
    cv::RNG rng(layer.textureSeed);
    rng.fill(texture, cv::RNG::UNIFORM, 0.0, 1.0);

    const int u0 = std::max(0, static_cast<int>(std::floor(left - shift)));
    const int u1 = std::min(view.cols - 1, static_cast<int>(std::ceil(left + 2 * layer.halfWidth - shift)));
    const int v0 = std::max(0, static_cast<int>(std::floor(top)));
    const int v1 = std::min(view.rows - 1, static_cast<int>(std::ceil(top + 2 * layer.halfHeight)));
    if (u0 > u1 || v0 > v1)
        return;
    cv::Mat mapX(v1 - v0 + 1, u1 - u0 + 1, CV_32F), mapY(mapX.size(), CV_32F);
    cv::Mat inside(mapX.size(), CV_8U);
    for (int v = v0; v <= v1; ++v) {
        for (int u = u0; u <= u1; ++u) {
            const double localU = u + shift - layer.centreU, localV = v - layer.centreV;
            bool in;
            if (layer.shape == Layer::kRectangle) {
                in = std::abs(localU) <= layer.halfWidth && std::abs(localV) <= layer.halfHeight;
            } else {
                const double nu = localU / layer.halfWidth, nv = localV / layer.halfHeight;
                in = nu * nu + nv * nv <= 1.0;
            }
            inside.at<unsigned char>(v - v0, u - u0) = in ? 255 : 0;
            mapX.at<float>(v - v0, u - u0) = static_cast<float>((u + shift - left) / layer.textureCellPx);
            mapY.at<float>(v - v0, u - u0) = static_cast<float>((v - top) / layer.textureCellPx);
        }
    }
    cv::Mat brightness;
    cv::remap(texture, brightness, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    for (int v = v0; v <= v1; ++v) {
        for (int u = u0; u <= u1; ++u) {
            if (!inside.at<unsigned char>(v - v0, u - u0))
                continue;
            const double gain = 1.0 - layer.textureContrast * brightness.at<float>(v - v0, u - u0);
            cv::Vec3b &pixel = view.at<cv::Vec3b>(v, u);
            for (int c = 0; c < 3; ++c)
                pixel[c] = cv::saturate_cast<unsigned char>(layer.colourBgr[c] * gain);
        }
    }
}

inline void degrade(const LayeredScene &scene, cv::Mat &view, unsigned seedOffset)
{
    if (scene.noiseSigma > 0.0) {
        cv::Mat noise(view.size(), CV_16SC3);
        cv::RNG rng(scene.noiseSeed + seedOffset);
        rng.fill(noise, cv::RNG::NORMAL, 0.0, scene.noiseSigma);
        cv::Mat wide;
        view.convertTo(wide, CV_16SC3);
        wide += noise;
        wide.convertTo(view, CV_8UC3);
    }
    if (scene.jpegQuality > 0) {
        std::vector<unsigned char> bytes;
        cv::imencode(".jpg", view, bytes, {cv::IMWRITE_JPEG_QUALITY, scene.jpegQuality});
        view = cv::imdecode(bytes, cv::IMREAD_COLOR);
    }
}

} // namespace detail

// Renders the rectified pair of `scene` (BGR, black where no layer is).
inline void renderPair(const LayeredScene &scene, cv::Mat &left, cv::Mat &right)
{
    left = cv::Mat::zeros(scene.height, scene.width, CV_8UC3);
    right = cv::Mat::zeros(scene.height, scene.width, CV_8UC3);
    std::vector<Layer> farToNear = scene.layers;
    std::stable_sort(farToNear.begin(), farToNear.end(),
                     [](const Layer &a, const Layer &b) { return a.disparity < b.disparity; });
    for (const Layer &layer : farToNear) {
        detail::paintLayer(layer, 0.0, left);
        detail::paintLayer(layer, layer.disparity, right);
    }
    detail::degrade(scene, left, 0);
    detail::degrade(scene, right, 1);
}

// The rig every scene test uses unless it says otherwise.
struct Rig {
    double focalPx = 300.0;
    double baselineCm = 10.0;
    double cameraHeightCm = 120.0;
    double cameraTiltDeg = 0.0;
};

// A tracker calibrated for an already rectified pair of the scene's size.
// RETURN NULL when the calibration is refused; free with tlTrackerDestroy.
inline tlTracker *makeTracker(const LayeredScene &scene, const Rig &rig = Rig())
{
    tlTracker *tracker = tlTrackerCreate(nullptr);
    if (!tracker)
        return nullptr;
    tlCalib calib;
    tlCalibRectifiedPair(&calib, scene.width, scene.height, rig.focalPx, rig.baselineCm,
                         rig.cameraHeightCm, rig.cameraTiltDeg);
    if (tlTrackerSetCalib(tracker, &calib) != TL_SUCCESS) {
        tlTrackerDestroy(tracker);
        return nullptr;
    }
    return tracker;
}

// Renders `scene` and hands the pair to `tracker` at `tMs`. RETURN the tlError.
inline int setScene(tlTracker *tracker, const LayeredScene &scene, double tMs)
{
    cv::Mat left, right;
    renderPair(scene, left, right);
    tlImage leftView = tlImageView(left), rightView = tlImageView(right);
    return tlTrackerSetImages(tracker, &leftView, &rightView, tMs);
}

// World position [cm] of image point (u, v, d), straight from CONTRACTS.md
// section 1 (independent of trackLib's own conversion, so it can check it).
inline cv::Vec3d worldTruth(const LayeredScene &scene, const Rig &rig, double u, double v, double d)
{
    const double cx = (scene.width - 1) / 2.0, cy = (scene.height - 1) / 2.0;
    const double zr = rig.focalPx * rig.baselineCm / d;
    const double xr = (u - cx) * zr / rig.focalPx, yr = (v - cy) * zr / rig.focalPx;
    const double tilt = rig.cameraTiltDeg * CV_PI / 180.0;
    return cv::Vec3d(xr, rig.cameraHeightCm - (yr * std::cos(tilt) + zr * std::sin(tilt)),
                     zr * std::cos(tilt) - yr * std::sin(tilt));
}

} // namespace hot_test

#endif // HOT_TESTS_TRACKLIB_LAYERED_SCENE_H
