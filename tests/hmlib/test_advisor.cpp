// test_advisor.cpp - hlOutputAdvisor: timing by priority threshold, modality by activity, talking and distance.
#include <hmlib/hlAdvisor.h>

#include <gtest/gtest.h>

namespace {
hlPersonState person(hlLevel threshold, hlLevel physical, bool talking = false,
                     Eigen::Vector3d head = Eigen::Vector3d(0, 150, 150))
{
    hlPersonState state;
    state.status = hlStatus::Ok;
    state.headCm = head;
    state.activity.priorityThreshold = threshold;
    state.activity.physical = physical;
    state.talking = talking;
    return state;
}
constexpr unsigned kBoth = hlModalityVisual | hlModalityAudio;
} // namespace

TEST(hlOutputAdvisor, DefersUnderThePriorityThreshold)
{
    hlOutputAdvisor advisor;
    const auto busy = person(hlLevel::High, hlLevel::Medium);
    EXPECT_FALSE(advisor.advise(hlLevel::Low, kBoth, busy).deliverNow);
    EXPECT_FALSE(advisor.advise(hlLevel::Medium, kBoth, busy).deliverNow);
    EXPECT_EQ(advisor.advise(hlLevel::Medium, kBoth, busy).modality, hlModalityNone);
    EXPECT_TRUE(advisor.advise(hlLevel::High, kBoth, busy).deliverNow);
    EXPECT_TRUE(advisor.advise(hlLevel::Low, kBoth, person(hlLevel::Low, hlLevel::High)).deliverNow);
}

TEST(hlOutputAdvisor, ModalityFollowsActivity)
{
    hlOutputAdvisor advisor;
    EXPECT_EQ(advisor.advise(hlLevel::High, kBoth, person(hlLevel::Low, hlLevel::High)).modality,
              hlModalityAudio); // physically busy
    EXPECT_EQ(advisor.advise(hlLevel::High, kBoth, person(hlLevel::Medium, hlLevel::Low)).modality,
              hlModalityVisual); // still
    EXPECT_EQ(advisor.advise(hlLevel::High, kBoth, person(hlLevel::Low, hlLevel::High, true)).modality,
              hlModalityVisual); // talking, even when busy
    // Fallback when the preferred channel is missing.
    EXPECT_EQ(advisor.advise(hlLevel::High, hlModalityAudio, person(hlLevel::Medium, hlLevel::Low)).modality,
              hlModalityAudio);
    EXPECT_FALSE(advisor.advise(hlLevel::High, hlModalityNone, person(hlLevel::Medium, hlLevel::Low)).deliverNow);
    EXPECT_EQ(to_string(hlModalityAudio), "audio");
}

TEST(hlOutputAdvisor, AwayFromTheDisplaysMeansAudio)
{
    hlAdvisorParams params;
    params.displays.push_back(hlDisplay{Eigen::Vector3d(0, 150, -50), 300.0});
    hlOutputAdvisor advisor(params);
    const auto near = person(hlLevel::Medium, hlLevel::Low, false, Eigen::Vector3d(0, 150, 200));
    const auto far = person(hlLevel::Medium, hlLevel::Low, false, Eigen::Vector3d(0, 150, 400));
    EXPECT_TRUE(advisor.nearDisplay(near.headCm));
    EXPECT_FALSE(advisor.nearDisplay(far.headCm));
    EXPECT_EQ(advisor.advise(hlLevel::Medium, kBoth, near).modality, hlModalityVisual);
    EXPECT_EQ(advisor.advise(hlLevel::Medium, kBoth, far).modality, hlModalityAudio);
    // A display out of sight reaches no one: no visual fallback.
    EXPECT_FALSE(advisor.advise(hlLevel::Medium, hlModalityVisual, far).deliverNow);
    // Not tracked at all: away, with the medium threshold.
    hlPersonState gone;
    gone.status = hlStatus::Lost;
    EXPECT_FALSE(advisor.advise(hlLevel::Low, kBoth, gone).deliverNow);
    EXPECT_EQ(advisor.advise(hlLevel::Medium, kBoth, gone).modality, hlModalityAudio);
    // Talking away from the displays: only high priority, by audio.
    const auto talkingFar = person(hlLevel::Low, hlLevel::Low, true, Eigen::Vector3d(0, 150, 400));
    EXPECT_FALSE(advisor.advise(hlLevel::Medium, kBoth, talkingFar).deliverNow);
    EXPECT_EQ(advisor.advise(hlLevel::High, kBoth, talkingFar).modality, hlModalityAudio);
}
