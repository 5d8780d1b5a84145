/* module.cpp - the per-type routing of tlLocate/tlTrack to registered module routines. */
#include "tracker_internal.h"

int tlRegisterModule(tlTracker *tracker, tlObjectType type, tlLocateFn locate, tlTrackFn track,
                     void *moduleData)
{
    if (!tracker)
        return TL_EINVAL;
    if (type < 0 || type >= TL_MAX_TYPES)
        return _tlFail(tracker, TL_EINVAL, "object type %d out of range [0, %d)", type,
                       TL_MAX_TYPES);
    tracker->modules[type] = _tlModuleEntry{locate, track, moduleData};
    return TL_SUCCESS;
}

int tlUnregisterModule(tlTracker *tracker, tlObjectType type)
{
    return tlRegisterModule(tracker, type, nullptr, nullptr, nullptr);
}

int tlLocate(tlTracker *tracker, tlPoint *location, tlObjectType type, const tlBox *box,
             tlObject *object, void *objectParam)
{
    if (!tracker || !location || !object)
        return tracker ? _tlFail(tracker, TL_EINVAL, "tlLocate: NULL location or object")
                       : TL_EINVAL;
    if (type < 0 || type >= TL_MAX_TYPES)
        return _tlFail(tracker, TL_EINVAL, "tlLocate: object type %d out of range", type);
    const _tlModuleEntry &entry = tracker->modules[type];
    if (entry.locate)
        return entry.locate(tracker, location, box, object, objectParam, entry.data);
    return tlLocateStdObject(tracker, location, box, object);
}

int tlTrack(tlTracker *tracker, tlPoint *location, tlObjectType type, tlObject *object,
            void *objectParam)
{
    if (!tracker || !location || !object)
        return tracker ? _tlFail(tracker, TL_EINVAL, "tlTrack: NULL location or object")
                       : TL_EINVAL;
    if (type < 0 || type >= TL_MAX_TYPES)
        return _tlFail(tracker, TL_EINVAL, "tlTrack: object type %d out of range", type);
    const _tlModuleEntry &entry = tracker->modules[type];
    if (entry.track)
        return entry.track(tracker, location, object, objectParam, entry.data);
    return tlTrackStdObject(tracker, location, object);
}
