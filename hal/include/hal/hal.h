/* hal.h - the grabber contract: open, start, grab a synchronised stereo pair, stop, close. */
#ifndef HAL_HAL_H
#define HAL_HAL_H

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes: 0 success, HAL_EOF at the end of a finite source, negative
 * on failure (message from halError). */
typedef enum halCode {
    HAL_SUCCESS = 0,
    HAL_EOF = 1,          /* no more frames (replay finished)                */
    HAL_EINVAL = -1,      /* bad argument or call out of order               */
    HAL_ENOBACKEND = -2,  /* no backend of that name                         */
    HAL_ENODEV = -3,      /* the source does not exist or went away          */
    HAL_EACCES = -4,      /* permission denied                               */
    HAL_EFORMAT = -5,     /* the source cannot give that size/format, or a file is malformed */
    HAL_ECORRUPT = -6,    /* this frame is unreadable; the next grab goes on */
    HAL_ETIMEOUT = -7,    /* the source stopped delivering                   */
    HAL_EIO = -8
} halCode;

/* An image the grabber owns: 8-bit BGR, rows `stride` bytes apart; valid
 * until the next halGrab or halClose. Same layout as trackLib's tlImage. */
typedef struct halImage {
    int width;
    int height;
    int stride;
    int channels;
    unsigned char *data;
} halImage;

/* A synchronised stereo pair. */
typedef struct halPair {
    halImage left;
    halImage right;
    double tMs;   /* timestamp [ms]: recorded (replay) or monotonic (live) */
    long index;   /* frame index in the source                             */
} halPair;

/* Options common to every backend (0 = the backend's default). */
typedef struct halOptions {
    int width, height; /* requested size (live)                             */
    double fps;        /* requested rate (live), or frame spacing for a
                          recording without frames.csv (default 15)         */
    const char *pixelFormat; /* "YUYV", "MJPG" or NULL (live)             */
} halOptions;

typedef struct halGrabber halGrabber;

/* Opens the source `source` with the backend named `backend` (see
 * halBackends and docs/CAMERAS.md):
 *   "replay"   a recorded-sequence directory (CONTRACTS.md section 4);
 *   "v4l2"     two V4L2 cameras "/dev/videoL,/dev/videoR", frames paired by
 *              nearest timestamp (within half a frame period);
 *   "sbs"      one V4L2 camera "/dev/videoN" whose frame holds the left and
 *              right views side by side (options->width = the whole frame);
 *   "template" a synthetic moving pattern (source: frame count, "" endless),
 *              the skeleton for a new backend and a camera-less source.
 * `options` may be NULL. RETURN the grabber, or NULL with a one-line message
 * in `err` (errLen bytes) naming the file or device at fault. */
halGrabber *halOpen(const char *backend, const char *source, const halOptions *options,
                    char *err, int errLen);

/* Starts delivery. RETURN 0 or a negative halCode. */
int halStart(halGrabber *grabber);

/* Waits for the next pair and fills `pair` (images owned by the grabber).
 * RETURN 0; HAL_EOF when a finite source is done; HAL_ECORRUPT when frame
 * pair->index could not be read (pair->tMs is still set; grab again to go
 * on); another negative halCode when the source failed. */
int halGrab(halGrabber *grabber, halPair *pair);

/* Stops delivery (halStart may follow). RETURN 0 or a negative halCode. */
int halStop(halGrabber *grabber);

/* Stops if needed and frees everything. NULL is accepted. */
void halClose(halGrabber *grabber);

/* The message for the last failure, "" if none (owned by the grabber). */
const char *halError(const halGrabber *grabber);

/* Number of frames of a finite source, -1 for a live one. */
long halFrameCount(const halGrabber *grabber);

/* Frames lost since halOpen: left or right frames left unpaired, or
 * frames the driver skipped (0 for replay). */
long halDroppedFrames(const halGrabber *grabber);

/* The names of the available backends, NULL-terminated (static storage). */
const char *const *halBackends(void);

#ifdef __cplusplus
}
#endif
#endif /* HAL_HAL_H */
