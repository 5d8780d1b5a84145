/* timer.c - stopwatches driven by frame timestamps (no wall clock, no wrap). */
#include <tracklib/tlTimer.h>

void tlTimerReset(tlTimer *timer, double nowMs)
{
    if (!timer)
        return;
    timer->refMs = nowMs;
    timer->started = 1;
}

double tlTimerGet(const tlTimer *timer, double nowMs)
{
    if (!timer || !timer->started)
        return 0.0;
    return nowMs - timer->refMs;
}
