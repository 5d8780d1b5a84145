/* v4l2_backends.h - the live backends ("v4l2": two cameras paired by timestamp; "sbs": one side-by-side camera) over an injectable V4l2System. */
#ifndef HAL_V4L2_BACKENDS_H
#define HAL_V4L2_BACKENDS_H

#include "../backend.h"
#include "v4l2_system.h"

#include <memory>

namespace hal {

/* Source "/dev/videoL,/dev/videoR": both started together, frames paired by
 * nearest timestamps within half a frame period, the pair stamped with the
 * mean. Options: width, height, fps, pixelFormat apply to both cameras. */
std::unique_ptr<Backend> makeDualV4l2Backend(std::shared_ptr<V4l2System> system);

/* Source "/dev/videoN": one camera whose frame holds the left view in its
 * left half and the right view in its right half. options.width is the
 * whole frame's width (twice one view's). */
std::unique_ptr<Backend> makeSideBySideBackend(std::shared_ptr<V4l2System> system);

} // namespace hal

#endif /* HAL_V4L2_BACKENDS_H */
