/* v4l2_system.cpp - the kernel implementation of V4l2System: open, ioctl, mmap, select, the monotonic clock. */
#include "v4l2_system.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/select.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>

namespace hal {
namespace {

class KernelV4l2System final : public V4l2System {
public:
    int open(const std::string &path) override
    {
        int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
        return fd >= 0 ? fd : -errno;
    }

    int close(int fd) override { return ::close(fd) == 0 ? 0 : -errno; }

    int xioctl(int fd, unsigned long request, void *arg) override
    {
        int result;
        do {
            result = ::ioctl(fd, request, arg);
        } while (result == -1 && errno == EINTR);
        return result == -1 ? -errno : 0;
    }

    void *mmap(int fd, size_t length, off_t offset, int &error) override
    {
        void *address = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, offset);
        if (address == MAP_FAILED) {
            error = -errno;
            return nullptr;
        }
        error = 0;
        return address;
    }

    int munmap(void *address, size_t length) override { return ::munmap(address, length) == 0 ? 0 : -errno; }

    int select(const std::vector<int> &fds, int timeoutMs, std::vector<int> &readable) override
    {
        readable.clear();
        fd_set set;
        FD_ZERO(&set);
        int highest = -1;
        for (int fd : fds) {
            FD_SET(fd, &set);
            highest = fd > highest ? fd : highest;
        }
        timeval timeout{timeoutMs / 1000, (timeoutMs % 1000) * 1000};
        int ready = ::select(highest + 1, &set, nullptr, nullptr, &timeout);
        if (ready < 0)
            return -errno; // -EINTR lets the caller look at its stop flag
        for (int fd : fds)
            if (FD_ISSET(fd, &set))
                readable.push_back(fd);
        return static_cast<int>(readable.size());
    }

    double monotonicMs() override
    {
        timespec now{};
        clock_gettime(CLOCK_MONOTONIC, &now);
        return now.tv_sec * 1000.0 + now.tv_nsec / 1e6;
    }
};

} // namespace

std::shared_ptr<V4l2System> makeKernelV4l2System()
{
    return std::make_shared<KernelV4l2System>();
}

} // namespace hal
