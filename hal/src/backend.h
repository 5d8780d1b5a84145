/* backend.h - what a grabber backend implements (internal; see template/ for a skeleton). */
#ifndef HAL_BACKEND_H
#define HAL_BACKEND_H

#include <hal/hal.h>

#include <memory>
#include <string>

namespace hal {

/* One grabber backend. halOpen creates it through its factory; the C
 * functions of hal.h forward to these methods. Methods return halCode and
 * set message() on failure. */
class Backend {
public:
    virtual ~Backend() = default;
    virtual int open(const std::string &source, const halOptions &options) = 0;
    virtual int start() = 0;
    virtual int grab(halPair &pair) = 0;
    virtual int stop() = 0;
    virtual long frameCount() const { return -1; }
    /* Frames lost since open (unpaired, or skipped by the driver). */
    virtual long droppedFrames() const { return 0; }

    const std::string &message() const { return message_; }

protected:
    int fail(int code, std::string message)
    {
        message_ = std::move(message);
        return code;
    }

private:
    std::string message_;
};

using BackendFactory = std::unique_ptr<Backend> (*)();

/* Factories of the built-in backends (one per folder of hal/src/). */
std::unique_ptr<Backend> makeReplayBackend();
std::unique_ptr<Backend> makeTemplateBackend();
std::unique_ptr<Backend> makeV4l2Backend(); // two V4L2 cameras (v4l2/)
std::unique_ptr<Backend> makeSbsBackend();  // one side-by-side V4L2 camera (v4l2/)

} // namespace hal

#endif /* HAL_BACKEND_H */
