/* utility.cpp - image (u, v, d) <-> world (cm) conversions of CONTRACTS.md section 1, and point helpers. */
#include "tracker_internal.h"

#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

bool validGeometry(const tlRectified *geometry)
{
    return geometry && geometry->focalPx > 0 && geometry->baselineCm > 0 &&
           std::isfinite(geometry->cx) && std::isfinite(geometry->cy) &&
           std::isfinite(geometry->cameraHeightCm) && std::isfinite(geometry->cameraTiltDeg);
}

/* A point of the rectified left camera frame (x right, y down, z forward) [cm]. */
struct CameraPoint {
    double x, y, z;
};

CameraPoint imageToCamera(const tlRectified &geometry, double u, double v, double disparityPx)
{
    const double z = geometry.focalPx * geometry.baselineCm / disparityPx;
    return CameraPoint{(u - geometry.cx) * z / geometry.focalPx,
                       (v - geometry.cy) * z / geometry.focalPx, z};
}

/* world X = x, Y = h - (y cos t + z sin t), Z = z cos t - y sin t */
void cameraToWorld(const tlRectified &geometry, const CameraPoint &camera, double *X, double *Y,
                   double *Z)
{
    const double tilt = geometry.cameraTiltDeg * kPi / 180.0;
    const double c = std::cos(tilt), s = std::sin(tilt);
    *X = camera.x;
    *Y = geometry.cameraHeightCm - (camera.y * c + camera.z * s);
    *Z = camera.z * c - camera.y * s;
}

/* The exact inverse: with a = h - Y = y cos t + z sin t, y = a cos t - Z sin t
 * and z = a sin t + Z cos t (a rotation by t). */
CameraPoint worldToCamera(const tlRectified &geometry, double X, double Y, double Z)
{
    const double tilt = geometry.cameraTiltDeg * kPi / 180.0;
    const double c = std::cos(tilt), s = std::sin(tilt);
    const double below = geometry.cameraHeightCm - Y;
    return CameraPoint{X, below * c - Z * s, below * s + Z * c};
}

double worldDistance(const double a[3], const double b[3])
{
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
}

} // namespace

int tlImage2WorldGeom(const tlRectified *geometry, const tlPoint *src, tlPoint *dest)
{
    if (!validGeometry(geometry) || !src || !dest)
        return TL_EINVAL;
    if (!(src->id > 0) || !std::isfinite(src->ix) || !std::isfinite(src->iy) ||
        !std::isfinite(src->id))
        return TL_EINVAL;
    const CameraPoint camera = imageToCamera(*geometry, src->ix, src->iy, src->id);
    double X, Y, Z;
    cameraToWorld(*geometry, camera, &X, &Y, &Z);
    dest->wx = X;
    dest->wy = Y;
    dest->wz = Z;
    return TL_SUCCESS;
}

int tlWorld2ImageGeom(const tlRectified *geometry, const tlPoint *src, tlPoint *dest)
{
    if (!validGeometry(geometry) || !src || !dest)
        return TL_EINVAL;
    if (!std::isfinite(src->wx) || !std::isfinite(src->wy) || !std::isfinite(src->wz))
        return TL_EINVAL;
    const CameraPoint camera = worldToCamera(*geometry, src->wx, src->wy, src->wz);
    if (!(camera.z > 0))
        return TL_EINVAL; /* behind (or in the plane of) the camera: no image */
    const double f = geometry->focalPx;
    dest->ix = geometry->cx + f * camera.x / camera.z;
    dest->iy = geometry->cy + f * camera.y / camera.z;
    dest->id = f * geometry->baselineCm / camera.z;
    return TL_SUCCESS;
}

int tlImage2World(const tlTracker *tracker, const tlPoint *src, tlPoint *dest)
{
    if (!tracker)
        return TL_EINVAL;
    if (!tracker->hasCalib)
        return TL_ENOCALIB;
    return tlImage2WorldGeom(&tracker->geometry, src, dest);
}

int tlWorld2Image(const tlTracker *tracker, const tlPoint *src, tlPoint *dest)
{
    if (!tracker)
        return TL_EINVAL;
    if (!tracker->hasCalib)
        return TL_ENOCALIB;
    return tlWorld2ImageGeom(&tracker->geometry, src, dest);
}

double tlScaleWorld2Image(const tlRectified *geometry, double lengthCm, double disparityPx)
{
    /* lengthPx = lengthCm * f / z and z = f b / d, so f cancels */
    if (!validGeometry(geometry))
        return 0.0;
    return lengthCm * disparityPx / geometry->baselineCm;
}

double tlScaleImage2World(const tlRectified *geometry, double lengthPx, double disparityPx)
{
    if (!validGeometry(geometry) || !(disparityPx > 0))
        return 0.0;
    return lengthPx * geometry->baselineCm / disparityPx;
}

/* The box's depth extent is measured along the optical axis of the rectified
 * camera: its near and far faces are at z_c -+ wdepth / 2, and idisp is the
 * disparity of the near face minus that of the far face. For a tilted camera
 * wwidth / wheight / wdepth are therefore the extents in the camera's axes,
 * which is what the image can tell. */
int tlBox2World(const tlTracker *tracker, tlBox *box)
{
    if (!tracker || !box)
        return TL_EINVAL;
    if (!tracker->hasCalib)
        return TL_ENOCALIB;
    const tlRectified &geometry = tracker->geometry;
    if (!(box->id > 0) || box->idisp < 0 || box->iwidth < 0 || box->iheight < 0)
        return TL_EINVAL;
    tlPoint centre = tlPoint{0, 0, 0, box->ix, box->iy, box->id};
    const int status = tlImage2WorldGeom(&geometry, &centre, &centre);
    if (status != TL_SUCCESS)
        return status;
    const double k = geometry.focalPx * geometry.baselineCm; /* z * d [cm px] */
    const double zc = k / box->id;
    box->wx = centre.wx;
    box->wy = centre.wy;
    box->wz = centre.wz;
    box->wwidth = tlScaleImage2World(&geometry, box->iwidth, box->id);
    box->wheight = tlScaleImage2World(&geometry, box->iheight, box->id);
    /* idisp = k / (zc - w/2) - k / (zc + w/2) solved for w; the rationalised
     * root 2 idisp zc^2 / (k + sqrt(k^2 + idisp^2 zc^2)) stays exact at idisp 0 */
    box->wdepth = 2.0 * box->idisp * zc * zc /
                  (k + std::sqrt(k * k + box->idisp * box->idisp * zc * zc));
    return TL_SUCCESS;
}

int tlBox2Image(const tlTracker *tracker, tlBox *box)
{
    if (!tracker || !box)
        return TL_EINVAL;
    if (!tracker->hasCalib)
        return TL_ENOCALIB;
    const tlRectified &geometry = tracker->geometry;
    if (box->wwidth < 0 || box->wheight < 0 || box->wdepth < 0)
        return TL_EINVAL;
    tlPoint centre = tlPointMake(box->wx, box->wy, box->wz);
    const int status = tlWorld2ImageGeom(&geometry, &centre, &centre);
    if (status != TL_SUCCESS)
        return status;
    const double k = geometry.focalPx * geometry.baselineCm;
    const double zc = k / centre.id;
    const double zNear = zc - box->wdepth / 2.0, zFar = zc + box->wdepth / 2.0;
    if (!(zNear > 0))
        return TL_EINVAL; /* the near face would be behind the camera */
    box->ix = centre.ix;
    box->iy = centre.iy;
    box->id = centre.id;
    box->iwidth = tlScaleWorld2Image(&geometry, box->wwidth, centre.id);
    box->iheight = tlScaleWorld2Image(&geometry, box->wheight, centre.id);
    box->idisp = k / zNear - k / zFar;
    return TL_SUCCESS;
}

int tlSameObject(const tlTracker *tracker, const tlPoint *location1, const tlPoint *location2)
{
    if (!tracker || !location1 || !location2)
        return 0;
    const tlParams &params = tracker->params;
    if (tracker->hasCalib) {
        /* World positions: from the image members when they carry a disparity
         * (trackLib's measurement), else the world members as given. */
        double world1[3] = {location1->wx, location1->wy, location1->wz};
        double world2[3] = {location2->wx, location2->wy, location2->wz};
        tlPoint converted;
        if (tlImage2WorldGeom(&tracker->geometry, location1, &converted) == TL_SUCCESS) {
            world1[0] = converted.wx, world1[1] = converted.wy, world1[2] = converted.wz;
        }
        if (tlImage2WorldGeom(&tracker->geometry, location2, &converted) == TL_SUCCESS) {
            world2[0] = converted.wx, world2[1] = converted.wy, world2[2] = converted.wz;
        }
        return worldDistance(world1, world2) < params.minDistCm ? 1 : 0;
    }
    /* Without a calibration: disparities within minDispDiff and image
     * positions closer than minDistCm at that disparity, sized with the seed's
     * empirical TL_SCALE_W2I(dim, disp) = 6 + disp * dim / 30 [px]. */
    if (std::fabs(location1->id - location2->id) >= params.minDispDiff)
        return 0;
    const double meanDisparity = 0.5 * (location1->id + location2->id);
    const double minDistPx = 6.0 + meanDisparity * params.minDistCm / 30.0;
    return tlDistanceBetween(location1, location2) < minDistPx ? 1 : 0;
}

double tlDistanceBetween(const tlPoint *location1, const tlPoint *location2)
{
    if (!location1 || !location2)
        return 0.0;
    return std::hypot(location1->ix - location2->ix, location1->iy - location2->iy);
}

void tlCopyPoint(const tlPoint *src, tlPoint *dest)
{
    if (src && dest)
        *dest = *src;
}
