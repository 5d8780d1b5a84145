/* v4l2_camera.cpp - one V4L2 capture device through V4l2System: negotiate, stream with mmap buffers, decode YUYV/MJPEG to BGR. */
//
// The kernel's videodev2 API is used directly rather than through libv4l2:
// OpenCV already decodes YUYV and MJPEG, and libv4l2's format emulation
// would hide which format the camera really delivers, which is what the
// negotiation must report (and what two cameras on one USB bus need to know).
#include "v4l2_camera.h"

#include <hal/hal.h>

#include <linux/videodev2.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cerrno>
#include <cstring>

namespace hal {
namespace {

constexpr int kDefaultWidth = 640;    // px
constexpr int kDefaultHeight = 480;   // px
constexpr double kDefaultFps = 15.0;  // H.O.T.'s processing rate
constexpr unsigned kBufferCount = 4;  // small: a deep queue only adds latency

std::string sizeText(int width, int height)
{
    return std::to_string(width) + "x" + std::to_string(height);
}

} // namespace

std::string fourccName(uint32_t fourcc)
{
    std::string name;
    for (int i = 0; i < 4; ++i)
        name += static_cast<char>((fourcc >> (8 * i)) & 0xff);
    return name;
}

uint32_t fourccCode(const std::string &name)
{
    if (name.size() != 4)
        return 0;
    return v4l2_fourcc(name[0], name[1], name[2], name[3]);
}

int convertToBgr(uint32_t fourcc, const unsigned char *data, size_t bytesUsed, int width, int height,
                 int bytesPerLine, cv::Mat &bgr)
{
    if (!data || width <= 0 || height <= 0)
        return HAL_ECORRUPT;
    switch (fourcc) {
    case V4L2_PIX_FMT_YUYV: {
        const int stride = bytesPerLine > 0 ? bytesPerLine : 2 * width;
        if (stride < 2 * width || bytesUsed < static_cast<size_t>(stride) * (height - 1) + 2 * width)
            return HAL_ECORRUPT; // a short buffer: the camera sent a partial frame
        const cv::Mat yuyv(height, width, CV_8UC2, const_cast<unsigned char *>(data),
                           static_cast<size_t>(stride));
        cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
        return HAL_SUCCESS;
    }
    case V4L2_PIX_FMT_GREY: {
        const int stride = bytesPerLine > 0 ? bytesPerLine : width;
        if (stride < width || bytesUsed < static_cast<size_t>(stride) * (height - 1) + width)
            return HAL_ECORRUPT;
        const cv::Mat grey(height, width, CV_8UC1, const_cast<unsigned char *>(data),
                           static_cast<size_t>(stride));
        cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
        return HAL_SUCCESS;
    }
    case V4L2_PIX_FMT_MJPEG:
    case V4L2_PIX_FMT_JPEG: {
        if (bytesUsed < 4 || data[0] != 0xFF || data[1] != 0xD8)
            return HAL_ECORRUPT; // no JPEG start-of-image marker
        // libjpeg decodes a cut-off frame into a half-grey image with only a
        // warning, so look for the end-of-image marker ourselves (UVC
        // cameras may pad after it, hence the search).
        bool complete = false;
        for (size_t i = bytesUsed - 1; i >= 1 && !complete; --i)
            complete = data[i - 1] == 0xFF && data[i] == 0xD9;
        if (!complete)
            return HAL_ECORRUPT;
        const cv::Mat encoded(1, static_cast<int>(bytesUsed), CV_8UC1, const_cast<unsigned char *>(data));
        bgr = cv::imdecode(encoded, cv::IMREAD_COLOR);
        if (bgr.empty() || bgr.cols != width || bgr.rows != height)
            return HAL_ECORRUPT;
        return HAL_SUCCESS;
    }
    default:
        return HAL_EFORMAT;
    }
}

V4l2Camera::~V4l2Camera()
{
    release();
}

int V4l2Camera::fail(int code, const std::string &message)
{
    message_ = message;
    return code;
}

int V4l2Camera::failErrno(const std::string &what, int error)
{
    if (error == -ENODEV)
        return fail(HAL_ENODEV, "camera " + path_ + " was unplugged (" + what + ": no such device)");
    return fail(HAL_EIO, "camera " + path_ + ": " + what + " failed: " + std::strerror(-error));
}

int V4l2Camera::open(const std::string &path, const CameraRequest &request)
{
    release();
    path_ = path;
    int fd = system_.open(path);
    if (fd == -ENOENT)
        return fail(HAL_ENODEV, "no such device " + path);
    if (fd == -EACCES || fd == -EPERM)
        return fail(HAL_EACCES, "permission denied on " + path + " (is the user in the 'video' group?)");
    if (fd == -EBUSY)
        return fail(HAL_EIO, "device " + path + " is busy (another program is using it)");
    if (fd < 0)
        return fail(HAL_ENODEV, "cannot open " + path + ": " + std::strerror(-fd));
    fd_ = fd;

    v4l2_capability capability{};
    int error = system_.xioctl(fd_, VIDIOC_QUERYCAP, &capability);
    if (error == -ENOTTY || error == -EINVAL)
        return fail(HAL_ENODEV, path + " is not a V4L2 device");
    if (error < 0)
        return failErrno("VIDIOC_QUERYCAP", error);
    const uint32_t caps = (capability.capabilities & V4L2_CAP_DEVICE_CAPS) ? capability.device_caps
                                                                            : capability.capabilities;
    if (!(caps & V4L2_CAP_VIDEO_CAPTURE))
        return fail(HAL_ENODEV, path + " is not a video capture node (a UVC camera also creates a "
                                       "metadata node: try the neighbouring /dev/videoN)");
    if (!(caps & V4L2_CAP_STREAMING))
        return fail(HAL_EFORMAT, "camera " + path + " cannot stream with mmap buffers");

    int code = negotiateFormat(request);
    if (code != HAL_SUCCESS)
        return code;
    return mapBuffers();
}

int V4l2Camera::negotiateFormat(const CameraRequest &request)
{
    const int width = request.width > 0 ? request.width : kDefaultWidth;
    const int height = request.height > 0 ? request.height : kDefaultHeight;
    std::vector<uint32_t> candidates;
    if (!request.pixelFormat.empty()) {
        const uint32_t asked = fourccCode(request.pixelFormat);
        if (asked != V4L2_PIX_FMT_YUYV && asked != V4L2_PIX_FMT_MJPEG && asked != V4L2_PIX_FMT_GREY)
            return fail(HAL_EFORMAT, "pixel format '" + request.pixelFormat +
                                         "' is not supported (use YUYV, MJPG or GREY)");
        candidates.push_back(asked);
    } else {
        // MJPEG first: two uncompressed 640x480 streams at 15 fps already
        // fill most of a USB 2 bus.
        candidates = {V4L2_PIX_FMT_MJPEG, V4L2_PIX_FMT_YUYV};
    }

    v4l2_format format{};
    bool accepted = false;
    for (uint32_t candidate : candidates) {
        format = v4l2_format{};
        format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        format.fmt.pix.width = static_cast<uint32_t>(width);
        format.fmt.pix.height = static_cast<uint32_t>(height);
        format.fmt.pix.pixelformat = candidate;
        format.fmt.pix.field = V4L2_FIELD_ANY;
        int error = system_.xioctl(fd_, VIDIOC_S_FMT, &format);
        if (error == -EBUSY)
            return fail(HAL_EIO, "device " + path_ + " is busy (another program is streaming from it)");
        if (error < 0 && error != -EINVAL)
            return failErrno("VIDIOC_S_FMT", error);
        if (error == 0 && format.fmt.pix.pixelformat == candidate) {
            accepted = true;
            break;
        }
    }
    if (!accepted) {
        std::string offered;
        for (uint32_t i = 0;; ++i) {
            v4l2_fmtdesc description{};
            description.index = i;
            description.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
            if (system_.xioctl(fd_, VIDIOC_ENUM_FMT, &description) < 0 || i > 32)
                break;
            offered += (offered.empty() ? "" : ", ") + fourccName(description.pixelformat);
        }
        std::string asked;
        for (uint32_t candidate : candidates)
            asked += (asked.empty() ? "" : " or ") + fourccName(candidate);
        return fail(HAL_EFORMAT, "camera " + path_ + " cannot give " + asked + " (it offers " +
                                     (offered.empty() ? "nothing" : offered) + ")");
    }
    width_ = static_cast<int>(format.fmt.pix.width);
    height_ = static_cast<int>(format.fmt.pix.height);
    bytesPerLine_ = static_cast<int>(format.fmt.pix.bytesperline);
    fourcc_ = format.fmt.pix.pixelformat;
    if ((request.width > 0 || request.height > 0) && (width_ != width || height_ != height))
        return fail(HAL_EFORMAT, "camera " + path_ + " cannot give " + sizeText(width, height) + " in " +
                                     fourccName(fourcc_) + " (nearest it offers: " +
                                     sizeText(width_, height_) + ")");

    // The rate: drivers round to what they have and some refuse S_PARM
    // altogether; either way the camera's own rate is what we report.
    const double fps = request.fps > 0.0 ? request.fps : kDefaultFps;
    v4l2_streamparm parameters{};
    parameters.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    parameters.parm.capture.timeperframe.numerator = 1000;
    parameters.parm.capture.timeperframe.denominator = static_cast<uint32_t>(fps * 1000.0 + 0.5);
    fps_ = fps;
    if (system_.xioctl(fd_, VIDIOC_S_PARM, &parameters) == 0 &&
        parameters.parm.capture.timeperframe.numerator > 0 &&
        parameters.parm.capture.timeperframe.denominator > 0)
        fps_ = static_cast<double>(parameters.parm.capture.timeperframe.denominator) /
               parameters.parm.capture.timeperframe.numerator;
    return HAL_SUCCESS;
}

int V4l2Camera::mapBuffers()
{
    v4l2_requestbuffers request{};
    request.count = kBufferCount;
    request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    request.memory = V4L2_MEMORY_MMAP;
    int error = system_.xioctl(fd_, VIDIOC_REQBUFS, &request);
    if (error < 0)
        return failErrno("VIDIOC_REQBUFS", error);
    if (request.count < 2)
        return fail(HAL_EIO, "camera " + path_ + ": the driver gave " + std::to_string(request.count) +
                                 " buffer(s), at least 2 are needed");
    for (uint32_t i = 0; i < request.count; ++i) {
        v4l2_buffer buffer{};
        buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        buffer.memory = V4L2_MEMORY_MMAP;
        buffer.index = i;
        error = system_.xioctl(fd_, VIDIOC_QUERYBUF, &buffer);
        if (error < 0)
            return failErrno("VIDIOC_QUERYBUF", error);
        int mapError = 0;
        void *address = system_.mmap(fd_, buffer.length, static_cast<off_t>(buffer.m.offset), mapError);
        if (!address)
            return failErrno("mmap", mapError);
        buffers_.push_back(Buffer{address, buffer.length});
    }
    return HAL_SUCCESS;
}

int V4l2Camera::start()
{
    if (fd_ < 0)
        return fail(HAL_EINVAL, "camera not open");
    if (streaming_)
        return HAL_SUCCESS;
    for (uint32_t i = 0; i < buffers_.size(); ++i) {
        v4l2_buffer buffer{};
        buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        buffer.memory = V4L2_MEMORY_MMAP;
        buffer.index = i;
        int error = system_.xioctl(fd_, VIDIOC_QBUF, &buffer);
        if (error < 0)
            return failErrno("VIDIOC_QBUF", error);
    }
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    int error = system_.xioctl(fd_, VIDIOC_STREAMON, &type);
    if (error == -ENOSPC)
        return fail(HAL_EFORMAT, "camera " + path_ + ": not enough USB bandwidth for " +
                                     sizeText(width_, height_) + " " + fourccName(fourcc_) +
                                     " (use MJPG, a smaller size, or another USB controller)");
    if (error < 0)
        return failErrno("VIDIOC_STREAMON", error);
    streaming_ = true;
    haveSequence_ = false;
    return HAL_SUCCESS;
}

int V4l2Camera::stop()
{
    if (!streaming_)
        return HAL_SUCCESS;
    streaming_ = false;
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    int error = system_.xioctl(fd_, VIDIOC_STREAMOFF, &type); // also takes every buffer back
    return error < 0 ? failErrno("VIDIOC_STREAMOFF", error) : HAL_SUCCESS;
}

int V4l2Camera::dequeue(CapturedFrame &frame)
{
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    int error = system_.xioctl(fd_, VIDIOC_DQBUF, &buffer);
    if (error == -EAGAIN)
        return kNoFrameYet;
    if (error < 0)
        return failErrno("VIDIOC_DQBUF", error);
    if (buffer.index >= buffers_.size())
        return fail(HAL_EIO, "camera " + path_ + ": the driver returned an unknown buffer");

    if ((buffer.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC)
        frame.tMs = buffer.timestamp.tv_sec * 1000.0 + buffer.timestamp.tv_usec / 1000.0;
    else
        frame.tMs = system_.monotonicMs(); // the driver does not stamp: the next best is now
    if (haveSequence_ && buffer.sequence > lastSequence_ + 1)
        driverDropped_ += buffer.sequence - lastSequence_ - 1;
    lastSequence_ = buffer.sequence;
    haveSequence_ = true;
    frame.sequence = buffer.sequence;

    int code = HAL_SUCCESS;
    if (buffer.flags & V4L2_BUF_FLAG_ERROR) {
        code = fail(HAL_ECORRUPT, "camera " + path_ + " delivered a damaged frame (sequence " +
                                      std::to_string(buffer.sequence) + ")");
    } else {
        const size_t used = buffer.bytesused ? buffer.bytesused : buffers_[buffer.index].length;
        code = convertToBgr(fourcc_, static_cast<const unsigned char *>(buffers_[buffer.index].address),
                            used < buffers_[buffer.index].length ? used : buffers_[buffer.index].length,
                            width_, height_, bytesPerLine_, frame.bgr);
        if (code != HAL_SUCCESS)
            code = fail(HAL_ECORRUPT, "camera " + path_ + ": corrupt " + fourccName(fourcc_) +
                                          " frame (sequence " + std::to_string(buffer.sequence) + ")");
    }
    error = system_.xioctl(fd_, VIDIOC_QBUF, &buffer); // the buffer goes straight back to the driver
    if (error < 0)
        return failErrno("VIDIOC_QBUF", error);
    return code;
}

void V4l2Camera::release()
{
    if (fd_ < 0)
        return;
    stop();
    for (const Buffer &buffer : buffers_)
        system_.munmap(buffer.address, buffer.length);
    buffers_.clear();
    // close() frees the driver's buffers too; asking for none first lets the
    // same device be opened again at once, and fails harmlessly when the
    // camera is gone.
    v4l2_requestbuffers none{};
    none.count = 0;
    none.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    none.memory = V4L2_MEMORY_MMAP;
    system_.xioctl(fd_, VIDIOC_REQBUFS, &none);
    system_.close(fd_);
    fd_ = -1;
}

} // namespace hal
