/* calib.cpp - calib.yml reading and writing, stereo rectification maps and the rectified geometry. */
#include "tracker_internal.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cerrno>
#include <cmath>
#include <fstream>
#include <iterator>
#include <cstring>
#include <string>

namespace {

constexpr double kDefaultCameraHeightCm = 120.0;
constexpr double kDefaultCameraTiltDeg = 0.0;

/* The distortion lengths OpenCV's models use (plain, rational, thin prism, tilted). */
bool validDistortionLength(int length)
{
    return length == 4 || length == 5 || length == 8 || length == 12 || length == 14;
}

bool allFinite(const double *values, int count)
{
    for (int i = 0; i < count; ++i)
        if (!std::isfinite(values[i]))
            return false;
    return true;
}

/* An !!opencv-matrix node, or a plain sequence of numbers (what a person
 * writes by hand) as a 1xN row; empty when the node is neither. */
cv::Mat nodeToMatrix(const cv::FileNode &node)
{
    cv::Mat mat;
    if (node.isSeq()) {
        mat.create(1, static_cast<int>(node.size()), CV_64F);
        int i = 0;
        for (cv::FileNodeIterator it = node.begin(); it != node.end(); ++it, ++i) {
            const cv::FileNode value = *it;
            if (!value.isInt() && !value.isReal())
                return cv::Mat();
            mat.at<double>(i) = static_cast<double>(value);
        }
        return mat;
    }
    try {
        node >> mat;
    } catch (const cv::Exception &) {
        mat.release();
    }
    if (!mat.empty())
        mat.convertTo(mat, CV_64F);
    return mat;
}

/* Reads a matrix node into `out` (row-major). Accepts rows x cols exactly, or,
 * when `anyVectorLength` is set, any 1xN / Nx1 vector whose length passes the
 * distortion check (then the rest of `out` up to `capacity` is zeroed).
 * Returns "" or what is wrong with the node. */
std::string readMatrix(const cv::FileStorage &fs, const char *key, int rows, int cols,
                       double *out, bool anyVectorLength = false, int capacity = 0)
{
    cv::FileNode node = fs[key];
    if (node.empty())
        return std::string("missing key '") + key + "'";
    cv::Mat mat = nodeToMatrix(node);
    if (mat.empty())
        return std::string("key '") + key + "' is not a matrix";
    if (anyVectorLength) {
        const int length = static_cast<int>(mat.total());
        if ((mat.rows != 1 && mat.cols != 1) || !validDistortionLength(length))
            return std::string("key '") + key + "' must be a vector of 4, 5, 8, 12 or 14 values, got " +
                   std::to_string(mat.rows) + "x" + std::to_string(mat.cols);
        std::memset(out, 0, sizeof(double) * static_cast<size_t>(capacity));
        for (int i = 0; i < length; ++i)
            out[i] = mat.at<double>(i);
    } else {
        const bool vectorOk = (rows == 1 || cols == 1) && static_cast<int>(mat.total()) == rows * cols &&
                              (mat.rows == 1 || mat.cols == 1);
        if (!vectorOk && (mat.rows != rows || mat.cols != cols))
            return std::string("key '") + key + "' must be " + std::to_string(rows) + "x" +
                   std::to_string(cols) + ", got " + std::to_string(mat.rows) + "x" +
                   std::to_string(mat.cols);
        mat = mat.reshape(1, 1);
        for (int i = 0; i < rows * cols; ++i)
            out[i] = mat.at<double>(i);
    }
    if (!allFinite(out, anyVectorLength ? capacity : rows * cols))
        return std::string("key '") + key + "' holds a non-finite value";
    return "";
}

/* Reads a scalar; `required` false leaves `out` as it is when the key is absent. */
std::string readNumber(const cv::FileStorage &fs, const char *key, double *out, bool required)
{
    cv::FileNode node = fs[key];
    if (node.empty())
        return required ? std::string("missing key '") + key + "'" : std::string();
    if (!node.isReal() && !node.isInt())
        return std::string("key '") + key + "' is not a number";
    *out = static_cast<double>(node);
    if (!std::isfinite(*out))
        return std::string("key '") + key + "' is not finite";
    return "";
}

/* The shortest OpenCV distortion vector that keeps every non-zero coefficient. */
cv::Mat distortionRow(const double *coefficients)
{
    int lastNonZero = -1;
    for (int i = 0; i < 14; ++i)
        if (coefficients[i] != 0.0)
            lastNonZero = i;
    int length = 5;
    for (int candidate : {5, 8, 12, 14})
        if (candidate > lastNonZero) {
            length = candidate;
            break;
        }
    cv::Mat row(1, length, CV_64F);
    for (int i = 0; i < length; ++i)
        row.at<double>(i) = coefficients[i];
    return row;
}

bool isZero(const double *values, int count)
{
    for (int i = 0; i < count; ++i)
        if (values[i] != 0.0)
            return false;
    return true;
}

/* True for the contract's "already rectified" pair: no distortion, R = I,
 * M1 = M2 with square pixels and T along X only, so the input images are the
 * rectified views and no remap is needed. */
bool isAlreadyRectified(const tlCalib &calib)
{
    constexpr double kTolerance = 1e-9; /* values written and read back as text */
    if (!isZero(calib.D1, 14) || !isZero(calib.D2, 14))
        return false;
    static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (int i = 0; i < 9; ++i) {
        if (std::fabs(calib.R[i] - identity[i]) > kTolerance)
            return false;
        if (std::fabs(calib.M1[i] - calib.M2[i]) > kTolerance * std::max(1.0, std::fabs(calib.M1[i])))
            return false;
    }
    const double *M = calib.M1;
    if (std::fabs(M[0] - M[4]) > kTolerance * M[0] || M[1] != 0.0 || M[3] != 0.0 || M[6] != 0.0 ||
        M[7] != 0.0 || M[8] != 1.0)
        return false;
    return std::fabs(calib.T[1]) <= kTolerance && std::fabs(calib.T[2]) <= kTolerance;
}

} // namespace

int tlCalibLoad(const char *path, tlCalib *calib, char *err, int errLen)
{
    if (!path || !calib) {
        _tlWriteError(err, errLen, "tlCalibLoad: NULL argument");
        return TL_EINVAL;
    }
    // Read the text ourselves: OpenCV logs to stderr when it cannot open a
    // file, and a library must not print.
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        _tlWriteError(err, errLen, "%s: cannot open calibration file (%s)", path,
                      std::strerror(errno));
        return TL_EIO;
    }
    std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (text.rfind("%YAML", 0) != 0)
        text = "%YAML:1.0\n" + text; // hand-written files often lack OpenCV's header line
    cv::FileStorage fs;
    try {
        if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY |
                               cv::FileStorage::FORMAT_YAML)) {
            _tlWriteError(err, errLen, "%s: not a FileStorage YAML file", path);
            return TL_EFORMAT;
        }
    } catch (const cv::Exception &e) {
        _tlWriteError(err, errLen, "%s: not a FileStorage YAML file (%s)", path, e.err.c_str());
        return TL_EFORMAT;
    }
    tlCalib loaded;
    std::memset(&loaded, 0, sizeof loaded);
    loaded.cameraHeightCm = kDefaultCameraHeightCm;
    loaded.cameraTiltDeg = kDefaultCameraTiltDeg;
    double width = 0, height = 0;
    std::string problem = readNumber(fs, "image_width", &width, true);
    if (problem.empty())
        problem = readNumber(fs, "image_height", &height, true);
    if (problem.empty())
        problem = readMatrix(fs, "M1", 3, 3, loaded.M1);
    if (problem.empty())
        problem = readMatrix(fs, "D1", 1, 14, loaded.D1, true, 14);
    if (problem.empty())
        problem = readMatrix(fs, "M2", 3, 3, loaded.M2);
    if (problem.empty())
        problem = readMatrix(fs, "D2", 1, 14, loaded.D2, true, 14);
    if (problem.empty()) {
        /* R is the 3x3 rotation; a 3-vector is accepted as a Rodrigues vector,
         * the other form cv::stereoCalibrate users meet. */
        const cv::Mat rotation = nodeToMatrix(fs["R"]);
        if (rotation.total() == 3) {
            cv::Mat matrix;
            cv::Rodrigues(rotation.reshape(1, 3), matrix);
            for (int i = 0; i < 9; ++i)
                loaded.R[i] = matrix.at<double>(i / 3, i % 3);
            if (!allFinite(loaded.R, 9))
                problem = "key 'R' holds a non-finite value";
        } else {
            problem = readMatrix(fs, "R", 3, 3, loaded.R);
        }
    }
    if (problem.empty())
        problem = readMatrix(fs, "T", 3, 1, loaded.T);
    if (problem.empty())
        problem = readNumber(fs, "camera_height_cm", &loaded.cameraHeightCm, false);
    if (problem.empty())
        problem = readNumber(fs, "camera_tilt_deg", &loaded.cameraTiltDeg, false);
    if (problem.empty() && (width < 1 || height < 1 || width != std::floor(width) ||
                            height != std::floor(height)))
        problem = "image_width and image_height must be positive integers";
    if (!problem.empty()) {
        _tlWriteError(err, errLen, "%s: %s", path, problem.c_str());
        return TL_EFORMAT;
    }
    loaded.imageWidth = static_cast<int>(width);
    loaded.imageHeight = static_cast<int>(height);
    *calib = loaded;
    return TL_SUCCESS;
}

int tlCalibSave(const char *path, const tlCalib *calib, char *err, int errLen)
{
    if (!path || !calib) {
        _tlWriteError(err, errLen, "tlCalibSave: NULL argument");
        return TL_EINVAL;
    }
    try {
        cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
        if (!fs.isOpened()) {
            _tlWriteError(err, errLen, "%s: cannot open for writing", path);
            return TL_EIO;
        }
        fs << "image_width" << calib->imageWidth;
        fs << "image_height" << calib->imageHeight;
        fs << "M1" << cv::Mat(3, 3, CV_64F, const_cast<double *>(calib->M1));
        fs << "D1" << distortionRow(calib->D1);
        fs << "M2" << cv::Mat(3, 3, CV_64F, const_cast<double *>(calib->M2));
        fs << "D2" << distortionRow(calib->D2);
        fs << "R" << cv::Mat(3, 3, CV_64F, const_cast<double *>(calib->R));
        fs << "T" << cv::Mat(3, 1, CV_64F, const_cast<double *>(calib->T));
        fs << "camera_height_cm" << calib->cameraHeightCm;
        fs << "camera_tilt_deg" << calib->cameraTiltDeg;
        fs.release();
    } catch (const cv::Exception &e) {
        _tlWriteError(err, errLen, "%s: cannot write (%s)", path, e.err.c_str());
        return TL_EIO;
    }
    return TL_SUCCESS;
}

void tlCalibRectifiedPair(tlCalib *calib, int width, int height, double focalPx,
                          double baselineCm, double cameraHeightCm, double cameraTiltDeg)
{
    if (!calib)
        return;
    std::memset(calib, 0, sizeof *calib);
    calib->imageWidth = width;
    calib->imageHeight = height;
    /* principal point at the image centre in OpenCV's pixel-centre convention */
    const double M[9] = {focalPx, 0, (width - 1) / 2.0, 0, focalPx, (height - 1) / 2.0, 0, 0, 1};
    std::memcpy(calib->M1, M, sizeof M);
    std::memcpy(calib->M2, M, sizeof M);
    calib->R[0] = calib->R[4] = calib->R[8] = 1.0;
    /* left -> right: the right camera sits baselineCm to the left camera's right */
    calib->T[0] = -baselineCm;
    calib->cameraHeightCm = cameraHeightCm;
    calib->cameraTiltDeg = cameraTiltDeg;
}

int tlTrackerSetCalib(tlTracker *tracker, const tlCalib *calib)
{
    if (!tracker || !calib)
        return _tlFail(tracker, TL_EINVAL, "tlTrackerSetCalib: NULL argument");
    if (calib->imageWidth <= 0 || calib->imageHeight <= 0)
        return _tlFail(tracker, TL_EINVAL, "calibration image size %dx%d is not positive",
                       calib->imageWidth, calib->imageHeight);
    if (!allFinite(calib->M1, 9) || !allFinite(calib->M2, 9) || !allFinite(calib->D1, 14) ||
        !allFinite(calib->D2, 14) || !allFinite(calib->R, 9) || !allFinite(calib->T, 3) ||
        !std::isfinite(calib->cameraHeightCm) || !std::isfinite(calib->cameraTiltDeg))
        return _tlFail(tracker, TL_EINVAL, "calibration holds a non-finite value");
    if (calib->M1[0] <= 0 || calib->M1[4] <= 0 || calib->M2[0] <= 0 || calib->M2[4] <= 0)
        return _tlFail(tracker, TL_EINVAL, "calibration focal lengths must be positive");
    const double translationCm = std::sqrt(calib->T[0] * calib->T[0] + calib->T[1] * calib->T[1] +
                                           calib->T[2] * calib->T[2]);
    if (!(translationCm > 0))
        return _tlFail(tracker, TL_EINVAL, "calibration baseline |T| must be > 0");

    tlRectified geometry;
    geometry.width = calib->imageWidth;
    geometry.height = calib->imageHeight;
    geometry.cameraHeightCm = calib->cameraHeightCm;
    geometry.cameraTiltDeg = calib->cameraTiltDeg;
    cv::Mat map1x, map1y, map2x, map2y;
    const bool rectified = isAlreadyRectified(*calib);
    bool rightIsOnTheLeft = false;
    if (rectified) {
        rightIsOnTheLeft = calib->T[0] > 0;
        geometry.focalPx = calib->M1[0];
        geometry.cx = calib->M1[2];
        geometry.cy = calib->M1[5];
        geometry.baselineCm = translationCm;
    } else {
        const cv::Size size(calib->imageWidth, calib->imageHeight);
        cv::Mat M1(3, 3, CV_64F, const_cast<double *>(calib->M1));
        cv::Mat M2(3, 3, CV_64F, const_cast<double *>(calib->M2));
        cv::Mat D1(1, 14, CV_64F, const_cast<double *>(calib->D1));
        cv::Mat D2(1, 14, CV_64F, const_cast<double *>(calib->D2));
        cv::Mat R(3, 3, CV_64F, const_cast<double *>(calib->R));
        cv::Mat T(3, 1, CV_64F, const_cast<double *>(calib->T));
        cv::Mat R1, R2, P1, P2, Q;
        try {
            cv::stereoRectify(M1, D1, M2, D2, size, R, T, R1, R2, P1, P2, Q,
                              cv::CALIB_ZERO_DISPARITY, 0.0);
            /* CV_16SC2 + CV_16UC1 maps: cv::remap reads them with fixed-point
             * interpolation, faster than two float maps; common.cpp passes
             * map1x/map1y to cv::remap as (map1, map2), which is this pair. */
            cv::initUndistortRectifyMap(M1, D1, R1, P1, size, CV_16SC2, map1x, map1y);
            cv::initUndistortRectifyMap(M2, D2, R2, P2, size, CV_16SC2, map2x, map2y);
        } catch (const cv::Exception &e) {
            return _tlFail(tracker, TL_EINVAL, "stereo rectification failed: %s", e.err.c_str());
        }
        geometry.focalPx = P1.at<double>(0, 0);
        geometry.cx = P1.at<double>(0, 2);
        geometry.cy = P1.at<double>(1, 2);
        /* P2(0,3) = Tx' * f for the rectified baseline Tx' (horizontal rig) */
        geometry.baselineCm = std::fabs(P2.at<double>(0, 3) / P2.at<double>(0, 0));
        if (std::fabs(P2.at<double>(1, 3)) > std::fabs(P2.at<double>(0, 3)))
            return _tlFail(tracker, TL_EINVAL,
                           "the rig is vertical: trackLib needs a horizontal stereo pair");
        rightIsOnTheLeft = P2.at<double>(0, 3) > 0;
    }
    /* d = u_left - u_right > 0 in front of the rig only when the right camera
     * is to the left camera's right (T along -x, P2(0,3) = Tx f < 0). */
    if (rightIsOnTheLeft)
        return _tlFail(tracker, TL_EINVAL,
                       "the right camera is on the left (T points along +x): swap the views");
    if (!(geometry.focalPx > 0) || !(geometry.baselineCm > 0) || !std::isfinite(geometry.cx) ||
        !std::isfinite(geometry.cy))
        return _tlFail(tracker, TL_EINVAL, "rectified geometry is degenerate (f %g px, b %g cm)",
                       geometry.focalPx, geometry.baselineCm);

    tracker->calib = *calib;
    tracker->geometry = geometry;
    tracker->needsRemap = !rectified;
    tracker->map1x = map1x;
    tracker->map1y = map1y;
    tracker->map2x = map2x;
    tracker->map2y = map2y;
    tracker->hasCalib = true;
    /* images rectified with a previous calibration no longer match it */
    tracker->hasImages = false;
    tracker->locateMaskValid = false;
    tracker->error.clear();
    return TL_SUCCESS;
}

int tlTrackerLoadCalib(tlTracker *tracker, const char *path)
{
    if (!tracker || !path)
        return _tlFail(tracker, TL_EINVAL, "tlTrackerLoadCalib: NULL argument");
    tlCalib calib;
    char message[512];
    const int status = tlCalibLoad(path, &calib, message, sizeof message);
    if (status != TL_SUCCESS)
        return _tlFail(tracker, status, "%s", message);
    const int installed = tlTrackerSetCalib(tracker, &calib);
    if (installed != TL_SUCCESS) {
        const std::string reason = tracker->error;
        return _tlFail(tracker, installed, "%s: %s", path, reason.c_str());
    }
    return TL_SUCCESS;
}

int tlTrackerGeometry(const tlTracker *tracker, tlRectified *geometry)
{
    if (!tracker || !geometry)
        return TL_EINVAL;
    if (!tracker->hasCalib)
        return TL_ENOCALIB;
    *geometry = tracker->geometry;
    return TL_SUCCESS;
}
