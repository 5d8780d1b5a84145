/// @file hlAdvisor.h - output advice: deliver a message now or defer it, and through which modality.
#ifndef HMLIB_HLADVISOR_H
#define HMLIB_HLADVISOR_H

#include "hlActivity.h"
#include "hlTypes.h"

#include <Eigen/Core>

#include <string_view>
#include <vector>

/// Output channels an application can use, as bits of a mask.
enum hlModality : unsigned { hlModalityNone = 0u, hlModalityVisual = 1u, hlModalityAudio = 2u };

/// The JSON spellings: "none", "visual", "audio".
std::string_view to_string(hlModality modality);

/// A display the person can read from `visibleRangeCm` of its centre (world, cm).
struct hlDisplay {
    Eigen::Vector3d centreCm = Eigen::Vector3d(0.0, 150.0, -50.0); ///< the seed's wall board
    double visibleRangeCm = 400.0;
};

struct hlAdvisorParams {
    /// The displays of the room; empty means wherever the person is, a
    /// display is in sight (a desk with a screen in front of the camera).
    std::vector<hlDisplay> displays;
};

/// What to do with one message.
struct hlAdvice {
    bool deliverNow = false;
    hlModality modality = hlModalityNone; ///< hlModalityNone when deferred
    std::string_view reason;             ///< a short English explanation (static storage)
};

/// What the advisor knows of the person (hlHuman gives all of it).
struct hlPersonState {
    hlStatus status = hlStatus::Init;
    Eigen::Vector3d headCm = Eigen::Vector3d::Zero();
    hlActivityClass activity;
    /// From outside the tracker (a microphone, a phone's state): the person
    /// is talking with someone.
    bool talking = false;
};

/// The seed's "output processing" (sections 2.1 and 2.2.2). Timing: a
/// message is delivered now when its priority reaches the person's priority
/// threshold (table 4.6), otherwise deferred; a person who is not tracked
/// gets the medium threshold (no one to disturb, but no one to read either).
/// Modality: visual when the person talks (audio would talk over them) or is
/// still; audio when they are physically busy (high physical activity) or
/// away from every display (or not tracked at all). A modality that is not
/// available falls back to the other one when that can reach the person,
/// else the message is deferred.
class hlOutputAdvisor {
public:
    explicit hlOutputAdvisor(const hlAdvisorParams &params = {}) : params_(params) {}

    /// `available`: mask of hlModality bits the application can use now.
    hlAdvice advise(hlLevel priority, unsigned available, const hlPersonState &person) const;

    /// True when some display is within range of `headCm`.
    bool nearDisplay(const Eigen::Vector3d &headCm) const;

    const hlAdvisorParams &params() const { return params_; }

private:
    hlAdvisorParams params_;
};

#endif // HMLIB_HLADVISOR_H
