/* tlTimer.h - stopwatches driven by the frames' timestamps (never a wall clock). */
#ifndef TRACKLIB_TLTIMER_H
#define TRACKLIB_TLTIMER_H

#ifdef __cplusplus
extern "C" {
#endif

/* The seed's tlTimer read Windows' timeGetTime() and wrapped every 49.7
 * days; this one holds a reference timestamp in double milliseconds, so it
 * never wraps and replays deterministically. */
typedef struct tlTimer {
    double refMs;
    int started;
} tlTimer;

/* Sets the reference time to `nowMs`. */
void tlTimerReset(tlTimer *timer, double nowMs);

/* RETURN the milliseconds elapsed from the last reset to `nowMs`, or 0 if the
 * timer was never reset. */
double tlTimerGet(const tlTimer *timer, double nowMs);

#ifdef __cplusplus
}
#endif
#endif /* TRACKLIB_TLTIMER_H */
