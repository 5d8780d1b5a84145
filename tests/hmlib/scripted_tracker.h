// scripted_tracker.h - an hlTrackerBackend with no images: scripted world positions, shape changes and statuses.
#ifndef HOT_TESTS_HMLIB_SCRIPTED_TRACKER_H
#define HOT_TESTS_HMLIB_SCRIPTED_TRACKER_H

#include <hmlib/hlTrackerBackend.h>

#include <Eigen/Core>

#include <functional>
#include <map>

// What the scripted tracker reports for one object at one time.
struct ScriptedResult {
    int status = TL_LOST; // TL_OK, TL_OCCLUDED or TL_LOST
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double shapeChangePct = 0.0;
};

class ScriptedTracker : public hlTrackerBackend {
public:
    using Script = std::function<ScriptedResult(double tMs)>;

    double nowMs = 0.0;                 // set by the test before hlHuman::update
    std::map<int, Script> scripts;      // by tlObjectType; absent: never found
    std::map<int, int> locateCalls, trackCalls;

    void initObject(tlObjectType type, tlObject &object) override
    {
        tlObjectInit(nullptr, &object, type);
    }
    int locate(tlObjectType type, const tlBox *, tlObject &object, tlPoint &location, void *) override
    {
        ++locateCalls[type];
        return report(type, object, location, false);
    }
    int track(tlObjectType type, tlObject &object, tlPoint &location, void *) override
    {
        ++trackCalls[type];
        return report(type, object, location, true);
    }

private:
    int report(tlObjectType type, tlObject &object, tlPoint &location, bool tracking)
    {
        auto it = scripts.find(type);
        ScriptedResult result = it == scripts.end() ? ScriptedResult{} : it->second(nowMs);
        if (!tracking && result.status == TL_OCCLUDED)
            result.status = TL_LOST; // a search either finds it or not
        if (result.status == TL_OK) {
            location = tlPointMake(result.position.x(), result.position.y(), result.position.z());
            object.location = location;
            object.shapeChange = result.shapeChangePct;
            object.missCount = 0;
        } else {
            object.shapeChange = 0.0;
            ++object.missCount;
        }
        object.status = static_cast<tlStatus>(result.status);
        object.timeMs = nowMs;
        return result.status;
    }
};

#endif
