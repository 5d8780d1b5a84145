/* tlCalib.h - stereo calibration (calib.yml of CONTRACTS.md section 4) and rectification. */
#ifndef TRACKLIB_TLCALIB_H
#define TRACKLIB_TLCALIB_H

#include "tlCommon.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The content of calib.yml. Matrices row-major; distortion in OpenCV order
 * (k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 tx ty, unused entries 0). */
typedef struct tlCalib {
    int imageWidth, imageHeight;
    double M1[9], D1[14];
    double M2[9], D2[14];
    double R[9];            /* left -> right rotation                       */
    double T[3];            /* left -> right translation [cm]               */
    double cameraHeightCm;  /* rig height above the floor (default 120)     */
    double cameraTiltDeg;   /* pitch down, positive looking down (default 0) */
} tlCalib;

/* The rectified geometry derived from a tlCalib (stereoRectify with
 * CALIB_ZERO_DISPARITY, alpha 0): disparity d at (u, v) is at depth
 * z = focalPx * baselineCm / d in the rectified left camera. */
typedef struct tlRectified {
    int width, height;
    double focalPx;
    double cx, cy;          /* principal point of the rectified views [px]  */
    double baselineCm;      /* > 0                                          */
    double cameraHeightCm;
    double cameraTiltDeg;
} tlRectified;

/* Reads calib.yml at `path` into `calib`. Missing camera_height_cm and
 * camera_tilt_deg take their defaults. RETURN 0, TL_EIO (cannot open) or
 * TL_EFORMAT (a key is missing or malformed); the message, naming the file
 * and the key, goes to `err` (errLen bytes; may be NULL). */
int tlCalibLoad(const char *path, tlCalib *calib, char *err, int errLen);

/* Writes `calib` to `path` in the same format. RETURN 0 or TL_EIO. */
int tlCalibSave(const char *path, const tlCalib *calib, char *err, int errLen);

/* A calibration for a pair that is already rectified: focal `focalPx`,
 * principal point at the image centre, baseline `baselineCm`, no distortion. */
void tlCalibRectifiedPair(tlCalib *calib, int width, int height,
                          double focalPx, double baselineCm,
                          double cameraHeightCm, double cameraTiltDeg);

/* Installs `calib` in the tracker: computes the rectification maps (none
 * when the pair is already rectified) and the rectified geometry.
 * RETURN 0 or TL_EINVAL (message in tlTrackerError). */
int tlTrackerSetCalib(tlTracker *tracker, const tlCalib *calib);

/* tlCalibLoad + tlTrackerSetCalib. */
int tlTrackerLoadCalib(tlTracker *tracker, const char *path);

/* The rectified geometry in use. RETURN 0 or TL_ENOCALIB. */
int tlTrackerGeometry(const tlTracker *tracker, tlRectified *geometry);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLCALIB_H */
