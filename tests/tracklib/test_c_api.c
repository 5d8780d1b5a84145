/* test_c_api.c - compiles every public header as C99 and drives the C API end to end. */
#include <tracklib/trackLib.h>
#include <hal/hal.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;
#define CHECK(cond)                                                            \
    do {                                                                       \
        if (!(cond)) {                                                         \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
            ++failures;                                                        \
        }                                                                      \
    } while (0)

/* A module routine that claims every object it is asked to locate. */
static int fakeLocate(tlTracker *tracker, tlPoint *location, const tlBox *box,
                      tlObject *object, void *objectParam, void *moduleData)
{
    (void)tracker;
    (void)box;
    (void)objectParam;
    ++*(int *)moduleData;
    location->wx = 1.0;
    object->status = TL_OK;
    return TL_OK;
}

int main(void)
{
    tlParams params;
    tlTracker *tracker;
    tlObject *object;
    tlCalib calib;
    tlRectified geometry;
    tlPoint point, back;
    tlTimer timer;
    int calls = 0;
    unsigned char *pixels;
    tlImage left;
    char err[256];
    halGrabber *grabber;

    tlParamsDefault(&params);
    CHECK(params.skin.nrMin == TL_SKIN_NR_MIN && params.skin.ngMax == TL_SKIN_NG_MAX);
    CHECK(params.trackHistThreshold > 0.65 && params.trackHistThreshold < 0.67);

    tracker = tlTrackerCreate(&params);
    CHECK(tracker != NULL);
    object = tlObjectCreate(tracker, TL_STD);
    CHECK(object != NULL && object->status == TL_INIT);

    /* No calibration yet: a clear error code and a message, no crash. */
    pixels = calloc(64 * 48 * 3, 1);
    left.width = 64;
    left.height = 48;
    left.stride = 64 * 3;
    left.channels = 3;
    left.data = pixels;
    CHECK(tlTrackerSetImages(tracker, &left, &left, 0.0) == TL_ENOCALIB);
    CHECK(strlen(tlTrackerError(tracker)) > 0);

    /* An already rectified pair: f = 500 px, baseline 10 cm, rig at 120 cm. */
    tlCalibRectifiedPair(&calib, 64, 48, 500.0, 10.0, 120.0, 0.0);
    CHECK(tlTrackerSetCalib(tracker, &calib) == 0);
    CHECK(tlTrackerGeometry(tracker, &geometry) == 0);
    CHECK(fabs(geometry.baselineCm - 10.0) < 1e-9);
    CHECK(tlTrackerSetImages(tracker, &left, &left, 40.0) == 0);
    CHECK(tlTrackerTime(tracker) == 40.0);

    /* On the optical axis at disparity 50 px: depth f b / d = 100 cm. */
    memset(&point, 0, sizeof point);
    point.ix = geometry.cx;
    point.iy = geometry.cy;
    point.id = 50.0;
    CHECK(tlImage2World(tracker, &point, &point) == 0);
    CHECK(fabs(point.wz - 100.0) < 1e-6 && fabs(point.wy - 120.0) < 1e-6);
    back = point;
    CHECK(tlWorld2Image(tracker, &point, &back) == 0);
    CHECK(fabs(back.id - 50.0) < 1e-6);

    /* Module dispatch. */
    CHECK(tlRegisterModule(tracker, TL_HL_HEAD, fakeLocate, NULL, &calls) == 0);
    CHECK(tlLocate(tracker, &point, TL_HL_HEAD, NULL, object, NULL) == TL_OK);
    CHECK(calls == 1);
    CHECK(tlRegisterModule(tracker, (tlObjectType)TL_MAX_TYPES, fakeLocate, NULL, NULL) == TL_EINVAL);

    tlTimerReset(&timer, 1000.0);
    CHECK(tlTimerGet(&timer, 5.0e9) == 5.0e9 - 1000.0); /* no wrap after 57 days */

    /* The grabber contract: an unknown backend and a missing directory fail
     * with a message instead of crashing. */
    grabber = halOpen("no-such-backend", "x", NULL, err, (int)sizeof err);
    CHECK(grabber == NULL && strstr(err, "no-such-backend") != NULL);
    grabber = halOpen("replay", "/nonexistent/recording", NULL, err, (int)sizeof err);
    CHECK(grabber == NULL && strlen(err) > 0);

    tlObjectDestroy(object);
    tlTrackerDestroy(tracker);
    free(pixels);
    if (failures)
        fprintf(stderr, "%d check(s) failed\n", failures);
    return failures ? 1 : 0;
}
