/// @file human.cpp - the per-frame update of the human model.
#include <hmlib/hlHuman.h>

#include <algorithm>
#include <utility>

std::string_view hlObjectName(tlObjectType type)
{
    switch (type) {
    case TL_HL_HEAD: return "head";
    case TL_HL_R_HAND: return "right_hand";
    case TL_HL_L_HAND: return "left_hand";
    default: return "object";
    }
}

namespace {

bool samePoint(const tlPoint &a, const tlPoint &b)
{
    return a.ix == b.ix && a.iy == b.iy && a.id == b.id;
}

} // namespace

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
    headLostMs_ = -1e300;
    rightMemory_ = leftMemory_ = HandMemory{};
    hiddenBehind_[0] = hiddenBehind_[1] = false;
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
    if (!head_.present())
        headLostMs_ = tMs;
    const bool wasPresent[2] = {rightHand_.present(), leftHand_.present()};
    const tlPoint trackedBefore[2] = {rightHand_.trackLocation(), leftHand_.trackLocation()};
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
    noteHiddenHands(wasPresent);
    // Relabelled by continuity, the hands need no other naming this frame.
    // A track that found a blob wrote its place; one trackLib missed left it.
    const bool foundBlob[2] = {!samePoint(rightHand_.trackLocation(), trackedBefore[0]),
                               !samePoint(leftHand_.trackLocation(), trackedBefore[1])};
    if (!reclaimTakenHand(wasPresent, foundBlob, tMs))
        assignSides(tMs);
    // Measured again (found afresh or tracked on), a hidden hand has come
    // out: its label is settled.
    hiddenBehind_[0] = hiddenBehind_[0] && rightHand_.status() != hlStatus::Ok;
    hiddenBehind_[1] = hiddenBehind_[1] && leftHand_.status() != hlStatus::Ok;
    rememberHands();
    for (const hlObject *object : {&head_, &rightHand_, &leftHand_})
        if (object->endedMotion())
            events_.push_back({object->type(), *object->endedMotion()});
    pose_.update(tMs, head_, rightHand_, leftHand_);
    activity_.update(timer_, completedSamples, head_, rightHand_, leftHand_);
    updateStatus();
    return 0;
}

void hlHuman::assignSides(double tMs)
{
    // Labels follow the hands by continuity while they are tracked (hands
    // that cross keep their names). A hand found afresh beside a tracked
    // hand takes the label the tracked one leaves (the hands may be
    // crossed), unless it hid behind that one before the face: then the
    // sides decide (hlParams::handHiddenBehindCm). Otherwise (the other
    // hand absent, or both found afresh) clear continuity decides: the
    // hands' search boxes lie on their own
    // sides of the head, so a crossed hand lost and found again may be found
    // by the other hand's search, on the "right" side for the wrong label;
    // its recent predicted position names it; a hand found alone after the
    // head was lost, both hands dropped with it longer ago than that, is
    // named by the hands' last places. Without clear continuity the
    // side of the head decides (the right hand towards -X, CONTRACTS.md
    // section 1), a hand found alone only when clearly off the midline.
    const bool rightNew = rightHand_.justLocated(), leftNew = leftHand_.justLocated();
    if (!rightNew && !leftNew)
        return;
    const std::optional<Eigen::Vector3d> rightWas = predicted(rightMemory_, tMs), leftWas = predicted(leftMemory_, tMs);
    // Continuity overrides the sides only when it is clear: both hands
    // remembered, and the other assignment worse by at least
    // handContinuityCm (a memory can be wrong itself, e.g. of a hand
    // tracked onto the face for a frame; then the sides decide).
    const double margin = params_.handContinuityCm;
    const double headX = head_.location().x();
    bool swap = false;
    if (rightNew && leftNew) {
        const Eigen::Vector3d &r = rightHand_.location(), &l = leftHand_.location();
        swap = r.x() > l.x();
        if (rightWas && leftWas) {
            const double straight = (r - *rightWas).norm() + (l - *leftWas).norm();
            const double exchanged = (r - *leftWas).norm() + (l - *rightWas).norm();
            if (exchanged + margin <= straight)
                swap = true;
            else if (straight + margin <= exchanged)
                swap = false;
        }
    } else if (rightNew != leftNew) {
        const hlObject &found = rightNew ? rightHand_ : leftHand_;
        const hlObject &other = rightNew ? leftHand_ : rightHand_;
        const std::optional<Eigen::Vector3d> &own = rightNew ? rightWas : leftWas;
        const std::optional<Eigen::Vector3d> &others = rightNew ? leftWas : rightWas;
        const HandMemory &othersMemory = rightNew ? leftMemory_ : rightMemory_;
        if (other.present())
            swap = hiddenBehind_[rightNew ? 0 : 1] && (atOthersPrediction(found, other, othersMemory, rightNew, tMs) ||
                                                       onSwappedSides(found, other, rightNew));
        else if (own && others && (found.location() - *others).norm() <= margin &&
                 (found.location() - *own).norm() >= (found.location() - *others).norm() + margin)
            swap = true;
        else if (nearerOthersLastPlace(found.location(), rightNew, tMs))
            swap = true;
        else
            swap = rightNew ? found.location().x() > headX + params_.handSideMarginCm
                            : found.location().x() < headX - params_.handSideMarginCm;
    }
    // The memories stay: they belong to the labels, which now name the
    // hands they remember.
    if (swap) {
        rightHand_.swapState(leftHand_);
        ++handSwaps_;
    }
}

void hlHuman::noteHiddenHands(const bool wasPresent[2])
{
    if (params_.handHiddenBehindCm <= 0.0)
        return;
    const hlObject *hands[2] = {&rightHand_, &leftHand_};
    for (int i = 0; i < 2; ++i) {
        const hlObject &hand = *hands[i], &other = *hands[1 - i];
        // Tracked this frame and missed: its tracked place is where the
        // track's refused blob lay.
        if (!wasPresent[i] || hand.status() == hlStatus::Ok || other.status() != hlStatus::Ok)
            continue;
        // Only before the face: hands meeting there part each to its own
        // side; crossed at the chest they pass on to the other side (crossing
        // at seeds 1-3: hidden 8-12 cm from the head's centre before the
        // face, 35-47 cm at the chest).
        const Eigen::Vector3d missedAt = hlWorld(hand.trackLocation());
        if ((missedAt - other.measured()).head<2>().norm() < params_.handHiddenBehindCm &&
            (missedAt - head_.location()).head<2>().norm() < params_.handHiddenBeforeFaceCm)
            hiddenBehind_[i] = true;
    }
}

bool hlHuman::reclaimTakenHand(const bool wasPresent[2], const bool foundBlob[2], double tMs)
{
    const double margin = params_.handReclaimCm;
    if (margin <= 0.0)
        return false;
    hlObject *hands[2] = {&rightHand_, &leftHand_};
    const HandMemory *memories[2] = {&rightMemory_, &leftMemory_};
    for (int i = 0; i < 2; ++i) {
        const hlObject &missed = *hands[i], &taker = *hands[1 - i];
        // Tracked this frame and missed on the blob the other label measured
        // (refused as on the other hand).
        if (!wasPresent[i] || !foundBlob[i] || missed.status() == hlStatus::Ok || taker.status() != hlStatus::Ok)
            continue;
        // Before the face the hands hide behind each other, and the hidden
        // hand's rules name them (noteHiddenHands).
        const Eigen::Vector2d blob = taker.measured().head<2>();
        if ((hlWorld(missed.trackLocation()).head<2>() - blob).norm() >= params_.handHiddenBehindCm ||
            (blob - head_.location().head<2>()).norm() < params_.handHiddenBeforeFaceCm)
            continue;
        const std::optional<Eigen::Vector3d> own = heading(*memories[i], tMs), takers = heading(*memories[1 - i], tMs);
        // The blob continues the missed hand (as a hand found afresh near
        // a prediction, hlParams::handContinuityCm), and the taker's hand
        // clearly less; across the image.
        if (!own || (blob - own->head<2>()).norm() > params_.handContinuityCm ||
            (takers && (blob - own->head<2>()).norm() + margin > (blob - takers->head<2>()).norm()))
            continue;
        rightHand_.swapState(leftHand_);
        ++handSwaps_;
        return true;
    }
    return false;
}

std::optional<Eigen::Vector3d> hlHuman::heading(const HandMemory &memory, double tMs) const
{
    if (!memory.valid || tMs - memory.tMs > params_.handMemoryMs)
        return std::nullopt;
    return Eigen::Vector3d(memory.seen + memory.seenVelocity * ((tMs - memory.tMs) / 1000.0));
}

bool hlHuman::onSwappedSides(const hlObject &found, const hlObject &other, bool right) const
{
    // The right hand lies towards -X (CONTRACTS.md section 1).
    const double headX = head_.location().x(), margin = params_.handSideMarginCm;
    const double foundSide = right ? 1.0 : -1.0; // the side the found label does not belong to
    return foundSide * (found.location().x() - headX) > margin && foundSide * (other.location().x() - headX) < margin;
}

bool hlHuman::atOthersPrediction(const hlObject &found, const hlObject &other, const HandMemory &others, bool right,
                                 double tMs) const
{
    const double margin = params_.handHiddenContinuityCm;
    if (margin <= 0.0 || other.status() != hlStatus::Ok)
        return false;
    const std::optional<Eigen::Vector3d> predicted = heading(others, tMs);
    if (!predicted)
        return false;
    // The hands in the order the exchange gives them: the found one on the
    // other label's side of the tracked one (the right hand towards -X). A
    // velocity read from two measurements carries their depth noise (crossing
    // weakTexture at seed 3: 68 cm/s in depth, the prediction 10 cm deep).
    const double foundSide = right ? 1.0 : -1.0;
    if (foundSide * (found.measured().x() - other.measured().x()) <= 0.0)
        return false;
    return (found.measured() - *predicted).norm() + margin <= (other.measured() - *predicted).norm();
}

// A measurement's velocity is read from the measurement before only when
// that was at most this far back [ms] (one or two frames at 15-30 fps):
// across a longer miss the hand's path is unknown.
constexpr double kSeenVelocityGapMs = 100.0;

void hlHuman::rememberHands()
{
    for (auto [hand, memory] : {std::pair{&rightHand_, &rightMemory_}, std::pair{&leftHand_, &leftMemory_}})
        if (hand->status() == hlStatus::Ok) {
            const double dtMs = hand->timeMs() - memory->tMs;
            const bool frameBefore = memory->valid && dtMs > 0.0 && dtMs <= kSeenVelocityGapMs;
            const Eigen::Vector3d seenVelocity =
                frameBefore ? Eigen::Vector3d((hand->measured() - memory->seen) * (1000.0 / dtMs)) : Eigen::Vector3d::Zero();
            *memory = HandMemory{true, hand->timeMs(), hand->location(), hand->velocity(), hand->measured(), seenVelocity};
        }
}

bool hlHuman::nearerOthersLastPlace(const Eigen::Vector3d &found, bool right, double tMs) const
{
    const HandMemory &own = right ? rightMemory_ : leftMemory_, &others = right ? leftMemory_ : rightMemory_;
    const double within = params_.handLoneMemoryMs;
    if (within <= 0.0 || !own.valid || !others.valid || tMs - own.tMs > within || tMs - others.tMs > within)
        return false;
    // Only for hands dropped with the head: both last seen before it was
    // lost. Lost one by one, the hands were searched for on their sides
    // meanwhile, and a hand lost at the other's place (the hands meet
    // before the face) says nothing of the one found.
    if (own.tMs >= headLostMs_ || others.tMs >= headLostMs_)
        return false;
    // Across the image only: a hand measured before the face read its depth.
    const double toOwn = (found - own.at).head<2>().norm(), toOthers = (found - others.at).head<2>().norm();
    return toOwn >= toOthers + params_.handContinuityCm;
}

std::optional<Eigen::Vector3d> hlHuman::predicted(const HandMemory &memory, double tMs) const
{
    if (!memory.valid || tMs - memory.tMs > params_.handMemoryMs)
        return std::nullopt;
    const double dtS = std::min(tMs - memory.tMs, params_.handPredictMs) / 1000.0;
    return memory.at + memory.velocity * dtS;
}

int hlHuman::invertHands()
{
    rightHand_.swapState(leftHand_);
    // Told that the labels are wrong: what each remembers moves with it.
    std::swap(rightMemory_, leftMemory_);
    std::swap(hiddenBehind_[0], hiddenBehind_[1]);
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
