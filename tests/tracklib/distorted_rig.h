// distorted_rig.h - a calibration with a real lens (data/real/calib's rig), shared by tests and benches.
#pragma once

#include <tracklib/tlCalib.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cstring>

// The rig of data/real/calib (640x480, ~8.3 cm baseline, real distortion and
// a small rotation between the cameras), at `scale` times its size, so the
// rectification maps move every pixel.
inline tlCalib distortedRig(double scale = 1.0)
{
    tlCalib calib;
    std::memset(&calib, 0, sizeof calib);
    calib.imageWidth = static_cast<int>(640 * scale);
    calib.imageHeight = static_cast<int>(480 * scale);
    const double M1[9] = {536.0 * scale, 0, 342.4 * scale, 0, 535.9 * scale, 235.1 * scale, 0, 0, 1};
    const double M2[9] = {539.6 * scale, 0, 328.2 * scale, 0, 539.1 * scale, 248.8 * scale, 0, 0, 1};
    std::memcpy(calib.M1, M1, sizeof M1);
    std::memcpy(calib.M2, M2, sizeof M2);
    calib.D1[0] = -0.278, calib.D1[1] = 0.0624, calib.D1[2] = 0.0018, calib.D1[3] = -0.0003;
    calib.D2[0] = -0.279, calib.D2[1] = 0.0905, calib.D2[2] = -0.0004, calib.D2[3] = 0.0011;
    cv::Mat rotation;
    cv::Rodrigues(cv::Vec3d(0.0045, 0.0032, -0.0038), rotation);
    for (int i = 0; i < 9; ++i)
        calib.R[i] = rotation.at<double>(i / 3, i % 3);
    calib.T[0] = -8.34, calib.T[1] = 0.096, calib.T[2] = -0.0027;
    calib.cameraHeightCm = 120.0;
    return calib;
}
