// fake_v4l2.h - a scripted V4l2System for the tests: cameras that serve given frames, formats and errors, with no kernel and no waiting.
#ifndef TESTS_HAL_FAKE_V4L2_H
#define TESTS_HAL_FAKE_V4L2_H

#include "v4l2/v4l2_system.h"

#include <linux/videodev2.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <vector>

namespace hot_test {

/* One frame a fake camera delivers, or the error its DQBUF gives instead. */
struct FakeFrame {
    double tMs = 0.0;        // kernel timestamp [ms]
    double arrivalMs = 0.0;  // when it reaches the host (orders the two cameras)
    uint32_t sequence = 0;
    std::vector<unsigned char> bytes;
    bool damaged = false;    // V4L2_BUF_FLAG_ERROR
    int dequeueErrno = 0;    // e.g. ENODEV: the camera was unplugged here
};

struct FakeCamera {
    int openErrno = 0;       // e.g. ENOENT, EACCES
    bool captureNode = true; // false: a UVC metadata node
    std::vector<uint32_t> formats = {V4L2_PIX_FMT_YUYV};
    int width = 64, height = 48; // the only size it gives (drivers adjust to theirs)
    int paddingBytes = 0;        // extra bytes at the end of each YUYV row
    double fps = 15.0;           // the rate it runs at, whatever is asked
    bool monotonicStamps = true;
    std::vector<FakeFrame> frames;

    // State the fake keeps while "open".
    int fd = -1;
    uint32_t format = 0;
    bool streaming = false;
    std::deque<uint32_t> queued;
    std::vector<std::vector<unsigned char>> buffers;
    size_t next = 0;
    std::vector<double> askedFps;
};

class FakeV4l2System final : public hal::V4l2System {
public:
    std::map<std::string, FakeCamera> cameras;
    double nowMs = 0.0;
    int selectCalls = 0;

    int open(const std::string &path) override
    {
        auto found = cameras.find(path);
        if (found == cameras.end())
            return -ENOENT;
        if (found->second.openErrno)
            return -found->second.openErrno;
        found->second.fd = nextFd_;
        byFd_[nextFd_] = &found->second;
        return nextFd_++;
    }

    int close(int fd) override
    {
        byFd_.erase(fd);
        return 0;
    }

    int xioctl(int fd, unsigned long request, void *arg) override
    {
        auto found = byFd_.find(fd);
        if (found == byFd_.end())
            return -EBADF;
        FakeCamera &camera = *found->second;
        switch (request) {
        case VIDIOC_QUERYCAP: {
            auto *cap = static_cast<v4l2_capability *>(arg);
            *cap = v4l2_capability{};
            cap->device_caps = camera.captureNode ? (V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING)
                                                  : V4L2_CAP_META_CAPTURE;
            cap->capabilities = cap->device_caps | V4L2_CAP_DEVICE_CAPS;
            return 0;
        }
        case VIDIOC_ENUM_FMT: {
            auto *description = static_cast<v4l2_fmtdesc *>(arg);
            if (description->index >= camera.formats.size())
                return -EINVAL;
            description->pixelformat = camera.formats[description->index];
            return 0;
        }
        case VIDIOC_S_FMT: {
            auto *format = static_cast<v4l2_format *>(arg);
            uint32_t asked = format->fmt.pix.pixelformat;
            camera.format = std::count(camera.formats.begin(), camera.formats.end(), asked) ? asked
                                                                                             : camera.formats[0];
            format->fmt.pix.pixelformat = camera.format;
            format->fmt.pix.width = static_cast<uint32_t>(camera.width);
            format->fmt.pix.height = static_cast<uint32_t>(camera.height);
            format->fmt.pix.bytesperline =
                camera.format == V4L2_PIX_FMT_YUYV ? static_cast<uint32_t>(2 * camera.width + camera.paddingBytes) : 0;
            return 0;
        }
        case VIDIOC_S_PARM: {
            auto *parameters = static_cast<v4l2_streamparm *>(arg);
            const auto &frame = parameters->parm.capture.timeperframe;
            camera.askedFps.push_back(static_cast<double>(frame.denominator) / frame.numerator);
            parameters->parm.capture.timeperframe.numerator = 1000;
            parameters->parm.capture.timeperframe.denominator = static_cast<uint32_t>(camera.fps * 1000.0);
            return 0;
        }
        case VIDIOC_REQBUFS: {
            auto *request = static_cast<v4l2_requestbuffers *>(arg);
            request->count = std::min<uint32_t>(request->count, 4);
            size_t size = static_cast<size_t>(2 * camera.width + camera.paddingBytes) * camera.height;
            for (const FakeFrame &frame : camera.frames)
                size = std::max(size, frame.bytes.size());
            camera.buffers.assign(request->count, std::vector<unsigned char>(size));
            return 0;
        }
        case VIDIOC_QUERYBUF: {
            auto *buffer = static_cast<v4l2_buffer *>(arg);
            if (buffer->index >= camera.buffers.size())
                return -EINVAL;
            buffer->length = static_cast<uint32_t>(camera.buffers[buffer->index].size());
            buffer->m.offset = buffer->index * kOffsetStep;
            return 0;
        }
        case VIDIOC_QBUF: {
            auto *buffer = static_cast<v4l2_buffer *>(arg);
            if (buffer->index >= camera.buffers.size())
                return -EINVAL;
            camera.queued.push_back(buffer->index);
            return 0;
        }
        case VIDIOC_DQBUF: {
            auto *buffer = static_cast<v4l2_buffer *>(arg);
            if (!camera.streaming)
                return -EINVAL;
            if (camera.next >= camera.frames.size() || camera.queued.empty())
                return -EAGAIN;
            const FakeFrame &frame = camera.frames[camera.next];
            if (frame.dequeueErrno)
                return -frame.dequeueErrno; // stays: an unplugged camera does not come back
            ++camera.next;
            buffer->index = camera.queued.front();
            camera.queued.pop_front();
            std::vector<unsigned char> &memory = camera.buffers[buffer->index];
            std::copy(frame.bytes.begin(), frame.bytes.end(), memory.begin());
            buffer->bytesused = static_cast<uint32_t>(frame.bytes.size());
            buffer->sequence = frame.sequence;
            buffer->flags = (camera.monotonicStamps ? V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC : 0) |
                            (frame.damaged ? V4L2_BUF_FLAG_ERROR : 0);
            const double seconds = std::floor(frame.tMs / 1000.0);
            buffer->timestamp.tv_sec = static_cast<time_t>(seconds);
            buffer->timestamp.tv_usec = static_cast<suseconds_t>(std::lround((frame.tMs - seconds * 1000.0) * 1000.0));
            return 0;
        }
        case VIDIOC_STREAMON:
            camera.streaming = true;
            return 0;
        case VIDIOC_STREAMOFF:
            camera.streaming = false;
            camera.queued.clear();
            return 0;
        default:
            return -ENOTTY;
        }
    }

    void *mmap(int fd, size_t length, off_t offset, int &error) override
    {
        auto found = byFd_.find(fd);
        size_t index = static_cast<size_t>(offset) / kOffsetStep;
        if (found == byFd_.end() || index >= found->second->buffers.size() ||
            length > found->second->buffers[index].size()) {
            error = -EINVAL;
            return nullptr;
        }
        error = 0;
        return found->second->buffers[index].data();
    }

    int munmap(void *, size_t) override { return 0; }

    /* The camera whose next frame arrives first is ready; with nothing left
     * to deliver, the timeout passes at once (the test never waits). */
    int select(const std::vector<int> &fds, int, std::vector<int> &readable) override
    {
        ++selectCalls;
        readable.clear();
        const FakeCamera *first = nullptr;
        for (int fd : fds) {
            auto found = byFd_.find(fd);
            if (found == byFd_.end())
                return -EBADF;
            const FakeCamera &camera = *found->second;
            if (!camera.streaming || camera.next >= camera.frames.size())
                continue;
            if (!first || camera.frames[camera.next].arrivalMs < first->frames[first->next].arrivalMs)
                first = &camera;
        }
        if (!first)
            return 0;
        nowMs = std::max(nowMs, first->frames[first->next].arrivalMs);
        readable.push_back(first->fd);
        return 1;
    }

    double monotonicMs() override { return nowMs; }

private:
    static constexpr size_t kOffsetStep = 0x100000;
    std::map<int, FakeCamera *> byFd_;
    int nextFd_ = 100;
};

/* BT.601 limited range, the YUYV that UVC cameras send (ITU-R BT.601
 * section 2.5): written out so the test does not check OpenCV against
 * itself. Each pair of pixels shares the mean of their chroma. */
inline std::vector<unsigned char> encodeYuyv(const cv::Mat &bgr, int paddingBytes = 0)
{
    const int stride = 2 * bgr.cols + paddingBytes;
    std::vector<unsigned char> bytes(static_cast<size_t>(stride) * bgr.rows, 0);
    auto clamp = [](double value) { return static_cast<unsigned char>(std::min(255.0, std::max(0.0, std::round(value)))); };
    for (int v = 0; v < bgr.rows; ++v)
        for (int u = 0; u + 1 < bgr.cols; u += 2) {
            double y[2], cb = 0, cr = 0;
            for (int k = 0; k < 2; ++k) {
                const cv::Vec3b p = bgr.at<cv::Vec3b>(v, u + k);
                const double b = p[0], g = p[1], r = p[2];
                y[k] = 16.0 + (65.481 * r + 128.553 * g + 24.966 * b) / 255.0;
                cb += 0.5 * (128.0 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255.0);
                cr += 0.5 * (128.0 + (112.0 * r - 93.786 * g - 18.214 * b) / 255.0);
            }
            unsigned char *out = &bytes[static_cast<size_t>(v) * stride + 2 * u];
            out[0] = clamp(y[0]);
            out[1] = clamp(cb);
            out[2] = clamp(y[1]);
            out[3] = clamp(cr);
        }
    return bytes;
}

inline std::vector<unsigned char> encodeMjpeg(const cv::Mat &bgr)
{
    std::vector<unsigned char> bytes;
    cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, 95});
    return bytes;
}

} // namespace hot_test

#endif
