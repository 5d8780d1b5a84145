/* hal.cpp - the C entry points of the grabber contract, dispatching to a backend chosen by name. */
#include "backend.h"

#include <cstdio>
#include <cstring>
#include <new>

struct halGrabber {
    std::unique_ptr<hal::Backend> backend;
    bool started = false;
};

namespace {

struct BackendEntry {
    const char *name;
    hal::BackendFactory factory;
};

/* The backends built in, by name (keep kBackendNames in the same order).
 * "template" is the skeleton for newcomers; it is listed because its
 * synthetic pattern lets the apps and tests run without a camera. */
const BackendEntry kBackends[] = {
    {"replay", hal::makeReplayBackend},
    {"template", hal::makeTemplateBackend},
    {"v4l2", hal::makeV4l2Backend},
    {"sbs", hal::makeSbsBackend},
};

const char *const kBackendNames[] = {"replay", "template", "v4l2", "sbs", nullptr};

void writeError(char *err, int errLen, const std::string &message)
{
    if (err && errLen > 0)
        std::snprintf(err, static_cast<size_t>(errLen), "%s", message.c_str());
}

} // namespace

halGrabber *halOpen(const char *backend, const char *source, const halOptions *options,
                    char *err, int errLen)
{
    if (!backend || !source) {
        writeError(err, errLen, "halOpen: backend and source must be given");
        return nullptr;
    }
    hal::BackendFactory factory = nullptr;
    for (const BackendEntry &entry : kBackends)
        if (std::strcmp(entry.name, backend) == 0)
            factory = entry.factory;
    if (!factory) {
        std::string known;
        for (const BackendEntry &entry : kBackends)
            known += std::string(known.empty() ? "" : ", ") + entry.name;
        writeError(err, errLen, std::string("no grabber backend '") + backend +
                                    "' (available: " + known + ")");
        return nullptr;
    }
    halOptions defaults{};
    std::unique_ptr<hal::Backend> instance = factory();
    if (!instance || instance->open(source, options ? *options : defaults) != HAL_SUCCESS) {
        writeError(err, errLen, instance ? instance->message() : "out of memory");
        return nullptr;
    }
    halGrabber *grabber = new (std::nothrow) halGrabber;
    if (!grabber) {
        writeError(err, errLen, "out of memory");
        return nullptr;
    }
    grabber->backend = std::move(instance);
    return grabber;
}

int halStart(halGrabber *grabber)
{
    if (!grabber)
        return HAL_EINVAL;
    int code = grabber->backend->start();
    grabber->started = code == HAL_SUCCESS;
    return code;
}

int halGrab(halGrabber *grabber, halPair *pair)
{
    if (!grabber || !pair)
        return HAL_EINVAL;
    if (!grabber->started)
        return HAL_EINVAL;
    return grabber->backend->grab(*pair);
}

int halStop(halGrabber *grabber)
{
    if (!grabber)
        return HAL_EINVAL;
    if (!grabber->started)
        return HAL_SUCCESS;
    grabber->started = false;
    return grabber->backend->stop();
}

void halClose(halGrabber *grabber)
{
    if (!grabber)
        return;
    halStop(grabber);
    delete grabber;
}

const char *halError(const halGrabber *grabber)
{
    return grabber ? grabber->backend->message().c_str() : "no grabber";
}

long halFrameCount(const halGrabber *grabber)
{
    return grabber ? grabber->backend->frameCount() : -1;
}

long halDroppedFrames(const halGrabber *grabber)
{
    return grabber ? grabber->backend->droppedFrames() : 0;
}

const char *const *halBackends(void)
{
    return kBackendNames;
}
