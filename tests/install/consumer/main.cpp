// main.cpp - uses the installed trackLib, hmLib and hal as an application would.
#include <hal/hal.h>
#include <hmlib/hmLib.h>
#include <tracklib/trackLib.h>

#include <cstdio>
#include <cstring>

int main()
{
    tlTracker *tracker = tlTrackerCreate(nullptr);
    if (!tracker)
        return 1;
    int status = 0;
    {
        hlTrackLibBackend backend(tracker);
        hlHuman human(backend);
        human.init();
        status = human.status() == hlStatus::Init ? 0 : 1;
    }
    tlTrackerDestroy(tracker);
    if (std::strcmp(halBackends()[0], "replay") != 0)
        status = 1;
    std::printf("hot_consumer: %s\n", status == 0 ? "ok" : "failed");
    return status;
}
