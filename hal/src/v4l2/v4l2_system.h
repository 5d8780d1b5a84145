/* v4l2_system.h - the system calls the V4L2 backends make, behind an interface so tests can script a device (frames, errors, unplugging). */
#ifndef HAL_V4L2_SYSTEM_H
#define HAL_V4L2_SYSTEM_H

#include <sys/types.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace hal {

/* Every call returns 0 (or a count / descriptor) on success and -errno on
 * failure, so no caller reads the global errno. */
class V4l2System {
public:
    virtual ~V4l2System() = default;

    /* Opens a device node read-write, non-blocking. RETURN fd >= 0 or -errno. */
    virtual int open(const std::string &path) = 0;
    virtual int close(int fd) = 0;

    /* ioctl(fd, request, arg), retried on EINTR. RETURN 0 or -errno. */
    virtual int xioctl(int fd, unsigned long request, void *arg) = 0;

    /* Maps a driver buffer. RETURN the address, or nullptr (with -errno in
     * `error`). Unmapped with munmap. */
    virtual void *mmap(int fd, size_t length, off_t offset, int &error) = 0;
    virtual int munmap(void *address, size_t length) = 0;

    /* Waits up to timeoutMs for any of `fds` to have a frame. Writes the
     * ready ones to `readable`. RETURN their number, 0 on timeout, -errno. */
    virtual int select(const std::vector<int> &fds, int timeoutMs, std::vector<int> &readable) = 0;

    /* CLOCK_MONOTONIC [ms], the clock V4L2 stamps frames with; used only
     * for a driver that does not stamp them. */
    virtual double monotonicMs() = 0;
};

/* The real system calls. */
std::shared_ptr<V4l2System> makeKernelV4l2System();

} // namespace hal

#endif /* HAL_V4L2_SYSTEM_H */
