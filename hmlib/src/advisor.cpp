/// @file advisor.cpp - output timing and modality advice from the activity classification.
#include <hmlib/hlAdvisor.h>

std::string_view to_string(hlModality modality)
{
    switch (modality) {
    case hlModalityVisual: return "visual";
    case hlModalityAudio: return "audio";
    default: return "none";
    }
}

bool hlOutputAdvisor::nearDisplay(const Eigen::Vector3d &headCm) const
{
    if (params_.displays.empty())
        return true;
    for (const hlDisplay &display : params_.displays)
        if ((headCm - display.centreCm).norm() <= display.visibleRangeCm)
            return true;
    return false;
}

hlAdvice hlOutputAdvisor::advise(hlLevel priority, unsigned available,
                                 const hlPersonState &person) const
{
    const bool tracked = person.status == hlStatus::Ok || person.status == hlStatus::Occluded;
    const bool away = !tracked || !nearDisplay(person.headCm);
    const hlLevel threshold = tracked ? person.activity.priorityThreshold : hlLevel::Medium;

    hlAdvice advice;
    if (priority < threshold) {
        advice.reason = "priority under the person's current threshold";
        return advice;
    }
    // Preferred channel, then whether the other one can stand in.
    hlModality preferred;
    bool fallbackAllowed = true;
    if (person.talking && !away) {
        preferred = hlModalityVisual;
        advice.reason = "talking: a visual message does not interrupt the conversation";
    } else if (person.talking) {
        // Talking away from the displays: only an urgent message may interrupt.
        if (priority < hlLevel::High) {
            advice.reason = "talking away from the displays: wait";
            return advice;
        }
        preferred = hlModalityAudio;
        fallbackAllowed = false;
        advice.reason = "urgent, talking away from the displays: audio";
    } else if (away) {
        preferred = hlModalityAudio;
        fallbackAllowed = false; // a display out of sight reaches no one
        advice.reason = "away from the displays: audio";
    } else if (person.activity.physical == hlLevel::High) {
        preferred = hlModalityAudio;
        advice.reason = "physically busy: audio";
    } else {
        preferred = hlModalityVisual;
        advice.reason = "still or working in place: visual";
    }
    const hlModality other = preferred == hlModalityVisual ? hlModalityAudio : hlModalityVisual;
    if (available & preferred) {
        advice.modality = preferred;
    } else if (fallbackAllowed && (available & other)) {
        advice.modality = other;
        advice.reason = "preferred modality unavailable: the other one";
    } else {
        advice.reason = "no modality can reach the person now";
        return advice;
    }
    advice.deliverNow = true;
    return advice;
}
