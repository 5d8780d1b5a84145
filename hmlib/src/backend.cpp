/// @file backend.cpp - hlTrackerBackend over trackLib: tlLocate/tlTrack with the human as objectParam.
#include <hmlib/hlModule.h>
#include <hmlib/hlTrackerBackend.h>

#include <tracklib/tlLocate.h>
#include <tracklib/tlTrack.h>

void hlTrackLibBackend::initObject(tlObjectType type, tlObject &object)
{
    tlObjectInit(tracker_, &object, type);
    hlModuleObjectDefaults(moduleParams_, type, &object);
}

int hlTrackLibBackend::locate(tlObjectType type, const tlBox *box, tlObject &object,
                              tlPoint &location, void *model)
{
    return tlLocate(tracker_, &location, type, box, &object, model);
}

int hlTrackLibBackend::track(tlObjectType type, tlObject &object, tlPoint &location, void *model)
{
    return tlTrack(tracker_, &location, type, &object, model);
}
