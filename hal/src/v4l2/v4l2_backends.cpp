/* v4l2_backends.cpp - the live grabbers: two V4L2 cameras paired by timestamp, and one side-by-side camera split in halves. */
#include "v4l2_backends.h"

#include "frame_pairer.h"
#include "v4l2_camera.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace hal {
namespace {

/* A camera that has sent nothing for this long has stopped [ms]; at least
 * ten frame periods, so a slow rate is not mistaken for a stall. */
double stallTimeoutMs(double fps)
{
    return std::max(2000.0, 10.0 * 1000.0 / fps);
}

CameraRequest requestOf(const halOptions &options)
{
    CameraRequest request;
    request.width = options.width;
    request.height = options.height;
    request.fps = options.fps;
    if (options.pixelFormat)
        request.pixelFormat = options.pixelFormat;
    return request;
}

halImage view(cv::Mat &image)
{
    return halImage{image.cols, image.rows, static_cast<int>(image.step[0]), image.channels(), image.data};
}

std::string sizeText(const V4l2Camera &camera)
{
    return std::to_string(camera.width()) + "x" + std::to_string(camera.height());
}

class DualV4l2Backend final : public Backend {
public:
    explicit DualV4l2Backend(std::shared_ptr<V4l2System> system)
        : system_(std::move(system)), cameras_{V4l2Camera(*system_), V4l2Camera(*system_)}
    {
    }

    int open(const std::string &source, const halOptions &options) override
    {
        const size_t comma = source.find(',');
        if (comma == std::string::npos || source.find(',', comma + 1) != std::string::npos)
            return fail(HAL_EINVAL, "backend 'v4l2' wants two devices 'LEFT,RIGHT', got '" + source +
                                        "' (for one side-by-side camera use backend 'sbs')");
        const std::string paths[2] = {source.substr(0, comma), source.substr(comma + 1)};
        if (paths[0].empty() || paths[1].empty() || paths[0] == paths[1])
            return fail(HAL_EINVAL, "backend 'v4l2' wants two different devices, got '" + source + "'");
        const CameraRequest request = requestOf(options);
        for (int side = 0; side < 2; ++side) {
            int code = cameras_[side].open(paths[side], request);
            if (code != HAL_SUCCESS)
                return fail(code, cameras_[side].message());
        }
        if (cameras_[0].width() != cameras_[1].width() || cameras_[0].height() != cameras_[1].height())
            return fail(HAL_EFORMAT, "the cameras give different sizes: " + paths[0] + " " +
                                         sizeText(cameras_[0]) + ", " + paths[1] + " " + sizeText(cameras_[1]));
        // Pairs are one period of the slower camera apart; half of it is the
        // widest gap at which a frame is still nearer its partner than the
        // partner's neighbours.
        const double slowerFps = std::min(cameras_[0].fps(), cameras_[1].fps());
        periodMs_ = 1000.0 / slowerFps;
        timeoutMs_ = stallTimeoutMs(slowerFps);
        return HAL_SUCCESS;
    }

    int start() override
    {
        pairer_ = std::make_unique<FramePairer<cv::Mat>>(periodMs_, 0.5 * periodMs_);
        for (V4l2Camera &camera : cameras_) {
            int code = camera.start();
            if (code != HAL_SUCCESS) {
                std::string message = camera.message();
                stop();
                return fail(code, message);
            }
        }
        // Silence is measured on the frames' own clock, from the first frame
        // of either camera (not from now: a driver may stamp with another clock).
        heardFrom_[0] = heardFrom_[1] = false;
        return HAL_SUCCESS;
    }

    int grab(halPair &pair) override
    {
        pair = halPair{};
        pair.index = delivered_;
        std::vector<int> readable;
        for (;;) {
            if (auto ready = pairer_->pop()) {
                left_ = std::move(ready->left.payload);
                right_ = std::move(ready->right.payload);
                pair.left = view(left_);
                pair.right = view(right_);
                pair.tMs = ready->tMs;
                pair.index = delivered_++;
                return HAL_SUCCESS;
            }
            int count = system_->select({cameras_[0].fd(), cameras_[1].fd()},
                                        static_cast<int>(timeoutMs_), readable);
            if (count == -EINTR)
                continue; // a signal: the next pair is at most a frame away
            if (count < 0)
                return fail(HAL_EIO, std::string("select on the cameras failed: ") + std::strerror(-count));
            if (count == 0)
                return fail(HAL_ETIMEOUT, "no frame from " + cameras_[0].path() + " or " + cameras_[1].path() +
                                              " for " + std::to_string(static_cast<int>(timeoutMs_)) +
                                              " ms: the cameras stopped delivering");
            for (int side = 0; side < 2; ++side) {
                if (std::find(readable.begin(), readable.end(), cameras_[side].fd()) == readable.end())
                    continue;
                CapturedFrame frame;
                int code = cameras_[side].dequeue(frame);
                if (code == kNoFrameYet)
                    continue;
                if (code == HAL_ECORRUPT) {
                    pair.tMs = frame.tMs;
                    return fail(code, cameras_[side].message());
                }
                if (code != HAL_SUCCESS)
                    return fail(code, cameras_[side].message());
                if (!heardFrom_[1 - side] && !heardFrom_[side])
                    lastFrameMs_[1 - side] = frame.tMs; // the other's silence counts from here
                heardFrom_[side] = true;
                lastFrameMs_[side] = std::max(lastFrameMs_[side], frame.tMs);
                pairer_->push(side == 0 ? Side::Left : Side::Right, frame.tMs, std::move(frame.bgr));
            }
            // One camera silent while the other goes on does not time out
            // select, so compare the two cameras' clocks (the same clock).
            for (int side = 0; side < 2; ++side) {
                const double silentMs = lastFrameMs_[1 - side] - lastFrameMs_[side];
                if (silentMs > timeoutMs_)
                    return fail(HAL_ETIMEOUT, "camera " + cameras_[side].path() + " stopped delivering (no frame for " +
                                                  std::to_string(static_cast<int>(silentMs)) + " ms while " +
                                                  cameras_[1 - side].path() + " went on)");
            }
        }
    }

    int stop() override
    {
        int result = HAL_SUCCESS;
        for (V4l2Camera &camera : cameras_) {
            int code = camera.stop();
            if (code != HAL_SUCCESS && result == HAL_SUCCESS)
                result = fail(code, camera.message());
        }
        return result;
    }

    long droppedFrames() const override
    {
        long dropped = cameras_[0].driverDropped() + cameras_[1].driverDropped();
        if (pairer_)
            dropped += pairer_->dropped(Side::Left) + pairer_->dropped(Side::Right);
        return dropped;
    }

private:
    std::shared_ptr<V4l2System> system_;
    V4l2Camera cameras_[2];
    std::unique_ptr<FramePairer<cv::Mat>> pairer_;
    double periodMs_ = 1000.0 / 15.0;
    double timeoutMs_ = 2000.0;
    double lastFrameMs_[2] = {0.0, 0.0}; // newest frame time of each camera [ms]
    bool heardFrom_[2] = {false, false};
    long delivered_ = 0;
    cv::Mat left_, right_;
};

class SideBySideBackend final : public Backend {
public:
    explicit SideBySideBackend(std::shared_ptr<V4l2System> system) : system_(std::move(system)), camera_(*system_) {}

    int open(const std::string &source, const halOptions &options) override
    {
        if (source.empty() || source.find(',') != std::string::npos)
            return fail(HAL_EINVAL, "backend 'sbs' wants one device, got '" + source +
                                        "' (for two cameras use backend 'v4l2')");
        int code = camera_.open(source, requestOf(options));
        if (code != HAL_SUCCESS)
            return fail(code, camera_.message());
        if (camera_.width() % 2 != 0)
            return fail(HAL_EFORMAT, "camera " + source + " gives " + sizeText(camera_) +
                                         ", an odd width cannot be split into two views");
        timeoutMs_ = stallTimeoutMs(camera_.fps());
        return HAL_SUCCESS;
    }

    int start() override
    {
        int code = camera_.start();
        return code == HAL_SUCCESS ? code : fail(code, camera_.message());
    }

    int grab(halPair &pair) override
    {
        pair = halPair{};
        pair.index = delivered_;
        std::vector<int> readable;
        for (;;) {
            int count = system_->select({camera_.fd()}, static_cast<int>(timeoutMs_), readable);
            if (count == -EINTR)
                continue;
            if (count < 0)
                return fail(HAL_EIO, std::string("select on the camera failed: ") + std::strerror(-count));
            if (count == 0)
                return fail(HAL_ETIMEOUT, "camera " + camera_.path() + " stopped delivering (no frame for " +
                                              std::to_string(static_cast<int>(timeoutMs_)) + " ms)");
            CapturedFrame frame;
            int code = camera_.dequeue(frame);
            if (code == kNoFrameYet)
                continue;
            pair.tMs = frame.tMs;
            if (code != HAL_SUCCESS)
                return fail(code, camera_.message());
            whole_ = std::move(frame.bgr);
            // Views into one buffer: the stride stays the whole frame's.
            const int half = whole_.cols / 2;
            left_ = whole_.colRange(0, half);
            right_ = whole_.colRange(half, 2 * half);
            pair.left = view(left_);
            pair.right = view(right_);
            pair.index = delivered_++;
            return HAL_SUCCESS;
        }
    }

    int stop() override
    {
        int code = camera_.stop();
        return code == HAL_SUCCESS ? code : fail(code, camera_.message());
    }

    long droppedFrames() const override { return camera_.driverDropped(); }

private:
    std::shared_ptr<V4l2System> system_;
    V4l2Camera camera_;
    double timeoutMs_ = 2000.0;
    long delivered_ = 0;
    cv::Mat whole_, left_, right_;
};

} // namespace

std::unique_ptr<Backend> makeDualV4l2Backend(std::shared_ptr<V4l2System> system)
{
    return std::make_unique<DualV4l2Backend>(std::move(system));
}

std::unique_ptr<Backend> makeSideBySideBackend(std::shared_ptr<V4l2System> system)
{
    return std::make_unique<SideBySideBackend>(std::move(system));
}

std::unique_ptr<Backend> makeV4l2Backend()
{
    return makeDualV4l2Backend(makeKernelV4l2System());
}

std::unique_ptr<Backend> makeSbsBackend()
{
    return makeSideBySideBackend(makeKernelV4l2System());
}

} // namespace hal
