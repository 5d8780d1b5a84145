/// @file hlTrackerBackend.h - the tracker seam: what hlHuman needs from any tracker that fills tlPoint/tlObject.
#ifndef HMLIB_HLTRACKERBACKEND_H
#define HMLIB_HLTRACKERBACKEND_H

#include <tracklib/tlCommon.h>

struct hlModuleParams;

/// Any tracker that fills the world members of tlPoint and the status,
/// shapeChange and location of tlObject can drive hlHuman: trackLib through
/// hlTrackLibBackend, a test through a scripted tracker with no images.
/// Both calls return the new status (TL_OK, TL_OCCLUDED, TL_LOST) or a
/// negative tlError, and write `object` (status, shapeChange, location) and
/// `location`, as tlLocate/tlTrack do.
class hlTrackerBackend {
public:
    virtual ~hlTrackerBackend() = default;

    /// Fills `object` with the defaults for `type` (size, colour, filters).
    virtual void initObject(tlObjectType type, tlObject &object) = 0;
    /// Searches for an object of `type` (in `box`, NULL: wherever the tracker
    /// sees fit). `model` is the hlHuman asking (trackLib's objectParam).
    virtual int locate(tlObjectType type, const tlBox *box, tlObject &object,
                       tlPoint &location, void *model) = 0;
    /// Follows an object located before.
    virtual int track(tlObjectType type, tlObject &object, tlPoint &location,
                      void *model) = 0;
};

/// The backend over a trackLib tracker: tlLocate/tlTrack with the hlHuman
/// as objectParam, so the hmLib module (hlModule.h) applies the model's
/// constraints when it is registered. `tracker` (and `moduleParams`, whose
/// object sizes and thresholds initObject applies; NULL: the defaults) are
/// not owned and must outlive the backend.
class hlTrackLibBackend : public hlTrackerBackend {
public:
    explicit hlTrackLibBackend(tlTracker *tracker, const hlModuleParams *moduleParams = nullptr)
        : tracker_(tracker), moduleParams_(moduleParams) {}

    void initObject(tlObjectType type, tlObject &object) override;
    int locate(tlObjectType type, const tlBox *box, tlObject &object, tlPoint &location,
               void *model) override;
    int track(tlObjectType type, tlObject &object, tlPoint &location, void *model) override;

    tlTracker *tracker() const { return tracker_; }

private:
    tlTracker *tracker_;
    const hlModuleParams *moduleParams_;
};

#endif // HMLIB_HLTRACKERBACKEND_H
