/* v4l2_camera.h - one V4L2 capture device: negotiation, memory-mapped streaming, decoding to BGR. */
#ifndef HAL_V4L2_CAMERA_H
#define HAL_V4L2_CAMERA_H

#include "v4l2_system.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hal {

/* What the caller asks of a camera; 0 / empty = the default. */
struct CameraRequest {
    int width = 0;           // px (default 640)
    int height = 0;          // px (default 480)
    double fps = 0.0;        // frames per second (default 15)
    std::string pixelFormat; // "YUYV", "MJPG" (default: MJPG, else YUYV)
};

/* One frame, decoded. */
struct CapturedFrame {
    cv::Mat bgr;       // 8-bit BGR, owned
    double tMs = 0.0;  // capture time, CLOCK_MONOTONIC [ms]
    uint32_t sequence = 0;
};

/* Decodes one driver buffer of format `fourcc` (V4L2_PIX_FMT_YUYV, _MJPEG,
 * _JPEG or _GREY) into 8-bit BGR `bgr` of width x height. `bytesPerLine` is
 * the driver's row stride (raw formats). RETURN 0, HAL_ECORRUPT for a short
 * or undecodable buffer, HAL_EFORMAT for a format it does not know. */
int convertToBgr(uint32_t fourcc, const unsigned char *data, size_t bytesUsed, int width, int height,
                 int bytesPerLine, cv::Mat &bgr);

/* "YUYV" <-> V4L2_PIX_FMT_YUYV. */
std::string fourccName(uint32_t fourcc);
uint32_t fourccCode(const std::string &name);

/* Return of V4l2Camera::dequeue when the device had nothing after all. */
constexpr int kNoFrameYet = 2;

/* One device. Methods return a halCode and set message() on failure; every
 * message names the device. */
class V4l2Camera {
public:
    explicit V4l2Camera(V4l2System &system) : system_(system) {}
    ~V4l2Camera();
    V4l2Camera(const V4l2Camera &) = delete;
    V4l2Camera &operator=(const V4l2Camera &) = delete;

    /* Opens `path` and negotiates the request; a size or format the camera
     * cannot give exactly is HAL_EFORMAT. */
    int open(const std::string &path, const CameraRequest &request);
    int start();
    int stop();

    /* Takes the next filled buffer (call when select says the fd is ready),
     * decodes it into `frame` and gives the buffer back to the driver.
     * RETURN 0, kNoFrameYet, HAL_ECORRUPT (damaged frame: frame.tMs set,
     * go on), HAL_ENODEV (unplugged) or HAL_EIO. */
    int dequeue(CapturedFrame &frame);

    int fd() const { return fd_; }
    const std::string &path() const { return path_; }
    int width() const { return width_; }
    int height() const { return height_; }
    double fps() const { return fps_; }
    uint32_t pixelFormat() const { return fourcc_; }
    /* Frames the driver lost (gaps in its sequence numbers). */
    long driverDropped() const { return driverDropped_; }
    const std::string &message() const { return message_; }

private:
    int fail(int code, const std::string &message);
    int failErrno(const std::string &what, int error);
    int negotiateFormat(const CameraRequest &request);
    int mapBuffers();
    void release();

    struct Buffer {
        void *address = nullptr;
        size_t length = 0;
    };

    V4l2System &system_;
    std::string path_;
    int fd_ = -1;
    int width_ = 0, height_ = 0, bytesPerLine_ = 0;
    uint32_t fourcc_ = 0;
    double fps_ = 0.0;
    std::vector<Buffer> buffers_;
    bool streaming_ = false;
    bool haveSequence_ = false;
    uint32_t lastSequence_ = 0;
    long driverDropped_ = 0;
    std::string message_;
};

} // namespace hal

#endif /* HAL_V4L2_CAMERA_H */
