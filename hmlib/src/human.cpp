/// @file human.cpp - the per-frame update of the human model.
#include <hmlib/hlHuman.h>

std::string_view hlObjectName(tlObjectType type)
{
    switch (type) {
    case TL_HL_HEAD: return "head";
    case TL_HL_R_HAND: return "right_hand";
    case TL_HL_L_HAND: return "left_hand";
    default: return "object";
    }
}

hlHuman::hlHuman(hlTrackerBackend &backend, const hlParams &params)
    : backend_(backend), params_(params), timer_(params.timer),
      head_(TL_HL_HEAD, params.object, params.motion),
      rightHand_(TL_HL_R_HAND, params.object, params.motion),
      leftHand_(TL_HL_L_HAND, params.object, params.motion), pose_(params.pose),
      activity_(params.activity, params.timer)
{
    head_.setRelocateDelayMs(params.locateHeadDelayMs);
    rightHand_.setRelocateDelayMs(params.locateHandDelayMs);
    leftHand_.setRelocateDelayMs(params.locateHandDelayMs);
    init();
}

int hlHuman::init()
{
    status_ = hlStatus::Init;
    timer_.reset();
    head_.init(&backend_);
    rightHand_.init(&backend_);
    leftHand_.init(&backend_);
    pose_.init();
    activity_.init();
    events_.clear();
    handSwaps_ = 0;
    return 0;
}

const hlObject &hlHuman::object(tlObjectType type) const
{
    switch (type) {
    case TL_HL_R_HAND: return rightHand_;
    case TL_HL_L_HAND: return leftHand_;
    default: return head_;
    }
}

int hlHuman::update(double tMs)
{
    const int completedSamples = timer_.update(tMs);
    events_.clear();
    int result = head_.update(tMs, backend_, nullptr, this);
    if (result < 0)
        return result;
    for (hlObject *hand : {&rightHand_, &leftHand_}) {
        // No hands without a head: a hand is searched for only next to a
        // head found in this frame, and tracked only while the head is seen.
        const bool searchable = hand->present() ? head_.present() : head_.status() == hlStatus::Ok;
        if (searchable) {
            result = hand->update(tMs, backend_, nullptr, this);
            if (result < 0)
                return result;
        } else if (hand->present()) {
            hand->integrate(tMs, hlStatus::Lost, hand->location(), 0.0);
        }
    }
    assignSides();
    for (const hlObject *object : {&head_, &rightHand_, &leftHand_})
        if (object->endedMotion())
            events_.push_back({object->type(), *object->endedMotion()});
    pose_.update(tMs, head_, rightHand_, leftHand_);
    activity_.update(timer_, completedSamples, head_, rightHand_, leftHand_);
    updateStatus();
    return 0;
}

void hlHuman::assignSides()
{
    // Labels follow the hands by continuity while they are tracked (hands
    // that cross keep their names). A hand found afresh is labelled by its
    // side of the head (the right hand towards -X, CONTRACTS.md section 1)
    // only when the other hand gives no continuity: both found afresh, or
    // the other one absent. Found beside a tracked hand, it takes the label
    // the tracked one leaves (the hands may be crossed).
    const bool rightNew = rightHand_.justLocated(), leftNew = leftHand_.justLocated();
    if (!rightNew && !leftNew)
        return;
    const double headX = head_.location().x();
    bool swap = false;
    if (rightNew && leftNew)
        swap = rightHand_.location().x() > leftHand_.location().x();
    else if (rightNew && !leftHand_.present())
        swap = rightHand_.location().x() > headX;
    else if (leftNew && !rightHand_.present())
        swap = leftHand_.location().x() < headX;
    if (swap)
        invertHands();
}

int hlHuman::invertHands()
{
    rightHand_.swapState(leftHand_);
    ++handSwaps_;
    return 0;
}

void hlHuman::updateStatus()
{
    switch (head_.status()) {
    case hlStatus::Init: status_ = hlStatus::Init; break;
    case hlStatus::Lost: status_ = hlStatus::Lost; break;
    default:
        status_ = head_.status() == hlStatus::Ok && rightHand_.status() == hlStatus::Ok &&
                          leftHand_.status() == hlStatus::Ok
                      ? hlStatus::Ok
                      : hlStatus::Occluded;
    }
}

hlPersonState hlHuman::personState(bool talking) const
{
    hlPersonState state;
    state.status = status_;
    state.headCm = head_.location();
    state.activity = activity_.classification();
    state.talking = talking;
    return state;
}
