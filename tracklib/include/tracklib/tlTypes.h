/* tlTypes.h - trackLib's shared C types: image views, points, boxes, objects, codes. */
#ifndef TRACKLIB_TLTYPES_H
#define TRACKLIB_TLTYPES_H

#ifdef __cplusplus
extern "C" {
#endif

/* ----- return codes ------------------------------------------------------
 * Functions that can fail return 0 (TL_SUCCESS) or one of these negative
 * codes; the tracker context keeps a message for a person (tlTrackerError). */
typedef enum tlError {
    TL_SUCCESS = 0,
    TL_EINVAL = -1,    /* an argument is NULL, out of range or inconsistent  */
    TL_ENOTFOUND = -2, /* nothing matched (no blob, object not located)      */
    TL_EIO = -3,       /* a file could not be read or written                */
    TL_EFORMAT = -4,   /* a file was read but its content is wrong           */
    TL_ESIZE = -5,     /* image sizes disagree with each other or the calib  */
    TL_ENOCALIB = -6,  /* the operation needs a calibration                  */
    TL_ENOIMAGES = -7, /* the operation needs a stereo pair (tlTrackerSetImages) */
    TL_ENOMEM = -8,
    TL_EINTERNAL = -9
} tlError;

/* ----- object status (the seed's TL_OK ... codes, now non-negative) ----- */
typedef enum tlStatus {
    TL_INIT = 0,     /* never located                                      */
    TL_OK = 1,       /* located or tracked in the last frame               */
    TL_OCCLUDED = 2, /* missed once: searched in a wider window next frame */
    TL_LOST = 3      /* missed twice: must be located again                */
} tlStatus;

/* ----- object types (the seed's table 5.2) -------------------------------
 * trackLib implements TL_STD; the others are reserved for hmLib, whose
 * module registers routines for them (tlRegisterModule). Values up to
 * TL_MAX_TYPES - 1 are free for other models. */
typedef enum tlObjectType {
    TL_STD = 0,
    TL_HL_HEAD = 1,
    TL_HL_L_HAND = 2,
    TL_HL_R_HAND = 3,
    TL_MAX_TYPES = 16
} tlObjectType;

/* ----- images --------------------------------------------------------------
 * A view of pixels the caller owns: 8-bit samples, `channels` interleaved
 * (3 = BGR, OpenCV's order; 1 = grey or a 0/255 mask), rows `stride` bytes
 * apart. trackLib never frees `data`. */
typedef struct tlImage {
    int width;
    int height;
    int stride;   /* bytes from one row to the next (>= width * channels) */
    int channels; /* 1 or 3 */
    unsigned char *data;
} tlImage;

/* A disparity map: float pixels in pixels of disparity (u_left - u_right),
 * TL_DISP_INVALID where no reliable match was found. `stride` in bytes. */
#define TL_DISP_INVALID (-1.0f)
typedef struct tlDispImage {
    int width;
    int height;
    int stride;
    float *data;
} tlDispImage;

/* A rectangle of pixels: columns [x, x + width), rows [y, y + height). */
typedef struct tlWindow {
    int x;
    int y;
    int width;
    int height;
} tlWindow;

/* ----- geometry (the seed's section 5.5.1 contract) -----------------------
 * hmLib reads and writes only the w* members; the i* members are trackLib's.
 * World frame and units: ../CONTRACTS.md section 1 (cm, Y up, Z forward). */
typedef struct tlPoint {
    double wx, wy, wz; /* world frame [cm]                                  */
    double ix, iy, id; /* rectified left image: u, v [px] and disparity [px] */
} tlPoint;

/* A volume: centre plus full extents, in the world and in the image. */
typedef struct tlBox {
    double wx, wy, wz;               /* centre, world [cm]                  */
    double wwidth, wheight, wdepth;  /* extents along X, Y, Z [cm]          */
    double ix, iy, id;               /* centre in the image: u, v, d [px]   */
    double iwidth, iheight, idisp;   /* extents in u, v [px], disparity [px] */
} tlBox;

/* Normalised colour bounds, 0-255 scale: nr = 255 R / (R+G+B), likewise ng.
 * A pixel passes when nrMin <= nr <= nrMax and ngMin <= ng <= ngMax. */
typedef struct tlColorBounds {
    int nrMin, nrMax;
    int ngMin, ngMax;
} tlColorBounds;

/* ----- the tracker object (the seed's tlObject) ---------------------------
 * Everything the tracker needs to find one object again: its colour and
 * size, its filter coefficients, and the result of the last search.
 * Created by tlObjectCreate (which fills defaults from the tracker params),
 * freed by tlObjectDestroy; the fields are plain data a module may read and
 * write. */
typedef struct tlObject {
    tlObjectType type;
    tlStatus status;

    /* what it looks like */
    tlColorBounds color;
    double widthCm, heightCm; /* expected size in the world                 */
    int erodeCoeff;           /* morphological filter sizes [px]            */
    int dilateCoeff;

    /* how to search */
    double locateThreshold; /* minimum blob fill to accept a location [%]    */
    double locateDispTolerance; /* +- disparity [px] around the histogram peak */
    double trackThreshold;  /* minimum blob fill to keep tracking [%]       */
    double trackDispRange;  /* +- disparity [px] around the prediction      */
    double trackWinExtraCm; /* margin around the object in the window [cm]  */
    int locateMinSidePx;    /* smallest blob side located [px]; 0: trackLib's
                             * default (8 px, the speckle bound)           */
    double locateSurfaceBandPx; /* a blob measured farther than this [px]
                             * from its histogram peak and failing its pair
                             * correlation is judged again on the peak's own
                             * pixels within this of it; 0: off
                             * (tlParams::locateSurfaceBandPx)             */
    int locateCoreSidePx;   /* a blob failing its pair correlation is judged
                             * again on its central two thirds, at the
                             * threshold times this side over the patch's
                             * geometric mean side; 0: off
                             * (tlParams::locateCoreSidePx)                */
    int locateShiftPx;      /* a blob failing its pair correlation is judged
                             * again with its box this many whole pixels
                             * nearer and farther; 0: off
                             * (tlParams::locateShiftPx)                   */

    /* result of the last locate/track */
    tlPoint location;     /* where it is now                                 */
    tlPoint lastLocation; /* where it was at the previous successful search  */
    double velocity[3];   /* image velocity: du, dv [px/s], dd [px/s]         */
    double timeMs;        /* timestamp of `location`                         */
    double confidence;    /* fill of the best blob [%]                       */
    double shapeChange;   /* change of blob area from the last frame [%]     */
    double areaPx;        /* filtered pixels of the object                   */
    double sizePx[2];     /* blob width and height in the image [px]         */
    tlWindow window;      /* window processed at the last search             */
    int missCount;        /* consecutive failed searches                     */

    void *user; /* free for the owner (hmLib stores its hlObject here) */
} tlObject;

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLTYPES_H */
